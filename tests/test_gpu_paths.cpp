// The code paths that only some devices take, each tested where it runs and skipped (with the
// reason) where it cannot: the frame timer's GPU-timestamp branch (not on Mesa lavapipe, whose
// timestamps do not cover compute dispatches) and its wall-clock branch (lavapipe); and the
// subgroup sizes a device offers (VK_EXT_subgroup_size_control), reported so that a run on a GPU
// says what it covered. tests/device/run-gpu-suite.sh runs this suite on the H100.
#include <chrono>
#include <cstdio>
#include <numeric>

#include <fmt/format.h>

#include "gpu/device.h"
#include "gpu_test_util.h"

namespace unilight::test {
namespace {

class FrameTimerTest : public GpuTest {
 protected:
  struct Timed {
    FrameStats stats;
    double wallMs = 0.0;
  };
  // The second frame of a renderer (the first pays for pipeline warm-up), timed by the test too.
  Timed renderTimed(const std::string& technique, uint64_t lights) {
    const Scene scene = makeCourtyardScene({.textureSize = 64});
    const LightSet set =
        LightSet::procedural({.count = lights, .seed = 5, .radius = 2.0f}, scene.bounds.min, scene.bounds.max);
    auto r = engine().createRenderer(scene, {.technique = tech(technique), .width = 256, .height = 160});
    r->renderFrame(*scene.camera, set, 0.0);
    const auto t0 = std::chrono::steady_clock::now();
    Timed t{r->renderFrame(*scene.camera, set, 1.0 / 60.0), 0.0};
    t.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return t;
  }
};

// GPU timestamps: every pass timed, the frame the sum of its passes, nothing longer than the
// call that waited for it, culling's steps as details inside their pass, and more lights taking
// longer to light.
TEST_F(FrameTimerTest, GpuTimestampsTimeEveryPass) {
  if (!engine().device().gpuTimestamps)
    GTEST_SKIP() << engine().device().name << " has no timestamps that cover every pass (Mesa lavapipe times "
                 << "by the wall clock): the GPU-timestamp branch runs on GPUs (tests/device/run-gpu-suite.sh)";
  for (const std::string technique : {"tiled", "deferred", "unified"}) {
    SCOPED_TRACE(technique);
    const Timed t = renderTimed(technique, 4000);
    EXPECT_EQ(t.stats.clock, TimingClock::GpuTimestamps);
    ASSERT_FALSE(t.stats.passes.empty());
    double sum = 0.0;
    std::string listed;
    for (const PassTiming& p : t.stats.passes) {
      EXPECT_TRUE(std::isfinite(p.ms) && p.ms >= 0.0) << p.name << ": " << p.ms << " ms";
      sum += p.ms;
      listed += " " + p.name + fmt::format(" {:.4f}", p.ms);
    }
    std::printf("%s, 4,000 lights, GPU timestamps:%s; frame %.4f ms, wall %.3f ms\n", technique.c_str(),
                listed.c_str(), t.stats.frameMs, t.wallMs);
    EXPECT_NEAR(t.stats.frameMs, sum, 1e-9 + 1e-9 * sum);
    EXPECT_GT(t.stats.frameMs, 0.0);
    EXPECT_LE(t.stats.frameMs, t.wallMs) << "GPU time longer than the call that waited for it";
    if (technique != "unified") {
      // Culling's steps ("cull.coarse", ...) are marks inside the cull pass: named after it, and
      // together no longer than it.
      double cullMs = 0.0, cullDetails = 0.0;
      for (const PassTiming& p : t.stats.passes)
        if (p.name == "cull") cullMs = p.ms;
      for (const PassTiming& d : t.stats.details) {
        EXPECT_NE(d.name.find('.'), std::string::npos) << d.name;
        EXPECT_TRUE(std::isfinite(d.ms) && d.ms >= 0.0) << d.name;
        if (d.name.rfind("cull.", 0) == 0) cullDetails += d.ms;
      }
      EXPECT_GT(cullMs, 0.0) << "no cull pass timed";
      EXPECT_FALSE(t.stats.details.empty()) << "culling's steps were not timed";
      EXPECT_LE(cullDetails, cullMs * 1.001 + 1e-4);
    }
  }
  // Brute force: 40 times the lights must take longer in the lighting (unified: raster) pass.
  const Timed few = renderTimed("unified", 1000), many = renderTimed("unified", 40000);
  EXPECT_GT(many.stats.frameMs, few.stats.frameMs) << fmt::format("1,000 lights {:.4f} ms, 40,000 lights {:.4f} ms",
                                                                  few.stats.frameMs, many.stats.frameMs);
}

// Without timestamps (lavapipe): passes are timed by the wall clock around a fence each, and there
// are no details.
TEST_F(FrameTimerTest, WallClockWithoutTimestamps) {
  if (engine().device().gpuTimestamps)
    GTEST_SKIP() << engine().device().name << " has GPU timestamps: the wall-clock branch runs on lavapipe";
  const Timed t = renderTimed("tiled", 2000);
  EXPECT_EQ(t.stats.clock, TimingClock::WallClock);
  ASSERT_FALSE(t.stats.passes.empty());
  double sum = 0.0;
  for (const PassTiming& p : t.stats.passes) {
    EXPECT_TRUE(std::isfinite(p.ms) && p.ms >= 0.0) << p.name;
    sum += p.ms;
  }
  EXPECT_NEAR(t.stats.frameMs, sum, 1e-9 + 1e-9 * sum);
  EXPECT_GT(t.stats.frameMs, 0.0);
  EXPECT_LE(t.stats.frameMs, t.wallMs * 1.001);
  EXPECT_TRUE(t.stats.details.empty()) << "marks are a GPU-timestamp feature";
}

// The subgroup sizes this device can run compute at. The library runs at the default size
// (gpu::Device::subgroupSize, which CullingListsTest.CompactionAtTheDeviceSubgroupSize covers);
// forcing other sizes needs VK_EXT_subgroup_size_control (core in Vulkan 1.3) and a library hook
// to request one per pipeline, which there is not yet. Mesa 22.3's lavapipe exposes the extension
// with minSubgroupSize = maxSubgroupSize = 8, so there is nothing else to force there.
TEST(SubgroupSizes, ReportTheRangeThisDeviceOffers) {
  gpu::Device device(gpu::DeviceOptions{});
  VkPhysicalDeviceSubgroupSizeControlProperties control{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_SIZE_CONTROL_PROPERTIES};
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES, &control};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(device.physical(), &properties);
  std::printf("%s: subgroup size %u, VK_EXT_subgroup_size_control range %u..%u, required-size stages 0x%x\n",
              device.info().name.c_str(), subgroup.subgroupSize, control.minSubgroupSize, control.maxSubgroupSize,
              unsigned(control.requiredSubgroupSizeStages));
  RecordProperty("subgroup_size", int(subgroup.subgroupSize));
  RecordProperty("min_subgroup_size", int(control.minSubgroupSize));
  RecordProperty("max_subgroup_size", int(control.maxSubgroupSize));
  EXPECT_EQ(device.subgroupSize(), subgroup.subgroupSize);
  if (control.maxSubgroupSize != 0) {
    EXPECT_LE(control.minSubgroupSize, subgroup.subgroupSize);
    EXPECT_GE(control.maxSubgroupSize, subgroup.subgroupSize);
  }
  if (device.isLavapipe()) {
    EXPECT_EQ(control.minSubgroupSize, control.maxSubgroupSize)
        << "lavapipe now offers several subgroup sizes: test the list compaction at each (needs a library hook)";
  }
}

}  // namespace
}  // namespace unilight::test
