// A renderer reused across frames with different light sets: growing past the initial light
// capacity (1024) and shrinking back gives the same pixels as a fresh renderer, for every
// technique (the lights buffer is reallocated and rebound between frames); and changed colours
// reach the GPU although only positions are uploaded every frame.
#include <fmt/format.h>

#include "core/mesh_builder.h"
#include "gpu_test_util.h"

namespace unilight::test {
namespace {

class LightGrowthTest : public GpuTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(LightGrowthTest, ReusedRendererMatchesFreshOneAfterGrowing) {
  const Scene scene = core::makeFlatQuadScene(20.0f, 8);
  const glm::vec3 lo(-10.0f, 0.5f, -10.0f), hi(10.0f, 4.0f, 10.0f);
  const LightSet few = LightSet::procedural({.count = 12, .seed = 3}, lo, hi);
  const LightSet many = LightSet::procedural({.count = 1100, .seed = 4, .radius = 3.0f}, lo, hi);
  Camera camera;
  camera.position = {0.0f, 11.0f, 13.0f};
  const RendererOptions ro{.technique = tech(GetParam()), .width = 64, .height = 48};

  auto reused = engine().createRenderer(scene, ro);
  reused->renderFrame(camera, few, 0.5);
  const Image before = reused->readback();
  reused->renderFrame(camera, many, 0.5);
  const Image grown = reused->readback();
  reused->renderFrame(camera, few, 0.5);
  const Image after = reused->readback();
  reused.reset();

  const Image freshFew = render(scene, ro, camera, few, 1, 0.5);
  const Image freshMany = render(scene, ro, camera, many, 1, 0.5);
  EXPECT_EQ(maxChannelDifference(before, freshFew), 0) << "first frame differs from a fresh renderer";
  EXPECT_EQ(maxChannelDifference(grown, freshMany), 0) << "1100 lights after 12 differ from a fresh renderer";
  EXPECT_EQ(maxChannelDifference(after, freshFew), 0) << "12 lights after 1100 differ from a fresh renderer";
  EXPECT_GT(maxChannelDifference(before, grown), 2) << "the two light sets should look different";
}

// Colours and attenuation are uploaded only when the light set's revision changes (positions every
// frame): a same-sized set with other colours, a copy, and a set grown by add() must all show.
TEST_P(LightGrowthTest, ChangedColoursAreUploadedAgain) {
  const Scene scene = core::makeFlatQuadScene(20.0f, 8);
  const glm::vec3 lo(-10.0f, 0.5f, -10.0f), hi(10.0f, 4.0f, 10.0f);
  const LightSet warm = LightSet::procedural({.count = 12, .seed = 3}, lo, hi);
  std::vector<PointLight> blue(warm.lights().begin(), warm.lights().end());
  for (PointLight& l : blue) l.color = {0.1f, 0.2f, 1.0f};
  const LightSet cold(blue);
  LightSet grown = warm;
  EXPECT_EQ(grown.revision(), warm.revision()) << "a copy has the same content";
  grown.add(PointLight{.position = {0.0f, 1.0f, 0.0f}, .color = {1.0f, 1.0f, 1.0f}, .intensity = 4.0f});
  EXPECT_NE(grown.revision(), warm.revision());
  Camera camera;
  camera.position = {0.0f, 11.0f, 13.0f};
  const RendererOptions ro{.technique = tech(GetParam()), .width = 64, .height = 48};

  auto reused = engine().createRenderer(scene, ro);
  std::vector<Image> seen;
  for (const LightSet* set : {&warm, &cold, &warm, static_cast<const LightSet*>(&grown)}) {
    reused->renderFrame(camera, *set, 0.5);
    seen.push_back(reused->readback());
  }
  reused.reset();
  const Image freshWarm = render(scene, ro, camera, warm, 1, 0.5);
  const Image freshCold = render(scene, ro, camera, cold, 1, 0.5);
  const Image freshGrown = render(scene, ro, camera, grown, 1, 0.5);
  EXPECT_GT(maxChannelDifference(freshWarm, freshCold), 2) << "the two colour sets should look different";
  EXPECT_EQ(maxChannelDifference(seen[0], freshWarm), 0);
  EXPECT_EQ(maxChannelDifference(seen[1], freshCold), 0) << "new colours were not uploaded";
  EXPECT_EQ(maxChannelDifference(seen[2], freshWarm), 0) << "the first colours were not uploaded again";
  EXPECT_EQ(maxChannelDifference(seen[3], freshGrown), 0) << "the added light was not uploaded";
}

INSTANTIATE_TEST_SUITE_P(AllTechniques, LightGrowthTest, ::testing::ValuesIn(techniqueNames()),
                         [](const auto& info) { return testName(info.param); });

}  // namespace
}  // namespace unilight::test
