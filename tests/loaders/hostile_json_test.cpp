// JSON that costs more than it says (issue 8, hole 4, and the NUL case of "too lenient"): the
// light-count limit is met while parsing, not after a gigabyte of tree; what glTF "extras" and
// unread extensions may cost is capped before any tree is built; text after a NUL byte is not
// silently dropped. The memory tests run the load in a child process and read its peak RSS.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <functional>

#include <gtest/gtest.h>

#include "expect_error.h"
#include "test_files.h"
#include "unilight/loaders.h"

namespace unilight {
namespace {

using testing::GltfBuilder;
using testing::TempDir;
constexpr ErrorKind kInvalid = ErrorKind::InvalidFile;

// Runs f in a child process; returns the child's peak resident set in MiB, and whether f
// returned true.
std::pair<double, bool> peakMiBOf(const std::function<bool()>& f) {
  pid_t pid = ::fork();
  if (pid == 0) ::_exit(f() ? 0 : 1);
  int status = 0;
  rusage usage{};
  if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid) return {-1.0, false};
  return {double(usage.ru_maxrss) / 1024.0, WIFEXITED(status) && WEXITSTATUS(status) == 0};
}

// `count` copies of `item`, comma-separated.
std::string repeated(const std::string& item, size_t count) {
  std::string s;
  s.reserve((item.size() + 1) * count);
  for (size_t i = 0; i < count; ++i) {
    if (i) s += ',';
    s += item;
  }
  return s;
}

bool failsWith(const std::function<void()>& f, const std::string& part) {
  try {
    f();
  } catch (const Error& e) {
    return e.kind() == kInvalid && std::string(e.what()).find(part) != std::string::npos;
  }
  return false;
}

// 10 million `{}` lights: 30 MB of file. Parsed as one tree this peaked at about 1 GB before the
// count was checked.
TEST(HostileJson, ManyEmptyLightsAreRefusedWhileParsing) {
  TempDir dir;
  const std::string path = dir.write("many.json", "{\"lights\": [" + repeated("{}", 10'000'000) + "]}");
  auto [peakMiB, refused] = peakMiBOf([&] { return failsWith([&] { loadLightsFile(path); }, "at most 1048576"); });
  EXPECT_TRUE(refused) << "not refused with the light limit";
  EXPECT_LT(peakMiB, 300.0) << "peak memory while refusing a 30 MB lights file";
  std::printf("    peak %.0f MiB\n", peakMiB);
}

// A triangle scene whose "extras" holds 10 million `{}` (30 MB): tinygltf would build a tree of
// its own for them (1.15 GB peak) and load the scene.
TEST(HostileJson, HugeExtrasAreRefusedBeforeAnyTreeIsBuilt) {
  const std::string scene = GltfBuilder::triangle().gltfText();
  ASSERT_EQ(scene.front(), '{');
  const std::string text = "{\"extras\": [" + repeated("{}", 10'000'000) + "]," + scene.substr(1);
  auto [peakMiB, refused] = peakMiBOf([&] {
    return failsWith(
        [&] {
          loadGltfSceneFromMemory(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()), "x.gltf",
                                  GltfFormat::Text);
        },
        "\"extras\"");
  });
  EXPECT_TRUE(refused) << "not refused naming extras";
  EXPECT_LT(peakMiB, 300.0) << "peak memory while refusing a 30 MB glTF";
  std::printf("    peak %.0f MiB\n", peakMiB);
}

TEST(HostileJson, UnreadExtensionsShareTheExtrasBudgetAndTheWholeFileHasOne) {
  const std::string scene = GltfBuilder::triangle().gltfText().substr(1);
  const std::string unreadExtension =
      "{\"extensions\": {\"EXT_made_up\": [" + repeated("0", 1'100'000) + "]}," + scene;
  EXPECT_UNILIGHT_ERROR(
      loadGltfSceneFromMemory(std::span(reinterpret_cast<const uint8_t*>(unreadExtension.data()), unreadExtension.size()),
                              "x.gltf", GltfFormat::Text),
      kInvalid, {"x.gltf", "unsupported extensions", "1048576"});
  const std::string unknownKey = "{\"unknown\": [" + repeated("0", 8'500'000) + "]," + scene;
  EXPECT_UNILIGHT_ERROR(
      loadGltfSceneFromMemory(std::span(reinterpret_cast<const uint8_t*>(unknownKey.data()), unknownKey.size()),
                              "x.gltf", GltfFormat::Text),
      kInvalid, {"x.gltf", "more than 8388608 values"});
}

// nlohmann's parser ends its input at a NUL byte, so whatever followed was accepted.
TEST(HostileJson, JsonFollowedByNulAndGarbageIsRefused) {
  TempDir dir;
  const std::string garbage = std::string(1, '\0') + "garbage {{{";
  std::string lights = dir.write("lights.json", std::string(R"({"lights": []})") + garbage);
  EXPECT_UNILIGHT_ERROR(loadLightsFile(lights), kInvalid, {lights, "NUL"});
  std::string scene = dir.write("scene.gltf", GltfBuilder::triangle().gltfText() + garbage);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(scene), kInvalid, {scene, "NUL"});
  std::vector<uint8_t> glb = testing::makeGlb(GltfBuilder::triangle().gltfText() + garbage, {});
  std::string binary = dir.write("scene.glb", glb);
  EXPECT_UNILIGHT_ERROR(loadGltfScene(binary), kInvalid, {binary, "NUL"});
}

TEST(HostileJson, LightsFileCutShortEmptyOrListingLightsTwiceIsRefused) {
  TempDir dir;
  for (const char* text : {R"({"lights": [{}, {"position": [1, 2)", R"({"lights": [], "lights": []})", ""}) {
    SCOPED_TRACE(text);
    std::string path = dir.write("l.json", std::string(text));
    EXPECT_UNILIGHT_ERROR(loadLightsFile(path), kInvalid, {path});
  }
}

}  // namespace
}  // namespace unilight
