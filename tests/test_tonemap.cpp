// The display transform: each tone curve holds its source's values (worked out in double from the
// published formulas, independently of shaders/common/tonemap.h), maps 0 to 0 and never decreases;
// the resolve pass writes what the C++ twin of the curves computes from the same HDR pixels; its
// sRGB encoding (a table, no pow) gives the formula's exact 8-bit code for every float, on the CPU
// and in the resolve; and auto exposure's GPU log-average equals a CPU average of the same HDR image.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/tonemap_reference.h"
#include "gpu_test_util.h"
#include "techniques/display_pass.h"
#include "techniques/renderer.h"
#include "techniques/testing.h"

namespace unilight::test {
namespace {

using reference::applyToneMap;
constexpr ToneMap kCurves[] = {ToneMap::None, ToneMap::Aces, ToneMap::PbrNeutral, ToneMap::AgX};

glm::vec3 curve(ToneMap t, glm::vec3 c) { return applyToneMap(c, reference::toneMapMode(t)); }

void expectNear3(glm::vec3 got, glm::vec3 want, float tolerance, const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tolerance) << what << " channel " << i;
}

TEST(ToneCurves, HoldTheirSourcesValues) {
  // ACES filmic (Narkowicz 2015): (x (2.51 x + 0.03)) / (x (2.43 x + 0.59) + 0.14), clamped.
  for (auto [x, y] : {std::pair{0.18f, 0.2668989f}, {0.5f, 0.6163070f}, {1.0f, 0.8037975f}, {4.0f, 0.9734171f},
                      {100.0f, 1.0f}})
    expectNear3(curve(ToneMap::Aces, glm::vec3(x)), glm::vec3(y), 2e-6f, fmt::format("aces({})", x));
  // Khronos PBR Neutral: identity less the 0.04 offset below 0.76, the shoulder above, hue kept.
  expectNear3(curve(ToneMap::PbrNeutral, glm::vec3(0.04f)), glm::vec3(0.01f), 1e-6f, "neutral(0.04)");
  expectNear3(curve(ToneMap::PbrNeutral, glm::vec3(0.5f)), glm::vec3(0.46f), 1e-6f, "neutral(0.5)");
  expectNear3(curve(ToneMap::PbrNeutral, glm::vec3(2.0f)), glm::vec3(0.96f), 1e-6f, "neutral(2)");
  expectNear3(curve(ToneMap::PbrNeutral, glm::vec3(2.0f, 1.0f, 0.5f)), glm::vec3(0.96f, 0.5340905f, 0.3211358f),
              2e-6f, "neutral(2, 1, 0.5)");
  expectNear3(curve(ToneMap::PbrNeutral, glm::vec3(20.0f)), glm::vec3(0.9970370f), 2e-6f, "neutral(20)");
  // AgX as three.js has it: mid grey 0.18 goes to ~0.2145 linear (~0.5 once sRGB-encoded).
  expectNear3(curve(ToneMap::AgX, glm::vec3(0.18f)), glm::vec3(0.2145486f, 0.2145024f, 0.2144992f), 2e-5f, "agx(0.18)");
  expectNear3(curve(ToneMap::AgX, glm::vec3(1.0f)), glm::vec3(0.5902294f, 0.5901361f, 0.5901023f), 2e-5f, "agx(1)");
  expectNear3(curve(ToneMap::AgX, glm::vec3(4.0f, 2.0f, 1.0f)), glm::vec3(0.8833786f, 0.7449356f, 0.6327651f), 2e-5f,
              "agx(4, 2, 1)");
  expectNear3(curve(ToneMap::AgX, glm::vec3(16.0f)), glm::vec3(0.9952121f, 0.9950985f, 0.9950094f), 2e-5f, "agx(16)");
  // none: unchanged (the sRGB encoding clamps).
  expectNear3(curve(ToneMap::None, glm::vec3(3.0f, 0.5f, 0.0f)), glm::vec3(3.0f, 0.5f, 0.0f), 0.0f, "none");
}

TEST(ToneCurves, MapZeroToZeroStayInRangeAndNeverDecrease) {
  for (ToneMap t : kCurves) {
    SCOPED_TRACE(toneMapName(t));
    EXPECT_EQ(curve(t, glm::vec3(0.0f)), glm::vec3(0.0f));
    for (glm::vec3 tint : {glm::vec3(1.0f), glm::vec3(1.0f, 0.6f, 0.2f), glm::vec3(0.1f, 0.3f, 1.0f)}) {
      glm::vec3 last(0.0f);
      for (int i = 1; i <= 4000; ++i) {
        const float x = std::pow(2.0f, -12.0f + float(i) * 0.005f);  // 2^-12 .. 2^8
        const glm::vec3 y = curve(t, tint * x);
        // Every channel of grey, and of any tint for the per-channel curves; AgX and Neutral mix
        // channels (AgX's outset matrix, Neutral's desaturation), so a tint keeps its luminance rising.
        const bool perChannel = tint == glm::vec3(1.0f) || t == ToneMap::None || t == ToneMap::Aces;
        for (int c = 0; c < 3; ++c) {
          if (perChannel) ASSERT_GE(y[c], last[c] - 1e-6f) << "decreases at " << x << " channel " << c;
          if (t != ToneMap::None) ASSERT_LE(y[c], 1.0f);
        }
        if (!perChannel) ASSERT_GE(reference::luminance709(y), reference::luminance709(last) - 1e-6f) << "at " << x;
        last = y;
      }
      if (t != ToneMap::None) EXPECT_GT(glm::max(last.r, glm::max(last.g, last.b)), 0.99f) << "bright input does not reach white";
    }
  }
}

TEST(ToneCurves, NamesRoundTrip) {
  for (ToneMap t : kCurves) EXPECT_EQ(parseToneMap(toneMapName(t)), t);
  EXPECT_FALSE(parseToneMap("filmic").has_value());
}

// The sRGB transfer function in double, written here from IEC 61966-2-1 as point_light.h states
// it (linearToSrgb), and the 8-bit code it rounds to: what the resolve's table must give exactly.
double srgbDouble(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
int exactCode(float c) { return int(std::floor(255.0 * srgbDouble(double(c)) + 0.5)); }

// The table's encoding of c, as resolve.comp computes it (tonemap.h's functions, compiled as C++).
int tableCode(float c) {
  const std::vector<uint32_t>& table = techniques::srgbEncodeTable();
  const uint32_t bucket = reference::srgbTableBucket(c);
  return int(reference::srgb8FromTable(c, bucket, table.at(bucket)));
}

// The thresholds are where the formula's code steps, to the float; and the table gives the
// formula's code for every float where any code could change (each side of every threshold and
// every bucket edge, 8 floats deep) and across [0, 1]: max error 0 codes. The encoding is a step
// function whose steps are only at those points, so these inputs cover every float.
TEST(SrgbEncoding, TableGivesTheFormulasCodeForEveryFloat) {
  const std::vector<float>& thresholds = techniques::srgbEncodeThresholds();
  ASSERT_EQ(thresholds.size(), 255u);
  for (int i = 0; i < 255; ++i) {
    EXPECT_EQ(exactCode(thresholds[size_t(i)]), i + 1) << "threshold " << i;
    EXPECT_EQ(exactCode(std::nextafter(thresholds[size_t(i)], 0.0f)), i) << "below threshold " << i;
  }
  std::vector<float> edges(thresholds.begin(), thresholds.end());
  for (int k = 0; k <= UL_SRGB_TABLE_SIZE; ++k) edges.push_back(float(k) / UL_SRGB_TABLE_SIZE);
  int worst = 0;
  std::string worstAt;
  auto check = [&](float c) {
    const int error = std::abs(tableCode(c) - exactCode(c));
    if (error <= worst) return;
    worst = error;
    worstAt = fmt::format("{:a}: table {}, formula {}", c, tableCode(c), exactCode(c));
  };
  size_t checked = 0;
  for (float edge : edges) {
    float below = edge, above = edge;
    for (int step = 0; step < 8; ++step, checked += 2) {
      check(below = std::nextafter(below, -1.0f));
      check(above = std::nextafter(above, 2.0f));
    }
    check(edge);
  }
  for (int i = 0; i <= 1 << 20; ++i, ++checked) check(float(i) / float(1 << 20));
  for (float c : {0.0f, -0.0f, -1.0f, 1.0f, 1.5f, 1e30f, 1e-45f, 1e-38f, std::numeric_limits<float>::infinity()})
    check(c);
  EXPECT_EQ(worst, 0) << "worst at " << worstAt;
  EXPECT_GT(checked, size_t(1) << 20);
  EXPECT_EQ(tableCode(1.0f), 255);
  EXPECT_EQ(tableCode(0.0f), 0);
}

// The courtyard at 96x64 lit brightly enough that every curve's shoulder is in use.
class DisplayTest : public GpuTest {
 protected:
  struct Frame {
    Image image;
    techniques::TechniqueRenderer::ExposureCapture capture;
  };
  Frame renderFrame(const RendererOptions& ro) {
    static const Scene scene = makeCourtyardScene({.textureSize = 64});
    const LightSet lights =
        LightSet::procedural({.count = 24, .seed = 3, .intensity = 2.0f, .radius = 6.0f}, scene.bounds.min, scene.bounds.max);
    auto renderer = engine().createRenderer(scene, ro);
    renderer->renderFrame(*scene.camera, lights, 0.0);
    auto* tr = dynamic_cast<techniques::TechniqueRenderer*>(renderer.get());
    if (!tr) throw std::runtime_error("createRenderer did not return a TechniqueRenderer");
    return {renderer->readback(), tr->captureExposure()};
  }
};

// Each curve on the GPU equals the C++ twin applied to the frame's own HDR pixels (1/255: pow and
// log2 round differently on the GPU), and the curves differ from each other on this frame.
TEST_F(DisplayTest, ResolveWritesTheCurveOfTheHdrImage) {
  std::vector<Image> images;
  for (ToneMap t : kCurves) {
    SCOPED_TRACE(toneMapName(t));
    RendererOptions ro{.technique = Technique::Unified, .width = 96, .height = 64, .ambient = 0.05f,
                       .exposure = 0.8f, .toneMap = t};
    Frame f = renderFrame(ro);
    size_t bad = 0, clipped = 0;
    std::string first;
    for (uint32_t i = 0; i < 96u * 64u; ++i) {
      const glm::u8vec3 want = reference::displayValue(glm::vec3(f.capture.hdr[i]), ro.exposure, t);
      const glm::u8vec3 got(f.image.rgba[i * 4], f.image.rgba[i * 4 + 1], f.image.rgba[i * 4 + 2]);
      clipped += got.r == 255 || got.g == 255 || got.b == 255;
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(got[c]) - int(want[c])) > 1 && bad++ == 0)
          first = fmt::format("pixel {}: {} on the GPU, {} from the HDR value", i, str(got), str(want));
    }
    EXPECT_EQ(bad, 0u) << first;
    if (t == ToneMap::None) EXPECT_GT(clipped, 96u * 64u / 200) << "the frame is not bright enough to test shoulders";
    images.push_back(f.image);
  }
  for (size_t a = 0; a < images.size(); ++a)
    for (size_t b = a + 1; b < images.size(); ++b)
      EXPECT_NE(images[a].rgba, images[b].rgba) << toneMapName(kCurves[a]) << " and " << toneMapName(kCurves[b]);
}

