// vertex — per-vertex lighting, the article's starting point. The vertex shader loops over every
// light with the vertex normal; the fragment shader multiplies the interpolated light by the
// albedo. Cheap per pixel, but a light near the middle of a large triangle is simply missed.
#include "embedded_shaders.h"
#include "techniques/scene_pass.h"

namespace unilight::techniques {

TechniqueInfo describeVertex() {
  return {.name = "vertex",
          .description = "per-vertex lighting: the vertex shader loops over all lights",
          .culled = false,
          .create = []() -> std::unique_ptr<LightingTechnique> {
            return std::make_unique<SinglePassTechnique>(shaders::vertex_vert, shaders::vertex_frag);
          }};
}

}  // namespace unilight::techniques
