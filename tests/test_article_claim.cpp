// The article's claim, measured: a light 0.5 m above the middle of a large two-triangle quad lights
// the middle under per-pixel (unified) lighting, while per-vertex lighting, which only sees the
// light from the far corners at a grazing angle, leaves it dark.
#include <fmt/format.h>

#include "core/mesh_builder.h"
#include "gpu_test_util.h"

namespace unilight::test {
namespace {

constexpr uint32_t kWidth = 96, kHeight = 64;

class ArticleClaimTest : public GpuTest {};

TEST_F(ArticleClaimTest, UnifiedLightsTheMiddleOfALargeTriangleAndVertexDoesNot) {
  const Scene scene = core::makeFlatQuadScene(40.0f, 1);
  ASSERT_EQ(scene.indices.size(), 6u);  // two triangles
  PointLight light;
  light.position = {0.0f, 0.5f, 0.0f};
  light.intensity = 1.0f;
  const LightSet lights({light});
  Camera camera;
  camera.position = {0.0f, 8.0f, 4.0f};
  camera.target = {0.0f, 0.0f, 0.0f};

  const CameraMatrices cm = cameraMatrices(camera, scene.bounds, kWidth, kHeight);
  auto centre = projectToPixel(cm, glm::vec3(0.0f));
  ASSERT_TRUE(centre);
  const int cx = int(std::floor(centre->x)), cy = int(std::floor(centre->y));
  // A 5 x 5 window around the pixel under the light.
  auto windowMean = [&](const Image& image) { return meanBrightness(image, cx - 2, cy - 2, cx + 3, cy + 3); };

  const Image unified = render(scene, {.technique = Technique::Unified, .width = kWidth, .height = kHeight}, camera, lights);
  const Image vertex = render(scene, {.technique = Technique::Vertex, .width = kWidth, .height = kHeight}, camera, lights);
  const double u = windowMean(unified), v = windowMean(vertex);
  RecordProperty("unified_centre_mean", fmt::format("{:.2f}", u));
  RecordProperty("vertex_centre_mean", fmt::format("{:.2f}", v));
  EXPECT_GT(u, 200.0) << "unified should light the middle (0.5 m under the light: att x N.L = 2)";
  EXPECT_GT(u, 4.0 * v) << fmt::format("unified {:.2f} vs vertex {:.2f}", u, v);
  EXPECT_LT(v, 20.0) << "vertex lighting sees the light only from the corners, 28 m away";
}

}  // namespace
}  // namespace unilight::test
