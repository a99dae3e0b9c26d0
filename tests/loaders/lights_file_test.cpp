// The lights file (docs/lights-file.md): full and minimal lights, defaults, and every kind of
// mistake reported with the file and the light.
#include <gtest/gtest.h>

#include "expect_error.h"
#include "test_files.h"
#include "unilight/loaders.h"

namespace unilight {
namespace {

using testing::TempDir;
constexpr ErrorKind kInvalid = ErrorKind::InvalidFile;

TEST(LightsFile, FullAndDefaultLights) {
  TempDir dir;
  std::string path = dir.write("lights.json", std::string(R"({"lights": [
    {"position": [1, 2, 3], "color": [1, 0.5, 0.25], "intensity": 4, "attenuation": [1, 0, 0.5],
     "range": 12, "motion": {"orbitRadius": 2, "orbitSpeed": 0.5, "orbitPhase": 1,
                             "bobHeight": 0.25, "bobSpeed": 3, "bobPhase": 2}},
    {"position": [0, 1, 0]},
    {}
  ]})"));
  LightSet lights = loadLightsFile(path);
  ASSERT_EQ(lights.size(), 3u);
  const PointLight& full = lights[0];
  EXPECT_EQ(full.position, glm::vec3(1, 2, 3));
  EXPECT_EQ(full.color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(full.intensity, 4.0f);
  EXPECT_EQ(full.attenuation, glm::vec3(1, 0, 0.5f));
  EXPECT_EQ(full.range, 12.0f);
  EXPECT_EQ(full.motion.orbitRadius, 2.0f);
  EXPECT_EQ(full.motion.orbitSpeed, 0.5f);
  EXPECT_EQ(full.motion.orbitPhase, 1.0f);
  EXPECT_EQ(full.motion.bobHeight, 0.25f);
  EXPECT_EQ(full.motion.bobSpeed, 3.0f);
  EXPECT_EQ(full.motion.bobPhase, 2.0f);
  const PointLight defaults;
  for (size_t i : {1, 2}) {
    EXPECT_EQ(lights[i].color, defaults.color);
    EXPECT_EQ(lights[i].intensity, defaults.intensity);
    EXPECT_EQ(lights[i].attenuation, defaults.attenuation);
    EXPECT_EQ(lights[i].range, defaults.range);
    EXPECT_EQ(lights[i].motion.orbitRadius, 0.0f);
  }
  EXPECT_EQ(lights[1].position, glm::vec3(0, 1, 0));
}

TEST(LightsFile, EmptyListIsValid) {
  TempDir dir;
  EXPECT_TRUE(loadLightsFile(dir.write("none.json", std::string(R"({"lights": []})"))).empty());
}

struct BadCase {
  const char* name;
  const char* json;
  std::vector<std::string> parts;
};

class LightsFileBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(LightsFileBad, IsRejectedWithFileAndReason) {
  TempDir dir;
  std::string path = dir.write("bad.json", std::string(GetParam().json));
  try {
    loadLightsFile(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), kInvalid) << e.what();
    std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    for (const std::string& part : GetParam().parts) EXPECT_NE(message.find(part), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LightsFileBad,
    ::testing::Values(
        BadCase{"InvalidJson", R"({"lights": [)", {"invalid JSON"}},
        BadCase{"NotAnObject", R"([1, 2])", {"expected a JSON object", "array"}},
        BadCase{"NoLights", R"({})", {"no \"lights\" array"}},
        BadCase{"LightsNotArray", R"({"lights": {}})", {"\"lights\": expected an array, got object"}},
        BadCase{"UnknownTopLevelKey", R"({"lights": [], "lihgts": []})", {"top level", "unknown key 'lihgts'"}},
        BadCase{"UnknownLightKey", R"({"lights": [{}, {"colour": [1, 1, 1]}]})", {"lights[1]", "unknown key 'colour'", "color"}},
        BadCase{"UnknownMotionKey", R"({"lights": [{"motion": {"orbit": 1}}]})", {"lights[0].motion", "unknown key 'orbit'"}},
        BadCase{"LightNotObject", R"({"lights": [3]})", {"lights[0]: expected an object, got a number"}},
        BadCase{"PositionWrongType", R"({"lights": [{"position": "origin"}]})", {"lights[0].position", "array of 3 numbers", "string"}},
        BadCase{"PositionTwoNumbers", R"({"lights": [{"position": [1, 2]}]})", {"lights[0].position", "of 2 elements"}},
        BadCase{"ColorComponentString", R"({"lights": [{"color": [1, "red", 0]}]})", {"lights[0].color[1]: expected a number, got string"}},
        BadCase{"IntensityBool", R"({"lights": [{"intensity": true}]})", {"lights[0].intensity", "a boolean"}},
        BadCase{"MotionWrongType", R"({"lights": [{"motion": 5}]})", {"lights[0].motion: expected an object"}},
        BadCase{"NegativeColor", R"({"lights": [{}, {"color": [1, -1, 0]}]})", {"light 1: colour"}},
        BadCase{"ZeroAttenuation", R"({"lights": [{"attenuation": [0, 0, 0]}]})", {"light 0", "A0 = A1 = A2 = 0"}},
        BadCase{"NegativeRange", R"({"lights": [{"range": -2}]})", {"light 0: range -2"}},
        BadCase{"HugeNumberIsInfinite", R"({"lights": [{"position": [1e300, 0, 0]}]})", {"light 0: position", "not finite"}},
        BadCase{"DeepNesting", R"({"lights": [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]})", {"nests deeper"}}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(LightsFile, TooManyLights) {
  TempDir dir;
  std::string json = "{\"lights\": [";
  for (uint64_t i = 0; i <= kMaxLights; ++i) json += i ? ",{}" : "{}";
  json += "]}";
  std::string path = dir.write("many.json", json);
  EXPECT_UNILIGHT_ERROR(loadLightsFile(path), kInvalid, {path, "1048577 lights; at most 1048576"});
}

TEST(LightsFile, MissingFileIsAnIoError) {
  TempDir dir;
  std::string path = (dir.path() / "absent.json").string();
  EXPECT_UNILIGHT_ERROR(loadLightsFile(path), ErrorKind::Io, {path});
}

}  // namespace
}  // namespace unilight
