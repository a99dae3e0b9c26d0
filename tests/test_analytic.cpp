// Pins the rendered pixels to the C++ twin of the shader equation (reference::shadePoint and
// toDisplay8): a flat quad with a flat normal map, one static light, ambient 0, exposure 1. Each
// sampled pixel's world point is the pixel-centre ray's intersection with the plane y = 0.
#include <fmt/format.h>

#include "core/lighting_reference.h"
#include "core/mesh_builder.h"
#include "gpu_test_util.h"

namespace unilight::test {
namespace {

constexpr int kTolerance = 2;  // out of 255, per channel
constexpr uint32_t kWidth = 128, kHeight = 96;
constexpr float kQuadSize = 4.0f;
constexpr uint32_t kTessellation = 12;  // 13 x 13 vertices: >= 100 of them inside the image

// Looking down at the quad, obliquely; straightDown takes renderer.cpp's other 'up' branch.
Camera analyticCamera(bool straightDown = false) {
  Camera c;
  c.position = straightDown ? glm::vec3(0.2f, 4.0f, 0.1f) : glm::vec3(0.0f, 3.5f, 2.0f);
  c.target = straightDown ? glm::vec3(0.2f, 0.0f, 0.1f) : glm::vec3(0.0f);
  c.fovYDegrees = 60.0f;
  c.nearPlane = 0.1f;
  return c;
}

LightSet oneStaticLight() {
  PointLight l;
  l.position = {0.5f, 0.6f, -0.4f};
  l.color = {1.0f, 0.7f, 0.4f};  // distinct channels
  l.intensity = 0.5f;
  l.attenuation = {0.0f, 1.0f, 0.0f};
  return LightSet({l});  // motion all zero: static
}

// The world normal the per-pixel techniques shade with: the flat normal map's texel (128, 128, 255)
// decodes to a normal tilted by ~0.3 degrees, taken to world space through the quad's tangent frame.
glm::vec3 normalMappedNormal(const Scene& scene) {
  const Vertex& v = scene.vertices.front();
  glm::vec3 texel = glm::vec3(128.0f, 128.0f, 255.0f) / 255.0f;
  glm::vec3 nTangent = reference::decodeNormalTexel(texel, scene.materials[0].normalScale);
  return reference::tangentToWorld(nTangent, glm::normalize(v.normal), v.tangent);
}

struct Mismatch {
  int count = 0;
  int samples = 0;
  std::string firstFew;
  void check(uint32_t x, uint32_t y, glm::u8vec3 expected, glm::u8vec4 actual) {
    ++samples;
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(expected[c]) - int(actual[c])));
    if (worst > kTolerance) {
      if (count < 8)
        firstFew += fmt::format("  pixel ({}, {}): expected {}, got {}\n", x, y, str(expected),
                                str(glm::u8vec3(actual)));
      ++count;
    }
  }
};

struct AnalyticCase {
  std::string technique;
  bool specular;
  bool straightDown = false;
};
void PrintTo(const AnalyticCase& c, std::ostream* os) {
  *os << c.technique << (c.specular ? " with specular" : " diffuse") << (c.straightDown ? ", straight down" : "");
}

class AnalyticTest : public GpuTest, public ::testing::WithParamInterface<AnalyticCase> {};

// unified and normalmap: every pixel centre over the quad (well inside its edges).
TEST_P(AnalyticTest, PerPixelTechniqueMatchesEquation) {
  const AnalyticCase& tc = GetParam();
  const Scene scene = core::makeFlatQuadScene(kQuadSize, kTessellation);
  const Camera camera = analyticCamera(tc.straightDown);
  const LightSet lights = oneStaticLight();
  RendererOptions ro{.technique = tech(tc.technique), .width = kWidth, .height = kHeight,
                     .specular = tc.specular, .ambient = 0.0f, .exposure = 1.0f};
  const Image image = render(scene, ro, camera, lights);
  ASSERT_EQ(image.width, kWidth);

  const Material& m = scene.materials[0];
  ASSERT_EQ(m.shininess, 32.0f);
  ASSERT_EQ(m.specularStrength, 0.25f);
  const glm::vec3 N = normalMappedNormal(scene);
  const CameraMatrices cm = cameraMatrices(camera, scene.bounds, kWidth, kHeight);
  const double inside = 0.5 * kQuadSize - 0.05;  // skip centres within 5 cm of the edges
  Mismatch mismatch;
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kWidth; ++x) {
      auto P = unprojectToPlaneY(cm, x + 0.5, y + 0.5);
      if (!P || std::fabs(P->x) > inside || std::fabs(P->z) > inside) continue;
      const glm::vec3 p(*P);
      const glm::vec3 V = glm::normalize(camera.position - p);
      glm::vec3 linear = reference::shadePoint(p, N, V, glm::vec3(1.0f), lights, 0.0, ro.lightThreshold,
                                               0.0f, tc.specular, m.shininess, m.specularStrength);
      mismatch.check(x, y, reference::toDisplay8(linear, 1.0f), pixelAt(image, x, y));
    }
  EXPECT_GE(mismatch.samples, 100);
  EXPECT_EQ(mismatch.count, 0) << mismatch.count << " of " << mismatch.samples
                               << " pixels differ by more than " << kTolerance << "/255:\n"
                               << mismatch.firstFew;
}

