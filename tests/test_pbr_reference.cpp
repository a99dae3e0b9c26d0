// An independent reference for --shading pbr: the glTF 2.0 metallic-roughness BRDF written here by
// hand from the specification (Appendix B: Lambert diffuse, Schlick Fresnel, GGX distribution) with
// the height-correlated Smith visibility (Heitz 2014, as the Khronos glTF Sample Viewer's V_GGX),
// in double precision, in a file that includes no shader header (neither brdf.h nor
// point_light.h). Every technique that shades per pixel is held to it per pixel within 2/255, and
// the PSNR of each image is printed.
//
// Scenes: an 8 m plane (normal +y) and a sphere of 1 m radius made of 64 x 32 quads, each under
// one point light with inverse-square falloff (A2 = 1). The sphere's reference traces the pixel's
// ray against the very triangles the GPU draws and interpolates their vertex normals as the
// rasterizer does, so the mesh's facets are in the reference too. Pixels next to a silhouette are
// left out (which triangle covers them depends on the last bit of the edge function).
// Materials: the normal map switched off (normalScale 0); metallic, roughness, emissive and
// occlusion given as factors, with the textures white (test_materials.cpp covers the textures).
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/mesh_builder.h"
#include "gpu_test_util.h"  // the validation fixture and pixel access only: no camera matrices used
#include "independent_camera.h"

