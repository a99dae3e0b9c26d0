#version 460
// visibility-compute's depth resolve (raster_depth.frag): one triangle that covers the viewport.
void main() {
  vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