// Without a tone curve the resolve's pixels are the formula's exact codes of hdr x exposure (the
// float product, as the shader forms it), every channel of every pixel, at exposures that put
// the frame's values across the whole code range.
TEST_F(DisplayTest, ResolveEncodesSrgbExactly) {
  std::vector<bool> codesSeen(256, false);
  for (float exposure : {0.8f, 0.05f, 3.0f}) {
    SCOPED_TRACE(fmt::format("exposure {}", exposure));
    RendererOptions ro{.technique = Technique::Unified, .width = 96, .height = 64, .ambient = 0.05f,
                       .exposure = exposure, .toneMap = ToneMap::None};
    Frame f = renderFrame(ro);
    size_t bad = 0;
    std::string first;
    for (uint32_t i = 0; i < 96u * 64u; ++i)
      for (int c = 0; c < 3; ++c) {
        const int want = exactCode(float(f.capture.hdr[i][c]) * exposure), got = f.image.rgba[i * 4 + c];
        codesSeen[size_t(got)] = true;
        if (got != want && bad++ == 0)
          first = fmt::format("pixel {} channel {}: {} on the GPU, {} exactly", i, c, got, want);
      }
    EXPECT_EQ(bad, 0u) << first;
  }
  EXPECT_GT(std::count(codesSeen.begin(), codesSeen.end(), true), 200) << "the frames do not cover the code range";
}

