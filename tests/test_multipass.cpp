// Pins normalmap's multi-pass accumulation: N lights over ceil(N / K) additive passes give the same
// image as unified's single loop, within 2/255 per channel at every pixel, on a finely tessellated
// flat-normal quad (where the two evaluate the same equation, in tangent vs world space).
#include <fmt/format.h>

#include "core/mesh_builder.h"
#include "gpu_test_util.h"

namespace unilight::test {
namespace {

constexpr int kTolerance = 2;
constexpr uint32_t kWidth = 96, kHeight = 64;

struct MultipassCase {
  uint32_t lights;
  uint32_t lightsPerPass;
  float ambient = 0.0f;   // normalmap adds it in the first pass only
  bool specular = false;
};
void PrintTo(const MultipassCase& c, std::ostream* os) {
  *os << "N = " << c.lights << ", K = " << c.lightsPerPass << ", ambient " << c.ambient
      << (c.specular ? ", specular" : "");
}

class MultipassTest : public GpuTest, public ::testing::WithParamInterface<MultipassCase> {};

TEST_P(MultipassTest, NormalmapPassesMatchUnified) {
  const MultipassCase& tc = GetParam();
  const Scene scene = core::makeFlatQuadScene(20.0f, 64);
  // The quad's bounds lifted: procedural lights land at y in [0.5 + 0.04 * 3.5, 0.5 + 0.6 * 3.5].
  const glm::vec3 lo(scene.bounds.min.x, 0.5f, scene.bounds.min.z);
  const glm::vec3 hi(scene.bounds.max.x, 4.0f, scene.bounds.max.z);
  const LightSet lights = LightSet::procedural({.count = tc.lights, .seed = 7, .animate = true}, lo, hi);
  ASSERT_EQ(lights.size(), tc.lights);
  Camera camera;
  camera.position = {0.0f, 11.0f, 13.0f};
  camera.target = {0.0f, 0.0f, -1.0f};
  const double t = 0.75;  // animated lights: both techniques see the same positions

  RendererOptions ro{.technique = Technique::Unified, .width = kWidth, .height = kHeight, .specular = tc.specular,
                     .ambient = tc.ambient};
  ro.lightsPerPass = tc.lightsPerPass;
  const Image unified = render(scene, ro, camera, lights, 1, t);
  ro.technique = Technique::Normalmap;
  const Image normalmap = render(scene, ro, camera, lights, 1, t);

  uint32_t wx = 0, wy = 0;
  const int worst = maxChannelDifference(unified, normalmap, &wx, &wy);
  EXPECT_LE(worst, kTolerance) << fmt::format(
      "N = {}, K = {} ({} passes): worst difference {}/255 at pixel ({}, {}): unified {}, normalmap {}",
      tc.lights, tc.lightsPerPass, (tc.lights + tc.lightsPerPass - 1) / tc.lightsPerPass, worst, wx,
      wy, str(glm::u8vec3(pixelAt(unified, wx, wy))), str(glm::u8vec3(pixelAt(normalmap, wx, wy))));
  // Not vacuous: the quad is lit over a good part of the image.
  if (tc.lights > 0 || tc.ambient > 0.0f) {
    EXPECT_GT(meanBrightness(unified, 0, 0, kWidth, kHeight), 10.0);
  }
}

INSTANTIATE_TEST_SUITE_P(PassCounts, MultipassTest,
                         ::testing::Values(MultipassCase{1, 4}, MultipassCase{4, 4}, MultipassCase{5, 4},
                                           MultipassCase{37, 4}, MultipassCase{3, 3},
                                           MultipassCase{4, 3}, MultipassCase{37, 3},
                                           // Ambient must be added once, not once per pass.
                                           MultipassCase{0, 4, 0.1f}, MultipassCase{9, 4, 0.1f, true}),
                         [](const auto& info) {
                           return fmt::format("N{}_K{}{}{}", info.param.lights, info.param.lightsPerPass,
                                              info.param.ambient > 0.0f ? "_ambient" : "",
                                              info.param.specular ? "_specular" : "");
                         });

}  // namespace
}  // namespace unilight::test
