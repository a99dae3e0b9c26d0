// The display transform, one component with its own GPU state: auto exposure (a reduction of the
// HDR image to its log-average luminance, then the exposure, both on the GPU), and the resolve
// (exposure, tone curve, sRGB; or the light-count heat map) into the display image. The sRGB
// encoding is a table lookup exact to the formula's 8-bit code (srgbEncodeTable), not a pow.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "gpu/device.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "shared_types.h"
#include "unilight/renderer.h"

namespace unilight::techniques {

namespace gs = gpu_shared;

// The resolve's sRGB encoding table (shaders/common/tonemap.h, srgb8FromTable): UL_SRGB_TABLE_SIZE
// buckets over [0, 1], each the code of its first value and where in it the next code starts,
// built once from the transfer function in double (srgbEncodeThresholds).
const std::vector<uint32_t>& srgbEncodeTable();
// The 255 code thresholds: [i] is the smallest float whose 8-bit sRGB code, round(255 x the
// transfer function of it in double), is i + 1.
const std::vector<float>& srgbEncodeThresholds();

class DisplayPass {
 public:
  // Checks the display options (InvalidArgument naming the bad one). hdr and lightCount are the
  // renderer's: the frame's lighting result (GENERAL layout) and the per-pixel light counts.
  // toImage: tests (testing.h's resolveToImage); -1 the device's pick.
  DisplayPass(gpu::Device& device, const RendererOptions& options, const gpu::Image& hdr,
              const gpu::Buffer& lightCount, int32_t toImage = -1);

  // The auto-exposure pass ("exposure"), recorded only when options.autoExposure is on.
  bool autoExposure() const { return options_.autoExposure; }
  void recordExposure(VkCommandBuffer cmd);
  // The resolve pass: writes the display image. heatmapScale: the light-count view's full scale.
  void recordResolve(VkCommandBuffer cmd, uint32_t heatmapScale);

  const gpu::Image& image() const { return display_; }
  // The last frame's auto-exposure result (waits for the GPU; zeros before any auto-exposed frame).
  gs::ExposureState readExposure();
  uint64_t bytes() const;

 private:
  gs::ResolveConstants constants(uint32_t heatmapScale) const;
  // Display words a row of the resolve's buffer holds: the width padded to UL_RESOLVE_PIXELS_X.
  uint32_t rowWords() const {
    return (options_.width + UL_RESOLVE_PIXELS_X - 1) / UL_RESOLVE_PIXELS_X * UL_RESOLVE_PIXELS_X;
  }

  gpu::Device& device_;
  RendererOptions options_;
  bool toImage_;  // GPUs: the resolve stores the display image itself (resolve.comp)
  uint32_t reduceGroupsX_ = 0, reduceGroupsY_ = 0;
  gpu::Image display_;
  gpu::Buffer displayWords_, partials_, exposureState_, srgbTable_;
  gpu::DescriptorSet set_;
  gpu::Pipeline resolvePipeline_, reducePipeline_, finalPipeline_;
};

}  // namespace unilight::techniques
