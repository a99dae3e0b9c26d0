// DeferredLighting: the tiled compute lighting of a G-buffer (deferred_lighting.comp), as a
// component on the caller's device. The renderer's deferred technique (deferred.cpp) makes one
// from the implementation and records it in its "lighting" pass; a caller makes one from an Engine
// and records it with the contract's barriers (docs/library.md, "DeferredLighting").
#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "embedded_shaders.h"
#include "engine_access.h"
#include "shared_types.h"
#include "techniques/deferred/deferred_lighting_internal.h"
#include "unilight/error.h"

namespace unilight {
namespace {

namespace gs = unilight::gpu_shared;
constexpr VkDescriptorType kBuf = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;

void invalid(const std::string& what) {
  throw Error(ErrorKind::InvalidArgument, "DeferredLighting::record: " + what);
}

}  // namespace

DeferredLighting::Impl::Impl(gpu::Device& d, const DeferredLightingOptions& o, const techniques::TileShading& shading)
    : device(d), options(o) {
  const uint32_t maxDim = std::min(device.limits().maxImageDimension2D, 16384u);
  if (o.width == 0 || o.height == 0 || o.width > maxDim || o.height > maxDim)
    throw Error(ErrorKind::InvalidArgument, fmt::format("DeferredLighting: size {}x{} is outside 1x1 .. {}x{}",
                                                        o.width, o.height, maxDim, maxDim));
  tilesX_ = (o.width + UL_TILE_SIZE - 1) / UL_TILE_SIZE;
  tilesY_ = (o.height + UL_TILE_SIZE - 1) / UL_TILE_SIZE;
  // Its own set: only what deferred_lighting.comp reads.
  constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
  const gpu::DescriptorBinding bindings[] = {
      {UL_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kCompute},
      {UL_BINDING_LIGHTS, kBuf, 1, kCompute},
      {UL_BINDING_LIGHT_PARAMS, kBuf, 1, kCompute},
      {UL_BINDING_LIGHT_INDICES, kBuf, 1, kCompute},
      {UL_BINDING_LIGHT_GRID, kBuf, 1, kCompute},
      {UL_BINDING_LIGHT_COUNT, kBuf, 1, kCompute},
      {UL_BINDING_DEPTH, kTex, 1, kCompute},
      {UL_BINDING_GBUFFER_POSITION, kTex, 1, kCompute},
      {UL_BINDING_GBUFFER_NORMAL, kTex, 1, kCompute},
      {UL_BINDING_GBUFFER_ALBEDO, kTex, 1, kCompute},
      {UL_BINDING_GBUFFER_SURFACE, kTex, 1, kCompute},
      {UL_BINDING_GBUFFER_EMISSIVE, kTex, 1, kCompute},
      {UL_BINDING_HDR_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, kCompute},
  };
  set_ = gpu::DescriptorSet(device, bindings);
  uniforms_ = gpu::Buffer(device, sizeof(gs::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                          gpu::MemoryUse::Upload, "deferred lighting uniforms");
  set_.writeBuffer(UL_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms_.handle());
  if (!o.countLights) {
    // The count store is compiled out (UL_SPEC_COUNT_LIGHTS 0), but a bound set names every binding.
    unusedCounts_ = gpu::Buffer(device, 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::DeviceLocal,
                                "deferred lighting: unused light-count binding");
    set_.writeBuffer(UL_BINDING_LIGHT_COUNT, kBuf, unusedCounts_.handle());
  }
  sampler_ = gpu::Sampler(device, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, false);
  specialization_ = shading.specialization(device);
  specialization_.push_back({UL_SPEC_COUNT_LIGHTS, o.countLights ? 1u : 0u});
}

const gpu::Pipeline& DeferredLighting::Impl::pipelineFor(uint32_t lightKinds, bool surface) {
  gpu::Pipeline& p = pipelines_[surface ? 1 : 0][lightKinds & UL_LIGHT_KINDS_ALL];
  if (!p.handle()) {
    VkDescriptorSetLayout layouts[] = {set_.layout()};
    static_assert(UL_DEFERRED_SET == 0, "the component's pipeline has its one set at UL_DEFERRED_SET");
    std::vector<gpu::SpecializationValue> spec = specialization_;
    spec.push_back({UL_SPEC_LIGHT_KINDS, lightKinds & UL_LIGHT_KINDS_ALL});
    spec.push_back({UL_SPEC_GBUFFER_SURFACE, surface ? 1u : 0u});
    p = gpu::Pipeline(device, shaders::deferred_lighting_comp, layouts, 0, spec);
  }
  return p;
}

void DeferredLighting::Impl::check(const DeferredFrame& f) const {
  const DeferredGBuffer& g = f.gbuffer;
  if (!g.depth) invalid("gbuffer.depth is VK_NULL_HANDLE");
  if (!g.position) invalid("gbuffer.position is VK_NULL_HANDLE");
  if (!g.normal) invalid("gbuffer.normal is VK_NULL_HANDLE");
  if (!g.albedo) invalid("gbuffer.albedo is VK_NULL_HANDLE");
  if (!g.surface != !g.emissive) invalid("gbuffer.surface and gbuffer.emissive come together (one is VK_NULL_HANDLE)");
  if (f.shading.pbr && !g.surface) invalid("shading.pbr needs gbuffer.surface and gbuffer.emissive");
  if (!f.target) invalid("target is VK_NULL_HANDLE");
  if (!f.lights.positions || !f.lights.params) invalid("lights.positions or lights.params is VK_NULL_HANDLE");
  const CullOutput& l = f.lists;
  if (!l.lists || !l.counts) invalid("lists.lists or lists.counts is VK_NULL_HANDLE (pass culler.output())");
  if (l.slices != 1 || l.tileSize != UL_TILE_SIZE || l.tilesX != tilesX_ || l.tilesY != tilesY_)
    invalid(fmt::format("lists are {}x{}x{} lists of {} px; a {}x{} G-buffer needs the {}x{} tiles of {} px of "
                        "a LightCuller made with CullDepth::Image at {}x{}",
                        l.tilesX, l.tilesY, l.slices, l.tileSize, options.width, options.height, tilesX_,
                        tilesY_, UL_TILE_SIZE, options.width, options.height));
  if (f.lights.directional.size() > UL_MAX_DIRECTIONAL_LIGHTS)
    invalid(fmt::format("{} directional lights; at most {}", f.lights.directional.size(), UL_MAX_DIRECTIONAL_LIGHTS));
  if (options.countLights && !f.lightCounts) invalid("lightCounts is VK_NULL_HANDLE but countLights is on");
  if (!options.countLights && f.lightCounts) invalid("lightCounts given but countLights is off");
}

void DeferredLighting::Impl::record(VkCommandBuffer cmd, const DeferredFrame& f, bool ownBarriers,
                                    uint32_t lightKinds) {
  check(f);
  if (f.lights.directional.empty()) lightKinds &= ~UL_LIGHT_KINDS_DIRECTIONAL;
  else lightKinds |= UL_LIGHT_KINDS_DIRECTIONAL;
  const gpu::Pipeline& pipeline = pipelineFor(lightKinds, f.gbuffer.surface != VK_NULL_HANDLE);
  // Written every frame: the lists move when they grow, and a replaced buffer may come back with
  // the same handle value. (The previous frame has completed, so the set is not in use.)
  const DeferredGBuffer& g = f.gbuffer;
  set_.writeBuffer(UL_BINDING_LIGHTS, kBuf, f.lights.positions);
  set_.writeBuffer(UL_BINDING_LIGHT_PARAMS, kBuf, f.lights.params);
  set_.writeBuffer(UL_BINDING_LIGHT_INDICES, kBuf, f.lists.lists);
  set_.writeBuffer(UL_BINDING_LIGHT_GRID, kBuf, f.lists.counts);
  if (options.countLights) set_.writeBuffer(UL_BINDING_LIGHT_COUNT, kBuf, f.lightCounts);
  set_.writeImage(UL_BINDING_DEPTH, kTex, g.depth, sampler_.handle(), g.depthLayout);
  set_.writeImage(UL_BINDING_GBUFFER_POSITION, kTex, g.position, sampler_.handle(), g.layout);
  set_.writeImage(UL_BINDING_GBUFFER_NORMAL, kTex, g.normal, sampler_.handle(), g.layout);
  set_.writeImage(UL_BINDING_GBUFFER_ALBEDO, kTex, g.albedo, sampler_.handle(), g.layout);
  // Without PBR channels the pipeline does not read them (UL_SPEC_GBUFFER_SURFACE 0): albedo stands in for the binding.
  set_.writeImage(UL_BINDING_GBUFFER_SURFACE, kTex, g.surface ? g.surface : g.albedo, sampler_.handle(), g.layout);
  set_.writeImage(UL_BINDING_GBUFFER_EMISSIVE, kTex, g.emissive ? g.emissive : g.albedo, sampler_.handle(), g.layout);
  set_.writeImage(UL_BINDING_HDR_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, f.target, VK_NULL_HANDLE,
                  VK_IMAGE_LAYOUT_GENERAL);

  // The fields of FrameUniforms that the lighting reads, nothing else.
  gs::FrameUniforms u{};
  u.cameraPosition = glm::vec4(f.shading.cameraPosition, 1.0f);
  u.viewport = glm::vec4(float(options.width), float(options.height), 1.0f / float(options.width),
                         1.0f / float(options.height));
  u.shading = glm::vec4(f.shading.ambient, 0.0f, 0.0f, 0.0f);
  const uint32_t model = f.shading.pbr ? UL_SHADING_PBR : f.shading.specular ? UL_SHADING_BLINN_PHONG : UL_SHADING_LAMBERT;
  u.flags = glm::uvec4(f.shading.specular ? UL_FLAG_SPECULAR : 0u, model, 0u, 0u);
  u.cullGrid = glm::uvec4(f.lists.tilesX, f.lists.tilesY, f.lists.slices, f.lists.tileSize);
  u.cullCapacity = glm::uvec4(0u, f.lists.entryCapacity, 0u, 0u);
  u.counts = glm::uvec4(0u, uint32_t(f.lights.directional.size()), 0u, 0u);
  for (size_t k = 0; k < f.lights.directional.size(); ++k) u.directionalLights[k / 4][k % 4] = f.lights.directional[k];
  std::memcpy(uniforms_.mapped(), &u, sizeof(u));

  if (ownBarriers)  // the G-buffer's writes, the culling, the light upload and last frame's reads first
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT | VK_ACCESS_2_MEMORY_READ_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT);
  gpu::dispatchCompute(cmd, pipeline, {{UL_DEFERRED_SET, set_.set()}}, tilesX_, tilesY_, 1);  // a workgroup a tile
  if (ownBarriers)  // the target (and light counts) readable by the caller's shaders
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_READ_BIT);
}

// ---- The public class: the same implementation, with the contract's barriers ----------------

DeferredLighting::DeferredLighting(Engine& engine, const DeferredLightingOptions& options)
    : impl_(std::make_unique<Impl>(detail::EngineAccess::device(engine), options)) {}
DeferredLighting::DeferredLighting(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DeferredLighting::~DeferredLighting() = default;

void DeferredLighting::record(VkCommandBuffer cmd, const DeferredFrame& frame) { impl_->record(cmd, frame, true); }
const DeferredLightingOptions& DeferredLighting::options() const { return impl_->options; }

}  // namespace unilight
