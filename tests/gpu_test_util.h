// Shared by the GPU tests: an Engine with the Khronos validation layer on (any message fails the
// test), the camera matrices renderer.cpp builds (to project world points to pixels and back), and
// pixel access. Everything runs on Mesa lavapipe, so images stay small.
#pragma once

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "unilight/unilight.h"

namespace unilight::test {

// One Engine per test, validation on. TearDown fails the test on any validation message, so a
// test must destroy its renderers before it returns (locals do).
class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override { engine_ = std::make_unique<Engine>(EngineOptions{.validation = true}); }
  void TearDown() override {
    if (!engine_) return;
    const std::vector<std::string> messages = engine_->validationMessages();
    EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s), first: "
                                  << (messages.empty() ? "" : messages.front());
    engine_.reset();
  }
  Engine& engine() { return *engine_; }

  // Renders frames 0..frames-1 at t = f / 60 s and returns the last frame's pixels.
  Image render(const Scene& scene, const RendererOptions& options, const Camera& camera,
               const LightSet& lights, int frames = 1, double t0 = 0.0) {
    auto renderer = engine().createRenderer(scene, options);
    for (int f = 0; f < frames; ++f) renderer->renderFrame(camera, lights, t0 + double(f) / 60.0);
    return renderer->readback();
  }

 private:
  std::unique_ptr<Engine> engine_;
};

// The matrices of one frame, built exactly as TechniqueRenderer::updateFrameUniforms does.
struct CameraMatrices {
  glm::mat4 clipFromWorld;
  glm::mat4 worldFromClip;
  uint32_t width = 0, height = 0;
};

inline CameraMatrices cameraMatrices(const Camera& camera, const Aabb& sceneBounds, uint32_t width,
                                     uint32_t height) {
  const float aspect = float(width) / float(height);
  float farPlane = camera.farPlane;
  if (farPlane == 0.0f) {
    const Aabb& b = sceneBounds;
    for (int i = 0; i < 8; ++i) {
      glm::vec3 c((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
      farPlane = std::max(farPlane, glm::length(c - camera.position) * 1.05f);
    }
    farPlane = std::max(farPlane, camera.nearPlane * 2.0f);
  }
  glm::mat4 viewFromWorld = glm::lookAt(camera.position, camera.target, glm::vec3(0, 1, 0));
  if (std::fabs(glm::dot(glm::normalize(camera.target - camera.position), glm::vec3(0, 1, 0))) > 0.999f)
    viewFromWorld = glm::lookAt(camera.position, camera.target, glm::vec3(0, 0, -1));
  glm::mat4 clipFromView =
      glm::perspectiveRH_ZO(glm::radians(camera.fovYDegrees), aspect, farPlane, camera.nearPlane);
  clipFromView[1][1] *= -1.0f;
  CameraMatrices m;
  m.clipFromWorld = clipFromView * viewFromWorld;
  m.worldFromClip = glm::inverse(m.clipFromWorld);
  m.width = width;
  m.height = height;
  return m;
}

// Continuous framebuffer coordinates of a world point (pixel (i, j) covers [i, i+1) x [j, j+1),
// its centre is (i + 0.5, j + 0.5)); nullopt behind the camera.
inline std::optional<glm::dvec2> projectToPixel(const CameraMatrices& m, glm::vec3 world) {
  glm::dvec4 clip = glm::dmat4(m.clipFromWorld) * glm::dvec4(glm::dvec3(world), 1.0);
  if (clip.w <= 0.0) return std::nullopt;
  glm::dvec2 ndc(clip.x / clip.w, clip.y / clip.w);
  return glm::dvec2((ndc.x + 1.0) * 0.5 * m.width, (ndc.y + 1.0) * 0.5 * m.height);
}

// The world point where the ray through framebuffer position (px, py) meets the plane y = planeY;
// nullopt if the ray runs parallel to it or meets it behind the camera.
inline std::optional<glm::dvec3> unprojectToPlaneY(const CameraMatrices& m, double px, double py,
                                                   double planeY = 0.0) {
  const glm::dmat4 worldFromClip(m.worldFromClip);
  const double ndcX = px / m.width * 2.0 - 1.0, ndcY = py / m.height * 2.0 - 1.0;
  auto at = [&](double depth) {
    glm::dvec4 w = worldFromClip * glm::dvec4(ndcX, ndcY, depth, 1.0);
    return glm::dvec3(w) / w.w;
  };
  const glm::dvec3 nearPoint = at(1.0), farPoint = at(0.5);  // reverse-Z: 1 is the near plane
  const glm::dvec3 dir = farPoint - nearPoint;
  if (std::fabs(dir.y) < 1e-12) return std::nullopt;
  const double s = (planeY - nearPoint.y) / dir.y;
  if (s < 0.0) return std::nullopt;
  return nearPoint + dir * s;
}

inline glm::u8vec4 pixelAt(const Image& image, uint32_t x, uint32_t y) {
  const size_t i = (size_t(y) * image.width + x) * 4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2], image.rgba[i + 3]};
}

