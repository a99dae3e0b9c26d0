#version 460
// Compute raster: the indirect dispatch of the block pass, from the blocks setup appended.
#include "lighting.glsl"
#include "raster_common.glsl"

layout(local_size_x = 1) in;

void main() {
  // Any overflow: setup skipped some pieces and left block slots unwritten, and the frame runs
  // again with larger buffers, so raster nothing now.
  uint blocks = rasterState.blocks;
  if (rasterState.pieces > rasterState.pieceCapacity || blocks > rasterState.blockCapacity ||
      rasterState.dispatch.w != 0u)
    blocks = 0u;
  uint rows = (blocks + uint(UL_SWR_DISPATCH_WIDTH) - 1u) / uint(UL_SWR_DISPATCH_WIDTH);
  rasterState.dispatch = uvec4(min(blocks, uint(UL_SWR_DISPATCH_WIDTH)), rows, 1u, 0u);
}
