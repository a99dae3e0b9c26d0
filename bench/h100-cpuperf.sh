#!/usr/bin/env bash
# H100 check of the cpuperf branch (issue 13 items 2-5) against main at 0f93daa, both binaries in
# the same run, each technique in its own bench process; fixed radius 1.16 m, 1920x1080, courtyard,
# lights moving, 30 frames after 3 of warm-up. What changed on GPUs: tile depth reduces by subgroup
# before its shared atomics (tile_depth.comp), and the renderer's tile light loop has specular as
# a specialization constant. The CPU-only paths (subgroup-lane light loop, one-subgroup culling
# workgroups) are not taken on a GPU; the suite's test_tile_light_loop and the culling-lists test
# EveryCullingWorkgroupSize run them there for equality. Carry .gl, .devpkg and build-device;
# NEW names the cpuperf binary in .devpkg (unilight-<commit>). Results land in $OUT.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm,temperature.gpu --format=csv,noheader | tee $OUT/summary.txt
old=unilight-0f93daa new=unilight-${NEW:?set NEW to the cpuperf commit}
bench() { # technique counts [frames]
  for b in $old $new; do
    printf "%s %s " $b $1
    timeout 60 .devpkg/$b bench --modes fixed --techniques $1 --light-counts $2 --sizes 1920x1080 \
      --frames ${3:-30} --warmup 3 --out-dir "$OUT/fixed-$1-$b" 2>&1 | grep -E "^fixed " | tr -s ' ' | tr '\n' '|'; echo
  done
}
{
bench visibility-compute 1000,100000,1000000
bench deferred 1000,100000,1000000
bench tiled 1000,10000,100000
bench visibility 1000,100000
} | tee -a $OUT/summary.txt
for b in $old $new; do  # the specular path, whose branch became a specialization constant
  .devpkg/$b render --technique deferred --lights 100000 --radius 1.16 --size 1920x1080 --frames 30 --specular \
    --verbose --out /tmp/s-$b.png 2>&1 | grep -E "frame|passes" | sed "s/^/$b specular /"
done | tee -a $OUT/summary.txt
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader | tee -a $OUT/summary.txt
[ -f build-device/suite.tar.gz ] && timeout 300 tests/device/run-gpu-suite.sh run
