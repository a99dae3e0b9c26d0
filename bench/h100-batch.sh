#!/usr/bin/env bash
# Batched culling steps (4 lights an invocation, segments read as one list) against the previous
# binary, twice each (noise), visibility-compute at 1920x1080; image checks on NVIDIA.
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
mkdir -p /tmp/h
for round in 1 2; do
  for b in unilight-c256 unilight-group; do
    for spec in "1000 5.37" "100000 1.16" "1000000 1.16" "1000000 0.54"; do
      set -- $spec
      printf "%-16s %8s r=%s " $b $1 $2
      .devpkg/$b render --technique visibility-compute --lights $1 --radius $2 --size 1920x1080 --frames 50 --verbose --out /tmp/h/v.png 2>&1 \
        | grep -E "frame|passes|steps" | sed 's/scene:.*frames visibility-compute//' | tr -s ' ' | tr '\n' ' '; echo
    done
  done
done
echo "== images vs unified on NVIDIA (1920x1080, 3000 lights r 1.16, unilight-group)"
U=.devpkg/unilight-group
for t in unified tiled clustered deferred visibility visibility-compute; do $U render --technique $t --lights 3000 --radius 1.16 --size 1920x1080 --frames 1 --out /tmp/h/c_$t.png >/dev/null 2>&1; done
for t in tiled clustered deferred visibility visibility-compute; do echo -n "$t: "; $U compare /tmp/h/c_unified.png /tmp/h/c_$t.png 2>&1 | tail -1; done