INSTANTIATE_TEST_SUITE_P(Techniques, AnalyticTest,
                         ::testing::Values(AnalyticCase{"unified", false}, AnalyticCase{"normalmap", false},
                                           AnalyticCase{"unified", true}, AnalyticCase{"unified", false, true},
                                           AnalyticCase{"normalmap", false, true}, AnalyticCase{"unified", true, true}),
                         [](const auto& info) {
                           return info.param.technique + (info.param.specular ? "_specular" : "_diffuse") +
                                  (info.param.straightDown ? "_straightDown" : "");
                         });

// vertex: the equation is evaluated at the vertices (vertex normal, no normal map) and the
// rasterizer interpolates. Sampled at the pixel holding each projected vertex; the expected value
// is the vertex values interpolated to that pixel's centre (barycentric in world space, which is
// what perspective-correct interpolation computes), so the half-pixel offset costs no accuracy.
class AnalyticVertexTest : public GpuTest {};

TEST_F(AnalyticVertexTest, VertexTechniqueMatchesEquationAtVertices) {
  const Scene scene = core::makeFlatQuadScene(kQuadSize, kTessellation);
  const Camera camera = analyticCamera();
  const LightSet lights = oneStaticLight();
  RendererOptions ro{.technique = Technique::Vertex, .width = kWidth, .height = kHeight};
  const Image image = render(scene, ro, camera, lights);

  const Material& m = scene.materials[0];
  std::vector<glm::vec3> vertexLinear;
  for (const Vertex& v : scene.vertices) {
    const glm::vec3 V = glm::normalize(camera.position - v.position);
    vertexLinear.push_back(reference::shadePoint(v.position, glm::normalize(v.normal), V, glm::vec3(1.0f),
                                                 lights, 0.0, ro.lightThreshold, 0.0f, false,
                                                 m.shininess, m.specularStrength));
  }
  // The linear colour the rasterizer interpolates at world point p (y = 0), or nullopt off the mesh.
  auto interpolated = [&](glm::dvec3 p) -> std::optional<glm::vec3> {
    for (size_t t = 0; t + 2 < scene.indices.size(); t += 3) {
      const uint32_t i[3] = {scene.indices[t], scene.indices[t + 1], scene.indices[t + 2]};
      glm::dvec2 a(scene.vertices[i[0]].position.x, scene.vertices[i[0]].position.z);
      glm::dvec2 b(scene.vertices[i[1]].position.x, scene.vertices[i[1]].position.z);
      glm::dvec2 c(scene.vertices[i[2]].position.x, scene.vertices[i[2]].position.z);
      glm::dvec2 q(p.x, p.z);
      auto cross2 = [](glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; };
      double area = cross2(b - a, c - a);
      double wb = cross2(q - a, c - a) / area, wc = cross2(b - a, q - a) / area, wa = 1.0 - wb - wc;
      if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
      return glm::vec3(glm::dvec3(vertexLinear[i[0]]) * wa + glm::dvec3(vertexLinear[i[1]]) * wb +
                       glm::dvec3(vertexLinear[i[2]]) * wc);
    }
    return std::nullopt;
  };

  const CameraMatrices cm = cameraMatrices(camera, scene.bounds, kWidth, kHeight);
  Mismatch mismatch;
  for (const Vertex& v : scene.vertices) {
    auto px = projectToPixel(cm, v.position);
    // Skip vertices within a pixel of the image border: their pixel may be half off the image.
    if (!px || px->x < 1.0 || px->y < 1.0 || px->x > kWidth - 1.0 || px->y > kHeight - 1.0) continue;
    // Pixel (i, j) covers [i, i+1) x [j, j+1): the vertex lies in the pixel floor(px).
    const uint32_t x = uint32_t(std::floor(px->x)), y = uint32_t(std::floor(px->y));
    auto P = unprojectToPlaneY(cm, x + 0.5, y + 0.5);
    if (!P) continue;
    auto linear = interpolated(*P);
    if (!linear) continue;  // the pixel centre lies off the quad (a vertex on its edge)
    mismatch.check(x, y, reference::toDisplay8(*linear, 1.0f), pixelAt(image, x, y));
  }
  EXPECT_GE(mismatch.samples, 100);
  EXPECT_EQ(mismatch.count, 0) << mismatch.count << " of " << mismatch.samples
                               << " vertex pixels differ by more than " << kTolerance << "/255:\n"
                               << mismatch.firstFew;
}

}  // namespace
}  // namespace unilight::test
