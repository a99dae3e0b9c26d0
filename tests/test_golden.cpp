// Golden images: every technique renders fixed small views (the built-in courtyard lit, its
// light-count view for the culled techniques, and a few scenes of tests/data) and each image is
// held to a committed PNG in tests/golden/ within the technique's tolerance (kTolerances, and
// tests/golden/README.md). On a mismatch the test writes <case>.actual.png and <case>.diff.png
// next to the test binary and names them. After a reviewed change, `make update-goldens`
// (UNILIGHT_UPDATE_GOLDENS=1) rewrites the PNGs in tests/golden/ instead of comparing.
//
// The goldens were made on Mesa lavapipe; on any other device these tests skip (other hardware
// rounds differently; the per-technique comparisons against unified hold everywhere).
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC  // private copy: the library may carry its own stb_image
#include <stb_image.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "gpu_test_util.h"
#include "unilight/loaders.h"

namespace unilight::test {
namespace {

namespace fs = std::filesystem;

// How far an image may drift from its golden: every pixel's channels within maxDiff, except at
// most outlierFraction of the pixels, which may differ by up to outlierMaxDiff.
struct Tolerance {
  int maxDiff = 0;
  double outlierFraction = 0.0;
  int outlierMaxDiff = 0;
  // Outliers must also show what the golden shows at a neighbouring pixel, within
  // kCoverageTieTolerance (gpu_test_util.h): a coverage tie, not a wrong colour.
  bool outliersFromNeighbours = false;
};

// Exact techniques (the fixed-function raster and the same equation per fragment, lights summed
// in index order): no drift at all. deferred lights from a G-buffer in compute: 1/255 for a change
// in packing or rounding. visibility rebuilds P from the pixel ray (its README): 1/255, and 2/255
// at 0.5% of pixels. visibility-compute adds its own raster, whose coverage ties may pick the
// other surface: 1/255, and at 0.1% of pixels any amount, if the pixel shows what the golden
// shows at a neighbouring pixel. The light-count view is integers: exact.
Tolerance litTolerance(const std::string& technique) {
  static const std::map<std::string, Tolerance> kTolerances = {
      {"deferred", {1, 0.0, 1}},
      {"visibility", {1, 0.005, 2}},
      {"visibility-compute", {1, 0.001, 255, true}},
  };
  auto it = kTolerances.find(technique);
  return it == kTolerances.end() ? Tolerance{} : it->second;
}

constexpr uint32_t kW = 96, kH = 64;

bool updating() {
  const char* v = std::getenv("UNILIGHT_UPDATE_GOLDENS");
  return v && std::string(v) == "1";
}

// PNG -> Image (RGBA8); nullopt if the file is missing or unreadable.
std::optional<Image> loadPng(const fs::path& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.string().c_str(), &w, &h, &channels, 4);
  if (!pixels) return std::nullopt;
  Image image{uint32_t(w), uint32_t(h), std::vector<uint8_t>(pixels, pixels + size_t(w) * h * 4)};
  stbi_image_free(pixels);
  return image;
}

// Black where the images agree (the golden's luminance, dimmed, for orientation), red growing
// with the largest channel difference elsewhere.
Image diffImage(const Image& golden, const Image& actual) {
  Image d{golden.width, golden.height, std::vector<uint8_t>(golden.rgba.size(), 255)};
  for (size_t p = 0; p < size_t(golden.width) * golden.height; ++p) {
    int worst = 0, luma = 0;
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(int(golden.rgba[p * 4 + c]) - int(actual.rgba[p * 4 + c])));
      luma += golden.rgba[p * 4 + c];
    }
    const uint8_t dim = uint8_t(luma / 12);
    d.rgba[p * 4 + 0] = worst ? uint8_t(std::min(255, 96 + 16 * worst)) : dim;
    d.rgba[p * 4 + 1] = worst ? 0 : dim;
    d.rgba[p * 4 + 2] = worst ? 0 : dim;
  }
  return d;
}

