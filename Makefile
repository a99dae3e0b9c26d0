# unilight's two front-door commands. Both install what they need from Debian's packages (as
# root, only what is missing) and build in Release.
#   make demo   renders the built-in scene with every technique into out/demo/ and prints timings
#   make test   builds and runs the whole test suite on the default Vulkan device (lavapipe in CI)
BUILD ?= build
JOBS ?= $(shell nproc)
PACKAGES = cmake g++ make pkg-config glslc libvulkan-dev vulkan-validationlayers mesa-vulkan-drivers \
  libglm-dev libstb-dev libtinygltf-dev libcli11-dev libfmt-dev nlohmann-json3-dev libgtest-dev \
  clang libclang-rt-14-dev libglfw3-dev libimgui-dev xvfb
UNILIGHT = $(BUILD)/apps/unilight/unilight

.PHONY: deps build demo test bench-quick view clean

deps:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:" $$missing; \
	  if [ "$$(id -u)" != 0 ]; then echo "run as root (or install: $$missing)"; exit 1; fi; \
	  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing; \
	fi

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	mkdir -p out/demo
	$(UNILIGHT) render --technique all --lights 64 --size 1280x720 --frames 10 --seed 1 --out out/demo/sheet.png
	$(UNILIGHT) render --technique deferred --lights 2000 --radius 3 --size 1280x720 --frames 5 --view light-count --out out/demo/light-count-deferred.png

test: build
	cd $(BUILD) && ctest --output-on-failure -j 2 --timeout 600
	@[ -x fuzz/run.sh ] || { echo "make test: fuzz/run.sh is missing or not executable, so the fuzzers cannot run" >&2; exit 1; }
	fuzz/run.sh 60

# Rewrites tests/golden/*.png from this build (lavapipe) after a reviewed change; see tests/golden/README.md.
.PHONY: update-goldens
update-goldens: build
	cd $(BUILD) && UNILIGHT_UPDATE_GOLDENS=1 ctest -R Golden --output-on-failure -j 2 --timeout 600

bench-quick: build
	$(UNILIGHT) bench --quick --out-dir out/bench-quick

# The interactive viewer on the built-in courtyard (needs a display).
view: build
	$(UNILIGHT) view --lights 2000 --radius 3

clean:
	rm -rf $(BUILD) out
