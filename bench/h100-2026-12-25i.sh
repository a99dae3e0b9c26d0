#!/usr/bin/env bash
# bench/h100-2026-12-25h.sh cut to the least device time (a lease's last minutes), most important
# first: main's GPU fine-pass settings (seg) against 74f6f91 (now), the cell test with them, the
# fine pass reading segment lengths once (cprobe5), constant coverage. Binaries as h.sh names them.
set -u
. bench/h100-lib.sh
renv() { local e="$1"; shift; printf "[%s] " "$e"; ( export $e; render "$@" ); }
{
nvidia-smi --query-gpu=name,driver_version,clocks.sm --format=csv,noheader
for c in "visibility-compute 1000000" "visibility-compute 100000"; do
  for b in now seg; do render unilight-$b $c 1.16; done
done
renv UNILIGHT_PROBE_CELL_TEST=1 unilight-cprobe4 visibility-compute 1000000 1.16
renv X=1 unilight-cprobe5 visibility-compute 1000000 1.16
bench unilight-seg visibility-compute 1000,1000000 coverage
render unilight-seg deferred 1000000 1.16
renv UNILIGHT_PROBE_CELL_TEST=1 unilight-cprobe4 visibility-compute 100000 1.16
} 2>&1 | tee "$OUT/summary.txt"
