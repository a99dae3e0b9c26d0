// Every culled technique must reproduce brute-force `unified` within 2/255 per channel: on the
// built-in courtyard at several light counts and radii (tiny and huge), with lights behind the
// camera and straddling the near plane, and when the light lists overflow and must grow.
#include <cstdlib>

#include "core/culling_reference.h"
#include "core/mesh_builder.h"
#include "gpu_test_util.h"
#include "techniques/testing.h"

namespace unilight::test {
namespace {

constexpr uint32_t kW = 128, kH = 80;

std::vector<std::string> culledTechniques() {
  std::vector<std::string> out;
  for (const auto& n : techniqueNames())
    if (techniqueIsCulled(n)) out.push_back(n);
  return out;
}

class CulledTest : public GpuTest {
 protected:
  void expectAllMatchUnified(const Scene& scene, const Camera& cam, const LightSet& lights,
                             RendererOptions options = {}) {
    options.width = kW;
    options.height = kH;
    options.technique = Technique::Unified;
    Image reference = render(scene, options, cam, lights, 2);
    for (const auto& t : culledTechniques()) {
      options.technique = tech(t);
      Image img = render(scene, options, cam, lights, 2);
      EXPECT_TRUE(matchesUnified(t, reference, img));
    }
  }
};

TEST_F(CulledTest, MatchBruteForceAtSeveralCountsAndRadii) {
  Scene scene = makeCourtyardScene({.textureSize = 64});
  for (auto [count, radius] : {std::pair{16u, 0.0f}, {300u, 2.0f}, {300u, 0.05f}, {40u, 500.0f}}) {
    LightSet lights = LightSet::procedural({.count = count, .seed = 7, .radius = radius}, scene.bounds.min,
                                           scene.bounds.max);
    SCOPED_TRACE(::testing::Message() << count << " lights, radius " << radius);
    expectAllMatchUnified(scene, *scene.camera, lights);
  }
}

TEST_F(CulledTest, LightsBehindTheCameraAndAcrossTheNearPlane) {
  Scene scene = makeCourtyardScene({.textureSize = 64});
  Camera cam = *scene.camera;
  glm::vec3 forward = glm::normalize(cam.target - cam.position);
  std::vector<PointLight> v;
  for (int i = 0; i < 6; ++i) {
    PointLight behind;
    behind.position = cam.position - forward * (0.5f + float(i)) + glm::vec3(0.3f * float(i), -1.0f, 0.0f);
    behind.range = 4.0f + float(i);
    behind.intensity = 2.0f;
    v.push_back(behind);
    PointLight straddling;  // its sphere crosses the near plane
    straddling.position = cam.position + forward * (cam.nearPlane * 0.5f) + glm::vec3(0.2f * float(i), 0, 0);
    straddling.range = 3.0f;
    straddling.intensity = 1.0f;
    straddling.color = glm::vec3(0.2f, 0.5f, 1.0f);
    v.push_back(straddling);
  }
  expectAllMatchUnified(scene, cam, LightSet(v), RendererOptions{.specular = true});
}

TEST_F(CulledTest, OverflowingListsGrowAndDropNoLight) {
  Scene scene = makeCourtyardScene({.textureSize = 64});
  LightSet lights = LightSet::procedural({.count = 200, .seed = 3, .radius = 6.0f}, scene.bounds.min,
                                         scene.bounds.max);
  RendererOptions o;
  o.width = kW;
  o.height = kH;
  o.technique = Technique::Unified;
  Image reference = render(scene, o, *scene.camera, lights);
  for (const auto& t : {"tiled", "clustered", "deferred", "visibility-compute"}) {
    o.technique = tech(t);
    // Capacity 1: every list (and the compute raster's block list) overflows at first.
    auto r = techniques::createRendererForTesting(engine(), scene, o, {.initialListCapacity = 1});
    FrameStats s = r->renderFrame(*scene.camera, lights, 0.0);
    EXPECT_GT(s.listGrowths, 0u) << t << ": lists of capacity 1 must have grown";
    EXPECT_TRUE(matchesUnified(t, reference, r->readback())) << t << " dropped lights or triangles";
    FrameStats again = r->renderFrame(*scene.camera, lights, 0.0);
    EXPECT_EQ(again.listGrowths, 0u) << t << ": grown lists must hold the next frame";
  }
}

// The compute rasterizer's clipping: a 2 km quad of two triangles seen from 3 cm above it (its
// near vertices lie behind the camera; clipped at the near plane they land beyond the guard
// band), and a camera inside the courtyard's geometry looking down steeply. visibility-compute
// must cover the pixels the fixed-function raster (unified) covers, within its documented ties.
// (Without clipping, both views fail: half and all of the pixels.)
TEST_F(CulledTest, ComputeRasterClipsAtTheNearPlaneAndGuardBand) {
  const Scene quad = core::makeFlatQuadScene(2000.0f, 1);
  const LightSet lights = LightSet::procedural({.count = 40, .seed = 9, .radius = 8.0f},
                                               glm::vec3(-20.0f, 0.05f, -30.0f), glm::vec3(20.0f, 1.0f, 0.0f));
  Camera grazing;
  grazing.position = {0.3f, 0.03f, 1.0f};
  grazing.target = {0.0f, 0.0f, -50.0f};
  grazing.nearPlane = 0.01f;
  grazing.farPlane = 3000.0f;
  RendererOptions o{.technique = Technique::Unified, .width = kW, .height = kH, .ambient = 0.2f};
  const Image reference = render(quad, o, grazing, lights);
  o.technique = Technique::VisibilityCompute;
  const Image img = render(quad, o, grazing, lights);
  EXPECT_TRUE(matchesUnified("visibility-compute", reference, img)) << "grazing view of a 2 km quad";
  EXPECT_GT(pixelsOver(Image{kW, kH, std::vector<uint8_t>(size_t(kW) * kH * 4, 0)}, reference, 10), size_t(kW) * kH / 4)
      << "the floor must fill a good part of the view (else the test shows nothing)";

  const Scene courtyard = makeCourtyardScene({.textureSize = 64});
  Camera steep;
  steep.position = {1.0f, 0.4f, 2.0f};
  steep.target = {1.5f, -3.0f, 1.0f};
  o.technique = Technique::Unified;
  const LightSet more = LightSet::procedural({.count = 300, .seed = 4, .radius = 2.0f}, courtyard.bounds.min,
                                             courtyard.bounds.max);
  const Image ref2 = render(courtyard, o, steep, more);
  o.technique = Technique::VisibilityCompute;
  EXPECT_TRUE(matchesUnified("visibility-compute", ref2, render(courtyard, o, steep, more))) << "steep view";
}

TEST_F(CulledTest, LightCountViewShowsFewerLightsThanBruteForce) {
  Scene scene = makeCourtyardScene({.textureSize = 64});
  LightSet lights = LightSet::procedural({.count = 500, .seed = 5, .radius = 1.5f}, scene.bounds.min,
                                         scene.bounds.max);
  for (const auto& t : culledTechniques()) {
    RendererOptions o{.technique = tech(t), .width = kW, .height = kH, .view = ViewMode::LightCount};
    auto r = engine().createRenderer(scene, o);
    r->renderFrame(*scene.camera, lights, 0.0);
    LightCountStats s = r->lightCountStats();
    EXPECT_GT(s.max, 0u) << t;
    EXPECT_LT(s.mean, 500.0) << t << ": culling must evaluate fewer lights than brute force";
  }
}

TEST(CulledInput, TooManyLightsAndBadRadiiAreErrors) {
  Aabb b;
  b.extend(glm::vec3(0));
  b.extend(glm::vec3(1));
  EXPECT_THROW(LightSet::procedural({.count = 2000000000ull}, b.min, b.max), Error);
  for (float r : {-1.0f, std::nanf(""), INFINITY}) {
    PointLight l;
    l.range = r;
    try {
      validateLight(l, 3);
      ADD_FAILURE() << "range " << r << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
      EXPECT_NE(std::string(e.what()).find("range"), std::string::npos);
    }
  }
}

TEST(CpuCulling, SphereBoxIsConservativeAndTight) {
  Aabb box;
  box.extend(glm::vec3(0));
  box.extend(glm::vec3(1));
  EXPECT_TRUE(core::sphereTouchesBox(glm::vec3(0.5f), 0.01f, box));
  EXPECT_TRUE(core::sphereTouchesBox(glm::vec3(1.5f, 0.5f, 0.5f), 0.51f, box));
  EXPECT_FALSE(core::sphereTouchesBox(glm::vec3(1.5f, 0.5f, 0.5f), 0.49f, box));
  EXPECT_FALSE(core::sphereTouchesBox(glm::vec3(2.0f, 2.0f, 2.0f), 1.7f, box));  // corner: sqrt(3) = 1.732
  EXPECT_TRUE(core::sphereTouchesBox(glm::vec3(2.0f, 2.0f, 2.0f), 1.74f, box));
}

}  // namespace
}  // namespace unilight::test
