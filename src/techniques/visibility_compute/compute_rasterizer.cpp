#include "techniques/visibility_compute/compute_rasterizer.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "embedded_shaders.h"
#include "techniques/scene_pass.h"
#include "techniques/visibility/visibility_technique.h"

namespace unilight::techniques {
namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
constexpr VkDescriptorType kBuf = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

void computeBarrier(VkCommandBuffer cmd) {
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                     VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT |
                         VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
}

}  // namespace

void ComputeRasterizer::create(RenderContext& ctx) {
  gpu::Device& device = *ctx.device;
  if (!device.int64Atomics())
    throw Error(ErrorKind::Unsupported,
                "the compute rasterizer needs shaderInt64 and shaderBufferInt64Atomics, which this device lacks");
  if (ctx.options.width >= 32768 || ctx.options.height >= 32768)
    throw Error(ErrorKind::Unsupported, "the compute rasterizer packs pixel boxes in 16 bits: at most 32767 pixels a side");
  triangles_ = uint32_t(ctx.scene->indices.size() / 3);
  const uint64_t pixels = uint64_t(ctx.options.width) * ctx.options.height;
  visibility_ = gpu::Buffer(device, pixels * 8, kStorage, gpu::MemoryUse::DeviceLocal, "visibility buffer (64-bit)");
  state_ = gpu::Buffer(device, sizeof(gs::RasterState), kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                       gpu::MemoryUse::DeviceLocal, "compute raster state");
  stateReadback_ = gpu::Buffer(device, sizeof(gs::RasterState), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               gpu::MemoryUse::Readback, "compute raster state readback");
  const gpu::DescriptorBinding bindings[] = {
      {UL_SWR_BINDING_VERTICES, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_SWR_BINDING_INDICES, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_SWR_BINDING_TRIANGLES, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_SWR_BINDING_BLOCKS, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_SWR_BINDING_STATE, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_SWR_BINDING_VISIBILITY, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_SWR_BINDING_BACK_FACE_CULL, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_SWR_BINDING_TRIANGLE_MATERIALS, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_SWR_BINDING_TEXTURES, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, UL_VIS_MAX_TEXTURES, VK_SHADER_STAGE_COMPUTE_BIT},
  };
  if (ctx.textures->size() > UL_VIS_MAX_TEXTURES)
    throw Error(ErrorKind::Unsupported, fmt::format("the compute rasterizer samples at most {} textures (alphaMode MASK); "
                                                    "this scene has {}", UL_VIS_MAX_TEXTURES, ctx.textures->size()));
  // One bit a triangle: single-sided (glTF), so setup drops its back face as the raster passes do.
  std::vector<uint32_t> backFaceCull(triangles_ / 32 + 1, 0u);
  for (const auto& d : ctx.scene->draws) {
    if (ctx.scene->materials[d.material].doubleSided) continue;
    for (uint32_t t = d.firstIndex / 3; t < (d.firstIndex + d.indexCount) / 3; ++t) backFaceCull[t / 32] |= 1u << (t % 32);
  }
  backFaceCull_ = gpu::createBufferWithData(device, backFaceCull.data(), backFaceCull.size() * sizeof(uint32_t),
                                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "compute raster back-face culling");
  // Each triangle's material: the blocks pass alpha-tests alphaMode MASK ones (raster_blocks.comp);
  // setup skips triangles no draw holds, as the raster passes never draw them.
  std::vector<uint32_t> triangleMaterials(triangles_ + 1, UL_SWR_UNDRAWN_TRIANGLE);
  for (const auto& d : ctx.scene->draws)
    std::fill_n(triangleMaterials.begin() + d.firstIndex / 3, d.indexCount / 3, d.material);
  triangleMaterials_ = gpu::createBufferWithData(device, triangleMaterials.data(), triangleMaterials.size() * sizeof(uint32_t),
                                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "compute raster triangle materials");
  set_ = gpu::DescriptorSet(device, bindings);
  set_.writeBuffer(UL_SWR_BINDING_VERTICES, kBuf, ctx.vertices->handle());
  set_.writeBuffer(UL_SWR_BINDING_INDICES, kBuf, ctx.indices->handle());
  set_.writeBuffer(UL_SWR_BINDING_STATE, kBuf, state_.handle());
  set_.writeBuffer(UL_SWR_BINDING_VISIBILITY, kBuf, visibility_.handle());
  set_.writeBuffer(UL_SWR_BINDING_BACK_FACE_CULL, kBuf, backFaceCull_.handle());
  set_.writeBuffer(UL_SWR_BINDING_TRIANGLE_MATERIALS, kBuf, triangleMaterials_.handle());
  for (uint32_t i = 0; i < UL_VIS_MAX_TEXTURES; ++i) {
    const gpu::Image& t = (*ctx.textures)[i < ctx.textures->size() ? i : 0];
    set_.writeImage(UL_SWR_BINDING_TEXTURES, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, t.view(), ctx.materialSampler,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, i);
  }
  VkDescriptorSetLayout sets[] = {ctx.frameSet->layout(), set_.layout()};
  setupPipeline_ = gpu::Pipeline(device, shaders::raster_setup_comp, sets, sizeof(uint32_t));
  // One push-constant range for all three, so their layouts stay compatible across binds.
  argsPipeline_ = gpu::Pipeline(device, shaders::raster_args_comp, sets, sizeof(uint32_t));
  blocksPipeline_ = gpu::Pipeline(device, shaders::raster_blocks_comp, sets, sizeof(uint32_t),
                                  {sceneTexturesSpecialization(ctx), alphaMaskSpecialization(*ctx.scene)});
  // Most triangles stay one piece of a few blocks; the first frame that wants more grows these.
  // RendererTestingOptions::initialListCapacity (tests) sets the block capacity, as it sets the light
  // lists': pieces keep theirs, so a test sees the block list overflow on its own.
  allocate(ctx, std::max<uint64_t>(1024, uint64_t(triangles_) * 2),
           ctx.initialListCapacity ? ctx.initialListCapacity : std::max<uint64_t>(65536, pixels / 64));
}

