// CPU light culling: the per-chunk culling of unified-culled, and the reference the tests hold
// the GPU's tile and cluster lists against. Same conservative tests, in double precision.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "shared_types.h"
#include "unilight/scene.h"

namespace unilight::core {

// Does the sphere (centre, radius) touch the box? (Closest point of the box within the radius.)
bool sphereTouchesBox(glm::vec3 centre, float radius, const Aabb& box);

// Appends, in light order, the indices of lights whose range sphere touches the box.
void appendLightsTouchingBox(const Aabb& box, const gpu_shared::GpuPointLight* lights, uint32_t count,
                             std::vector<uint32_t>& out);

// ---- Reference for the GPU's tile and cluster light lists (shaders/common/culling.glsl) ------
// The GPU grows each light's sphere a little and tests it against a box that contains each tile's
// or cluster's sub-frustum. This reference, in double precision from the same inputs, answers
// the exact question too, so a test can hold every GPU list between the two: it must contain
// every light whose exact sphere touches the region the list's pixels lie in, and nothing whose
// sphere misses the box the GPU culls against.

// A light's culling sphere in view space, as uploaded (not grown): a point light's range sphere, a
// spot's cone bound, a directional light's unreachable point (core/gpu_light.h).
struct ViewSphere {
  glm::dvec3 centre{0.0};
  double radius = 0.0;
};
ViewSphere viewSphereOf(const gpu_shared::FrameUniforms& frame, const gpu_shared::GpuPointLight& light);

// Does the light (as uploaded) light world point P, by more than `shrink` (relative)? Point: P
// within its range; spot: within its range and its outer cone (the exact cone, not its sphere);
// directional: false, as no list holds it (every pixel adds it outside the lists).
bool lightReachesPoint(const gpu_shared::GpuPointLight& light, glm::dvec3 P, double shrink);

// How far inside the light's reach world point P lies, as bench's exact count asks it
// (src/lights/exact_light_count.comp, point_light.h's sampleLight): > 0 where the light adds to P,
// < 0 where it cannot. Point: (range - d) / range; spot: the smaller of that and cos(angle to its
// axis) - cos(outer angle); directional: +infinity (it reaches every point). A light at P itself
// (d = 0) gives -1. |margin| below about 1e-4 is within float rounding of the GPU's answer.
double exactReachMargin(const gpu_shared::GpuPointLight& light, glm::dvec3 P);

// The view-space position of a pixel centre with reverse-Z depth value `depth` (culling.glsl's
// viewPositionFromDepth); its positive view depth is -z.
glm::dvec3 viewPositionFromDepth(const gpu_shared::FrameUniforms& frame, glm::dvec2 pixelCentre, double depth);

// The part of the view frustum behind the screen rectangle [p0, p1] (pixels) between positive
// view depths z0 <= z1: at depth z its cross-section is the rectangle [rayMin, rayMax] * z
// (view-space x, y; the camera looks down -z).
struct SubFrustum {
  glm::dvec2 rayMin{0.0}, rayMax{0.0};
  double z0 = 0.0, z1 = 0.0;
};
SubFrustum subFrustumOf(const gpu_shared::FrameUniforms& frame, glm::dvec2 p0, glm::dvec2 p1, double z0, double z1);

// Exact squared distance from a view-space point to the sub-frustum (0 inside).
double distanceSquared(const SubFrustum& region, glm::dvec3 point);

// The view-space box that contains the sub-frustum, as culling.glsl's tileBox builds it.
struct ViewBox {
  glm::dvec3 lo{0.0}, hi{0.0};
};
ViewBox boundingBoxOf(const SubFrustum& region);
double distanceSquared(const ViewBox& box, glm::dvec3 point);

// 2.5D culling (culling.glsl's depthBinOf / depthMaskOfRange): UL_DEPTH_MASK_BINS bins over a
// tile's [zMin, zMax], and the depth interval bin `bin` covers, clipped to [zMin, zMax].
uint32_t depthBinOf(double z, double zMin, double zMax);
uint32_t depthMaskOfRange(double z0, double z1, double zMin, double zMax);
glm::dvec2 depthBinRange(uint32_t bin, double zMin, double zMax);

// Clustered shading's exponential slices: the slice of a view depth as a real number (its
// integer part, clamped to the slices, is light_lists.glsl's sliceOfDepth), and the depth where
// a slice begins by that formula.
double clusterSliceCoordinate(const gpu_shared::FrameUniforms& frame, double viewDepth);
uint32_t clusterSliceOfDepth(const gpu_shared::FrameUniforms& frame, double viewDepth);
double clusterSliceStart(const gpu_shared::FrameUniforms& frame, uint32_t slice);

// One tile's or cluster's reference list, in light order. required: lights whose exact sphere,
// shrunk by requiredShrink (relative), touches the region its pixels can lie in (tiles: the
// sub-frustum over the depth bins the 2.5D mask marks; clusters: the sub-frustum over the
// slice's depths within [near, far]). allowed: lights whose sphere, grown as the options say,
// touches the box the GPU tests (tiles: and the grown depth range meets the mask).
struct ReferenceLightList {
  std::vector<uint32_t> required, allowed;
};
struct ReferenceCullOptions {
  double requiredShrink = 1e-4;  // absorbs float rounding of the GPU's inputs
  // allowed radius = r * allowedScale + |view z| * allowedDepthScale + allowedMetres: above the
  // GPU's growth (cullingSphere: r * 1.001 + 1e-4 |z| + 1e-5) with room for float rounding.
  double allowedScale = 1.01, allowedDepthScale = 2e-4, allowedMetres = 1e-3;
};

// The reference lists of every tile or cluster of frame.cullGrid (x, y tiles, z slices, w tile
// size), indexed (slice * tilesY + y) * tilesX + x. tileDepth non-empty: tiles bounded by the
// GPU's depth bounds and masks (one per tile; min > max: an empty tile, empty lists); empty:
// clusters over frame.clusterDepth's slices.
std::vector<ReferenceLightList> referenceLightLists(const gpu_shared::FrameUniforms& frame,
                                                    std::span<const gpu_shared::GpuPointLight> lights,
                                                    std::span<const gpu_shared::TileDepth> tileDepth,
                                                    const ReferenceCullOptions& options = {});

}  // namespace unilight::core