// Compares `actual` with tests/golden/<name>.png, or rewrites the golden when updating.
void expectMatchesGolden(const std::string& name, const Image& actual, Tolerance tol) {
  const fs::path goldenPath = fs::path(UNILIGHT_GOLDEN_DIR) / (name + ".png");
  if (updating()) {
    writePng(actual, goldenPath.string());
    std::printf("updated %s\n", goldenPath.string().c_str());
    return;
  }
  const std::optional<Image> golden = loadPng(goldenPath);
  ASSERT_TRUE(golden) << "no golden image " << goldenPath << " (make update-goldens writes it)";
  ASSERT_EQ(golden->width, actual.width) << goldenPath;
  ASSERT_EQ(golden->height, actual.height) << goldenPath;

  uint32_t wx = 0, wy = 0;
  const int worst = maxChannelDifference(*golden, actual, &wx, &wy);
  const size_t pixels = size_t(actual.width) * actual.height;
  const size_t outliers = pixelsOver(*golden, actual, tol.maxDiff);
  const size_t allowedOutliers = size_t(tol.outlierFraction * double(pixels));
  uint32_t nx = 0, ny = 0;
  const int neighbourhood = tol.outliersFromNeighbours ? worstNeighbourhoodDifference(*golden, actual, &nx, &ny) : 0;
  const bool ok = outliers <= allowedOutliers && worst <= std::max(tol.maxDiff, tol.outlierMaxDiff) &&
                  neighbourhood <= kCoverageTieTolerance;
  if (ok) return;
  const fs::path actualPath = fs::absolute(name + ".actual.png"), diffPath = fs::absolute(name + ".diff.png");
  writePng(actual, actualPath.string());
  writePng(diffImage(*golden, actual), diffPath.string());
  ADD_FAILURE() << fmt::format(
      "{} differs from its golden {}: up to {}/255 (at {}, {}: golden {}, actual {}); {} of {} pixels over {}/255 "
      "(allowed {}, up to {}/255); worst pixel against the golden's 3x3 neighbourhood {}/255 at ({}, {})\n"
      "  actual: {}\n  diff:   {}\n  (after a reviewed change: make update-goldens)",
      name, goldenPath.string(), worst, wx, wy, str(glm::u8vec3(pixelAt(*golden, wx, wy))),
      str(glm::u8vec3(pixelAt(actual, wx, wy))), outliers, pixels, tol.maxDiff, allowedOutliers,
      tol.outlierMaxDiff, neighbourhood, nx, ny, actualPath.string(), diffPath.string());
}

class GoldenTest : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    const DeviceInfo& d = engine().device();
    if (d.name.find("llvmpipe") == std::string::npos)
      GTEST_SKIP() << "the goldens were made on Mesa lavapipe (llvmpipe); this device is " << d.name;
  }
};

const Scene& courtyard() {
  static const Scene scene = makeCourtyardScene({.textureSize = 64});
  return scene;
}

// 48 animated lights of 4 m range (the cut-off shows as disc edges), seen at t = 1/60 s: the
// second frame, after the first frame's upload. Specular and a little ambient are on.
LightSet courtyardLights() {
  return LightSet::procedural({.count = 48, .seed = 3, .radius = 4.0f}, courtyard().bounds.min,
                              courtyard().bounds.max);
}
RendererOptions courtyardOptions(const std::string& technique, ViewMode view) {
  return {.technique = tech(technique), .width = kW, .height = kH, .specular = true, .ambient = 0.05f, .view = view};
}

class GoldenCourtyard : public GoldenTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(GoldenCourtyard, Lit) {
  const std::string& t = GetParam();
  const Image image = render(courtyard(), courtyardOptions(t, ViewMode::Lit), *courtyard().camera,
                             courtyardLights(), /*frames=*/2);
  expectMatchesGolden("courtyard-" + t + "-lit", image, litTolerance(t));
}

INSTANTIATE_TEST_SUITE_P(AllTechniques, GoldenCourtyard, ::testing::ValuesIn(techniqueNames()),
                         [](const auto& info) { return testName(info.param); });

// The light-count view (heat map and legend) of every culled technique.
class GoldenLightCount : public GoldenTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(GoldenLightCount, Courtyard) {
  const std::string& t = GetParam();
  const Image image = render(courtyard(), courtyardOptions(t, ViewMode::LightCount), *courtyard().camera,
                             courtyardLights(), /*frames=*/2);
  expectMatchesGolden("courtyard-" + t + "-light-count", image, Tolerance{});
}

std::vector<std::string> culledTechniques() {
  std::vector<std::string> out;
  for (const std::string& n : techniqueNames())
    if (techniqueIsCulled(n)) out.push_back(n);
  return out;
}

