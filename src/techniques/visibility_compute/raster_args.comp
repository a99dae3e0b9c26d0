#version 460
// Compute raster: the indirect dispatch of the block pass, from the blocks setup appended.
#include "lighting.glsl"
#include "raster_common.glsl"

layout(local_size_x = 1) in;

void main() {
  uint blocks = min(rasterState.blocks, rasterState.blockCapacity);
  if (rasterState.pieces > rasterState.pieceCapacity) blocks = 0u;  // the frame runs again
  uint rows = (blocks + uint(UL_SWR_DISPATCH_WIDTH) - 1u) / uint(UL_SWR_DISPATCH_WIDTH);
  rasterState.dispatch = uvec4(min(blocks, uint(UL_SWR_DISPATCH_WIDTH)), rows, 1u, 0u);
}
