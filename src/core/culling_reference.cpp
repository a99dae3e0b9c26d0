#include "core/culling_reference.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace unilight::core {

bool sphereTouchesBox(glm::vec3 centre, float radius, const Aabb& box) {
  glm::dvec3 c(centre);
  glm::dvec3 q = glm::clamp(c, glm::dvec3(box.min), glm::dvec3(box.max)) - c;
  double r = double(radius);
  return glm::dot(q, q) < r * r;
}

void appendLightsTouchingBox(const Aabb& box, const gpu_shared::GpuPointLight* lights, uint32_t count,
                             std::vector<uint32_t>& out) {
  for (uint32_t i = 0; i < count; ++i) {
    const glm::vec4& pr = lights[i].positionRange;
    if (sphereTouchesBox(glm::vec3(pr), pr.w, box)) out.push_back(i);
  }
}

namespace {

namespace gs = gpu_shared;

// culling.glsl's viewRayAt: the view-space ray through a pixel position, scaled to depth 1.
glm::dvec3 viewRayAt(const gs::FrameUniforms& frame, glm::dvec2 pixel) {
  const glm::dvec2 ndc = pixel * glm::dvec2(frame.viewport.z, frame.viewport.w) * 2.0 - 1.0;
  const glm::dvec4 v = glm::dmat4(frame.viewFromClip) * glm::dvec4(ndc, 0.5, 1.0);
  const glm::dvec3 p = glm::dvec3(v) / v.w;
  return p / -p.z;
}

// Distance from v to the interval [lo, hi] (0 inside).
double outside(double v, double lo, double hi) { return v < lo ? lo - v : (v > hi ? v - hi : 0.0); }

}  // namespace

ViewSphere viewSphereOf(const gs::FrameUniforms& frame, const gs::GpuPointLight& light) {
  const glm::dvec4 c = glm::dmat4(frame.viewFromWorld) * glm::dvec4(glm::dvec3(light.positionRange), 1.0);
  return {glm::dvec3(c), double(light.positionRange.w)};
}

bool lightReachesPoint(const gs::GpuPointLight& l, glm::dvec3 P, double shrink) {
  const glm::dvec3 axis(l.direction);
  glm::dvec3 position(l.positionRange);
  double range = l.positionRange.w;
  switch (l.kind.x) {
    case UL_LIGHT_DIRECTIONAL:
      return false;
    case UL_LIGHT_SPOT:
      position -= axis * double(l.cone.w);  // point_light.h's lightPosition
      range = l.cone.z;
      break;
    default:
      break;
  }
  const glm::dvec3 toP = P - position;
  const double d = glm::length(toP), reach = range * (1.0 - shrink);
  if (!(d < reach)) return false;
  if (l.kind.x != UL_LIGHT_SPOT) return true;
  // The cone factor's zero: cos(angle) * scale + offset = 0, so cos(outer) = -offset / scale.
  const double cosOuter = -double(l.cone.y) / double(l.cone.x);
  return d > 0.0 && glm::dot(axis, toP) / d > cosOuter + shrink;
}

double exactReachMargin(const gs::GpuPointLight& l, glm::dvec3 P) {
  if (l.kind.x == UL_LIGHT_DIRECTIONAL) return std::numeric_limits<double>::infinity();
  const bool spot = l.kind.x == UL_LIGHT_SPOT;
  const glm::dvec3 axis(l.direction);
  // point_light.h's lightPosition and lightRange.
  const glm::dvec3 position = spot ? glm::dvec3(l.positionRange) - axis * double(l.cone.w) : glm::dvec3(l.positionRange);
  const double range = spot ? double(l.cone.z) : double(l.positionRange.w);
  const glm::dvec3 toP = P - position;
  const double d = glm::length(toP);
  if (!(d > 0.0) || !(range > 0.0)) return -1.0;
  const double inRange = (range - d) / range;
  if (!spot) return inRange;
  // The cone factor clamp(cos * scale + offset, 0, 1) is above 0 where cos > -offset / scale.
  const double cosOuter = -double(l.cone.y) / double(l.cone.x);
  return std::min(inRange, glm::dot(axis, toP) / d - cosOuter);
}

glm::dvec3 viewPositionFromDepth(const gs::FrameUniforms& frame, glm::dvec2 pixelCentre, double depth) {
  const glm::dvec2 ndc = pixelCentre * glm::dvec2(frame.viewport.z, frame.viewport.w) * 2.0 - 1.0;
  const glm::dvec4 v = glm::dmat4(frame.viewFromClip) * glm::dvec4(ndc, depth, 1.0);
  return glm::dvec3(v) / v.w;
}

SubFrustum subFrustumOf(const gs::FrameUniforms& frame, glm::dvec2 p0, glm::dvec2 p1, double z0, double z1) {
  SubFrustum f;
  f.rayMin = glm::dvec2(std::numeric_limits<double>::max());
  f.rayMax = -f.rayMin;
  for (glm::dvec2 corner : {p0, p1, glm::dvec2(p0.x, p1.y), glm::dvec2(p1.x, p0.y)}) {
    const glm::dvec2 ray(viewRayAt(frame, corner));
    f.rayMin = glm::min(f.rayMin, ray);
    f.rayMax = glm::max(f.rayMax, ray);
  }
  f.z0 = z0;
  f.z1 = z1;
  return f;
}

