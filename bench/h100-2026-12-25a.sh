#!/usr/bin/env bash
# H100, 2026-12-25: bench/h100-2026-12-15o.sh (never ran: every start refused) on main e871cae.
# Where deferred's lighting at 1M went from 3b1970a's 2.95 ms to 3.53-3.58 (the 2026-12-15 20:55
# run), and whether e871cae's fine-culling loop (f3fee95, e871cae: the same one light a lane on
# GPUs, written as loops over an array) costs the GPU anything against ad65d34.
# One process per case and binary, 1920x1080, courtyard, lights moving, 20 frames:
#  0. unilight-cullenv (bench/probes/cullenv.patch on e871cae): fine culling at 1, 2, 4 or 8 lights a
#     lane a step and workgroups of 32, 64 or 128, set by environment variables; visibility-compute
#     1M and 100k, and the deferred image's md5 at 100k for some of them.
#  1. deferred 1M: 3b1970a, main (e871cae) and the probes of bench/probes (applied to e871cae:
#     rowpix, hoist, oldbody, dsq, nobranch; README there), each twice, interleaved.
#  2. visibility-compute 1M and 100k: e871cae, ad65d34 and chunk (30b848b with 6b44aa2's chunked
#     fine culling; a probe), twice; the probes' deferred images against main's (md5 at 100k);
#     visibility-compute 1M with each probe; deferred 1M at 68ba23e and 437a953.
#  3. What the driver compiled for deferred at 68ba23e, main and oldbody (registers, shared memory).
#  4. Issue 9's "nothing slower": the other techniques and counts, 3b1970a beside main.
# Most wanted first: a short lease keeps what ran. Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh  # the loader, render and bench
M=e871cae
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
# 0. Fine culling's serial chain: lights a lane per step (UL_SPEC_CULL_LANE_ITEMS, GPUs 1) and the
#    workgroup (64; 32 = one subgroup, no barriers), through unilight-cullenv's variables.
for n in 1000000 100000; do
  for c in "" "L=2" "L=4" "L=8" "G=32 L=4" "G=32 L=8" "G=128 L=2" "" "L=4" "L=8" "G=32 L=8"; do
    L=1 G=; eval "$c"; printf "cullenv[%s] " "$c"
    if [ -n "$G" ]; then export UNILIGHT_PROBE_LISTS_GROUP=$G; else unset UNILIGHT_PROBE_LISTS_GROUP; fi
    UNILIGHT_PROBE_LANE_ITEMS=$L render unilight-cullenv visibility-compute $n 1.16
  done
done
unset UNILIGHT_PROBE_LISTS_GROUP
for c in "L=1" "L=4" "L=8" "G=32 L=8"; do
  L=1 G=; eval "$c"; [ -n "$G" ] && export UNILIGHT_PROBE_LISTS_GROUP=$G || unset UNILIGHT_PROBE_LISTS_GROUP
  UNILIGHT_PROBE_LANE_ITEMS=$L timeout 60 .devpkg/unilight-cullenv render --technique deferred --lights 100000 \
    --radius 1.16 --size 1920x1080 --out /tmp/img.png >/dev/null 2>&1; echo "cullenv[$c] $(md5sum < /tmp/img.png)"
done
unset UNILIGHT_PROBE_LISTS_GROUP
for b in 3b1970a $M rowpix hoist oldbody dsq nobranch 3b1970a $M rowpix hoist oldbody dsq nobranch; do
  render unilight-$b deferred 1000000 1.16
done
for n in 1000000 100000; do
  for b in $M ad65d34 chunk $M ad65d34 chunk; do render unilight-$b visibility-compute $n 1.16; done
done
for b in $M rowpix hoist oldbody dsq nobranch chunk ad65d34; do
  timeout 60 .devpkg/unilight-$b render --technique deferred --lights 100000 --radius 1.16 --size 1920x1080 \
    --out /tmp/img-$b.png >/dev/null 2>&1; echo "$b $(md5sum < /tmp/img-$b.png)"; rm -f /tmp/img-$b.png
done
for b in rowpix hoist oldbody dsq nobranch; do render unilight-$b visibility-compute 1000000 1.16; done
for b in 68ba23e 437a953; do render unilight-$b deferred 1000000 1.16; done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
for b in $M oldbody 68ba23e; do
  echo "== $b"; BIN=unilight-$b TECHNIQUES=deferred LIGHTS=1000000 bash bench/h100-pipeline-stats.sh 2>&1 | grep -i "deferred_lighting" | head -4
done 2>&1 | tee "$OUT/stats.txt"
for c in "tiled 1000 1.16" "tiled 100000 1.16" "clustered 10000 1.16" "clustered 100000 1.16" \
         "visibility 100000 1.16" "visibility 1000000 1.16" "deferred 100000 1.16" "visibility-compute 1000 1.16" \
         "visibility-compute 10000 1.16" "visibility-compute 1000 5.37" "visibility-compute 1000000 0.54" "unified 1000 1.16"; do
  for b in 3b1970a $M; do render unilight-$b $c; done
done 2>&1 | tee "$OUT/others.txt"
