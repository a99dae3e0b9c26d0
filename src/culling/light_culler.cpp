// GPU light culling: view-space spheres once per light, tile depth bounds (when a depth source
// exists), coarse 128 px tiles culled against every light (one workgroup per coarse tile and
// segment of lights: 4096 on CPU devices, 16384 on GPUs), then tiles or clusters culled against
// their coarse tile's lists in one dispatch that also packs them: each workgroup culls its block of lists (one list on GPUs; four
// sharing a coarse tile on CPU devices) into a scratch, takes each list's place with an atomic on
// a frame counter and copies it there (cull_lists.comp). On GPUs both passes take their lists
// from bitmasks of the lights that pass (ordered_append.glsl), CPU devices in steps. The fine lists are
// packed end to end (memory follows the frame's entries, not lists x the longest list); coarse
// lists have a fixed capacity per (coarse tile, segment). Every list is ordered by light index.
// More entries than a buffer holds is reported, the buffer grows to fit, and the frame runs
// again, so no light is ever dropped (growth is bounded by the device's memory and buffer limits).
#include <algorithm>
#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "culling/culler_internal.h"
#include "embedded_shaders.h"
#include "engine_access.h"
#include "unilight/error.h"

namespace unilight {
namespace {

namespace gs = unilight::gpu_shared;

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
constexpr VkDescriptorType kBuf = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
// cull_lists.comp's blocks: a block's tiles share a coarse tile, and its lists' pass bits fill one uint.
static_assert(UL_COARSE_TILE_SIZE % (UL_TILE_SIZE * UL_MAX_CULL_BLOCK) == 0);
// A coarse entry holds a light index and its rectangle of cells (shared_types.h).
static_assert(kMaxLights <= (1ull << UL_COARSE_ENTRY_INDEX_BITS));
static_assert(UL_COARSE_ENTRY_INDEX_BITS + 4 * UL_COARSE_ENTRY_CELL_BITS == 32);
static_assert(UL_COARSE_TILE_SIZE / UL_TILE_SIZE <= (1 << UL_COARSE_ENTRY_CELL_BITS) &&
              UL_COARSE_TILE_SIZE / UL_CLUSTER_TILE_SIZE <= (1 << UL_COARSE_ENTRY_CELL_BITS));
static_assert(UL_CLUSTER_SLICES % (UL_MAX_CULL_BLOCK * UL_MAX_CULL_BLOCK) == 0);
static_assert(UL_MAX_CULL_BLOCK * UL_MAX_CULL_BLOCK * UL_MAX_CULL_LANE_ITEMS <= 32);
// ... and a step's count for one list fits its 16-bit field of the packed sums.
static_assert(UL_CULL_WORKGROUP * UL_MAX_CULL_LANE_ITEMS <= 0xFFFF &&
              LightCuller::Impl::kGpuListsWorkgroup * UL_MAX_CULL_LANE_ITEMS <= 0xFFFF);
// ... and so does a bitmask chunk's (cullBlockByBits appends a whole chunk at once).
static_assert(UL_CULL_BITMASK_CHUNK <= 0xFFFF && UL_CULL_BITMASK_CHUNK % 32 == 0);

void dispatchBarrier(VkCommandBuffer cmd) {
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT);
}

std::vector<uint32_t> readWords(gpu::Device& device, const gpu::Buffer& buffer, uint64_t words) {
  std::vector<uint8_t> bytes = gpu::readBuffer(device, buffer, words * 4);
  std::vector<uint32_t> out(words);
  std::memcpy(out.data(), bytes.data(), words * 4);
  return out;
}

}  // namespace

