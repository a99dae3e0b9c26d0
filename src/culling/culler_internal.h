// The light culler's implementation, shared by the public unilight::LightCuller and the renderer's
// culled techniques (which call exactly this code). The culler owns its descriptor set (its
// uniforms, the light positions it reads, its lists, tile depth and list state) and its pipelines;
// its shaders sit beside it in src/culling/.
#pragma once

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "gpu/device.h"
#include "gpu/frame_timer.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "shared_types.h"
#include "unilight/light_culler.h"

namespace unilight::techniques {

namespace gs = unilight::gpu_shared;

enum class CullMode : uint32_t { TilesWithDepth = 0, Clusters = 1 };

// The last frame's culling output, read back for tests and debugging (slow: waits for the GPU).
struct CullingSnapshot {
  CullMode mode = CullMode::TilesWithDepth;
  uint32_t tilesX = 0, tilesY = 0, slices = 1, tileSize = 0;
  std::vector<std::vector<uint32_t>> lists;  // per tile/cluster: (slice * tilesY + y) * tilesX + x
  std::vector<gs::TileDepth> tileDepth;      // TilesWithDepth: per tile, the bounds culling used
  gs::ListState state{};
};

// Where tile depth comes from: the public CullDepth, plus the compute rasterizer's 64-bit
// visibility buffer (visibility-compute), which holds its frame's depth instead of an image.
enum class CullDepthSource : uint32_t { None, Image, VisibilityBuffer };

}  // namespace unilight::techniques

namespace unilight {

struct LightCuller::Impl {
  using CullMode = techniques::CullMode;
  using CullDepthSource = techniques::CullDepthSource;

  // initialListCapacity, workgroupSize, scratchEntriesPerList, block: tests (techniques/testing.h);
  // 0, -1, 0 and -1 = automatic (workgroupSize 0: the wide GPU workgroups, n: n invocations;
  // scratchEntriesPerList n: lists longer than n are culled twice, and the scratch never grows;
  // block 1 or 2: the fine pass's workgroup culls block x block tiles or depth slices; cellTest 0
  // or 1: the fine pass tests coarse entries' rectangles of cells, -1 the device's pick; bitmask n
  // > 0: the fine pass's lists from bitmasks of chunks of n x 32 coarse entries, 0
  // steps of ordered appends, -1 the device's pick; coarseBitmask n > 0: the coarse pass's lists
  // from bitmasks of chunks of n x 32 lights, 0 steps, -1 the device's pick).
  Impl(gpu::Device& device, const CullerOptions& options, CullDepthSource source, uint64_t initialListCapacity,
       int32_t workgroupSize = -1, uint32_t scratchEntriesPerList = 0, int32_t block = -1, int32_t cellTest = -1,
       int32_t bitmask = -1, int32_t coarseBitmask = -1);

  // GPUs: the fine pass's workgroup (UL_SPEC_CULL_GROUP) and the lights a coarse segment. The fine
  // pass walks a coarse tile's segments one after the other, a chain of dependent loads and
  // barriers each, so on GPUs fewer, longer segments, and wider steps to walk them with (H200,
  // 2026-12-25, visibility-compute at 1M courtyard lights, frame: 6.02 ms at 4096 lights and 64
  // invocations, 6.96 at 4096 and 128, 4.90 at 16384 and 128, 5.01 at 32768, 5.14 at 65536, 5.97
  // at 16384 and 256; at 100k 0.929 against 0.913; docs/benchmarks.md). CPU devices keep one
  // subgroup a workgroup and UL_COARSE_SEGMENT.
  static constexpr uint32_t kGpuListsWorkgroup = 128, kGpuSegmentLights = 16384;
  // Whether GPUs' fine pass culls by bitmasks (cull_lists.comp's cullBlockByBits): yes (H100,
  // 2026-12-25 15:50 UTC, visibility-compute at 1920x1080, courtyard: fine pass at 1M lights
  // 1.903 -> 1.480 ms, frame 4.791 -> 4.372; at 100k 0.206 -> 0.165, frame 0.847 -> 0.806;
  // clustered at 100k 1.290 -> 1.132; the same images; docs/benchmarks.md).
  static constexpr bool kGpuBitmask = true;
  // Whether GPUs' coarse pass culls by bitmasks (cull_coarse.comp): yes (H200, 2026-12-25 16:51
  // UTC, 1920x1080 courtyard: visibility-compute's coarse pass 0.457 -> 0.330 ms and frame 4.630 ->
  // 4.536 at 1M lights, 0.127 -> 0.096 and 0.823 -> 0.793 at 100k; deferred at 1M 7.415 -> 7.303;
  // the same images; docs/benchmarks.md). 2x2 blocks of tiles from bitmasks lost there (fine pass
  // at 1M 1.734 -> 2.552 ms): GPUs keep one list a workgroup (kGpuBlock).
  static constexpr bool kGpuCoarseBitmask = true;

  void setDepthImage(VkImageView depth, VkImageLayout layout);
  void setVisibilityBuffer(VkBuffer visibility);

  // Sizes the per-light and per-segment buffers for lightCount lights (before record). True when a
  // buffer was replaced (bindOutputs again).
  bool prepare(uint32_t lightCount);
  // Records the culling. ownBarriers: the public contract's leading and trailing barriers (the
  // renderer's passes carry their own). recorder: GPU timestamp marks of the steps, or null.
  // animation: the renderer's lights, animated in the sphere pass (GpuLights::Impl::
  // animationConstants): it reads `motion` and writes lights.positions first. Null: positions as given.
  struct Animation {
    VkBuffer motion = VK_NULL_HANDLE;
    gpu_shared::LightAnimationConstants constants{};
  };
  void record(VkCommandBuffer cmd, const CullLights& lights, const CullView& view, bool ownBarriers,
              gpu::FrameRecorder* recorder, const Animation* animation = nullptr);
  CullResult finishFrame();