INSTANTIATE_TEST_SUITE_P(CulledTechniques, GoldenLightCount, ::testing::ValuesIn(culledTechniques()),
                         [](const auto& info) { return testName(info.param); });

// Scenes of tests/data, a technique or two each.
struct SceneCase {
  std::string name;  // golden file prefix
  std::string technique;
};
void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.name << " " << c.technique; }

class GoldenScene : public GoldenTest, public ::testing::WithParamInterface<SceneCase> {};

TEST_P(GoldenScene, Lit) {
  const SceneCase& c = GetParam();
  // UNILIGHT_ASSETS_DIR in the environment overrides the built path (a copied build: tests/device/).
  const fs::path data(std::getenv("UNILIGHT_ASSETS_DIR") ? std::getenv("UNILIGHT_ASSETS_DIR") : UNILIGHT_ASSETS_DIR);
  Scene scene;
  Camera camera;
  std::vector<PointLight> v;
  if (c.name == "avocado") {
    // Avocado: ~0.07 m, framed by its bounds, a key, fill and rim light (as test_scenes.cpp).
    scene = loadGltfScene((data / "avocado/Avocado.gltf").string());
    camera = frameBounds(scene.bounds);
    const glm::vec3 centre = scene.bounds.center();
    const float size = glm::length(scene.bounds.extent());
    for (auto [offset, intensity] : {std::pair{glm::vec3(-0.8f, 0.6f, 1.2f), 0.12f},
                                     {glm::vec3(1.2f, 0.1f, 0.8f), 0.06f},
                                     {glm::vec3(0.3f, 1.0f, -1.2f), 0.06f}}) {
      PointLight l;
      l.position = centre + offset * size;
      l.intensity = intensity;
      l.range = 20.0f * size;
      v.push_back(l);
    }
  } else {
    // NormalTangentTest seen face on, one light up and to the left, grazing the plates.
    scene = loadGltfScene((data / "normal-tangent-test/NormalTangentTest.glb").string());
    const glm::vec3 centre = scene.bounds.center(), e = scene.bounds.extent();
    camera.target = centre;
    camera.position = centre + glm::vec3(0.0f, 0.0f, 2.0f);
    PointLight l;
    l.position = centre + glm::vec3(-1.2f * e.x, 0.8f * e.y, 0.3f * e.x);
    l.intensity = 3.0f;
    l.range = 100.0f;
    v.push_back(l);
  }
  const RendererOptions options{.technique = tech(c.technique), .width = kW, .height = kH, .specular = true,
                                .ambient = 0.05f};
  const Image image = render(scene, options, camera, LightSet(v));
  expectMatchesGolden(c.name + "-" + c.technique + "-lit", image, litTolerance(c.technique));
}

INSTANTIATE_TEST_SUITE_P(TestData, GoldenScene,
                         ::testing::Values(SceneCase{"avocado", "unified"}, SceneCase{"avocado", "deferred"},
                                           SceneCase{"normal-tangent-test", "normalmap"},
                                           SceneCase{"normal-tangent-test", "tiled"}),
                         [](const auto& info) { return testName(info.param.name + "_" + info.param.technique); });

// The comparison itself can fail: a one-pixel change in an exact technique's image is reported,
// and so is a change past visibility-compute's outlier allowance.
TEST(GoldenCompare, ChangesPastTheToleranceAreReported) {
  Image a{kW, kH, std::vector<uint8_t>(size_t(kW) * kH * 4, 100)};
  Image b = a;
  EXPECT_EQ(maxChannelDifference(a, b), 0);
  b.rgba[4 * 10 + 1] = 101;
  EXPECT_EQ(pixelsOver(a, b, Tolerance{}.maxDiff), 1u);
  const Tolerance vc = litTolerance("visibility-compute");
  const size_t allowed = size_t(vc.outlierFraction * kW * kH);
  ASSERT_GT(allowed, 0u);
  for (size_t p = 0; p <= allowed; ++p) b.rgba[4 * p] = 200;
  EXPECT_GT(pixelsOver(a, b, vc.maxDiff), allowed);
  const Image d = diffImage(a, b);
  EXPECT_GT(d.rgba[0], 96);
  EXPECT_EQ(d.rgba[4 * (allowed + 5)], uint8_t(300 / 12));
}

}  // namespace
}  // namespace unilight::test
