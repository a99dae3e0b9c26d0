// The built-in test scenario: a walled courtyard with two arcades. The floor is 16 quads of
// 10 m x 10 m (two triangles each): coarse on purpose, since that is where per-vertex lighting
// fails and the article's argument shows. Walls are brick, pillars fluted, arches ashlar.
#include <cmath>

#include "core/mesh_builder.h"
#include "core/procedural_textures.h"

namespace unilight {

Scene makeCourtyardScene(const BuiltInSceneOptions& options) {
  using core::Pattern;
  Scene scene;
  scene.name = "courtyard";
  core::addDefaultTexturesAndMaterial(scene);

  auto addMaterial = [&](const char* name, Pattern pattern, uint32_t seed, float shininess,
                         float specular) {
    auto [albedo, normal] = core::makePatternTextures(pattern, options.textureSize, seed);
    Material m;
    m.name = name;
    m.baseColorTexture = uint32_t(scene.textures.size());
    scene.textures.push_back(std::move(albedo));
    m.normalTexture = uint32_t(scene.textures.size());
    scene.textures.push_back(std::move(normal));
    m.shininess = shininess;
    m.specularStrength = specular;
    scene.materials.push_back(m);
    return uint32_t(scene.materials.size() - 1);
  };
  const uint32_t floorTiles = addMaterial("floor tiles", Pattern::FloorTiles, 11, 48.0f, 0.35f);
  const uint32_t bricks = addMaterial("bricks", Pattern::Bricks, 23, 16.0f, 0.15f);
  const uint32_t flutes = addMaterial("fluted stone", Pattern::Flutes, 37, 32.0f, 0.25f);
  const uint32_t ashlar = addMaterial("ashlar", Pattern::Ashlar, 41, 24.0f, 0.2f);

  core::MeshBuilder mb(scene);
  const float half = 20.0f, wallHeight = 7.0f;
  const glm::vec2 floorUv(0.5f), wallUv(0.5f), stoneUv(0.5f);

  // Floor: 4 x 4 chunks, each one 10 m quad of two triangles.
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      mb.addQuad(glm::vec3(-half + 10.0f * float(i), 0, -half + 10.0f * float(j + 1)),
                 glm::vec3(10, 0, 0), glm::vec3(0, 0, -10), 1, 1, floorUv, floorTiles);

  // Perimeter walls, inner faces, four 10 m segments each.
  for (int s = 0; s < 4; ++s) {
    float x = -half + 10.0f * float(s);
    mb.addQuad(glm::vec3(x, 0, -half), glm::vec3(10, 0, 0), glm::vec3(0, wallHeight, 0), 2, 2,
               wallUv, bricks);                                                   // north (-z)
    mb.addQuad(glm::vec3(x + 10, 0, half), glm::vec3(-10, 0, 0), glm::vec3(0, wallHeight, 0), 2,
               2, wallUv, bricks);                                                // south (+z)
    mb.addQuad(glm::vec3(-half, 0, x + 10), glm::vec3(0, 0, -10), glm::vec3(0, wallHeight, 0), 2,
               2, wallUv, bricks);                                                // west (-x)
    mb.addQuad(glm::vec3(half, 0, x), glm::vec3(0, 0, 10), glm::vec3(0, wallHeight, 0), 2, 2,
               wallUv, bricks);                                                   // east (+x)
  }

  // Two arcades along x: fluted pillars carrying an arched ashlar wall.
  const float pillarRadius = 0.4f, spring = 4.5f, arcadeTop = 6.6f, spacing = 4.0f;
  for (float z : {-12.0f, 12.0f}) {
    for (int k = 0; k <= 8; ++k) {
      float x = -16.0f + spacing * float(k);
      mb.addCylinder(glm::vec3(x, 0, z), pillarRadius, spring, 24, 4, stoneUv, flutes);
      if (k < 8)
        mb.addArchWall(x, x + spacing, spring, arcadeTop, 0.5f * spacing - pillarRadius, z,
                       2.0f * pillarRadius, 16, stoneUv, ashlar);
    }
    // Wall segments above the pillars' tops, closing the arcade between arches.
    mb.addBox(glm::vec3(-16.5f, arcadeTop, z - pillarRadius),
              glm::vec3(16.5f, arcadeTop + 0.3f, z + pillarRadius), stoneUv, ashlar);
  }

  // A fountain basin in the middle and a few plinths.
  mb.addBox(glm::vec3(-3.0f, 0, -3.0f), glm::vec3(3.0f, 0.7f, -2.4f), wallUv, bricks);
  mb.addBox(glm::vec3(-3.0f, 0, 2.4f), glm::vec3(3.0f, 0.7f, 3.0f), wallUv, bricks);
  mb.addBox(glm::vec3(-3.0f, 0, -2.4f), glm::vec3(-2.4f, 0.7f, 2.4f), wallUv, bricks);
  mb.addBox(glm::vec3(2.4f, 0, -2.4f), glm::vec3(3.0f, 0.7f, 2.4f), wallUv, bricks);
  mb.addBox(glm::vec3(-0.5f, 0, -0.5f), glm::vec3(0.5f, 2.2f, 0.5f), stoneUv, ashlar);
  for (float x : {-10.0f, 10.0f})
    mb.addBox(glm::vec3(x - 0.8f, 0, -0.8f), glm::vec3(x + 0.8f, 1.0f, 0.8f), stoneUv, ashlar);

  core::finishScene(scene);
  Camera cam;
  cam.position = glm::vec3(-15.0f, 3.4f, 17.5f);
  cam.target = glm::vec3(3.0f, 1.6f, -4.0f);
  cam.fovYDegrees = 60.0f;
  cam.nearPlane = 0.1f;
  cam.farPlane = 80.0f;
  scene.camera = cam;
  return scene;
}

}  // namespace unilight
