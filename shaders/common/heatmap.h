// The light-count heat map's colour scale, shared by the resolve shader and the legend drawn on
// the CPU: black (0) -> blue -> cyan -> green -> yellow -> red -> white (full scale and beyond).
#ifndef UNILIGHT_HEATMAP_H
#define UNILIGHT_HEATMAP_H
#ifdef __cplusplus
#define UL_HFN inline
#else
#define UL_HFN
#endif
UL_HFN vec3 heatColor(float t) {
  t = clamp(t, 0.0f, 1.0f) * 6.0f;
  vec3 stops[7] = {vec3(0.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 1.0f, 1.0f),
                   vec3(0.0f, 1.0f, 0.0f), vec3(1.0f, 1.0f, 0.0f), vec3(1.0f, 0.0f, 0.0f),
                   vec3(1.0f, 1.0f, 1.0f)};
  int i = min(int(t), 5);
  return mix(stops[i], stops[i + 1], t - float(i));
}
#endif
