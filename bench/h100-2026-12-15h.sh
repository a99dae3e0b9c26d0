#!/usr/bin/env bash
# The H100 follow-up of bench/h100-2026-12-15g.sh (2026-12-15, 15:45 UTC), two questions, one
# process per case and binary, 1920x1080, courtyard, lights moving, 20 frames:
#  1. unified at 1,000 lights took 60.0 ms at 3b1970a and 85.9 at 437a953: which span of main's
#     first-parent history brought it (3b1970a, 6c22ad3, a287c00, bd83825, d600743, 68ba23e,
#     e0958c7, 437a953 in that order).
#  2. deferred's lighting at 1M lights rose from 2.93 to 3.79 ms: is it the tile loop's subgroup
#     skip (d73a778)? unilight-noskip is 437a953 with tile_light_loop.glsl's two loops over the
#     ballot replaced by loops over every staged light (an uncommitted build: its whole diff is
#     `for (uint j = 0u; j < batch; ++j)` in place of each ballot and its loop).
# Carry .gl and .devpkg (stripped binaries of those builds).
set -u
. bench/h100-lib.sh  # the loader, render and bench
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for b in 3b1970a 6c22ad3 a287c00 bd83825 d600743 68ba23e e0958c7 437a953; do render unilight-$b unified 1000 1.16; done
for c in "deferred 1000000 1.16" "deferred 100000 1.16" "visibility-compute 1000000 1.16" \
         "visibility-compute 100000 1.16" "visibility-compute 1000 5.37"; do
  for b in unilight-437a953 unilight-noskip; do render $b $c; done
done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
