// The public LightCuller on the caller's own device: it records into the caller's command buffer,
// reads the caller's light buffer, and its lists (copied out by the caller) hold every light the
// exact geometry requires and nothing the GPU's own bounds exclude (core/culling_reference.h).
// Overflow follows the documented protocol: finishFrame says "record again", the lists grew, the
// next frame fits. The caller's validation layer (with synchronization validation) stays silent.
#include <algorithm>
#include <cstring>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "caller_device.h"
#include "expect_invalid.h"
#include "core/culling_reference.h"
#include "culling/culler_internal.h"
#include "engine_access.h"
#include "gpu_test_util.h"
#include "shared_types.h"

namespace unilight::test {
namespace {

namespace gs = unilight::gpu_shared;
constexpr uint32_t kW = 96, kH = 64;

struct CullerFixture {
  CallerDevice caller;
  Engine engine{caller.context()};
};

// The view of the courtyard's own camera (reverse-Z, y down), and the lights as the culler reads them.
CullView courtyardView(const Scene& scene, float aspect = float(kW) / float(kH)) {
  const Camera& c = *scene.camera;
  CullView v;
  v.nearPlane = c.nearPlane;
  v.farPlane = 80.0f;
  v.viewFromWorld = glm::lookAt(c.position, c.target, glm::vec3(0, 1, 0));
  v.clipFromView = glm::perspectiveRH_ZO(glm::radians(c.fovYDegrees), aspect, v.farPlane, v.nearPlane);
  v.clipFromView[1][1] *= -1.0f;
  return v;
}

std::vector<glm::vec4> positionsOf(const LightSet& lights) {
  std::vector<glm::vec4> out;
  for (size_t i = 0; i < lights.size(); ++i)
    out.push_back(glm::vec4(lights.positionAt(i, 0.0), effectiveRange(lights[i], kDefaultLightThreshold)));
  return out;
}

// The courtyard and procedural lights in its volume, their positions in a host buffer the culler reads.
struct CourtyardLights {
  Scene scene;
  std::vector<glm::vec4> positions;
  std::unique_ptr<CallerDevice::HostBuffer> buffer;
};
CourtyardLights courtyardLights(CullerFixture& f, const ProceduralLightOptions& options) {
  CourtyardLights c{makeCourtyardScene({.textureSize = 32}), {}, nullptr};
  c.positions = positionsOf(LightSet::procedural(options, c.scene.bounds.min, c.scene.bounds.max));
  c.buffer = f.caller.hostBuffer(c.positions.size() * sizeof(glm::vec4));
  std::memcpy(c.buffer->mapped, c.positions.data(), c.buffer->size);
  return c;
}

// The reference lists of a culler's view, from the same inputs as its uniforms.
std::vector<core::ReferenceLightList> referenceListsOf(const LightCuller& culler, const CullView& view,
                                                       const std::vector<glm::vec4>& positions) {
  const float width = float(culler.options().width), height = float(culler.options().height);
  gs::FrameUniforms u{};
  u.viewFromWorld = view.viewFromWorld;
  u.viewFromClip = glm::inverse(view.clipFromView);
  u.viewport = glm::vec4(width, height, 1.0f / width, 1.0f / height);
  u.projection = glm::vec4(view.nearPlane, view.farPlane, 0.0f, 0.0f);
  const float logDepth = std::log(view.farPlane / view.nearPlane);
  u.clusterDepth = glm::vec4(logDepth / float(UL_CLUSTER_SLICES), view.nearPlane, float(UL_CLUSTER_SLICES) / logDepth, 0);
  u.cullGrid = glm::uvec4(culler.output().tilesX, culler.output().tilesY, culler.output().slices,
                          culler.output().tileSize);
  std::vector<gs::GpuPointLight> gpuLights;
  for (const glm::vec4& p : positions) gpuLights.push_back({p, glm::vec4(0.0f), glm::vec4(0.0f)});
  return core::referenceLightLists(u, gpuLights, {});
}

// One frame: the caller's command buffer records the culling, then copies the lists out.
struct Frame {
  CullResult result;
  std::vector<uint32_t> lists, counts, firstEntries;
};
Frame cullOnce(CullerFixture& f, LightCuller& culler, VkBuffer positions, uint32_t count, const CullView& view) {
  const CullOutput& out = culler.output();
  const uint64_t lists = uint64_t(out.tilesX) * out.tilesY * out.slices;
  auto listCopy = f.caller.hostBuffer(uint64_t(out.entryCapacity) * 4);
  auto countCopy = f.caller.hostBuffer(2 * lists * 4);  // lengths, then first entries
  f.caller.submit([&](VkCommandBuffer cmd) {
    culler.record(cmd, {positions, count}, view);
    // The contract covers shader reads after record(); a copy needs the caller's own barrier.
    CallerDevice::barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferCopy l{0, 0, listCopy->size}, c{0, 0, countCopy->size};
    vkCmdCopyBuffer(cmd, out.lists, listCopy->buffer, 1, &l);
    vkCmdCopyBuffer(cmd, out.counts, countCopy->buffer, 1, &c);
    CallerDevice::barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  Frame frame;
  frame.result = culler.finishFrame();
  frame.lists.resize(out.entryCapacity);
  frame.counts.resize(lists);
  frame.firstEntries.resize(lists);
  std::memcpy(frame.lists.data(), listCopy->mapped, listCopy->size);
  std::memcpy(frame.counts.data(), countCopy->mapped, lists * 4);
  std::memcpy(frame.firstEntries.data(), static_cast<const uint8_t*>(countCopy->mapped) + lists * 4, lists * 4);
  return frame;
}

// The lists of one frame against the reference: packed end to end within the buffer (each list
// contiguous, no two overlapping, no gap from entry 0 to the last; the order of the lists in the
// buffer is the order they took their places in, which varies); every entry allowed by the GPU's
// own bounds; with `complete`, every required light in. Returns the entries.
uint64_t expectListsWithinReference(const Frame& frame, const std::vector<core::ReferenceLightList>& reference,
                                    bool complete, size_t* nonEmpty = nullptr) {
  EXPECT_EQ(reference.size(), frame.counts.size());
  std::vector<std::pair<uint64_t, uint64_t>> ranges;  // (first entry, length) of the non-empty lists
  uint64_t entries = 0;
  for (size_t i = 0; i < reference.size() && i < frame.counts.size(); ++i) {
    if (uint64_t(frame.firstEntries[i]) + frame.counts[i] > frame.lists.size()) {
      ADD_FAILURE() << "list " << i << " ends past the buffer's " << frame.lists.size() << " entries";
      return entries;
    }
    std::vector<uint32_t> list(frame.lists.begin() + frame.firstEntries[i],
                               frame.lists.begin() + frame.firstEntries[i] + frame.counts[i]);
    entries += list.size();
    if (!list.empty()) ranges.emplace_back(frame.firstEntries[i], list.size());
    if (nonEmpty) *nonEmpty += list.empty() ? 0 : 1;
    EXPECT_TRUE(std::is_sorted(list.begin(), list.end())) << "list " << i << " is not in light order";
    if (complete)
      for (uint32_t r : reference[i].required)
        if (!std::binary_search(list.begin(), list.end(), r)) {
          ADD_FAILURE() << "list " << i << " dropped light " << r;
          return entries;
        }
    for (uint32_t l : list)
      if (!std::binary_search(reference[i].allowed.begin(), reference[i].allowed.end(), l)) {
        ADD_FAILURE() << "list " << i << " holds light " << l << ", whose grown sphere misses its box";
        return entries;
      }
  }
  // Packed: in the buffer's order, each list begins where the one before it ends.
  std::sort(ranges.begin(), ranges.end());
  uint64_t end = 0;
  for (const auto& [first, length] : ranges) {
    EXPECT_EQ(first, end) << "a list of " << length << " lights at entry " << first
                          << (first < end ? " overlaps the one before it" : " leaves a gap after the one before it");
    end = first + length;
  }
  EXPECT_EQ(end, entries) << "the lists do not fill entries 0 .. " << entries << " end to end";
  return entries;
}

// Clusters of a width x height view: the overflow protocol, then the grown lists against the
// reference. 640 x 360 has 5,760 clusters, so thousands of workgroups take their places at once.
// scratchEntries: the entries a list keeps in the fine pass's scratch (a library-internal knob; 0:
// what the budget allows, which holds every list here): lists longer are culled a second time.
void expectClustersMatchReference(uint32_t width, uint32_t height, uint32_t scratchEntries = 0) {
  SCOPED_TRACE(::testing::Message() << width << "x" << height << ", scratch " << scratchEntries);
  CullerFixture f;
  // Large radii: every coarse list wants more than the initial 256 entries, the fine lists more
  // entries than the buffer's first size.
  const CourtyardLights c = courtyardLights(f, {.count = 700, .seed = 11, .radius = 9.0f});
  const Scene& scene = c.scene;
  const std::vector<glm::vec4>& positions = c.positions;
  const auto& lightBuffer = c.buffer;
  const CullView view = courtyardView(scene, float(width) / float(height));

  // The reference, from the same inputs as the culler's uniforms.
  const CullerOptions options{.width = width, .height = height, .depth = CullDepth::None};
  LightCuller culler = scratchEntries == 0
                           ? LightCuller(f.engine, options)
                           : LightCuller(std::make_unique<LightCuller::Impl>(
                                 detail::EngineAccess::device(f.engine), options,
                                 techniques::CullDepthSource::None, 0, -1, scratchEntries));
  const auto reference = referenceListsOf(culler, view, positions);

  const uint32_t firstCapacity = culler.output().entryCapacity;
  Frame first = cullOnce(f, culler, lightBuffer->buffer, uint32_t(positions.size()), view);
  ASSERT_TRUE(first.result.recordAgain) << "700 lights of 9 m must overflow lists of 256";
  // Cut short, never wrong: what the overflowing frame wrote is packed, in order and allowed.
  EXPECT_EQ(expectListsWithinReference(first, reference, false), first.result.entries);
  EXPECT_EQ(first.result.entries, firstCapacity) << "the first frame's lists fill the buffer, then are cut";
  // Coarse lists grow first; the fine lists then see every light and may grow once more.
  Frame frame = cullOnce(f, culler, lightBuffer->buffer, uint32_t(positions.size()), view);
  for (int round = 0; round < 3 && frame.result.recordAgain; ++round)
    frame = cullOnce(f, culler, lightBuffer->buffer, uint32_t(positions.size()), view);
  ASSERT_FALSE(frame.result.recordAgain) << "grown lists must hold the frame within a few rounds";
  EXPECT_GT(culler.output().entryCapacity, firstCapacity) << "the fine lists grew too";
  EXPECT_EQ(frame.result.longestList, *std::max_element(frame.counts.begin(), frame.counts.end()));
  const uint32_t scratch = frame.result.scratchEntries;
  EXPECT_EQ(int64_t(frame.result.listsCulledTwice),
            std::count_if(frame.counts.begin(), frame.counts.end(), [&](uint32_t n) { return n > scratch; }))
      << "lists longer than the scratch of " << scratch;

  size_t nonEmpty = 0;
  EXPECT_EQ(expectListsWithinReference(frame, reference, true, &nonEmpty), frame.result.entries);
  EXPECT_GT(nonEmpty, reference.size() / 4) << "most clusters see lights";
  if (scratchEntries > 0) {
    EXPECT_GT(frame.result.longestList, 4 * scratchEntries) << "lists must outgrow the scratch by several steps";
    EXPECT_EQ(scratch, scratchEntries);
    EXPECT_GT(frame.result.listsCulledTwice, 0u);
  }
  const std::vector<std::string> messages = f.caller.takeMessages();
  EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s), first: " << messages.front();
}

TEST(PublicLightCuller, ClustersOnTheCallersDeviceHoldExactlyTheLightsTheGeometryAllows) {
  expectClustersMatchReference(kW, kH);
}

// Enough clusters for thousands of lists to take their places at once, the most entries a buffer grows to.
TEST(PublicLightCuller, PackedListsOfThousandsOfClusters) { expectClustersMatchReference(640, 360); }

// The scratch grows to the longest list: 10,000 lights of 100 m all reach each of a 32x32 view's
// 16 clusters, past the initial 8,192 entries a list; once a frame has seen them, the next one
// keeps every list in the scratch (none culled twice), and its lists are still exact.
TEST(PublicLightCuller, TheScratchGrowsToHoldTheLongestList) {
  CullerFixture f;
  const CourtyardLights c = courtyardLights(f, {.count = 10000, .seed = 3, .radius = 100.0f});
  const Scene& scene = c.scene;
  const std::vector<glm::vec4>& positions = c.positions;
  const auto& lightBuffer = c.buffer;
  const uint32_t size = 32;
  const CullView view = courtyardView(scene, 1.0f);
  LightCuller culler(f.engine, {.width = size, .height = size, .depth = CullDepth::None});
  const uint32_t n = uint32_t(positions.size());

  Frame first = cullOnce(f, culler, lightBuffer->buffer, n, view);
  EXPECT_EQ(first.result.scratchEntries, 8192u) << "the initial scratch";
  Frame frame = first;
  for (int round = 0; round < 4 && frame.result.recordAgain; ++round)
    frame = cullOnce(f, culler, lightBuffer->buffer, n, view);
  ASSERT_FALSE(frame.result.recordAgain);
  Frame grown = cullOnce(f, culler, lightBuffer->buffer, n, view);
  ASSERT_FALSE(grown.result.recordAgain);
  EXPECT_GT(grown.result.longestList, 8192u) << "lists must outgrow the initial scratch";
  EXPECT_GE(grown.result.scratchEntries, grown.result.longestList) << "the scratch grew to the longest list";
  EXPECT_EQ(grown.result.listsCulledTwice, 0u);

  const auto reference = referenceListsOf(culler, view, positions);
  EXPECT_EQ(expectListsWithinReference(grown, reference, true), grown.result.entries);
  const std::vector<std::string> messages = f.caller.takeMessages();
  EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s), first: " << messages.front();
}

// llvmpipe ends a shader invocation's loops after 65,535 iterations in all (shared_types.h,
// UL_SPEC_CULL_ONE_SUBGROUP). 300,000 lights of 100 m reach each of a 16x16 view's clusters, so
// one fine workgroup walks a coarse list of 300,000 lights, twice (the lists outgrow the largest
// scratch). At one light a lane and a loop over subgroups, its steps ran past the budget and the
// lists' tails were never written (on lavapipe; GPUs have no such budget).
TEST(PublicLightCuller, ListsOfHundredsOfThousandsOfLightsAreComplete) {
  CullerFixture f;
  const CourtyardLights c = courtyardLights(f, {.count = 300000, .seed = 5, .radius = 100.0f});
  const CullView view = courtyardView(c.scene, 1.0f);
  LightCuller culler(f.engine, {.width = 16, .height = 16, .depth = CullDepth::None});
  const uint32_t n = uint32_t(c.positions.size());
  Frame frame = cullOnce(f, culler, c.buffer->buffer, n, view);
  for (int round = 0; round < 4 && frame.result.recordAgain; ++round) frame = cullOnce(f, culler, c.buffer->buffer, n, view);
  ASSERT_FALSE(frame.result.recordAgain);
  EXPECT_GT(frame.result.longestList, 250000u) << "most lights must reach a cluster";
  const auto reference = referenceListsOf(culler, view, c.positions);
  EXPECT_EQ(expectListsWithinReference(frame, reference, true), frame.result.entries);
  const std::vector<std::string> messages = f.caller.takeMessages();
  EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s), first: " << messages.front();
}

// Lists longer than the scratch: the first K lights copied from it, the rest culled again straight
// into place, in the frame that overflows (cut lists) and in the grown one (whole lists). K = 1:
// every list that holds a light is culled twice; 5: short lists once, long ones twice.
TEST(PublicLightCuller, ListsLongerThanTheScratchAreCulledTwice) {
  for (uint32_t scratchEntries : {1u, 5u}) expectClustersMatchReference(kW, kH, scratchEntries);
}

// GpuLights on the caller's device: a whole upload, then a range alone; the caller copies the
// buffers out to check what the GPU holds (positions animated there, at t = 0).
TEST(PublicGpuLights, UploadsEverythingThenOnlyTheStagedRange) {
  CullerFixture f;
  const Scene scene = makeCourtyardScene({.textureSize = 32});
  LightSet a = LightSet::procedural({.count = 64, .seed = 1, .radius = 2.0f}, scene.bounds.min, scene.bounds.max);
  std::vector<PointLight> edited(a.lights().begin(), a.lights().end());
  for (size_t i = 10; i < 20; ++i) {
    edited[i].position += glm::vec3(0.5f, 0.0f, 0.0f);
    edited[i].color = glm::vec3(0.25f, 0.5f, 1.0f);
  }
  const LightSet b(edited);
  GpuLights lights(f.engine, 16);
  EXPECT_FALSE(lights.stage(a, 0.0)) << "64 lights fit the 1024 every buffer starts with";
  const LightSet many = LightSet::procedural({.count = 1500, .seed = 2}, scene.bounds.min, scene.bounds.max);
  EXPECT_TRUE(lights.stage(many, 0.0)) << "1500 lights do not fit 1024: the buffers grow";
  EXPECT_FALSE(lights.stage(a, 0.0));
  auto readBack = [&] {
    auto positions = f.caller.hostBuffer(64 * 16), params = f.caller.hostBuffer(64 * sizeof(gs::GpuLightParams));
    f.caller.submit([&](VkCommandBuffer cmd) {
      lights.recordUpload(cmd);
      // The contract's last barrier is to shader reads; a copy needs its own (positions are written
      // by the animation's compute, params by the copies).
      CallerDevice::barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                            VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      VkBufferCopy p{0, 0, positions->size}, c{0, 0, params->size};
      vkCmdCopyBuffer(cmd, lights.positions(), positions->buffer, 1, &p);
      vkCmdCopyBuffer(cmd, lights.params(), params->buffer, 1, &c);
      CallerDevice::barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    lights.uploadCompleted();
    std::pair<std::vector<glm::vec4>, std::vector<gs::GpuLightParams>> out{std::vector<glm::vec4>(64),
                                                                           std::vector<gs::GpuLightParams>(64)};
    std::memcpy(out.first.data(), positions->mapped, 64 * 16);
    std::memcpy(out.second.data(), params->mapped, 64 * sizeof(gs::GpuLightParams));
    return out;  // positions, then colours, attenuation, directions and cones
  };
  const auto [first, firstParams] = readBack();
  EXPECT_EQ(lights.count(), 64u);
  EXPECT_EQ(lights.revision(), a.revision());
  for (size_t i = 0; i < 64; ++i) {
    // Animated on the GPU: positionAt's formula, with the GPU's sin and cos (test_light_animation.cpp
    // holds the tolerance to Vulkan's bound; 1e-4 m is ample for this check). Point lights: the
    // culling sphere is the light's position and range.
    EXPECT_LT(glm::length(glm::vec3(first[i]) - a.positionAt(i, 0.0)), 1e-4f) << i;
    EXPECT_EQ(first[i].w, effectiveRange(a[i])) << i;
    EXPECT_EQ(firstParams[i].color, glm::vec4(a[i].color * a[i].intensity, 0.0f)) << i;
  }
  lights.stageRange(b, 10, 10, 0.0);
  const auto [second, secondParams] = readBack();
  for (size_t i = 0; i < 64; ++i) {
    const LightSet& expected = i >= 10 && i < 20 ? b : a;
    EXPECT_LT(glm::length(glm::vec3(second[i]) - expected.positionAt(i, 0.0)), 1e-4f) << i;
    EXPECT_EQ(second[i].w, effectiveRange(expected[i])) << i;
    EXPECT_EQ(secondParams[i].color, glm::vec4(expected[i].color * expected[i].intensity, 0.0f)) << i;
  }
  EXPECT_EQ(lights.revision(), b.revision());
  try {
    lights.stageRange(b, 60, 10, 0.0);
    ADD_FAILURE() << "a range past the lights was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument) << e.what();
  }
  const std::vector<std::string> messages = f.caller.takeMessages();
  for (const std::string& m : messages) ADD_FAILURE() << m;
}

TEST(PublicLightCuller, BadInputIsNamed) {
  CullerFixture f;
  expectInvalidArgument([&] { LightCuller c(f.engine, {.width = 0, .height = 10}); }, "0x10");
  LightCuller withDepth(f.engine, {.width = 32, .height = 32, .depth = CullDepth::Image});
  f.caller.submit([&](VkCommandBuffer cmd) {
    expectInvalidArgument([&] { withDepth.record(cmd, {}, CullView{}); }, "setDepth");
  });
  LightCuller clusters(f.engine, {.width = 32, .height = 32});
  expectInvalidArgument([&] { clusters.setDepth(VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL); }, "CullDepth::None");
  f.caller.submit([&](VkCommandBuffer cmd) {
    expectInvalidArgument([&] { clusters.record(cmd, {}, CullView{.nearPlane = 1.0f, .farPlane = 0.5f}); }, "near");
  });
  EXPECT_TRUE(f.caller.takeMessages().empty());
}

}  // namespace
}  // namespace unilight::test
