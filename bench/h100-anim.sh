#!/usr/bin/env bash
# H100 run for issue 13 items 1 and 6 (lights animated on the GPU, the exact ideal in bench): the
# binary of main at 0f93daa (lights animated on the host, 16 bytes a light uploaded every frame)
# against this branch's (motion uploaded once, positions computed in the culler's sphere pass),
# both in the same run; 1920x1080 courtyard, fixed radius 1.16 m, lights moving, 1k..1M lights,
# visibility-compute and deferred, one bench process per technique; then render --verbose per
# count for the upload, cull and lighting steps. The new binary's bench adds the exact-ideal
# columns (exact/px, exact, eff, light/ex, frame/ex). Carry .gl, .devpkg (with lib/ and both
# binaries: unilight-0f93daa, and this branch's as unilight-$NEW); results land in $OUT.
#   NEW=<commit> bench/h100-anim.sh
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm,temperature.gpu --format=csv,noheader | tee $OUT/summary.txt
old=unilight-0f93daa new=unilight-${NEW:?set NEW to the commit of the new binary}
counts=1000,10000,100000,1000000
{
for t in visibility-compute deferred; do
  for b in $old $new; do
    echo "== bench $b $t"
    # The old binary's bench runs every technique in one process; one technique a call is the same.
    timeout 240 .devpkg/$b bench --modes fixed --techniques $t --light-counts $counts --sizes 1920x1080 \
      --frames 30 --warmup 3 --out-dir "$OUT/fixed-$t-$b" 2>/dev/null | grep -E "^(mode|fixed| )"
  done
done
for t in visibility-compute deferred; do
  for n in 1000 10000 100000 1000000; do
    for b in $old $new; do
      echo "== render --verbose $b $t $n"
      timeout 60 .devpkg/$b render --technique $t --lights $n --radius 1.16 --size 1920x1080 --frames 30 \
        --verbose --out /tmp/v.png 2>&1 | grep -E "frame|passes|steps|light upload"
    done
  done
done
} | tee -a $OUT/summary.txt
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader | tee -a $OUT/summary.txt