// GPUs' resolve stores the display image itself; CPU devices' writes words that a copy moves there
// (display_pass.cpp): both give the same image, tone curves, auto exposure and heat map included.
TEST_F(DisplayTest, ResolveToTheImageGivesTheWordsImage) {
  static const Scene scene = makeCourtyardScene({.textureSize = 64});
  const LightSet lights =
      LightSet::procedural({.count = 24, .seed = 3, .intensity = 2.0f, .radius = 6.0f}, scene.bounds.min, scene.bounds.max);
  const RendererOptions cases[] = {
      {.technique = Technique::Unified, .width = 97, .height = 61, .toneMap = ToneMap::None},
      {.technique = Technique::Unified, .width = 97, .height = 61, .toneMap = ToneMap::PbrNeutral, .autoExposure = true},
      {.technique = Technique::Tiled, .width = 97, .height = 61, .view = ViewMode::LightCount},
  };
  for (const RendererOptions& ro : cases) {
    Image images[2];
    for (int toImage : {0, 1}) {
      auto renderer = techniques::createRendererForTesting(engine(), scene, ro, {.resolveToImage = toImage});
      renderer->renderFrame(*scene.camera, lights, 0.0);
      images[toImage] = renderer->readback();
    }
    EXPECT_EQ(pixelsOver(images[0], images[1], 0), 0u) << "tone map " << int(ro.toneMap) << ", view " << int(ro.view);
    EXPECT_GT(pixelsOver(images[0], Image{97, 61, std::vector<uint8_t>(97 * 61 * 4, 0)}, 8), 97u * 61u / 4);
  }
}