LightCuller::Impl::Impl(gpu::Device& d, const CullerOptions& o, CullDepthSource s, uint64_t initialListCapacity,
                        int32_t workgroupSize, uint32_t scratchEntriesPerList, int32_t block, int32_t cellTest,
                        int32_t bitmask, int32_t coarseBitmask)
    : device(d), options(o), mode(s == CullDepthSource::None ? CullMode::Clusters : CullMode::TilesWithDepth),
      source(s) {
  const uint32_t maxDim = std::min(device.limits().maxImageDimension2D, 16384u);
  if (o.width == 0 || o.height == 0 || o.width > maxDim || o.height > maxDim)
    throw Error(ErrorKind::InvalidArgument, fmt::format("LightCuller: viewport {}x{} is outside 1x1 .. {}x{}",
                                                        o.width, o.height, maxDim, maxDim));
  tileSize_ = mode == CullMode::Clusters ? UL_CLUSTER_TILE_SIZE : UL_TILE_SIZE;
  slices_ = mode == CullMode::Clusters ? UL_CLUSTER_SLICES : 1;
  tilesX_ = (o.width + tileSize_ - 1) / tileSize_;
  tilesY_ = (o.height + tileSize_ - 1) / tileSize_;
  coarseX_ = (o.width + UL_COARSE_TILE_SIZE - 1) / UL_COARSE_TILE_SIZE;
  coarseY_ = (o.height + UL_COARSE_TILE_SIZE - 1) / UL_COARSE_TILE_SIZE;
  if (block > int32_t(UL_MAX_CULL_BLOCK) || block == 0)
    throw Error(ErrorKind::InvalidArgument, fmt::format("LightCuller: culling block {} is not 1 or 2", block));
  block_ = block > 0 ? uint32_t(block) : device.isCpu() ? kCpuBlock : kGpuBlock;

  // The culler's own set: the shaders' set-0 binding numbers, only those culling reads or writes.
  constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
  std::vector<gpu::DescriptorBinding> bindings = {
      {UL_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kCompute},
      {UL_BINDING_LIGHTS, kBuf, 1, kCompute},
      {UL_BINDING_LIGHT_MOTION, kBuf, 1, kCompute},
      {UL_BINDING_LIGHT_INDICES, kBuf, 1, kCompute},
      {UL_BINDING_LIGHT_GRID, kBuf, 1, kCompute},
      {UL_BINDING_LIST_STATE, kBuf, 1, kCompute},
      {UL_BINDING_COARSE_LISTS, kBuf, 1, kCompute},
      {UL_BINDING_VIEW_SPHERES, kBuf, 1, kCompute},
      {UL_BINDING_TILE_DEPTH, kBuf, 1, kCompute},
      {UL_BINDING_LIST_SCRATCH, kBuf, 1, kCompute},
  };
  // The depth sources only where tile depth runs: every binding of a set must hold a descriptor
  // when it is bound (lavapipe reads them all at bind time).
  if (source != CullDepthSource::None) {
    bindings.push_back({UL_BINDING_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, kCompute});
    bindings.push_back({UL_BINDING_VISIBILITY_BUFFER, kBuf, 1, kCompute});
  }
  set_ = gpu::DescriptorSet(device, bindings);
  VkDescriptorSetLayout sets[] = {set_.layout()};
  std::vector<gpu::SpecializationValue> spec = {{UL_SPEC_CULL_MODE, uint32_t(mode)}};
  preparePipeline_ = gpu::Pipeline(device, shaders::cull_prepare_comp, sets, sizeof(gs::LightAnimationConstants));
  // Workgroups of one subgroup on CPU devices: lavapipe runs a workgroup's subgroups as coroutines
  // and every barrier switches between them (fine culling's barriers every step, three per tile
  // of tile depth); with one subgroup there is nothing to switch to. GPUs keep the wide groups
  // (UL_*_WORKGROUP). The lists are the same either way: both passes append in light order.
  if (workgroupSize > 0 && !std::has_single_bit(uint32_t(workgroupSize)))
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("LightCuller: culling workgroup size {} is not a power of two", workgroupSize));
  const bool oneSubgroup = workgroupSize > 0 || (workgroupSize < 0 && device.isCpu());
  const uint32_t group = workgroupSize > 0 ? uint32_t(workgroupSize) : device.subgroupSize();
  std::vector<gpu::SpecializationValue> coarseSpec = spec;
  std::vector<gpu::SpecializationValue> listsSpec = {{UL_SPEC_CULL_MODE, uint32_t(mode)}, {UL_SPEC_CULL_BLOCK, block_}};
  std::vector<gpu::SpecializationValue> depthSpec = {
      {UL_SPEC_DEPTH_SOURCE, source == CullDepthSource::VisibilityBuffer ? 1u : 0u}};
  if (oneSubgroup) {
    coarseSpec.push_back({UL_SPEC_CULL_GROUP, std::min<uint32_t>(group, UL_COARSE_WORKGROUP)});
    listsSpec.push_back({UL_SPEC_CULL_GROUP, std::min<uint32_t>(group, UL_CULL_WORKGROUP)});
    depthSpec.push_back({UL_SPEC_CULL_GROUP, std::min<uint32_t>(group, UL_TILE_SIZE * UL_TILE_SIZE)});
  }
  // llvmpipe's loop budget (shared_types.h, UL_SPEC_CULL_ONE_SUBGROUP): on CPU devices, whose
  // subgroup size is fixed, a one-subgroup workgroup's sums compile without the loop over
  // subgroups. The fine pass's lights a lane per step: culler_internal.h (kCpuLaneItems, kGpuLaneItems).
  if (device.isCpu()) {
    const bool single = oneSubgroup && group <= device.subgroupSize();
    coarseSpec.push_back({UL_SPEC_CULL_ONE_SUBGROUP, single ? 1u : 0u});
    listsSpec.push_back({UL_SPEC_CULL_ONE_SUBGROUP, single ? 1u : 0u});
  }
  listsSpec.push_back({UL_SPEC_CULL_LANE_ITEMS, device.isCpu() ? kCpuLaneItems : kGpuLaneItems});
  // GPUs: wider fine steps over longer segments (culler_internal.h), where the workgroup's
  // subgroups fit the per-subgroup sums (UL_COARSE_WORKGROUP of them, ordered_append.glsl).
  if (!oneSubgroup && kGpuListsWorkgroup / device.subgroupSize() <= UL_COARSE_WORKGROUP) {
    listsSpec.push_back({UL_SPEC_CULL_GROUP, kGpuListsWorkgroup});
    segmentLights_ = kGpuSegmentLights;
  }
  // The coarse entries' cells (culling.glsl's packCoarseEntry), tested before a sphere is read:
  // off by default. On lavapipe the test cost more than the reads it saved (deferred, 100k
  // courtyard lights, 640x360, 2026-12-25: cull 53 -> 65 ms; llvmpipe's 8 lanes read unless all 8
  // skip). On an H200 (2026-12-25 13:25, visibility-compute at 1M lights, docs/benchmarks.md) it
  // shortened the fine pass (segments of 4096: 2.60 against 3.15 ms, the coarse pass 0.57 against
  // 0.38; with kGpuSegmentLights and kGpuListsWorkgroup in a probe whose coarse pass computed cells
  // either way, frame 4.900 against 5.046). With main's own settings it lost on the H100 (2026-12-25
  // 15:35, frame at 1M 4.807 against 4.791; with the fine pass from bitmasks at 15:50, 4.553
  // against 4.372: the coarse pass's cells cost more than the fine pass saved), so it is off on
  // every device. Test CoarseEntriesCellRectanglesKeepEveryLight holds both settings.
  // Both passes take it: where it is off the coarse pass writes bare indices, no rectangle.
  const uint32_t cells = cellTest >= 0 ? uint32_t(cellTest != 0) : 0u;
  listsSpec.push_back({UL_SPEC_CULL_CELL_TEST, cells});
  coarseSpec.push_back({UL_SPEC_CULL_CELL_TEST, cells});
  // The lists from bitmasks of a chunk's passing entries (ordered_append.glsl's bitmask form; the
  // fine pass's cullBlockByBits): GPUs' pick (culler_internal.h). Not on CPU devices: there the
  // fine pass's steps of 2x2 blocks cost less (lavapipe, 2026-12-25, deferred, 10k courtyard
  // lights, 1280x720: cull 22.7-23.1 ms against 26.8-27.0 with bitmasks; docs/benchmarks.md).
  // bitmask, coarseBitmask n > 0: chunks of n words (tests: chunks shorter than a segment).
  constexpr int32_t kMaxWords = UL_CULL_BITMASK_CHUNK / 32;
  for (const auto& [name, value] : {std::pair{"bitmask", bitmask}, std::pair{"coarse bitmask", coarseBitmask}})
    if (value < -1 || value > kMaxWords)
      throw Error(ErrorKind::InvalidArgument,
                  fmt::format("LightCuller: {} chunk of {} words is not -1 (automatic), 0 (off) or 1..{}", name,
                              value, kMaxWords));
  const int32_t words = bitmask >= 0 ? bitmask : !device.isCpu() && kGpuBitmask ? kMaxWords : 0;
  const int32_t coarseWords = coarseBitmask >= 0 ? coarseBitmask : !device.isCpu() && kGpuCoarseBitmask ? kMaxWords : 0;
  listsSpec.push_back({UL_SPEC_CULL_BITMASK, uint32_t(words)});
  coarseSpec.push_back({UL_SPEC_CULL_BITMASK, uint32_t(coarseWords)});
  if (source != CullDepthSource::None)
    tileDepthPipeline_ = gpu::Pipeline(device, shaders::tile_depth_comp, sets, 0, depthSpec);
  coarsePipeline_ = gpu::Pipeline(device, shaders::cull_coarse_comp, sets, 0, coarseSpec);
  listsPipeline_ = gpu::Pipeline(device, shaders::cull_lists_comp, sets, 0, listsSpec);

  uniforms_ = gpu::Buffer(device, sizeof(gs::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                          gpu::MemoryUse::Upload, "culling uniforms");
  const uint64_t tiles = uint64_t(tilesX_) * tilesY_;
  tileDepth_ = gpu::Buffer(device, (tiles * 4 + 2ull * coarseX_ * coarseY_) * 4, kStorage,
                           gpu::MemoryUse::DeviceLocal, "tile depth bounds");
  state_ = gpu::Buffer(device, sizeof(gs::ListState), kStorage, gpu::MemoryUse::DeviceLocal, "list state");
  stateReadback_ = gpu::Buffer(device, sizeof(gs::ListState), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               gpu::MemoryUse::Readback, "list state readback");
  // tile_depth.comp declares both depth sources; the one not in use names the culler's own
  // placeholder (the buffer also stands for an absent light buffer when there are no lights).
  placeholder_ = gpu::Buffer(device, 16, kStorage, gpu::MemoryUse::DeviceLocal, "unused depth source");
  depthSampler_ = gpu::Sampler(device, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, false);
  if (source == CullDepthSource::VisibilityBuffer) {
    placeholderDepth_ = gpu::createImageInLayout(
        device, {1, 1, 1, VK_FORMAT_R32_SFLOAT, VK_IMAGE_USAGE_SAMPLED_BIT}, VK_IMAGE_LAYOUT_GENERAL,
        "unused depth image");
    setDepthImage(placeholderDepth_.view(), VK_IMAGE_LAYOUT_GENERAL);
  }
  set_.writeBuffer(UL_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms_.handle());
  set_.writeBuffer(UL_BINDING_TILE_DEPTH, kBuf, tileDepth_.handle());
  set_.writeBuffer(UL_BINDING_LIST_STATE, kBuf, state_.handle());
  if (source != CullDepthSource::None) set_.writeBuffer(UL_BINDING_VISIBILITY_BUFFER, kBuf, placeholder_.handle());
  // Per list: its length, then its first entry.
  const uint64_t lists = listCount();
  listCounts_ = gpu::Buffer(device, 2 * lists * 4, kStorage, gpu::MemoryUse::DeviceLocal,
                            "light list lengths and offsets");
  set_.writeBuffer(UL_BINDING_LIGHT_GRID, kBuf, listCounts_.handle());
  output.counts = listCounts_.handle();
  // The fine pass keeps each list's first K lights while it counts the list, then copies them
  // into place: only lists longer than K are culled twice. K: within the scratch budget, growing
  // to the longest list (finishFrame); a test's K stays as given.
  const uint64_t scratchBytes = std::clamp<uint64_t>(device.deviceLocalHeapBytes() / 128, kMinScratchBytes,
                                                     kMaxScratchBytes);
  scratchGrows_ = scratchEntriesPerList == 0;
  allocateScratch(scratchEntriesPerList ? scratchEntriesPerList
                                        : scratchEntriesWithin(kInitialScratchEntriesPerList, scratchBytes));
  output.tilesX = tilesX_;
  output.tilesY = tilesY_;
  output.slices = slices_;
  output.tileSize = tileSize_;
  ensureSphereCapacity(1024);
  // The test knob sets both capacities (1: everything overflows at first).
  allocate(initialListCapacity ? initialListCapacity : 256,
           initialListCapacity ? initialListCapacity : lists * kInitialEntriesPerList);
  output.grid = uniforms_.handle();
}

