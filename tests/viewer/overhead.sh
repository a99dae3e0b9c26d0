#!/bin/sh
# The viewer's overhead over `unilight render` at the same settings. Each round runs render, then
# the viewer (vsync off, no validation), over F frames, and prints render's median frame time (the
# renderer's passes, its clock), the viewer's median frame-loop time (renderFrame plus the blit,
# the UI pass, present and input) and its median renderFrame call, over frames 2..F. Rounds
# alternate so that a change of machine load shows up as a spread instead of a bias.
#   tests/viewer/overhead.sh [unilight binary] [frames] [rounds] [extra render/view options...]
# Needs a display: `xvfb-run -a tests/viewer/overhead.sh` where there is none.
set -eu
UNILIGHT=${1:-build/apps/unilight/unilight}
FRAMES=${2:-60}
ROUNDS=${3:-3}
[ $# -ge 3 ] && shift 3 || shift $#
SETTINGS="--technique deferred --lights 300 --seed 5 --size 480x270 --static-lights $*"
echo "settings: $SETTINGS, $FRAMES frames, $ROUNDS rounds"

round=1
while [ "$round" -le "$ROUNDS" ]; do
  render=$($UNILIGHT render $SETTINGS --frames "$FRAMES" --out /tmp/unilight-overhead-render.png)
  view=$($UNILIGHT view $SETTINGS --frames "$FRAMES" --vsync off)
  [ "$round" = 1 ] && echo "$render" | grep '^device'
  renderMs=$(echo "$render" | sed -n 's/.* frame *\([0-9.]*\) ms median.*/\1/p' | head -1)
  loopMs=$(echo "$view" | sed -n 's/.* loop \([0-9.]*\) ms.*/\1/p')
  callMs=$(echo "$view" | sed -n 's/.*renderFrame call \([0-9.]*\) ms.*/\1/p')
  awk -v n="$round" -v r="$renderMs" -v l="$loopMs" -v c="$callMs" 'BEGIN {
    printf "round %d: render frame %.3f ms; view loop %.3f ms (%+.1f%% over render); view renderFrame call %.3f ms (loop %+.1f%% over it)\n",
           n, r, l, 100 * (l - r) / r, c, 100 * (l - c) / c }'
  round=$((round + 1))
done
