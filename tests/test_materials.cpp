// glTF material modes every technique must honour (docs/gltf-loader.md): alphaMode MASK cuts a
// surface out where its base colour's alpha is below alphaCutoff, so what lies behind shows
// through; doubleSided lights a back face with the normal reversed, and a single-sided back face
// is not drawn at all. (The BRDF itself is test_pbr_reference.cpp's.)
//
// Scenes: a white floor (y = 0) and above it, at y = 1, a 4 m red quad facing +y. Lambert shading
// with ambient only (no light) makes the two tell apart by colour alone: the quad is (a, 0, 0),
// the floor (a, a, a). Which plane a pixel sees is worked out with the independent camera.
#include <functional>
#include <string>

#include <fmt/format.h>

#include "core/mesh_builder.h"
#include "gpu_test_util.h"
#include "shared_types.h"
#include "techniques/scene_pass.h"
#include "independent_camera.h"

namespace unilight::test {
namespace {

constexpr uint32_t kW = 64, kH = 48;
constexpr float kQuadHalf = 2.0f, kQuadHeight = 1.0f;

// Floor (material 0) and the raised quad (material 1), its u running 0..1 across x in [-2, 2].
Scene floorAndQuad(const Material& quadMaterial) {
  Scene scene;
  scene.name = "floor and quad";
  core::addDefaultTexturesAndMaterial(scene);
  scene.materials.push_back(quadMaterial);
  core::MeshBuilder mb(scene);
  mb.addQuad(glm::vec3(-4, 0, 4), glm::vec3(8, 0, 0), glm::vec3(0, 0, -8), 2, 2, glm::vec2(1.0f), 0);
  mb.addQuad(glm::vec3(-kQuadHalf, kQuadHeight, kQuadHalf), glm::vec3(2 * kQuadHalf, 0, 0),
             glm::vec3(0, 0, -2 * kQuadHalf), 1, 1, glm::vec2(1.0f / (2 * kQuadHalf)), 1);
  core::finishScene(scene);
  return scene;
}

// The pixels that see the raised quad away from its edges (0.2 m in): how many, and how many fail
// `ok`, the first few of those listed.
struct QuadCheck {
  int pixels = 0, wrong = 0;
  std::string firstWrong;
};
QuadCheck checkQuadInterior(const Image& image, const IndependentCamera& cam,
                            const std::function<bool(glm::u8vec4)>& ok) {
  QuadCheck check;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const std::optional<glm::dvec3> P = cam.pixelOnPlane(x, y, glm::dvec3(0, 1, 0), kQuadHeight);
      if (!P || std::fabs(P->x) > kQuadHalf - 0.2 || std::fabs(P->z) > kQuadHalf - 0.2) continue;
      ++check.pixels;
      const glm::u8vec4 p = pixelAt(image, x, y);
      if (ok(p)) continue;
      if (check.wrong++ < 4) check.firstWrong += fmt::format("  ({}, {}): {} {} {}\n", x, y, p.r, p.g, p.b);
    }
  return check;
}

class MaterialModesTest : public GpuTest, public ::testing::WithParamInterface<std::string> {
 protected:
  Image render(const Scene& scene, const Camera& camera, const LightSet& lights, float ambient) {
    const RendererOptions options{.technique = tech(GetParam()), .width = kW, .height = kH,
                                  .shading = Shading::Lambert, .ambient = ambient};
    auto renderer = engine().createRenderer(scene, options);
    renderer->renderFrame(camera, lights, 0.0);
    return renderer->readback();
  }
};

// Left half of the quad's texture opaque, right half transparent (alpha 0): with MASK the right
// half shows the floor, the left half the quad; with OPAQUE the whole quad shows.
TEST_P(MaterialModesTest, MaskCutsOut) {
  Camera camera;
  camera.position = {0.3f, 5.0f, 3.5f};
  camera.target = {0.0f, 0.5f, 0.0f};
  const IndependentCamera cam(camera, kW, kH);
  for (AlphaMode mode : {AlphaMode::Mask, AlphaMode::Opaque}) {
    SCOPED_TRACE(mode == AlphaMode::Mask ? "MASK" : "OPAQUE");
    Material quad;
    quad.baseColorFactor = {1.0f, 0.0f, 0.0f, 1.0f};
    quad.normalScale = 0.0f;
    quad.alphaMode = mode;
    quad.alphaCutoff = 0.5f;
    Scene scene = floorAndQuad(quad);
    Texture halves;
    halves.width = 2;
    halves.height = 1;
    halves.mips = {{255, 255, 255, 255, 255, 255, 255, 0}};
    scene.materials[1].baseColorTexture = uint32_t(scene.textures.size());
    scene.textures.push_back(halves);
    const Image image = render(scene, camera, LightSet(), 0.5f);
    int quadPixels = 0, floorPixels = 0, wrong = 0;
    std::string firstWrong;
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) {
        const std::optional<glm::dvec3> P = cam.pixelOnPlane(x, y, glm::dvec3(0, 1, 0), kQuadHeight);
        if (!P || std::fabs(P->z) > kQuadHalf - 0.2) continue;
        const double u = (P->x + kQuadHalf) / (2 * kQuadHalf);
        const bool cutOut = mode == AlphaMode::Mask && u > 0.6 && u < 0.9;
        if (!(u > 0.1 && u < 0.4) && !cutOut && !(mode == AlphaMode::Opaque && u > 0.1 && u < 0.9)) continue;
        const glm::u8vec4 p = pixelAt(image, x, y);
        const bool showsFloor = p.g > 100, showsQuad = p.r > 100 && p.g < 10;
        (cutOut ? floorPixels : quadPixels) += 1;
        if (cutOut ? showsFloor : showsQuad) continue;
        if (wrong++ < 4) firstWrong += fmt::format("  ({}, {}) u {:.2f}: {} {} {}\n", x, y, u, p.r, p.g, p.b);
      }
    EXPECT_GT(quadPixels, 80);
    if (mode == AlphaMode::Mask) EXPECT_GT(floorPixels, 80);
    EXPECT_EQ(wrong, 0) << firstWrong;
  }
}

