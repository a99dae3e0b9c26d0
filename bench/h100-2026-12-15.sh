#!/usr/bin/env bash
# H100 run of 2026-12-15 (kept short: device time was scarce): the landed binary 3b1970a against the
# merged main (f3dddfd: the library redesign so far, the public LightCuller and GpuLights that the
# renderer now uses, plus the CLI, loader and viewer work; no shader math changed),
# each technique in its own bench process, in the same run; fixed radius 1.16 m, 1920x1080, courtyard,
# lights moving, 30 frames after 3 of warm-up. Carry .gl and .devpkg; results land in $OUT.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm,temperature.gpu --format=csv,noheader
mkdir -p /tmp/h
for t in visibility-compute deferred; do
  for b in unilight-3b1970a unilight-f3dddfd; do
    printf "%s " $b
    timeout 45 .devpkg/$b bench --modes fixed --techniques $t --light-counts 1000,10000,100000,1000000 --sizes 1920x1080 \
      --frames 30 --warmup 3 --out-dir "$OUT/fixed-$t-$b" 2>&1 | grep -E "^fixed " | tr -s ' ' | tr '\n' '|'; echo
  done
done | tee $OUT/summary.txt
for b in unilight-3b1970a unilight-f3dddfd; do
  timeout 60 .devpkg/$b bench --modes coverage --techniques visibility-compute --light-counts 1000,1000000 --sizes 1920x1080 \
    --frames 30 --warmup 3 --out-dir "$OUT/coverage-$b" 2>&1 | grep -E "^coverage " | sed "s/^/$b /"
done | tee -a $OUT/summary.txt
.devpkg/unilight-f3dddfd render --technique visibility-compute --lights 1000000 --radius 1.16 --size 1920x1080 --frames 30 \
  --verbose --out /tmp/h/v.png 2>&1 | grep -vE "^(device|scene):" | tee $OUT/steps.txt
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader
