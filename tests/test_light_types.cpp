// Spot and directional lights (KHR_lights_punctual's types) on the GPU, against formulas written
// out here from the glTF specification rather than taken from point_light.h:
//   - a spot over a flat floor: inside its inner cone exactly what a point light at its place
//     gives, outside its outer cone no light at all, between the two glTF's smooth blend;
//   - a directional light on a flat floor: one uniform value, E cos(theta), for every technique;
//   - all three types mixed on the courtyard: every culled technique equals brute-force unified;
//   - the cone's culling sphere holds the whole cone (sampled), and is much smaller than the range;
//   - more directional lights than the frame carries are refused;
//   - the CLI's banner names the types of the lights, and a bad typed light is bad input (exit 2).
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "cli_test_util.h"
#include "core/gpu_light.h"
#include "core/lighting_reference.h"
#include "core/mesh_builder.h"
#include "gpu_test_util.h"

namespace unilight::test {
namespace {

constexpr uint32_t kW = 128, kH = 96;
constexpr float kQuadSize = 6.0f;

// Straight down onto the floor (y = 0) from 4 m: the floor fills the view.
Camera floorCamera() {
  Camera c;
  c.position = {0.1f, 4.0f, 0.05f};
  c.target = {0.1f, 0.0f, 0.05f};
  c.fovYDegrees = 70.0f;
  c.nearPlane = 0.1f;
  return c;
}

// The floor's material is white (albedo 1) under a flat normal map; the normal it shades with is
// tilted by ~0.3 degrees (test_analytic.cpp), under 0.002% of any value here.
constexpr glm::dvec3 kUp{0.0, 1.0, 0.0};

uint8_t display8(double linear) { return reference::toDisplay8(glm::vec3(float(linear)), 1.0f).x; }

// The spot of the cone test: 1.5 m above the floor, tilted a little off straight down, the
// article's attenuation (the spot multiplies whatever falloff its light has).
PointLight coneSpot() {
  PointLight l;
  l.type = LightType::Spot;
  l.position = {0.2f, 1.5f, -0.1f};
  l.direction = {0.15f, -1.0f, 0.05f};
  l.innerConeAngle = 0.3f;
  l.outerConeAngle = 0.55f;
  l.intensity = 1.2f;
  l.attenuation = {0.2f, 0.5f, 0.3f};
  l.range = 20.0f;
  return l;
}

struct Regions {
  int inner = 0, blend = 0, outside = 0, bad = 0;
  std::string firstBad;
  void fail(const std::string& line) {
    if (bad++ < 8) firstBad += "  " + line + "\n";
  }
};

class SpotConeTest : public GpuTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(SpotConeTest, FullInsideTheInnerConeNothingOutsideTheOuterSmoothBetween) {
  const std::string& t = GetParam();
  const Scene scene = core::makeFlatQuadScene(kQuadSize, 24);
  const Camera camera = floorCamera();
  const PointLight spot = coneSpot();
  PointLight point = spot;
  point.type = LightType::Point;
  RendererOptions o{.technique = tech(t), .width = kW, .height = kH, .ambient = 0.0f};
  const Image spotImage = render(scene, o, camera, LightSet({spot}));
  const Image pointImage = render(scene, o, camera, LightSet({point}));