namespace unilight::test {
namespace {

constexpr uint32_t kW = 96, kH = 72;
constexpr int kTolerance = 2;  // out of 255, per channel
constexpr int kNormalmapCurvedTolerance = 4;
constexpr double kPi = 3.14159265358979323846;

using dvec3 = glm::dvec3;
double dot3(dvec3 a, dvec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
dvec3 unit(dvec3 v) { return v / std::sqrt(dot3(v, v)); }

// ---- The glTF 2.0 metallic-roughness BRDF, by hand ---------------------------------------------

struct PbrMaterial {
  dvec3 baseColor{0.8, 0.55, 0.35};
  double metallic = 0.0, roughness = 0.5;
  dvec3 emissive{0.0};
  double occlusion = 1.0;  // what the occlusion map gives (1 + strength (texel - 1))
};

struct ReferenceLight {
  dvec3 position;
  dvec3 colour;  // colour x intensity, falling off as 1 / d^2
};

struct ReferenceFrame {
  PbrMaterial material;
  ReferenceLight light;
  double ambient = 0.0;
};

// Linear radiance towards the eye from the point P (unit normal N).
dvec3 pbrColour(const ReferenceFrame& f, dvec3 P, dvec3 N, dvec3 eye) {
  const PbrMaterial& m = f.material;
  const dvec3 V = unit(eye - P);
  const dvec3 toLight = f.light.position - P;
  const double d2 = dot3(toLight, toLight);
  const dvec3 L = toLight / std::sqrt(d2);
  const dvec3 E = f.light.colour / d2;
  // The engine's smallest roughness is 0.045 (a GGX lobe of roughness 0 is a Dirac); these
  // materials stay above it.
  const double alpha = m.roughness * m.roughness, a2 = alpha * alpha;
  const dvec3 cDiff = m.baseColor * (1.0 - m.metallic);
  const dvec3 f0 = dvec3(0.04) * (1.0 - m.metallic) + m.baseColor * m.metallic;
  dvec3 colour = m.baseColor * (f.ambient * m.occlusion) + m.emissive;  // ambient x base colour x occlusion
  const double nDotL = dot3(N, L);
  if (nDotL <= 0.0) return colour;
  const double nDotV = std::max(dot3(N, V), 0.0);
  const dvec3 H = unit(L + V);
  const double nDotH = std::max(dot3(N, H), 0.0), vDotH = std::max(dot3(V, H), 0.0);
  const dvec3 F = f0 + (dvec3(1.0) - f0) * std::pow(1.0 - vDotH, 5.0);
  const double D = a2 / (kPi * std::pow(nDotH * nDotH * (a2 - 1.0) + 1.0, 2.0));
  const double vis = 0.5 / (nDotL * std::sqrt(nDotV * nDotV * (1.0 - a2) + a2) +
                            nDotV * std::sqrt(nDotL * nDotL * (1.0 - a2) + a2));
  const dvec3 fDiffuse = (dvec3(1.0) - F) * cDiff / kPi;
  const dvec3 fSpecular = F * (D * vis);
  return colour + (fDiffuse + fSpecular) * E * nDotL;
}

double srgbDecode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

double srgbEncode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

// ---- Scenes ----------------------------------------------------------------------------------

void applyMaterial(Scene& scene, const PbrMaterial& p) {
  Material& m = scene.materials.at(0);
  m.baseColorFactor = glm::vec4(glm::vec3(p.baseColor), 1.0f);
  m.normalScale = 0.0f;  // the flat normal map's texel decodes to exactly the surface normal
  m.metallicFactor = float(p.metallic);
  m.roughnessFactor = float(p.roughness);
  m.emissiveFactor = glm::vec3(p.emissive);
}

constexpr uint32_t kSphereSlices = 64, kSphereStacks = 32;
constexpr double kSphereRadius = 1.0;
const dvec3 kSphereCentre(0.0, 1.0, 0.0);

// A UV sphere: (slices + 1) x (stacks + 1) vertices with exact unit normals, counter-clockwise
// seen from outside.
Scene sphereScene() {
  Scene scene;
  scene.name = "pbr sphere";
  core::addDefaultTexturesAndMaterial(scene);
  for (uint32_t j = 0; j <= kSphereStacks; ++j)
    for (uint32_t i = 0; i <= kSphereSlices; ++i) {
      const double theta = kPi * j / kSphereStacks, phi = 2.0 * kPi * i / kSphereSlices;
      const dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
      const dvec3 t(-std::sin(phi), 0.0, -std::cos(phi));
      Vertex v;
      v.position = glm::vec3(kSphereCentre + n * kSphereRadius);
      v.normal = glm::vec3(n);
      v.tangent = glm::vec4(glm::vec3(t), 1.0f);
      v.uv = glm::vec2(float(i) / kSphereSlices, float(j) / kSphereStacks);
      scene.vertices.push_back(v);
    }
  DrawChunk chunk;
  for (uint32_t j = 0; j < kSphereStacks; ++j)
    for (uint32_t i = 0; i < kSphereSlices; ++i) {
      const uint32_t a = j * (kSphereSlices + 1) + i, b = a + 1, c = a + kSphereSlices + 1, d = c + 1;
      if (j > 0) scene.indices.insert(scene.indices.end(), {a, c, b});
      if (j + 1 < kSphereStacks) scene.indices.insert(scene.indices.end(), {b, c, d});
    }
  chunk.indexCount = uint32_t(scene.indices.size());
  for (const Vertex& v : scene.vertices) chunk.bounds.extend(v.position);
  scene.draws.push_back(chunk);
  core::finishScene(scene);
  return scene;
}

// The nearest triangle hit by a ray and its interpolated, normalized vertex normal.
struct Hit {
  double t = 1e300;
  dvec3 P, N;
};
std::optional<Hit> traceMesh(const Scene& scene, dvec3 origin, dvec3 dir) {
  std::optional<Hit> best;
  for (size_t k = 0; k + 2 < scene.indices.size(); k += 3) {
    const Vertex &v0 = scene.vertices[scene.indices[k]], &v1 = scene.vertices[scene.indices[k + 1]],
                 &v2 = scene.vertices[scene.indices[k + 2]];
    const dvec3 p0(v0.position), e1 = dvec3(v1.position) - p0, e2 = dvec3(v2.position) - p0;
    const dvec3 pv = glm::cross(dir, e2);
    const double det = dot3(e1, pv);
    if (std::fabs(det) < 1e-14) continue;
    const dvec3 tv = origin - p0;
    const double u = dot3(tv, pv) / det;
    const dvec3 qv = glm::cross(tv, e1);
    const double v = dot3(dir, qv) / det, t = dot3(e2, qv) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0 || t <= 0.0 || (best && t >= best->t)) continue;
    Hit h;
    h.t = t;
    h.P = origin + dir * t;
    h.N = unit(dvec3(v0.normal) * (1.0 - u - v) + dvec3(v1.normal) * u + dvec3(v2.normal) * v);
    best = h;
  }
  return best;
}

Camera planeCamera() {
  Camera c;
  c.position = {0.4f, 3.2f, 3.6f};
  c.target = {-0.2f, 0.0f, -0.5f};
  c.nearPlane = 0.1f;
  return c;
}

Camera sphereCamera() {
  Camera c;
  c.position = {0.6f, 1.9f, 3.4f};
  c.target = {0.0f, 1.0f, 0.0f};
  c.fovYDegrees = 45.0f;
  c.nearPlane = 0.1f;
  return c;
}

LightSet toLightSet(const ReferenceLight& r) {
  PointLight l;
  l.position = glm::vec3(r.position);
  const double peak = std::max({r.colour.x, r.colour.y, r.colour.z});
  l.color = glm::vec3(r.colour / peak);
  l.intensity = float(peak);
  l.attenuation = glm::vec3(0.0f, 0.0f, 1.0f);
  l.range = 1000.0f;
  return LightSet(std::vector<PointLight>{l});
}

// The expected linear colour of each pixel (nullopt: not checked).
using Expected = std::vector<std::optional<dvec3>>;

Expected expectPlane(const ReferenceFrame& f, const Camera& camera) {
  const IndependentCamera cam(camera, kW, kH);
  Expected e(size_t(kW) * kH);
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const std::optional<dvec3> P = cam.pixelOnPlane(x, y, dvec3(0, 1, 0), 0.0);
      if (!P || std::fabs(P->x) > 3.95 || std::fabs(P->z) > 3.95) continue;
      e[size_t(y) * kW + x] = pbrColour(f, *P, dvec3(0, 1, 0), cam.eye());
    }
  return e;
}

// The sphere seen by sphereCamera(): traced once (28 M ray-triangle tests), shared by every case.
const std::vector<std::optional<Hit>>& sphereHits(const Scene& scene, const IndependentCamera& cam) {
  static const std::vector<std::optional<Hit>> hits = [&] {
    std::vector<std::optional<Hit>> h(size_t(kW) * kH);
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) h[size_t(y) * kW + x] = traceMesh(scene, cam.eye(), cam.rayThrough(x + 0.5, y + 0.5));
    return h;
  }();
  return hits;
}

