// glTF files made by a hostile hand (issue 8): what was too lenient, messages that quoted raw
// terminal escapes, scenes too large for a float camera, and the check-then-open race.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <unistd.h>

#include <gtest/gtest.h>

#include "expect_error.h"
#include "test_files.h"
#include "unilight/loaders.h"

namespace unilight {
namespace {

using testing::GltfBuilder;
using testing::TempDir;
constexpr ErrorKind kInvalid = ErrorKind::InvalidFile;

using testing::texturedTriangle;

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

// ---- scenes too large for a float camera ----------------------------------------------------------

TEST(HostileGltf, SceneBoundsBeyondWhatAFloatCameraSurvivesAreRefused) {
  TempDir dir;
  for (double scale : {1e30, 1e20}) {
    SCOPED_TRACE(scale);
    GltfBuilder b = GltfBuilder::triangle();
    b.json["nodes"][0]["scale"] = {scale, scale, scale};
    std::string path = b.writeGltf(dir, "huge");
    EXPECT_UNILIGHT_ERROR(loadGltfScene(path), kInvalid, {path, "bounds", "1e+18"});
  }
  GltfBuilder b = GltfBuilder::triangle();
  b.json["nodes"][0]["scale"] = {1e15, 1e15, 1e15};
  EXPECT_NO_THROW(loadGltfScene(b.writeGltf(dir, "large")));
}

// ---- 5. the check-then-open race ------------------------------------------------------------------

// While scenes load, another thread swaps the scene's buffer between a file inside the folder
// and a symlink to a file outside it (each swap one atomic rename). A load may succeed with the
// inside buffer or refuse the symlink; it must never read the outside one. On 3b1970a, which
// checked the path and then opened it again by name, some loads read the outside buffer.
TEST(HostileGltf, SwappingABufferForASymlinkNeverReadsOutsideTheFolder) {
  TempDir outside, dir;
  const glm::vec3 normals[] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const glm::vec2 uvs[] = {{0, 1}, {1, 1}, {0, 0}};
  const uint32_t indices[] = {0, 1, 2};
  const glm::vec3 near[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const glm::vec3 far[] = {{0, 0, 0}, {1000, 0, 0}, {0, 1000, 0}};  // the secret: bounds give it away
  GltfBuilder inside, secret;
  inside.addRootNode(inside.addMesh(near, normals, uvs, indices));
  secret.addRootNode(secret.addMesh(far, normals, uvs, indices));
  ASSERT_EQ(inside.bin.size(), secret.bin.size());
  const std::string secretPath = outside.write("secret.bin", secret.bin);
  dir.write("inside.bin", inside.bin);
  dir.write("geom.bin", inside.bin);
  const std::string scene = dir.write("scene.gltf", inside.gltfText("geom.bin"));
  const auto at = [&](const char* name) { return (dir.path() / name).string(); };

  std::atomic<bool> stop{false};
  std::thread swapper([&] {
    while (!stop.load()) {
      ::link(at("inside.bin").c_str(), at("r.tmp").c_str());
      std::rename(at("r.tmp").c_str(), at("geom.bin").c_str());
      ::symlink(secretPath.c_str(), at("s.tmp").c_str());
      std::rename(at("s.tmp").c_str(), at("geom.bin").c_str());
    }
  });
  int loaded = 0, refused = 0, leaked = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  for (int i = 0; i < 4000 && std::chrono::steady_clock::now() < end; ++i) {
    try {
      Scene s = loadGltfScene(scene);
      if (s.bounds.max.x > 10.0f) ++leaked;
      else ++loaded;
    } catch (const Error&) {
      ++refused;
    }
  }
  stop = true;
  swapper.join();
  std::printf("    %d loads read the inside buffer, %d were refused, %d read outside the folder\n", loaded,
              refused, leaked);
  EXPECT_EQ(leaked, 0) << leaked << " of " << loaded + refused + leaked << " loads read the file outside the folder";
  EXPECT_GT(loaded + refused, 0);
}

// ---- 10. terminal escapes -----------------------------------------------------------------------

// A byte a terminal acts on: C0 controls, DEL, and C1 controls (raw, or UTF-8 encoded U+0080..9F).
bool hasTerminalControl(const std::string& text) {
  for (size_t i = 0; i < text.size(); ++i) {
    auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) return true;
    if (c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) < 0xa0) return true;
    if (c >= 0x80 && c < 0xa0 && (i == 0 || static_cast<unsigned char>(text[i - 1]) < 0x80)) return true;
  }
  return false;
}

// ESC ] 0 ; title BEL sets the terminal's title; the URI names no file, so tinygltf's messages
// ("File not found : <uri>") quote it.
const std::string kTitleEscape = "\x1b]0;pwned\x07\xc2\x9b2J.bin";

TEST(HostileGltf, MessagesQuotingAUriCarryNoTerminalControls) {
  TempDir dir;
  GltfBuilder b = GltfBuilder::triangle();
  std::string path = dir.write("escape.gltf", b.gltfText(kTitleEscape));
  std::vector<std::string> warnings;
  try {
    loadGltfScene(path, {.warnings = &warnings});
    ADD_FAILURE() << "a missing buffer loaded";
  } catch (const Error& e) {
    EXPECT_FALSE(hasTerminalControl(e.what())) << e.what();
    EXPECT_NE(std::string(e.what()).find("\\x1b"), std::string::npos) << "the escape is not shown: " << e.what();
  }
  // An image is optional to tinygltf: its failure is a warning, and the texture then an error.
  warnings.clear();
  b = texturedTriangle(kTitleEscape + ".png");
  path = b.writeGltf(dir, "image");
  try {
    loadGltfScene(path, {.warnings = &warnings});
    ADD_FAILURE() << "a missing image loaded";
  } catch (const Error& e) {
    EXPECT_FALSE(hasTerminalControl(e.what())) << e.what();
  }
  ASSERT_FALSE(warnings.empty());
  for (const std::string& w : warnings) EXPECT_FALSE(hasTerminalControl(w)) << w;
}

}  // namespace
}  // namespace unilight