void ComputeRasterizer::allocate(RenderContext& ctx, uint64_t pieceCapacity, uint64_t blockCapacity) {
  gpu::Device& device = *ctx.device;
  const uint64_t limit = std::min<uint64_t>(device.limits().maxStorageBufferRange, 0xFFFFFFFFull);
  if (pieceCapacity * sizeof(gs::RasterTriangle) > limit || blockCapacity * 8 > limit)
    throw Error(ErrorKind::OutOfMemory,
                fmt::format("the compute rasterizer would need {} triangle pieces and {} blocks ({} MiB); the "
                            "device allows {} MiB per buffer",
                            pieceCapacity, blockCapacity,
                            (pieceCapacity * sizeof(gs::RasterTriangle) + blockCapacity * 8) >> 20, limit >> 20));
  gpu::growBuffer(device, pieces_, pieceCapacity * sizeof(gs::RasterTriangle), kStorage, gpu::MemoryUse::DeviceLocal,
                  "compute raster triangle pieces");
  gpu::growBuffer(device, blocks_, blockCapacity * 8, kStorage, gpu::MemoryUse::DeviceLocal, "compute raster blocks");
  pieceCapacity_ = pieceCapacity;
  blockCapacity_ = blockCapacity;
  set_.writeBuffer(UL_SWR_BINDING_TRIANGLES, kBuf, pieces_.handle());
  set_.writeBuffer(UL_SWR_BINDING_BLOCKS, kBuf, blocks_.handle());
}

void ComputeRasterizer::record(VkCommandBuffer cmd, RenderContext& ctx) {
  gs::RasterState initial{};
  initial.pieceCapacity = uint32_t(pieceCapacity_);
  initial.blockCapacity = uint32_t(blockCapacity_);
  vkCmdUpdateBuffer(cmd, state_.handle(), 0, sizeof(initial), &initial);
  vkCmdFillBuffer(cmd, visibility_.handle(), 0, VK_WHOLE_SIZE, 0);  // depth 0 (far), no triangle
  computeBarrier(cmd);
  ctx.mark(cmd, "clear");
  // The three pipelines share one layout: the sets and push constants bound here serve all three.
  const uint32_t groups = std::max(1u, (triangles_ + UL_SWR_SETUP_WORKGROUP - 1) / UL_SWR_SETUP_WORKGROUP);
  gpu::dispatchCompute(cmd, setupPipeline_, {{UL_FRAME_SET, ctx.frameSet->set()}, {UL_SWR_SET, set_.set()}},
                       std::min<uint32_t>(groups, UL_SWR_DISPATCH_WIDTH),
                       (groups + UL_SWR_DISPATCH_WIDTH - 1) / UL_SWR_DISPATCH_WIDTH, 1, &triangles_, sizeof(uint32_t));
  ctx.mark(cmd, "setup");
  computeBarrier(cmd);
  gpu::dispatchCompute(cmd, argsPipeline_, {}, 1, 1, 1);
  computeBarrier(cmd);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, blocksPipeline_.handle());
  vkCmdDispatchIndirect(cmd, state_.handle(), offsetof(gs::RasterState, dispatch));
  ctx.mark(cmd, "blocks");
  gpu::recordCopyToHost(cmd, state_, stateReadback_, sizeof(gs::RasterState));
}

bool ComputeRasterizer::finishFrame(RenderContext& ctx) {
  stateReadback_.invalidate();
  gs::RasterState s;
  std::memcpy(&s, stateReadback_.mapped(), sizeof(s));
  if (s.dispatch.w != 0)
    throw Error(ErrorKind::OutOfMemory,
                "the compute rasterizer's triangle boxes cover over 2^32 16x16 blocks in one frame; use visibility or deferred");
  if (s.pieces <= pieceCapacity_ && s.blocks <= blockCapacity_) return false;
  allocate(ctx, gpu::capacityToFit(pieceCapacity_, s.pieces), gpu::capacityToFit(blockCapacity_, s.blocks));
  return true;
}

std::vector<std::pair<std::string, uint64_t>> ComputeRasterizer::memoryUsage() const {
  return {{"visibility buffer (64-bit, compute raster)", visibility_.size()},
          {fmt::format("compute raster pieces ({}) and blocks ({})", pieceCapacity_, blockCapacity_),
           pieces_.size() + blocks_.size() + state_.size()}};
}

}  // namespace unilight::techniques