Expected expectSphere(const ReferenceFrame& f, const Scene& scene, const Camera& camera) {
  const IndependentCamera cam(camera, kW, kH);
  const std::vector<std::optional<Hit>>& hits = sphereHits(scene, cam);
  Expected e(hits.size());
  for (uint32_t y = 1; y + 1 < kH; ++y)
    for (uint32_t x = 1; x + 1 < kW; ++x) {
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior &= hits[size_t(int(y) + dy) * kW + size_t(int(x) + dx)].has_value();
      if (interior) e[size_t(y) * kW + x] = pbrColour(f, hits[size_t(y) * kW + x]->P, hits[size_t(y) * kW + x]->N, cam.eye());
    }
  return e;
}

struct Check {
  int channels = 0, midRange = 0, failures = 0;
  double squaredError = 0.0;
  std::string firstFailures;
  double psnr() const {
    const double mse = squaredError / std::max(channels, 1);
    return mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
  }
};

Check checkImage(const Image& image, const Expected& expected, int tolerance) {
  Check check;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const std::optional<dvec3>& linear = expected[size_t(y) * kW + x];
      if (!linear) continue;
      const glm::u8vec4 actual = pixelAt(image, x, y);
      for (int c = 0; c < 3; ++c) {
        const double e = srgbEncode((*linear)[c]) * 255.0;
        if (e > 254.0) continue;  // clipped: says nothing of the BRDF
        ++check.channels;
        check.midRange += e >= 40.0 && e <= 215.0;
        const double error = e - double(actual[c]);
        check.squaredError += error * error;
        if (std::fabs(error) <= tolerance + 0.5) continue;
        if (check.failures++ < 8)
          check.firstFailures += fmt::format("  pixel ({}, {}) channel {}: expected {:.2f}, got {}\n", x, y, "rgb"[c],
                                             e, int(actual[c]));
      }
    }
  return check;
}

