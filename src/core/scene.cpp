#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "unilight/error.h"
#include "unilight/scene.h"
#include "core/random.h"

namespace unilight {

void Scene::validate() const {
  auto fail = [&](const std::string& what) {
    throw Error(ErrorKind::InvalidArgument, fmt::format("scene '{}': {}", name, what));
  };
  if (draws.empty()) fail("has nothing to draw");
  if (textures.size() < 2) fail("needs textures 0 (white) and 1 (flat normal)");
  for (size_t i = 0; i < vertices.size(); ++i) {
    const glm::vec3& p = vertices[i].position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      fail(fmt::format("vertex {} position is not finite", i));
  }
  for (size_t i = 0; i < indices.size(); ++i)
    if (indices[i] >= vertices.size())
      fail(fmt::format("index {} is {}, past the {} vertices", i, indices[i], vertices.size()));
  for (size_t i = 0; i < draws.size(); ++i) {
    const DrawChunk& d = draws[i];
    if (uint64_t(d.firstIndex) + d.indexCount > indices.size() || d.indexCount % 3 != 0)
      fail(fmt::format("draw {} index range is out of bounds", i));
    if (d.material >= materials.size()) fail(fmt::format("draw {} material out of range", i));
  }
  for (size_t i = 0; i < materials.size(); ++i) {
    const Material& m = materials[i];
    for (uint32_t t : {m.baseColorTexture, m.normalTexture, m.metallicRoughnessTexture, m.occlusionTexture,
                       m.emissiveTexture})
      if (t >= textures.size()) fail(fmt::format("material {} references texture {}, past the {} textures", i, t,
                                                 textures.size()));
    const bool finite = std::isfinite(m.metallicFactor) && std::isfinite(m.roughnessFactor) &&
                        std::isfinite(m.occlusionStrength) && std::isfinite(m.alphaCutoff) &&
                        std::isfinite(m.emissiveFactor.x) && std::isfinite(m.emissiveFactor.y) &&
                        std::isfinite(m.emissiveFactor.z);
    if (!finite || m.metallicFactor < 0.0f || m.metallicFactor > 1.0f || m.roughnessFactor < 0.0f ||
        m.roughnessFactor > 1.0f || m.occlusionStrength < 0.0f || m.occlusionStrength > 1.0f ||
        m.emissiveFactor.x < 0.0f || m.emissiveFactor.y < 0.0f || m.emissiveFactor.z < 0.0f)
      fail(fmt::format("material {} has a factor outside its range (metallic, roughness, occlusion strength in "
                       "[0, 1], emissive >= 0, all finite)", i));
  }
  for (size_t i = 0; i < textures.size(); ++i) {
    const Texture& t = textures[i];
    if (t.width == 0 || t.height == 0 || t.mips.empty() ||
        t.mips[0].size() != size_t(t.width) * t.height * 4)
      fail(fmt::format("texture {} has no valid level 0", i));
  }
  if (!bounds.valid()) fail("has invalid bounds");
}

Camera frameBounds(const Aabb& bounds) {
  Camera cam;
  glm::vec3 c = bounds.center(), e = bounds.extent();
  float radius = std::max(0.5f * glm::length(e), 1e-3f);
  cam.fovYDegrees = 60.0f;
  float dist = radius / std::sin(glm::radians(cam.fovYDegrees * 0.5f));
  cam.target = c;
  cam.position = c + glm::normalize(glm::vec3(0.6f, 0.45f, 1.0f)) * dist;
  cam.nearPlane = std::max(dist - radius, dist * 0.001f) * 0.5f;
  cam.farPlane = (dist + radius) * 1.5f;
  return cam;
}

namespace {

// The nearest hit of the ray origin + t dir (0 < t < maxT) on any triangle, and whether that
// triangle faces the origin (its counter-clockwise front side); Moller-Trumbore.
struct RayHit {
  float t;
  bool facesOrigin;
};
std::optional<RayHit> nearestHit(const Scene& scene, glm::vec3 origin, glm::vec3 dir, float maxT) {
  std::optional<RayHit> best;
  for (const DrawChunk& d : scene.draws)
    for (uint32_t k = d.firstIndex; k + 2 < d.firstIndex + d.indexCount; k += 3) {
      const glm::vec3 a = scene.vertices[scene.indices[k]].position;
      const glm::vec3 e1 = scene.vertices[scene.indices[k + 1]].position - a;
      const glm::vec3 e2 = scene.vertices[scene.indices[k + 2]].position - a;
      const glm::vec3 p = glm::cross(dir, e2);
      const float det = glm::dot(e1, p);
      if (std::fabs(det) < 1e-12f) continue;
      const float inv = 1.0f / det;
      const glm::vec3 s = origin - a;
      const float u = glm::dot(s, p) * inv;
      if (u < 0.0f || u > 1.0f) continue;
      const glm::vec3 q = glm::cross(s, e1);
      const float v = glm::dot(dir, q) * inv;
      if (v < 0.0f || u + v > 1.0f) continue;
      const float t = glm::dot(e2, q) * inv;
      if (t <= 0.0f || t >= maxT || (best && t >= best->t)) continue;
      best = RayHit{t, glm::dot(glm::cross(e1, e2), dir) < 0.0f};
    }
  return best;
}

// Rays from the centre of the bounds along the 26 directions of a cube's faces, edges and
// corners: a room with walls, floor and roof faces the centre from nearly all of them (80% or
// more); an object seen from outside (its centre behind its own back faces) or an open set does not.
bool enclosesCentre(const Scene& scene) {
  const glm::vec3 centre = scene.bounds.center();
  const float reach = 2.0f * std::max(glm::length(scene.bounds.extent()), 1e-3f);
  int facing = 0, rays = 0;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        ++rays;
        auto hit = nearestHit(scene, centre, glm::normalize(glm::vec3(x, y, z)), reach);
        facing += hit && hit->facesOrigin;
      }
  return facing * 10 >= rays * 8;
}

}  // namespace

