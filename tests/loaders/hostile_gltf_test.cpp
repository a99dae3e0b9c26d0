// glTF files made by a hostile hand (issue 8): what was too lenient, messages that quoted raw
// terminal escapes, scenes too large for a float camera, and the check-then-open race.
#include <gtest/gtest.h>

#include "expect_error.h"
#include "test_files.h"
#include "unilight/loaders.h"

namespace unilight {
namespace {

using testing::GltfBuilder;
using testing::TempDir;
constexpr ErrorKind kInvalid = ErrorKind::InvalidFile;

GltfBuilder texturedTriangle(const std::string& imageUri) {
  GltfBuilder b = GltfBuilder::triangle();
  b.json["images"] = {{{"uri", imageUri}}};
  b.json["textures"] = {{{"source", 0}}};
  b.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  b.json["meshes"][0]["primitives"][0]["material"] = 0;
  return b;
}

// ---- too lenient ---------------------------------------------------------------------------------

TEST(HostileGltf, ExtensionsRequiredThatIsNotAnArrayIsRefused) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  b.json["extensionsRequired"] = "KHR_draco_mesh_compression";
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "extensionsRequired", "array"});
  b.json["extensionsRequired"] = {"KHR_lights_punctual", 3};
  path = b.writeGltf(dir, "number");
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "extensionsRequired", "string"});
  b.json["extensionsRequired"] = {"KHR_lights_punctual"};
  b.json["extensionsUsed"] = {"KHR_lights_punctual"};
  EXPECT_NO_THROW(loadGltfScene(b.writeGltf(dir, "good")));
}

TEST(HostileGltf, TextureNamingAMissingSamplerIsRefused) {
  TempDir dir;
  std::vector<uint8_t> rgba(4 * 4 * 4, 200);
  dir.write("t.png", testing::makePng(4, 4, rgba));
  GltfBuilder b = texturedTriangle("t.png");
  b.json["textures"][0]["sampler"] = 3;
  std::string path = b.writeGltf(dir);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "texture 0", "sampler 3 does not exist"});
  b.json["samplers"] = {nlohmann::json::object()};
  b.json["textures"][0]["sampler"] = 0;
  EXPECT_NO_THROW(loadGltfScene(b.writeGltf(dir, "good")));
}

}  // namespace
}  // namespace unilight
