// How a shading pass that loops over tile lists with shaders/common/tile_light_loop.glsl is
// specialized: the way a light reaches the tile's pixels (the file's opening comment says why CPU
// devices take subgroup lanes) and whether specular is fixed for the pipeline.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "gpu/device.h"
#include "gpu/pipeline.h"
#include "shared_types.h"

namespace unilight::techniques {

struct TileShading {
  int32_t lanes = -1;     // -1: the device's pick (subgroup lanes on CPU devices, shared memory elsewhere),
                          // 0: shared memory, n: n subgroup lanes (at most UL_MAX_SHADE_LANES)
  int32_t specular = -1;  // the shading model, fixed for the pipeline: 0 Lambert, 1 Blinn-Phong, 3 PBR;
                          // -1: the frame's (FrameUniforms.flags.y)
  int32_t subgroupSkip = -1;  // 1: each subgroup skips the lights that miss its points' box, 0: it
                              // walks every list light; -1: the device's pick (CPU devices skip:
                              // docs/benchmarks.md, 2026-12-15, measured on lavapipe and the H200)

  // The UL_SPEC_SHADE_LANES, UL_SPEC_SPECULAR and UL_SPEC_SUBGROUP_SKIP values for device.
  std::vector<gpu::SpecializationValue> specialization(const gpu::Device& device) const {
    uint32_t n = lanes >= 0 ? uint32_t(lanes) : device.isCpu() ? device.subgroupSize() : 0u;
    uint32_t skip = subgroupSkip >= 0 ? uint32_t(subgroupSkip != 0) : device.isCpu() ? 1u : 0u;
    return {{UL_SPEC_SHADE_LANES, std::min<uint32_t>(n, UL_MAX_SHADE_LANES)},
            {UL_SPEC_SPECULAR, specular >= 0 ? uint32_t(specular) : 2u},
            {UL_SPEC_SUBGROUP_SKIP, skip}};
  }
};

}  // namespace unilight::techniques
