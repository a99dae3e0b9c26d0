// The display transform's tone curves, shared word for word by the resolve shader and the C++
// reference the tests hold it to (src/core/tonemap_reference.h). Each takes a linear Rec.709
// colour already multiplied by the exposure and returns a linear colour in [0, 1] (before the
// sRGB transfer function). UL_TONEMAP_* (shared_types.h) picks one.
//
// Sources:
//  - ACES filmic: Krzysztof Narkowicz, "ACES Filmic Tone Mapping Curve" (2016-01-06,
//    knarkowicz.wordpress.com), a rational fit of the ACES RRT + sRGB ODT, 2015; per channel.
//  - Khronos PBR Neutral: Khronos 3D Formats Working Group, "PBR Neutral" (2024,
//    github.com/KhronosGroup/ToneMapping, PBR_Neutral/pbrNeutral.glsl): identity below 0.76,
//    a hue-preserving shoulder above it.
//  - AgX: Troy Sobotka's AgX (github.com/sobotka/AgX), in the form Blender 4 and three.js
//    (AgXToneMapping, after Filament) use: Rec.2020 working space, the inset matrix, a log2
//    encoding from -12.47393 to +4.026069 EV, Benjamin Wrensch's polynomial fit of the default
//    sigmoid (iolite-engine.com/blog_posts/minimal_agx_implementation), the outset matrix and a
//    2.2 power back to linear.
#ifndef UNILIGHT_TONEMAP_H
#define UNILIGHT_TONEMAP_H

#ifdef __cplusplus
#define UL_TFN inline
#else
#define UL_TFN
#endif

UL_TFN vec3 tonemapAces(vec3 x) {
  x = max(x, vec3(0.0f));
  const float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
  return clamp((x * (a * x + b)) / (x * (c * x + d) + e), vec3(0.0f), vec3(1.0f));
}

UL_TFN vec3 tonemapPbrNeutral(vec3 color) {
  const float startCompression = 0.8f - 0.04f;
  const float desaturation = 0.15f;
  color = max(color, vec3(0.0f));
  float x = min(color.r, min(color.g, color.b));
  float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
  color -= vec3(offset);
  float peak = max(color.r, max(color.g, color.b));
  if (peak < startCompression) return color;
  const float d = 1.0f - startCompression;
  float newPeak = 1.0f - d * d / (peak + d - startCompression);
  color *= newPeak / peak;
  float g = 1.0f - 1.0f / (desaturation * (peak - newPeak) + 1.0f);
  return mix(color, vec3(newPeak), g);
}

// AgX's sigmoid: the 6th-order polynomial fit of the default look on [0, 1].
UL_TFN vec3 agxContrast(vec3 x) {
  vec3 x2 = x * x;
  vec3 x4 = x2 * x2;
  return 15.5f * x4 * x2 - 40.14f * x4 * x + 31.96f * x4 - 6.868f * x2 * x + 0.4298f * x2 +
         0.1191f * x - vec3(0.00232f);
}

UL_TFN vec3 tonemapAgx(vec3 color) {
  // Matrices by columns (GLSL and glm alike).
  const mat3 srgbToRec2020 = mat3(vec3(0.6274f, 0.0691f, 0.0164f), vec3(0.3293f, 0.9195f, 0.0880f),
                                  vec3(0.0433f, 0.0113f, 0.8956f));
  const mat3 rec2020ToSrgb = mat3(vec3(1.6605f, -0.1246f, -0.0182f), vec3(-0.5876f, 1.1329f, -0.1006f),
                                  vec3(-0.0728f, -0.0083f, 1.1187f));
  const mat3 inset = mat3(vec3(0.856627153315983f, 0.137318972929847f, 0.11189821299995f),
                          vec3(0.0951212405381588f, 0.761241990602591f, 0.0767994186031903f),
                          vec3(0.0482516061458583f, 0.101439036467562f, 0.811302368396859f));
  const mat3 outset = mat3(vec3(1.1271005818144368f, -0.1413297634984383f, -0.14132976349843826f),
                           vec3(-0.11060664309660323f, 1.157823702216272f, -0.11060664309660294f),
                           vec3(-0.016493938717834573f, -0.016493938717834257f, 1.2519364065950405f));
  const float minEv = -12.47393f, maxEv = 4.026069f;  // log2(0.18 x 2^-10), log2(0.18 x 2^6.5)
  vec3 c = inset * (srgbToRec2020 * max(color, vec3(0.0f)));
  c = clamp((log2(max(c, vec3(1e-10f))) - vec3(minEv)) / (maxEv - minEv), vec3(0.0f), vec3(1.0f));
  c = max(outset * agxContrast(c), vec3(0.0f));
  c = pow(c, vec3(2.2f));
  return clamp(rec2020ToSrgb * c, vec3(0.0f), vec3(1.0f));
}

// The curve `mode` names (UL_TONEMAP_*); UL_TONEMAP_NONE returns the colour unchanged (the sRGB
// encoding clamps it), so the seed's images stay bit for bit.
UL_TFN vec3 applyToneMap(vec3 exposed, uint mode) {
  if (mode == UL_TONEMAP_ACES) return tonemapAces(exposed);
  if (mode == UL_TONEMAP_PBR_NEUTRAL) return tonemapPbrNeutral(exposed);
  if (mode == UL_TONEMAP_AGX) return tonemapAgx(exposed);
  return exposed;
}

// The sRGB transfer function to 8 bits without a pow: exactly round(255 * linearToSrgb(c)) of the
// formula evaluated in double, for every float c (clamped to [0, 1]), where the resolve's pow,
// evaluated per lane by llvmpipe as log2 and exp2 polynomials, cost a third of the pass. [0, 1]
// is cut into UL_SRGB_TABLE_SIZE buckets, narrower than the closest two code thresholds (the
// linear segment's 1 / (255 x 12.92) = 3.0e-4), so a bucket holds at most one threshold. A
// bucket's table entry (DisplayPass's srgbEncodeTable) is its first value's code (bits 24..31)
// and where in the bucket the next code starts (bits 0..23, a fraction of the bucket in units of
// 2^-24, exact since a threshold's float has no lower bits there; 0xFFFFFF: no threshold).
UL_TFN uint srgbTableBucket(float c) {
  return min(uint(clamp(c, 0.0f, 1.0f) * float(UL_SRGB_TABLE_SIZE)), uint(UL_SRGB_TABLE_SIZE - 1));
}
UL_TFN uint srgb8FromTable(float c, uint bucket, uint entry) {
  // Exact: the scale is a power of two and the bucket's integer start subtracts without rounding.
  float inBucket = clamp(c, 0.0f, 1.0f) * float(UL_SRGB_TABLE_SIZE) - float(bucket);
  uint code = (entry >> 24) + (uint(inBucket * 16777216.0f) >= (entry & 0xFFFFFFu) ? 1u : 0u);
  return min(code, 255u);  // c = 1 lands at the last bucket's end
}

// Rec.709 relative luminance of a linear colour (what auto exposure averages).
UL_TFN float luminance709(vec3 c) { return dot(c, vec3(0.2126f, 0.7152f, 0.0722f)); }

#endif
