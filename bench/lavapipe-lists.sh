#!/usr/bin/env bash
# lavapipe: the cull pass of the packed light lists against the binary before them, alternating
# runs of the two (the machine is shared: compare the same repetition), 1280x720 courtyard,
# fixed radius 1.16 m, lights moving, 4 frames (median of 2..4).
#   BINS="path/to/before path/to/after" [TECHS="tiled clustered deferred"] [COUNTS="1000"] bench/lavapipe-lists.sh
set -u
bins=${BINS:?set BINS to two unilight binaries, before then after}
for t in ${TECHS:-tiled clustered deferred}; do for n in ${COUNTS:-1000}; do for rep in 1 2; do for b in $bins; do
  line=$(nice $b render -t $t --size 1280x720 --lights $n --radius 1.16 --frames ${FRAMES:-4} -o /tmp/lavapipe-lists.png 2>&1 |
         grep -E "frame|passes" | tr -s ' ' | tr '\n' ' ')
  echo "$t $n $b rep$rep: $line"
done; done; done; done
