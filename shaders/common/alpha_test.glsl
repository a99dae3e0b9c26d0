// alphaMode MASK in the passes that only lay down depth or triangle ids (tiled's depth pre-pass,
// visibility's raster): the fragment is dropped where the shading passes drop it
// (surface_fragment.glsl), so what they see behind a cut-out is what the depth says.
#ifndef UNILIGHT_ALPHA_TEST_GLSL
#define UNILIGHT_ALPHA_TEST_GLSL
#include "material.glsl"

void alphaTest() {
  GpuMaterial m = draw.material;
  if (m.modes.x == UL_ALPHA_MASK && maskedOut(m, sampleBaseColor(m, vUv).a)) discard;
}
#endif
