// computeTangents on its own: the handedness convention, seams, degenerate UVs, no UVs.
#include <cmath>

#include <gtest/gtest.h>

#include "core/loaders/tangents.h"

namespace unilight::loaders {
namespace {

TEST(Tangents, QuadWithUprightTexture) {
  // Seen from +Z: u grows to the right (+X), v grows downwards (-Y), as glTF's top-left origin.
  const glm::vec3 positions[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const glm::vec3 normals[] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const glm::vec2 uvs[] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  const uint32_t triangles[] = {0, 1, 2, 0, 2, 3};
  glm::vec4 tangents[4];
  computeTangents(positions, normals, uvs, triangles, tangents);
  for (const glm::vec4& t : tangents) {
    EXPECT_NEAR(t.x, 1.0f, 1e-6f);
    EXPECT_NEAR(t.y, 0.0f, 1e-6f);
    EXPECT_NEAR(t.z, 0.0f, 1e-6f);
    EXPECT_EQ(t.w, 1.0f);  // B = cross(N, T) = +Y, up in the image
  }
}

TEST(Tangents, MirroredUvsFlipTheHandedness) {
  const glm::vec3 positions[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const glm::vec3 normals[] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const glm::vec2 uvs[] = {{1, 1}, {0, 1}, {0, 0}, {1, 0}};  // mirrored left-right
  const uint32_t triangles[] = {0, 1, 2, 0, 2, 3};
  glm::vec4 tangents[4];
  computeTangents(positions, normals, uvs, triangles, tangents);
  for (const glm::vec4& t : tangents) {
    EXPECT_NEAR(t.x, -1.0f, 1e-6f);
    EXPECT_EQ(t.w, -1.0f);  // B = -cross(N, T) = +Y: still up in the image
  }
}

TEST(Tangents, GramSchmidtAgainstACurvedNormal) {
  const glm::vec3 positions[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const glm::vec3 normals[] = {glm::normalize(glm::vec3(0.5f, 0, 1)), {0, 0, 1}, {0, 0, 1}};
  const glm::vec2 uvs[] = {{0, 1}, {1, 1}, {0, 0}};
  const uint32_t triangles[] = {0, 1, 2};
  glm::vec4 tangents[3];
  computeTangents(positions, normals, uvs, triangles, tangents);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(glm::length(glm::vec3(tangents[i])), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::vec3(tangents[i]), normals[i]), 0.0f, 1e-6f);
  }
}

TEST(Tangents, DegenerateOrMissingUvsGiveAPerpendicular) {
  const glm::vec3 positions[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const glm::vec3 normals[] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const glm::vec2 sameUv[] = {{0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}};
  const uint32_t triangles[] = {0, 1, 2};
  for (std::span<const glm::vec2> uvs : {std::span<const glm::vec2>(sameUv), std::span<const glm::vec2>()}) {
    glm::vec4 tangents[3];
    computeTangents(positions, normals, uvs, triangles, tangents);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(glm::length(glm::vec3(tangents[i])), 1.0f, 1e-6f);
      EXPECT_NEAR(glm::dot(glm::vec3(tangents[i]), normals[i]), 0.0f, 1e-6f);
      EXPECT_EQ(tangents[i].w, 1.0f);
    }
  }
}

TEST(Tangents, RepairNormalsRebuildsZeroOnes) {
  const glm::vec3 positions[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  glm::vec3 normals[] = {{0, 0, 0}, {0, 0, 2}, {0, 0, 0}};
  const uint32_t triangles[] = {0, 1, 2};
  repairNormals(positions, triangles, normals);
  for (const glm::vec3& n : normals) {
    EXPECT_NEAR(n.z, 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
  }
}

}  // namespace
}  // namespace unilight::loaders
