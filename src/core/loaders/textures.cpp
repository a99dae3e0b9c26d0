#include "core/loaders/textures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include <fmt/format.h>
#include <stb_image.h>

#include "core/loaders/loader_util.h"

namespace unilight::loaders {

namespace {

bool isPng(std::span<const uint8_t> b) {
  static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return b.size() >= 8 && std::memcmp(b.data(), kSignature, 8) == 0;
}

bool isJpeg(std::span<const uint8_t> b) {
  return b.size() >= 3 && b[0] == 0xff && b[1] == 0xd8 && b[2] == 0xff;
}

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

const std::array<float, 256>& srgbDecodeTable() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[size_t(i)] = srgbToLinear(float(i) / 255.0f);
    return t;
  }();
  return table;
}

// The linear values halfway between consecutive sRGB codes: encoding is a search in this table,
// which rounds exactly like round(255 * linearToSrgb(x)) without a pow per texel.
const std::array<float, 255>& srgbEncodeThresholds() {
  static const std::array<float, 255> table = [] {
    std::array<float, 255> t{};
    for (int i = 0; i < 255; ++i) t[size_t(i)] = srgbToLinear((float(i) + 0.5f) / 255.0f);
    return t;
  }();
  return table;
}

uint8_t linearToSrgb8(float linear) {
  const auto& thresholds = srgbEncodeThresholds();
  return uint8_t(std::upper_bound(thresholds.begin(), thresholds.end(), linear) - thresholds.begin());
}

std::string stbReason() {
  const char* reason = stbi_failure_reason();
  return reason ? reason : "unknown error";
}

uint8_t unorm8(float v) { return uint8_t(std::clamp(std::lround(v * 255.0f), 0l, 255l)); }

}  // namespace

uint64_t mipChainBytes(uint32_t width, uint32_t height) {
  uint64_t total = 0;
  uint64_t w = std::max(width, 1u), h = std::max(height, 1u);
  while (true) {
    total += w * h * 4;
    if (w == 1 && h == 1) break;
    w = std::max<uint64_t>(w / 2, 1);
    h = std::max<uint64_t>(h / 2, 1);
  }
  return total;
}

void generateMips(Texture& texture, TextureKind kind) {
  texture.mips.resize(1);
  uint32_t w = texture.width, h = texture.height;
  const auto& decode = srgbDecodeTable();
  while (w > 1 || h > 1) {
    const std::vector<uint8_t>& src = texture.mips.back();
    uint32_t nw = std::max(w / 2, 1u), nh = std::max(h / 2, 1u);
    std::vector<uint8_t> dst(size_t(nw) * nh * 4);
    for (uint32_t y = 0; y < nh; ++y) {
      // The 2x2 footprint; on an odd side the last row/column of the source is left out, on a
      // side of 1 the footprint repeats the single texel.
      uint32_t y0 = std::min(2 * y, h - 1), y1 = std::min(2 * y + 1, h - 1);
      for (uint32_t x = 0; x < nw; ++x) {
        uint32_t x0 = std::min(2 * x, w - 1), x1 = std::min(2 * x + 1, w - 1);
        const uint8_t* texels[4] = {&src[(size_t(y0) * w + x0) * 4], &src[(size_t(y0) * w + x1) * 4],
                                    &src[(size_t(y1) * w + x0) * 4], &src[(size_t(y1) * w + x1) * 4]};
        uint8_t* out = &dst[(size_t(y) * nw + x) * 4];
        float sum[4] = {0, 0, 0, 0};
        for (const uint8_t* t : texels) {
          for (int c = 0; c < 3; ++c)
            sum[c] += kind == TextureKind::Color ? decode[t[c]] : t[c] / 255.0f * 2.0f - 1.0f;
          sum[3] += t[3] / 255.0f;
        }
        if (kind == TextureKind::Color) {
          for (int c = 0; c < 3; ++c) out[c] = linearToSrgb8(sum[c] * 0.25f);
        } else {
          float length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
          // Opposite normals cancel: fall back to the unperturbed normal.
          float n[3] = {0.0f, 0.0f, 1.0f};
          if (length > 1e-6f)
            for (int c = 0; c < 3; ++c) n[c] = sum[c] / length;
          for (int c = 0; c < 3; ++c) out[c] = unorm8(n[c] * 0.5f + 0.5f);
        }
        out[3] = unorm8(sum[3] * 0.25f);
      }
    }
    texture.mips.push_back(std::move(dst));
    w = nw;
    h = nh;
  }
}

Texture decodeTexture(std::span<const uint8_t> encoded, TextureKind kind, uint32_t maxSize,
                      uint64_t& bytesLeft, const std::string& fileName, const std::string& what) {
  auto fail = [&](const std::string& problem) { failFile(fileName, what + ": " + problem); };
  if (encoded.empty()) fail("the image is missing or could not be read");
  // glTF core allows PNG and JPEG only; stb_image's other decoders (GIF, PSD, HDR, PIC, ...) never
  // see untrusted bytes.
  if (!isPng(encoded) && !isJpeg(encoded)) fail("not a PNG or JPEG image");
  if (encoded.size() > size_t(std::numeric_limits<int>::max())) fail("the image is larger than 2 GiB");
  const auto* bytes = reinterpret_cast<const stbi_uc*>(encoded.data());
  const int length = int(encoded.size());
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, length, &width, &height, &channels))
    fail(fmt::format("cannot decode the image header: {}", stbReason()));
  if (width <= 0 || height <= 0) fail(fmt::format("invalid image size {}x{}", width, height));
  if (uint32_t(width) > maxSize || uint32_t(height) > maxSize)
    fail(fmt::format("the image is {}x{}, larger than the maximum texture size {}", width, height,
                     maxSize));
  uint64_t needed = mipChainBytes(uint32_t(width), uint32_t(height));
  if (needed > bytesLeft)
    fail(fmt::format("decoding the {}x{} image with mips needs {} bytes, more than the {} left of "
                     "the texture memory limit", width, height, needed, bytesLeft));
  int decodedWidth = 0, decodedHeight = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(bytes, length, &decodedWidth, &decodedHeight, &channels, 4), stbi_image_free);
  if (!pixels) fail(fmt::format("cannot decode the image: {}", stbReason()));
  if (decodedWidth != width || decodedHeight != height)
    fail(fmt::format("the image decoded to {}x{}, its header says {}x{}", decodedWidth, decodedHeight,
                     width, height));
  bytesLeft -= needed;
  Texture texture;
  texture.width = uint32_t(width);
  texture.height = uint32_t(height);
  texture.srgb = kind == TextureKind::Color;
  texture.mips.emplace_back(pixels.get(), pixels.get() + size_t(width) * size_t(height) * 4);
  generateMips(texture, kind);
  return texture;
}

Texture solidTexture(uint8_t r, uint8_t g, uint8_t b, uint8_t a, bool srgb) {
  Texture texture;
  texture.width = 1;
  texture.height = 1;
  texture.srgb = srgb;
  texture.mips.push_back({r, g, b, a});
  return texture;
}

}  // namespace unilight::loaders
