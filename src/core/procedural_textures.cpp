#include "core/procedural_textures.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/random.h"

namespace unilight::core {
namespace {

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
float linearToSrgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
uint8_t toByte(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// Smooth value noise on a periodic lattice so the textures tile.
class TileableNoise {
 public:
  TileableNoise(uint32_t period, uint32_t seed) : period_(period), values_(period * period) {
    Random rng(seed);
    for (float& v : values_) v = rng.uniform();
  }
  float at(float x, float y) const {
    float fx = std::floor(x), fy = std::floor(y);
    float tx = x - fx, ty = y - fy;
    tx = tx * tx * (3 - 2 * tx);
    ty = ty * ty * (3 - 2 * ty);
    auto v = [&](int i, int j) {
      uint32_t u = uint32_t(((int(fx) + i) % int(period_) + int(period_)) % int(period_));
      uint32_t w = uint32_t(((int(fy) + j) % int(period_) + int(period_)) % int(period_));
      return values_[w * period_ + u];
    };
    return (v(0, 0) * (1 - tx) + v(1, 0) * tx) * (1 - ty) + (v(0, 1) * (1 - tx) + v(1, 1) * tx) * ty;
  }

 private:
  uint32_t period_;
  std::vector<float> values_;
};

struct Sample {
  float height;      // 0 (deepest) .. 1
  glm::vec3 albedo;  // linear
};

// Distance-to-edge bevel: 0 in the joint, rising to 1 over 'bevel' inside a cell.
float bevel(float distToEdge, float joint, float width) {
  return std::clamp((distToEdge - joint) / width, 0.0f, 1.0f);
}

Sample samplePattern(Pattern p, float u, float v, const TileableNoise& noise, Random& cellRng,
                     uint32_t seed) {
  auto cellTint = [&](int cx, int cy) {
    Random r(uint64_t(seed) * 7919u + uint64_t(cx + 1000) * 104729u + uint64_t(cy + 1000));
    return r.uniform(-1.0f, 1.0f);
  };
  (void)cellRng;
  float grain = noise.at(u * 16.0f, v * 16.0f);
  switch (p) {
    case Pattern::FloorTiles: {  // 4 x 4 square tiles with grout
      float x = u * 4.0f, y = v * 4.0f;
      int cx = int(std::floor(x)), cy = int(std::floor(y));
      float fx = x - float(cx), fy = y - float(cy);
      float edge = std::min({fx, 1 - fx, fy, 1 - fy});
      float h = bevel(edge, 0.025f, 0.05f);
      float tint = cellTint(cx & 3, cy & 3);
      glm::vec3 tile = glm::vec3(0.62f, 0.42f, 0.30f) * (1.0f + 0.18f * tint) * (0.85f + 0.3f * grain);
      glm::vec3 grout(0.18f, 0.17f, 0.16f);
      return {h * (0.9f + 0.1f * grain), glm::mix(grout, tile, h)};
    }
    case Pattern::Bricks: {  // running bond, 8 courses of 4 bricks
      float y = v * 8.0f;
      int row = int(std::floor(y));
      float x = u * 4.0f + ((row & 1) ? 0.5f : 0.0f);
      int col = int(std::floor(x));
      float fx = x - float(col), fy = y - float(row);
      float edge = std::min(std::min(fx, 1 - fx) * 0.5f, std::min(fy, 1 - fy));
      float h = bevel(edge, 0.04f, 0.06f);
      float tint = cellTint(col & 3, row & 7);
      glm::vec3 brick = glm::vec3(0.55f, 0.22f, 0.14f) * (1.0f + 0.22f * tint) * (0.8f + 0.4f * grain);
      glm::vec3 mortar(0.45f, 0.43f, 0.40f);
      return {h * (0.85f + 0.15f * grain), glm::mix(mortar, brick, h)};
    }
    case Pattern::Flutes: {  // 8 vertical grooves across u
      float s = std::fabs(std::sin(u * 8.0f * 3.14159265f));
      float h = std::sqrt(s);
      glm::vec3 stone = glm::vec3(0.72f, 0.70f, 0.64f) * (0.85f + 0.3f * grain);
      return {h, stone * (0.75f + 0.25f * h)};
    }
    case Pattern::Ashlar: {  // large stone blocks, 2 courses of 2
      float y = v * 2.0f;
      int row = int(std::floor(y));
      float x = u * 2.0f + ((row & 1) ? 0.5f : 0.0f);
      int col = int(std::floor(x));
      float fx = x - float(col), fy = y - float(row);
      float edge = std::min(std::min(fx, 1 - fx), std::min(fy, 1 - fy));
      float h = bevel(edge, 0.015f, 0.05f);
      float tint = cellTint(col & 1, row & 1);
      glm::vec3 stone = glm::vec3(0.70f, 0.60f, 0.45f) * (1.0f + 0.12f * tint) * (0.8f + 0.4f * grain);
      return {h * (0.8f + 0.2f * grain), glm::mix(glm::vec3(0.3f), stone, h)};
    }
  }
  return {1.0f, glm::vec3(1.0f)};
}

}  // namespace

void generateMips(Texture& t, bool isNormalMap) {
  t.mips.resize(1);
  uint32_t w = t.width, h = t.height;
  while (w > 1 || h > 1) {
    uint32_t nw = std::max(1u, w / 2), nh = std::max(1u, h / 2);
    const std::vector<uint8_t>& src = t.mips.back();
    std::vector<uint8_t> dst(size_t(nw) * nh * 4);
    for (uint32_t y = 0; y < nh; ++y) {
      for (uint32_t x = 0; x < nw; ++x) {
        float acc[4] = {0, 0, 0, 0};
        int n = 0;
        for (uint32_t dy = 0; dy < 2; ++dy) {
          for (uint32_t dx = 0; dx < 2; ++dx) {
            uint32_t sx = std::min(w - 1, x * 2 + dx), sy = std::min(h - 1, y * 2 + dy);
            const uint8_t* s = &src[(size_t(sy) * w + sx) * 4];
            for (int c = 0; c < 4; ++c) {
              float f = float(s[c]) / 255.0f;
              if (isNormalMap && c < 3) f = f * 2 - 1;
              else if (t.srgb && c < 3) f = srgbToLinear(f);
              acc[c] += f;
            }
            ++n;
          }
        }
        for (float& a : acc) a /= float(n);
        if (isNormalMap) {
          glm::vec3 nrm(acc[0], acc[1], acc[2]);
          float len = glm::length(nrm);
          nrm = len > 1e-6f ? nrm / len : glm::vec3(0, 0, 1);
          acc[0] = nrm.x * 0.5f + 0.5f;
          acc[1] = nrm.y * 0.5f + 0.5f;
          acc[2] = nrm.z * 0.5f + 0.5f;
        } else if (t.srgb) {
          for (int c = 0; c < 3; ++c) acc[c] = linearToSrgb(acc[c]);
        }
        uint8_t* d = &dst[(size_t(y) * nw + x) * 4];
        for (int c = 0; c < 4; ++c) d[c] = toByte(acc[c]);
      }
    }
    t.mips.push_back(std::move(dst));
    w = nw;
    h = nh;
  }
}

std::pair<Texture, Texture> makePatternTextures(Pattern pattern, uint32_t size, uint32_t seed) {
  TileableNoise noise(16, seed);
  Random rng(seed);
  std::vector<Sample> samples(size_t(size) * size);
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x)
      samples[size_t(y) * size + x] =
          samplePattern(pattern, (float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size),
                        noise, rng, seed);
  Texture albedo, normal;
  albedo.width = normal.width = size;
  albedo.height = normal.height = size;
  albedo.srgb = true;
  normal.srgb = false;
  albedo.mips.emplace_back(size_t(size) * size * 4);
  normal.mips.emplace_back(size_t(size) * size * 4);
  // Relief depth in texels: the slope of the height field in the normal map.
  const float depthTexels = float(size) / 48.0f;
  auto heightAt = [&](int x, int y) {
    x = (x % int(size) + int(size)) % int(size);
    y = (y % int(size) + int(size)) % int(size);
    return samples[size_t(y) * size + size_t(x)].height;
  };
  for (uint32_t y = 0; y < size; ++y) {
    for (uint32_t x = 0; x < size; ++x) {
      size_t i = (size_t(y) * size + x) * 4;
      const Sample& s = samples[size_t(y) * size + x];
      for (int c = 0; c < 3; ++c) albedo.mips[0][i + c] = toByte(linearToSrgb(s.albedo[c]));
      albedo.mips[0][i + 3] = 255;
      float dhdx = (heightAt(int(x) + 1, int(y)) - heightAt(int(x) - 1, int(y))) * 0.5f;
      // Image rows grow downwards; +Y of the normal map is the image's up.
      float dhdUp = (heightAt(int(x), int(y) - 1) - heightAt(int(x), int(y) + 1)) * 0.5f;
      glm::vec3 n = glm::normalize(glm::vec3(-dhdx * depthTexels, -dhdUp * depthTexels, 1.0f));
      normal.mips[0][i + 0] = toByte(n.x * 0.5f + 0.5f);
      normal.mips[0][i + 1] = toByte(n.y * 0.5f + 0.5f);
      normal.mips[0][i + 2] = toByte(n.z * 0.5f + 0.5f);
      normal.mips[0][i + 3] = 255;
    }
  }
  generateMips(albedo, false);
  generateMips(normal, true);
  return {std::move(albedo), std::move(normal)};
}

}  // namespace unilight::core