  const glm::dvec3 apex(spot.position), axis = glm::normalize(glm::dvec3(spot.direction));
  const double cosInner = std::cos(double(spot.innerConeAngle)), cosOuter = std::cos(double(spot.outerConeAngle));
  const CameraMatrices cm = cameraMatrices(camera, scene.bounds, kW, kH);
  Regions r;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const std::optional<glm::dvec3> P = unprojectToPlaneY(cm, x + 0.5, y + 0.5);
      if (!P || std::abs(P->x) > 0.5 * kQuadSize - 0.05 || std::abs(P->z) > 0.5 * kQuadSize - 0.05) continue;
      const glm::dvec3 toP = *P - apex;
      const double d = glm::length(toP), cosAngle = glm::dot(axis, toP / d);
      const glm::u8vec4 s = pixelAt(spotImage, x, y), p = pixelAt(pointImage, x, y);
      const std::string at = fmt::format("pixel ({}, {}), angle {:.4f} rad", x, y, std::acos(cosAngle));
      if (cosAngle > std::cos(spot.innerConeAngle - 0.01)) {
        ++r.inner;  // full intensity: the point light's pixel, which is lit
        if (std::abs(int(s.x) - int(p.x)) > 1 || p.x < 40)
          r.fail(at + fmt::format(": inside the inner cone {} where the point light gives {}", s.x, p.x));
      } else if (cosAngle < std::cos(spot.outerConeAngle + 0.01)) {
        ++r.outside;  // nothing at all
        if (s.x != 0 || s.y != 0 || s.z != 0) r.fail(at + fmt::format(": outside the outer cone, {} not 0", s.x));
      } else {
        ++r.blend;  // glTF: the point light's value x clamp((cos - cos outer) / (cos inner - cos outer), 0, 1)^2
        const double blend = std::clamp((cosAngle - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
        const double nDotL = std::max(glm::dot(kUp, -toP / d), 0.0);
        const glm::dvec3 a(spot.attenuation);
        const double linear = spot.intensity * nDotL / (a.x + a.y * d + a.z * d * d) * blend * blend;
        if (std::abs(int(s.x) - int(display8(linear))) > 2)
          r.fail(at + fmt::format(": between the cones {} where glTF's blend gives {}", s.x, display8(linear)));
      }
    }
  EXPECT_GT(r.inner, 150);
  EXPECT_GT(r.blend, 200);
  EXPECT_GT(r.outside, 200);
  EXPECT_EQ(r.bad, 0) << r.bad << " pixels wrong (" << r.inner << " inside, " << r.blend << " between, "
                      << r.outside << " outside):\n"
                      << r.firstBad;
}

// Every per-pixel technique (vertex evaluates its lights at the vertices: the cone's edge falls
// between them, documented in its README).
INSTANTIATE_TEST_SUITE_P(Techniques, SpotConeTest,
                         ::testing::Values("unified", "normalmap", "tiled", "clustered", "deferred", "visibility",
                                           "visibility-compute", "unified-culled"),
                         [](const auto& info) { return testName(info.param); });

class DirectionalTest : public GpuTest, public ::testing::WithParamInterface<std::string> {};

// Illuminance E from a direction at angle theta to the normal: E cos(theta) on every pixel.
TEST_P(DirectionalTest, UniformOnAFlatFloor) {
  const std::string& t = GetParam();
  const Scene scene = core::makeFlatQuadScene(kQuadSize, 4);
  PointLight sun;
  sun.type = LightType::Directional;
  sun.direction = {0.4f, -1.0f, 0.25f};
  sun.color = {1.0f, 0.8f, 0.5f};
  sun.intensity = 0.6f;
  sun.position = {1e6f, -3.0f, 7.0f};  // unused
  RendererOptions o{.technique = tech(t), .width = kW, .height = kH, .ambient = 0.0f};
  const Image image = render(scene, o, floorCamera(), LightSet({sun}));
  const double cosTheta = glm::dot(kUp, -glm::normalize(glm::dvec3(sun.direction)));
  const glm::u8vec3 expected(display8(sun.intensity * cosTheta * sun.color.r),
                             display8(sun.intensity * cosTheta * sun.color.g),
                             display8(sun.intensity * cosTheta * sun.color.b));
  const CameraMatrices cm = cameraMatrices(floorCamera(), scene.bounds, kW, kH);
  int samples = 0, bad = 0;
  glm::u8vec3 lo(255), hi(0);
  std::string first;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const std::optional<glm::dvec3> P = unprojectToPlaneY(cm, x + 0.5, y + 0.5);
      if (!P || std::abs(P->x) > 0.5 * kQuadSize - 0.05 || std::abs(P->z) > 0.5 * kQuadSize - 0.05) continue;
      ++samples;
      const glm::u8vec3 v(pixelAt(image, x, y));
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(v[c]) - int(expected[c])) > 2 && bad++ < 4)
          first += fmt::format("  pixel ({}, {}): {} where E cos(theta) gives {}\n", x, y, str(v), str(expected));
    }
  EXPECT_GT(samples, int(kW * kH) / 2);
  EXPECT_EQ(bad, 0) << first;
  for (int c = 0; c < 3; ++c) EXPECT_LE(hi[c] - lo[c], 1) << "channel " << c << ": " << str(lo) << " .. " << str(hi);
}

INSTANTIATE_TEST_SUITE_P(Techniques, DirectionalTest, ::testing::ValuesIn(techniqueNames()),
                         [](const auto& info) { return testName(info.param); });

// ---- All three types mixed: culled equals brute force ------------------------------------------

