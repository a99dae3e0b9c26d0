// What a valid glTF becomes: small files made here, one feature each (formats, transforms,
// instancing, mirroring, flat normals, strips, chunks, materials, camera, lights).
#include <cmath>
#include <set>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "expect_error.h"
#include "test_files.h"
#include "unilight/loaders.h"

namespace unilight {
namespace {

using testing::GltfBuilder;
using testing::TempDir;
using Json = nlohmann::json;

constexpr float kEps = 1e-5f;

void expectNear(glm::vec3 actual, glm::vec3 expected, float eps = kEps) {
  EXPECT_NEAR(actual.x, expected.x, eps);
  EXPECT_NEAR(actual.y, expected.y, eps);
  EXPECT_NEAR(actual.z, expected.z, eps);
}

// The normal of triangle t as wound in the index buffer.
glm::vec3 windingNormal(const Scene& scene, size_t t) {
  glm::vec3 p0 = scene.vertices[scene.indices[3 * t]].position;
  glm::vec3 p1 = scene.vertices[scene.indices[3 * t + 1]].position;
  glm::vec3 p2 = scene.vertices[scene.indices[3 * t + 2]].position;
  return glm::normalize(glm::cross(p1 - p0, p2 - p0));
}

glm::vec3 bitangent(const Vertex& v) { return v.tangent.w * glm::cross(v.normal, glm::vec3(v.tangent)); }

TEST(GltfLoader, TriangleAsGltfGlbAndDataUri) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  std::string dataUri = dir.write("embedded.gltf", b.gltfText());
  for (const std::string& path : {b.writeGltf(dir), b.writeGlb(dir), dataUri}) {
    SCOPED_TRACE(path);
    Scene scene = loadGltfScene(path);
    ASSERT_EQ(scene.indices.size(), 3u);
    ASSERT_EQ(scene.vertices.size(), 3u);
    ASSERT_EQ(scene.draws.size(), 1u);
    EXPECT_EQ(scene.draws[0].indexCount, 3u);
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].baseColorTexture, 0u);
    EXPECT_EQ(scene.materials[0].normalTexture, 1u);
    ASSERT_EQ(scene.textures.size(), 2u);
    EXPECT_TRUE(scene.textures[0].srgb);
    EXPECT_EQ(scene.textures[0].mips[0], (std::vector<uint8_t>{255, 255, 255, 255}));
    EXPECT_FALSE(scene.textures[1].srgb);
    EXPECT_EQ(scene.textures[1].mips[0], (std::vector<uint8_t>{128, 128, 255, 255}));
    expectNear(scene.bounds.min, {0, 0, 0});
    expectNear(scene.bounds.max, {1, 1, 0});
    EXPECT_FALSE(scene.camera.has_value());
    EXPECT_TRUE(scene.lights.empty());
  }
}

TEST(GltfLoader, FromMemoryDetectsTheFormat) {
  GltfBuilder b = GltfBuilder::triangle();
  std::vector<uint8_t> glb = b.glbBytes();
  std::string text = b.gltfText();
  std::span<const uint8_t> textBytes(reinterpret_cast<const uint8_t*>(text.data()), text.size());
  EXPECT_EQ(loadGltfSceneFromMemory(glb, "mem.glb", GltfFormat::Detect).indices.size(), 3u);
  EXPECT_EQ(loadGltfSceneFromMemory(textBytes, "mem.gltf", GltfFormat::Detect).indices.size(), 3u);
}