void LightCuller::Impl::setDepthImage(VkImageView depth, VkImageLayout layout) {
  set_.writeImage(UL_BINDING_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, depth, depthSampler_.handle(), layout);
}

void LightCuller::Impl::setVisibilityBuffer(VkBuffer visibility) {
  set_.writeBuffer(UL_BINDING_VISIBILITY_BUFFER, kBuf, visibility);
}

void LightCuller::Impl::allocate(uint64_t coarseCapacity, uint64_t entryCapacity) {
  const uint64_t coarseTiles = uint64_t(coarseX_) * coarseY_;
  const uint64_t coarseLists = coarseTiles * segments_;
  const uint64_t coarseBytes = (coarseLists + coarseLists * coarseCapacity) * 4;
  const uint64_t listBytes = entryCapacity * 4;
  const uint64_t limit = device.limits().maxStorageBufferRange;
  // The entries' count and offsets are uints in the shaders: below 2^32 whatever the device allows.
  if (coarseBytes > limit || listBytes > limit || entryCapacity > 0xFFFFFFFFull ||
      coarseBytes + listBytes > device.deviceLocalHeapBytes() / 2)
    throw Error(ErrorKind::OutOfMemory,
                fmt::format("light lists would need {} MiB ({} coarse lists x {} lights, {} list entries); the "
                            "device allows {} MiB per buffer: use fewer lights or smaller radii",
                            (coarseBytes + listBytes) >> 20, coarseLists, coarseCapacity, entryCapacity,
                            limit >> 20));
  gpu::growBuffer(device, coarseData_, coarseBytes, kStorage, gpu::MemoryUse::DeviceLocal, "coarse light lists");
  coarseCapacity_ = coarseCapacity;
  set_.writeBuffer(UL_BINDING_COARSE_LISTS, kBuf, coarseData_.handle());
  // The lists the caller binds change only when they grow (finishFrame), not with the light count.
  if (entryCapacity == entryCapacity_ && lightLists_) return;
  gpu::growBuffer(device, lightLists_, listBytes, kStorage, gpu::MemoryUse::DeviceLocal, "light lists");
  entryCapacity_ = entryCapacity;
  set_.writeBuffer(UL_BINDING_LIGHT_INDICES, kBuf, lightLists_.handle());
  output.lists = lightLists_.handle();
  output.entryCapacity = uint32_t(entryCapacity_);
}