// The squared distance at depth t, g(t) = (t - depth)^2 + outside(x)^2 + outside(y)^2, is convex
// in t and a quadratic between the depths where the point crosses a side plane; its minimum is
// one of the pieces' clamped stationary points.
double distanceSquared(const SubFrustum& f, glm::dvec3 p) {
  assert(f.z0 <= f.z1);
  const double depth = -p.z;
  auto at = [&](double t) {
    const double dx = outside(p.x, f.rayMin.x * t, f.rayMax.x * t);
    const double dy = outside(p.y, f.rayMin.y * t, f.rayMax.y * t);
    return dx * dx + dy * dy + (t - depth) * (t - depth);
  };
  double cuts[6] = {f.z0, f.z1};
  int n = 2;
  for (auto [v, slope] : {std::pair{p.x, f.rayMin.x}, {p.x, f.rayMax.x}, {p.y, f.rayMin.y}, {p.y, f.rayMax.y}})
    if (slope != 0.0 && v / slope > f.z0 && v / slope < f.z1) cuts[n++] = v / slope;
  for (int i = 1; i < n; ++i)  // insertion sort: std::sort of 6 values trips GCC 12's -Warray-bounds
    for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
  double best = std::min(at(f.z0), at(f.z1));
  for (int k = 0; k + 1 < n; ++k) {
    const double a = cuts[k], b = cuts[k + 1], mid = 0.5 * (a + b);
    // g(t) = A t^2 - 2 B t + C on this piece: each active side term is (slope t - v)^2.
    double quadratic = 1.0, linear = depth;
    for (auto [v, lo, hi] : {std::tuple{p.x, f.rayMin.x, f.rayMax.x}, {p.y, f.rayMin.y, f.rayMax.y}}) {
      const double slope = v < lo * mid ? lo : (v > hi * mid ? hi : 0.0);
      quadratic += slope * slope;
      linear += slope * v;
    }
    best = std::min(best, at(std::clamp(linear / quadratic, a, b)));
  }
  return best;
}

ViewBox boundingBoxOf(const SubFrustum& f) {
  const glm::dvec2 lo = glm::min(f.rayMin * f.z0, f.rayMin * f.z1);
  const glm::dvec2 hi = glm::max(f.rayMax * f.z0, f.rayMax * f.z1);
  return {glm::dvec3(lo, -f.z1), glm::dvec3(hi, -f.z0)};
}

double distanceSquared(const ViewBox& box, glm::dvec3 p) {
  const glm::dvec3 q = glm::clamp(p, box.lo, box.hi) - p;
  return glm::dot(q, q);
}

uint32_t depthBinOf(double z, double zMin, double zMax) {
  const double t = (z - zMin) / std::max(zMax - zMin, 1e-6);
  return uint32_t(std::clamp(std::floor(t * UL_DEPTH_MASK_BINS), 0.0, double(UL_DEPTH_MASK_BINS - 1)));
}

uint32_t depthMaskOfRange(double z0, double z1, double zMin, double zMax) {
  const uint32_t b0 = depthBinOf(z0, zMin, zMax), b1 = depthBinOf(z1, zMin, zMax);
  const uint32_t width = b1 - b0 + 1;
  return width >= 32 ? 0xFFFFFFFFu : ((1u << width) - 1u) << b0;
}

glm::dvec2 depthBinRange(uint32_t bin, double zMin, double zMax) {
  const double width = std::max(zMax - zMin, 1e-6) / UL_DEPTH_MASK_BINS;
  const double lo = zMin + bin * width, hi = bin + 1 == UL_DEPTH_MASK_BINS ? zMax : zMin + (bin + 1) * width;
  return {std::clamp(lo, zMin, zMax), std::clamp(hi, zMin, zMax)};
}

double clusterSliceCoordinate(const gs::FrameUniforms& frame, double viewDepth) {
  const double nearPlane = frame.clusterDepth.y;
  return std::log(std::max(viewDepth, nearPlane) / nearPlane) * double(frame.clusterDepth.z);
}

uint32_t clusterSliceOfDepth(const gs::FrameUniforms& frame, double viewDepth) {
  return uint32_t(std::min(std::max(clusterSliceCoordinate(frame, viewDepth), 0.0), double(UL_CLUSTER_SLICES - 1)));
}

double clusterSliceStart(const gs::FrameUniforms& frame, uint32_t slice) {
  return double(frame.clusterDepth.y) * std::exp(double(slice) / double(frame.clusterDepth.z));
}