TEST(GltfLoader, ComputedTangentFollowsGltfConvention) {
  // The triangle shows its texture upright from +Z: u grows along +X, v (top-left origin) along
  // -Y. So T = +X and B = w * cross(N, T) must point up the image, +Y.
  TempDir dir;
  Scene scene = loadGltfScene(GltfBuilder::triangle().writeGltf(dir));
  for (const Vertex& v : scene.vertices) {
    expectNear(glm::vec3(v.tangent), {1, 0, 0});
    EXPECT_EQ(v.tangent.w, 1.0f);
    expectNear(bitangent(v), {0, 1, 0});
  }
  // Mirror the texture vertically (v' = 1 - v): the image's up is now -Y, so w flips.
  GltfBuilder flipped;
  const glm::vec3 positions[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const glm::vec3 normals[] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const glm::vec2 uvs[] = {{0, 0}, {1, 0}, {0, 1}};
  const uint32_t indices[] = {0, 1, 2};
  flipped.addRootNode(flipped.addMesh(positions, normals, uvs, indices));
  Scene mirrored = loadGltfScene(flipped.writeGltf(dir, "flipped"));
  for (const Vertex& v : mirrored.vertices) {
    EXPECT_EQ(v.tangent.w, -1.0f);
    expectNear(bitangent(v), {0, -1, 0});
  }
}

TEST(GltfLoader, NodeHierarchyTrsAndMatrix) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  // Parent: translate (10, 0, 0). Child: rotate 90 degrees about Z, scale 2. Vertex (1, 0, 0)
  // -> scaled (2, 0, 0) -> rotated (0, 2, 0) -> translated (10, 2, 0).
  float s = std::sqrt(0.5f);
  b.json["nodes"] = {{{"translation", {10, 0, 0}}, {"children", {1}}},
                     {{"mesh", 0}, {"rotation", {0, 0, s, s}}, {"scale", {2, 2, 2}}}};
  b.json["scenes"][0]["nodes"] = {0};
  Scene scene = loadGltfScene(b.writeGltf(dir, "trs"));
  ASSERT_EQ(scene.vertices.size(), 3u);
  expectNear(scene.vertices[0].position, {10, 0, 0});
  expectNear(scene.vertices[1].position, {10, 2, 0});
  expectNear(scene.vertices[2].position, {8, 0, 0});
  expectNear(scene.vertices[1].normal, {0, 0, 1});
  expectNear(glm::vec3(scene.vertices[1].tangent), {0, 1, 0});  // +X rotated to +Y
  // The same as one column-major matrix.
  b.json["nodes"] = {{{"mesh", 0}, {"matrix", {0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 10, 0, 0, 1}}}};
  Scene fromMatrix = loadGltfScene(b.writeGltf(dir, "matrix"));
  for (size_t i = 0; i < 3; ++i) expectNear(fromMatrix.vertices[i].position, scene.vertices[i].position);
}

TEST(GltfLoader, InstancingCopiesTheMeshPerNode) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.addRootNode(0, {{"translation", {5, 0, 0}}});
  b.addRootNode(0, {{"translation", {0, 0, -5}}});
  Scene scene = loadGltfScene(b.writeGltf(dir));
  EXPECT_EQ(scene.vertices.size(), 9u);
  EXPECT_EQ(scene.indices.size(), 9u);
  expectNear(scene.bounds.min, {0, 0, -5});
  expectNear(scene.bounds.max, {6, 1, 0});
}

TEST(GltfLoader, MirroredNodeFlipsWindingAndTangentSign) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  const float tangents[] = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
  b.json["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = b.addAccessor(tangents, "VEC4", 4);
  b.json["nodes"][0]["scale"] = {-1, 1, 1};
  std::string path = b.writeGltf(dir);
  for (bool ignoreFileTangents : {false, true}) {
    SCOPED_TRACE(ignoreFileTangents ? "computed tangents" : "file tangents");
    Scene scene = loadGltfScene(path, {.ignoreFileTangents = ignoreFileTangents});
    ASSERT_EQ(scene.indices.size(), 3u);
    // Front faces stay front faces: the winding agrees with the vertex normals.
    EXPECT_GT(glm::dot(windingNormal(scene, 0), scene.vertices[scene.indices[0]].normal), 0.99f);
    for (const Vertex& v : scene.vertices) {
      expectNear(v.normal, {0, 0, 1});
      expectNear(glm::vec3(v.tangent), {-1, 0, 0});  // u now grows along -X
      EXPECT_EQ(v.tangent.w, -1.0f);
      expectNear(bitangent(v), {0, 1, 0});  // the image's up is still +Y
    }
  }
}

