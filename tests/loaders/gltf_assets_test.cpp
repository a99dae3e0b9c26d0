// The real scenes in tests/data (see its README for authors and licences): they load with
// the documented triangle counts, their chunks and vertices keep the Scene conventions, and
// computed tangents agree with the file's own on Avocado.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "unilight/loaders.h"

namespace unilight {
namespace {

// Measured with this loader: mean 0.57 deg, max 8.2 deg, handedness agrees on 100% of the 406
// vertices (docs/gltf-loader.md). The bound leaves room for small changes, not for a wrong axis.
constexpr double kAvocadoMeanTangentDegreesBound = 2.0;

std::string assetPath(const char* relative) {
  return (std::filesystem::path(UNILIGHT_ASSETS_DIR) / relative).string();
}

#define REQUIRE_ASSET(path) \
  if (!std::filesystem::exists(path)) GTEST_FAIL() << "test scene not found (tests/data is part of the repository): " << (path)

struct AssetCase {
  const char* path;
  size_t triangles;
};

// The Scene conventions every loaded scene must keep.
void expectWellFormed(const Scene& scene, uint32_t maxTrianglesPerChunk = 4096) {
  ASSERT_GE(scene.textures.size(), 2u);
  EXPECT_TRUE(scene.textures[0].srgb);
  EXPECT_EQ(scene.textures[0].mips[0], (std::vector<uint8_t>{255, 255, 255, 255}));
  EXPECT_FALSE(scene.textures[1].srgb);
  EXPECT_EQ(scene.textures[1].mips[0], (std::vector<uint8_t>{128, 128, 255, 255}));
  for (const Texture& texture : scene.textures) {
    ASSERT_FALSE(texture.mips.empty());
    EXPECT_EQ(texture.mips[0].size(), size_t(texture.width) * texture.height * 4);
    EXPECT_EQ(texture.mips.back().size(), 4u);  // the chain ends at 1x1
  }
  for (const Material& material : scene.materials) {
    EXPECT_LT(material.baseColorTexture, scene.textures.size());
    EXPECT_LT(material.normalTexture, scene.textures.size());
    EXPECT_TRUE(scene.textures[material.baseColorTexture].srgb);
  }
  size_t expectedFirst = 0;
  for (const DrawChunk& draw : scene.draws) {
    EXPECT_EQ(draw.firstIndex, expectedFirst);
    expectedFirst += draw.indexCount;
    EXPECT_LE(draw.indexCount / 3, maxTrianglesPerChunk);
    EXPECT_LT(draw.material, scene.materials.size());
    EXPECT_TRUE(draw.bounds.valid());
  }
  EXPECT_EQ(expectedFirst, scene.indices.size());
  for (uint32_t index : scene.indices) ASSERT_LT(index, scene.vertices.size());
  size_t badFrames = 0;
  for (const Vertex& v : scene.vertices) {
    glm::vec3 t(v.tangent);
    bool ok = std::isfinite(v.position.x) && std::isfinite(v.position.y) && std::isfinite(v.position.z) &&
              std::fabs(glm::length(v.normal) - 1.0f) < 1e-3f && std::fabs(glm::length(t) - 1.0f) < 1e-3f &&
              std::fabs(glm::dot(v.normal, t)) < 1e-3f && std::fabs(v.tangent.w) == 1.0f;
    badFrames += ok ? 0 : 1;
  }
  EXPECT_EQ(badFrames, 0u);
  EXPECT_TRUE(scene.bounds.valid());
}

class GltfAsset : public ::testing::TestWithParam<AssetCase> {};

TEST_P(GltfAsset, LoadsWithTheDocumentedTriangleCount) {
  std::string path = assetPath(GetParam().path);
  REQUIRE_ASSET(path);
  std::vector<std::string> warnings;
  Scene scene = loadGltfScene(path, {.warnings = &warnings});
  EXPECT_EQ(scene.indices.size() / 3, GetParam().triangles);
  expectWellFormed(scene);
  std::printf("  %s: %zu triangles, %zu vertices, %zu draws, %zu materials, %zu textures, camera %s, "
              "%zu lights\n", GetParam().path, scene.indices.size() / 3, scene.vertices.size(),
              scene.draws.size(), scene.materials.size(), scene.textures.size(),
              scene.camera ? "yes" : "no", scene.lights.size());
  for (const std::string& warning : warnings) std::printf("    warning: %s\n", warning.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    SharedAssets, GltfAsset,
    ::testing::Values(AssetCase{"normal-tangent-test/NormalTangentTest.glb", 7774},
                      AssetCase{"avocado/Avocado.gltf", 682},
                      AssetCase{"hotel-room-lotus-carpet/scene.gltf", 99029},
                      AssetCase{"2cylinder-engine/2CylinderEngine.glb", 121496}),
    [](const ::testing::TestParamInfo<AssetCase>& info) {
      std::string name = std::filesystem::path(info.param.path).stem().string();
      std::erase_if(name, [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); });
      return name;
    });

TEST(GltfAssets, EngineInstancesItsMeshesAndHasACamera) {
  std::string path = assetPath("2cylinder-engine/2CylinderEngine.glb");
  REQUIRE_ASSET(path);
  Scene scene = loadGltfScene(path);
  EXPECT_GT(scene.indices.size() / 3, 75730u);  // more than the unique meshes hold
  EXPECT_TRUE(scene.camera.has_value());
  EXPECT_GT(scene.draws.size(), 121496u / 4096);
}

TEST(GltfAssets, NormalTangentTestComputedTangentsAreUnitAndOrthogonal) {
  std::string path = assetPath("normal-tangent-test/NormalTangentTest.glb");
  REQUIRE_ASSET(path);
  Scene scene = loadGltfScene(path);  // the file has no TANGENT: every tangent is computed
  ASSERT_FALSE(scene.vertices.empty());
  double worstLength = 0.0, worstDot = 0.0;
  for (const Vertex& v : scene.vertices) {
    glm::vec3 t(v.tangent);
    ASSERT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z));
    ASSERT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
    worstLength = std::max(worstLength, double(std::fabs(glm::length(t) - 1.0f)));
    worstDot = std::max(worstDot, double(std::fabs(glm::dot(t, v.normal))));
  }
  EXPECT_LT(worstLength, 1e-5);
  EXPECT_LT(worstDot, 1e-5);
}

