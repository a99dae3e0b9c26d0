// visibility-compute — the visibility technique with the raster in compute too: one invocation per
// triangle clips and snaps it and appends its 16x16-pixel blocks (raster_setup.comp), one
// workgroup per block tests its pixels with exact integer edge functions and keeps the nearest
// (depth << 32 | triangle + 1) with a 64-bit atomicMax (raster_blocks.comp). Tile depth for the
// culler comes from that 64-bit buffer; culling, the surface rebuild and lighting are visibility's
// (../visibility/visibility.cpp). No pass of the frame runs on the graphics units (but the forward
// pass of alphaMode BLEND surfaces, in a scene that has them). Needs
// shaderInt64 and shaderBufferInt64Atomics (Engine::unsupportedReason).
#include "techniques/visibility/visibility_technique.h"

namespace unilight::techniques {

TechniqueInfo describeVisibilityCompute() {
  return {.name = "visibility-compute",
          .description = "visibility, with the raster in compute too (exact integer edge functions, "
                         "64-bit atomics): no pass on the graphics units",
          .culled = true,
          .create = []() -> std::unique_ptr<LightingTechnique> {
            return createVisibilityBufferTechnique(true);
          }};
}

}  // namespace unilight::techniques
