#include <algorithm>
#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "core/gpu_light.h"
#include "core/parallel.h"
#include "engine_access.h"
#include "lights/gpu_lights_internal.h"
#include "unilight/error.h"

namespace unilight {
namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_SRC_BIT;

}  // namespace

GpuLights::Impl::Impl(gpu::Device& d, size_t initialCapacity) : device(d) { ensureCapacity(initialCapacity); }

bool GpuLights::Impl::ensureCapacity(size_t lightCount) {
  if (lightCount <= capacity && positions) return false;
  const size_t newCapacity = gpu::capacityToFit(capacity, lightCount, 1024);
  gpu::growBuffer(device, positions, newCapacity * sizeof(glm::vec4), kStorage, gpu::MemoryUse::DeviceLocal,
                  "light positions");
  gpu::growBuffer(device, positionsStaging, newCapacity * sizeof(glm::vec4), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                  gpu::MemoryUse::Upload, "light positions staging");
  gpu::growBuffer(device, params, newCapacity * sizeof(gpu_shared::GpuLightParams), kStorage,
                  gpu::MemoryUse::DeviceLocal, "light colours and attenuation");
  gpu::growBuffer(device, paramsStaging, newCapacity * sizeof(gpu_shared::GpuLightParams),
                  VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUse::Upload, "light colours and attenuation staging");
  capacity = newCapacity;
  paramsRevision = 0;  // new buffers: the next frame uploads everything
  return true;
}

void GpuLights::Impl::stage(const LightSet& lights, double t, float threshold) {
  auto* staged = static_cast<glm::vec4*>(positionsStaging.mapped());
  core::parallelFor(lights.size(), 32768, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
      staged[i] = core::gpuLightSphere(lights[i], lights.positionAt(i, t), threshold);
  });
  count = uint32_t(lights.size());
  positionRanges = {{0u, count}};
  paramRanges.clear();
  // Colour, attenuation and the cones do not move: staged again only for a different light set.
  if (lights.revision() != paramsRevision) {
    hostParams.resize(lights.size());
    core::parallelFor(lights.size(), 32768, [&](size_t begin, size_t end) {
      for (size_t i = begin; i < end; ++i)
        hostParams[i] = core::gpuLightParams(lights[i], threshold);
    });
    std::memcpy(paramsStaging.mapped(), hostParams.data(), hostParams.size() * sizeof(gpu_shared::GpuLightParams));
    stagedRevision = lights.revision();  // recorded as uploaded only once the frame completes
    paramRanges = {{0u, count}};
  }
}

void GpuLights::Impl::stageRange(const LightSet& lights, size_t first, size_t n, double t, float threshold) {
  if (lights.size() != count || first > count || n > count - first)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("GpuLights::stageRange: lights {}..{} of a set of {} (the staged set has {})", first,
                            first + n, lights.size(), count));
  auto* staged = static_cast<glm::vec4*>(positionsStaging.mapped());
  hostParams.resize(count);
  for (size_t i = first; i < first + n; ++i) {
    staged[i] = core::gpuLightSphere(lights[i], lights.positionAt(i, t), threshold);
    hostParams[i] = core::gpuLightParams(lights[i], threshold);
  }
  std::memcpy(static_cast<gpu_shared::GpuLightParams*>(paramsStaging.mapped()) + first, hostParams.data() + first,
              n * sizeof(gpu_shared::GpuLightParams));
  positionRanges.push_back({uint32_t(first), uint32_t(n)});
  paramRanges.push_back({uint32_t(first), uint32_t(n)});
  stagedRevision = lights.revision();
}

void GpuLights::Impl::recordCopies(VkCommandBuffer cmd) {
  auto copy = [&](const gpu::Buffer& from, const gpu::Buffer& to, VkDeviceSize stride,
                  const std::vector<std::pair<uint32_t, uint32_t>>& ranges) {
    for (const auto& [first, n] : ranges) {
      if (n == 0) continue;
      VkBufferCopy region{first * stride, first * stride, n * stride};
      vkCmdCopyBuffer(cmd, from.handle(), to.handle(), 1, &region);
    }
  };
  copy(positionsStaging, positions, sizeof(glm::vec4), positionRanges);
  copy(paramsStaging, params, sizeof(gpu_shared::GpuLightParams), paramRanges);
}

void GpuLights::Impl::uploadCompleted() {
  if (!paramRanges.empty()) paramsRevision = stagedRevision;
  positionRanges.clear();
  paramRanges.clear();
}

// ---- The public class ---------------------------------------------------------------------

GpuLights::GpuLights(Engine& engine, size_t initialCapacity)
    : impl_(std::make_unique<Impl>(detail::EngineAccess::device(engine), initialCapacity)) {}
GpuLights::GpuLights(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GpuLights::~GpuLights() = default;

bool GpuLights::stage(const LightSet& lights, double t, float threshold) {
  lights.validate();
  if (!std::isfinite(t)) throw Error(ErrorKind::InvalidArgument, "GpuLights::stage: time must be finite");
  const bool grew = impl_->ensureCapacity(lights.size());
  impl_->stage(lights, t, threshold);
  return grew;
}

void GpuLights::stageRange(const LightSet& lights, size_t first, size_t n, double t, float threshold) {
  lights.validate();
  impl_->stageRange(lights, first, n, t, threshold);
}

void GpuLights::recordUpload(VkCommandBuffer cmd) {
  // The previous frame's shader reads of these buffers before the copies overwrite them.
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  impl_->recordCopies(cmd);
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                         VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

void GpuLights::uploadCompleted() { impl_->uploadCompleted(); }
uint32_t GpuLights::count() const { return impl_->count; }
uint64_t GpuLights::revision() const { return impl_->paramsRevision; }
VkBuffer GpuLights::positions() const { return impl_->positions.handle(); }
VkBuffer GpuLights::params() const { return impl_->params.handle(); }

}  // namespace unilight
