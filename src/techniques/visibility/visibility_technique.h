// The visibility technique's frame, shared with visibility-compute, which swaps its raster for the
// compute rasterizer (visibility_compute/visibility_compute.cpp): culling, shading pass and
// surface rebuild are the same code.
#pragma once

#include <memory>

#include "techniques/technique.h"

namespace unilight::techniques {

// computeRaster: rasterize the visibility buffer in compute (64-bit atomics) instead of with the
// graphics pipeline.
std::unique_ptr<LightingTechnique> createVisibilityBufferTechnique(bool computeRaster);

// scene_textures.glsl's kSceneTextures for the pipelines that sample the scene's texture array:
// the slots this scene fills (its creator has checked that they fit UL_VIS_MAX_TEXTURES).
inline gpu::SpecializationValue sceneTexturesSpecialization(const RenderContext& ctx) {
  return {UL_SPEC_SCENE_TEXTURES, uint32_t(ctx.textures->size())};
}

}  // namespace unilight::techniques