void LightCuller::Impl::ensureSphereCapacity(uint32_t lightCount) {
  if (viewSpheres_ && lightCount <= sphereCapacity_) return;
  const uint32_t capacity = uint32_t(gpu::capacityToFit(sphereCapacity_, lightCount, 1024));
  gpu::growBuffer(device, viewSpheres_, uint64_t(capacity) * 16, kStorage, gpu::MemoryUse::DeviceLocal,
                  "view-space light spheres");
  sphereCapacity_ = capacity;
  set_.writeBuffer(UL_BINDING_VIEW_SPHERES, kBuf, viewSpheres_.handle());
}

bool LightCuller::Impl::prepare(uint32_t lightCount) {
  lightCount_ = lightCount;
  const bool spheresGrew = !viewSpheres_ || lightCount > sphereCapacity_;
  ensureSphereCapacity(lightCount);
  uint32_t segments = std::max<uint32_t>(1, (lightCount + segmentLights_ - 1) / segmentLights_);
  if (segments != segments_) {
    segments_ = segments;
    allocate(coarseCapacity_, entryCapacity_);
    return true;
  }
  return spheresGrew;
}

void LightCuller::Impl::writeGrid(gs::FrameUniforms& f) const {
  f.cullSegments = glm::uvec4(segments_, segmentLights_, scratchEntriesPerList_, 0);
  f.cullGrid = glm::uvec4(tilesX_, tilesY_, slices_, tileSize_);
  f.cullCapacity = glm::uvec4(uint32_t(coarseCapacity_), uint32_t(entryCapacity_), coarseX_, coarseY_);
}

