#include "techniques/light_culler.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "embedded_shaders.h"

namespace unilight::techniques {
namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_SRC_BIT;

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

void LightCuller::create(RenderContext& ctx, CullMode mode, bool fromVisibilityBuffer) {
  mode_ = mode;
  tileSize_ = mode == CullMode::Clusters ? UL_CLUSTER_TILE_SIZE : UL_TILE_SIZE;
  slices_ = mode == CullMode::Clusters ? UL_CLUSTER_SLICES : 1;
  tilesX_ = (ctx.options.width + tileSize_ - 1) / tileSize_;
  tilesY_ = (ctx.options.height + tileSize_ - 1) / tileSize_;
  coarseX_ = (ctx.options.width + UL_COARSE_TILE_SIZE - 1) / UL_COARSE_TILE_SIZE;
  coarseY_ = (ctx.options.height + UL_COARSE_TILE_SIZE - 1) / UL_COARSE_TILE_SIZE;
  gpu::Device& device = *ctx.device;
  VkDescriptorSetLayout sets[] = {ctx.globalSet->layout()};
  std::vector<gpu::SpecializationValue> spec = {{UL_SPEC_CULL_MODE, uint32_t(mode)}};
  preparePipeline_ = gpu::Pipeline(device, shaders::cull_prepare_comp, sets, 0);
  tileDepthPipeline_ = gpu::Pipeline(device, shaders::tile_depth_comp, sets, 0,
                                     {{UL_SPEC_DEPTH_SOURCE, fromVisibilityBuffer ? 1u : 0u}});
  coarsePipeline_ = gpu::Pipeline(device, shaders::cull_coarse_comp, sets, 0, spec);
  listsPipeline_ = gpu::Pipeline(device, shaders::cull_lists_comp, sets, 0, spec);

  const uint64_t tiles = uint64_t(tilesX_) * tilesY_;
  tileDepth_ = gpu::Buffer(device, (tiles * 4 + 2ull * coarseX_ * coarseY_) * 4, kStorage,
                           gpu::MemoryUse::DeviceLocal, "tile depth bounds");
  state_ = gpu::Buffer(device, sizeof(gs::ListState), kStorage, gpu::MemoryUse::DeviceLocal, "list state");
  stateReadback_ = gpu::Buffer(device, sizeof(gs::ListState), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               gpu::MemoryUse::Readback, "list state readback");
  ctx.globalSet->writeBuffer(UL_BINDING_TILE_DEPTH, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, tileDepth_.handle());
  ctx.globalSet->writeBuffer(UL_BINDING_LIST_STATE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, state_.handle());
  ensureSphereCapacity(ctx, 1024);
  uint64_t coarse = ctx.initialListCapacity ? ctx.initialListCapacity : 256;
  uint64_t fine = ctx.initialListCapacity ? ctx.initialListCapacity : 256;
  allocate(ctx, coarse, fine);
}

void LightCuller::allocate(RenderContext& ctx, uint64_t coarseCapacity, uint64_t listCapacity) {
  gpu::Device& device = *ctx.device;
  const uint64_t coarseTiles = uint64_t(coarseX_) * coarseY_;
  const uint64_t lists = uint64_t(tilesX_) * tilesY_ * slices_;
  const uint64_t coarseLists = coarseTiles * segments_;
  const uint64_t coarseBytes = (coarseLists + coarseLists * coarseCapacity) * 4;
  const uint64_t listBytes = lists * listCapacity * 4;
  const uint64_t limit = device.limits().maxStorageBufferRange;
  if (coarseBytes > limit || listBytes > limit || coarseBytes + listBytes > device.deviceLocalHeapBytes() / 2)
    throw Error(ErrorKind::OutOfMemory,
                fmt::format("light lists would need {} MiB ({} coarse lists x {} lights, {} lists x {} "
                            "lights); the device allows {} MiB per buffer: use fewer lights or smaller radii",
                            (coarseBytes + listBytes) >> 20, coarseLists, coarseCapacity, lists,
                            listCapacity, limit >> 20));
  if (coarseData_) device.waitIdle();
  coarseData_ = gpu::Buffer(device, coarseBytes, kStorage, gpu::MemoryUse::DeviceLocal, "coarse light lists");
  lightLists_ = gpu::Buffer(device, listBytes, kStorage, gpu::MemoryUse::DeviceLocal, "light lists");
  listCounts_ = gpu::Buffer(device, lists * 4, kStorage, gpu::MemoryUse::DeviceLocal, "light list lengths");
  coarseCapacity_ = coarseCapacity;
  listCapacity_ = listCapacity;
  ctx.globalSet->writeBuffer(UL_BINDING_COARSE_LISTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, coarseData_.handle());
  ctx.globalSet->writeBuffer(UL_BINDING_LIGHT_INDICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lightLists_.handle());
  ctx.globalSet->writeBuffer(UL_BINDING_LIGHT_GRID, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, listCounts_.handle());
}

void LightCuller::ensureSphereCapacity(RenderContext& ctx, uint32_t lightCount) {
  if (viewSpheres_ && lightCount <= sphereCapacity_) return;
  uint32_t capacity = std::max<uint32_t>(1024, std::bit_ceil(lightCount));
  if (viewSpheres_) ctx.device->waitIdle();
  viewSpheres_ = gpu::Buffer(*ctx.device, uint64_t(capacity) * 16, kStorage, gpu::MemoryUse::DeviceLocal,
                             "view-space light spheres");
  sphereCapacity_ = capacity;
  ctx.globalSet->writeBuffer(UL_BINDING_VIEW_SPHERES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, viewSpheres_.handle());
}

void LightCuller::prepare(RenderContext& ctx) {
  ensureSphereCapacity(ctx, ctx.lightCount);
  uint32_t segments = std::max<uint32_t>(1, (ctx.lightCount + UL_COARSE_SEGMENT - 1) / UL_COARSE_SEGMENT);
  if (segments != segments_) {
    segments_ = segments;
    allocate(ctx, coarseCapacity_, listCapacity_);
  }
  ctx.frame.cullSegments = glm::uvec4(segments_, UL_COARSE_SEGMENT, 0, 0);
  ctx.frame.cullGrid = glm::uvec4(tilesX_, tilesY_, slices_, tileSize_);
  ctx.frame.cullCapacity = glm::uvec4(uint32_t(coarseCapacity_), uint32_t(listCapacity_), coarseX_, coarseY_);
}

void LightCuller::record(VkCommandBuffer cmd, RenderContext& ctx) {
  VkDescriptorSet set = ctx.globalSet->set();
  const uint64_t tiles = uint64_t(tilesX_) * tilesY_;
  const uint64_t coarseTiles = uint64_t(coarseX_) * coarseY_;
  vkCmdFillBuffer(cmd, state_.handle(), 0, VK_WHOLE_SIZE, 0);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, preparePipeline_.handle());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, preparePipeline_.layout(), 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cmd, std::max(1u, (ctx.lightCount + UL_CULL_WORKGROUP - 1) / UL_CULL_WORKGROUP), 1, 1);
  ctx.mark(cmd, "spheres");
  if (mode_ == CullMode::TilesWithDepth) {
    // Coarse min starts at the largest float, coarse max at 0; the tile pass narrows them.
    vkCmdFillBuffer(cmd, tileDepth_.handle(), tiles * 16, coarseTiles * 4, 0x7F7FFFFFu);
    vkCmdFillBuffer(cmd, tileDepth_.handle(), tiles * 16 + coarseTiles * 4, coarseTiles * 4, 0u);
    dispatchBarrier(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tileDepthPipeline_.handle());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tileDepthPipeline_.layout(), 0, 1, &set, 0, nullptr);
    vkCmdDispatch(cmd, tilesX_, tilesY_, 1);
    ctx.mark(cmd, "tile-depth");
  }
  dispatchBarrier(cmd);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, coarsePipeline_.handle());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, coarsePipeline_.layout(), 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cmd, coarseX_, coarseY_, segments_);
  ctx.mark(cmd, "coarse");
  dispatchBarrier(cmd);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, listsPipeline_.handle());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, listsPipeline_.layout(), 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cmd, tilesX_, tilesY_, slices_);
  ctx.mark(cmd, "lists");
  gpu::recordCopyToHost(cmd, state_, stateReadback_, sizeof(gs::ListState));
}