class PbrReferenceTest : public GpuTest, public ::testing::WithParamInterface<std::string> {
 protected:
  void expectMatches(const Scene& scene, const Camera& camera, const std::vector<std::pair<std::string, ReferenceFrame>>& frames,
                     bool sphere, int minMidRange) {
    for (const auto& [name, frame] : frames) {
      SCOPED_TRACE(name);
      Scene s = scene;
      applyMaterial(s, frame.material);
      const RendererOptions options{.technique = tech(GetParam()), .width = kW, .height = kH,
                                    .shading = Shading::Pbr, .ambient = float(frame.ambient)};
      auto renderer = engine().createRenderer(s, options);
      ASSERT_EQ(renderer->shading(), Shading::Pbr);
      renderer->renderFrame(camera, toLightSet(frame.light), 0.0);
      const Expected expected = sphere ? expectSphere(frame, s, camera) : expectPlane(frame, camera);
      // normalmap interpolates each light's vector in the vertices' tangent frames: exact on a
      // plane, an approximation where the frame turns across a triangle (a sharp highlight on the
      // sphere is 3/255 off); its README says so.
      const int tolerance = sphere && GetParam() == "normalmap" ? kNormalmapCurvedTolerance : kTolerance;
      const Check check = checkImage(renderer->readback(), expected, tolerance);
      std::cout << fmt::format("[ pbr      ] {} {} {}: PSNR {:.1f} dB over {} channels, {} off by more than {}/255\n",
                               GetParam(), sphere ? "sphere" : "plane", name, check.psnr(), check.channels,
                               check.failures, tolerance);
      EXPECT_GE(check.midRange, minMidRange) << "too few mid-range pixels to say anything";
      EXPECT_EQ(check.failures, 0) << check.firstFailures;
    }
  }
};

std::vector<std::pair<std::string, ReferenceFrame>> materialCases(dvec3 lightPosition, double intensity) {
  auto frame = [&](double metallic, double roughness) {
    ReferenceFrame f;
    f.material.metallic = metallic;
    f.material.roughness = roughness;
    f.light = {lightPosition, dvec3(1.0, 0.9, 0.75) * intensity};
    return f;
  };
  ReferenceFrame glowing = frame(0.2, 0.7);
  glowing.material.emissive = {0.05, 0.1, 0.02};
  glowing.ambient = 0.05;
  return {{"rough dielectric (m 0, r 0.8)", frame(0.0, 0.8)},
          {"glossy dielectric (m 0, r 0.3)", frame(0.0, 0.3)},
          {"rough metal (m 1, r 0.6)", frame(1.0, 0.6)},
          {"glossy metal (m 1, r 0.25)", frame(1.0, 0.25)},
          {"half metal (m 0.5, r 0.45)", frame(0.5, 0.45)},
          {"emissive + ambient", glowing}};
}

TEST_P(PbrReferenceTest, Plane) {
  expectMatches(core::makeFlatQuadScene(8.0f, 8), planeCamera(), materialCases({0.3, 1.1, -0.4}, 5.0), false, 150);
}

TEST_P(PbrReferenceTest, Sphere) {
  expectMatches(sphereScene(), sphereCamera(), materialCases({1.6, 2.8, 2.2}, 14.0), true, 150);
}