  // The grid and capacities, as the renderer's FrameUniforms carry them for its shading passes.
  void writeGrid(gpu_shared::FrameUniforms& frame) const;
  // Binds the lists, counts, state, tile depth and spheres into a set of unilight's set-0 layout
  // (the renderer's shading passes read them there). Call after create and after every growth.
  void bindOutputs(gpu::DescriptorSet& set) const;

  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const;
  techniques::CullingSnapshot snapshot(gpu::Device& device) const;

  gpu::Device& device;
  CullerOptions options;
  CullMode mode;
  CullDepthSource source;
  CullOutput output;

 private:
  void allocate(uint64_t coarseCapacity, uint64_t entryCapacity);
  uint64_t listCount() const { return uint64_t(tilesX_) * tilesY_ * slices_; }
  // The scratch for K entries a list (the descriptor in the culler's own set rewritten).
  void allocateScratch(uint32_t entriesPerList);
  // K: `wanted` entries a list, or fewer where budgetBytes (over every list) holds fewer; at least 1.
  uint32_t scratchEntriesWithin(uint64_t wanted, uint64_t budgetBytes) const {
    return uint32_t(std::clamp<uint64_t>(budgetBytes / (listCount() * 4), 1, wanted));
  }
  bool scratchGrows_ = true;
  void ensureSphereCapacity(uint32_t lightCount);
  void writeUniforms(const CullLights& lights, const CullView& view);

  uint32_t tileSize_ = UL_TILE_SIZE, tilesX_ = 0, tilesY_ = 0, slices_ = 1;
  // The fine pass's block side (cull_lists.comp, UL_SPEC_CULL_BLOCK: a workgroup culls block_ x
  // block_ tiles, or as many depth slices of a cluster tile): kCpuBlock on CPU devices, kGpuBlock on GPUs.
  uint32_t block_ = 1;
  static constexpr uint32_t kCpuBlock = 2, kGpuBlock = 1;
  // The fine pass's lights a lane per step (UL_SPEC_CULL_LANE_ITEMS; in the bitmask form, per
  // iteration). GPUs: 4, whose loads in flight shortened each workgroup's chain of steps (H100,
  // 2026-12-25, visibility-compute at 1M courtyard lights, measured with steps: fine pass 3.46 ms
  // at 1, 2.41 at 4, 3.11 at 8; blocks of 2x2 tiles 4.51 at 1, 3.95 at 4: fewer, longer
  // workgroups; not yet measured with bitmasks). CPU devices: llvmpipe's loop budget (shared_types.h).
  static constexpr uint32_t kCpuLaneItems = UL_MAX_CULL_LANE_ITEMS, kGpuLaneItems = 4;
  uint32_t coarseX_ = 0, coarseY_ = 0;
  uint64_t coarseCapacity_ = 0, entryCapacity_ = 0;
  uint32_t segments_ = 1, sphereCapacity_ = 0, scratchEntriesPerList_ = 1;
  // Lights per coarse segment (the coarse pass's workgroup; FrameUniforms.cullSegments.y): the
  // constructor's pick, UL_COARSE_SEGMENT or kGpuSegmentLights.
  uint32_t segmentLights_ = UL_COARSE_SEGMENT;
  uint32_t lightCount_ = 0;
  gpu::Buffer uniforms_, viewSpheres_, coarseData_, lightLists_, listCounts_, tileDepth_, state_, stateReadback_,
      placeholder_, listScratch_;
  gpu::Image placeholderDepth_;  // VisibilityBuffer: what the unused depth-image binding names
  gpu::Sampler depthSampler_;
  gpu::DescriptorSet set_;
  gpu::Pipeline preparePipeline_, tileDepthPipeline_, coarsePipeline_, listsPipeline_;
  // The packed lists' first size: entries for this many lights a list on average (they grow to fit).
  static constexpr uint64_t kInitialEntriesPerList = 16;
  // The fine pass's scratch (K entries a list, cull_lists.comp): lists of up to K lights are culled
  // once, longer ones twice, and the longest list's workgroup sets the dispatch's time. K starts at
  // what 1/128 of the device-local heap holds within [kMinScratchBytes, kMaxScratchBytes], at most
  // kInitialScratchEntriesPerList; after a frame whose longest list exceeded K, K grows to the next
  // power of two above it (finishFrame), within 1/64 of the heap and kMaxGrownScratchBytes, at most
  // kMaxScratchEntriesPerList. On the H100 (80 GB) at 1M courtyard lights of 1.16 m, 1920x1080: the
  // longest list held 28,443 lights, and with K = 8,192 the 141 lists culled twice held the fine
  // pass at 4.54 ms against about 2.4 for one culling at 3b1970a (docs/benchmarks.md, 2026-12-15
  // 11:00 UTC). Only the entries written are touched.
  static constexpr uint64_t kInitialScratchEntriesPerList = 8192, kMaxScratchEntriesPerList = 65536,
                            kMinScratchBytes = 64ull << 20, kMaxScratchBytes = 512ull << 20,
                            kMaxGrownScratchBytes = 2048ull << 20;
};

}  // namespace unilight
