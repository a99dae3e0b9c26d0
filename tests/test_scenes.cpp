// GPU tests on the real glTF scenes in tests/data (authors and licences in its README and
// SOURCE.txt files; a missing file fails the test):
// - NormalTangentTest: every sphere, modelled or normal-mapped, is brighter on the side facing the
//   light, for lights to the left, right, above and below; with the tangents' red or green axis
//   flipped the normal-mapped spheres fail (so the check can see a wrong convention).
// - Avocado: the file's MikkTSpace tangents and our computed ones give images within a measured
//   tolerance of each other.
// - Hotel room (10,000 and 1,000 moving lights) and 2CylinderEngine (100 lights): every technique
//   renders a lit image, and every culled technique matches brute-force `unified` within 2/255 per
//   channel at every pixel.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numeric>

#include <fmt/format.h>

#include "gpu_test_util.h"
#include "unilight/loaders.h"

namespace unilight::test {
namespace {


std::string assetPath(const char* relative) {
  // UNILIGHT_ASSETS_DIR in the environment overrides the built path (a copied build: tests/device/).
  const char* dir = std::getenv("UNILIGHT_ASSETS_DIR");
  return (std::filesystem::path(dir ? dir : UNILIGHT_ASSETS_DIR) / relative).string();
}

#define REQUIRE_ASSET(path) \
  if (!std::filesystem::exists(path)) GTEST_FAIL() << "test scene not found (tests/data is part of the repository): " << (path)

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---------------------------------------------------------------------------------------------
// NormalTangentTest: 15 plates with a modelled hemisphere (261 vertices, bulging to z = 0.08) and,
// beside each, 15 flat quads whose normal map draws the same hemisphere with its UVs rotated or
// mirrored (the "Front" label is two more quads). All on the plane z = 0, facing +Z.

struct Sphere {
  glm::vec3 centre;     // of its plate, on the plane z = 0
  float radius = 0.0f;  // of the disc it covers in the plane
  bool normalMapped = false;
};

// Finds the plates as connected components of the mesh (square in x-y, 0.3 on a side).
std::vector<Sphere> findSpheres(const Scene& scene) {
  std::vector<uint32_t> parent(scene.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (size_t t = 0; t + 2 < scene.indices.size(); t += 3) {
    parent[find(scene.indices[t])] = find(scene.indices[t + 1]);
    parent[find(scene.indices[t + 1])] = find(scene.indices[t + 2]);
  }
  std::vector<Aabb> bounds(scene.vertices.size());
  for (uint32_t i = 0; i < scene.vertices.size(); ++i) bounds[find(i)].extend(scene.vertices[i].position);
  std::vector<Sphere> spheres;
  float capRadius = 0.0f;  // of the modelled hemispheres: how far their raised vertices reach
  for (uint32_t i = 0; i < scene.vertices.size(); ++i) {
    if (find(i) != i) continue;
    const Aabb& b = bounds[i];
    const glm::vec3 e = b.extent();
    if (std::fabs(e.x - e.y) > 1e-3f * e.x || e.x < 0.1f) continue;  // not a square plate: the label
    Sphere s;
    s.centre = glm::vec3(b.center().x, b.center().y, 0.0f);
    s.normalMapped = e.z < 1e-4f;
    spheres.push_back(s);
  }
  for (const Vertex& v : scene.vertices)
    if (v.position.z > 1e-3f)
      for (const Sphere& s : spheres)
        if (!s.normalMapped && glm::length(glm::vec2(v.position - s.centre)) < 0.15f)
          capRadius = std::max(capRadius, glm::length(glm::vec2(v.position - s.centre)));
  for (Sphere& s : spheres) s.radius = capRadius;
  return spheres;
}

struct SideBrightness {
  double toward = 0.0;  // mean brightness of the half of the disc on the light's side
  double away = 0.0;    // and of the opposite half
};

// Splits the sphere's disc (inner 85%) by the image direction of world direction `dir` (in x-y),
// leaving out a band of a quarter radius each side of the middle.
SideBrightness sideBrightness(const Image& image, const CameraMatrices& m, const Sphere& s, glm::vec2 dir) {
  const glm::dvec2 c = *projectToPixel(m, s.centre);
  const glm::dvec2 edge = *projectToPixel(m, s.centre + glm::vec3(dir * s.radius, 0.0f));
  const double radiusPx = glm::length(edge - c);
  const glm::dvec2 dirPx = (edge - c) / radiusPx;
  double sum[2] = {0, 0};
  int n[2] = {0, 0};
  for (int y = int(c.y - radiusPx) - 1; y <= int(c.y + radiusPx) + 1; ++y)
    for (int x = int(c.x - radiusPx) - 1; x <= int(c.x + radiusPx) + 1; ++x) {
      if (x < 0 || y < 0 || x >= int(image.width) || y >= int(image.height)) continue;
      const glm::dvec2 p = glm::dvec2(x + 0.5, y + 0.5) - c;
      if (glm::length(p) > 0.85 * radiusPx) continue;
      const double along = glm::dot(p, dirPx) / radiusPx;
      if (std::fabs(along) < 0.25) continue;
      const glm::u8vec4 px = pixelAt(image, uint32_t(x), uint32_t(y));
      sum[along > 0 ? 0 : 1] += (double(px.r) + px.g + px.b) / 3.0;
      ++n[along > 0 ? 0 : 1];
    }
  return {n[0] ? sum[0] / n[0] : 0.0, n[1] ? sum[1] / n[1] : 0.0};
}

struct LightSide {
  const char* name;
  glm::vec2 dir;  // from the model's centre towards the light, in the plane
};
constexpr LightSide kLightSides[] = {
    {"left", {-1, 0}}, {"right", {1, 0}}, {"above", {0, 1}}, {"below", {0, -1}}};

constexpr uint32_t kNttW = 320, kNttH = 240;  // a sphere's disc is ~24 px across
// Smallest accepted (toward - away) mean brightness, /255. Measured on the normal-mapped spheres,
// every technique: at least 121 (the far half is in shadow); a flipped axis makes it negative.
constexpr double kMinSideContrast = 10.0;

Camera ntCamera(const Scene& scene) {
  Camera cam;
  const glm::vec3 c = scene.bounds.center();
  cam.target = c;
  cam.position = c + glm::vec3(0.0f, 0.0f, 2.0f);  // the 2.2 x 2.15 model fills the 4:3 frame
  cam.fovYDegrees = 60.0f;
  return cam;
}

// One static light far to the given side, a little in front of the plane so that it grazes it.
LightSet ntLight(const Scene& scene, glm::vec2 dir) {
  const glm::vec3 e = scene.bounds.extent();
  const float span = std::max(e.x, e.y);
  PointLight l;
  l.position = scene.bounds.center() + glm::vec3(dir * (1.5f * span), 0.3f * span);
  l.intensity = 3.0f;  // 1/d attenuation, d ~ 2.5 to 4.5: the lit halves well exposed, not clipped
  l.range = 100.0f;
  return LightSet({l});
}

struct SideResults {
  std::vector<uint32_t> failedLights;  // per sphere: bit i set when it was not brighter toward light i
  int failures(size_t light, bool normalMapped, const std::vector<Sphere>& spheres) const {
    int n = 0;
    for (size_t k = 0; k < spheres.size(); ++k)
      n += spheres[k].normalMapped == normalMapped && (failedLights[k] >> light & 1u);
    return n;
  }
  std::string first[4];  // the first failure under each light, described
};

// Renders each of the four lights and records, per sphere, under which it is not brighter on the
// light's side by kMinSideContrast.
class NormalTangentFixture : public GpuTest {
 protected:
  SideResults sideResults(const Scene& scene, const std::vector<Sphere>& spheres, const std::string& technique) {
    const Camera cam = ntCamera(scene);
    const CameraMatrices m = cameraMatrices(cam, scene.bounds, kNttW, kNttH);
    SideResults r;
    r.failedLights.assign(spheres.size(), 0u);
    for (size_t i = 0; i < std::size(kLightSides); ++i) {
      const LightSide& side = kLightSides[i];
      const Image img =
          // Lambert: the side contrast below is calibrated on the seed's model (the glTF default is pbr).
          render(scene, {.technique = tech(technique), .width = kNttW, .height = kNttH, .shading = Shading::Lambert},
                 cam, ntLight(scene, side.dir));
      for (size_t k = 0; k < spheres.size(); ++k) {
        const Sphere& s = spheres[k];
        const SideBrightness b = sideBrightness(img, m, s, side.dir);
        if (b.toward - b.away >= kMinSideContrast) continue;
        r.failedLights[k] |= 1u << i;
        if (r.first[i].empty())
          r.first[i] = fmt::format("light {}: {} sphere at ({:.2f}, {:.2f}): toward {:.1f}, away {:.1f}",
                                   side.name, s.normalMapped ? "normal-mapped" : "modelled", s.centre.x,
                                   s.centre.y, b.toward, b.away);
      }
    }
    return r;
  }
};

class NormalTangentTest : public NormalTangentFixture, public ::testing::WithParamInterface<std::string> {};

// The check: every sphere looks lit from the light's side. `vertex` ignores normal maps
// (its README), so only the modelled spheres are held to it there.
TEST_P(NormalTangentTest, EverySphereIsBrighterOnTheLightsSide) {
  const std::string path = assetPath("normal-tangent-test/NormalTangentTest.glb");
  REQUIRE_ASSET(path);
  const Scene scene = loadGltfScene(path);
  const std::vector<Sphere> spheres = findSpheres(scene);
  ASSERT_EQ(std::count_if(spheres.begin(), spheres.end(), [](const Sphere& s) { return s.normalMapped; }), 15);
  ASSERT_EQ(spheres.size(), 30u);
  ASSERT_GT(spheres[0].radius, 0.05f);
  const bool normalMaps = GetParam() != "vertex";
  const SideResults r = sideResults(scene, spheres, GetParam());
  for (size_t i = 0; i < std::size(kLightSides); ++i) {
    SCOPED_TRACE(kLightSides[i].name);
    EXPECT_EQ(r.failures(i, false, spheres), 0) << r.first[i];
    if (normalMaps) {
      EXPECT_EQ(r.failures(i, true, spheres), 0) << r.first[i];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Techniques, NormalTangentTest, ::testing::ValuesIn(techniqueNames()),
                         [](const auto& info) { return testName(info.param); });

// The same check sees a wrong convention. Negating tangent.w mirrors the normal map's green (+Y)
// axis; negating tangent.xyz and w (B unchanged) mirrors red; negating tangent.xyz alone turns the
// map by 180 degrees. The plates' UVs are rotated (by multiples of 45 degrees) and mirrored in
// different ways, so which of the four lights a mirrored axis fools depends on the sphere: each
// normal-mapped sphere must fail under at least one light when either axis is mirrored, under all
// four when turned, and the modelled spheres (flat normal map there) under none.
using NormalTangentFlipped = NormalTangentFixture;

TEST_F(NormalTangentFlipped, FlippedTangentAxesAreCaught) {
  const std::string path = assetPath("normal-tangent-test/NormalTangentTest.glb");
  REQUIRE_ASSET(path);
  const Scene scene = loadGltfScene(path);
  const std::vector<Sphere> spheres = findSpheres(scene);
  ASSERT_EQ(spheres.size(), 30u);
  Scene greenFlipped = scene, redFlipped = scene, turned = scene;
  for (Vertex& v : greenFlipped.vertices) v.tangent.w = -v.tangent.w;
  for (Vertex& v : redFlipped.vertices) v.tangent = -v.tangent;
  for (Vertex& v : turned.vertices) v.tangent = glm::vec4(-glm::vec3(v.tangent), v.tangent.w);
  for (const char* technique : {"unified", "normalmap"}) {
    SCOPED_TRACE(technique);
    const SideResults green = sideResults(greenFlipped, spheres, technique);
    const SideResults red = sideResults(redFlipped, spheres, technique);
    const SideResults turn = sideResults(turned, spheres, technique);
    for (size_t k = 0; k < spheres.size(); ++k) {
      SCOPED_TRACE(fmt::format("{} sphere at ({:.2f}, {:.2f})",
                               spheres[k].normalMapped ? "normal-mapped" : "modelled", spheres[k].centre.x,
                               spheres[k].centre.y));
      if (!spheres[k].normalMapped) {
        EXPECT_EQ(green.failedLights[k] | red.failedLights[k] | turn.failedLights[k], 0u);
        continue;
      }
      EXPECT_NE(green.failedLights[k], 0u) << "green flipped, yet lit from the light's side under every light";
      EXPECT_NE(red.failedLights[k], 0u) << "red flipped, yet lit from the light's side under every light";
      EXPECT_EQ(turn.failedLights[k], 0b1111u) << "turned by 180 degrees";
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Avocado: file tangents vs computed tangents, rendered.

struct DiffStats {
  size_t covered = 0;        // pixels with any colour in either image
  double mean = 0.0;         // mean abs difference per channel over covered pixels, /255
  int p99 = 0;               // 99th percentile of the per-channel differences, /255
  int max = 0;
};

DiffStats coveredDifference(const Image& a, const Image& b) {
  std::vector<int> d;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    if (!(a.rgba[i] | a.rgba[i + 1] | a.rgba[i + 2] | b.rgba[i] | b.rgba[i + 1] | b.rgba[i + 2])) continue;
    for (int c = 0; c < 3; ++c) d.push_back(std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
  }
  DiffStats s;
  s.covered = d.size() / 3;
  if (d.empty()) return s;
  s.mean = std::accumulate(d.begin(), d.end(), 0.0) / double(d.size());
  std::sort(d.begin(), d.end());
  s.p99 = d[std::min(d.size() - 1, size_t(0.99 * double(d.size())))];
  s.max = d.back();
  return s;
}

// Bounds on file vs computed tangents, /255 per channel over the covered pixels. Measured with
// unified at 160x120 under the lights below (2,978 covered pixels): diffuse mean 0.003, p99 0, max 1;
// with specular mean 0.019, p99 1, max 7 (highlights are the most sensitive to the normal). The
// bounds leave room for small changes, not for a wrong axis: a flipped green axis gives mean 1.6,
// p99 13 (diffuse) and mean 4.1, p99 30 (specular).
struct AvocadoBounds {
  double mean;
  int p99, max;
};
constexpr AvocadoBounds kAvocadoDiffuse{0.1, 1, 3}, kAvocadoSpecular{0.2, 2, 12};
constexpr uint32_t kAvocadoW = 160, kAvocadoH = 120;

class AvocadoTest : public GpuTest {};

TEST_F(AvocadoTest, FileAndComputedTangentsRenderAlike) {
  const std::string path = assetPath("avocado/Avocado.gltf");
  REQUIRE_ASSET(path);
  const Scene fileTangents = loadGltfScene(path);
  const Scene computed = loadGltfScene(path, {.ignoreFileTangents = true});
  ASSERT_EQ(fileTangents.vertices.size(), computed.vertices.size());

  double meanAngle = 0.0;  // the loads differ: else the comparison says nothing
  for (size_t i = 0; i < fileTangents.vertices.size(); ++i)
    meanAngle += std::acos(std::clamp(glm::dot(glm::vec3(fileTangents.vertices[i].tangent),
                                               glm::vec3(computed.vertices[i].tangent)), -1.0f, 1.0f));
  meanAngle = glm::degrees(meanAngle / double(fileTangents.vertices.size()));
  EXPECT_GT(meanAngle, 0.1) << "ignoreFileTangents must give computed tangents";

  const Camera cam = frameBounds(fileTangents.bounds);
  const glm::vec3 c = fileTangents.bounds.center();
  const float size = glm::length(fileTangents.bounds.extent());  // ~0.07 m
  std::vector<PointLight> v;
  for (auto [offset, intensity] : {std::pair{glm::vec3(-0.8f, 0.6f, 1.2f), 0.12f},  // key
                                   {glm::vec3(1.2f, 0.1f, 0.8f), 0.06f},             // fill
                                   {glm::vec3(0.3f, 1.0f, -1.2f), 0.06f}}) {         // rim
    PointLight l;
    l.position = c + offset * size;
    l.intensity = intensity;
    l.range = 20.0f * size;
    v.push_back(l);
  }
  const LightSet lights(v);
  Scene flipped = fileTangents;
  for (Vertex& vertex : flipped.vertices) vertex.tangent.w = -vertex.tangent.w;
  for (bool specular : {false, true}) {
    SCOPED_TRACE(specular ? "specular" : "diffuse");
    const RendererOptions options{.technique = Technique::Unified, .width = kAvocadoW, .height = kAvocadoH,
                                  .specular = specular, .ambient = 0.05f};
    const Image a = render(fileTangents, options, cam, lights);
    const DiffStats d = coveredDifference(a, render(computed, options, cam, lights));
    const DiffStats f = coveredDifference(a, render(flipped, options, cam, lights));
    std::printf("avocado %s: %zu covered pixels; computed tangents: mean %.3f/255, p99 %d/255, max %d/255; "
                "green flipped: mean %.3f/255, p99 %d/255, max %d/255\n",
                specular ? "specular" : "diffuse", d.covered, d.mean, d.p99, d.max, f.mean, f.p99, f.max);
    ASSERT_GT(d.covered, kAvocadoW * kAvocadoH / 8) << "the avocado must fill a good part of the frame";
    EXPECT_GT(meanBrightness(a, 0, 0, kAvocadoW, kAvocadoH), 10.0);
    const AvocadoBounds& bound = specular ? kAvocadoSpecular : kAvocadoDiffuse;
    EXPECT_LE(d.mean, bound.mean);
    EXPECT_LE(d.p99, bound.p99);
    EXPECT_LE(d.max, bound.max);
    // Not vacuous: the normal map shows; a flipped green axis is far outside the bounds.
    EXPECT_GT(f.mean, 5.0 * bound.mean);
    EXPECT_GT(f.p99, 2 * bound.p99);
  }
}

// ---------------------------------------------------------------------------------------------
// Many lights on loaded scenes: every technique renders; culled == brute force.

size_t litPixels(const Image& image) {
  size_t n = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    n += (image.rgba[i] | image.rgba[i + 1] | image.rgba[i + 2]) != 0;
  return n;
}

class LoadedSceneTechniques : public GpuTest {
 protected:
  // Renders `frames` frames (t = 0, 1/60, ...) with every technique and checks each against
  // `unified`: culled ones as matchesUnified (gpu_test_util.h) holds them, the others (approximations of
  // it) for a lit image. `fewerFrames[t]` renders t's last n frames only (n = 0: not at all).
  void expectEveryTechnique(const Scene& scene, const Camera& cam, const LightSet& lights, uint32_t w,
                            uint32_t h, int frames, const std::map<std::string, int>& fewerFrames = {},
                            RendererOptions options = {}) {
    options.width = w;
    options.height = h;
    auto timed = [&](const std::string& technique, int n) {
      options.technique = tech(technique);
      const auto t0 = std::chrono::steady_clock::now();
      Image img = render(scene, options, cam, lights, n, double(frames - n) / 60.0);
      std::printf("  %-15s %6.2f s (%zu lights, %d frame%s)\n", technique.c_str(), secondsSince(t0),
                  lights.size(), n, n == 1 ? "" : "s");
      return img;
    };
    const Image reference = timed("unified", frames);
    const double referenceBrightness = meanBrightness(reference, 0, 0, int(w), int(h));
    EXPECT_GT(litPixels(reference), w * h / 20) << "unified: at least 5% of the image must be lit";
    EXPECT_GT(referenceBrightness, 5.0) << "unified: the image must be lit";
    for (const std::string& t : techniqueNames()) {
      const auto fewer = fewerFrames.find(t);
      const int n = fewer == fewerFrames.end() ? frames : fewer->second;
      if (t == "unified" || n == 0) continue;
      SCOPED_TRACE(t);
      const Image img = timed(t, n);
      ASSERT_EQ(img.width, w);
      EXPECT_GT(meanBrightness(img, 0, 0, int(w), int(h)), 0.5 * referenceBrightness) << t << " is (nearly) black";
      if (!techniqueIsCulled(t)) continue;
      // visibility and visibility-compute are documented approximations (their READMEs).
      EXPECT_TRUE(matchesUnified(t, reference, img));
    }
  }
};

// The hotel room in millimetres (~6.5 x 2.2 x 10 m), lights of 0.7 m radius in its volume, seen from
// inside, from one corner towards the bed and the far door.
struct HotelRoom {
  Scene scene;
  Camera camera;
  LightSet lights(uint64_t count) const {
    return LightSet::procedural({.count = count, .seed = 11, .intensity = 5.0f, .radius = 700.0f, .animate = true},
                                scene.bounds.min, scene.bounds.max);
  }
};

HotelRoom loadHotelRoom(const std::string& path) {
  HotelRoom room{loadGltfScene(path), {}};
  const glm::vec3 c = room.scene.bounds.center(), e = room.scene.bounds.extent();
  room.camera.position = c + glm::vec3(-0.35f * e.x, 0.1f * e.y, -0.4f * e.z);
  room.camera.target = c + glm::vec3(0.35f * e.x, -0.3f * e.y, 0.4f * e.z);
  room.camera.fovYDegrees = 70.0f;
  room.camera.nearPlane = 10.0f;
  return room;
}

// Lavapipe on 2 cores, validation on, 96x64, 10,000 lights (measured): unified 2.1 s a frame, the
// culled techniques 0.3 to 1.5 s; vertex 22 s a frame (it lights all 89,426 vertices with every
// light: 9e8 evaluations), within reach of the engine's 60 s frame limit on 2 busy cores, so vertex
// is left to the 1,000-light test below (2.2 s a frame there). normalmap is left to the
// 1,000-light test below: 10,000 lights are 2,500 passes of 4 over the 99,029 triangles, past the
// engine's 60 s frame timeout (src/gpu/frame_timer.cpp: "GPU hang?"), and even 1,250 passes of 8
// would take ~40 s a frame (3.9 s for 125 passes).
TEST_F(LoadedSceneTechniques, HotelRoomTenThousandMovingLights) {
  const std::string path = assetPath("hotel-room-lotus-carpet/scene.gltf");
  REQUIRE_ASSET(path);
  const HotelRoom room = loadHotelRoom(path);
  ASSERT_TRUE(room.scene.lights.empty());
  expectEveryTechnique(room.scene, room.camera, room.lights(10000), 96, 64, 2, {{"vertex", 0}, {"normalmap", 0}});
}

// The same room with the first 1,000 of those lights: normalmap in 125 passes of 8 (3.9 s a
// frame), and the culled techniques again.
//
// Found here: visibility differs from unified by 4/255 at
// pixel (23, 34), unified (38, 50, 45) vs visibility (42, 51, 46). visibility_shade.comp rebuilds P
// from the exact pixel-centre ray against the triangle's plane, while every other technique uses
// the rasterizer's interpolated position (vertices snapped to the sub-pixel grid); at this scale
// (millimetres, a pixel ~100 mm on the far carpet) the two differ enough that a light whose range
// boundary falls between them is counted by one and not the other, and the hard cut-off
// (point_light.h: `if (!(d < range) ...) return;`) turns that into a step of
// intensity / range x N.L = 5 / 700 x N.L in linear light, 4/255 after sRGB encoding in a dark
// pixel. Not texture sampling: with ambient light only the two agree within 1/255; with ranges of
// 1 km (no cut-off inside the room) within 1/255 for seeds 11 to 13. Changing every radius by 1 mm
// (699 or 701) moves or removes the failing pixel; visibility is brighter here, so it is not a
// light dropped by culling either.
// Resolution: visibility is documented as an approximation of this kind (its README) and held to
// 4/255; the other culled techniques stay at 2/255.
TEST_F(LoadedSceneTechniques, HotelRoomThousandMovingLights) {
  const std::string path = assetPath("hotel-room-lotus-carpet/scene.gltf");
  REQUIRE_ASSET(path);
  const HotelRoom room = loadHotelRoom(path);
  RendererOptions options;
  options.lightsPerPass = 8;
  expectEveryTechnique(room.scene, room.camera, room.lights(1000), 96, 64, 2, {{"vertex", 1}}, options);
}

TEST_F(LoadedSceneTechniques, TwoCylinderEngineHundredLights) {
  const std::string path = assetPath("2cylinder-engine/2CylinderEngine.glb");
  REQUIRE_ASSET(path);
  const Scene scene = loadGltfScene(path);
  ASSERT_TRUE(scene.camera.has_value());
  ASSERT_TRUE(scene.lights.empty());  // no KHR_lights_punctual: the lights are ours
  const float radius = 0.1f * glm::length(scene.bounds.extent());
  const LightSet lights = LightSet::procedural(
      {.count = 100, .seed = 5, .intensity = 1.0f * radius, .radius = radius, .animate = true},
      scene.bounds.min, scene.bounds.max);
  expectEveryTechnique(scene, *scene.camera, lights, 96, 64, 2);
}

// The scenes unilight makes (the built-in courtyard, the bench's generated floor-four-boxes) wind
// every triangle counter-clockwise seen from its normals' side, as glTF and the back-face culling
// of every technique expect: floor-four-boxes was written clockwise until 2026-12-15, so the
// floor, facing the camera's back, was culled and only the boxes' far insides drew.
size_t trianglesFacingAway(const Scene& scene) {
  size_t away = 0;
  for (size_t t = 0; t + 2 < scene.indices.size(); t += 3) {
    const Vertex& a = scene.vertices[scene.indices[t]];
    const Vertex& b = scene.vertices[scene.indices[t + 1]];
    const Vertex& c = scene.vertices[scene.indices[t + 2]];
    const glm::vec3 geometric = glm::cross(b.position - a.position, c.position - a.position);
    if (glm::dot(geometric, a.normal + b.normal + c.normal) <= 0.0f) ++away;
  }
  return away;
}

TEST(GeneratedScenes, TrianglesFaceAlongTheirNormals) {
  const Scene courtyard = makeCourtyardScene();
  EXPECT_EQ(trianglesFacingAway(courtyard), 0u) << "of " << courtyard.indices.size() / 3 << " courtyard triangles";
  const std::string path = assetPath("../../bench/scenes/floor-four-boxes/floor-four-boxes.gltf");
  REQUIRE_ASSET(path);
  const Scene floor = loadGltfScene(path);
  ASSERT_EQ(floor.indices.size(), 3u * 7680u);
  EXPECT_EQ(trianglesFacingAway(floor), 0u) << "of 7680 floor-four-boxes triangles";
}

}  // namespace
}  // namespace unilight::test
