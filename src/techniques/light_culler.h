// GPU light culling shared by tiled, clustered, deferred and visibility: view-space spheres once
// per light, tile depth bounds (when a depth buffer exists), coarse 128 px tiles culled against
// every light (one workgroup per coarse tile and segment of 4096 lights), then tiles or clusters
// culled against their coarse tile's lists. Lists are fixed-capacity and ordered by light index; a list
// that would overflow is reported, the capacity grows to fit, and the frame runs again, so no
// light is ever dropped (growth is bounded by the device's memory and buffer limits).
#pragma once

#include "techniques/technique.h"

namespace unilight::techniques {

enum class CullMode : uint32_t { TilesWithDepth = 0, Clusters = 1 };

// The last frame's culling output, read back for tests and debugging (slow: waits for the GPU).
struct CullingSnapshot {
  CullMode mode = CullMode::TilesWithDepth;
  uint32_t tilesX = 0, tilesY = 0, slices = 1, tileSize = 0;
  std::vector<std::vector<uint32_t>> lists;  // per tile/cluster: (slice * tilesY + y) * tilesX + x
  std::vector<gs::TileDepth> tileDepth;      // TilesWithDepth: per tile, the bounds culling used
  gs::ListState state{};
};

class LightCuller {
 public:
  // fromVisibilityBuffer: tile depth reads the compute rasterizer's buffer, not the depth image.
  void create(RenderContext& ctx, CullMode mode, bool fromVisibilityBuffer = false);
  // Sets the grid and capacities in ctx.frame (call before the frame uniforms are uploaded).
  void prepare(RenderContext& ctx);
  // Records the culling dispatches (tile depth first in TilesWithDepth mode) into cmd.
  void record(VkCommandBuffer cmd, RenderContext& ctx);
  // After the frame: true if a list overflowed (capacities grew; run the frame again).
  bool finishFrame(RenderContext& ctx, FrameStats& stats);
  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const;
  CullingSnapshot snapshot(gpu::Device& device) const;

 private:
  void allocate(RenderContext& ctx, uint64_t coarseCapacity, uint64_t listCapacity);
  void ensureSphereCapacity(RenderContext& ctx, uint32_t lightCount);

  CullMode mode_ = CullMode::TilesWithDepth;
  uint32_t tileSize_ = UL_TILE_SIZE, tilesX_ = 0, tilesY_ = 0, slices_ = 1;
  uint32_t coarseX_ = 0, coarseY_ = 0;
  uint64_t coarseCapacity_ = 0, listCapacity_ = 0;
  uint32_t segments_ = 1, sphereCapacity_ = 0;
  gpu::Buffer viewSpheres_, coarseData_, lightLists_, listCounts_, tileDepth_, state_, stateReadback_;
  gpu::Pipeline preparePipeline_, tileDepthPipeline_, coarsePipeline_, listsPipeline_;
};

}  // namespace unilight::techniques
