// unified — the article's technique. One pass for any N: the vertex shader hands the tangent
// frame to the fragment shader, which takes the normal map's normal to world space and loops
// over every light in the lights buffer. The brute-force reference every other technique matches.
#include "embedded_shaders.h"
#include "techniques/scene_pass.h"

namespace unilight::techniques {

TechniqueInfo describeUnified() {
  return {.name = "unified",
          .description = "the article's unified per-pixel loop over every light in one pass (brute force)",
          .culled = false,
          .create = []() -> std::unique_ptr<LightingTechnique> {
            return std::make_unique<SinglePassTechnique>(shaders::surface_vert, shaders::unified_frag);
          }};
}

}  // namespace unilight::techniques
