// GpuLights: the light buffers on the GPU. A light's motion, colour and attenuation are uploaded
// when the light set changes, and only the lights that changed (LightSet::changesSince); the
// frame's positions are computed on the GPU from the motion at the frame's time (light_motion.h),
// so an animated frame sends only that time.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "core/gpu_light.h"
#include "core/light_motion_cpp.h"
#include "core/parallel.h"
#include "embedded_shaders.h"
#include "engine_access.h"
#include "lights/gpu_lights_internal.h"
#include "unilight/error.h"

namespace unilight {
namespace {

namespace gs = unilight::gpu_shared;

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
// Positions and params are also read as uniform buffers (the renderer's unrolled unified loop).
constexpr VkBufferUsageFlags kStorageAndUniform = kStorage | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
constexpr VkDescriptorType kBuf = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

}  // namespace

GpuLights::Impl::Impl(gpu::Device& d, size_t initialCapacity) : device(d) {
  const gpu::DescriptorBinding bindings[] = {
      {UL_BINDING_LIGHTS, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_BINDING_LIGHT_MOTION, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
  };
  animateSet = gpu::DescriptorSet(device, bindings);
  VkDescriptorSetLayout layouts[] = {animateSet.layout()};
  animatePipeline = gpu::Pipeline(device, shaders::animate_lights_comp, layouts, sizeof(gs::LightAnimationConstants));
  ensureCapacity(initialCapacity);
}

bool GpuLights::Impl::ensureCapacity(size_t lightCount) {
  if (lightCount <= capacity && positions) return false;
  const size_t newCapacity = gpu::capacityToFit(capacity, lightCount, 1024);
  gpu::growBuffer(device, positions, newCapacity * sizeof(glm::vec4), kStorageAndUniform, gpu::MemoryUse::DeviceLocal,
                  "light positions (animated on the GPU)");
  gpu::growBuffer(device, motion, newCapacity * sizeof(gs::GpuLightMotion), kStorage, gpu::MemoryUse::DeviceLocal,
                  "light motion");
  gpu::growBuffer(device, motionStaging, newCapacity * sizeof(gs::GpuLightMotion), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                  gpu::MemoryUse::Upload, "light motion staging");
  gpu::growBuffer(device, params, newCapacity * sizeof(gs::GpuLightParams), kStorageAndUniform, gpu::MemoryUse::DeviceLocal,
                  "light colours and attenuation");
  gpu::growBuffer(device, paramsStaging, newCapacity * sizeof(gs::GpuLightParams), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                  gpu::MemoryUse::Upload, "light colours and attenuation staging");
  capacity = newCapacity;
  animateSet.writeBuffer(UL_BINDING_LIGHTS, kBuf, positions.handle());
  animateSet.writeBuffer(UL_BINDING_LIGHT_MOTION, kBuf, motion.handle());
  // New buffers hold nothing: the next stage uploads every light.
  gpuRevision = stagedRevision = 0;
  pending.clear();
  hostPositionsValid_ = false;
  return true;
}

void GpuLights::Impl::stageLights(const LightSet& lights, LightRange r, float threshold) {
  auto* motionOut = static_cast<gs::GpuLightMotion*>(motionStaging.mapped());
  auto* paramsOut = static_cast<gs::GpuLightParams*>(paramsStaging.mapped());
  core::parallelFor(r.count, 32768, [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k) {
      const size_t i = r.first + k;
      const PointLight& l = lights[i];
      // The motion moves the culling sphere's centre with the light (a spot's sits ahead of it along
      // its direction, which does not move); a directional light's sphere stays out of every tile's reach.
      motionOut[i] = motion::packMotion(core::gpuLightSphere(l, l.position, threshold), l.motion,
                                        l.type != LightType::Directional);
      paramsOut[i] = core::gpuLightParams(l, threshold);
    }
  });
  addPending(r);
}

void GpuLights::Impl::addPending(LightRange r) {
  if (r.count == 0) return;
  pending.push_back(r);
  std::sort(pending.begin(), pending.end(), [](LightRange a, LightRange b) { return a.first < b.first; });
  std::vector<LightRange> merged;
  for (LightRange p : pending) {
    if (!merged.empty() && p.first <= merged.back().first + merged.back().count)
      merged.back().count = std::max(merged.back().first + merged.back().count, p.first + p.count) - merged.back().first;
    else
      merged.push_back(p);
  }
  pending = std::move(merged);
}

void GpuLights::Impl::stage(const LightSet& lights, float threshold) {
  if (lights.size() > kMaxLights)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("{} lights requested; at most {} are supported", lights.size(), kMaxLights));
  ensureCapacity(lights.size());
  std::optional<std::vector<LightRange>> changed;
  if (stagedRevision != 0 && threshold == stagedThreshold) changed = lights.changesSince(stagedRevision);
  if (changed && changed->empty() && lights.size() == count) return;  // the GPU has these lights
  if (!changed) changed = std::vector<LightRange>{{0u, uint32_t(lights.size())}};
  for (LightRange r : *changed) lights.validate(r.first, r.count);  // nothing staged if one is bad
  for (LightRange r : *changed) stageLights(lights, r, threshold);
  count = uint32_t(lights.size());
  stagedRevision = lights.revision();
  stagedThreshold = threshold;
  hostPositionsValid_ = false;
}

