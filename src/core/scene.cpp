#include <cmath>

#include <fmt/format.h>

#include "unilight/error.h"
#include "unilight/scene.h"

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

}  // namespace unilight
