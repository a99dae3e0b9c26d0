# Shared by the H100 run scripts (bench/h100-2026-12-15g.sh, -h, -k, -l): source it from the repo
# root on the device machine, with .gl and .devpkg carried.
# The Vulkan loader packages into / and the carried binaries' shared libraries on the path.
for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig >/dev/null 2>&1
export LD_LIBRARY_PATH=$PWD/.devpkg/lib
# One process: GPU-timestamp medians of frames 2..20 of `render`, the passes and steps on one line.
render() { # binary technique lights radius
  printf "%s %s %s r%s | " $1 $2 $3 $4
  timeout 60 .devpkg/$1 render --technique $2 --lights $3 --radius $4 --size 1920x1080 --frames 20 --verbose \
    --out /tmp/r.png 2>&1 | grep -E "median|passes|steps|host work|rror" | sed 's/  */ /g' | tr '\n' '|'; echo
}
# One process: `bench` with the exact ideal (after 3 frames of warm-up, 20 measured).
bench() { # binary technique counts mode
  printf "%s %s %s " $1 $2 $4
  timeout 120 .devpkg/$1 bench --modes $4 --techniques $2 --light-counts $3 --sizes 1920x1080 --frames 20 \
    --warmup 3 --out-dir "/tmp/bench/$2-$1-$4-$3" 2>&1 | grep -E "^(fixed|coverage) |rror" | tr -s ' ' | tr '\n' '|'; echo
}
