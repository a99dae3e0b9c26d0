#include "core/loaders/tangents.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace unilight::loaders {

namespace {

// The angle between edges u and v at a triangle corner; 0 for a degenerate corner.
float cornerAngle(glm::vec3 u, glm::vec3 v) {
  float lu = glm::length(u), lv = glm::length(v);
  if (!(lu > 0.0f) || !(lv > 0.0f)) return 0.0f;
  return std::acos(std::clamp(glm::dot(u, v) / (lu * lv), -1.0f, 1.0f));
}

}  // namespace

glm::vec3 anyPerpendicular(glm::vec3 n) {
  glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, n));
}

void computeTangents(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                     std::span<const glm::vec2> uvs, std::span<const uint32_t> triangles,
                     std::span<glm::vec4> tangents) {
  const size_t vertexCount = positions.size();
  std::vector<glm::vec3> uSum(vertexCount, glm::vec3(0.0f));  // accumulated dP/du
  std::vector<glm::vec3> vSum(vertexCount, glm::vec3(0.0f));  // accumulated dP/dv
  if (!uvs.empty()) {
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
      const uint32_t corner[3] = {triangles[t], triangles[t + 1], triangles[t + 2]};
      glm::vec3 p0 = positions[corner[0]], p1 = positions[corner[1]], p2 = positions[corner[2]];
      glm::vec2 t0 = uvs[corner[0]], t1 = uvs[corner[1]], t2 = uvs[corner[2]];
      glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
      glm::vec2 d1 = t1 - t0, d2 = t2 - t0;
      float det = d1.x * d2.y - d2.x * d1.y;
      if (!(std::fabs(det) > 1e-20f)) continue;  // no UV area (or NaN): no direction to learn
      glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
      glm::vec3 dPdv = (e2 * d1.x - e1 * d2.x) / det;
      float lu = glm::length(dPdu), lv = glm::length(dPdv);
      if (!(lu > 0.0f) || !std::isfinite(lu)) continue;
      dPdu /= lu;
      dPdv = lv > 0.0f && std::isfinite(lv) ? dPdv / lv : glm::vec3(0.0f);
      const float angles[3] = {cornerAngle(p1 - p0, p2 - p0), cornerAngle(p2 - p1, p0 - p1),
                               cornerAngle(p0 - p2, p1 - p2)};
      for (int k = 0; k < 3; ++k) {
        uSum[corner[k]] += angles[k] * dPdu;
        vSum[corner[k]] += angles[k] * dPdv;
      }
    }
  }
  for (size_t v = 0; v < vertexCount; ++v) {
    glm::vec3 n = normals[v];
    glm::vec3 t = uSum[v] - n * glm::dot(n, uSum[v]);
    float length = glm::length(t);
    if (!(length > 1e-6f * std::max(glm::length(uSum[v]), 1e-30f)) || !std::isfinite(length)) {
      tangents[v] = glm::vec4(anyPerpendicular(n), 1.0f);
      continue;
    }
    t /= length;
    // B = w * cross(N, T) must point along -dP/dv (image up; glTF's v grows downwards).
    float w = glm::dot(glm::cross(n, t), vSum[v]) > 0.0f ? -1.0f : 1.0f;
    tangents[v] = glm::vec4(t, w);
  }
}

void repairNormals(std::span<const glm::vec3> positions, std::span<const uint32_t> triangles,
                   std::span<glm::vec3> normals) {
  std::vector<size_t> broken;
  for (size_t v = 0; v < normals.size(); ++v) {
    float length = glm::length(normals[v]);
    if (length > 1e-12f && std::isfinite(length)) normals[v] /= length;
    else broken.push_back(v);
  }
  if (broken.empty()) return;
  std::vector<glm::vec3> sum(normals.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    glm::vec3 p0 = positions[triangles[t]], p1 = positions[triangles[t + 1]],
              p2 = positions[triangles[t + 2]];
    glm::vec3 areaNormal = glm::cross(p1 - p0, p2 - p0);  // length: twice the area
    for (int k = 0; k < 3; ++k) sum[triangles[t + size_t(k)]] += areaNormal;
  }
  for (size_t v : broken) {
    float length = glm::length(sum[v]);
    normals[v] = length > 0.0f && std::isfinite(length) ? sum[v] / length : glm::vec3(0, 0, 1);
  }
}

}  // namespace unilight::loaders
