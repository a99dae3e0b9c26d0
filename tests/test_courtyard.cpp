// Every registered technique renders the built-in courtyard with validation on: no validation
// message (checked by the fixture) and a lit, non-black image.
#include <fmt/format.h>

#include "gpu_test_util.h"

namespace unilight::test {
namespace {

class CourtyardTest : public GpuTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(CourtyardTest, RendersWithoutValidationMessages) {
  static const Scene scene = makeCourtyardScene();  // deterministic: built once for all techniques
  const LightSet lights = LightSet::procedural({.count = 16}, scene.bounds.min, scene.bounds.max);
  const Camera camera = scene.camera ? *scene.camera : frameBounds(scene.bounds);
  RendererOptions ro{.technique = GetParam(), .width = 96, .height = 64};
  const Image image = render(scene, ro, camera, lights, /*frames=*/2);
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

INSTANTIATE_TEST_SUITE_P(AllTechniques, CourtyardTest, ::testing::ValuesIn(techniqueNames()),
                         [](const auto& info) { return testName(info.param); });

}  // namespace
}  // namespace unilight::test
