// Scenes: static, non-skinned geometry with materials and textures, flattened to world space.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "unilight/lights.h"

namespace unilight {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec4 tangent;  // xyz: unit tangent, w: bitangent sign (B = w * cross(N, T))
  glm::vec2 uv;
};

struct Aabb {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};
  void extend(glm::vec3 p) { min = glm::min(min, p); max = glm::max(max, p); }
  void extend(const Aabb& b) { min = glm::min(min, b.min); max = glm::max(max, b.max); }
  bool valid() const { return min.x <= max.x && min.y <= max.y && min.z <= max.z; }
  glm::vec3 center() const { return (min + max) * 0.5f; }
  glm::vec3 extent() const { return max - min; }
};

// An RGBA8 texture with its full mip chain (level 0 first), generated or decoded on the CPU.
struct Texture {
  uint32_t width = 0;
  uint32_t height = 0;
  bool srgb = true;  // base colour, emissive: sRGB-encoded; normal, metallic-roughness, occlusion maps: linear
  std::vector<std::vector<uint8_t>> mips;
};

// glTF's alphaMode.
enum class AlphaMode : uint32_t { Opaque = 0, Mask = 1, Blend = 2 };

// A surface's material: glTF 2.0 metallic-roughness (used by Shading::Pbr) and the seed's
// Blinn-Phong terms (Shading::BlinnPhong). Textures index Scene::textures; texture 0 is white, so
// a material without a texture takes its factor as is.
struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  uint32_t baseColorTexture = 0;  // sRGB colour x baseColorFactor; alpha for Mask and Blend
  uint32_t normalTexture = 1;     // tangent-space normal map
  float normalScale = 1.0f;
  float shininess = 32.0f;        // Blinn-Phong exponent
  float specularStrength = 0.25f; // Blinn-Phong strength
  // Built-in scenes' surfaces are dielectric (glTF files give their own factors).
  float metallicFactor = 0.0f;
  float roughnessFactor = 0.5f;
  uint32_t metallicRoughnessTexture = 0;  // linear: roughness in g, metallic in b
  uint32_t occlusionTexture = 0;          // linear: occlusion in r (scales the ambient term)
  float occlusionStrength = 1.0f;
  uint32_t emissiveTexture = 0;           // sRGB colour x emissiveFactor
  glm::vec3 emissiveFactor{0.0f};         // linear, times KHR_materials_emissive_strength
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;               // Mask: cut out below it
  // Both faces drawn, a back face lit with the normal reversed; false: back faces are culled.
  // Built-in scenes draw both sides as the seed did; glTF files say (their default is false).
  bool doubleSided = true;
};

// A draw: a range of the index buffer with one material and its world-space bounds. Draws are
// the chunks that unified-culled gives per-object light lists.
struct DrawChunk {
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  uint32_t material = 0;
  Aabb bounds;
};

struct Camera {
  glm::vec3 position{0.0f, 2.0f, 10.0f};
  glm::vec3 target{0.0f};
  float fovYDegrees = 60.0f;
  float nearPlane = 0.05f;
  float farPlane = 0.0f;  // 0: fitted to the scene's bounds
};

struct Scene {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<DrawChunk> draws;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  Aabb bounds;
  std::optional<Camera> camera;  // the scene's own camera, if it has one
  LightSet lights;               // lights that came with the scene (glTF KHR_lights_punctual)
  // Materials are glTF metallic-roughness ones meant for physically based shading: Shading::Auto
  // resolves to Pbr (the glTF loader sets it; built-in scenes keep the seed's Lambert).
  bool physicalMaterials = false;

  // Throws Error(InvalidArgument) if indices, materials or textures reference past their arrays,
  // or a position is not finite.
  void validate() const;
};

// Options of the built-in test scene.
struct BuiltInSceneOptions {
  uint32_t textureSize = 256;  // texels per side of each procedural texture
};

// The built-in courtyard: a coarse floor of few, large triangles, brick walls, pillars and arches,
// with procedural tile, brick and groove normal maps. Deterministic.
Scene makeCourtyardScene(const BuiltInSceneOptions& options = {});

// A camera that frames the scene's bounds (used when the scene has none).
Camera frameBounds(const Aabb& bounds);

// The camera a run uses when none is given (README, "Defaults"): the scene's own if it has one;
// otherwise a three-quarter view from above that frames the bounds, unless the scene encloses the
// centre of its bounds (a room with a roof: most rays from the centre meet a surface facing it),
// in which case the camera is placed inside, short of the wall or roof on that same line.
Camera defaultCamera(const Scene& scene);

// Procedural lights near a scene's geometry: points sampled on its triangles with probability
// proportional to area, each lifted off its surface along the face normal (front side, glTF's
// counter-clockwise winding) by 3% to 10% of the bounds' diagonal, with the colours, intensity,
// attenuation, range and motion (scaled to that height) of LightSet::procedural. With no radius,
// no intensity and the default attenuation, the lights are fitted to the scene instead: each has
// glTF's falloff (inverse square, windowed to zero at its range), a range of sqrt(8 A / (pi N)) (A
// the scene's area, N the count: about 8 lights reach each surface point in any unit and at any
// count), an intensity of 0.08 range^2, and a lift of at most 30% to 60% of that range.
// Deterministic for a seed. In a scene that encloses its centre (as defaultCamera tells), points
// lifted out of the bounds (off the outside of its walls) are drawn again. Throws
// Error(InvalidArgument) as LightSet::procedural does.
LightSet placeLightsOnSurfaces(const ProceduralLightOptions& options, const Scene& scene);

}  // namespace unilight