// The fields of FrameUniforms that culling reads, computed as the renderer computes its own (the
// same expressions, so the renderer's culled techniques cull exactly as before).
void LightCuller::Impl::writeUniforms(const CullLights& lights, const CullView& view) {
  gs::FrameUniforms f{};
  f.viewFromWorld = view.viewFromWorld;
  f.clipFromWorld = view.clipFromView * view.viewFromWorld;
  f.viewFromClip = glm::inverse(view.clipFromView);
  f.worldFromView = glm::inverse(view.viewFromWorld);
  f.viewport = glm::vec4(float(options.width), float(options.height), 1.0f / float(options.width),
                         1.0f / float(options.height));
  f.projection = glm::vec4(view.nearPlane, view.farPlane, 0.0f, 0.0f);
  const float logDepth = std::log(view.farPlane / view.nearPlane);
  f.clusterDepth = glm::vec4(logDepth / float(UL_CLUSTER_SLICES), view.nearPlane,
                             float(UL_CLUSTER_SLICES) / logDepth, 0.0f);
  f.counts = glm::uvec4(lights.count, tilesX_, tilesY_, UL_CLUSTER_SLICES);
  writeGrid(f);
  std::memcpy(uniforms_.mapped(), &f, sizeof(f));
}

void LightCuller::Impl::record(VkCommandBuffer cmd, const CullLights& lights, const CullView& view,
                               bool ownBarriers, gpu::FrameRecorder* recorder, const Animation* animation) {
  if (lights.count > 0 && !lights.positions)
    throw Error(ErrorKind::InvalidArgument, "LightCuller::record: positions buffer is VK_NULL_HANDLE");
  if (!(view.nearPlane > 0.0f) || !(view.farPlane > view.nearPlane))
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("LightCuller::record: near {} and far {} must satisfy 0 < near < far", view.nearPlane,
                            view.farPlane));
  if (lights.count != lightCount_ || !viewSpheres_) prepare(lights.count);
  // Written every frame: a buffer the caller replaced may come back with the same handle value.
  // (The previous frame has completed, so the set is not in use.) No lights: nothing is read.
  set_.writeBuffer(UL_BINDING_LIGHTS, kBuf, lights.positions ? lights.positions : placeholder_.handle());
  set_.writeBuffer(UL_BINDING_LIGHT_MOTION, kBuf, animation ? animation->motion : placeholder_.handle());
  const gs::LightAnimationConstants animate = animation ? animation->constants : gs::LightAnimationConstants{};
  writeUniforms(lights, view);
  auto mark = [&](const char* name) {
    if (recorder) recorder->mark(cmd, name);
  };
  if (ownBarriers)  // everything recorded before (light upload, depth writes, last frame's reads) first
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT | VK_ACCESS_2_MEMORY_READ_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkDescriptorSet set = set_.set();
  const uint64_t tiles = uint64_t(tilesX_) * tilesY_;
  const uint64_t coarseTiles = uint64_t(coarseX_) * coarseY_;
  vkCmdFillBuffer(cmd, state_.handle(), 0, VK_WHOLE_SIZE, 0);  // the fine lists' entry counter at 0
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, preparePipeline_.handle());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, preparePipeline_.layout(), 0, 1, &set, 0, nullptr);
  vkCmdPushConstants(cmd, preparePipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(animate), &animate);
  vkCmdDispatch(cmd, std::max(1u, (lights.count + UL_CULL_WORKGROUP - 1) / UL_CULL_WORKGROUP), 1, 1);
  mark("spheres");
  if (mode == CullMode::TilesWithDepth) {
    // Coarse min starts at the largest float, coarse max at 0; the tile pass narrows them.
    vkCmdFillBuffer(cmd, tileDepth_.handle(), tiles * 16, coarseTiles * 4, 0x7F7FFFFFu);
    vkCmdFillBuffer(cmd, tileDepth_.handle(), tiles * 16 + coarseTiles * 4, coarseTiles * 4, 0u);
    dispatchBarrier(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tileDepthPipeline_.handle());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tileDepthPipeline_.layout(), 0, 1, &set, 0, nullptr);
    vkCmdDispatch(cmd, tilesX_, tilesY_, 1);
    mark("tile-depth");
  }
  dispatchBarrier(cmd);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, coarsePipeline_.handle());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, coarsePipeline_.layout(), 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cmd, coarseX_, coarseY_, segments_);
  mark("coarse");
  // The fine lists, culled and packed in one dispatch (cull_lists.comp).
  dispatchBarrier(cmd);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, listsPipeline_.handle());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, listsPipeline_.layout(), 0, 1, &set, 0, nullptr);
  if (mode == CullMode::Clusters)  // blocks of block_ x block_ depth slices
    vkCmdDispatch(cmd, tilesX_, tilesY_, (slices_ + block_ * block_ - 1) / (block_ * block_));
  else  // blocks of block_ x block_ tiles
    vkCmdDispatch(cmd, (tilesX_ + block_ - 1) / block_, (tilesY_ + block_ - 1) / block_, 1);
  mark("lists");
  gpu::recordCopyToHost(cmd, state_, stateReadback_, sizeof(gs::ListState));
  if (ownBarriers)  // the lists, counts and grid are readable by the caller's shading
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_READ_BIT);
}

