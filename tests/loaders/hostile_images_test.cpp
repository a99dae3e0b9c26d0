// Images that do not decode completely (issue 8, hole 3). stb_image decodes a JPEG whose scan
// data is missing or cut short without complaint (it reads zeros past the end), so 17 bytes of
// header became a grey texture, and a header claiming 16000x16000 cost 34 s and 5.3 GB. Both are
// refused, the second in milliseconds; complete JPEGs and PNGs still decode.
#include <chrono>

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include "core/loaders/textures.h"
#include "expect_error.h"
#include "test_files.h"

namespace unilight::loaders {
namespace {

// SOI, a baseline frame of width x height with one component, EOI: no tables, no scan.
std::vector<uint8_t> jpegHeaderOnly(uint16_t width, uint16_t height) {
  return {0xFF, 0xD8,                                      // SOI
          0xFF, 0xC0, 0x00, 0x0B, 0x08,                    // SOF0, length 11, 8-bit
          uint8_t(height >> 8), uint8_t(height), uint8_t(width >> 8), uint8_t(width),
          0x01, 0x01, 0x11, 0x00,                          // one component, 1x1 sampling, table 0
          0xFF, 0xD9};                                     // EOI
}

std::vector<uint8_t> encodeJpeg(uint32_t width, uint32_t height) {
  std::vector<uint8_t> rgb(size_t(width) * height * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = uint8_t((i * 37) ^ (i >> 7));
  std::vector<uint8_t> out;
  auto append = [](void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<uint8_t>*>(context);
    bytes->insert(bytes->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  EXPECT_TRUE(stbi_write_jpg_to_func(append, &out, int(width), int(height), 3, rgb.data(), 90));
  return out;
}

Texture decode(const std::vector<uint8_t>& bytes) {
  uint64_t bytesLeft = 4ull << 30;  // GltfLoadOptions' default texture memory limit
  return decodeTexture(bytes, TextureKind::Color, 16384, bytesLeft, "f.gltf", "image 0");
}

TEST(HostileImages, SeventeenByteJpegWithoutScanIsRefused) {
  std::vector<uint8_t> jpeg = jpegHeaderOnly(16, 16);
  ASSERT_EQ(jpeg.size(), 17u);
  EXPECT_UNILIGHT_ERROR(decode(jpeg), ErrorKind::InvalidFile, {"f.gltf: image 0: ", "scan"});
}

TEST(HostileImages, HugeJpegHeaderWithoutDataIsRefusedInMilliseconds) {
  auto start = std::chrono::steady_clock::now();
  EXPECT_UNILIGHT_ERROR(decode(jpegHeaderOnly(16000, 16000)), ErrorKind::InvalidFile, {"f.gltf: image 0: "});
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 0.5) << "the refusal took " << seconds << " s";
}

TEST(HostileImages, TruncatedJpegIsRefused) {
  std::vector<uint8_t> jpeg = encodeJpeg(64, 64);
  ASSERT_NO_THROW(decode(jpeg));
  for (size_t keep : {jpeg.size() - 2, jpeg.size() / 2, size_t(700)}) {
    SCOPED_TRACE(keep);
    std::vector<uint8_t> cut(jpeg.begin(), jpeg.begin() + long(keep));
    EXPECT_UNILIGHT_ERROR(decode(cut), ErrorKind::InvalidFile, {"f.gltf: image 0: "});
  }
}

// A scan present but far too short for the frame: at least one bit per 8x8 block is needed.
TEST(HostileImages, JpegWhoseScanIsTooShortForItsSizeIsRefused) {
  std::vector<uint8_t> small = encodeJpeg(16, 16);
  ASSERT_NO_THROW(decode(small));
  // Rewrite the frame's size to 4096x4096 (SOF0: FF C0, length, precision, height, width).
  for (size_t i = 0; i + 8 < small.size(); ++i)
    if (small[i] == 0xFF && small[i + 1] == 0xC0) {
      small[i + 5] = 0x10, small[i + 6] = 0x00, small[i + 7] = 0x10, small[i + 8] = 0x00;
      break;
    }
  EXPECT_UNILIGHT_ERROR(decode(small), ErrorKind::InvalidFile, {"f.gltf: image 0: ", "scan"});
}

TEST(HostileImages, TruncatedPngIsRefused) {
  std::vector<uint8_t> rgba(64 * 64 * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(i * 13);
  std::vector<uint8_t> png = testing::makePng(64, 64, rgba);
  ASSERT_NO_THROW(decode(png));
  std::vector<uint8_t> cut(png.begin(), png.begin() + long(png.size() / 2));
  EXPECT_UNILIGHT_ERROR(decode(cut), ErrorKind::InvalidFile, {"f.gltf: image 0: "});
}

}  // namespace
}  // namespace unilight::loaders
