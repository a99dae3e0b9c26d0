// dummy — a scratch technique proving the one-line registration: the unified loop's shaders again.
#include "embedded_shaders.h"
#include "techniques/scene_pass.h"

namespace unilight::techniques {

TechniqueInfo describeDummy() {
  return {.name = "dummy",
          .description = "scratch: the unified loop again, to count the files a new technique touches",
          .culled = false,
          .create = []() -> std::unique_ptr<LightingTechnique> {
            return std::make_unique<SinglePassTechnique>(shaders::surface_vert, shaders::unified_frag);
          }};
}

}  // namespace unilight::techniques
