#include "techniques/heatmap_legend.h"

#include <algorithm>
#include <bit>
#include <string>

#include <glm/glm.hpp>

#include "core/image_ops.h"

namespace unilight::techniques {
namespace {
using namespace glm;
#include "heatmap.h"

void putPixel(Image& img, int x, int y, glm::u8vec3 c) { core::fillRect(img, x, y, 1, 1, c); }

}  // namespace

uint32_t heatmapFullScale(uint32_t lightCount) {
  return std::bit_ceil(std::clamp(lightCount, 1u, 256u));
}

void drawHeatmapLegend(Image& img, uint32_t fullScale) {
  const int scale = std::max(1, int(img.height) / 180);
  const int barH = 6 * scale, margin = 2 * scale, textH = 5 * scale;
  const int barW = std::max(16, int(img.width) / 3);
  const int x0 = margin, y0 = int(img.height) - margin - barH - textH - margin;
  // Dark backing so the labels read on any image.
  for (int y = y0 - margin; y < int(img.height); ++y)
    for (int x = 0; x < x0 + barW + margin + 8 * scale; ++x) putPixel(img, x, y, {0, 0, 0});
  for (int x = 0; x < barW; ++x) {
    vec3 c = heatColor(float(x) / float(barW - 1));
    glm::u8vec3 c8(glm::round(glm::clamp(c, 0.0f, 1.0f) * 255.0f));
    for (int y = 0; y < barH; ++y) putPixel(img, x0 + x, y0 + y, c8);
  }
  const int textY = y0 + barH + margin - scale;
  core::drawText(img, x0, textY, "0", scale, {255, 255, 255});
  std::string full = std::to_string(fullScale) + "+ lights";
  core::drawText(img, x0 + barW - core::textWidth(full, scale), textY, full, scale, {255, 255, 255});
}

}  // namespace unilight::techniques
