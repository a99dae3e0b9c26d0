// Bad input is reported, not crashed on: the CLI exits with 2, names the bad value on stderr and
// writes no file; the API throws Error(InvalidArgument) whose message names the field, and the
// renderer stays usable afterwards.
#include <limits>

#include "cli_test_util.h"
#include "expect_invalid.h"
#include "core/mesh_builder.h"
#include "gpu_test_util.h"

namespace unilight::test {
namespace {

constexpr int kExitBadInput = 2;

// ---- CLI -----------------------------------------------------------------------------------------

struct BadCliCase {
  std::string label;
  std::string option;
  std::string value;
};
void PrintTo(const BadCliCase& c, std::ostream* os) { *os << c.option << " " << c.value; }

class BadCliInputTest : public ::testing::TestWithParam<BadCliCase> {};

TEST_P(BadCliInputTest, ExitsWithTwoNamesTheValueAndWritesNothing) {
  const BadCliCase& tc = GetParam();
  ScratchDir dir;
  std::vector<std::string> args = {"render", "--validation", "--size", "64x48", "--frames", "1",
                                   "--lights", "4", "--technique", "unified"};
  // The bad option replaces its good default above, or is appended.
  auto it = std::find(args.begin(), args.end(), tc.option);
  if (it != args.end()) *(it + 1) = tc.value;
  else args.insert(args.end(), {tc.option, tc.value});
  args.insert(args.end(), {"--out", (dir / "out.png").string()});

  const CliResult r = runCli(args);
  EXPECT_EQ(r.exitCode, kExitBadInput) << "stderr: " << r.err;
  EXPECT_NE(r.err.find(tc.value), std::string::npos)
      << "stderr does not name the bad value '" << tc.value << "': " << r.err;
  EXPECT_TRUE(listDirectory(dir.path()).empty()) << "files written: " << joined(listDirectory(dir.path()));
}

INSTANTIATE_TEST_SUITE_P(
    Cli, BadCliInputTest,
    ::testing::Values(BadCliCase{"NegativeLights", "--lights", "-1"},
                      BadCliCase{"HugeLights", "--lights", "1e12"},
                      BadCliCase{"ZeroSize", "--size", "0x0"},
                      BadCliCase{"HugeSize", "--size", "100000x100000"},
                      BadCliCase{"UnknownTechnique", "--technique", "no-such-technique"},
                      BadCliCase{"ZeroAttenuation", "--attenuation", "0,0,0"}),
    [](const auto& info) { return info.param.label; });

// ---- API -----------------------------------------------------------------------------------------

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();


class BadApiInputTest : public GpuTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(BadApiInputTest, BadLightsThrowInvalidArgumentNamingTheField) {
  const Scene scene = core::makeFlatQuadScene(4.0f, 2);
  auto renderer = engine().createRenderer(scene, {.technique = tech(GetParam()), .width = 32, .height = 24});
  Camera camera;
  camera.position = {0.0f, 3.0f, 3.0f};
  PointLight good;
  good.position = {0.0f, 1.0f, 0.0f};

  struct BadLight {
    std::string field;
    PointLight light;
  };
  std::vector<BadLight> cases;
  PointLight l = good;
  l.position = {0.0f, kNaN, 0.0f};
  cases.push_back({"position", l});
  l = good;
  l.attenuation = {0.0f, 0.0f, 0.0f};
  cases.push_back({"attenuation", l});
  for (float range : {-1.0f, kNaN, kInf}) {
    l = good;
    l.range = range;
    cases.push_back({"range", l});
  }
  for (const BadLight& c : cases) {
    SCOPED_TRACE(c.field);
    const LightSet lights({good, c.light});  // the bad one second: the message names light 1
    expectInvalidArgument([&] { renderer->renderFrame(camera, lights, 0.0); }, c.field);
    expectInvalidArgument([&] { renderer->renderFrame(camera, lights, 0.0); }, "light 1");
  }
  // Still usable: a good frame renders the same pixels as a fresh renderer's, and lights the quad.
  const LightSet goodLights({good});
  ASSERT_NO_THROW(renderer->renderFrame(camera, goodLights, 0.0));
  const Image image = renderer->readback();
  const Image fresh = render(scene, {.technique = tech(GetParam()), .width = 32, .height = 24}, camera, goodLights);
  uint32_t wx = 0, wy = 0;
  EXPECT_EQ(maxChannelDifference(fresh, image, &wx, &wy), 0)
      << "after the rejected frames the image differs from a fresh renderer's at (" << wx << ", " << wy << ")";
  EXPECT_GT(meanBrightness(image, 0, 0, 32, 24), 1.0);
}

TEST_P(BadApiInputTest, BadRendererOptionsAndCameraThrowInvalidArgument) {
  const Scene scene = core::makeFlatQuadScene(4.0f, 2);
  const std::string t = GetParam();
  expectInvalidArgument([&] { engine().createRenderer(scene, {.technique = tech(t), .width = 0, .height = 0}); }, "0x0");
  expectInvalidArgument([&] { engine().createRenderer(scene, {.technique = tech(t), .width = 100000, .height = 100000}); },
                        "100000x100000");
  RendererOptions ro{.technique = tech(t), .width = 32, .height = 24};
  ro.exposure = kNaN;
  expectInvalidArgument([&] { engine().createRenderer(scene, ro); }, "exposure");

  auto renderer = engine().createRenderer(scene, {.technique = tech(t), .width = 32, .height = 24});
  const LightSet lights({PointLight{.position = {0.0f, 1.0f, 0.0f}}});
  Camera camera;
  camera.position = {kNaN, 3.0f, 3.0f};
  expectInvalidArgument([&] { renderer->renderFrame(camera, lights, 0.0); }, "camera");
  camera = Camera{};
  camera.fovYDegrees = 0.0f;
  expectInvalidArgument([&] { renderer->renderFrame(camera, lights, 0.0); }, "field of view");
  expectInvalidArgument([&] { renderer->renderFrame(Camera{}, lights, std::numeric_limits<double>::infinity()); },
                        "time");
  // After the rejected calls a good frame renders, and renders what a fresh renderer does.
  EXPECT_NO_THROW(renderer->renderFrame(Camera{}, lights, 0.0));
  const Image image = renderer->readback();
  const Image fresh = render(scene, {.technique = tech(t), .width = 32, .height = 24}, Camera{}, lights);
  uint32_t wx = 0, wy = 0;
  EXPECT_EQ(maxChannelDifference(fresh, image, &wx, &wy), 0)
      << "after the rejected calls the image differs from a fresh renderer's at (" << wx << ", " << wy << ")";
  EXPECT_GT(meanBrightness(image, 0, 0, 32, 24), 1.0) << "the light above the quad must light it";
}

INSTANTIATE_TEST_SUITE_P(AllTechniques, BadApiInputTest, ::testing::ValuesIn(techniqueNames()),
                         [](const auto& info) { return testName(info.param); });

class BadTechniqueTest : public GpuTest {};

TEST_F(BadTechniqueTest, UnknownTechniqueThrowsInvalidArgumentNamingIt) {
  const Scene scene = core::makeFlatQuadScene(4.0f, 1);
  EXPECT_EQ(parseTechnique("no-such-technique"), std::nullopt);
  expectInvalidArgument([&] { engine().createRenderer(scene, {.technique = static_cast<Technique>(99)}); }, "99");
}

}  // namespace
}  // namespace unilight::test
