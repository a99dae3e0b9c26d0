// Every registered technique renders the built-in courtyard with validation on: no validation
// message (checked by the fixture), and lights that only add to the ambient-only image; with no
// lights at all every technique shows albedo x ambient (the same image as unified, and the value
// worked out by hand on a flat quad); odd and tiny sizes render.
#include <fmt/format.h>

#include "core/mesh_builder.h"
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

// Lights only add: with 16 lights every pixel is at least as bright as the ambient-only image of
// the same view (1/255 of rounding), and a good part of the image is clearly brighter.
TEST_P(CourtyardTest, RendersWithoutValidationMessages) {
  const Scene& scene = courtyard();
  const LightSet lights = LightSet::procedural({.count = 16}, scene.bounds.min, scene.bounds.max);
  RendererOptions ro{.technique = tech(GetParam()), .width = 96, .height = 64, .specular = true, .ambient = 0.1f};
  const Image image = render(scene, ro, courtyardCamera(), lights, /*frames=*/2);
  const Image ambientOnly = render(scene, ro, courtyardCamera(), LightSet{});
  ASSERT_EQ(image.width, 96u);
  ASSERT_EQ(image.height, 64u);
  ASSERT_EQ(image.rgba.size(), 96u * 64u * 4u);
  size_t brighter = 0, darker = 0;
  std::string firstDarker;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) {
      const glm::u8vec4 p = pixelAt(image, x, y), a = pixelAt(ambientOnly, x, y);
      bool isBrighter = false, isDarker = false;
      for (int c = 0; c < 3; ++c) {
        isBrighter |= int(p[c]) > int(a[c]) + 4;
        isDarker |= int(p[c]) < int(a[c]) - 1;
      }
      brighter += isBrighter;
      if (isDarker && darker++ == 0)
        firstDarker = fmt::format("({}, {}): {} lit vs {} ambient only", x, y, str(glm::u8vec3(p)), str(glm::u8vec3(a)));
    }
  EXPECT_GT(brighter, size_t(image.width) * image.height / 10)
      << GetParam() << ": only " << brighter << " pixels are lit by the lights";
  EXPECT_EQ(darker, 0u) << GetParam() << ": lights made " << darker << " pixels darker, first " << firstDarker;
}

// With no lights every technique shows albedo x ambient: on the courtyard the same image as
// unified, and on a quad of known albedo filling the view the value worked out by hand.
TEST_P(CourtyardTest, NoLightsShowsAmbientOnlyLikeUnified) {
  const Scene& scene = courtyard();
  RendererOptions ro{.technique = Technique::Unified, .width = 96, .height = 64, .ambient = 0.3f};
  const Image reference = render(scene, ro, courtyardCamera(), LightSet{});
  EXPECT_GT(meanBrightness(reference, 0, 0, 96, 64), 20.0) << "ambient 0.3 should show the albedo";
  ro.technique = tech(GetParam());
  if (GetParam() != "unified") {  // unified against itself would say nothing
    const Image image = render(scene, ro, courtyardCamera(), LightSet{});
    if (GetParam() == "visibility-compute") {  // its raster's coverage ties (matchesUnified)
      EXPECT_TRUE(matchesUnified(GetParam(), reference, image));
    } else {
      uint32_t wx = 0, wy = 0;
      const int worst = maxChannelDifference(reference, image, &wx, &wy);
      EXPECT_LE(worst, kTolerance) << fmt::format("{} vs unified with no lights: {}/255 at ({}, {}): {} vs {}",
                                                  GetParam(), worst, wx, wy, str(glm::u8vec3(pixelAt(image, wx, wy))),
                                                  str(glm::u8vec3(pixelAt(reference, wx, wy))));
    }
  }
  // A 200 m quad of albedo (0.8, 0.5, 0.2) seen from 2 m above: sRGB(0.3 x albedo) everywhere.
  Scene quad = core::makeFlatQuadScene(200.0f, 2);
  quad.materials.at(0).baseColorFactor = glm::vec4(0.8f, 0.5f, 0.2f, 1.0f);
  Camera down;
  down.position = {0.0f, 2.0f, 1.0f};
  down.target = {0.0f, 0.0f, -1.0f};
  const Image flat = render(quad, ro, down, LightSet{});
  const double albedo[3] = {0.8, 0.5, 0.2};
  int wrong = 0;
  for (int c = 0; c < 3; ++c) {
    const double linear = 0.3 * albedo[c];
    const double expected = 255.0 * (1.055 * std::pow(linear, 1.0 / 2.4) - 0.055);  // sRGB, linear > 0.0031308
    for (uint32_t y = 0; y < flat.height; ++y)
      for (uint32_t x = 0; x < flat.width; ++x)
        wrong += std::fabs(pixelAt(flat, x, y)[c] - expected) > 1.5;
  }
  EXPECT_EQ(wrong, 0) << GetParam() << ": " << wrong << " channels of the ambient-lit quad are not sRGB(0.3 x albedo) = "
                      << str(glm::u8vec3(pixelAt(flat, 48, 32))) << " at the centre";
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
