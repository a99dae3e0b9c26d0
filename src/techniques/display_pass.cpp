#include "techniques/display_pass.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "embedded_shaders.h"
#include "unilight/error.h"

namespace unilight {

const char* toneMapName(ToneMap t) {
  switch (t) {
    case ToneMap::None: return "none";
    case ToneMap::Aces: return "aces";
    case ToneMap::PbrNeutral: return "pbr-neutral";
    case ToneMap::AgX: return "agx";
  }
  return "?";
}

std::optional<ToneMap> parseToneMap(std::string_view name) {
  for (ToneMap t : {ToneMap::None, ToneMap::Aces, ToneMap::PbrNeutral, ToneMap::AgX})
    if (name == toneMapName(t)) return t;
  return std::nullopt;
}

}  // namespace unilight

namespace unilight::techniques {
namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT;

uint32_t toneMapMode(ToneMap t) {
  switch (t) {
    case ToneMap::None: return UL_TONEMAP_NONE;
    case ToneMap::Aces: return UL_TONEMAP_ACES;
    case ToneMap::PbrNeutral: return UL_TONEMAP_PBR_NEUTRAL;
    case ToneMap::AgX: return UL_TONEMAP_AGX;
  }
  throw Error(ErrorKind::InvalidArgument, fmt::format("tone map id {} is not a tone map", int(t)));
}

// The sRGB transfer function in double (point_light.h's linearToSrgb, without its float rounding),
// and whether x's 8-bit code is above `code`.
double srgbExact(double x) { return x <= 0.0031308 ? x * 12.92 : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055; }
bool codeAbove(float x, int code) { return 255.0 * srgbExact(double(x)) >= double(code) + 0.5; }

}  // namespace