// 300 short point lights, 60 spots (narrow and wide, pointing down at the floor and sideways at
// the walls, with either falloff) and 3 directional lights, on the courtyard.
LightSet mixedLights(const Scene& scene) {
  std::vector<PointLight> v;
  const LightSet points = LightSet::procedural({.count = 300, .seed = 31, .radius = 1.5f, .animate = false},
                                               scene.bounds.min, scene.bounds.max);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (size_t i = 0; i < points.size(); ++i) {
    v.push_back(points[i]);
    if (i % 5 != 0) continue;
    PointLight s;
    s.type = LightType::Spot;
    s.position = glm::mix(scene.bounds.min, scene.bounds.max, glm::vec3(u(rng), 0.2f + 0.6f * u(rng), u(rng)));
    s.direction = i % 2 ? glm::vec3(u(rng) - 0.5f, -1.0f, u(rng) - 0.5f) : glm::vec3(u(rng) - 0.5f, -0.2f, u(rng) - 0.5f);
    s.outerConeAngle = 0.1f + 1.4f * u(rng);
    s.innerConeAngle = s.outerConeAngle * u(rng);
    s.color = glm::vec3(0.4f + 0.6f * u(rng), 0.4f + 0.6f * u(rng), 0.4f + 0.6f * u(rng));
    if (i % 3 == 0) {
      s.falloff = LightFalloff::InverseSquareWindow;
      s.range = 3.0f + 8.0f * u(rng);
      s.intensity = 2.0f;
    } else {
      s.range = 6.0f;
      s.intensity = 0.8f;
    }
    v.push_back(s);
  }
  for (int k = 0; k < 3; ++k) {
    PointLight sun;
    sun.type = LightType::Directional;
    sun.direction = {0.3f * float(k) - 0.3f, -1.0f, 0.2f};
    sun.color = glm::vec3(0.15f, 0.12f, 0.1f) * float(k + 1);
    v.insert(v.begin() + 97 * k, sun);  // anywhere in the order
  }
  return LightSet(v);
}

class MixedTypesTest : public GpuTest {};

TEST_F(MixedTypesTest, EveryCulledTechniqueEqualsBruteForce) {
  const Scene scene = makeCourtyardScene({.textureSize = 64});
  const LightSet lights = mixedLights(scene);
  const LightTypeCounts counts = countLightTypes(lights.lights());
  ASSERT_EQ(counts.directional, 3u);
  ASSERT_EQ(counts.spot, 60u);
  RendererOptions o{.technique = Technique::Unified, .width = 128, .height = 80, .specular = true, .ambient = 0.02f};
  const Image reference = render(scene, o, *scene.camera, lights);
  RendererOptions off = o;  // the same frame without spots and suns must look different
  std::vector<PointLight> pointsOnly;
  for (const PointLight& l : lights.lights())
    if (l.type == LightType::Point) pointsOnly.push_back(l);
  EXPECT_GT(pixelsOver(reference, render(scene, off, *scene.camera, LightSet(pointsOnly)), 8), size_t(128 * 80) / 4)
      << "the spot and directional lights must light much of the view";
  for (const std::string& t : techniqueNames()) {
    if (!techniqueIsCulled(t)) continue;
    o.technique = tech(t);
    EXPECT_TRUE(matchesUnified(t, reference, render(scene, o, *scene.camera, lights)));
  }
}

// Every technique's lighting pipelines are specialized to the kinds the set holds
// (UL_SPEC_LIGHT_KINDS, techniques/kinds_pipeline.h): a renderer that first met point lights of one
// falloff must take the spots, the other falloff and the suns added later to the same set.
TEST_F(MixedTypesTest, ARendererFollowsTheKindsAddedToItsSet) {
  const Scene scene = makeCourtyardScene({.textureSize = 64});
  const LightSet mixed = mixedLights(scene);
  LightSet points;
  for (const PointLight& l : mixed.lights())
    if (l.type == LightType::Point && l.falloff == LightFalloff::Attenuation) points.add(l);
  LightSet grown = points;
  for (const PointLight& l : mixed.lights())
    if (l.type != LightType::Point || l.falloff != LightFalloff::Attenuation) grown.add(l);
  RendererOptions o{.technique = Technique::Unified, .width = 128, .height = 80, .specular = true, .ambient = 0.02f};
  for (const std::string& t : techniqueNames()) {
    o.technique = tech(t);
    const Image fresh = render(scene, o, *scene.camera, grown);  // a renderer that met every kind first
    auto renderer = engine().createRenderer(scene, o);
    renderer->renderFrame(*scene.camera, points, 0.0);
    ASSERT_GT(pixelsOver(fresh, renderer->readback(), 8), size_t(128 * 80) / 4) << t << ": the added kinds must show";
    renderer->renderFrame(*scene.camera, grown, 0.0);
    EXPECT_EQ(pixelsOver(fresh, renderer->readback(), 0), 0u) << t;
  }
}