TEST(GltfLoader, FlatNormalsWhenTheFileHasNone) {
  TempDir dir;
  GltfBuilder b;
  // A quad folded along its diagonal: two faces with different normals.
  const glm::vec3 positions[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}};
  const uint32_t indices[] = {0, 1, 3, 1, 2, 3};
  b.addRootNode(b.addMesh(positions, {}, {}, indices));
  Scene scene = loadGltfScene(b.writeGltf(dir));
  ASSERT_EQ(scene.vertices.size(), 6u);  // one vertex per corner
  for (size_t t = 0; t < 2; ++t)
    for (size_t k = 0; k < 3; ++k)
      expectNear(scene.vertices[scene.indices[3 * t + k]].normal, windingNormal(scene, t));
  EXPECT_LT(glm::dot(windingNormal(scene, 0), windingNormal(scene, 1)), 0.99f);
}

TEST(GltfLoader, StripsAndFansBecomeTriangles) {
  TempDir dir;
  for (int mode : {5, 6}) {
    SCOPED_TRACE(mode == 5 ? "strip" : "fan");
    GltfBuilder b;
    // A strip 0-1-2-3 and a fan around 0 both cover the unit square counter-clockwise from +Z.
    std::vector<glm::vec3> positions = mode == 5 ? std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}
                                                 : std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    b.addRootNode(b.addMesh(positions, {}, {}, {}));
    b.json["meshes"][0]["primitives"][0]["mode"] = mode;
    Scene scene = loadGltfScene(b.writeGltf(dir, mode == 5 ? "strip" : "fan"));
    ASSERT_EQ(scene.indices.size(), 6u);
    for (size_t t = 0; t < 2; ++t) expectNear(windingNormal(scene, t), {0, 0, 1});
  }
}

TEST(GltfLoader, BigPrimitivesSplitIntoCoherentChunks) {
  TempDir dir;
  GltfBuilder b;
  const int n = 100;  // 100 x 100 quads = 20,000 triangles on the unit square
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) positions.push_back({float(x) / n, float(y) / n, 0.0f});
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      uint32_t i = uint32_t(y * (n + 1) + x);
      indices.insert(indices.end(), {i, i + 1, i + uint32_t(n) + 1, i + 1, i + uint32_t(n) + 2, i + uint32_t(n) + 1});
    }
  b.addRootNode(b.addMesh(positions, {}, {}, indices));
  std::string path = b.writeGltf(dir);
  for (uint32_t maxTriangles : {4096u, 1000u}) {
    SCOPED_TRACE(maxTriangles);
    Scene scene = loadGltfScene(path, {.maxTrianglesPerChunk = maxTriangles});
    ASSERT_EQ(scene.indices.size(), indices.size());
    size_t covered = 0;
    float areaSum = 0.0f;
    for (const DrawChunk& draw : scene.draws) {
      EXPECT_EQ(draw.firstIndex, covered);
      covered += draw.indexCount;
      EXPECT_LE(draw.indexCount / 3, maxTriangles);
      EXPECT_GE(draw.indexCount / 3, maxTriangles / 2);
      Aabb tight;
      for (uint32_t i = draw.firstIndex; i < draw.firstIndex + draw.indexCount; ++i)
        tight.extend(scene.vertices[scene.indices[i]].position);
      expectNear(draw.bounds.min, tight.min);
      expectNear(draw.bounds.max, tight.max);
      areaSum += draw.bounds.extent().x * draw.bounds.extent().y;
    }
    EXPECT_EQ(covered, indices.size());
    EXPECT_LT(areaSum, 1.5f);  // compact chunks barely overlap; a bad split would cover ~1 each
  }
}

