// The C++ twin of the resolve's display transform: the tone curves of shaders/common/tonemap.h
// compiled as C++ with glm, and the 8-bit value the resolve writes for an HDR colour.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

#include "shared_types.h"
#include "unilight/renderer.h"

namespace unilight::reference {
using namespace glm;
#include "tonemap.h"
#ifndef UNILIGHT_OUTPUT_TRANSFORM_FOR_TONEMAP
#define UNILIGHT_OUTPUT_TRANSFORM_FOR_TONEMAP
inline float srgbEncode(float c) {
  c = clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
#endif

inline uint32_t toneMapMode(ToneMap t) {
  switch (t) {
    case ToneMap::Aces: return UL_TONEMAP_ACES;
    case ToneMap::PbrNeutral: return UL_TONEMAP_PBR_NEUTRAL;
    case ToneMap::AgX: return UL_TONEMAP_AGX;
    default: return UL_TONEMAP_NONE;
  }
}

// The display value (0..255 per channel) of an HDR colour under `exposure` and `toneMap`.
inline glm::u8vec3 displayValue(vec3 hdr, float exposure, ToneMap toneMap) {
  vec3 mapped = applyToneMap(hdr * exposure, toneMapMode(toneMap));
  vec3 e(srgbEncode(mapped.x), srgbEncode(mapped.y), srgbEncode(mapped.z));
  return glm::u8vec3(glm::round(e * 255.0f));
}

// Auto exposure on the CPU, in double: the log-average luminance of the pixels above
// UL_EXPOSURE_MIN_LUMINANCE, as exposure_reduce.comp and exposure_final.comp compute it.
struct LogAverage {
  double logAverage = 0.0;
  double pixels = 0.0;
};
template <typename Pixels>
LogAverage logAverageLuminance(const Pixels& hdr) {
  LogAverage a;
  double sum = 0.0;
  for (const auto& p : hdr) {
    double L = 0.2126 * double(p.r) + 0.7152 * double(p.g) + 0.0722 * double(p.b);
    if (L > double(UL_EXPOSURE_MIN_LUMINANCE)) {
      sum += std::log(L);
      a.pixels += 1.0;
    }
  }
  a.logAverage = a.pixels > 0.0 ? sum / a.pixels : 0.0;
  return a;
}

}  // namespace unilight::reference
