#!/usr/bin/env bash
# H100, 2026-12-25: fine culling's blocks (73960f6) and the tile loop's probes of
# bench/h100-2026-12-15o.sh (never ran: every start refused), on main e871cae.
# One process per case and binary, 1920x1080, courtyard, lights moving, 20 frames:
#  0. unilight-blockenv (ee8c861 with bench/probes/blockenv.patch): on GPUs the fine pass's block
#     (B: 1 a workgroup a tile, main's GPU pick; 2 a workgroup culls 2x2 tiles, CPU devices' pick),
#     lights a lane a step (L: UL_SPEC_CULL_LANE_ITEMS, GPUs 1) and workgroup (G: 64; 32 = one
#     subgroup, no barriers), from the environment; visibility-compute 1M and 100k, beside e871cae
#     (the fine pass before blocks), and the deferred image's md5 at 100k for each.
#  1. deferred 1M: 3b1970a, main (e871cae) and the probes of bench/probes (applied to e871cae:
#     rowpix, hoist, oldbody, dsq, nobranch; README there), each twice, interleaved; their
#     deferred images' md5 at 100k; deferred 1M at 68ba23e and 437a953.
#  2. What the driver compiled for deferred at 68ba23e, main and oldbody (registers, shared memory).
#  3. Issue 9's "nothing slower": the other techniques and counts, 3b1970a beside ee8c861 (blockenv
#     without its variables).
# Most wanted first: a short lease keeps what ran. Carry .gl and .devpkg.
set -u
. bench/h100-lib.sh  # the loader, render and bench
M=e871cae
probe() { # "B=.. L=.. G=.." then render's arguments: one render of unilight-blockenv so set
  local c=$1; shift
  local B= L= G=; eval "$c"
  printf "blockenv[%s] " "$c"
  ( [ -n "$B" ] && export UNILIGHT_PROBE_CULL_BLOCK=$B
    [ -n "$L" ] && export UNILIGHT_PROBE_LANE_ITEMS=$L
    [ -n "$G" ] && export UNILIGHT_PROBE_LISTS_GROUP=$G
    render unilight-blockenv "$@" )
}
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for n in 1000000 100000; do
  render unilight-$M visibility-compute $n 1.16
  for c in "" "B=2" "B=2 L=2" "B=2 L=4" "L=4" "L=8" "G=32 L=8" "B=2 G=32 L=8" "" "B=2" "B=2 L=4" "L=4"; do
    probe "$c" visibility-compute $n 1.16
  done
  render unilight-$M visibility-compute $n 1.16
done
for c in "" "B=2" "B=2 L=4" "L=4" "L=8" "G=32 L=8"; do
  probe "$c" deferred 1000000 1.16
done
timeout 60 .devpkg/unilight-$M render --technique deferred --lights 100000 --radius 1.16 --size 1920x1080 \
  --out /tmp/img.png >/dev/null 2>&1; echo "$M $(md5sum < /tmp/img.png)"
for c in "" "B=2" "B=2 L=4" "L=4" "L=8" "G=32 L=8" "B=2 G=32 L=8"; do
  local_env=$(B= L= G=; eval "$c"; echo ${B:+UNILIGHT_PROBE_CULL_BLOCK=$B} ${L:+UNILIGHT_PROBE_LANE_ITEMS=$L} ${G:+UNILIGHT_PROBE_LISTS_GROUP=$G})
  env $local_env timeout 60 .devpkg/unilight-blockenv render --technique deferred --lights 100000 --radius 1.16 \
    --size 1920x1080 --out /tmp/img.png >/dev/null 2>&1; echo "blockenv[$c] $(md5sum < /tmp/img.png)"
done
for b in 3b1970a $M rowpix hoist oldbody dsq nobranch 3b1970a $M rowpix hoist oldbody dsq nobranch; do
  render unilight-$b deferred 1000000 1.16
done
for b in rowpix hoist oldbody dsq nobranch; do
  timeout 60 .devpkg/unilight-$b render --technique deferred --lights 100000 --radius 1.16 --size 1920x1080 \
    --out /tmp/img.png >/dev/null 2>&1; echo "$b $(md5sum < /tmp/img.png)"
done
for b in 68ba23e 437a953; do render unilight-$b deferred 1000000 1.16; done
nvidia-smi --query-gpu=clocks.sm,temperature.gpu --format=csv,noheader
} 2>&1 | tee "$OUT/summary.txt"
for b in $M oldbody 68ba23e; do
  echo "== $b"; BIN=unilight-$b TECHNIQUES=deferred LIGHTS=1000000 bash bench/h100-pipeline-stats.sh 2>&1 | grep -i "deferred_lighting" | head -4
done 2>&1 | tee "$OUT/stats.txt"
for c in "tiled 1000 1.16" "tiled 100000 1.16" "clustered 10000 1.16" "clustered 100000 1.16" \
         "visibility 100000 1.16" "visibility 1000000 1.16" "deferred 100000 1.16" "visibility-compute 1000 1.16" \
         "visibility-compute 10000 1.16" "visibility-compute 1000 5.37" "visibility-compute 1000000 0.54" "unified 1000 1.16"; do
  for b in 3b1970a blockenv; do render unilight-$b $c; done  # blockenv without its variables: ee8c861's GPU path
done 2>&1 | tee "$OUT/others.txt"
