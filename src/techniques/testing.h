// Test knobs: not part of the public API (include/unilight), for unilight's own tests only.
#pragma once

#include <cstdint>
#include <memory>

#include "unilight/engine.h"

namespace unilight::techniques {

struct RendererTestingOptions {
  // Culled techniques: the initial light-list capacity (and the compute raster's block capacity),
  // so a test can make every list overflow at once; 0 = automatic.
  uint64_t initialListCapacity = 0;
  // Techniques shading with tile_light_loop.glsl: how a light reaches the tile's pixels (0: shared
  // memory, n: n subgroup lanes), so a test can compare the paths; -1 = the device's pick.
  int32_t shadeLanes = -1;
  // The same loop: 1 each subgroup skips the lights its points' box misses, 0 it walks them all,
  // so a test can hold the two to the same image on one device; -1 = the device's pick.
  int32_t subgroupSkip = -1;
  // unified: 1 small light counts (up to UL_MAX_UNROLLED_LIGHTS) run a loop unrolled for the
  // count, reading the lights from uniform buffers (CPU devices' way), 0 the one loop (GPUs'), so
  // a test can hold the two to the same image on one device; -1 = the device's pick.
  int32_t unrollLights = -1;
  // GPU culling's workgroups (coarse, fine, tile depth): 0 the wide ones of GPUs, n: n invocations
  // (CPU devices: one subgroup), so a test can check both on one device; -1 = the device's pick.
  int32_t cullGroup = -1;
  // GPU culling: the entries a list keeps in the fine pass's scratch (lists longer than this are
  // culled twice), so a test can make long lists on a small view; 0 = what the budget allows.
  uint32_t cullScratchEntries = 0;
  // GPU culling: the fine pass's block (1: a workgroup a list, 2: a workgroup culls 2x2 tiles, or
  // 4 depth slices of a cluster tile), so a test can hold both to the reference on one device;
  // -1 = the device's pick.
  int32_t cullBlock = -1;
  // GPU culling: 1 the fine pass tests a coarse entry's rectangle of cells before reading its
  // sphere, 0 it reads every sphere (the default), so a test can hold both to the reference;
  // -1 = the default.
  int32_t cullCellTest = -1;
  // GPU culling: n > 0 the fine pass culls chunks of n x 32 coarse entries into a bitmask a list,
  // then appends the passing lights from it; 0 steps of ordered appends; -1 = the device's pick.
  int32_t cullBitmask = -1;
  // GPU culling: n > 0 the coarse pass culls chunks of n x 32 lights into a bitmask; 0 steps of
  // ordered appends; -1 = the device's pick.
  int32_t cullCoarseBitmask = -1;
  // The resolve: 1 stores the display image (GPUs' way), 0 writes words and copies them (CPU
  // devices'), so a test can hold the two to the same image on one device; -1 = the device's pick.
  int32_t resolveToImage = -1;
};

// Engine::createRenderer with the knobs above.
std::unique_ptr<Renderer> createRendererForTesting(Engine& engine, const Scene& scene,
                                                   const RendererOptions& options,
                                                   const RendererTestingOptions& testing);

}  // namespace unilight::techniques
