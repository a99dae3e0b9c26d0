#!/bin/sh
# The viewer's overhead over `unilight render` at the same settings: render's median frame time
# (the renderer's passes, its clock) against the viewer's median frame-loop time (renderFrame plus
# the blit, the UI pass, present and input) and its median renderFrame call, over frames 2..F.
#   tests/viewer/overhead.sh [build/apps/unilight/unilight] [frames] [extra render/view options...]
# Needs a display: under Xvfb, `xvfb-run -a tests/viewer/overhead.sh`. vsync off, no validation.
set -eu
UNILIGHT=${1:-build/apps/unilight/unilight}
FRAMES=${2:-60}
[ $# -ge 2 ] && shift 2 || shift $#
SETTINGS="--technique deferred --lights 300 --seed 5 --size 480x270 --static-lights $*"

render=$($UNILIGHT render $SETTINGS --frames "$FRAMES" --out /tmp/unilight-overhead-render.png)
view=$($UNILIGHT view $SETTINGS --frames "$FRAMES" --vsync off)
echo "$render" | grep -E '^device|frame .* median'
echo "$view" | grep -E '^view:'
renderMs=$(echo "$render" | sed -n 's/.* frame *\([0-9.]*\) ms median.*/\1/p' | head -1)
loopMs=$(echo "$view" | sed -n 's/.* loop \([0-9.]*\) ms.*/\1/p')
callMs=$(echo "$view" | sed -n 's/.*renderFrame call \([0-9.]*\) ms.*/\1/p')
awk -v r="$renderMs" -v l="$loopMs" -v c="$callMs" 'BEGIN {
  printf "render frame %.3f ms; view loop %.3f ms (%+.1f%% over render), view renderFrame call %.3f ms (loop %+.1f%% over it)\n",
         r, l, 100 * (l - r) / r, c, 100 * (l - c) / c }'
