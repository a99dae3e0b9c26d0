#!/usr/bin/env bash
# lavapipe: the cull pass of the one-dispatch fine culling (issue 13) against the binary before it
# (count run, scan, indirect fill), alternating runs of the two (the machine is shared: compare
# the same repetition), 1280x720 courtyard, fixed radius 1.16 m, lights moving, FRAMES frames
# (render's median of frames 2..FRAMES). Prints one line a run: technique, lights, binary, the
# frame median and the passes' medians (cull is the culler's whole pass).
#   BINS="path/to/before path/to/after" [TECHS="tiled clustered deferred"] [COUNTS="1000 10000"] \
#   [REPS=3] [FRAMES=5] bench/lavapipe-cull1.sh
set -u
bins=${BINS:?set BINS to two unilight binaries, before then after}
for t in ${TECHS:-tiled clustered deferred}; do for n in ${COUNTS:-1000 10000}; do
  for rep in $(seq ${REPS:-3}); do for b in $bins; do
    line=$(nice $b render -t $t --size 1280x720 --lights $n --radius 1.16 --frames ${FRAMES:-5} --verbose \
           -o /tmp/lavapipe-cull1.png 2>&1 | grep -E "frame +[0-9.]+ ms|passes" | tr -s ' ' | tr '\n' ' ')
    echo "$t $n $b rep$rep: $line"
  done; done
done; done
