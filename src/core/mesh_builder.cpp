#include "core/mesh_builder.h"

#include <cmath>

namespace unilight::core {

void MeshBuilder::beginChunk(uint32_t material) {
  endChunk();
  chunk_ = DrawChunk{};
  chunk_.firstIndex = uint32_t(scene_.indices.size());
  chunk_.material = material;
  open_ = true;
}

void MeshBuilder::endChunk() {
  if (!open_) return;
  chunk_.indexCount = uint32_t(scene_.indices.size()) - chunk_.firstIndex;
  if (chunk_.indexCount > 0) scene_.draws.push_back(chunk_);
  open_ = false;
}

uint32_t MeshBuilder::addVertex(glm::vec3 p, glm::vec3 n, glm::vec3 t, glm::vec3 bDown,
                                glm::vec2 uv) {
  n = glm::normalize(n);
  t = glm::normalize(t - n * glm::dot(n, t));
  // B = w * cross(N, T) must point towards the image's up, i.e. against the direction of +v.
  float w = glm::dot(glm::cross(n, t), -bDown) >= 0.0f ? 1.0f : -1.0f;
  scene_.vertices.push_back(Vertex{p, n, glm::vec4(t, w), uv});
  chunk_.bounds.extend(p);
  return uint32_t(scene_.vertices.size() - 1);
}

void MeshBuilder::addTriangle(uint32_t a, uint32_t b, uint32_t c) {
  scene_.indices.insert(scene_.indices.end(), {a, b, c});
}

void MeshBuilder::addQuad(glm::vec3 origin, glm::vec3 edgeU, glm::vec3 edgeV, uint32_t segU,
                          uint32_t segV, glm::vec2 uvPerMetre, uint32_t material) {
  beginChunk(material);
  glm::vec3 n = glm::normalize(glm::cross(edgeU, edgeV));
  float lenU = glm::length(edgeU), lenV = glm::length(edgeV);
  uint32_t base = uint32_t(scene_.vertices.size());
  for (uint32_t j = 0; j <= segV; ++j) {
    for (uint32_t i = 0; i <= segU; ++i) {
      float fu = float(i) / float(segU), fv = float(j) / float(segV);
      glm::vec3 p = origin + edgeU * fu + edgeV * fv;
      // v grows against edgeV so that the texture's up runs along edgeV (walls: up is up).
      glm::vec2 uv(fu * lenU * uvPerMetre.x, (1.0f - fv) * lenV * uvPerMetre.y);
      addVertex(p, n, edgeU, -edgeV, uv);
    }
  }
  for (uint32_t j = 0; j < segV; ++j) {
    for (uint32_t i = 0; i < segU; ++i) {
      uint32_t a = base + j * (segU + 1) + i, b = a + 1, c = a + segU + 1, d = c + 1;
      addTriangle(a, b, d);
      addTriangle(a, d, c);
    }
  }
  endChunk();
}

void MeshBuilder::addBox(glm::vec3 lo, glm::vec3 hi, glm::vec2 uvPerMetre, uint32_t material) {
  glm::vec3 e = hi - lo;
  glm::vec3 X(e.x, 0, 0), Y(0, e.y, 0), Z(0, 0, e.z);
  addQuad(glm::vec3(lo.x, lo.y, hi.z), X, Y, 1, 1, uvPerMetre, material);   // +z
  addQuad(glm::vec3(hi.x, lo.y, lo.z), -X, Y, 1, 1, uvPerMetre, material);  // -z
  addQuad(glm::vec3(hi.x, lo.y, hi.z), -Z, Y, 1, 1, uvPerMetre, material);  // +x
  addQuad(glm::vec3(lo.x, lo.y, lo.z), Z, Y, 1, 1, uvPerMetre, material);   // -x
  addQuad(glm::vec3(lo.x, hi.y, hi.z), X, -Z, 1, 1, uvPerMetre, material);  // +y
}

void MeshBuilder::addCylinder(glm::vec3 c, float radius, float height, uint32_t sides,
                              uint32_t segHeight, glm::vec2 uvPerMetre, uint32_t material) {
  beginChunk(material);
  uint32_t base = uint32_t(scene_.vertices.size());
  float circumference = 2.0f * 3.14159265f * radius;
  for (uint32_t j = 0; j <= segHeight; ++j) {
    float y = height * float(j) / float(segHeight);
    for (uint32_t i = 0; i <= sides; ++i) {
      float a = 2.0f * 3.14159265f * float(i) / float(sides);
      glm::vec3 n(std::cos(a), 0.0f, -std::sin(a));
      glm::vec3 t(-std::sin(a), 0.0f, -std::cos(a));  // direction of increasing angle
      glm::vec2 uv(float(i) / float(sides) * circumference * uvPerMetre.x,
                   (height - y) * uvPerMetre.y);
      addVertex(c + n * radius + glm::vec3(0, y, 0), n, t, glm::vec3(0, -1, 0), uv);
    }
  }
  for (uint32_t j = 0; j < segHeight; ++j) {
    for (uint32_t i = 0; i < sides; ++i) {
      uint32_t a = base + j * (sides + 1) + i, b = a + 1, cc = a + sides + 1, d = cc + 1;
      addTriangle(a, b, d);
      addTriangle(a, d, cc);
    }
  }
  endChunk();
}

void MeshBuilder::addArchWall(float x0, float x1, float ySpring, float yTop, float r,
                              float zCenter, float depth, uint32_t segments, glm::vec2 uvPerMetre,
                              uint32_t material) {
  float cx = 0.5f * (x0 + x1);
  float halfW = 0.5f * (x1 - x0), h = yTop - ySpring;
  // The ray at angle a from the arch centre meets the wall's outline at this point.
  auto outline = [&](float a) {
    glm::vec2 dir(std::cos(a), std::sin(a));
    float tx = std::fabs(dir.x) > 1e-6f ? halfW / std::fabs(dir.x) : 1e30f;
    float ty = dir.y > 1e-6f ? h / dir.y : 1e30f;
    return dir * std::min(tx, ty);
  };
  for (int side = 0; side < 2; ++side) {
    beginChunk(material);
    float z = zCenter + (side == 0 ? 0.5f * depth : -0.5f * depth);
    glm::vec3 n(0, 0, side == 0 ? 1.0f : -1.0f);
    glm::vec3 t(side == 0 ? 1.0f : -1.0f, 0, 0);
    uint32_t base = uint32_t(scene_.vertices.size());
    for (uint32_t i = 0; i <= segments; ++i) {
      float a = 3.14159265f * float(i) / float(segments);
      glm::vec2 inner = glm::vec2(std::cos(a), std::sin(a)) * r;
      glm::vec2 outer = outline(a);
      for (glm::vec2 q : {inner, outer}) {
        glm::vec3 p(cx + q.x, ySpring + q.y, z);
        float u = (side == 0 ? p.x - x0 : x1 - p.x) * uvPerMetre.x;
        glm::vec2 uv(u, (yTop - p.y) * uvPerMetre.y);
        addVertex(p, n, t, glm::vec3(0, -1, 0), uv);
      }
    }
    for (uint32_t i = 0; i < segments; ++i) {
      uint32_t a = base + 2 * i, b = a + 1, c = a + 2, d = a + 3;
      if (side == 0) { addTriangle(a, b, d); addTriangle(a, d, c); }
      else { addTriangle(a, d, b); addTriangle(a, c, d); }
    }
    endChunk();
  }
  // Intrados: the curved underside of the arch, normals pointing at the arch centre.
  beginChunk(material);
  uint32_t base = uint32_t(scene_.vertices.size());
  float arcLength = 3.14159265f * r;
  for (uint32_t i = 0; i <= segments; ++i) {
    float a = 3.14159265f * float(i) / float(segments);
    glm::vec3 radial(std::cos(a), std::sin(a), 0.0f);
    glm::vec3 tangent(-std::sin(a), std::cos(a), 0.0f);
    for (int s = 0; s < 2; ++s) {
      float z = zCenter + (s == 0 ? 0.5f * depth : -0.5f * depth);
      glm::vec3 p(cx + radial.x * r, ySpring + radial.y * r, z);
      glm::vec2 uv(float(i) / float(segments) * arcLength * uvPerMetre.x,
                   float(s) * depth * uvPerMetre.y);
      addVertex(p, -radial, tangent, glm::vec3(0, 0, -1), uv);
    }
  }
  for (uint32_t i = 0; i < segments; ++i) {
    uint32_t a = base + 2 * i, b = a + 1, c = a + 2, d = a + 3;
    addTriangle(a, c, d);
    addTriangle(a, d, b);
  }
  endChunk();
}

Texture solidTexture(glm::u8vec4 rgba, bool srgb) {
  Texture t;
  t.width = t.height = 1;
  t.srgb = srgb;
  t.mips.push_back({rgba.r, rgba.g, rgba.b, rgba.a});
  return t;
}

void addDefaultTexturesAndMaterial(Scene& scene) {
  scene.textures.push_back(solidTexture({255, 255, 255, 255}, true));
  scene.textures.push_back(solidTexture({128, 128, 255, 255}, false));
  Material m;
  m.name = "flat white";
  scene.materials.push_back(m);
}

void finishScene(Scene& scene) {
  scene.bounds = Aabb{};
  for (const DrawChunk& d : scene.draws) scene.bounds.extend(d.bounds);
  scene.validate();
}

Scene makeFlatQuadScene(float size, uint32_t tessellation) {
  Scene scene;
  scene.name = "flat quad";
  addDefaultTexturesAndMaterial(scene);
  MeshBuilder mb(scene);
  float h = 0.5f * size;
  // edgeU along +x, edgeV along -z: the normal cross(U, V) is +y.
  mb.addQuad(glm::vec3(-h, 0, h), glm::vec3(size, 0, 0), glm::vec3(0, 0, -size), tessellation,
             tessellation, glm::vec2(1.0f), 0);
  finishScene(scene);
  return scene;
}

}  // namespace unilight::core