TEST(GltfLoader, MaterialsAndTextures) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  std::vector<uint8_t> rgba(4 * 4 * 4, 0);
  for (size_t i = 0; i < rgba.size(); i += 4) rgba[i] = 255, rgba[i + 3] = 255;
  dir.write("red.png", testing::makePng(4, 4, rgba));
  dir.write("flat.png", testing::makePng(4, 4, std::vector<uint8_t>(4 * 4 * 4, 200)));
  b.json["images"] = {{{"uri", "red.png"}}, {{"uri", "flat.png"}}, {{"uri", "unused.png"}}};
  b.json["textures"] = {{{"source", 0}}, {{"source", 1}}, {{"source", 0}}};
  b.json["materials"] = {
      {{"name", "painted"},
       {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1, 1}}, {"baseColorTexture", {{"index", 0}}}}},
       {"normalTexture", {{"index", 1}, {"scale", 0.5}}}},
      {{"name", "same image"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 2}}}}}}};
  Json second = b.json["meshes"][0]["primitives"][0];
  b.json["meshes"][0]["primitives"][0]["material"] = 0;
  second["material"] = 1;
  b.json["meshes"][0]["primitives"].push_back(second);
  Scene scene = loadGltfScene(b.writeGltf(dir));
  ASSERT_EQ(scene.materials.size(), 2u);
  const Material& painted = scene.materials[0];
  EXPECT_EQ(painted.name, "painted");
  EXPECT_EQ(painted.baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  EXPECT_EQ(painted.normalScale, 0.5f);
  ASSERT_EQ(scene.textures.size(), 4u);  // white, flat normal, red.png, flat.png (unused.png never read)
  const Texture& color = scene.textures[painted.baseColorTexture];
  EXPECT_TRUE(color.srgb);
  EXPECT_EQ(color.width, 4u);
  EXPECT_EQ(color.mips.size(), 3u);  // 4x4, 2x2, 1x1
  EXPECT_EQ(color.mips[2], (std::vector<uint8_t>{255, 0, 0, 255}));
  EXPECT_FALSE(scene.textures[painted.normalTexture].srgb);
  EXPECT_EQ(scene.materials[1].baseColorTexture, painted.baseColorTexture);  // one image, decoded once
  EXPECT_EQ(scene.materials[1].normalTexture, 1u);
}

