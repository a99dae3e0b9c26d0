// Every registered technique renders the built-in courtyard with validation on: no validation
// message (checked by the fixture) and a lit, non-black image; with no lights at all every
// technique shows albedo x ambient, the same image as unified; odd and tiny sizes render.
#include <fmt/format.h>

#include "gpu_test_util.h"

namespace unilight::test {
namespace {

constexpr int kTolerance = 2;

const Scene& courtyard() {
  static const Scene scene = makeCourtyardScene();  // deterministic: built once for all tests
  return scene;
}

Camera courtyardCamera() {
  const Scene& scene = courtyard();
  return scene.camera ? *scene.camera : frameBounds(scene.bounds);
}

class CourtyardTest : public GpuTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(CourtyardTest, RendersWithoutValidationMessages) {
  const Scene& scene = courtyard();
  const LightSet lights = LightSet::procedural({.count = 16}, scene.bounds.min, scene.bounds.max);
  RendererOptions ro{.technique = tech(GetParam()), .width = 96, .height = 64};
  const Image image = render(scene, ro, courtyardCamera(), lights, /*frames=*/2);
  ASSERT_EQ(image.width, 96u);
  ASSERT_EQ(image.height, 64u);
  ASSERT_EQ(image.rgba.size(), 96u * 64u * 4u);
  size_t litPixels = 0;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) {
      glm::u8vec4 p = pixelAt(image, x, y);
      if (p.r + p.g + p.b > 24) ++litPixels;
    }
  EXPECT_GT(litPixels, size_t(image.width) * image.height / 10)
      << GetParam() << ": only " << litPixels << " pixels are lit";
  EXPECT_GT(meanBrightness(image, 0, 0, 96, 64), 5.0) << GetParam();
}

TEST_P(CourtyardTest, NoLightsShowsAmbientOnlyLikeUnified) {
  const Scene& scene = courtyard();
  RendererOptions ro{.technique = Technique::Unified, .width = 96, .height = 64, .ambient = 0.3f};
  const Image reference = render(scene, ro, courtyardCamera(), LightSet{});
  ro.technique = tech(GetParam());
  const Image image = render(scene, ro, courtyardCamera(), LightSet{});
  if (GetParam() == "visibility-compute") {  // its raster's coverage ties (matchesUnified)
    EXPECT_TRUE(matchesUnified(GetParam(), reference, image));
    return;
  }
  uint32_t wx = 0, wy = 0;
  const int worst = maxChannelDifference(reference, image, &wx, &wy);
  EXPECT_LE(worst, kTolerance) << fmt::format("{} vs unified with no lights: {}/255 at ({}, {}): {} vs {}",
                                              GetParam(), worst, wx, wy, str(glm::u8vec3(pixelAt(image, wx, wy))),
                                              str(glm::u8vec3(pixelAt(reference, wx, wy))));
  EXPECT_GT(meanBrightness(reference, 0, 0, 96, 64), 20.0) << "ambient 0.3 should show the albedo";
}

TEST_P(CourtyardTest, OddAndTinySizesRender) {
  const Scene& scene = courtyard();
  const LightSet lights = LightSet::procedural({.count = 8}, scene.bounds.min, scene.bounds.max);
  for (auto [w, h] : {std::pair<uint32_t, uint32_t>{1, 1}, {33, 17}, {7, 130}}) {
    SCOPED_TRACE(fmt::format("{} at {}x{}", GetParam(), w, h));
    const Image image = render(scene, {.technique = tech(GetParam()), .width = w, .height = h}, courtyardCamera(), lights);
    EXPECT_EQ(image.width, w);
    EXPECT_EQ(image.height, h);
    EXPECT_EQ(image.rgba.size(), size_t(w) * h * 4);
  }
}

INSTANTIATE_TEST_SUITE_P(AllTechniques, CourtyardTest, ::testing::ValuesIn(techniqueNames()),
                         [](const auto& info) { return testName(info.param); });

}  // namespace
}  // namespace unilight::test
