#version 460
// The caller's own G-buffer pass: world position, normal and albedo per vertex.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inAlbedo;
layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec3 albedo;
layout(push_constant) uniform Camera { mat4 clipFromWorld; } camera;
void main() {
  worldPosition = inPosition;
  worldNormal = inNormal;
  albedo = inAlbedo;
  gl_Position = camera.clipFromWorld * vec4(inPosition, 1.0);
}