void LightCuller::Impl::allocateScratch(uint32_t entriesPerList) {
  gpu::Buffer scratch(device, listCount() * entriesPerList * 4, kStorage, gpu::MemoryUse::DeviceLocal, "light list scratch");
  listScratch_ = std::move(scratch);  // the old one's frames have completed (finishFrame, or none yet)
  scratchEntriesPerList_ = entriesPerList;
  set_.writeBuffer(UL_BINDING_LIST_SCRATCH, kBuf, listScratch_.handle());
}

CullResult LightCuller::Impl::finishFrame() {
  stateReadback_.invalidate();
  gs::ListState s;
  std::memcpy(&s, stateReadback_.mapped(), sizeof(s));
  CullResult r;
  // A wrapped counter: 2^32 entries or more (allocate refuses them).
  const uint64_t wanted = (s.overflow & UL_LIST_OVERFLOW_WRAPPED) ? (1ull << 32) : s.entries;
  r.entries = std::min<uint64_t>(wanted, entryCapacity_);
  r.longestList = s.maxListLength;
  r.listsCulledTwice = s.longLists;
  r.scratchEntries = scratchEntriesPerList_;
  // The next frame holds this one's longest list in the scratch, where the budget allows (the
  // frame that completed is done with the old buffer; the next record() reads the new K).
  if (scratchGrows_ && s.maxListLength > scratchEntriesPerList_) {
    const uint64_t budget = std::clamp<uint64_t>(device.deviceLocalHeapBytes() / 64, kMinScratchBytes,
                                                 kMaxGrownScratchBytes);
    const uint32_t k = scratchEntriesWithin(
        std::min<uint64_t>(std::bit_ceil(uint64_t(s.maxListLength)), kMaxScratchEntriesPerList), budget);
    if (k > scratchEntriesPerList_) {
      try {
        allocateScratch(k);
      } catch (const Error&) {  // no memory for it now: the lists stay right, the long ones culled twice
        scratchGrows_ = false;
      }
    }
  }
  if (!s.overflow) return r;
  // Grow to what this frame wanted (rounded up) and run it again: no light is dropped. (A frame
  // whose coarse lists were cut short wants more fine entries once they grow: a second round.)
  allocate(gpu::capacityToFit(coarseCapacity_, s.maxCoarseLength), gpu::capacityToFit(entryCapacity_, wanted));
  r.recordAgain = true;
  return r;
}