// glTF 2.0 metallic-roughness: factors, the metallic-roughness and occlusion maps as linear data,
// the emissive map as sRGB colour, KHR_materials_emissive_strength, alphaMode and doubleSided.
TEST(GltfLoader, PbrMaterialTerms) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  // 2x2 texels whose mip averages tell linear averaging (128) from sRGB averaging (~155).
  std::vector<uint8_t> rgba = {0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 255};
  dir.write("orm.png", testing::makePng(2, 2, rgba));
  b.json["images"] = {{{"uri", "orm.png"}}};
  b.json["textures"] = {{{"source", 0}}};
  b.json["extensionsUsed"] = {"KHR_materials_emissive_strength"};
  b.json["materials"] = {
      {{"pbrMetallicRoughness", {{"metallicFactor", 0.25}, {"roughnessFactor", 0.75},
                                 {"metallicRoughnessTexture", {{"index", 0}}}}},
       {"occlusionTexture", {{"index", 0}, {"strength", 0.5}}},
       {"emissiveTexture", {{"index", 0}}},
       {"emissiveFactor", {1.0, 0.5, 0.25}},
       {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}},
       {"alphaMode", "MASK"},
       {"alphaCutoff", 0.3},
       {"doubleSided", true}},
      {{"alphaMode", "BLEND"}}};
  Json second = b.json["meshes"][0]["primitives"][0];
  b.json["meshes"][0]["primitives"][0]["material"] = 0;
  second["material"] = 1;
  b.json["meshes"][0]["primitives"].push_back(second);
  Scene scene = loadGltfScene(b.writeGltf(dir));
  EXPECT_TRUE(scene.physicalMaterials);
  ASSERT_EQ(scene.materials.size(), 2u);
  const Material& m = scene.materials[0];
  EXPECT_EQ(m.metallicFactor, 0.25f);
  EXPECT_EQ(m.roughnessFactor, 0.75f);
  EXPECT_EQ(m.occlusionStrength, 0.5f);
  expectNear(m.emissiveFactor, {4.0f, 2.0f, 1.0f});
  EXPECT_EQ(m.alphaMode, AlphaMode::Mask);
  EXPECT_EQ(m.alphaCutoff, 0.3f);
  EXPECT_TRUE(m.doubleSided);
  // One image used as data (metallic-roughness, occlusion: decoded once) and as colour (emissive).
  EXPECT_EQ(m.metallicRoughnessTexture, m.occlusionTexture);
  ASSERT_NE(m.emissiveTexture, m.metallicRoughnessTexture);
  const Texture& data = scene.textures[m.metallicRoughnessTexture];
  EXPECT_FALSE(data.srgb);
  EXPECT_EQ(data.mips.at(1), (std::vector<uint8_t>{128, 128, 128, 255}));  // averaged as linear values
  const Texture& colour = scene.textures[m.emissiveTexture];
  EXPECT_TRUE(colour.srgb);
  EXPECT_GT(colour.mips.at(1)[0], 180);  // averaged in linear light: sRGB(0.5) = 188
  // glTF's defaults.
  const Material& d = scene.materials[1];
  EXPECT_EQ(d.alphaMode, AlphaMode::Blend);
  EXPECT_EQ(d.alphaCutoff, 0.5f);
  EXPECT_FALSE(d.doubleSided);
  EXPECT_EQ(d.metallicFactor, 1.0f);
  EXPECT_EQ(d.roughnessFactor, 1.0f);
  expectNear(d.emissiveFactor, {0.0f, 0.0f, 0.0f});
  EXPECT_EQ(d.metallicRoughnessTexture, 0u);  // white: the factors as they are
  EXPECT_EQ(d.occlusionTexture, 0u);
  EXPECT_EQ(d.emissiveTexture, 0u);
}

TEST(GltfLoader, PbrMaterialTermsOutOfRangeAreRefused) {
  struct Case {
    const char* what;
    Json material;
    const char* message;
  };
  const Case cases[] = {
      {"metallic 2", {{"pbrMetallicRoughness", {{"metallicFactor", 2.0}}}}, "metallicFactor 2 is not in [0, 1]"},
      {"roughness -1", {{"pbrMetallicRoughness", {{"roughnessFactor", -1.0}}}}, "roughnessFactor -1 is not in [0, 1]"},
      {"alpha mode", {{"alphaMode", "GLASS"}}, "alphaMode 'GLASS' is not OPAQUE, MASK or BLEND"},
      {"alpha cutoff", {{"alphaCutoff", -0.5}}, "alphaCutoff -0.5 must be a finite number >= 0"},
      {"emissive", {{"emissiveFactor", {2.0, 0.0, 0.0}}}, "emissiveFactor must be 3 numbers in [0, 1]"},
      {"emissive strength",
       {{"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", -1.0}}}}}},
       "emissiveStrength must be a finite number >= 0"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    TempDir dir;
    GltfBuilder b = GltfBuilder::triangle();
    b.json["materials"] = {c.material};
    b.json["meshes"][0]["primitives"][0]["material"] = 0;
    EXPECT_UNILIGHT_ERROR(loadGltfScene(b.writeGltf(dir)), ErrorKind::InvalidFile, {"material 0: ", c.message});
  }
}