TEST_F(MixedTypesTest, MoreDirectionalLightsThanTheFrameCarriesAreRefused) {
  const Scene scene = core::makeFlatQuadScene(2.0f, 1);
  std::vector<PointLight> v(kMaxDirectionalLights + 1);
  for (PointLight& l : v) l.type = LightType::Directional;
  auto renderer = engine().createRenderer(scene, {.technique = Technique::Unified, .width = 16, .height = 16});
  try {
    renderer->renderFrame(floorCamera(), LightSet(v), 0.0);
    ADD_FAILURE() << "17 directional lights accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("more than 16 directional lights"), std::string::npos) << e.what();
  }
  v.pop_back();
  renderer->renderFrame(floorCamera(), LightSet(v), 0.0);  // 16 are fine
}

// ---- The cone's culling sphere (CPU) -------------------------------------------------------------

TEST(SpotCullingSphere, HoldsTheWholeConeAndIsTighterThanTheRange) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (float outer : {0.02f, 0.3f, 0.7853f, 0.7854f, 1.0f, 1.3f, 1.5707963f}) {
    PointLight l;
    l.type = LightType::Spot;
    l.position = {1.0f, 2.0f, -3.0f};
    l.direction = {0.3f, -1.0f, 0.6f};
    l.outerConeAngle = outer;
    l.range = 5.0f;
    const glm::vec4 sphere = core::gpuLightSphere(l, l.position, kDefaultLightThreshold);
    const glm::dvec3 centre(sphere), axis = glm::normalize(glm::dvec3(l.direction));
    // Points of the cone: the apex, its rim at the range, and inside it.
    const glm::dvec3 side = glm::normalize(glm::cross(axis, glm::dvec3(1, 0, 0))), other = glm::cross(axis, side);
    double worst = 0.0;
    for (int k = 0; k < 20000; ++k) {
      const double angle = k < 10000 ? double(outer) : double(outer) * std::sqrt(u(rng)), turn = 6.283185307 * u(rng);
      const double d = k % 2 ? double(l.range) : double(l.range) * std::cbrt(u(rng));
      const glm::dvec3 dir = axis * std::cos(angle) + (side * std::cos(turn) + other * std::sin(turn)) * std::sin(angle);
      worst = std::max(worst, glm::length(glm::dvec3(l.position) + dir * d - centre) / double(sphere.w));
    }
    worst = std::max(worst, glm::length(glm::dvec3(l.position) - centre) / double(sphere.w));
    EXPECT_LE(worst, 1.0 + 1e-6) << "outer " << outer << ": a point of the cone lies outside its sphere";
    EXPECT_GE(worst, 1.0 - 1e-3) << "outer " << outer << ": the sphere is larger than the cone needs";
    if (outer <= 0.3f) {
      EXPECT_LT(sphere.w, 0.53f * l.range) << "outer " << outer;
    }
    EXPECT_LE(sphere.w, l.range * 1.000001f);
  }
  PointLight sun;
  sun.type = LightType::Directional;
  const glm::vec4 none = core::gpuLightSphere(sun, glm::vec3(0.0f), kDefaultLightThreshold);
  EXPECT_GE(glm::length(glm::vec3(none)), 1e29f) << "a directional light's sphere must reach no tile";
  EXPECT_EQ(none.w, 0.0f);
}

// ---- The CLI ------------------------------------------------------------------------------------

TEST(LightTypesCli, BannerNamesTheTypesAndBadLightsAreBadInput) {
  ScratchDir dir;
  const fs::path lights = dir / "lights.json", bad = dir / "bad.json";
  writeFile(lights, R"({"lights": [{"position": [0, 2, 0]}, {"position": [1, 2, 0]}, {"position": [2, 2, 0]},
    {"type": "spot", "position": [0, 3, 0], "outerConeAngle": 0.4},
    {"type": "spot", "position": [0, 3, 1], "direction": [0, -1, 1]},
    {"type": "directional", "direction": [0.2, -1, 0], "intensity": 0.3}]})");
  CliResult r = runCli({"render", "--validation", "--size", "32x24", "--frames", "1", "--technique", "tiled",
                        "--lights-file", lights.string(), "--out", (dir / "o.png").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("6 from " + lights.string() + " (3 point, 2 spot, 1 directional)"), std::string::npos) << r.out;
  writeFile(bad, R"({"lights": [{"type": "spot", "innerConeAngle": 0.9, "outerConeAngle": 0.5}]})");
  r = runCli({"render", "--size", "32x24", "--frames", "1", "--lights-file", bad.string(), "--out",
              (dir / "p.png").string()});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find(bad.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cone angles inner 0.9 and outer 0.5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "p.png"));
}

}  // namespace
}  // namespace unilight::test
