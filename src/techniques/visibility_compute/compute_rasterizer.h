// A triangle rasterizer in compute, writing a visibility buffer: per pixel the nearest surface's
// (reverse-Z depth bits << 32 | triangle + 1), 0 where nothing is drawn. Setup clips and snaps
// each triangle and appends its 16x16-pixel blocks; an indirect dispatch then runs one workgroup
// per block. Coverage follows the hardware's rules (pixel centres, 8 subpixel bits, top-left),
// so the set of covered pixels matches the fixed-function rasterizer's on NVIDIA and lavapipe up
// to float rounding in the vertex transform. Block and piece buffers have a capacity; setup
// counts what it wanted, and finishFrame grows them and asks for the frame to run again.
#pragma once

#include "techniques/technique.h"

namespace unilight::techniques {

class ComputeRasterizer {
 public:
  // Throws Unsupported when the device lacks shaderInt64 or 64-bit buffer atomics.
  void create(RenderContext& ctx);
  // Records clear, setup, dispatch arguments and block raster into cmd.
  void record(VkCommandBuffer cmd, RenderContext& ctx);
  // After the frame: true if a buffer was too small (it grew: run the frame again).
  bool finishFrame(RenderContext& ctx);
  const gpu::Buffer& visibility() const { return visibility_; }
  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const;

 private:
  void allocate(RenderContext& ctx, uint64_t pieceCapacity, uint64_t blockCapacity);

  uint32_t triangles_ = 0;
  uint64_t pieceCapacity_ = 0, blockCapacity_ = 0;
  gpu::Buffer visibility_, pieces_, blocks_, state_, stateReadback_, backFaceCull_, triangleMaterials_;
  gpu::DescriptorSet set_;
  gpu::Pipeline setupPipeline_, argsPipeline_, blocksPipeline_;
};

}  // namespace unilight::techniques
