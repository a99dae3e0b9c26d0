// Pins the C++ view of shaders/common/shared_types.h to the GLSL std140/std430 layouts: a field
// added in the wrong place fails the build, not a frame.
#include <cstddef>

#include "shared_types.h"
#include "unilight/scene.h"

namespace unilight::gpu_shared {
using unilight::Vertex;

static_assert(sizeof(GpuPointLight) == 96);
static_assert(offsetof(GpuPointLight, color) == 16);
static_assert(offsetof(GpuPointLight, attenuation) == 32);
static_assert(sizeof(GpuLightMotion) == 48);
static_assert(offsetof(GpuLightMotion, bob) == 32);
static_assert(sizeof(LightAnimationConstants) == 16);
static_assert(offsetof(GpuPointLight, direction) == 48);
static_assert(offsetof(GpuPointLight, cone) == 64);
static_assert(offsetof(GpuPointLight, kind) == 80);
static_assert(sizeof(GpuLightParams) == 80);
static_assert(offsetof(GpuLightParams, direction) == 32);
static_assert(offsetof(GpuLightParams, cone) == 48);
static_assert(offsetof(GpuLightParams, kind) == 64);
static_assert(UL_MAX_DIRECTIONAL_LIGHTS % 4 == 0, "FrameUniforms packs directional indices four a uvec4");
static_assert(sizeof(RasterTriangle) == 64);
static_assert(offsetof(RasterTriangle, depth) == 32);
static_assert(sizeof(RasterState) == 32);
static_assert(offsetof(RasterState, pieces) == 16);
static_assert(offsetof(GpuLightParams, attenuation) == 16);
static_assert(sizeof(GpuMaterial) == 96);
static_assert(offsetof(GpuMaterial, textures) == 32);
static_assert(offsetof(GpuMaterial, pbr) == 48);
static_assert(offsetof(GpuMaterial, emissive) == 64);
static_assert(offsetof(GpuMaterial, modes) == 80);
static_assert(sizeof(FrameUniforms) == 4 * 64 + 10 * 16 + UL_MAX_DIRECTIONAL_LIGHTS * 4);
static_assert(offsetof(FrameUniforms, directionalLights) == 256 + 10 * 16);
static_assert(offsetof(FrameUniforms, cullCapacity) == 256 + 8 * 16);
static_assert(sizeof(TileDepth) == 16);
static_assert(offsetof(FrameUniforms, viewFromClip) == 2 * 64);
static_assert(offsetof(FrameUniforms, cameraPosition) == 256);
static_assert(offsetof(FrameUniforms, counts) == 256 + 5 * 16);
static_assert(offsetof(FrameUniforms, flags) == 256 + 6 * 16);
static_assert(sizeof(DrawConstants) == 116);  // push constants: within the 128 bytes every device has
static_assert(offsetof(DrawConstants, materialIndex) == 96);
static_assert(sizeof(Vertex) == UL_VERTEX_FLOATS * 4);
static_assert(sizeof(ListState) == 32);
static_assert(sizeof(ResolveConstants) == 48);  // push constants: within the 128 bytes every device has
static_assert(offsetof(ResolveConstants, exposureGrid) == 32);
static_assert(sizeof(ExposureState) == 16);

}  // namespace unilight::gpu_shared
static_assert(UL_COARSE_WORKGROUP >= UL_CULL_WORKGROUP, "ordered_append.glsl sizes its array by the coarse workgroup");