TEST(GltfLoader, FirstPerspectiveCamera) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["cameras"] = {{{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"zfar", 10}, {"znear", 0.1}}}},
                       {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 100}}}}};
  b.addRootNode(-1, {{"camera", 0}});
  b.addRootNode(-1, {{"camera", 1}, {"translation", {0.5, 0.5, 5}}});
  std::vector<std::string> warnings;
  Scene scene = loadGltfScene(b.writeGltf(dir), {.warnings = &warnings});
  ASSERT_TRUE(scene.camera.has_value());
  expectNear(scene.camera->position, {0.5f, 0.5f, 5.0f});
  glm::vec3 forward = glm::normalize(scene.camera->target - scene.camera->position);
  expectNear(forward, {0, 0, -1});
  EXPECT_NEAR(scene.camera->fovYDegrees, 0.8f * 180.0f / glm::pi<float>(), 1e-4f);
  EXPECT_FLOAT_EQ(scene.camera->nearPlane, 0.1f);
  EXPECT_FLOAT_EQ(scene.camera->farPlane, 100.0f);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("not perspective"), std::string::npos);
}

TEST(GltfLoader, PunctualLightsOfEachType) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["extensionsUsed"] = {"KHR_lights_punctual"};
  b.json["extensionsRequired"] = {"KHR_lights_punctual"};
  b.json["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "point"}, {"color", {1, 0.5, 0.25}}, {"intensity", 5}, {"range", 10}},
      {{"type", "point"}},
      {{"type", "spot"}, {"intensity", 40}, {"range", 6}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.5}}}},
      {{"type", "directional"}, {"intensity", 3}, {"range", 7}},
      {{"type", "spot"}, {"spot", nlohmann::json::object()}}};  // glTF requires "spot"; its angles default
  // Lights 2 and 4 hang under nodes turned 90 degrees about x (-Z becomes -Y: pointing down);
  // light 3 is turned 90 degrees about y (-Z becomes -X), and scaled, which must not matter.
  const double h = std::sqrt(0.5);
  for (int light = 0; light < 5; ++light) {
    nlohmann::json node = {{"translation", {light, 2, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}};
    if (light == 2 || light == 4) node["rotation"] = {-h, 0, 0, h};
    if (light == 3) {
      node["rotation"] = {0, h, 0, h};
      node["scale"] = {3, 3, 3};
    }
    b.addRootNode(-1, node);
  }
  std::vector<std::string> warnings;
  Scene scene = loadGltfScene(b.writeGltf(dir), {.warnings = &warnings});
  ASSERT_EQ(scene.lights.size(), 5u);
  const PointLight& first = scene.lights[0];
  EXPECT_EQ(first.type, LightType::Point);
  expectNear(first.position, {0, 2, 0});
  expectNear(first.color, {1, 0.5f, 0.25f});
  EXPECT_EQ(first.intensity, 5.0f);  // candela, as the file says
  EXPECT_EQ(first.range, 10.0f);
  EXPECT_EQ(first.falloff, LightFalloff::InverseSquareWindow);  // glTF's window at its range
  EXPECT_EQ(scene.lights[1].color, glm::vec3(1.0f));
  EXPECT_EQ(scene.lights[1].range, 0.0f);  // no range in the file: derived from the threshold
  EXPECT_EQ(scene.lights[1].falloff, LightFalloff::Attenuation);
  EXPECT_EQ(scene.lights[1].attenuation, glm::vec3(0, 0, 1));  // glTF's inverse square, 1 / d^2
  const PointLight& spot = scene.lights[2];
  EXPECT_EQ(spot.type, LightType::Spot);
  expectNear(spot.position, {2, 2, 0});
  expectNear(spot.direction, {0, -1, 0});
  EXPECT_FLOAT_EQ(spot.innerConeAngle, 0.2f);
  EXPECT_FLOAT_EQ(spot.outerConeAngle, 0.5f);
  EXPECT_EQ(spot.falloff, LightFalloff::InverseSquareWindow);
  const PointLight& sun = scene.lights[3];
  EXPECT_EQ(sun.type, LightType::Directional);
  expectNear(sun.direction, {-1, 0, 0});
  EXPECT_EQ(sun.intensity, 3.0f);  // lux
  EXPECT_EQ(sun.range, 0.0f);      // glTF: range is for point and spot lights only
  EXPECT_EQ(scene.lights[4].innerConeAngle, 0.0f);  // the specification's defaults
  EXPECT_NEAR(scene.lights[4].outerConeAngle, 0.785398f, 1e-6f);
  EXPECT_TRUE(warnings.empty()) << warnings[0];
}