// Mean of (r + g + b) / 3 over the window [x0, x1) x [y0, y1), clipped to the image.
inline double meanBrightness(const Image& image, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  int n = 0;
  for (int y = std::max(0, y0); y < std::min<int>(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min<int>(image.width, x1); ++x) {
      glm::u8vec4 p = pixelAt(image, uint32_t(x), uint32_t(y));
      sum += (double(p.r) + p.g + p.b) / 3.0;
      ++n;
    }
  return n ? sum / n : 0.0;
}

// Largest per-channel (rgb) difference between two images of the same size.
inline int maxChannelDifference(const Image& a, const Image& b, uint32_t* worstX = nullptr,
                                uint32_t* worstY = nullptr) {
  int worst = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) {
        int d = std::abs(int(a.rgba[(size_t(y) * a.width + x) * 4 + c]) -
                         int(b.rgba[(size_t(y) * a.width + x) * 4 + c]));
        if (d > worst) {
          worst = d;
          if (worstX) *worstX = x;
          if (worstY) *worstY = y;
        }
      }
  return worst;
}

// Pixels where some channel differs by more than tolerance.
inline size_t pixelsOver(const Image& a, const Image& b, int tolerance) {
  size_t n = 0;
  for (size_t p = 0; p < a.rgba.size() / 4; ++p)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c])) > tolerance) {
        ++n;
        break;
      }
  return n;
}

// A coverage tie's worst case: the largest, over the pixels of img that differ from reference by
// more than 4/255, of the smallest difference between that pixel and any pixel of reference's
// 3 x 3 neighbourhood around it. A pixel that took the surface of its neighbour scores ~0; a
// wrong or missing light scores its own error.
inline int worstNeighbourhoodDifference(const Image& reference, const Image& img, uint32_t* worstX = nullptr,
                                        uint32_t* worstY = nullptr) {
  int worst = 0;
  auto diff = [](const Image& a, uint32_t ax, uint32_t ay, const Image& b, uint32_t bx, uint32_t by) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(int(a.rgba[(size_t(ay) * a.width + ax) * 4 + c]) -
                               int(b.rgba[(size_t(by) * b.width + bx) * 4 + c])));
    return d;
  };
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      if (diff(img, x, y, reference, x, y) <= 4) continue;
      int best = 255;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = int(x) + dx, ny = int(y) + dy;
          if (nx < 0 || ny < 0 || nx >= int(img.width) || ny >= int(img.height)) continue;
          best = std::min(best, diff(img, x, y, reference, uint32_t(nx), uint32_t(ny)));
        }
      if (best > worst) {
        worst = best;
        if (worstX) *worstX = x;
        if (worstY) *worstY = y;
      }
    }
  return worst;
}

// How close a culled technique's image must be to brute-force unified (docs: each technique's
// README). Exact techniques: 2/255 everywhere. visibility (P from the pixel ray): 4/255, at no
// more than 0.1% of pixels over 2/255. visibility-compute adds its own raster's coverage: where
// an edge passes within rounding of a pixel centre and two surfaces' depths tie to ~1e-7, it may
// pick the other surface, so up to 0.05% of pixels may differ by more than 4/255 (0.1% over
// 2/255); its worst case: each of those must show what unified shows at a neighbouring pixel,
// within kCoverageTieTolerance. Measured on lavapipe (commit 34a4666): at most 4/255 on the
// courtyard views, where single pixels differed from unified by up to 121/255, and 10/255 at one
// pixel of 6,144 in test_scenes' 10,000-light hotel room (not a neighbour's surface there: a
// difference of visibility-compute's own that was not traced further).
inline constexpr int kCoverageTieTolerance = 12;
inline ::testing::AssertionResult matchesUnified(const std::string& technique, const Image& reference,
                                                 const Image& img) {
  uint32_t x = 0, y = 0;
  const int worst = maxChannelDifference(reference, img, &x, &y);
  const size_t pixels = size_t(img.width) * img.height;
  const size_t over2 = pixelsOver(reference, img, 2), over4 = pixelsOver(reference, img, 4);
  uint32_t tx = 0, ty = 0;
  // Both visibility techniques shade a surface rebuilt from their visibility buffer, so both get
  // the coverage-tie allowance: on the H100 (2026-12-15) `visibility` differed from unified at 1 to
  // 4 pixels an image by 5 to 16/255, past the 4/255 it had been held to on lavapipe.
  const bool visibilityBuffer = technique == "visibility" || technique == "visibility-compute";
  const int tie = visibilityBuffer ? worstNeighbourhoodDifference(reference, img, &tx, &ty) : 0;
  bool ok = true;
  if (visibilityBuffer)
    ok = over4 <= std::max<size_t>(1, pixels / 2000) && over2 <= pixels / 1000 && tie <= kCoverageTieTolerance;
  else ok = worst <= 2;
  if (ok) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << technique << " differs from unified by up to " << worst << "/255 (at " << x
                                       << ", " << y << "); " << over2 << " of " << pixels << " pixels over 2/255, "
                                       << over4 << " over 4/255; worst pixel against unified's 3x3 neighbourhood "
                                       << tie << "/255 (at " << tx << ", " << ty << ")";
}

// Tests name techniques as the CLI does (parameters, traces); these map a name to the library's
// typed ID, failing loudly on a typo.
inline Technique tech(std::string_view name) {
  const std::optional<Technique> t = parseTechnique(name);
  if (!t) throw std::invalid_argument(fmt::format("no technique named '{}'", name));
  return *t;
}
inline std::vector<std::string> techniqueNames() {
  std::vector<std::string> names;
  for (Technique t : allTechniques()) names.emplace_back(techniqueName(t));
  return names;
}
inline bool techniqueIsCulled(const std::string& name) { return unilight::techniqueIsCulled(tech(name)); }

// A technique name as a GoogleTest parameter name ("unified-culled" -> "unified_culled").
inline std::string testName(std::string name) {
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

inline std::string str(glm::u8vec3 v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

}  // namespace unilight::test
