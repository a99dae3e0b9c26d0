// The lighting pipelines a renderer specializes to what its frame holds (docs/benchmarks.md,
// lavapipe 2026-12-15, branch cpu3): a variant must light exactly as the general pipeline does,
// and must be there whenever the frame needs it. Here: deferred's G-buffer keeps its PBR channels
// (surface, emissive) for an emitting material under Lambert shading, where it drops them for a
// scene that does not emit. And unified's loop unrolled for small counts (CPU devices' pick,
// unified.frag) sums what its one loop sums, bit for bit, for every kind of light, and a renderer
// whose count moves across the unrolled range follows it.
#include <random>

#include "core/mesh_builder.h"
#include "gpu_test_util.h"
#include "shared_types.h"
#include "techniques/testing.h"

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

// count lights of every kind on the courtyard: points of either falloff, spots, and a sun, each
// reaching much of the view.
LightSet everyKind(const Scene& scene, size_t count) {
  const LightSet points = LightSet::procedural({.count = count, .seed = 17, .radius = 6.0f, .animate = false},
                                               scene.bounds.min, scene.bounds.max);
  std::vector<PointLight> v(points.lights().begin(), points.lights().end());
  for (size_t i = 0; i < v.size(); ++i) {
    if (i % 4 == 1) {
      v[i].falloff = LightFalloff::InverseSquareWindow;
      v[i].range = 8.0f;
      v[i].intensity = 2.0f;
    } else if (i % 4 == 2) {
      v[i].type = LightType::Spot;
      v[i].direction = {0.2f, -1.0f, 0.1f};
      v[i].outerConeAngle = 0.9f;
      v[i].innerConeAngle = 0.4f;
    } else if (i % 8 == 3) {
      v[i].type = LightType::Directional;
      v[i].direction = {0.3f, -1.0f, 0.2f};
      v[i].color = glm::vec3(0.1f);
    }
  }
  return LightSet(v);
}

class UnrolledLoopTest : public GpuTest {
 protected:
  Image renderWith(const Scene& scene, const RendererOptions& o, const LightSet& lights, int32_t unroll) {
    auto r = techniques::createRendererForTesting(engine(), scene, o, {.unrollLights = unroll});
    r->renderFrame(*scene.camera, lights, 0.0);
    return r->readback();
  }
};

TEST_F(UnrolledLoopTest, LightsAsTheLoopDoesForEveryKindAndShading) {
  const Scene scene = makeCourtyardScene({.textureSize = 64});
  for (Shading shading : {Shading::Pbr, Shading::BlinnPhong}) {
    RendererOptions o{.technique = Technique::Unified, .width = 96, .height = 64, .shading = shading};
    for (size_t count : {size_t(1), size_t(7), size_t(UL_MAX_UNROLLED_LIGHTS)}) {
      SCOPED_TRACE(::testing::Message() << count << " lights, shading " << int(shading));
      const LightSet lights = everyKind(scene, count);
      const Image loop = renderWith(scene, o, lights, 0);
      const Image dark = renderWith(scene, o, LightSet(), 0);
      ASSERT_GT(pixelsOver(dark, loop, 8), size_t(96 * 64) / 8) << "the lights must light a part of the view";
      EXPECT_EQ(pixelsOver(loop, renderWith(scene, o, lights, 1), 0), 0u) << "the unrolled loop changed pixels";
    }
  }
}

// Point lights of one falloff reach the unrolled fragment shader as flat varyings, the first
// UL_MAX_VARYING_LIGHTS of them (src/techniques/unified/first_lights.glsl), the rest from the
// uniform views: as the loop, bit for bit, for either falloff, with and without the rest.
TEST_F(UnrolledLoopTest, PointLightsAsFlatVaryingsLightAsTheLoopDoes) {
  const Scene scene = makeCourtyardScene({.textureSize = 64});
  RendererOptions o{.technique = Technique::Unified, .width = 96, .height = 64, .shading = Shading::Pbr};
  for (LightFalloff falloff : {LightFalloff::Attenuation, LightFalloff::InverseSquareWindow}) {
    for (size_t count : {size_t(UL_MAX_VARYING_LIGHTS), size_t(UL_MAX_VARYING_LIGHTS + 1), size_t(UL_MAX_UNROLLED_LIGHTS)}) {
      SCOPED_TRACE(::testing::Message() << count << " lights, falloff " << int(falloff));
      const LightSet procedural = LightSet::procedural({.count = count, .seed = 23, .radius = 6.0f, .animate = false},
                                                       scene.bounds.min, scene.bounds.max);
      std::vector<PointLight> v(procedural.lights().begin(), procedural.lights().end());
      for (PointLight& l : v) l.falloff = falloff;
      const LightSet lights(v);
      const Image loop = renderWith(scene, o, lights, 0);
      ASSERT_GT(pixelsOver(renderWith(scene, o, LightSet(), 0), loop, 8), size_t(96 * 64) / 8)
          << "the lights must light a part of the view";
      EXPECT_EQ(pixelsOver(loop, renderWith(scene, o, lights, 1), 0), 0u) << "the unrolled loop changed pixels";
    }
  }
}

// One renderer, its count moving into, across and out of the unrolled range (a pipeline per
// count, and the uniform views of the light buffers): each frame as a fresh renderer's loop.
TEST_F(UnrolledLoopTest, ARendererFollowsItsCountAcrossTheUnrolledRange) {
  const Scene scene = makeCourtyardScene({.textureSize = 64});
  RendererOptions o{.technique = Technique::Unified, .width = 96, .height = 64, .shading = Shading::Pbr};
  auto renderer = techniques::createRendererForTesting(engine(), scene, o, {.unrollLights = 1});
  for (size_t count : {size_t(3), size_t(11), size_t(UL_MAX_UNROLLED_LIGHTS + 4), size_t(3), size_t(0)}) {
    SCOPED_TRACE(::testing::Message() << count << " lights");
    const LightSet lights = count > 0 ? everyKind(scene, count) : LightSet();
    renderer->renderFrame(*scene.camera, lights, 0.0);
    EXPECT_EQ(pixelsOver(renderWith(scene, o, lights, 0), renderer->readback(), 0), 0u);
  }
}

}  // namespace
}  // namespace unilight::test