// A scene with one light of the given JSON, under a node with the given extra properties.
std::string writeOneLight(const TempDir& dir, const nlohmann::json& light, nlohmann::json node = nlohmann::json::object()) {
  GltfBuilder b = GltfBuilder::triangle();
  b.json["extensions"]["KHR_lights_punctual"]["lights"] = {light};
  node["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
  b.addRootNode(-1, node);
  return b.writeGltf(dir);
}

TEST(GltfLoader, BadSpotAndDirectionalLightsAreErrors) {
  TempDir dir;
  struct Case {
    nlohmann::json light, node;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{{"type", "spot"}, {"spot", {{"innerConeAngle", 0.6}, {"outerConeAngle", 0.5}}}}, nlohmann::json::object(),
       "cone angles inner 0.6 and outer 0.5 must satisfy 0 <= inner < outer <= pi/2"},
      {{{"type", "spot"}, {"spot", {{"outerConeAngle", 2.0}}}}, nlohmann::json::object(), "outer 2 must satisfy"},
      {{{"type", "spot"}, {"spot", {{"innerConeAngle", -0.1}}}}, nlohmann::json::object(), "inner -0.1"},
      {{{"type", "spot"}, {"spot", nlohmann::json::object()}, {"range", -1}}, nlohmann::json::object(),
       "range -1 must be > 0"},
      {{{"type", "spot"}}, nlohmann::json::object(), "Spot light description not found"},  // tinygltf's check
      {{{"type", "point"}, {"range", 0}}, nlohmann::json::object(), ""},  // 0: tinygltf's "absent"; accepted
      {{{"type", "directional"}}, {{"scale", {1, 1, 0}}}, "gives the directional light no direction"},
      {{{"type", "area"}}, nlohmann::json::object(), "unknown type 'area'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.light.dump());
    const std::string path = writeOneLight(dir, c.light, c.node);
    if (c.message.empty()) {
      EXPECT_EQ(loadGltfScene(path).lights.size(), 1u);
      continue;
    }
    EXPECT_UNILIGHT_ERROR(loadGltfScene(path), ErrorKind::InvalidFile, {path, c.message});
  }
}

TEST(GltfLoader, MoreDirectionalLightsThanTheFrameCarriesIsAnError) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "directional"}}};
  for (uint32_t i = 0; i <= kMaxDirectionalLights; ++i)
    b.addRootNode(-1, {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  const std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), ErrorKind::InvalidFile, {path, "more than 16 directional lights"});
}

// A scene whose only light has the given intensity.
std::string writeLightWithIntensity(const TempDir& dir, double intensity) {
  GltfBuilder b = GltfBuilder::triangle();
  b.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", intensity}}};
  b.addRootNode(-1, {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  return b.writeGltf(dir);
}

TEST(GltfLoader, NegativeLightIntensityIsAnError) {
  TempDir dir;
  std::string path = writeLightWithIntensity(dir, -1.0);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), ErrorKind::InvalidFile,
                        {path + ": node 1 (KHR_lights_punctual light 0): light 0: intensity -1"});
}

TEST(GltfLoader, LightIntensityBeyondFloatIsAnError) {
  TempDir dir;
  std::string path = writeLightWithIntensity(dir, 1e300);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), ErrorKind::InvalidFile, {path, "intensity inf must be finite"});
}

TEST(GltfLoader, ExtremeAnisotropicScaleKeepsUnitNormals) {
  // The inverse-transpose of diag(1e20, 1e20, 1e-20) has a 1e20 entry: computed in double, the
  // normals still come out unit length.
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["nodes"][0]["scale"] = {1e15, 1e15, 1e-20};
  Scene scene = loadGltfScene(b.writeGltf(dir));
  for (const Vertex& v : scene.vertices) {
    expectNear(v.normal, {0, 0, 1});
    EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-6f);
  }
}

}  // namespace
}  // namespace unilight
