#!/usr/bin/env bash
# H100 check that deferred did not get slower when its lighting became the public
# unilight::DeferredLighting (lib2 branch: one set of its own, written each frame, instead of the
# frame set + technique set; the shader body unchanged). Both binaries in one run, each technique
# count in its own bench process, fixed radius, 1920x1080, courtyard, lights moving, 30 frames after
# 3 of warm-up; the old binary first, then the new, then the old again (drift check).
# Carry .gl and .devpkg holding unilight-$OLD and unilight-$NEW (default: the main and lib2 builds
# the lead packs); results land in $OUT.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm,temperature.gpu --format=csv,noheader | tee $OUT/summary.txt
old=unilight-${OLD:-main} new=unilight-${NEW:-lib2}
for b in $old $new $old; do
  for n in 1000 10000 100000 1000000; do
    printf "%s deferred %s " $b $n
    timeout 60 .devpkg/$b bench --modes fixed --techniques deferred --light-counts $n --sizes 1920x1080 \
      --frames 30 --warmup 3 --out-dir "$OUT/deferred-$n-$b" 2>&1 | grep -E "^fixed " | tr -s ' ' | tr '\n' '|'
    echo
  done
done | tee -a $OUT/summary.txt
nvidia-smi --query-gpu=clocks.sm,temperature.gpu,power.draw --format=csv,noheader | tee -a $OUT/summary.txt
