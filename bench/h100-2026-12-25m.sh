#!/usr/bin/env bash
# The fewest cases of bench/h100-2026-12-25k.sh (binaries as it names them): the one inversesqrt
# (mu against cb), 2x2 blocks from bitmasks (bb BLOCK=2), the coarse pass from bitmasks.
set -u
. bench/h100-lib.sh
renv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; render "$@" ); }
P=UNILIGHT_PROBE_
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
renv X=1 unilight-cb visibility-compute 1000000 1.16
renv X=1 unilight-mu visibility-compute 1000000 1.16
renv ${P}BLOCK=2 unilight-bb visibility-compute 1000000 1.16
renv ${P}COARSE_BITMASK=512 unilight-cb visibility-compute 1000000 1.16
renv X=1 unilight-cb visibility-compute 100000 1.16
renv X=1 unilight-mu visibility-compute 100000 1.16
renv ${P}BLOCK=2 unilight-bb visibility-compute 100000 1.16
renv X=1 unilight-mu deferred 1000000 1.16
renv X=1 unilight-cb deferred 1000000 1.16
} 2>&1 | tee "$OUT/summary.txt"
