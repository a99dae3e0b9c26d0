// Every culled technique must reproduce brute-force `unified` within 2/255 per channel
// (matchesUnified): on the built-in courtyard when every light reaches everything, with lights
// behind the camera and straddling the near plane, when the light lists overflow and must grow;
// and where culling matters: from three cameras (one inside a dense cluster of lights), with up
// to 5,000 lights (two coarse segments) whose lists hold under 5% of them, and at sizes with
// partial tiles and one-pixel-wide images.
#include <cstdlib>

#include "core/culling_reference.h"
#include "core/mesh_builder.h"
#include "gpu_test_util.h"
#include "independent_camera.h"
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

// Every list holds every light: 16 lights of derived range (~190 m) and 40 of 500 m.
TEST_F(CulledTest, MatchBruteForceWhenEveryLightReachesEverything) {
  Scene scene = makeCourtyardScene({.textureSize = 64});
  for (auto [count, radius] : {std::pair{16u, 0.0f}, {40u, 500.0f}}) {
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
  for (const std::string& t : culledTechniques()) {
    o.technique = tech(t);
    if (t == "unified-culled") {
      // Its per-draw lists come from the CPU into an upload buffer that grows by itself (its
      // README): a frame of 2 lights sizes it small, then the 200 must all arrive.
      auto r = engine().createRenderer(scene, o);
      r->renderFrame(*scene.camera, LightSet({lights[0], lights[1]}), 0.0);
      r->renderFrame(*scene.camera, lights, 0.0);
      EXPECT_TRUE(matchesUnified(t, reference, r->readback())) << t << " dropped lights after its lists grew";
      continue;
    }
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

// The compute raster's visibility buffer is cleared every frame: a renderer that has drawn a view
// close to the geometry then draws the courtyard's own view, at an odd pixel count; a stale word
// would keep the nearer surface of the first view. (Without the clear, 6,997 of its 10,449 pixels
// differ.)
TEST_F(CulledTest, ComputeRasterClearsItsBufferEveryFrame) {
  const Scene scene = makeCourtyardScene({.textureSize = 64});
  const LightSet lights = LightSet::procedural({.count = 60, .seed = 5, .radius = 6.0f}, scene.bounds.min,
                                               scene.bounds.max);
  Camera close;
  close.position = {1.0f, 0.4f, 2.0f};
  close.target = {1.5f, -3.0f, 1.0f};
  RendererOptions o{.technique = Technique::VisibilityCompute, .width = kW + 1, .height = kH + 1};
  auto r = engine().createRenderer(scene, o);
  r->renderFrame(close, lights, 0.0);
  r->renderFrame(*scene.camera, lights, 0.0);
  auto fresh = engine().createRenderer(scene, o);
  fresh->renderFrame(*scene.camera, lights, 0.0);
  EXPECT_EQ(pixelsOver(r->readback(), fresh->readback(), 0), 0u) << "the second frame kept some of the first";
}

// ---- Cases where culling matters, per technique ------------------------------------------------

// Three views of the courtyard: its own camera, a low one from the far side, and one standing
// inside a dense cluster of short lights.
struct CullingView {
  const char* name;
  Camera camera;
  LightSet lights;
  double maxListFraction;  // mean lights per pixel / light count must stay below this
};

// Eight lights of 1 m resting on the floor (y = 0) where the view's rays through a spread of
// pixels meet it, so that each of the first light indices reaches pixels (a culler that drops
// any one of them changes the image), then `rest`.
LightSet withLightsInView(const Camera& camera, const LightSet& rest) {
  const IndependentCamera cam(camera, kW, kH);
  std::vector<PointLight> v;
  for (int k = 0; k < 8; ++k) {
    const std::optional<glm::dvec3> p =
        cam.pixelOnPlane(uint32_t(kW * (0.1 + 0.1 * k)), uint32_t(kH * (0.6 + 0.05 * (k % 4))), glm::dvec3(0, 1, 0), 0.0);
    if (!p) throw std::runtime_error("a floor light's pixel sees no floor");
    PointLight l;
    l.position = glm::vec3(*p) + glm::vec3(0.0f, 0.2f, 0.0f);
    l.range = 1.0f;
    l.intensity = 0.4f;
    l.color = glm::vec3(0.3f + 0.1f * float(k % 3), 1.0f - 0.1f * float(k), 0.5f);
    v.push_back(l);
  }
  v.insert(v.end(), rest.lights().begin(), rest.lights().end());
  return LightSet(v);
}

std::vector<CullingView> cullingViews(const Scene& scene) {
  std::vector<CullingView> views;
  const Camera own = *scene.camera;
  Camera low;
  low.position = {12.0f, 1.2f, -10.0f};
  low.target = {-4.0f, 1.0f, 6.0f};
  low.nearPlane = 0.1f;
  Camera inCluster;
  inCluster.position = {-6.0f, 1.5f, 4.0f};
  inCluster.target = {2.0f, 1.0f, -2.0f};
  inCluster.nearPlane = 0.1f;
  // 600 lights of 0.7 m in a 3 x 2 x 3 m box around the camera, 1,400 of 1.2 m everywhere.
  const LightSet dense = LightSet::procedural({.count = 600, .seed = 23, .radius = 0.7f},
                                              inCluster.position - glm::vec3(1.5f, 1.0f, 1.5f),
                                              inCluster.position + glm::vec3(1.5f, 1.0f, 1.5f));
  std::vector<PointLight> cluster(dense.lights().begin(), dense.lights().end());
  const LightSet sparse =
      LightSet::procedural({.count = 1400, .seed = 24, .radius = 1.2f}, scene.bounds.min, scene.bounds.max);
  cluster.insert(cluster.end(), sparse.lights().begin(), sparse.lights().end());
  views.push_back({"own camera, 2,000 lights of 0.6 m", own,
                   withLightsInView(own, LightSet::procedural({.count = 2000, .seed = 21, .radius = 0.6f},
                                                              scene.bounds.min, scene.bounds.max)),
                   0.05});
  // 5,000 lights: past one coarse segment (UL_COARSE_SEGMENT = 4,096), merged in order per tile.
  views.push_back({"low camera, 5,000 lights of 0.5 m", low,
                   withLightsInView(low, LightSet::procedural({.count = 5000, .seed = 22, .radius = 0.5f},
                                                              scene.bounds.min, scene.bounds.max)),
                   0.05});
  views.push_back({"inside a cluster of 600 lights", inCluster, withLightsInView(inCluster, LightSet(cluster)), 0.05});
  return views;
}

class CullingMattersTest : public GpuTest, public ::testing::WithParamInterface<std::string> {};

// The lists hold a small fraction of the lights (so culling removes most of them), and the image
// still matches brute force.
TEST_P(CullingMattersTest, SparseListsMatchBruteForceFromThreeCameras) {
  const std::string& t = GetParam();
  const Scene scene = makeCourtyardScene({.textureSize = 64});
  for (const CullingView& v : cullingViews(scene)) {
    SCOPED_TRACE(v.name);
    RendererOptions o{.technique = Technique::Unified, .width = kW, .height = kH, .specular = true, .ambient = 0.02f};
    const Image reference = render(scene, o, v.camera, v.lights);
    o.technique = tech(t);
    EXPECT_TRUE(matchesUnified(t, reference, render(scene, o, v.camera, v.lights)));
    o.view = ViewMode::LightCount;
    auto r = engine().createRenderer(scene, o);
    r->renderFrame(v.camera, v.lights, 0.0);
    const LightCountStats stats = r->lightCountStats();
    const double fraction = stats.mean / double(v.lights.size());
    std::printf("%s, %s: %zu lights, mean %.2f lights a pixel (%.3f%%), max %u\n", t.c_str(), v.name,
                v.lights.size(), stats.mean, 100.0 * fraction, stats.max);
    EXPECT_GT(stats.mean, 0.5) << "some lights must reach the view";
    EXPECT_LT(fraction, v.maxListFraction) << "mean list length " << stats.mean << " of " << v.lights.size()
                                           << " lights: culling removes too little";
  }
}

// Sizes that are not multiples of the 16 px tile, the 32 px cluster tile or the 128 px coarse
// tile, and one-pixel-wide images: the partial tiles on the right and bottom edges must get their
// lists (a dispatch that drops them leaves those pixels unlit).
TEST_P(CullingMattersTest, EdgeSizesMatchBruteForce) {
  const std::string& t = GetParam();
  const Scene scene = makeCourtyardScene({.textureSize = 64});
  const LightSet lights =
      LightSet::procedural({.count = 800, .seed = 21, .radius = 1.5f}, scene.bounds.min, scene.bounds.max);
  for (auto [w, h] : {std::pair<uint32_t, uint32_t>{97, 61}, {1, 300}, {300, 1}, {200, 136}}) {
    SCOPED_TRACE(::testing::Message() << w << "x" << h);
    RendererOptions o{.technique = Technique::Unified, .width = w, .height = h, .ambient = 0.02f};
    const Image reference = render(scene, o, *scene.camera, lights);
    o.technique = tech(t);
    const Image img = render(scene, o, *scene.camera, lights);
    ASSERT_EQ(img.width, w);
    ASSERT_EQ(img.height, h);
    EXPECT_TRUE(matchesUnified(t, reference, img));
  }
}

INSTANTIATE_TEST_SUITE_P(Culled, CullingMattersTest, ::testing::ValuesIn(culledTechniques()),
                         [](const auto& info) { return testName(info.param); });

// llvmpipe ends a shader invocation's loops after 65,535 iterations in all, silently: on a CPU
// device a frame that would shade more than 50,000 lights in one loop is refused with the reason,
// for a brute-force technique by its light count, for a culled one by its longest list.
TEST_F(CulledTest, CpuDevicesRefuseLoopsPastLlvmpipesBudget) {
  if (engine().device().type != "CPU") GTEST_SKIP() << "GPUs have no loop budget";
  const Scene scene = makeCourtyardScene({.textureSize = 32});
  const LightSet many = LightSet::procedural({.count = 60000, .seed = 4, .radius = 100.0f}, scene.bounds.min,
                                             scene.bounds.max);
  for (Technique t : {Technique::Unified, Technique::Tiled}) {
    auto r = engine().createRenderer(scene, {.technique = t, .width = 16, .height = 16});
    try {
      r->renderFrame(*scene.camera, many, 0.0);
      ADD_FAILURE() << techniqueName(t) << ": 60,000 lights in one loop accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
      EXPECT_NE(std::string(e.what()).find("65,535"), std::string::npos) << e.what();
    }
    EXPECT_THROW(r->readback(), Error) << techniqueName(t) << ": a refused frame must not be read back";
  }
  // 50,000 in one loop are shaded.
  const LightSet fewer = LightSet::procedural({.count = 50000, .seed = 4, .radius = 100.0f}, scene.bounds.min,
                                              scene.bounds.max);
  auto r = engine().createRenderer(scene, {.technique = Technique::Tiled, .width = 16, .height = 16});
  EXPECT_EQ(r->renderFrame(*scene.camera, fewer, 0.0).longestList, 50000u);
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