// The GPU's log-average luminance is the CPU's over the same HDR pixels, and the resolve applied
// key / average to them: the frame's pixels are the curve of hdr x that exposure.
TEST_F(DisplayTest, AutoExposureAveragesOnTheGpuAsTheCpuDoes) {
  for (float key : {0.18f, 0.5f}) {
    SCOPED_TRACE(fmt::format("key {}", key));
    RendererOptions ro{.technique = Technique::Tiled, .width = 96, .height = 64, .ambient = 0.05f,
                       .toneMap = ToneMap::PbrNeutral, .autoExposure = true, .exposureKey = key};
    Frame f = renderFrame(ro);
    const reference::LogAverage cpu = reference::logAverageLuminance(f.capture.hdr);
    ASSERT_GT(cpu.pixels, 96.0 * 64.0 / 2) << "too few lit pixels to test";
    EXPECT_NEAR(f.capture.gpu.pixels, cpu.pixels, 2.0);
    EXPECT_NEAR(f.capture.gpu.logAverage, cpu.logAverage, 1e-4);
    EXPECT_NEAR(f.capture.gpu.averageLuminance, std::exp(cpu.logAverage), 1e-4 * std::exp(cpu.logAverage));
    const double exposure = key / std::exp(cpu.logAverage);
    EXPECT_NEAR(f.capture.gpu.exposure, exposure, 1e-3 * exposure);
    size_t bad = 0;
    for (uint32_t i = 0; i < 96u * 64u; ++i) {
      const glm::u8vec3 want = reference::displayValue(glm::vec3(f.capture.hdr[i]), float(exposure), ro.toneMap);
      for (int c = 0; c < 3; ++c) bad += std::abs(int(f.image.rgba[i * 4 + c]) - int(want[c])) > 1;
    }
    EXPECT_EQ(bad, 0u) << "the resolve did not apply the auto exposure";
  }
}

// An unlit frame (no lights, no ambient) keeps exposure 1 rather than dividing by zero.
TEST_F(DisplayTest, AutoExposureOfABlackFrameIsOne) {
  static const Scene scene = makeCourtyardScene({.textureSize = 64});
  RendererOptions ro{.technique = Technique::Unified, .width = 32, .height = 32, .autoExposure = true};
  auto renderer = engine().createRenderer(scene, ro);
  renderer->renderFrame(*scene.camera, LightSet{}, 0.0);
  auto capture = dynamic_cast<techniques::TechniqueRenderer&>(*renderer).captureExposure();
  EXPECT_EQ(capture.gpu.pixels, 0.0f);
  EXPECT_EQ(capture.gpu.exposure, 1.0f);
}

}  // namespace
}  // namespace unilight::test