// The material's maps (glTF 2.0 section 3.9): metallic in the metallic-roughness map's blue
// channel and roughness in its green, each times its factor; occlusion 1 + strength (r - 1) on the
// ambient term; the emissive map as sRGB colour times emissiveFactor. One texel each, so every
// pixel reads the same values: the image must be the reference's for those values, and not the
// one the factors alone would give.
TEST_P(PbrReferenceTest, MaterialTextures) {
  Scene scene = core::makeFlatQuadScene(8.0f, 8);
  auto addTexel = [&](glm::u8vec4 texel, bool srgb) {
    scene.textures.push_back(core::solidTexture(texel, srgb));
    return uint32_t(scene.textures.size() - 1);
  };
  const glm::u8vec4 orm(0, 77, 204, 255), occlusionTexel(64, 0, 0, 255), emissiveTexel(128, 64, 255, 255);
  ReferenceFrame f;
  f.ambient = 0.1;
  f.light = {{0.3, 1.1, -0.4}, dvec3(1.0, 0.9, 0.75) * 5.0};
  f.material.metallic = 0.9;  // factors
  f.material.roughness = 1.0;
  applyMaterial(scene, f.material);
  Material& m = scene.materials[0];
  m.metallicRoughnessTexture = addTexel(orm, false);
  m.occlusionTexture = addTexel(occlusionTexel, false);
  m.occlusionStrength = 0.8f;
  m.emissiveTexture = addTexel(emissiveTexel, true);
  m.emissiveFactor = glm::vec3(0.1f, 0.2f, 0.05f);
  ReferenceFrame textured = f;
  textured.material.metallic = 0.9 * 204.0 / 255.0;
  textured.material.roughness = 77.0 / 255.0;
  textured.material.occlusion = 1.0 + 0.8 * (64.0 / 255.0 - 1.0);
  textured.material.emissive = dvec3(0.1 * srgbDecode(128.0 / 255.0), 0.2 * srgbDecode(64.0 / 255.0), 0.05);

  const Camera camera = planeCamera();
  const RendererOptions options{.technique = tech(GetParam()), .width = kW, .height = kH, .shading = Shading::Pbr,
                                .ambient = float(f.ambient)};
  auto renderer = engine().createRenderer(scene, options);
  renderer->renderFrame(camera, toLightSet(f.light), 0.0);
  const Image image = renderer->readback();
  const Expected expected = expectPlane(textured, camera);
  const Check check = checkImage(image, expected, kTolerance);
  std::cout << fmt::format("[ pbr      ] {} textured plane: PSNR {:.1f} dB over {} channels\n", GetParam(), check.psnr(),
                           check.channels);
  EXPECT_GE(check.midRange, 150);
  EXPECT_EQ(check.failures, 0) << check.firstFailures;
  // The maps matter: the factors alone would be far from this image.
  const Check untextured = checkImage(image, expectPlane(f, camera), kTolerance);
  EXPECT_GT(untextured.failures, untextured.channels / 2);
}

// The hand-written reference against values worked out by hand: a white rough dielectric lit
// head-on and seen head-on.
TEST(PbrReferenceEquation, HandWorkedValues) {
  ReferenceFrame f;
  f.material.baseColor = dvec3(1.0);
  f.material.roughness = 1.0;  // alpha 1: D = 1/pi, Vis = 0.5 / (2 NdotL NdotV) = 0.25 at normal incidence
  f.light = {dvec3(0, 1, 0), dvec3(1.0)};
  const dvec3 c = pbrColour(f, dvec3(0.0), dvec3(0, 1, 0), dvec3(0, 5, 0));
  // F = 0.04 at normal incidence: diffuse 0.96 / pi, specular 0.04 x (1 / pi) x 0.25.
  EXPECT_NEAR(c.x, 0.96 / kPi + 0.04 * 0.25 / kPi, 1e-12);
  f.light.position = dvec3(0, -1, 0);  // under the surface: nothing
  EXPECT_EQ(pbrColour(f, dvec3(0.0), dvec3(0, 1, 0), dvec3(0, 5, 0)).x, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Techniques, PbrReferenceTest,
                         ::testing::Values("unified", "tiled", "clustered", "unified-culled", "deferred", "visibility",
                                           "visibility-compute", "normalmap"),
                         [](const auto& info) { return testName(info.param); });

}  // namespace
}  // namespace unilight::test
