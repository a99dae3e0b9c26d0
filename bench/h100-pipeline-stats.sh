#!/usr/bin/env bash
# What the NVIDIA driver compiled for each technique's pipelines (VK_KHR_pipeline_executable_
# properties through UNILIGHT_PIPELINE_STATISTICS=1): registers, shared memory, spills, per
# pipeline, as each technique makes them for the courtyard's point lights. Carry .gl and .devpkg.
#   BIN=unilight-<commit> bench/h100-pipeline-stats.sh
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
for t in ${TECHNIQUES:-visibility-compute deferred tiled clustered visibility unified}; do
  echo "== $t"
  UNILIGHT_PIPELINE_STATISTICS=1 timeout 60 .devpkg/${BIN:?set BIN} render --technique $t --lights ${LIGHTS:-100000} \
    --radius 1.16 --size 1920x1080 --frames 5 --out /tmp/s.png 2>&1 | grep -E "pipeline statistics|frame|passes" | sort -u
done
