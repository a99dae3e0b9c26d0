#!/usr/bin/env bash
# H100 run of 2026-12-15: the landed binary 3b1970a against later mains (BINS: .devpkg binaries, last = newest) (the library redesign:
# public LightCuller and GpuLights used by the renderer, per-technique descriptor sets; no shader
# math changed), each technique in its own bench process, both binaries in the same run; fixed radius
# 1.16 m, 1920x1080, courtyard, lights moving, 30 frames after 3 of warm-up; then the GPU test suite.
# Carry .gl, .devpkg and build-device; results land in $OUT.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm,temperature.gpu --format=csv,noheader | tee $OUT/summary.txt
bins=${BINS:-"unilight-3b1970a unilight-0f93daa"}; new=${bins##* }
bench() { # technique counts
  for b in $bins; do
    printf "%s %s " $b $1
    timeout 60 .devpkg/$b bench --modes fixed --techniques $1 --light-counts $2 --sizes 1920x1080 \
      --frames ${3:-30} --warmup 3 --out-dir "$OUT/fixed-$1-$b" 2>&1 | grep -E "^fixed " | tr -s ' ' | tr '\n' '|'; echo
  done
}
{
bench visibility-compute 1000,10000,100000,1000000
bench deferred 1000,10000,100000,1000000
bench visibility 1000,10000,100000,1000000
bench tiled 1000,10000,100000
bench clustered 1000,10000,100000
bench unified 1000 10
for b in $bins; do
  timeout 60 .devpkg/$b bench --modes coverage --techniques visibility-compute --light-counts 1000,1000000 --sizes 1920x1080 \
    --frames 30 --warmup 3 --out-dir "$OUT/coverage-$b" 2>&1 | grep -E "^coverage " | sed "s/^/$b /"
done
} | tee -a $OUT/summary.txt
.devpkg/$new render --technique visibility-compute --lights 1000000 --radius 1.16 --size 1920x1080 --frames 30 \
  --verbose --out /tmp/v.png 2>&1 | grep -vE "^(device|scene):" | tee $OUT/steps.txt
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader | tee -a $OUT/summary.txt
[ -f build-device/suite.tar.gz ] && timeout 300 tests/device/run-gpu-suite.sh run