Camera defaultCamera(const Scene& scene) {
  if (scene.camera) return *scene.camera;
  const Aabb& b = scene.bounds;
  const glm::vec3 centre = b.center();
  const float radius = std::max(0.5f * glm::length(b.extent()), 1e-3f);
  Camera cam;
  cam.fovYDegrees = 60.0f;
  // Three-quarter view from above: 45 degrees around, about 30 degrees up.
  const glm::vec3 dir = glm::normalize(glm::vec3(0.7f, 0.57f, 0.7f));
  // As close as the box's 8 corners allow inside the vertical field of view (and a square one, so
  // any landscape aspect holds them): a flat panel or a long object fills the frame instead of the
  // bounding sphere, which left NormalTangentTest at a sixth of the frame's width.
  const glm::vec3 right = glm::normalize(glm::cross(-dir, glm::vec3(0.0f, 1.0f, 0.0f)));
  const glm::vec3 up = glm::cross(right, -dir);
  const float tanHalf = std::tan(glm::radians(cam.fovYDegrees * 0.5f));
  float dist = 0.0f;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 corner((k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y, (k & 4) ? b.max.z : b.min.z);
    const glm::vec3 q = corner - centre;
    dist = std::max(dist, glm::dot(q, dir) + std::max(std::fabs(glm::dot(q, right)), std::fabs(glm::dot(q, up))) / tanHalf);
  }
  dist = std::max(dist * 1.05f, 1e-3f);  // a margin
  cam.target = centre;
  cam.position = centre + dir * dist;
  cam.nearPlane = std::max(dist - radius, dist * 0.001f) * 0.5f;
  cam.farPlane = 0.0f;  // fitted to the bounds

  if (!enclosesCentre(scene)) return cam;
  // Inside: on the same line, short of the first surface that faces the centre.
  auto hit = nearestHit(scene, centre, dir, 4.0f * radius);
  float inside = hit ? hit->t * 0.8f : radius * 0.5f;
  cam.position = centre + dir * inside;
  cam.fovYDegrees = 75.0f;  // a wider view, as inside a room
  cam.nearPlane = std::max(inside * 0.01f, 1e-4f);
  return cam;
}

