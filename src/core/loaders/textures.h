// Decoding glTF images (PNG, JPEG) into unilight::Texture: RGBA8 with a full mip chain made on
// the CPU by a 2x2 box filter — averaged in linear light for sRGB colour, renormalized for
// normal maps.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "unilight/scene.h"

namespace unilight::loaders {

enum class TextureKind {
  Color,   // sRGB-encoded colour: mips averaged in linear light
  Normal,  // tangent-space normals, linear: mips averaged as vectors and renormalized
  Linear,  // linear data (metallic-roughness, occlusion): mips averaged channel by channel
};

// Bytes of level 0 and every mip of a width x height RGBA8 texture.
uint64_t mipChainBytes(uint32_t width, uint32_t height);

// Decodes a PNG or JPEG (other formats are refused before stb_image sees them). Checks the size
// from the header against maxSize, and the decoded bytes with all mips against bytesLeft (which
// it decreases), before decoding. Throws Error(InvalidFile) "<fileName>: <what>: <problem>".
Texture decodeTexture(std::span<const uint8_t> encoded, TextureKind kind, uint32_t maxSize,
                      uint64_t& bytesLeft, const std::string& fileName, const std::string& what);

// Fills texture.mips[1..] from mips[0].
void generateMips(Texture& texture, TextureKind kind);

// A 1x1 texture of one colour (the defaults: white sRGB, flat normal).
Texture solidTexture(uint8_t r, uint8_t g, uint8_t b, uint8_t a, bool srgb);

}  // namespace unilight::loaders