bool LightCuller::finishFrame(RenderContext& ctx, FrameStats& stats) {
  stateReadback_.invalidate();
  gs::ListState s;
  std::memcpy(&s, stateReadback_.mapped(), sizeof(s));
  stats.listEntries = s.entries;
  if (!s.overflow) return false;
  // Grow to what this frame wanted (rounded up) and run it again: no light is dropped.
  uint64_t coarse = std::max<uint64_t>(coarseCapacity_, std::bit_ceil(uint64_t(s.maxCoarseLength)));
  uint64_t fine = std::max<uint64_t>(listCapacity_, std::bit_ceil(uint64_t(s.maxListLength)));
  allocate(ctx, coarse, fine);
  prepare(ctx);
  ++stats.listGrowths;
  return true;
}

CullingSnapshot LightCuller::snapshot(gpu::Device& device) const {
  CullingSnapshot out;
  out.mode = mode_;
  out.tilesX = tilesX_;
  out.tilesY = tilesY_;
  out.slices = slices_;
  out.tileSize = tileSize_;
  const uint64_t lists = uint64_t(tilesX_) * tilesY_ * slices_;
  std::vector<uint32_t> counts = readWords(device, listCounts_, lists);
  std::vector<uint32_t> entries = readWords(device, lightLists_, lists * listCapacity_);
  out.lists.resize(lists);
  for (uint64_t i = 0; i < lists; ++i) {
    const uint32_t n = uint32_t(std::min<uint64_t>(counts[i], listCapacity_));
    out.lists[i].assign(entries.begin() + i * listCapacity_, entries.begin() + i * listCapacity_ + n);
  }
  if (mode_ == CullMode::TilesWithDepth) {
    std::vector<uint32_t> depth = readWords(device, tileDepth_, uint64_t(tilesX_) * tilesY_ * 4);
    out.tileDepth.resize(uint64_t(tilesX_) * tilesY_);
    std::memcpy(out.tileDepth.data(), depth.data(), out.tileDepth.size() * sizeof(gs::TileDepth));
  }
  std::vector<uint32_t> state = readWords(device, state_, 4);
  std::memcpy(&out.state, state.data(), sizeof(out.state));
  return out;
}

std::vector<std::pair<std::string, uint64_t>> LightCuller::memoryUsage() const {
  return {{fmt::format("coarse light lists ({} per coarse tile x segment, {} segments)", coarseCapacity_, segments_),
           coarseData_.size()},
          {"view-space light spheres", viewSpheres_.size()},
          {fmt::format("light lists ({} per {})", listCapacity_, mode_ == CullMode::Clusters ? "cluster" : "tile"),
           lightLists_.size() + listCounts_.size()},
          {"tile depth bounds and list state", tileDepth_.size() + state_.size()}};
}

}  // namespace unilight::techniques