// Avocado carries its own (MikkTSpace) tangents. Load it twice, with the file's tangents and
// with computed ones: same vertices in the same order, so they compare vertex by vertex.
TEST(GltfAssets, AvocadoComputedTangentsAgreeWithTheFile) {
  std::string path = assetPath("avocado/Avocado.gltf");
  REQUIRE_ASSET(path);
  Scene fromFile = loadGltfScene(path);
  Scene computed = loadGltfScene(path, {.ignoreFileTangents = true});
  ASSERT_EQ(fromFile.vertices.size(), computed.vertices.size());
  double sumDegrees = 0.0, maxDegrees = 0.0;
  size_t sameSign = 0, within10 = 0, negativeInFile = 0;
  const size_t n = fromFile.vertices.size();
  for (size_t i = 0; i < n; ++i) {
    const Vertex& a = fromFile.vertices[i];
    const Vertex& b = computed.vertices[i];
    ASSERT_EQ(a.position, b.position);
    double cosine = std::clamp(double(glm::dot(glm::vec3(a.tangent), glm::vec3(b.tangent))), -1.0, 1.0);
    double degrees = std::acos(cosine) * 180.0 / 3.14159265358979;
    sumDegrees += degrees;
    maxDegrees = std::max(maxDegrees, degrees);
    within10 += degrees < 10.0 ? 1 : 0;
    sameSign += a.tangent.w == b.tangent.w ? 1 : 0;
    negativeInFile += a.tangent.w < 0.0f ? 1 : 0;
  }
  double meanDegrees = sumDegrees / double(n);
  double signAgreement = double(sameSign) / double(n);
  std::printf("  Avocado, %zu vertices: tangent angle file vs computed mean %.3f deg, max %.3f deg, "
              "%.1f%% under 10 deg; handedness agrees on %.1f%% (file: %zu of w = -1)\n", n, meanDegrees,
              maxDegrees, 100.0 * double(within10) / double(n), 100.0 * signAgreement, negativeInFile);
  EXPECT_GE(signAgreement, 0.95);
  EXPECT_LT(meanDegrees, kAvocadoMeanTangentDegreesBound);
}

}  // namespace
}  // namespace unilight