void GpuLights::Impl::stageRange(const LightSet& lights, size_t first, size_t n, float threshold) {
  if (lights.size() != count || first > count || n > count - first)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("GpuLights::stageRange: lights {}..{} of a set of {} (the staged set has {})", first,
                            first + n, lights.size(), count));
  if (threshold != stagedThreshold)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("GpuLights::stageRange: threshold {} differs from the staged lights' {}: stage() them",
                            threshold, stagedThreshold));
  lights.validate(first, n);
  stageLights(lights, {uint32_t(first), uint32_t(n)}, threshold);
  stagedRevision = lights.revision();
  hostPositionsValid_ = false;
}

void GpuLights::Impl::setTime(double t) {
  if (!std::isfinite(t)) throw Error(ErrorKind::InvalidArgument, fmt::format("GpuLights: time {} must be finite", t));
  if (float(t) != time) hostPositionsValid_ = false;
  time = float(t);
}

void GpuLights::Impl::recordCopies(VkCommandBuffer cmd) {
  std::vector<VkBufferCopy> motionRegions, paramRegions;
  uint64_t bytes = 0;
  for (LightRange r : pending) {
    motionRegions.push_back({r.first * sizeof(gs::GpuLightMotion), r.first * sizeof(gs::GpuLightMotion),
                             r.count * sizeof(gs::GpuLightMotion)});
    paramRegions.push_back({r.first * sizeof(gs::GpuLightParams), r.first * sizeof(gs::GpuLightParams),
                            r.count * sizeof(gs::GpuLightParams)});
    bytes += uint64_t(r.count) * (sizeof(gs::GpuLightMotion) + sizeof(gs::GpuLightParams));
  }
  if (!pending.empty()) {
    vkCmdCopyBuffer(cmd, motionStaging.handle(), motion.handle(), uint32_t(motionRegions.size()), motionRegions.data());
    vkCmdCopyBuffer(cmd, paramsStaging.handle(), params.handle(), uint32_t(paramRegions.size()), paramRegions.data());
  }
  // The frame's time reaches the animation as push constants, here or in the culler's sphere pass.
  uploadBytes = bytes + sizeof(gs::LightAnimationConstants);
}

void GpuLights::Impl::recordAnimate(VkCommandBuffer cmd) {
  const gs::LightAnimationConstants constants = animationConstants();
  VkDescriptorSet set = animateSet.set();
  gpu::dispatchCompute(cmd, animatePipeline, {{0, set}},
                       std::max(1u, (count + UL_ANIMATE_WORKGROUP - 1) / UL_ANIMATE_WORKGROUP), 1, 1, &constants,
                       sizeof(constants));
}

void GpuLights::Impl::uploadCompleted() {
  gpuRevision = stagedRevision;
  pending.clear();
}

const std::vector<glm::vec4>& GpuLights::Impl::hostPositions() {
  if (hostPositionsValid_) return hostPositions_;
  hostPositions_.resize(count);
  const auto* m = static_cast<const gs::GpuLightMotion*>(motionStaging.mapped());
  core::parallelFor(count, 32768, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) hostPositions_[i] = motion::lightPositionAt(m[i], time);
  });
  hostPositionsValid_ = true;
  return hostPositions_;
}

// ---- The public class ---------------------------------------------------------------------

GpuLights::GpuLights(Engine& engine, size_t initialCapacity)
    : impl_(std::make_unique<Impl>(detail::EngineAccess::device(engine), initialCapacity)) {}
GpuLights::GpuLights(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GpuLights::~GpuLights() = default;

bool GpuLights::stage(const LightSet& lights, double t, float threshold) {
  if (!std::isfinite(t)) throw Error(ErrorKind::InvalidArgument, "GpuLights::stage: time must be finite");
  if (!(threshold > 0.0f && threshold < 1.0f))
    throw Error(ErrorKind::InvalidArgument, fmt::format("GpuLights::stage: threshold {} is outside (0, 1)", threshold));
  const bool grew = impl_->ensureCapacity(lights.size());
  impl_->stage(lights, threshold);
  impl_->setTime(t);
  return grew;
}

void GpuLights::stageRange(const LightSet& lights, size_t first, size_t n, double t, float threshold) {
  impl_->stageRange(lights, first, n, threshold);
  impl_->setTime(t);
}

void GpuLights::setTime(double t) { impl_->setTime(t); }

void GpuLights::recordUpload(VkCommandBuffer cmd) {
  // The previous frame's shader reads of these buffers before the copies and the animation
  // overwrite them.
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT,
                     VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  impl_->recordCopies(cmd);
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  impl_->recordAnimate(cmd);
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                         VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_UNIFORM_READ_BIT);
}

void GpuLights::uploadCompleted() { impl_->uploadCompleted(); }
uint32_t GpuLights::count() const { return impl_->count; }
uint64_t GpuLights::revision() const { return impl_->gpuRevision; }
uint64_t GpuLights::uploadedBytes() const { return impl_->uploadBytes; }
VkBuffer GpuLights::positions() const { return impl_->positions.handle(); }
VkBuffer GpuLights::params() const { return impl_->params.handle(); }
VkBuffer GpuLights::motion() const { return impl_->motion.handle(); }

}  // namespace unilight
