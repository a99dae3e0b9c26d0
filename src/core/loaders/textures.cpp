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

bool isStartOfFrame(uint8_t marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

// Why a JPEG would not decode completely, or an empty string. stb_image reads zeros past the end
// of the data without an error, so a frame header with no scan (17 bytes) or a scan far too short
// for the frame decodes to grey, and a 16000x16000 header costs half a minute. Walked here: SOI,
// segments that fit in the data, a frame (SOF) before the first scan (SOS), entropy-coded data
// after each scan header, and EOI. Every 8x8 block of the frame's full-resolution component
// codes its DC coefficient in at least one bit (baseline and progressive alike), which bounds the
// scan bytes from below.
std::string jpegIncompleteReason(std::span<const uint8_t> b, uint32_t width, uint32_t height) {
  size_t i = 2;  // after SOI (checked by isJpeg)
  bool frame = false;
  uint64_t scans = 0, entropyBytes = 0;
  while (i < b.size()) {
    if (b[i] != 0xFF) return fmt::format("expected a JPEG marker at byte {}", i);
    while (i + 1 < b.size() && b[i + 1] == 0xFF) ++i;  // fill bytes
    if (i + 1 >= b.size()) break;
    const uint8_t marker = b[i + 1];
    const size_t at = i;
    i += 2;
    if (marker == 0xD9) {  // EOI
      if (!frame) return "the JPEG has no frame header (SOF)";
      if (scans == 0) return "the JPEG has no scan (SOS): no image data";
      const uint64_t blocks = (uint64_t(width) + 7) / 8 * ((uint64_t(height) + 7) / 8);
      if (entropyBytes < blocks / 8)
        return fmt::format("the JPEG's scan data is {} bytes; a {}x{} image needs at least {}", entropyBytes, width,
                           height, blocks / 8);
      return {};
    }
    if ((marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) continue;  // RSTn, TEM: no length
    if (i + 2 > b.size()) break;
    const size_t length = size_t(b[i]) << 8 | b[i + 1];
    if (length < 2 || i + length > b.size())
      return fmt::format("JPEG segment 0xFF{:02X} at byte {} runs past the end of the data", marker, at);
    i += length;
    if (isStartOfFrame(marker)) frame = true;
    if (marker != 0xDA) continue;
    if (!frame) return fmt::format("JPEG scan at byte {} comes before any frame header", at);
    ++scans;
    // Entropy-coded data runs to the next marker other than a stuffed 0xFF00 or a restart.
    while (i < b.size()) {
      if (b[i] != 0xFF) {
        ++entropyBytes;
        ++i;
      } else if (i + 1 < b.size() && (b[i + 1] == 0x00 || (b[i + 1] >= 0xD0 && b[i + 1] <= 0xD7))) {
        entropyBytes += b[i + 1] == 0x00;
        i += 2;
      } else {
        break;
      }
    }
  }
  return scans == 0 ? "the JPEG has no scan (SOS): no image data" : "the JPEG data ends without an EOI marker (truncated)";
}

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
            sum[c] += kind == TextureKind::Color    ? decode[t[c]]
                      : kind == TextureKind::Linear ? t[c] / 255.0f
                                                    : t[c] / 255.0f * 2.0f - 1.0f;
          sum[3] += t[3] / 255.0f;
        }
        if (kind == TextureKind::Color) {
          for (int c = 0; c < 3; ++c) out[c] = linearToSrgb8(sum[c] * 0.25f);
        } else if (kind == TextureKind::Linear) {
          for (int c = 0; c < 3; ++c) out[c] = unorm8(sum[c] * 0.25f);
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
  if (isJpeg(encoded)) {
    std::string incomplete = jpegIncompleteReason(encoded, uint32_t(width), uint32_t(height));
    if (!incomplete.empty()) fail(incomplete);
  }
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
