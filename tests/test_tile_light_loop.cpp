// The tile light loop (shaders/common/tile_light_loop.glsl) hands each light of a tile's list to
// the tile's pixels either through shared memory or through subgroup lanes, picked per device.
// Both must give the same image, bit for bit (the same lights summed in the same order), for every
// technique that shades with it, with specular on and off, and with lists longer than one step of
// lanes and not a multiple of it; the device's own pick must equal brute force (unified). The
// subgroup skip on or off, too.
#include "gpu_test_util.h"
#include "techniques/testing.h"

namespace unilight::test {
namespace {

constexpr uint32_t kW = 96, kH = 64;

class TileLightLoopTest : public GpuTest {
 protected:
  Image renderWith(const Scene& scene, RendererOptions o, const LightSet& lights, int32_t shadeLanes,
                   int32_t subgroupSkip = -1) {
    auto r = techniques::createRendererForTesting(engine(), scene, o,
                                                  {.shadeLanes = shadeLanes, .subgroupSkip = subgroupSkip});
    r->renderFrame(*scene.camera, lights, 0.0);
    return r->readback();
  }
};

TEST_F(TileLightLoopTest, SharedMemoryAndSubgroupLanesGiveTheSameImage) {
  const Scene scene = makeCourtyardScene({.textureSize = 64});
  // 203 lights of 6 m: lists of tens to a couple of hundred lights, most not a multiple of 4 or 8.
  const LightSet lights =
      LightSet::procedural({.count = 203, .seed = 11, .radius = 6.0f}, scene.bounds.min, scene.bounds.max);
  // visibility shades with the same code as visibility-compute (visibility_shade.glsl).
  for (bool specular : {false, true}) {
    RendererOptions o{.width = kW, .height = kH, .specular = specular};
    o.technique = Technique::Unified;
    const Image reference = renderWith(scene, o, lights, -1);
    for (const char* t : {"deferred", "visibility-compute"}) {
      if (engine().unsupportedReason(tech(t))) continue;
      SCOPED_TRACE(::testing::Message() << t << (specular ? ", specular" : ", diffuse only"));
      o.technique = tech(t);
      const Image shared = renderWith(scene, o, lights, 0);
      EXPECT_GT(pixelsOver(Image{kW, kH, std::vector<uint8_t>(size_t(kW) * kH * 4, 0)}, shared, 10), size_t(kW) * kH / 4)
          << "the lights must light a good part of the view (else the test shows nothing)";
      EXPECT_TRUE(matchesUnified(t, reference, shared)) << "shared-memory path against brute force";
      // 4: the smallest subgroup unilight runs on; 8: lavapipe's pick (its subgroup).
      for (int32_t lanes : {4, 8}) {
        const Image img = renderWith(scene, o, lights, lanes);
        EXPECT_EQ(pixelsOver(shared, img, 0), 0u) << lanes << " lanes differ from shared memory";
      }
    }
  }
}

// The subgroup skip (CPU devices' pick; GPUs walk every list light, testing each staged sphere
// first: mayReach) leaves out only lights that no pixel of the subgroup is in range of: the same
// sums in the same order, so the same pixels, on both ways of handing out the lights. Lights of
// 2.5 m: most of a list misses most subgroups. Point lights, then spots too, whose culling
// sphere bounds the cone (the apex on the sphere for the widest cones).
TEST_F(TileLightLoopTest, TheSubgroupSkipLeavesTheImageUnchanged) {
  const Scene scene = makeCourtyardScene({.textureSize = 64});
  const LightSet points =
      LightSet::procedural({.count = 300, .seed = 7, .radius = 2.5f}, scene.bounds.min, scene.bounds.max);
  std::vector<PointLight> mixed(points.lights().begin(), points.lights().end());
  for (size_t i = 0; i < mixed.size(); i += 2) {  // every other light a spot, pointing down and around
    mixed[i].type = LightType::Spot;
    const float a = float(i) * 0.37f;
    mixed[i].direction = glm::normalize(glm::vec3(std::cos(a), -1.5f, std::sin(a)));
    mixed[i].innerConeAngle = 0.1f + 0.001f * float(i % 300);
    mixed[i].outerConeAngle = 0.45f + 0.002f * float(i % 300);
  }
  const LightSet spots{std::move(mixed)};
  RendererOptions o{.width = kW, .height = kH, .specular = true};
  for (const LightSet* lights : {&points, &spots}) {
    for (const char* t : {"deferred", "visibility-compute"}) {
      if (engine().unsupportedReason(tech(t))) continue;
      o.technique = tech(t);
      for (int32_t lanes : {0, 8}) {
        SCOPED_TRACE(::testing::Message() << t << ", " << lanes << " lanes" << (lights == &spots ? ", spots" : ""));
        const Image walked = renderWith(scene, o, *lights, lanes, 0);
        EXPECT_GT(pixelsOver(Image{kW, kH, std::vector<uint8_t>(size_t(kW) * kH * 4, 0)}, walked, 10),
                  size_t(kW) * kH / 8)
            << "the lights must light a part of the view (else the test shows nothing)";
        EXPECT_EQ(pixelsOver(walked, renderWith(scene, o, *lights, lanes, 1), 0), 0u) << "the skip changed pixels";
      }
    }
  }
}

}  // namespace
}  // namespace unilight::test
