// Lights animated on the GPU: the positions the GPU computes from the uploaded motion (GpuLights'
// animation pass, and the culler's sphere pass for culled techniques) equal LightSet::positionAt,
// the same formula on the host (shaders/common/light_motion.h), within its stated tolerance at
// several times; a frame of moving lights uploads 16 bytes, an edit uploads only the lights it
// changed, and every other set is uploaded whole.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "caller_device.h"
#include "core/culling_reference.h"
#include "core/gpu_light.h"
#include "gpu_test_util.h"
#include "shared_types.h"
#include "techniques/renderer.h"

namespace unilight::test {
namespace {

namespace gs = unilight::gpu_shared;
constexpr uint64_t kMotionBytes = sizeof(gs::GpuLightMotion) + sizeof(gs::GpuLightParams);  // 80 a light
constexpr uint64_t kTimeBytes = sizeof(gs::LightAnimationConstants);                       // 16 a frame
const double kTimes[] = {0.0, 0.75, 17.25, 600.0, 3600.0};

// light_motion.h: the host and the GPU compute the same float angles; their sin and cos may differ
// by Vulkan's bound, 2^-11, times the motion's amplitude; the sum, by a few float ulps.
float tolerance(const PointLight& l) {
  return 2.0f * std::ldexp(1.0f, -11) * (std::fabs(l.motion.orbitRadius) + std::fabs(l.motion.bobHeight)) +
         4e-7f * (1.0f + glm::length(l.position) + effectiveRange(l));
}

// The largest distance between the GPU's culling spheres and the sphere at positionAt (a spot's
// centre sits ahead of its position: the GPU moves it with the light), in units of tolerance(); and
// whether every radius equals the host's.
struct Agreement {
  float worst = 0.0f;
  size_t worstLight = 0, rangeMismatches = 0;
};
Agreement compare(const std::vector<glm::vec4>& gpu, const LightSet& lights, double t) {
  Agreement a;
  for (size_t i = 0; i < lights.size(); ++i) {
    const glm::vec4 host = core::gpuLightSphere(lights[i], lights.positionAt(i, t), kDefaultLightThreshold);
    const float d = glm::length(glm::vec3(gpu[i]) - glm::vec3(host)) / tolerance(lights[i]);
    if (!(d <= a.worst)) {
      a.worst = d;
      a.worstLight = i;
    }
    a.rangeMismatches += gpu[i].w != host.w;
  }
  return a;
}

Scene smallCourtyard() { return makeCourtyardScene({.textureSize = 32}); }

// Moving point lights, every fifth a spot (its sphere's centre ahead of it) and a few directional
// (no motion: their sphere stays out of every tile's reach).
LightSet movingLights(const Scene& scene, uint64_t count, uint32_t seed = 7) {
  const LightSet procedural =
      LightSet::procedural({.count = count, .seed = seed, .radius = 1.5f}, scene.bounds.min, scene.bounds.max);
  std::vector<PointLight> lights(procedural.lights().begin(), procedural.lights().end());
  for (size_t i = 0; i < lights.size(); ++i) {
    if (i % 5 == 1) {
      lights[i].type = LightType::Spot;
      lights[i].direction = glm::vec3(0.3f, -1.0f, 0.2f);
      lights[i].innerConeAngle = 0.3f;
      lights[i].outerConeAngle = i % 2 ? 0.5f : 1.0f;
    } else if (i % 500 == 3) {
      lights[i].type = LightType::Directional;
    }
  }
  return LightSet(lights);
}

TEST(PublicGpuLights, AnimatedPositionsEqualPositionAtAtSeveralTimes) {
  CallerDevice caller;
  Engine engine(caller.context());
  const Scene scene = smallCourtyard();
  const LightSet lights = movingLights(scene, 3000);
  GpuLights gpuLights(engine);
  auto copy = caller.hostBuffer(lights.size() * 16);
  bool first = true;
  for (double t : kTimes) {
    gpuLights.stage(lights, t);
    caller.submit([&](VkCommandBuffer cmd) {
      gpuLights.recordUpload(cmd);  // ends with a barrier to shader reads: a copy needs its own
      CallerDevice::barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      VkBufferCopy region{0, 0, copy->size};
      vkCmdCopyBuffer(cmd, gpuLights.positions(), copy->buffer, 1, &region);
      CallerDevice::barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    gpuLights.uploadCompleted();
    EXPECT_EQ(gpuLights.uploadedBytes(), first ? lights.size() * kMotionBytes + kTimeBytes : kTimeBytes) << "t = " << t;
    first = false;
    std::vector<glm::vec4> gpu(lights.size());
    std::memcpy(gpu.data(), copy->mapped, copy->size);
    const Agreement a = compare(gpu, lights, t);
    EXPECT_LE(a.worst, 1.0f) << "t = " << t << ": light " << a.worstLight << " is " << a.worst
                             << " tolerances from positionAt";
    EXPECT_EQ(a.rangeMismatches, 0u) << "t = " << t;
  }
  EXPECT_EQ(gpuLights.revision(), lights.revision());
  const std::vector<std::string> messages = caller.takeMessages();
  EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s), first: " << messages.front();
}

class RendererAnimation : public GpuTest, public ::testing::WithParamInterface<std::string> {};

// Culled techniques animate in the culler's sphere pass, the others in GpuLights' own pass.
TEST_P(RendererAnimation, PositionsOnTheGpuEqualPositionAtAndAFrameUploadsOnlyTheTime) {
  const Scene scene = smallCourtyard();
  const LightSet lights = movingLights(scene, 500);
  auto renderer = engine().createRenderer(scene, {.technique = tech(GetParam()), .width = 64, .height = 40});
  auto* internal = dynamic_cast<techniques::TechniqueRenderer*>(renderer.get());
  ASSERT_NE(internal, nullptr);
  bool first = true;
  for (double t : kTimes) {
    const FrameStats stats = renderer->renderFrame(*scene.camera, lights, t);
    EXPECT_EQ(stats.lightUploadBytes, first ? lights.size() * kMotionBytes + kTimeBytes : kTimeBytes) << "t = " << t;
    first = false;
    const Agreement a = compare(internal->readLightPositions(), lights, t);
    EXPECT_LE(a.worst, 1.0f) << "t = " << t << ": light " << a.worstLight << " is " << a.worst
                             << " tolerances from positionAt";
    EXPECT_EQ(a.rangeMismatches, 0u) << "t = " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(Techniques, RendererAnimation,
                         ::testing::Values("vertex", "unified-culled", "tiled", "clustered", "visibility-compute"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// Edits upload only the lights they touched; another set, or a copy that went its own way, is
// uploaded whole. The edited lights are where the GPU places them.
TEST_F(GpuTest, EditsUploadOnlyTheChangedRange) {
  const Scene scene = smallCourtyard();
  LightSet lights = movingLights(scene, 800);
  auto renderer = engine().createRenderer(scene, {.technique = tech("deferred"), .width = 64, .height = 40});
  auto* internal = dynamic_cast<techniques::TechniqueRenderer*>(renderer.get());
  ASSERT_NE(internal, nullptr);
  double t = 0.0;
  auto frame = [&] {
    t += 1.0 / 60.0;
    return renderer->renderFrame(*scene.camera, lights, t).lightUploadBytes;
  };
  EXPECT_EQ(frame(), 800 * kMotionBytes + kTimeBytes);
  EXPECT_EQ(frame(), kTimeBytes);

  for (PointLight& l : lights.edit(100, 10)) l.position.y += 0.25f;
  EXPECT_EQ(frame(), 10 * kMotionBytes + kTimeBytes) << "an edit of 10 lights";
  PointLight moved = lights[700];
  moved.position.x -= 0.5f;
  moved.color = glm::vec3(0.2f, 0.4f, 1.0f);
  lights.set(700, moved);
  lights.set(5, lights[5]);
  EXPECT_EQ(frame(), 2 * kMotionBytes + kTimeBytes) << "two set() calls";
  lights.add(moved);
  EXPECT_EQ(frame(), kMotionBytes + kTimeBytes) << "one light added";
  const Agreement a = compare(internal->readLightPositions(), lights, t);
  EXPECT_LE(a.worst, 1.0f) << "light " << a.worstLight << " is " << a.worst << " tolerances from positionAt";
  EXPECT_EQ(a.rangeMismatches, 0u);

  LightSet branch = lights;  // a copy that changes on its own: its history leaves the GPU's
  for (PointLight& l : lights.edit(0, 3)) l.intensity *= 2.0f;
  EXPECT_EQ(frame(), 3 * kMotionBytes + kTimeBytes);
  branch.set(400, moved);
  lights = branch;
  EXPECT_EQ(frame(), 801 * kMotionBytes + kTimeBytes) << "a set the GPU's copy is not an ancestor of";
  const Agreement b = compare(internal->readLightPositions(), lights, t);
  EXPECT_LE(b.worst, 1.0f) << "light " << b.worstLight;

  EXPECT_EQ(frame(), kTimeBytes);
  const LightSet other = movingLights(scene, 801, 8);
  EXPECT_EQ(renderer->renderFrame(*scene.camera, other, t).lightUploadBytes, 801 * kMotionBytes + kTimeBytes);
}

// Each covered pixel's surface point, in double precision, from the captured depth and matrices.
template <class Fn>
void forEachSurfacePoint(const techniques::TechniqueRenderer::CullingCapture& capture, const RendererOptions& options, Fn fn) {
  const glm::dmat4 worldFromClip = glm::dmat4(capture.frame.worldFromView) * glm::dmat4(capture.frame.viewFromClip);
  for (uint32_t y = 0; y < options.height; ++y)
    for (uint32_t x = 0; x < options.width; ++x) {
      const double depth = capture.depth[size_t(y) * options.width + x];
      if (!(depth > 0.0)) continue;
      const glm::dvec2 ndc = (glm::dvec2(x, y) + 0.5) / glm::dvec2(options.width, options.height) * 2.0 - 1.0;
      const glm::dvec4 w = worldFromClip * glm::dvec4(ndc, depth, 1.0);
      fn(glm::dvec3(w) / w.w);
    }
}

// bench's exact count (countLightsInRange) against a double-precision count on the host from the
// same depth, matrices and GPU lights (core::exactReachMargin: point within range, spot within
// range and cone, directional everywhere). Returns the host's count; only pairs within rounding of
// a range's or cone's border may differ.
uint64_t expectExactCountMatchesHost(techniques::TechniqueRenderer& renderer, const RendererOptions& options,
                                     const LightCountStats& exact) {
  const auto capture = renderer.captureCulling();
  uint64_t host = 0, nearBorder = 0;
  forEachSurfacePoint(capture, options, [&](const glm::dvec3& P) {
    for (const auto& l : capture.lights) {
      const double margin = core::exactReachMargin(l, P);
      host += margin > 0.0;
      nearBorder += std::fabs(margin) < 1e-4;
    }
  });
  EXPECT_LE(double(std::max(host, exact.total) - std::min(host, exact.total)), double(nearBorder))
      << "GPU " << exact.total << " vs host " << host << ": only pairs at a range's or cone's border may differ";
  return host;
}

// A deferred frame of `lights` at t = 0.5 (72x40) and its exact count, held to the host's count
// (expectExactCountMatchesHost).
struct CountedFrame {
  RendererOptions options{.technique = Technique::Deferred, .width = 72, .height = 40};
  std::unique_ptr<Renderer> renderer;
  techniques::TechniqueRenderer* internal = nullptr;
  LightCountStats exact;
  uint64_t host = 0;
};
CountedFrame countedDeferredFrame(Engine& engine, const Scene& scene, const LightSet& lights) {
  CountedFrame f;
  f.renderer = engine.createRenderer(scene, f.options);
  f.renderer->renderFrame(*scene.camera, lights, 0.5);
  f.exact = f.renderer->countLightsInRange();
  f.internal = dynamic_cast<techniques::TechniqueRenderer*>(f.renderer.get());
  if (!f.internal) throw std::runtime_error("createRenderer did not return a TechniqueRenderer");
  f.host = expectExactCountMatchesHost(*f.internal, f.options, f.exact);
  return f;
}

// Spots counted by their cone (not their culling sphere) and every directional light at every
// surface point: 40 spots pointing down, 2 directional lights, 200 point lights.
TEST_F(GpuTest, ExactLightCountHoldsSpotsByTheirConeAndDirectionalsEverywhere) {
  const Scene scene = smallCourtyard();
  std::vector<PointLight> v;
  const LightSet points = movingLights(scene, 200);
  for (size_t i = 0; i < points.size(); ++i) {
    v.push_back(points[i]);
    if (i % 5 != 0) continue;
    PointLight spot;
    spot.type = LightType::Spot;
    spot.position = glm::mix(scene.bounds.min, scene.bounds.max, glm::vec3(float(i % 7) / 7.0f, 0.7f, float(i % 11) / 11.0f));
    spot.direction = glm::vec3(0.3f * float(i % 3) - 0.3f, -1.0f, 0.1f);
    spot.outerConeAngle = 0.2f + 0.1f * float(i % 6);
    spot.innerConeAngle = 0.5f * spot.outerConeAngle;
    spot.range = 12.0f;
    v.push_back(spot);
  }
  for (int k = 0; k < 2; ++k) {
    PointLight sun;
    sun.type = LightType::Directional;
    sun.direction = {0.3f * float(k) - 0.1f, -1.0f, 0.2f};
    sun.color = glm::vec3(0.1f);
    v.insert(v.begin() + 50 * k, sun);
  }
  const LightSet lights(v);
  const CountedFrame f = countedDeferredFrame(engine(), scene, lights);
  const RendererOptions& options = f.options;
  const LightCountStats& exact = f.exact;
  const uint64_t host = f.host;
  techniques::TechniqueRenderer* internal = f.internal;
  // Against what the spots' spheres and no directionals would count, the two differences apart.
  const auto capture = internal->captureCulling();
  uint64_t surfaces = 0;
  for (float d : capture.depth) surfaces += d > 0.0f;
  EXPECT_GE(exact.total, 2 * surfaces) << "both directional lights at every surface point";
  uint64_t spotPairs = 0, spotSpherePairs = 0;
  forEachSurfacePoint(capture, options, [&](const glm::dvec3& P) {
    for (const auto& l : capture.lights)
      if (l.kind.x == UL_LIGHT_SPOT) {
        spotPairs += core::exactReachMargin(l, P) > 0.0;
        spotSpherePairs += glm::length(P - glm::dvec3(l.positionRange)) < l.positionRange.w;
      }
  });
  EXPECT_GT(spotPairs, 100u) << "the spots light the floor";
  EXPECT_LT(spotPairs, spotSpherePairs) << "the cone is tighter than the sphere, or the test shows nothing";
  EXPECT_GT(host, spotPairs + 2 * surfaces);
}

// The count of moving lights (points, spots, a few directionals: movingLights), and that it bounds
// what the culled lists make the shading walk (the light-count view), since those lists hold
// every light in range (the directional ones are added beside them).
TEST_F(GpuTest, ExactLightCountMatchesAHostCountAndBoundsTheLists) {
  const Scene scene = smallCourtyard();
  const LightSet lights = movingLights(scene, 1500);
  const CountedFrame f = countedDeferredFrame(engine(), scene, lights);
  const RendererOptions& options = f.options;
  const LightCountStats& exact = f.exact;
  const uint64_t host = f.host;
  EXPECT_GT(host, 1000u) << "the frame has lights in range to count";
  const double pixels = double(options.width) * options.height;
  EXPECT_DOUBLE_EQ(exact.mean, double(exact.total) / pixels);

  RendererOptions countView = options;
  countView.view = ViewMode::LightCount;
  auto counter = engine().createRenderer(scene, countView);
  counter->renderFrame(*scene.camera, lights, 0.5);
  const LightCountStats walked = counter->lightCountStats();
  // Both count the directional lights at every surface point (the view: its list and them).
  EXPECT_LE(exact.total, walked.total) << "lists missing lights in range?";
  EXPECT_LE(exact.max, walked.max);

  auto compute = engine().createRenderer(scene, {.technique = tech("visibility-compute"), .width = 72, .height = 40});
  compute->renderFrame(*scene.camera, lights, 0.5);
  try {
    compute->countLightsInRange();
    ADD_FAILURE() << "visibility-compute has no depth image to count from";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Unsupported) << e.what();
  }
}

}  // namespace
}  // namespace unilight::test
