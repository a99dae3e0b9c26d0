// Orientation, from the documented conventions alone (independent_camera.h, not the renderer's
// matrices): a light to the left of the view lights the left of the image, a light above lights
// the top, each spot lands on the pixel where the camera model predicts it, and a floor seen
// level fills the image below the horizon and leaves the sky above it. A mirrored, flipped,
// transposed or mis-scaled projection, in any technique's raster or reconstruction, fails here.
#include <fmt/format.h>

#include "core/mesh_builder.h"
#include "gpu_test_util.h"  // the validation fixture and pixel access only: no camera matrices used
#include "independent_camera.h"

namespace unilight::test {
namespace {

constexpr uint32_t kW = 96, kH = 64;

// A 12 x 8 m wall on z = 0 facing +z, finely tessellated (vertex lighting needs it), white.
Scene wallScene() {
  Scene scene;
  scene.name = "wall";
  core::addDefaultTexturesAndMaterial(scene);
  core::MeshBuilder mb(scene);
  mb.addQuad(glm::vec3(-6, -4, 0), glm::vec3(12, 0, 0), glm::vec3(0, 8, 0), 96, 64, glm::vec2(1.0f), 0);
  core::finishScene(scene);
  return scene;
}

// How far a spot's centre may lie from the prediction, in pixels: the spot is a disc of ~6 px
// radius (a fronto-parallel disc projects to a disc centred on its centre's projection); vertex
// lighting interpolates across 1.1 px cells.
double spotTolerance(const std::string& technique) { return technique == "vertex" ? 1.5 : 0.5; }

struct Spot {
  const char* where;
  glm::vec2 wallPoint;  // x, y on the wall
};

class OrientationTest : public GpuTest, public ::testing::WithParamInterface<std::string> {};

// Short-range lights 25 cm in front of the wall, one a frame, ambient 0: only the spot is lit.
TEST_P(OrientationTest, SpotsLandWhereTheCameraModelPutsThem) {
  const Scene scene = wallScene();
  // Each spot lies wholly inside both views (checked below): a clipped disc would move its centroid.
  const Spot spots[] = {{"centre", {0.0f, 0.0f}},       {"left", {-2.2f, 0.0f}},      {"right", {2.6f, 0.0f}},
                        {"up", {0.0f, 1.3f}},           {"down", {0.0f, -1.7f}},      {"upper left", {-2.2f, 1.2f}},
                        {"lower right", {1.1f, -1.2f}}};
  for (const glm::vec3 eye : {glm::vec3(0.0f, 0.0f, 5.0f), glm::vec3(0.9f, -0.6f, 4.5f)}) {
    Camera camera;
    camera.position = eye;
    camera.target = glm::vec3(eye.x, eye.y, 0.0f);  // looking straight at the wall
    camera.fovYDegrees = 60.0f;
    camera.nearPlane = 0.1f;
    const IndependentCamera cam(camera, kW, kH);
    auto renderer = engine().createRenderer(scene, {.technique = tech(GetParam()), .width = kW, .height = kH});
    for (const Spot& s : spots) {
      SCOPED_TRACE(fmt::format("{} spot, camera at ({}, {}, {})", s.where, eye.x, eye.y, eye.z));
      PointLight l;
      l.position = glm::vec3(s.wallPoint, 0.25f);
      l.range = 0.6f;  // a disc of radius sqrt(0.6^2 - 0.25^2) = 0.545 m on the wall
      l.intensity = 0.3f;
      renderer->renderFrame(camera, LightSet({l}), 0.0);
      const Image image = renderer->readback();
      double sx = 0.0, sy = 0.0;
      int lit = 0;
      for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
          const glm::u8vec4 p = pixelAt(image, x, y);
          if (p.r + p.g + p.b == 0) continue;
          sx += x + 0.5;
          sy += y + 0.5;
          ++lit;
        }
      ASSERT_GT(lit, 60) << "the spot must cover ~110 pixels";
      const glm::dvec2 centre(sx / lit, sy / lit);
      const std::optional<glm::dvec2> predicted = cam.project(glm::dvec3(s.wallPoint, 0.0));
      ASSERT_TRUE(predicted);
      for (glm::dvec2 edge : {glm::dvec2(-0.6, 0), glm::dvec2(0.6, 0), glm::dvec2(0, -0.6), glm::dvec2(0, 0.6)}) {
        const std::optional<glm::dvec2> e = cam.project(glm::dvec3(glm::dvec2(s.wallPoint) + edge, 0.0));
        ASSERT_TRUE(e && e->x > 0 && e->y > 0 && e->x < kW && e->y < kH) << "the spot must lie inside the view";
      }
      EXPECT_LE(glm::length(centre - *predicted), spotTolerance(GetParam()))
          << fmt::format("spot centre at ({:.2f}, {:.2f}), predicted ({:.2f}, {:.2f})", centre.x, centre.y,
                         predicted->x, predicted->y);
      // The plain-words version of the same fact, relative to the camera.
      const double right = s.wallPoint.x - eye.x, up = s.wallPoint.y - eye.y;
      if (right < -0.5) EXPECT_LT(centre.x, kW / 2.0 - 5) << "a light to the left lights the left of the image";
      if (right > 0.5) EXPECT_GT(centre.x, kW / 2.0 + 5) << "a light to the right lights the right";
      if (up > 0.5) EXPECT_LT(centre.y, kH / 2.0 - 5) << "a light above lights the top of the image (row 0)";
      if (up < -0.5) EXPECT_GT(centre.y, kH / 2.0 + 5) << "a light below lights the bottom";
    }
  }
}

// A level view over a 40 m floor: below the projected far edge the floor (ambient 0.4, white:
// sRGB 170), above it the sky, which is what an upside-down image would swap.
TEST_P(OrientationTest, FloorBelowTheHorizonSkyAbove) {
  const Scene scene = core::makeFlatQuadScene(40.0f, 4);
  Camera camera;
  camera.position = {0.0f, 1.2f, 8.0f};
  camera.target = {0.0f, 1.2f, 0.0f};
  camera.nearPlane = 0.1f;
  const IndependentCamera cam(camera, kW, kH);
  const Image image = render(scene, {.technique = tech(GetParam()), .width = kW, .height = kH, .ambient = 0.4f}, camera,
                             LightSet{});
  const std::optional<glm::dvec2> farEdge = cam.project(glm::dvec3(0.0, 0.0, -20.0));
  ASSERT_TRUE(farEdge);
  ASSERT_GT(farEdge->y, kH / 2.0) << "the floor's far edge lies below the image centre";
  int sky = 0, floor = 0, wrong = 0;
  std::string first;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const glm::u8vec4 p = pixelAt(image, x, y);
      const double row = y + 0.5;
      bool ok = true;
      if (row < farEdge->y - 1.0) {
        ++sky;
        ok = p.r + p.g + p.b < 3 * 30;
      } else if (row > farEdge->y + 1.0) {
        ++floor;
        ok = std::abs(int(p.r) - 170) <= 1 && std::abs(int(p.g) - 170) <= 1 && std::abs(int(p.b) - 170) <= 1;
      }
      if (!ok && wrong++ < 4) first += fmt::format(" ({}, {}): {}", x, y, str(glm::u8vec3(p)));
    }
  EXPECT_GT(sky, int(kW * kH / 3));
  EXPECT_GT(floor, int(kW * kH / 4));
  EXPECT_EQ(wrong, 0) << wrong << " pixels on the wrong side of the horizon at row " << farEdge->y << ":" << first;
}

INSTANTIATE_TEST_SUITE_P(AllTechniques, OrientationTest, ::testing::ValuesIn(techniqueNames()),
                         [](const auto& info) { return testName(info.param); });

}  // namespace
}  // namespace unilight::test
