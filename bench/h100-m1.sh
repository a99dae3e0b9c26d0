set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
U=.devpkg/unilight
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
for n in 100000 1000000; do $U render --technique visibility --lights $n --radius 1.16 --size 1920x1080 --frames 30 --out /tmp/v.png 2>&1 | grep -E "frame|passes"; done
timeout 250 $U bench --modes fixed --techniques tiled,deferred,visibility --light-counts 1000,100000,1000000 --sizes 1920x1080 --frames 50 --warmup 3 --out-dir "$OUT/fixed" 2>&1 | grep -v '^\[' | tail -n 14
timeout 150 $U bench --modes coverage --techniques deferred,visibility --light-counts 1000,1000000 --sizes 1920x1080 --frames 50 --warmup 3 --out-dir "$OUT/coverage" 2>&1 | grep -v '^\[' | tail -n 8