const std::vector<float>& srgbEncodeThresholds() {
  static const std::vector<float> thresholds = [] {
    std::vector<float> t(255);
    for (int i = 0; i < 255; ++i) {
      const double s = (double(i) + 0.5) / 255.0;  // the inverse, then to the exact float edge
      float x = float(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
      while (!codeAbove(x, i)) x = std::nextafter(x, 2.0f);
      while (codeAbove(std::nextafter(x, 0.0f), i)) x = std::nextafter(x, 0.0f);
      t[size_t(i)] = x;
    }
    return t;
  }();
  return thresholds;
}

const std::vector<uint32_t>& srgbEncodeTable() {
  static const std::vector<uint32_t> table = [] {
    const std::vector<float>& thresholds = srgbEncodeThresholds();
    std::vector<uint32_t> entries(UL_SRGB_TABLE_SIZE);
    size_t next = 0;  // the first threshold above the bucket's start
    for (uint32_t k = 0; k < UL_SRGB_TABLE_SIZE; ++k) {
      const double start = double(k) / UL_SRGB_TABLE_SIZE, end = double(k + 1) / UL_SRGB_TABLE_SIZE;
      while (next < thresholds.size() && thresholds[next] <= start) ++next;
      uint32_t inBucket = 0xFFFFFFu;
      if (next < thresholds.size() && thresholds[next] < end) {
        const double fraction = (double(thresholds[next]) * UL_SRGB_TABLE_SIZE - double(k)) * 16777216.0;
        if (fraction != std::floor(fraction) || fraction >= 16777215.0 ||
            (next + 1 < thresholds.size() && thresholds[next + 1] < end))
          throw std::logic_error(fmt::format("sRGB table bucket {} cannot hold its thresholds", k));
        inBucket = uint32_t(fraction);
      }
      entries[k] = uint32_t(next) << 24 | inBucket;
    }
    return entries;
  }();
  return table;
}

DisplayPass::DisplayPass(gpu::Device& device, const RendererOptions& options, const gpu::Image& hdr,
                         const gpu::Buffer& lightCount, int32_t toImage)
    : device_(device), options_(options), toImage_(toImage >= 0 ? toImage != 0 : !device.isCpu()) {
  if (!(options.exposureKey > 0.0f) || !std::isfinite(options.exposureKey))
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("auto-exposure key {} must be > 0 and finite", options.exposureKey));
  const uint32_t w = options.width, h = options.height;
  gpu::ImageDesc display{w, h, 1, VK_FORMAT_R8G8B8A8_UNORM,
                         VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                             VK_IMAGE_USAGE_STORAGE_BIT};
  display_ = gpu::createImageInLayout(device_, display, VK_IMAGE_LAYOUT_GENERAL, "display image");
  // CPU devices: the words the copy moves into the display image (GPUs store it directly).
  displayWords_ = gpu::Buffer(device_, toImage_ ? 16 : size_t(rowWords()) * h * 4, kStorage,
                              gpu::MemoryUse::DeviceLocal, "display words");
  // One subgroup a reduce workgroup on CPU devices (exposure_reduce.comp says why).
  const uint32_t reduceWidth = device_.isCpu()
                                   ? std::min<uint32_t>(device_.subgroupSize(), UL_EXPOSURE_TILE_X)
                                   : UL_EXPOSURE_TILE_X;
  reduceGroupsX_ = (w + reduceWidth - 1) / reduceWidth;
  reduceGroupsY_ = (h + UL_EXPOSURE_TILE_Y - 1) / UL_EXPOSURE_TILE_Y;
  partials_ = gpu::Buffer(device_, size_t(reduceGroupsX_) * reduceGroupsY_ * 8, kStorage,
                          gpu::MemoryUse::DeviceLocal, "auto-exposure partial sums");
  // Written as a storage buffer (exposure_final.comp), read as a uniform (resolve.comp).
  exposureState_ = gpu::Buffer(device_, sizeof(gs::ExposureState), kStorage | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                               gpu::MemoryUse::DeviceLocal, "auto-exposure result");
  // Read as a uniform buffer on CPU devices (llvmpipe gathers a uniform's lanes in one go, a
  // storage buffer's one by one), as a storage buffer on GPUs (resolve.comp says why).
  const std::vector<uint32_t>& table = srgbEncodeTable();
  srgbTable_ = gpu::createBufferWithData(device_, table.data(), table.size() * sizeof(uint32_t),
                                         VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | kStorage, "sRGB encoding table");
  VkCommandBuffer cmd = device_.beginOneShot();
  vkCmdFillBuffer(cmd, exposureState_.handle(), 0, VK_WHOLE_SIZE, 0);
  device_.submitOneShot(cmd);

  constexpr VkDescriptorType kBuf = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  // The HDR image as a storage image: on lavapipe an imageLoad costs about half a texelFetch (the
  // exposure reduce went from 8.5 to 5.0 CPU ms at 1280x720; docs/benchmarks.md, branch cpu3).
  constexpr VkDescriptorType kImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  const gpu::DescriptorBinding bindings[] = {
      {UL_RESOLVE_BINDING_HDR, kImage, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_RESOLVE_BINDING_COUNT, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_RESOLVE_BINDING_EXPOSURE, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_RESOLVE_BINDING_EXPOSURE_UNIFORM, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_RESOLVE_BINDING_PARTIALS, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_RESOLVE_BINDING_DISPLAY_WORDS, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_RESOLVE_BINDING_SRGB_TABLE, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_RESOLVE_BINDING_DISPLAY_IMAGE, kImage, 1, VK_SHADER_STAGE_COMPUTE_BIT},
      {UL_RESOLVE_BINDING_SRGB_TABLE_STORAGE, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
  };
  set_ = gpu::DescriptorSet(device_, bindings);
  set_.writeImage(UL_RESOLVE_BINDING_HDR, kImage, hdr.view(), VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
  set_.writeBuffer(UL_RESOLVE_BINDING_COUNT, kBuf, lightCount.handle());
  set_.writeBuffer(UL_RESOLVE_BINDING_EXPOSURE, kBuf, exposureState_.handle());
  set_.writeBuffer(UL_RESOLVE_BINDING_EXPOSURE_UNIFORM, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, exposureState_.handle());
  set_.writeBuffer(UL_RESOLVE_BINDING_PARTIALS, kBuf, partials_.handle());
  set_.writeBuffer(UL_RESOLVE_BINDING_DISPLAY_WORDS, kBuf, displayWords_.handle());
  set_.writeBuffer(UL_RESOLVE_BINDING_SRGB_TABLE, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, srgbTable_.handle());
  set_.writeImage(UL_RESOLVE_BINDING_DISPLAY_IMAGE, kImage, display_.view(), VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
  set_.writeBuffer(UL_RESOLVE_BINDING_SRGB_TABLE_STORAGE, kBuf, srgbTable_.handle());
  VkDescriptorSetLayout layouts[] = {set_.layout()};
  resolvePipeline_ = gpu::Pipeline(device_, shaders::resolve_comp, layouts, sizeof(gs::ResolveConstants),
                                   {{UL_SPEC_TONEMAP, toneMapMode(options.toneMap)},
                                    {UL_SPEC_AUTO_EXPOSURE, options.autoExposure ? 1u : 0u},
                                    {UL_SPEC_HEATMAP, options.view == ViewMode::LightCount ? 1u : 0u},
                                    {UL_SPEC_RESOLVE_TO_IMAGE, toImage_ ? 1u : 0u},
                                    {UL_SPEC_SRGB_TABLE_STORAGE, toImage_ ? 1u : 0u}});  // the GPU path, both
  if (options_.autoExposure) {
    reducePipeline_ = gpu::Pipeline(device_, shaders::exposure_reduce_comp, layouts, sizeof(gs::ResolveConstants),
                                    {{UL_SPEC_EXPOSURE_GROUP, reduceWidth}});
    finalPipeline_ = gpu::Pipeline(device_, shaders::exposure_final_comp, layouts, sizeof(gs::ResolveConstants));
  }
}

gs::ResolveConstants DisplayPass::constants(uint32_t heatmapScale) const {
  gs::ResolveConstants pc{};
  pc.sizeModeScale = glm::uvec4(options_.width, options_.height, 0u, heatmapScale);
  pc.exposure = glm::vec4(options_.exposure, options_.exposureKey, 0.0f, 0.0f);
  pc.exposureGrid = glm::uvec4(reduceGroupsX_ * reduceGroupsY_, 0u, 0u, 0u);
  return pc;
}

void DisplayPass::recordExposure(VkCommandBuffer cmd) {
  const gs::ResolveConstants pc = constants(0);
  gpu::dispatchCompute(cmd, reducePipeline_, {{0, set_.set()}}, reduceGroupsX_, reduceGroupsY_, 1, &pc, sizeof(pc));
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  gpu::dispatchCompute(cmd, finalPipeline_, {{0, set_.set()}}, 1, 1, 1, &pc, sizeof(pc));
}

void DisplayPass::recordResolve(VkCommandBuffer cmd, uint32_t heatmapScale) {
  const gs::ResolveConstants pc = constants(heatmapScale);
  gpu::dispatchCompute(cmd, resolvePipeline_, {{0, set_.set()}},
                       (rowWords() / UL_RESOLVE_PIXELS_X + UL_RESOLVE_WORKGROUP - 1) / UL_RESOLVE_WORKGROUP,
                       (options_.height + UL_RESOLVE_WORKGROUP - 1) / UL_RESOLVE_WORKGROUP, 1, &pc, sizeof(pc));
  if (toImage_) {  // the same contract: a barrier from the compute write to later work
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
    return;
  }
  // The copy reads the words and writes the image, which the resolve's set also names as a
  // storage image (its store compiled out here, but synchronization validation counts the binding).
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkBufferImageCopy region{};
  region.bufferRowLength = rowWords();
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {options_.width, options_.height, 1};
  vkCmdCopyBufferToImage(cmd, displayWords_.handle(), display_.handle(), VK_IMAGE_LAYOUT_GENERAL, 1, &region);
  // The display image's documented contract (Renderer::displayImage) is a barrier from compute:
  // this one orders the copy before any later compute work, so a caller's barrier chains to it.
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
}

gs::ExposureState DisplayPass::readExposure() {
  std::vector<uint8_t> bytes = gpu::readBuffer(device_, exposureState_, sizeof(gs::ExposureState));
  gs::ExposureState s;
  std::memcpy(&s, bytes.data(), sizeof(s));
  return s;
}

uint64_t DisplayPass::bytes() const {
  return display_.bytes() + displayWords_.size() + partials_.size() + exposureState_.size() + srgbTable_.size();
}

}  // namespace unilight::techniques
