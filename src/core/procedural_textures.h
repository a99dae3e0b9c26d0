// Procedural albedo and tangent-space normal maps for the built-in scene (tiles, bricks, flutes,
// ashlar blocks). Each pattern is a height field; its normal map is the height's gradient, with +Y
// (green) pointing to the image's up, as glTF expects. Deterministic for a size and seed.
#pragma once

#include <cstdint>
#include <utility>

#include "unilight/scene.h"

namespace unilight::core {

enum class Pattern { FloorTiles, Bricks, Flutes, Ashlar };

// Returns {base colour (sRGB), normal map (linear)}, both with full mip chains.
std::pair<Texture, Texture> makePatternTextures(Pattern pattern, uint32_t size, uint32_t seed);

// Fills texture.mips[1..] from mips[0] with a 2x2 box filter: in linear light for sRGB colour,
// renormalized for normal maps. Also used by the scene loaders.
void generateMips(Texture& texture, bool isNormalMap);

}  // namespace unilight::core
