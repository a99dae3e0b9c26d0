// Mip generation and decoding: sRGB averaged in linear light, normal maps renormalized, odd
// sizes, and the size and memory limits checked before decoding.
#include <gtest/gtest.h>

#include "core/loaders/textures.h"
#include "expect_error.h"
#include "test_files.h"

namespace unilight::loaders {
namespace {

Texture fromTexels(uint32_t width, uint32_t height, std::vector<uint8_t> rgba, bool srgb) {
  Texture texture;
  texture.width = width;
  texture.height = height;
  texture.srgb = srgb;
  texture.mips.push_back(std::move(rgba));
  return texture;
}

TEST(TextureMips, SrgbAveragesInLinearLight) {
  // Black and white average to linear 0.5, which is sRGB 188, not 128.
  Texture texture = fromTexels(2, 1, {0, 0, 0, 0, 255, 255, 255, 255}, true);
  generateMips(texture, TextureKind::Color);
  ASSERT_EQ(texture.mips.size(), 2u);
  EXPECT_EQ(texture.mips[1], (std::vector<uint8_t>{188, 188, 188, 128}));
}

TEST(TextureMips, NormalMapsAreRenormalized) {
  // Two normals tilted 45 degrees left and right average to straight up, at full length.
  Texture texture = fromTexels(2, 1, {37, 128, 218, 255, 218, 128, 218, 255}, false);
  generateMips(texture, TextureKind::Normal);
  ASSERT_EQ(texture.mips.size(), 2u);
  EXPECT_EQ(texture.mips[1], (std::vector<uint8_t>{128, 128, 255, 255}));
}

TEST(TextureMips, OddSizesChainDownToOneTexel) {
  Texture texture = fromTexels(5, 3, std::vector<uint8_t>(5 * 3 * 4, 77), true);
  generateMips(texture, TextureKind::Color);
  ASSERT_EQ(texture.mips.size(), 3u);  // 5x3, 2x1, 1x1
  EXPECT_EQ(texture.mips[1].size(), 2u * 1u * 4u);
  EXPECT_EQ(texture.mips[2], (std::vector<uint8_t>{77, 77, 77, 77}));
  EXPECT_EQ(mipChainBytes(5, 3), (15u + 2u + 1u) * 4u);
}

TEST(TextureDecode, MemoryLimitIsCheckedBeforeDecoding) {
  std::vector<uint8_t> png = testing::makePng(64, 64, std::vector<uint8_t>(64 * 64 * 4, 9));
  uint64_t bytesLeft = 1000;
  EXPECT_UNILIGHT_ERROR(decodeTexture(png, TextureKind::Color, 16384, bytesLeft, "f.gltf", "image 0"),
                        ErrorKind::InvalidFile, {"f.gltf: image 0: ", "texture memory limit"});
  bytesLeft = 1 << 20;
  Texture texture = decodeTexture(png, TextureKind::Color, 16384, bytesLeft, "f.gltf", "image 0");
  EXPECT_EQ(texture.mips.size(), 7u);
  EXPECT_EQ(bytesLeft, (1u << 20) - mipChainBytes(64, 64));
}

}  // namespace
}  // namespace unilight::loaders
