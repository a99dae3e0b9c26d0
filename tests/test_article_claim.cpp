// The article's claim, measured: a light 0.5 m above the middle of a large two-triangle quad lights
// the middle under per-pixel (unified) lighting, while per-vertex lighting, which only sees the
// light from the far corners at a grazing angle, leaves it dark. The lit pixels are held to the
// article's equation worked out here by hand (no shader header), within 1/255, at values that are
// not saturated, so an inverse-square attenuation or a missing sRGB encode would fail.
#include <fmt/format.h>

#include "core/mesh_builder.h"
#include "gpu_test_util.h"  // the validation fixture and pixel access only
#include "independent_camera.h"

namespace unilight::test {
namespace {

constexpr uint32_t kWidth = 96, kHeight = 64;

// sRGB (IEC 61966-2-1) of a linear value in [0, 1], in 1/255 steps.
double srgb255(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return 255.0 * (c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

class ArticleClaimTest : public GpuTest {};

TEST_F(ArticleClaimTest, UnifiedLightsTheMiddleOfALargeTriangleAndVertexDoesNot) {
  Scene scene = core::makeFlatQuadScene(40.0f, 1);
  ASSERT_EQ(scene.indices.size(), 6u);  // two triangles
  scene.materials.at(0).normalScale = 0.0f;  // the flat normal map gives exactly the surface normal
  PointLight light;
  light.position = {0.0f, 0.5f, 0.0f};
  light.intensity = 0.2f;  // under the light: att 1 / (A1 0.5) = 2, x 0.2 = 0.4 linear, sRGB 170
  light.color = {1.0f, 0.75f, 0.5f};
  const LightSet lights({light});
  Camera camera;
  camera.position = {0.0f, 8.0f, 4.0f};
  camera.target = {0.0f, 0.0f, 0.0f};

  const Image unified = render(scene, {.technique = Technique::Unified, .width = kWidth, .height = kHeight}, camera, lights);
  const Image vertex = render(scene, {.technique = Technique::Vertex, .width = kWidth, .height = kHeight}, camera, lights);

  // The article's C = att x max(N . L, 0) x colour, att = 1 / (A0 + A1 d + A2 d^2) = 1 / d here, at
  // the point each pixel centre sees on y = 0, for the 9 x 9 pixels around the one under the light.
  const IndependentCamera cam(camera, kWidth, kHeight);
  const std::optional<glm::dvec2> centre = cam.project(glm::dvec3(0.0));
  ASSERT_TRUE(centre);
  const int cx = int(std::floor(centre->x)), cy = int(std::floor(centre->y));
  int checked = 0, wrong = 0;
  double u = 0.0, v = 0.0;
  std::string first;
  for (int y = cy - 4; y <= cy + 4; ++y)
    for (int x = cx - 4; x <= cx + 4; ++x) {
      const std::optional<glm::dvec3> P = cam.pixelOnPlane(uint32_t(x), uint32_t(y), glm::dvec3(0, 1, 0), 0.0);
      ASSERT_TRUE(P);
      const glm::dvec3 toLight = glm::dvec3(light.position) - *P;
      const double d = glm::length(toLight), nDotL = std::max(toLight.y / d, 0.0);
      const glm::u8vec4 px = pixelAt(unified, uint32_t(x), uint32_t(y));
      for (int c = 0; c < 3; ++c) {
        const double expected = srgb255(light.intensity * light.color[c] * nDotL / d);
        ASSERT_GT(expected, 40.0);
        ASSERT_LT(expected, 230.0) << "the checked pixels must not be saturated";
        ++checked;
        if (std::fabs(expected - px[c]) > 1.5 && wrong++ < 6)
          first += fmt::format(" ({}, {}) {}: expected {:.2f}, got {};", x, y, "rgb"[c], expected, int(px[c]));
      }
      u += (double(px.r) + px.g + px.b) / 3.0;
      const glm::u8vec4 pv = pixelAt(vertex, uint32_t(x), uint32_t(y));
      v += (double(pv.r) + pv.g + pv.b) / 3.0;
    }
  u /= 81.0;
  v /= 81.0;
  RecordProperty("unified_centre_mean", fmt::format("{:.2f}", u));
  RecordProperty("vertex_centre_mean", fmt::format("{:.2f}", v));
  EXPECT_EQ(wrong, 0) << wrong << " of " << checked << " channels differ from the equation by more than 1/255:"
                      << first;
  EXPECT_GT(u, 4.0 * v) << fmt::format("unified {:.2f} vs vertex {:.2f}", u, v);
  EXPECT_LT(v, 5.0) << "vertex lighting sees the light only from the corners, 28 m away";
}

}  // namespace
}  // namespace unilight::test
