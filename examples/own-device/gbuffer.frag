#version 460
layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec3 albedo;
layout(location = 0) out vec4 outPosition;  // w = 1: covered
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outAlbedo;
void main() {
  outPosition = vec4(worldPosition, 1.0);
  outNormal = vec4(normalize(worldNormal), 0.0);
  outAlbedo = vec4(albedo, 1.0);
}
