// The lighting pipelines a renderer specializes to what its frame holds (docs/benchmarks.md,
// lavapipe 2026-12-15, branch cpu3): a variant must light exactly as the general pipeline does,
// and must be there whenever the frame needs it. Here: deferred's G-buffer keeps its PBR channels
// (surface, emissive) for an emitting material under Lambert shading, where it drops them for a
// scene that does not emit.
#include "core/mesh_builder.h"
#include "gpu_test_util.h"

namespace unilight::test {
namespace {

class LightingVariantsTest : public GpuTest {};

Camera overFloor() {
  Camera c;
  c.position = {0.1f, 2.0f, 0.05f};  // the floor fills most of the view
  c.target = {0.1f, 0.0f, 0.05f};
  c.fovYDegrees = 70.0f;
  c.nearPlane = 0.1f;
  return c;
}

TEST_F(LightingVariantsTest, DeferredKeepsEmissionUnderLambertShading) {
  Scene scene = core::makeFlatQuadScene(2.0f, 4);
  const LightSet lights = LightSet::procedural({.count = 6, .seed = 3, .intensity = 0.3f, .radius = 2.0f, .animate = false},
                                               scene.bounds.min, scene.bounds.max + glm::vec3(0, 1, 0));
  RendererOptions o{.technique = Technique::Unified, .width = 64, .height = 48, .shading = Shading::Lambert};
  const Image dark = render(scene, o, overFloor(), lights);
  for (Material& m : scene.materials) m.emissiveFactor = {0.3f, 0.1f, 0.05f};
  const Image reference = render(scene, o, overFloor(), lights);
  EXPECT_GT(pixelsOver(reference, dark, 8), size_t(64 * 48) / 4) << "the emission must show";
  o.technique = Technique::Deferred;
  EXPECT_TRUE(matchesUnified("deferred", reference, render(scene, o, overFloor(), lights)));
}

}  // namespace
}  // namespace unilight::test
