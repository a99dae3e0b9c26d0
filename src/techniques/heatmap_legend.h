// The light-count view's legend: a colour bar with its scale, drawn into the read-back image.
#pragma once

#include <cstdint>

#include "unilight/image.h"

namespace unilight::techniques {

// The count shown as the top of the scale: the light count rounded up to a power of two,
// at most 256 (counts above it show white).
uint32_t heatmapFullScale(uint32_t lightCount);

// Draws the bar (0 .. fullScale) with labels along the bottom edge of the image.
void drawHeatmapLegend(Image& image, uint32_t fullScale);

}  // namespace unilight::techniques
