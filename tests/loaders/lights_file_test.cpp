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

TEST(LightsFile, SpotAndDirectionalLights) {
  TempDir dir;
  std::string path = dir.write("typed.json", std::string(R"({"lights": [
    {"type": "spot", "position": [0, 3, 0], "direction": [0, -2, 0], "innerConeAngle": 0.25,
     "outerConeAngle": 0.5, "falloff": "gltf", "range": 8},
    {"type": "directional", "direction": [1, -1, 0], "intensity": 2},
    {"type": "spot"},
    {"type": "point", "falloff": "attenuation"}
  ]})"));
  LightSet lights = loadLightsFile(path);
  ASSERT_EQ(lights.size(), 4u);
  EXPECT_EQ(lights[0].type, LightType::Spot);
  EXPECT_EQ(lights[0].direction, glm::vec3(0, -2, 0));  // normalised on upload, kept as written
  EXPECT_EQ(lights[0].innerConeAngle, 0.25f);
  EXPECT_EQ(lights[0].outerConeAngle, 0.5f);
  EXPECT_EQ(lights[0].falloff, LightFalloff::InverseSquareWindow);
  EXPECT_EQ(lights[1].type, LightType::Directional);
  EXPECT_EQ(lights[1].direction, glm::vec3(1, -1, 0));
  const PointLight defaults;
  EXPECT_EQ(lights[2].direction, defaults.direction);  // straight down
  EXPECT_EQ(lights[2].innerConeAngle, 0.0f);
  EXPECT_EQ(lights[2].outerConeAngle, defaults.outerConeAngle);
  EXPECT_EQ(lights[2].falloff, LightFalloff::Attenuation);
  EXPECT_EQ(lights[3].type, LightType::Point);
  const LightTypeCounts counts = countLightTypes(lights.lights());
  EXPECT_EQ(counts.point, 1u);
  EXPECT_EQ(counts.spot, 2u);
  EXPECT_EQ(counts.directional, 1u);
}

TEST(LightsFile, MoreDirectionalLightsThanTheFrameCarries) {
  TempDir dir;
  std::string json = R"({"lights": [{})";
  for (uint32_t i = 0; i <= kMaxDirectionalLights; ++i) json += R"(, {"type": "directional"})";
  std::string path = dir.write("suns.json", json + "]}");
  EXPECT_UNILIGHT_ERROR(loadLightsFile(path), kInvalid, {path, "lights[17]: more than 16 directional lights"});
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
        BadCase{"UnknownType", R"({"lights": [{"type": "area"}]})", {"lights[0].type", "'area' is not one of 'point', 'spot', 'directional'"}},
        BadCase{"TypeNotString", R"({"lights": [{"type": 1}]})", {"lights[0].type", "got a number"}},
        BadCase{"UnknownFalloff", R"({"lights": [{"falloff": "linear"}]})", {"lights[0].falloff", "'linear'", "'gltf'"}},
        BadCase{"WindowWithoutRange", R"({"lights": [{"falloff": "gltf"}]})", {"light 0", "window falloff needs a range"}},
        BadCase{"DirectionWrongLength", R"({"lights": [{"type": "spot", "direction": [0, 1]}]})", {"lights[0].direction", "of 2 elements"}},
        BadCase{"ZeroDirection", R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})", {"light 0: direction (0, 0, 0)", "not zero"}},
        BadCase{"InfiniteDirection", R"({"lights": [{"type": "spot", "direction": [1e39, 0, 0]}]})", {"light 0: direction", "finite"}},
        BadCase{"DirectionOnPoint", R"({"lights": [{"direction": [0, -1, 0]}]})", {"lights[0].direction", "a point light has no direction"}},
        BadCase{"ConeOnDirectional", R"({"lights": [{"type": "directional", "outerConeAngle": 0.5}]})", {"lights[0].outerConeAngle", "only a spot light has a cone", "'directional'"}},
        BadCase{"InnerNotBelowOuter", R"({"lights": [{"type": "spot", "innerConeAngle": 0.5, "outerConeAngle": 0.5}]})", {"light 0: cone angles inner 0.5 and outer 0.5", "inner < outer"}},
        BadCase{"OuterBeyondHalfPi", R"({"lights": [{"type": "spot", "outerConeAngle": 1.6}]})", {"light 0: cone angles", "outer 1.6"}},
        BadCase{"NegativeInner", R"({"lights": [{"type": "spot", "innerConeAngle": -0.1}]})", {"light 0: cone angles inner -0.1"}},
        BadCase{"ConeAngleString", R"({"lights": [{"type": "spot", "innerConeAngle": "wide"}]})", {"lights[0].innerConeAngle: expected a number, got string"}},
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
