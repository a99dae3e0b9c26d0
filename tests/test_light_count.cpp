// The light-count view counts every light a pixel evaluates: its list's and the directional
// lights, which no list holds and every pixel adds (lighting.glsl's accumulateDirectionalLights).
// So does the exact count (countLightsInRange) it is measured against.
//
// Scene: a 12 m floor filling the view from above; a point light whose range covers all of it, a
// directional light, and a short point light far outside the view. Every pixel evaluates exactly
// two lights, in every culled technique.
#include "core/mesh_builder.h"
#include "gpu_test_util.h"

namespace unilight::test {
namespace {

constexpr uint32_t kW = 96, kH = 64;

class LightCountTest : public GpuTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(LightCountTest, DirectionalLightsAreCountedAtEveryPixel) {
  const std::string& t = GetParam();
  const Scene scene = core::makeFlatQuadScene(12.0f, 4);
  Camera camera;
  camera.position = {0.1f, 4.0f, 0.05f};
  camera.target = {0.1f, 0.0f, 0.05f};
  camera.fovYDegrees = 60.0f;
  PointLight wide;
  wide.position = {0.3f, 2.0f, -0.2f};
  wide.range = 100.0f;
  PointLight sun;
  sun.type = LightType::Directional;
  sun.direction = {0.2f, -1.0f, 0.1f};
  sun.intensity = 0.3f;
  PointLight faraway;
  faraway.position = {60.0f, 1.0f, 0.0f};
  faraway.range = 1.0f;
  const LightSet lights({wide, sun, faraway});
  RendererOptions o{.technique = tech(t), .width = kW, .height = kH, .ambient = 0.0f, .view = ViewMode::LightCount};
  auto renderer = engine().createRenderer(scene, o);
  renderer->renderFrame(camera, lights, 0.0);
  const LightCountStats counted = renderer->lightCountStats();
  EXPECT_EQ(counted.max, 2u);
  EXPECT_EQ(counted.total, 2u * kW * kH) << "mean " << counted.mean;
  if (t == "visibility-compute") return;  // no depth image for the exact count (Renderer::countLightsInRange)
  const LightCountStats exact = renderer->countLightsInRange();
  EXPECT_EQ(exact.max, 2u);
  EXPECT_EQ(exact.total, 2u * kW * kH) << "mean " << exact.mean;
}

std::vector<std::string> culledTechniqueNames() {
  std::vector<std::string> names;
  for (const std::string& n : techniqueNames())
    if (techniqueIsCulled(n)) names.push_back(n);
  return names;
}

INSTANTIATE_TEST_SUITE_P(CulledTechniques, LightCountTest, ::testing::ValuesIn(culledTechniqueNames()),
                         [](const auto& info) { return testName(info.param); });

}  // namespace
}  // namespace unilight::test
