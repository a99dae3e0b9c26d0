// Builds scenes from simple shapes: each add* call appends one or more DrawChunks with their bounds.
// Texture coordinates are in metres x uvScale; the tangent frame follows glTF: T along +u and
// B = w * cross(N, T) along -v (the image's up), which is what the procedural normal maps encode.
#pragma once

#include <glm/glm.hpp>

#include "unilight/scene.h"

namespace unilight::core {

class MeshBuilder {
 public:
  explicit MeshBuilder(Scene& scene) : scene_(scene) {}

  // A planar quad with corners origin, origin + edgeU, origin + edgeU + edgeV, origin + edgeV,
  // split into segU x segV cells (2 triangles each). The normal is cross(edgeU, edgeV), normalized.
  void addQuad(glm::vec3 origin, glm::vec3 edgeU, glm::vec3 edgeV, uint32_t segU, uint32_t segV,
               glm::vec2 uvPerMetre, uint32_t material);
  // An axis-aligned box's faces (outward normals), each face one quad.
  void addBox(glm::vec3 lo, glm::vec3 hi, glm::vec2 uvPerMetre, uint32_t material);
  // A vertical cylinder's side, sides segments around, u wrapping the circumference.
  void addCylinder(glm::vec3 baseCenter, float radius, float height, uint32_t sides,
                   uint32_t segHeight, glm::vec2 uvPerMetre, uint32_t material);
  // A wall of thickness depth along z spanning [x0, x1] x [ySpring, yTop] with a semicircular
  // opening of radius r centred at ((x0+x1)/2, ySpring): front, back and the curved intrados.
  void addArchWall(float x0, float x1, float ySpring, float yTop, float r, float zCenter,
                   float depth, uint32_t segments, glm::vec2 uvPerMetre, uint32_t material);

  // Starts/ends a draw chunk explicitly (add* calls do it for you).
  void beginChunk(uint32_t material);
  void endChunk();

 private:
  uint32_t addVertex(glm::vec3 p, glm::vec3 n, glm::vec3 t, glm::vec3 bDown, glm::vec2 uv);
  void addTriangle(uint32_t a, uint32_t b, uint32_t c);

  Scene& scene_;
  DrawChunk chunk_;
  bool open_ = false;
};

// A 1x1 texture of one RGBA value (slot 0 is white sRGB, slot 1 a flat normal).
Texture solidTexture(glm::u8vec4 rgba, bool srgb);

// Appends textures 0 (white) and 1 (flat normal) and material 0 (flat white) to an empty scene.
void addDefaultTexturesAndMaterial(Scene& scene);

// Test scenes used by unit tests and the CLI's analytic checks.
// A size x size quad on y = 0 centred at the origin, facing +y, tess x tess cells, material 0.
Scene makeFlatQuadScene(float size, uint32_t tessellation);

// Fills scene.bounds from the chunks and validates.
void finishScene(Scene& scene);

}  // namespace unilight::core