void LightCuller::Impl::bindOutputs(gpu::DescriptorSet& set) const {
  set.writeBuffer(UL_BINDING_TILE_DEPTH, kBuf, tileDepth_.handle());
  set.writeBuffer(UL_BINDING_LIST_STATE, kBuf, state_.handle());
  set.writeBuffer(UL_BINDING_VIEW_SPHERES, kBuf, viewSpheres_.handle());
  set.writeBuffer(UL_BINDING_COARSE_LISTS, kBuf, coarseData_.handle());
  set.writeBuffer(UL_BINDING_LIGHT_INDICES, kBuf, lightLists_.handle());
  set.writeBuffer(UL_BINDING_LIGHT_GRID, kBuf, listCounts_.handle());
}

techniques::CullingSnapshot LightCuller::Impl::snapshot(gpu::Device& d) const {
  techniques::CullingSnapshot out;
  out.mode = mode;
  out.tilesX = tilesX_;
  out.tilesY = tilesY_;
  out.slices = slices_;
  out.tileSize = tileSize_;
  const uint64_t lists = listCount();
  std::vector<uint32_t> counts = readWords(d, listCounts_, 2 * lists);
  std::vector<uint32_t> entries = readWords(d, lightLists_, entryCapacity_);
  out.lists.resize(lists);
  for (uint64_t i = 0; i < lists; ++i) {
    const uint64_t first = std::min<uint64_t>(counts[lists + i], entryCapacity_);
    const uint64_t n = std::min<uint64_t>(counts[i], entryCapacity_ - first);
    out.lists[i].assign(entries.begin() + first, entries.begin() + first + n);
  }
  if (mode == CullMode::TilesWithDepth) {
    std::vector<uint32_t> depth = readWords(d, tileDepth_, uint64_t(tilesX_) * tilesY_ * 4);
    out.tileDepth.resize(uint64_t(tilesX_) * tilesY_);
    std::memcpy(out.tileDepth.data(), depth.data(), out.tileDepth.size() * sizeof(gs::TileDepth));
  }
  std::vector<uint32_t> state = readWords(d, state_, sizeof(gs::ListState) / 4);
  std::memcpy(&out.state, state.data(), sizeof(out.state));
  return out;
}