LightSet placeLightsOnSurfaces(const ProceduralLightOptions& o, const Scene& scene) {
  // Checks the options as LightSet::procedural does (and throws the same errors).
  LightSet::procedural({.count = 0, .seed = o.seed, .intensity = o.intensity, .radius = o.radius},
                       scene.bounds.min, scene.bounds.max);
  if (o.count > kMaxLights)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("--lights {}: at most {} lights are supported", o.count, kMaxLights));
  std::vector<double> cumulativeArea;  // per triangle, in draw order
  std::vector<uint32_t> firstIndex;
  double total = 0.0;
  for (const DrawChunk& d : scene.draws)
    for (uint32_t k = d.firstIndex; k + 2 < d.firstIndex + d.indexCount; k += 3) {
      const glm::vec3 a = scene.vertices[scene.indices[k]].position;
      const glm::vec3 n = glm::cross(scene.vertices[scene.indices[k + 1]].position - a,
                                     scene.vertices[scene.indices[k + 2]].position - a);
      const double area = 0.5 * double(glm::length(n));
      if (!(area > 0.0)) continue;  // degenerate: no normal to lift along
      total += area;
      cumulativeArea.push_back(total);
      firstIndex.push_back(k);
    }
  if (o.count > 0 && cumulativeArea.empty())
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("scene '{}' has no triangle with an area to place lights on", scene.name));
  core::Random rng(o.seed);
  const float diagonal = glm::length(scene.bounds.extent());
  // With neither a range nor an intensity given, the lights are fitted to the scene: each reaches
  // sqrt(k A / (pi N)), the range at which a surface point is lit by about kSurfaceLightsPerPoint of
  // N lights over a total area A, and falls off as glTF's lights do (inverse square with the
  // specification's window, smooth to zero at the range: a hard cut-off shows as rings once auto
  // exposure brightens the frame). So the picture is the same in a scene modelled in millimetres
  // as in metres, and at 64 lights as at 10,000 (in the hotel room, in millimetres, the seed's
  // inverse-linear lights of intensity 0.375 reached 96 mm and the frame was black).
  constexpr double kSurfaceLightsPerPoint = 8.0;
  const bool fitToScene = !(o.radius > 0.0f) && !(o.intensity > 0.0f) &&
                          o.attenuation == ProceduralLightOptions{}.attenuation;
  const float fittedRange = float(std::min(
      std::sqrt(kSurfaceLightsPerPoint * total / (3.14159265358979 * double(std::max<uint64_t>(o.count, 1)))),
      double(diagonal)));
  const float intensity = o.intensity > 0.0f ? o.intensity : 3.0f / std::sqrt(float(std::max<uint64_t>(o.count, 1)));
  // In a scene that encloses its centre (a room), lights lifted off the outside of its walls
  // would light nothing the camera sees: those are drawn again (a few times at most).
  const bool enclosed = o.count > 0 && enclosesCentre(scene);
  std::vector<PointLight> lights;
  lights.reserve(o.count);
  for (uint64_t i = 0, tries = 0; i < o.count; ++tries) {
    const double pick = double(rng.uniform()) * total;
    size_t tri = std::upper_bound(cumulativeArea.begin(), cumulativeArea.end(), pick) - cumulativeArea.begin();
    tri = std::min(tri, cumulativeArea.size() - 1);
    const uint32_t k = firstIndex[tri];
    const glm::vec3 a = scene.vertices[scene.indices[k]].position;
    const glm::vec3 e1 = scene.vertices[scene.indices[k + 1]].position - a;
    const glm::vec3 e2 = scene.vertices[scene.indices[k + 2]].position - a;
    // Uniform on the triangle: the square-root warp of two uniforms.
    const float r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
    const glm::vec3 onSurface = a + e1 * (r1 * (1.0f - r2)) + e2 * (r1 * r2);
    const float lift = rng.uniform();
    float height = (0.03f + 0.07f * lift) * diagonal;
    if (fitToScene) height = std::min(height, (0.3f + 0.3f * lift) * fittedRange);  // inside its own reach
    PointLight l;
    l.position = onSurface + glm::normalize(glm::cross(e1, e2)) * height;
    const bool outside = glm::any(glm::lessThan(l.position, scene.bounds.min)) ||
                         glm::any(glm::greaterThan(l.position, scene.bounds.max));
    if (enclosed && outside && tries < 16 * o.count) continue;
    ++i;
    float hue = rng.uniform();
    l.color = glm::mix(glm::vec3(1.0f), glm::clamp(glm::vec3(std::fabs(hue * 6.0f - 3.0f) - 1.0f,
                                                             2.0f - std::fabs(hue * 6.0f - 2.0f),
                                                             2.0f - std::fabs(hue * 6.0f - 4.0f)),
                                                   0.0f, 1.0f),
                       0.65f);
    l.attenuation = o.attenuation;
    l.range = o.radius;
    l.intensity = intensity;
    if (fitToScene) {
      l.falloff = LightFalloff::InverseSquareWindow;
      l.range = fittedRange;
      // About 1 in linear light where ~8 lights at ~0.6 of their range overlap (exposure 1 shows it).
      l.intensity = 0.08f * fittedRange * fittedRange;
    }
    if (o.animate) {
      l.motion.orbitRadius = rng.uniform(0.2f, 0.6f) * height;
      l.motion.orbitSpeed = rng.uniform(0.3f, 1.2f) * (rng.uniform() < 0.5f ? -1.0f : 1.0f);
      l.motion.orbitPhase = rng.uniform(0.0f, 6.2831853f);
      l.motion.bobHeight = rng.uniform(0.0f, 0.3f) * height;
      l.motion.bobSpeed = rng.uniform(0.5f, 2.0f);
      l.motion.bobPhase = rng.uniform(0.0f, 6.2831853f);
    }
    lights.push_back(l);
  }
  return LightSet(std::move(lights));
}

}  // namespace unilight