// Seen from below with a light below: a double-sided quad is lit on its back face (the normal
// reversed); a single-sided one is not drawn, so the pixels are the black of nothing.
TEST_P(MaterialModesTest, DoubleSidedLightsTheBackFace) {
  Camera camera;
  camera.position = {0.3f, -2.5f, 3.0f};
  camera.target = {0.0f, 1.0f, 0.0f};
  const IndependentCamera cam(camera, kW, kH);
  PointLight light;
  light.position = {0.2f, -0.5f, 0.4f};
  light.color = {1.0f, 1.0f, 1.0f};
  light.intensity = 1.5f;
  light.range = 100.0f;
  const LightSet lights(std::vector<PointLight>{light});
  for (bool doubleSided : {true, false}) {
    SCOPED_TRACE(doubleSided ? "double-sided" : "single-sided");
    Material quad;
    quad.baseColorFactor = {1.0f, 0.0f, 0.0f, 1.0f};
    quad.normalScale = 0.0f;
    quad.doubleSided = doubleSided;

    Scene scene = floorAndQuad(quad);
    scene.draws.erase(scene.draws.begin());  // the floor would hide the quad from below
    scene.physicalMaterials = true;          // glTF's meaning of doubleSided (built-in scenes keep the seed's)
    core::finishScene(scene);
    const Image image = render(scene, camera, lights, 0.0f);
    // Lit from below: 1.5 / d (A1) x N.L is at least 0.25 over this quad (red > 120 encoded; the
    // vertex technique interpolates it across the two triangles, so > 100 is asked).
    const QuadCheck check =
        checkQuadInterior(image, cam, [&](glm::u8vec4 p) { return doubleSided ? p.r > 100 : p.r == 0; });
    EXPECT_GT(check.pixels, 200);
    EXPECT_EQ(check.wrong, 0) << check.firstWrong;
  }
}

// Every technique samples only the texture slots some material fills with more than the slot's
// 1x1 default (UL_SPEC_MATERIAL_TEXTURES: the raster passes and visibility's shading pass): a 1x1
// texture of another colour is a texture, and the quad shows its red through a white factor.
TEST_P(MaterialModesTest, AOneTexelTextureOfAnotherColourIsSampled) {
  Camera camera;
  camera.position = {0.3f, 5.0f, 3.5f};
  camera.target = {0.0f, 0.5f, 0.0f};
  const IndependentCamera cam(camera, kW, kH);
  Material quad;
  quad.normalScale = 0.0f;
  Scene scene = floorAndQuad(quad);
  scene.materials[1].baseColorTexture = uint32_t(scene.textures.size());
  scene.textures.push_back(core::solidTexture({255, 0, 0, 255}, true));
  const Image image = render(scene, camera, LightSet(), 0.5f);
  const QuadCheck check = checkQuadInterior(image, cam, [](glm::u8vec4 p) { return p.r > 100 && p.g < 10; });
  EXPECT_GT(check.pixels, 80);
  EXPECT_EQ(check.wrong, 0) << check.firstWrong;
}

INSTANTIATE_TEST_SUITE_P(Techniques, MaterialModesTest, ::testing::ValuesIn(techniqueNames()),
                         [](const auto& info) { return testName(info.param); });

// Which slots count as filled: anything but a 1x1 texture of the slot's default texel (white; the
// normal map's (128, 128, 255), linear).
TEST(SceneMaterialTextures, OnlyTheOneTexelDefaultsLeaveASlotOut) {
  Scene scene;
  core::addDefaultTexturesAndMaterial(scene);  // texture 0 white, 1 the flat normal
  EXPECT_EQ(techniques::sceneMaterialTextures(scene), 0u);
  Material m;
  m.normalTexture = 0;  // white is not a flat normal
  scene.materials.push_back(m);
  EXPECT_EQ(techniques::sceneMaterialTextures(scene), 1u << UL_MATERIAL_BINDING_NORMAL);
  scene.materials.back().normalTexture = 1;
  scene.textures.push_back(core::solidTexture({255, 255, 254, 255}, true));  // almost white
  scene.materials.back().emissiveTexture = 2;
  EXPECT_EQ(techniques::sceneMaterialTextures(scene), 1u << UL_MATERIAL_BINDING_EMISSIVE);
  Texture twoByTwo;
  twoByTwo.width = twoByTwo.height = 2;
  twoByTwo.mips = {std::vector<uint8_t>(16, 255)};
  scene.textures.push_back(twoByTwo);
  scene.materials.back().emissiveTexture = 0;
  scene.materials.back().occlusionTexture = 3;
  EXPECT_EQ(techniques::sceneMaterialTextures(scene), 1u << UL_MATERIAL_BINDING_OCCLUSION);
  scene.materials.back().occlusionTexture = 0;
  scene.materials.back().metallicRoughnessTexture = 1;  // the flat normal is not white
  EXPECT_EQ(techniques::sceneMaterialTextures(scene), 1u << UL_MATERIAL_BINDING_METALLIC_ROUGHNESS);
  scene.materials.back().metallicRoughnessTexture = 0;
  scene.materials.back().baseColorTexture = 99;  // out of range: taken as a texture
  EXPECT_EQ(techniques::sceneMaterialTextures(scene), 1u << UL_MATERIAL_BINDING_BASE_COLOR);
}

}  // namespace
}  // namespace unilight::test