std::vector<std::pair<std::string, uint64_t>> LightCuller::Impl::memoryUsage() const {
  return {{fmt::format("coarse light lists ({} per coarse tile x segment, {} segments)", coarseCapacity_, segments_),
           coarseData_.size()},
          {"view-space light spheres", viewSpheres_.size()},
          {fmt::format("light lists ({} entries over every {}, packed)", entryCapacity_,
                       mode == CullMode::Clusters ? "cluster" : "tile"),
           lightLists_.size() + listCounts_.size()},
          {fmt::format("light list scratch ({} per {})", scratchEntriesPerList_,
                       mode == CullMode::Clusters ? "cluster" : "tile"),
           listScratch_.size()},
          {"tile depth bounds and list state", tileDepth_.size() + state_.size()}};
}

// ---- The public class: the same implementation, with the contract's barriers ----------------

LightCuller::LightCuller(Engine& engine, const CullerOptions& options)
    : impl_(std::make_unique<Impl>(detail::EngineAccess::device(engine), options,
                                   options.depth == CullDepth::Image ? techniques::CullDepthSource::Image
                                                                     : techniques::CullDepthSource::None,
                                   0)) {}
LightCuller::LightCuller(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LightCuller::~LightCuller() = default;

void LightCuller::setDepth(VkImageView depth, VkImageLayout layout) {
  if (impl_->source != techniques::CullDepthSource::Image)
    throw Error(ErrorKind::InvalidArgument, "LightCuller::setDepth: this culler was made with CullDepth::None");
  if (!depth) throw Error(ErrorKind::InvalidArgument, "LightCuller::setDepth: depth view is VK_NULL_HANDLE");
  impl_->setDepthImage(depth, layout);
  depthSet_ = true;
}

void LightCuller::record(VkCommandBuffer cmd, const CullLights& lights, const CullView& view) {
  if (impl_->source == techniques::CullDepthSource::Image && !depthSet_)
    throw Error(ErrorKind::InvalidArgument, "LightCuller::record: CullDepth::Image needs setDepth() first");
  impl_->record(cmd, lights, view, true, nullptr);
}

CullResult LightCuller::finishFrame() { return impl_->finishFrame(); }
const CullOutput& LightCuller::output() const { return impl_->output; }
const CullerOptions& LightCuller::options() const { return impl_->options; }

}  // namespace unilight
