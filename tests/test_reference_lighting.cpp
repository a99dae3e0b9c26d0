// An independent reference for the lighting: the expectations below are written by hand from the
// article's equation ("Let There Be Light!", 2005) and the sRGB standard (IEC 61966-2-1), in
// double precision, in a file that includes no shader header (neither point_light.h nor
// lighting_reference.h), with its own camera (independent_camera.h). A bug that every technique
// shares (a wrong attenuation term, a missing N.L clamp, a specular term on a back-facing light,
// a wrong sRGB curve, exposure or ambient applied in the wrong place) fails here.
//
// Scenes: an 8 m quad on y = 0 (normal +y) with a coloured albedo, its normal map switched off by
// normalScale = 0 (the flat texel (128, 128, 255) would tilt the normal by ~0.3 deg), seen
// obliquely; one or two static lights of distinct colours. Every pixel whose expected channels are
// not saturated (2 .. 253 of 255) is held to within 1/255; the intensities are chosen so that a
// good share of them sit mid-range (60 .. 200), which each case asserts.
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/mesh_builder.h"
#include "gpu_test_util.h"  // the validation fixture and pixel access only: no camera matrices used
#include "independent_camera.h"

namespace unilight::test {
namespace {

constexpr uint32_t kW = 80, kH = 60;
constexpr int kTolerance = 1;  // out of 255, per channel
constexpr float kQuadSize = 8.0f;
const glm::dvec3 kAlbedo(0.9, 0.6, 0.3);  // the material's baseColorFactor (the texture is white)

// ---- The article's equation, by hand ---------------------------------------------------------

struct ReferenceLight {
  glm::dvec3 position;
  glm::dvec3 colour;       // colour x intensity
  glm::dvec3 attenuation;  // A0, A1, A2
  double range;            // no light beyond it (unilight's cut-off; lights here give it explicitly)
};

struct ReferenceFrame {
  std::vector<ReferenceLight> lights;
  double ambient = 0.0;
  double exposure = 1.0;
  bool specular = false;
  double shininess = 32.0, specularStrength = 0.25;
};

double dot3(glm::dvec3 a, glm::dvec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Linear colour of the surface point P (normal N) seen from eye:
//   C = albedo x (ambient + sum_i att_i max(N . L_i, 0) c_i) + s sum_i att_i (N . H_i)^n c_i [N . L_i > 0],
//   att_i = 1 / (A0 + A1 d + A2 d^2), L_i the unit vector from P to light i, H_i = |L_i + V|.
glm::dvec3 articleColour(const ReferenceFrame& f, glm::dvec3 P, glm::dvec3 N, glm::dvec3 eye) {
  glm::dvec3 diffuse(0.0), specular(0.0);
  const glm::dvec3 toEye = eye - P;
  const glm::dvec3 V = toEye / std::sqrt(dot3(toEye, toEye));
  for (const ReferenceLight& l : f.lights) {
    const glm::dvec3 toLight = l.position - P;
    const double d = std::sqrt(dot3(toLight, toLight));
    if (d >= l.range) continue;
    const glm::dvec3 L = toLight / d;
    const double att = 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
    const double nDotL = std::max(dot3(N, L), 0.0);
    diffuse += l.colour * (att * nDotL);
    if (f.specular && nDotL > 0.0) {
      const glm::dvec3 h = L + V;
      const glm::dvec3 H = h / std::sqrt(dot3(h, h));
      specular += l.colour * (att * std::pow(std::max(dot3(N, H), 0.0), f.shininess));
    }
  }
  return kAlbedo * (glm::dvec3(f.ambient) + diffuse) + specular * f.specularStrength;
}

// sRGB transfer function (IEC 61966-2-1) of a linear value already scaled by exposure, in [0, 1].
double srgbEncode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

// ---- Scenes ----------------------------------------------------------------------------------

Scene referenceQuad(double shininess = 32.0, double specularStrength = 0.25) {
  Scene scene = core::makeFlatQuadScene(kQuadSize, 8);
  Material& m = scene.materials.at(0);
  m.baseColorFactor = glm::vec4(glm::vec3(kAlbedo), 1.0f);
  m.normalScale = 0.0f;  // the flat normal map's texel decodes to exactly the surface normal
  m.shininess = float(shininess);
  m.specularStrength = float(specularStrength);
  return scene;
}

Camera referenceCamera() {
  Camera c;
  c.position = {0.4f, 3.2f, 3.6f};
  c.target = {-0.2f, 0.0f, -0.5f};
  c.fovYDegrees = 60.0f;
  c.nearPlane = 0.1f;
  return c;
}

LightSet toLightSet(const std::vector<ReferenceLight>& lights) {
  std::vector<PointLight> v;
  for (const ReferenceLight& r : lights) {
    PointLight l;
    l.position = glm::vec3(r.position);
    // colour x intensity: pass the colour with the largest channel 1 and that channel as intensity.
    const double peak = std::max({r.colour.x, r.colour.y, r.colour.z});
    l.color = glm::vec3(r.colour / peak);
    l.intensity = float(peak);
    l.attenuation = glm::vec3(r.attenuation);
    l.range = float(r.range);
    v.push_back(l);
  }
  return LightSet(v);
}

// What one image check found.
struct Check {
  int channels = 0, midRange = 0, failures = 0;
  std::string firstFailures;
  std::string summary() const {
    return fmt::format("{} of {} unsaturated channels off by more than {}/255 ({} mid-range):\n{}", failures,
                       channels, kTolerance, midRange, firstFailures);
  }
};

// Every pixel over the quad (5 cm inside its edges), away from any light's range boundary.
Check checkImage(const Image& image, const Camera& camera, const ReferenceFrame& frame) {
  const IndependentCamera cam(camera, image.width, image.height);
  Check check;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) {
      const std::optional<glm::dvec3> P = cam.pixelOnPlane(x, y, glm::dvec3(0, 1, 0), 0.0);
      const double inside = 0.5 * kQuadSize - 0.05;
      if (!P || std::fabs(P->x) > inside || std::fabs(P->z) > inside) continue;
      bool nearBoundary = false;
      for (const ReferenceLight& l : frame.lights) {
        const double d = std::sqrt(dot3(*P - l.position, *P - l.position));
        nearBoundary |= std::fabs(d - l.range) < 0.03 * l.range;
      }
      if (nearBoundary) continue;
      const glm::dvec3 linear = articleColour(frame, *P, glm::dvec3(0, 1, 0), cam.eye()) * frame.exposure;
      const glm::u8vec4 actual = pixelAt(image, x, y);
      for (int c = 0; c < 3; ++c) {
        const double expected = srgbEncode(linear[c]) * 255.0;
        if (expected < 2.0 || expected > 253.0) continue;  // saturated (or black): says little
        ++check.channels;
        check.midRange += expected >= 60.0 && expected <= 200.0;
        if (std::fabs(expected - double(actual[c])) <= kTolerance + 0.5) continue;
        if (check.failures++ < 8)
          check.firstFailures += fmt::format("  pixel ({}, {}) channel {} at world ({:.3f}, {:.3f}): expected {:.2f}, "
                                             "got {}\n", x, y, "rgb"[c], P->x, P->z, expected, int(actual[c]));
      }
    }
  return check;
}

class ReferenceLightingTest : public GpuTest, public ::testing::WithParamInterface<std::string> {
 protected:
  // Renders each frame of `frames` (same options, one renderer) and checks it against the equation.
  void expectFramesMatch(const Scene& scene, const std::vector<std::pair<std::string, ReferenceFrame>>& frames,
                         int minMidRange = 200) {
    const ReferenceFrame& first = frames.front().second;
    const RendererOptions options{.technique = tech(GetParam()), .width = kW, .height = kH, .specular = first.specular,
                                  .ambient = float(first.ambient), .exposure = float(first.exposure)};
    const Camera camera = referenceCamera();
    auto renderer = engine().createRenderer(scene, options);
    for (const auto& [name, frame] : frames) {
      SCOPED_TRACE(name);
      renderer->renderFrame(camera, toLightSet(frame.lights), 0.0);
      const Check check = checkImage(renderer->readback(), camera, frame);
      EXPECT_GE(check.midRange, minMidRange) << "too few mid-range pixels to say anything";
      EXPECT_EQ(check.failures, 0) << check.summary();
    }
  }
};

// A0 / A1 / A2 each alone and together, ambient 0, exposure 1, diffuse only.
TEST_P(ReferenceLightingTest, AttenuationTerms) {
  auto light = [](glm::dvec3 attenuation, double intensity) {
    ReferenceFrame f;
    f.lights = {{{0.3, 1.1, -0.4}, glm::dvec3(1.0, 0.8, 0.55) * intensity, attenuation, 1000.0}};
    return f;
  };
  expectFramesMatch(referenceQuad(), {{"A0 only (constant)", light({1.0, 0.0, 0.0}, 0.45)},
                                      {"A1 only (inverse linear)", light({0.0, 1.0, 0.0}, 0.7)},
                                      {"A2 only (inverse square)", light({0.0, 0.0, 1.0}, 1.1)},
                                      {"A0 + A1 + A2", light({0.4, 0.5, 0.3}, 1.2)}});
}

// N.L at grazing angles (a light 12 cm above the quad's far side) and clamped at 0 for a light
// under the quad: it must add nothing, neither diffuse nor specular (specular on here).
TEST_P(ReferenceLightingTest, GrazingAndBackFacingLights) {
  ReferenceFrame grazing;
  grazing.ambient = 0.12;
  grazing.specular = true;
  grazing.lights = {{{-3.0, 0.12, -2.5}, {0.9, 1.0, 0.7}, {0.0, 1.0, 0.0}, 1000.0}};
  ReferenceFrame under = grazing;
  under.lights = {{{0.5, -0.4, 0.0}, {3.0, 2.0, 2.5}, {0.0, 1.0, 0.0}, 1000.0}};  // below y = 0
  ReferenceFrame both = grazing;
  both.lights.push_back(under.lights.front());
  expectFramesMatch(referenceQuad(), {{"grazing", grazing}, {"under the quad", under}, {"both", both}});
}

// The range cut-off: nothing at and beyond the range, the full equation inside it.
TEST_P(ReferenceLightingTest, RangeCutOff) {
  ReferenceFrame f;
  f.ambient = 0.2;
  f.lights = {{{-0.3, 0.6, -0.6}, {1.2, 0.9, 0.6}, {0.0, 1.0, 0.0}, 1.8},
              {{1.4, 0.4, 0.8}, {0.5, 0.7, 1.0}, {0.2, 0.0, 1.0}, 1.2}};
  const Scene scene = referenceQuad();
  expectFramesMatch(scene, {{"two lights of 1.8 and 1.2 m", f}});
  // Both sides of the cut-off are in view: pixels lit by the first light and pixels beyond both.
  const Camera camera = referenceCamera();
  const IndependentCamera cam(camera, kW, kH);
  int inside = 0, beyond = 0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x)
      if (auto P = cam.pixelOnPlane(x, y, glm::dvec3(0, 1, 0), 0.0)) {
        const double d0 = glm::length(*P - f.lights[0].position), d1 = glm::length(*P - f.lights[1].position);
        inside += d0 < 1.7;
        beyond += d0 > 1.9 && d1 > 1.3 && std::fabs(P->x) < 3.9 && std::fabs(P->z) < 3.9;
      }
  EXPECT_GT(inside, 200);
  EXPECT_GT(beyond, 200);
}

// Blinn-Phong: the material's exponent and strength (not the defaults), two lights.
TEST_P(ReferenceLightingTest, BlinnPhongSpecular) {
  ReferenceFrame f;
  f.specular = true;
  f.shininess = 12.0;
  f.specularStrength = 0.6;
  f.ambient = 0.03;
  f.lights = {{{0.6, 0.9, -0.9}, {0.6, 0.5, 0.35}, {0.0, 1.0, 0.0}, 1000.0},
              {{-1.5, 1.4, 0.4}, {0.25, 0.35, 0.5}, {0.3, 0.2, 0.2}, 1000.0}};
  expectFramesMatch(referenceQuad(f.shininess, f.specularStrength), {{"specular", f}});
}

// Exposure scales the linear colour before the sRGB encode; ambient adds albedo x ambient.
TEST_P(ReferenceLightingTest, ExposureAndAmbient) {
  for (auto [exposure, ambient] : {std::pair{0.55, 0.3}, {1.9, 0.08}}) {
    ReferenceFrame f;
    f.exposure = exposure;
    f.ambient = ambient;
    f.lights = {{{0.2, 1.0, -0.3}, {0.8, 0.6, 0.9}, {0.5, 0.6, 0.0}, 1000.0}};
    SCOPED_TRACE(fmt::format("exposure {}, ambient {}", exposure, ambient));
    expectFramesMatch(referenceQuad(), {{"one light", f}});
  }
  // Ambient alone (no light): a flat albedo x ambient, encoded.
  ReferenceFrame dark;
  dark.ambient = 0.35;
  dark.exposure = 1.3;
  expectFramesMatch(referenceQuad(), {{"ambient only", dark}});
}

// The reference itself, against values worked out by hand: a point 1 m under an A1 light of
// intensity 0.5 (att 1, N.L 1) is 0.5 x albedo; sRGB(0.5) = 0.7354; sRGB(0.002) = 0.02584.
TEST(ReferenceEquation, HandWorkedValues) {
  ReferenceFrame f;
  f.lights = {{{0.0, 1.0, 0.0}, glm::dvec3(0.5), {0.0, 1.0, 0.0}, 1000.0}};
  const glm::dvec3 c = articleColour(f, glm::dvec3(0.0), glm::dvec3(0, 1, 0), glm::dvec3(0, 5, 5));
  EXPECT_NEAR(c.x, 0.45, 1e-12);
  EXPECT_NEAR(c.z, 0.15, 1e-12);
  f.lights[0].position = {1.0, 1.0, 0.0};  // d = sqrt 2, N.L = 1 / sqrt 2: 0.5 / 2 x albedo
  EXPECT_NEAR(articleColour(f, glm::dvec3(0.0), glm::dvec3(0, 1, 0), glm::dvec3(0, 5, 5)).x, 0.225, 1e-12);
  f.lights[0].range = 1.4;  // d = 1.414 > 1.4: cut off
  EXPECT_EQ(articleColour(f, glm::dvec3(0.0), glm::dvec3(0, 1, 0), glm::dvec3(0, 5, 5)).x, 0.0);
  EXPECT_NEAR(srgbEncode(0.5), 0.735356983, 1e-8);
  EXPECT_NEAR(srgbEncode(0.002), 0.02584, 1e-12);
  EXPECT_NEAR(srgbEncode(1.5), 1.0, 1e-12);  // clamped
}

// unified (brute force) and culled techniques that shade per pixel from the interpolated position
// (tiled), a G-buffer (deferred) and the pixel ray (visibility).
INSTANTIATE_TEST_SUITE_P(Techniques, ReferenceLightingTest,
                         ::testing::Values("unified", "tiled", "deferred", "visibility"),
                         [](const auto& info) { return testName(info.param); });

}  // namespace
}  // namespace unilight::test