namespace {

// Where one tile's or cluster's pixels can lie (exact), and what the GPU culls it against.
struct ListRegion {
  std::vector<SubFrustum> occupied;
  ViewBox box;
  uint32_t mask = 0xFFFFFFFFu;  // tiles: the 2.5D mask over [zMin, zMax]
  double zMin = 0.0, zMax = 0.0;
};

ListRegion tileRegion(const gs::FrameUniforms& frame, glm::dvec2 p0, glm::dvec2 p1, const gs::TileDepth& td) {
  ListRegion r;
  r.zMin = std::bit_cast<float>(td.minDepthBits);
  r.zMax = std::bit_cast<float>(td.maxDepthBits);
  if (r.zMin > r.zMax) return r;  // no pixel: nothing occupied
  r.mask = td.depthMask;
  // Each run of set bins is one depth range of the tile's sub-frustum.
  for (uint32_t bin = 0; bin < UL_DEPTH_MASK_BINS; ++bin) {
    if (!(r.mask >> bin & 1u)) continue;
    uint32_t last = bin;
    while (last + 1 < UL_DEPTH_MASK_BINS && (r.mask >> (last + 1) & 1u)) ++last;
    r.occupied.push_back(
        subFrustumOf(frame, p0, p1, depthBinRange(bin, r.zMin, r.zMax).x, depthBinRange(last, r.zMin, r.zMax).y));
    bin = last;
  }
  r.box = boundingBoxOf(subFrustumOf(frame, p0, p1, r.zMin, r.zMax));
  return r;
}

ListRegion clusterRegion(const gs::FrameUniforms& frame, glm::dvec2 p0, glm::dvec2 p1, uint32_t slice) {
  const uint32_t slices = frame.cullGrid.z;
  const double nearPlane = frame.projection.x, farPlane = frame.projection.y;
  ListRegion r;
  // Pixels of slice s lie at depths [start(s), start(s + 1)) within [near, far].
  const double z0 = slice == 0 ? nearPlane : std::max(nearPlane, clusterSliceStart(frame, slice));
  const double z1 = slice + 1 == slices ? farPlane : std::min(farPlane, clusterSliceStart(frame, slice + 1));
  if (z0 <= z1) r.occupied.push_back(subFrustumOf(frame, p0, p1, z0, z1));
  // The GPU's box (cull_lists.comp): sliceNear's exp, from 0 for slice 0 to far * 1.001 for the last.
  auto sliceNear = [&](uint32_t s) { return nearPlane * std::exp(double(s) * double(frame.clusterDepth.x)); };
  const double b0 = slice == 0 ? 0.0 : sliceNear(slice);
  const double b1 = slice + 1 == slices ? farPlane * 1.001 : sliceNear(slice + 1);
  r.box = boundingBoxOf(subFrustumOf(frame, p0, p1, b0, b1));
  return r;
}

}  // namespace

std::vector<ReferenceLightList> referenceLightLists(const gs::FrameUniforms& frame,
                                                    std::span<const gs::GpuPointLight> lights,
                                                    std::span<const gs::TileDepth> tileDepth,
                                                    const ReferenceCullOptions& options) {
  const uint32_t tilesX = frame.cullGrid.x, tilesY = frame.cullGrid.y, slices = frame.cullGrid.z;
  const double tileSize = frame.cullGrid.w;
  const bool tiles = !tileDepth.empty();
  assert(!tiles || (slices == 1 && tileDepth.size() == size_t(tilesX) * tilesY));
  std::vector<ViewSphere> spheres;
  spheres.reserve(lights.size());
  for (const gs::GpuPointLight& l : lights) spheres.push_back(viewSphereOf(frame, l));

  std::vector<ReferenceLightList> out(size_t(tilesX) * tilesY * slices);
  for (uint32_t slice = 0; slice < slices; ++slice)
    for (uint32_t y = 0; y < tilesY; ++y)
      for (uint32_t x = 0; x < tilesX; ++x) {
        const glm::dvec2 p0 = glm::dvec2(x, y) * tileSize;
        const glm::dvec2 p1 = glm::min(p0 + tileSize, glm::dvec2(frame.viewport.x, frame.viewport.y));
        const ListRegion region =
            tiles ? tileRegion(frame, p0, p1, tileDepth[size_t(y) * tilesX + x]) : clusterRegion(frame, p0, p1, slice);
        if (tiles && region.zMin > region.zMax) continue;  // an empty tile: empty lists
        ReferenceLightList& list = out[(size_t(slice) * tilesY + y) * tilesX + x];
        for (uint32_t i = 0; i < uint32_t(spheres.size()); ++i) {
          const ViewSphere& s = spheres[i];
          const double grown = s.radius * options.allowedScale + std::abs(s.centre.z) * options.allowedDepthScale +
                               options.allowedMetres;
          const uint32_t bins =
              tiles ? depthMaskOfRange(-s.centre.z - grown, -s.centre.z + grown, region.zMin, region.zMax)
                    : 0xFFFFFFFFu;
          if (distanceSquared(region.box, s.centre) < grown * grown && (bins & region.mask) != 0)
            list.allowed.push_back(i);
          const double shrunk = s.radius * (1.0 - options.requiredShrink);
          for (const SubFrustum& part : region.occupied)
            if (distanceSquared(part, s.centre) < shrunk * shrunk) {
              list.required.push_back(i);
              break;
            }
        }
      }
  return out;
}

}  // namespace unilight::core
