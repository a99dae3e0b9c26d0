// glTF alphaMode BLEND (docs/gltf-loader.md): the forward techniques draw BLEND surfaces after the
// opaque ones, back to front, blended with Porter-Duff "over" (glTF 2.0, 3.9.4): a pixel shows
// a * (the pane's lit colour) + (1 - a) * (what lies behind). Deferred, visibility and
// visibility-compute draw BLEND surfaces opaque (documented as an approximation): the pixel shows
// the nearest pane's lit colour.
//
// Scene: tests/data/generated/blend-panes.gltf, a grey floor and two overlapping BLEND panes above
// it, the near one (y = 1) first in the file, so drawing in file order blends the far pane over it.
// Seen from above under a directional light and two point lights (one close over the near pane),
// Lambert: each surface's lit colour
// is reference::shadePoint's (the GPU's own equation compiled as C++) at the point the pixel's ray
// meets it (the independent camera), composed here with "over" in linear light, then encoded.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "core/lighting_reference.h"
#include "gpu_test_util.h"
#include "independent_camera.h"
#include "unilight/loaders.h"

namespace unilight::test {
namespace {

namespace fs = std::filesystem;
const fs::path kData(std::getenv("UNILIGHT_ASSETS_DIR") ? std::getenv("UNILIGHT_ASSETS_DIR") : UNILIGHT_ASSETS_DIR);

constexpr uint32_t kW = 128, kH = 96;
constexpr float kAmbient = 0.1f;

// A pane of the asset: its top face (the one the camera sees) and its material.
struct Pane {
  double height;
  double x0, x1, z0, z1;
  glm::vec3 albedo;
  float alpha;
};
// make_scenes.py's blend_panes(): near first, as in the file.
const Pane kNear{1.0, -1.5, 0.5, -1.5, 0.5, {0.9f, 0.25f, 0.1f}, 0.5f};
const Pane kFar{0.5, -0.5, 1.5, -0.5, 1.5, {0.1f, 0.35f, 0.9f}, 0.6f};
const glm::vec3 kFloorAlbedo(0.8f);

// Inside the pane by more than `margin` (> 0), or near its edge, where a pixel may see a side face.
enum class Where { Inside, Edge, Outside };
Where where(const Pane& p, const glm::dvec3& P, double margin) {
  auto inside = [&](double m) { return P.x > p.x0 + m && P.x < p.x1 - m && P.z > p.z0 + m && P.z < p.z1 - m; };
  return inside(margin) ? Where::Inside : inside(-margin) ? Where::Edge : Where::Outside;
}

Camera aboveCamera() {
  Camera c;
  c.position = {0.3f, 6.0f, 2.0f};
  c.target = {0.0f, 0.0f, 0.0f};
  c.fovYDegrees = 45.0f;
  c.nearPlane = 0.1f;
  return c;
}

LightSet lightsFor(const std::string& technique) {
  PointLight sun;
  sun.type = LightType::Directional;
  sun.direction = {0.2f, -1.0f, -0.3f};
  sun.color = {1.0f, 0.95f, 0.9f};
  sun.intensity = 0.35f;
  PointLight lamp;
  lamp.position = {0.6f, 3.0f, 0.4f};
  lamp.intensity = 0.6f;  // inverse-linear (the default attenuation): 0.2 on the floor below
  lamp.range = 50.0f;
  // Just above the near pane, its range short of the floor: a list culled against the opaque depth
  // alone would leave it out where the pane is (glTF's smooth window, so no hard edge at its range).
  PointLight paneLamp;
  paneLamp.position = {-0.6f, 1.3f, -0.6f};
  paneLamp.color = {0.6f, 1.0f, 0.6f};
  paneLamp.intensity = 0.08f;
  paneLamp.falloff = LightFalloff::InverseSquareWindow;
  paneLamp.range = 0.7f;
  // vertex evaluates lights at the vertices (its README): a point light's falloff across a pane's two
  // triangles is not what a per-pixel reference gives, so vertex is held to the directional light.
  if (technique == "vertex") return LightSet({sun});
  return LightSet({sun, lamp, paneLamp});
}

bool drawsBlendOpaque(const std::string& technique) {
  return technique == "visibility-compute";
}

class BlendTest : public GpuTest, public ::testing::WithParamInterface<std::string> {};

// Where the near pane covers the floor, where the far one does, and where both do, each pixel is
// the "over" of the lit colours (forward) or the nearest pane's lit colour (deferred, visibility),
// within 2/255; the same with the scene's draws in the reverse order, so back to front is the
// renderer's doing, not the file's.
TEST_P(BlendTest, PixelsAreOverOfTheLitColoursBackToFront) {
  const std::string& t = GetParam();
  Scene scene = loadGltfScene((kData / "generated/blend-panes.gltf").string());
  ASSERT_EQ(scene.materials.size(), 3u);
  ASSERT_EQ(scene.materials[1].alphaMode, AlphaMode::Blend);
  ASSERT_EQ(scene.materials[2].alphaMode, AlphaMode::Blend);
  ASSERT_FLOAT_EQ(scene.materials[1].baseColorFactor.a, kNear.alpha);

  const Camera camera = aboveCamera();
  const LightSet lights = lightsFor(t);
  const IndependentCamera cam(camera, kW, kH);
  // normalmap with one light a pass: a BLEND pane's later additive pass must add a * colour.
  const RendererOptions options{.technique = tech(t), .width = kW, .height = kH, .shading = Shading::Lambert,
                                .ambient = kAmbient, .lightsPerPass = 1};
  const glm::dvec3 up(0.0, 1.0, 0.0);
  auto litAt = [&](const glm::dvec3& P, glm::vec3 albedo) {
    const glm::vec3 Pf(P), V = glm::normalize(glm::vec3(cam.eye() - P));
    return reference::shadePoint(Pf, glm::vec3(up), V, albedo, lights, 0.0, kDefaultLightThreshold, kAmbient, false,
                                 32.0f, 0.25f);
  };

  for (bool reversed : {false, true}) {
    SCOPED_TRACE(reversed ? "draws in reverse file order" : "draws in file order");
    if (reversed) std::reverse(scene.draws.begin(), scene.draws.end());
    const Image image = render(scene, options, camera, lights);
    int nearOnly = 0, farOnly = 0, both = 0, floorOnly = 0, bad = 0;
    std::string firstBad;
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) {
        const auto nearP = cam.pixelOnPlane(x, y, up, kNear.height), farP = cam.pixelOnPlane(x, y, up, kFar.height),
                   floorP = cam.pixelOnPlane(x, y, up, 0.0);
        if (!nearP || !farP || !floorP || std::abs(floorP->x) > 2.9 || std::abs(floorP->z) > 2.9) continue;
        const Where inNear = where(kNear, *nearP, 0.08), inFar = where(kFar, *farP, 0.08);
        if (inNear == Where::Edge || inFar == Where::Edge) continue;
        glm::vec3 expected = litAt(*floorP, kFloorAlbedo);
        if (drawsBlendOpaque(t)) {
          if (inFar == Where::Inside) expected = litAt(*farP, kFar.albedo);
          if (inNear == Where::Inside) expected = litAt(*nearP, kNear.albedo);
        } else {
          if (inFar == Where::Inside) expected = kFar.alpha * litAt(*farP, kFar.albedo) + (1.0f - kFar.alpha) * expected;
          if (inNear == Where::Inside)
            expected = kNear.alpha * litAt(*nearP, kNear.albedo) + (1.0f - kNear.alpha) * expected;
        }
        ++(inNear == Where::Inside ? (inFar == Where::Inside ? both : nearOnly)
                                   : (inFar == Where::Inside ? farOnly : floorOnly));
        const glm::u8vec3 want = reference::toDisplay8(expected, 1.0f), got(pixelAt(image, x, y));
        for (int c = 0; c < 3; ++c)
          if (std::abs(int(got[c]) - int(want[c])) > 2) {
            if (bad++ < 6)
              firstBad += fmt::format("  ({}, {}) near {} far {}: {} where {} is expected\n", x, y,
                                      inNear == Where::Inside, inFar == Where::Inside, str(got), str(want));
            break;
          }
      }
    EXPECT_GT(both, 200);
    EXPECT_GT(nearOnly, 200);
    EXPECT_GT(farOnly, 200);
    EXPECT_GT(floorOnly, 500);
    EXPECT_EQ(bad, 0) << firstBad;
  }
}

INSTANTIATE_TEST_SUITE_P(Techniques, BlendTest, ::testing::ValuesIn(techniqueNames()),
                         [](const auto& info) { return testName(info.param); });

}  // namespace
}  // namespace unilight::test
