// The GPU's tile and cluster light lists against a double-precision CPU reference on the same
// inputs (the frame uniforms, the lights as uploaded and, for tiles, the GPU's depth bounds and
// 2.5D masks), for every technique that culls on the GPU:
//   - complete: every light whose exact range sphere touches a list's region is in the list;
//   - tight: every entry's sphere, grown a little, touches the box the GPU culls against (a
//     culler that put every light everywhere would fail);
//   - per pixel, what shading needs: each covered pixel's list holds every light whose range
//     reaches the pixel's position (reconstructed from the depth buffer);
//   - lists sorted without duplicates, indices in range, empty tiles empty, tile depth bounds
//     and masks covering every pixel.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <random>
#include <span>
#include <sstream>

#include "core/culling_reference.h"
#include "culling/culler_internal.h"
#include "engine_access.h"
#include "gpu/device.h"
#include "gpu_test_util.h"
#include "shared_types.h"
#include "techniques/renderer.h"
#include "techniques/testing.h"

namespace unilight::test {
namespace {

namespace gs = gpu_shared;
using Capture = techniques::TechniqueRenderer::CullingCapture;
using Lists = std::vector<std::vector<uint32_t>>;

// Not multiples of 16, 32 or 128 px: partial tiles, clusters and coarse tiles on two edges.
constexpr uint32_t kW = 152, kH = 88;
// A pixel lit by a light must find it in its list when its distance is below the range by more
// than this (relative): float rounding of the depth buffer and of the GPU's inputs.
constexpr double kPixelShrink = 1e-4;
// Clustered: the forward pass takes a pixel's slice from its interpolated position, not from the
// depth buffer; within this relative depth of a slice border either neighbour's list may be used.
constexpr double kSliceBorderDepth = 1e-5;

// What one comparison found: how much it checked and the first problems, each naming the list,
// the light and the geometry.
struct Report {
  size_t lists = 0, entries = 0, required = 0, pixels = 0, litPixelLights = 0, sliceBorderPixels = 0;
  size_t problems = 0;
  std::string firstProblems;
  void fail(const std::string& line) {
    if (problems++ < 8) firstProblems += "  " + line + "\n";
  }
  std::string summary() const {
    std::ostringstream s;
    s << problems << " problem(s) after checking " << lists << " lists, " << entries << " GPU entries, " << required
      << " required entries, " << pixels << " covered pixels, " << litPixelLights << " (pixel, light) pairs in range, "
      << sliceBorderPixels << " pixels at slice borders\n"
      << firstProblems;
    return s.str();
  }
};

std::string str(glm::dvec3 v) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
  return buf;
}

bool clustered(const Capture& c) { return c.culling.mode == techniques::CullMode::Clusters; }

// "tile (x, y)" or "cluster (x, y, slice)" of list index k.
std::string listName(const Capture& c, size_t k) {
  const uint32_t tx = c.culling.tilesX, ty = c.culling.tilesY;
  std::ostringstream s;
  if (clustered(c))
    s << "cluster (" << k % tx << ", " << k / tx % ty << ", slice " << k / (size_t(tx) * ty) << ")";
  else
    s << "tile (" << k % tx << ", " << k / tx << ")";
  return s.str();
}

std::string describeLight(const Capture& c, uint32_t i) {
  const core::ViewSphere s = core::viewSphereOf(c.frame, c.lights[i]);
  return "light " + std::to_string(i) + " (view centre " + str(s.centre) + ", range " + std::to_string(s.radius) + ")";
}

std::string describeTileDepth(const Capture& c, size_t k) {
  if (clustered(c)) return "";
  const gs::TileDepth& td = c.culling.tileDepth[k];
  char buf[96];
  std::snprintf(buf, sizeof(buf), ", tile depth [%.6g, %.6g] mask %08x", double(std::bit_cast<float>(td.minDepthBits)),
                double(std::bit_cast<float>(td.maxDepthBits)), td.depthMask);
  return buf;
}

std::span<const gs::TileDepth> tileDepthOf(const Capture& c) {
  return clustered(c) ? std::span<const gs::TileDepth>() : std::span<const gs::TileDepth>(c.culling.tileDepth);
}

// Lists against the reference: structure, completeness and tightness.
Report compareLists(const Capture& c, const Lists& lists, const std::vector<core::ReferenceLightList>& reference) {
  Report r;
  const size_t expectedLists = size_t(c.culling.tilesX) * c.culling.tilesY * c.culling.slices;
  if (lists.size() != expectedLists || reference.size() != expectedLists) {
    r.fail("list count " + std::to_string(lists.size()) + ", reference " + std::to_string(reference.size()) +
           ", grid " + std::to_string(expectedLists));
    return r;
  }
  for (size_t k = 0; k < lists.size(); ++k) {
    const std::vector<uint32_t>& gpu = lists[k];
    const core::ReferenceLightList& ref = reference[k];
    ++r.lists;
    r.entries += gpu.size();
    r.required += ref.required.size();
    for (size_t j = 0; j < gpu.size(); ++j) {
      if (gpu[j] >= c.lights.size())
        r.fail(listName(c, k) + ": entry " + std::to_string(gpu[j]) + " >= light count " +
               std::to_string(c.lights.size()));
      if (j > 0 && gpu[j] <= gpu[j - 1])
        r.fail(listName(c, k) + ": entries " + std::to_string(gpu[j - 1]) + ", " + std::to_string(gpu[j]) + " at " +
               std::to_string(j - 1) + ", " + std::to_string(j) + " not strictly increasing");
    }
    if (!clustered(c) && !gpu.empty()) {
      const gs::TileDepth& td = c.culling.tileDepth[k];
      if (std::bit_cast<float>(td.minDepthBits) > std::bit_cast<float>(td.maxDepthBits))
        r.fail(listName(c, k) + ": no pixel (empty depth bounds) but " + std::to_string(gpu.size()) + " lights");
    }
    if (!std::includes(ref.allowed.begin(), ref.allowed.end(), ref.required.begin(), ref.required.end()))
      r.fail(listName(c, k) + ": the reference requires a light it does not allow (reference bug)");
    // std::binary_search needs sorted lists; a GPU list that is not is reported above.
    const bool sorted = std::is_sorted(gpu.begin(), gpu.end());
    auto holds = [&](uint32_t i) {
      return sorted ? std::binary_search(gpu.begin(), gpu.end(), i) : std::find(gpu.begin(), gpu.end(), i) != gpu.end();
    };
    for (uint32_t i : ref.required)
      if (!holds(i))
        r.fail(listName(c, k) + " misses " + describeLight(c, i) + describeTileDepth(c, k) +
               ": its sphere touches the region");
    for (uint32_t i : gpu)
      if (i < c.lights.size() && !std::binary_search(ref.allowed.begin(), ref.allowed.end(), i))
        r.fail(listName(c, k) + " holds " + describeLight(c, i) + describeTileDepth(c, k) +
               ": its grown sphere misses the culling box (or the 2.5D mask)");
  }
  return r;
}

// Every covered pixel's list (as light_lists.glsl's listIndexOf picks it) holds every light that
// reaches the pixel's position by more than kPixelShrink: within a point light's range, within a
// spot's range and cone (core::lightReachesPoint).
Report checkPixels(const Capture& c, const Lists& lists) {
  Report r;
  const gs::FrameUniforms& f = c.frame;
  const uint32_t width = uint32_t(f.viewport.x), height = uint32_t(f.viewport.y);
  const uint32_t tileSize = c.culling.tileSize, tilesX = c.culling.tilesX, tilesY = c.culling.tilesY;
  const size_t n = c.lights.size();
  std::vector<std::vector<uint8_t>> member(lists.size(), std::vector<uint8_t>(n, 0));
  for (size_t k = 0; k < lists.size(); ++k)
    for (uint32_t i : lists[k])
      if (i < n) member[k][i] = 1;
  for (uint32_t py = 0; py < height; ++py)
    for (uint32_t px = 0; px < width; ++px) {
      const double d = c.depth[size_t(py) * width + px];
      if (!(d > 0.0)) continue;  // reverse-Z: 0 is the sky
      ++r.pixels;
      const glm::dvec3 p = core::viewPositionFromDepth(f, glm::dvec2(px, py) + 0.5, d);
      const glm::dvec3 world(glm::dmat4(f.worldFromView) * glm::dvec4(p, 1.0));
      const size_t tile = size_t(py / tileSize) * tilesX + px / tileSize;
      size_t list = tile, alternative = tile;
      if (clustered(c)) {
        const double z = -p.z, s = core::clusterSliceCoordinate(f, z);
        const uint32_t slice = core::clusterSliceOfDepth(f, z);
        list = size_t(slice) * tilesX * tilesY + tile;
        const double border = std::round(s);
        if (std::abs(s - border) < kSliceBorderDepth * f.clusterDepth.z && border >= 1.0 &&
            border < UL_CLUSTER_SLICES) {
          const uint32_t other = slice == uint32_t(border) ? slice - 1 : uint32_t(border);
          alternative = size_t(other) * tilesX * tilesY + tile;
          ++r.sliceBorderPixels;
        } else {
          alternative = list;
        }
      }
      for (uint32_t i = 0; i < n; ++i) {
        if (!core::lightReachesPoint(c.lights[i], world, kPixelShrink)) continue;
        ++r.litPixelLights;
        if (member[list][i] || member[alternative][i]) continue;
        r.fail("pixel (" + std::to_string(px) + ", " + std::to_string(py) + ") at view " + str(p) + " uses " +
               listName(c, list) + describeTileDepth(c, tile) + ", which misses " + describeLight(c, i));
      }
    }
  return r;
}

// Tiles: the GPU's depth bounds hold every covered pixel's view depth, are empty exactly where no
// pixel is covered, and the 2.5D mask marks each pixel's bin (the reference trusts them).
Report checkTileDepth(const Capture& c) {
  Report r;
  const gs::FrameUniforms& f = c.frame;
  const uint32_t width = uint32_t(f.viewport.x), height = uint32_t(f.viewport.y), tileSize = c.culling.tileSize;
  std::vector<size_t> covered(c.culling.tileDepth.size(), 0);
  for (uint32_t py = 0; py < height; ++py)
    for (uint32_t px = 0; px < width; ++px) {
      const double d = c.depth[size_t(py) * width + px];
      if (!(d > 0.0)) continue;
      ++r.pixels;
      const size_t tile = size_t(py / tileSize) * c.culling.tilesX + px / tileSize;
      ++covered[tile];
      const double z = -core::viewPositionFromDepth(f, glm::dvec2(px, py) + 0.5, d).z;
      const gs::TileDepth& td = c.culling.tileDepth[tile];
      const double zMin = std::bit_cast<float>(td.minDepthBits), zMax = std::bit_cast<float>(td.maxDepthBits);
      const double slack = 1e-5 * z;
      if (z < zMin - slack || z > zMax + slack) {
        r.fail("pixel (" + std::to_string(px) + ", " + std::to_string(py) + ") view depth " + std::to_string(z) +
               " outside " + listName(c, tile) + describeTileDepth(c, tile));
        continue;
      }
      if (!(core::depthMaskOfRange(z - slack, z + slack, zMin, zMax) & td.depthMask))
        r.fail("pixel (" + std::to_string(px) + ", " + std::to_string(py) + ") view depth " + std::to_string(z) +
               ": bin " + std::to_string(core::depthBinOf(z, zMin, zMax)) + " not set in " + listName(c, tile) +
               describeTileDepth(c, tile));
    }
  for (size_t t = 0; t < covered.size(); ++t) {
    ++r.lists;
    const gs::TileDepth& td = c.culling.tileDepth[t];
    const bool empty = std::bit_cast<float>(td.minDepthBits) > std::bit_cast<float>(td.maxDepthBits);
    if (empty != (covered[t] == 0))
      r.fail(listName(c, t) + ": " + std::to_string(covered[t]) + " covered pixels" + describeTileDepth(c, t));
  }
  return r;
}

// The view-space ray through framebuffer position (px, py), scaled to view depth 1, and the world
// point of a view-space position, for the matrices TechniqueRenderer builds.
glm::dvec3 viewRayAt(const Camera& cam, double px, double py) {
  const double aspect = double(kW) / kH, tanHalf = std::tan(glm::radians(double(cam.fovYDegrees)) * 0.5);
  const double ndcX = px / kW * 2.0 - 1.0, ndcY = py / kH * 2.0 - 1.0;
  return {ndcX * tanHalf * aspect, -ndcY * tanHalf, -1.0};  // Vulkan's clip y points down
}
glm::vec3 worldFromView(const Camera& cam, glm::dvec3 view) {
  const glm::dmat4 viewFromWorld(glm::lookAt(cam.position, cam.target, glm::vec3(0, 1, 0)));
  return glm::vec3(glm::inverse(viewFromWorld) * glm::dvec4(view, 1.0));
}
glm::vec3 worldAt(const Camera& cam, double px, double py, double viewDepth) {
  return worldFromView(cam, viewRayAt(cam, px, py) * viewDepth);
}
glm::dvec3 viewFromWorld(const Camera& cam, glm::vec3 world) {
  return glm::dvec3(glm::dmat4(glm::lookAt(cam.position, cam.target, glm::vec3(0, 1, 0))) *
                    glm::dvec4(glm::dvec3(world), 1.0));
}

PointLight staticLight(glm::vec3 position, float range) {
  PointLight l;
  l.position = position;
  l.range = range;
  l.intensity = 0.5f;
  return l;
}

// Renders two frames (lights move with time; the capture is of the last) and reads back the lists.
Capture renderAndCapture(Engine& engine, const Scene& scene, const std::string& technique, const Camera& cam,
                         const LightSet& lights, const techniques::RendererTestingOptions& testing = {},
                         uint32_t width = kW, uint32_t height = kH) {
  auto renderer = techniques::createRendererForTesting(
      engine, scene, {.technique = tech(technique), .width = width, .height = height}, testing);
  renderer->renderFrame(cam, lights, 0.0);
  renderer->renderFrame(cam, lights, 1.0 / 60.0);
  auto* culled = dynamic_cast<techniques::TechniqueRenderer*>(renderer.get());
  if (!culled) throw std::runtime_error("createRenderer did not return a TechniqueRenderer");
  return culled->captureCulling();
}

class CullingListsTest : public GpuTest, public ::testing::WithParamInterface<std::string> {
 protected:
  Capture renderAndCapture(const Scene& scene, const Camera& cam, const LightSet& lights,
                           const techniques::RendererTestingOptions& testing = {}, uint32_t width = kW,
                           uint32_t height = kH) {
    return test::renderAndCapture(engine(), scene, GetParam(), cam, lights, testing, width, height);
  }

  // Everything this file checks, on one capture.
  void expectListsMatchReference(const Capture& c) {
    EXPECT_EQ(c.lights.size(), c.frame.counts.x);
    EXPECT_EQ(c.culling.state.overflow, 0u);
    EXPECT_EQ(clustered(c), GetParam() == "clustered");
    const std::vector<core::ReferenceLightList> reference =
        core::referenceLightLists(c.frame, c.lights, tileDepthOf(c));
    const Report lists = compareLists(c, c.culling.lists, reference);
    EXPECT_EQ(lists.problems, 0u) << "lists vs reference: " << lists.summary();
    EXPECT_EQ(c.culling.state.entries, lists.entries) << "ListState.entries vs the lists read back";
    const Report pixels = checkPixels(c, c.culling.lists);
    EXPECT_EQ(pixels.problems, 0u) << "per pixel: " << pixels.summary();
    EXPECT_GT(pixels.pixels, 0u);
    if (!clustered(c)) {
      const Report depth = checkTileDepth(c);
      EXPECT_EQ(depth.problems, 0u) << "tile depth bounds: " << depth.summary();
    }
  }
};

TEST_P(CullingListsTest, ProceduralLightsAtSeveralCountsAndRadii) {
  Scene scene = makeCourtyardScene({.textureSize = 16});
  // Radius 0: derived from attenuation. 5000 lights: two coarse segments of UL_COARSE_SEGMENT,
  // merged in order per tile.
  struct Case {
    uint32_t count;
    float radius;
  };
  const Case cases[] = {{1, 1.16f},  {300, 0.05f},  {300, 1.16f},  {300, 30.0f},
                        {300, 0.0f}, {3000, 0.05f}, {3000, 1.16f}, {5000, 1.16f}};
  for (auto [count, radius] : cases) {
    SCOPED_TRACE(::testing::Message() << count << " lights, radius " << radius);
    LightSet lights =
        LightSet::procedural({.count = count, .seed = 11, .radius = radius}, scene.bounds.min, scene.bounds.max);
    expectListsMatchReference(renderAndCapture(scene, *scene.camera, lights));
  }
}

TEST_P(CullingListsTest, LightsOnTileAndSliceBordersBehindTheCameraAndAcrossTheNearPlane) {
  Scene scene = makeCourtyardScene({.textureSize = 16});
  const Camera cam = *scene.camera;
  const CameraMatrices m = cameraMatrices(cam, scene.bounds, kW, kH);
  std::vector<PointLight> v;
  // Centred on the rays through tile (16 px), cluster (32 px) and coarse-tile (128 px) corners:
  // on the floor where the ray meets it, else in mid-air.
  for (double px = 0; px <= kW; px += 16)
    for (double py = 0; py <= kH; py += 16) {
      std::optional<glm::dvec3> floor = unprojectToPlaneY(m, px, py);
      glm::vec3 at = floor && glm::length(*floor - glm::dvec3(cam.position)) < 60.0 ? glm::vec3(*floor)
                                                                                    : worldAt(cam, px, py, 12.0);
      v.push_back(staticLight(at, (int(px + py) / 16) % 2 ? 0.05f : 0.4f));
    }
  // Spheres resting on the floor and just short of it (the tiles' depth bounds and 2.5D bins).
  for (double px = 8; px < kW; px += 24) {
    std::optional<glm::dvec3> floor = unprojectToPlaneY(m, px, kH * 0.8);
    if (!floor) continue;
    for (float lift : {0.999f, 1.001f})
      v.push_back(staticLight(glm::vec3(*floor) + glm::vec3(0, 0.3f * lift, 0), 0.3f));
  }
  // Spheres that cross a tile's side plane by 0.2% of their radius, from either side, at the
  // floor's depth: a box or coarse frustum a pixel short drops them.
  for (double px = 16; px < kW; px += 16)
    for (double py = 16; py < kH; py += 16) {
      std::optional<glm::dvec3> floor = unprojectToPlaneY(m, px, py);
      const double depth = floor ? -viewFromWorld(cam, glm::vec3(*floor)).z : 10.0;
      const glm::dvec3 onCorner = viewRayAt(cam, px, py) * depth, ray = viewRayAt(cam, px, py);
      const glm::dvec3 acrossX = glm::normalize(glm::dvec3(1, 0, ray.x)),
                       acrossY = glm::normalize(glm::dvec3(0, 1, ray.y));
      const float r = 0.25f;
      for (double side : {-1.0, 1.0})
        for (glm::dvec3 across : {acrossX, acrossY})
          v.push_back(staticLight(worldFromView(cam, onCorner + across * (side * r * 0.998)), r));
    }
  // Centred on clustered slice borders (sliceNear = near * (far / near)^(s / 24)), and crossing
  // them by 0.2% of the radius from either side.
  for (int s = 1; s < UL_CLUSTER_SLICES; ++s) {
    const double z = cam.nearPlane * std::pow(double(cam.farPlane) / cam.nearPlane, double(s) / UL_CLUSTER_SLICES);
    const double px = 16.0 + 32.0 * (s % 5), py = 16.0 + 32.0 * (s % 3);
    const float r = 0.05f + 0.01f * float(z);
    v.push_back(staticLight(worldAt(cam, px, py, z), r));
    for (double side : {-1.0, 1.0}) v.push_back(staticLight(worldAt(cam, px, py, z + side * r * 0.998), r));
  }
  // Behind the camera, straddling the near plane, inside a tiny light at the eye and a huge one.
  const glm::vec3 forward = glm::normalize(cam.target - cam.position);
  for (int i = 0; i < 6; ++i) {
    v.push_back(staticLight(cam.position - forward * (0.5f + float(i)) + glm::vec3(0.3f * float(i), -1.0f, 0),
                            4.0f + float(i)));
    v.push_back(staticLight(cam.position + forward * (cam.nearPlane * 0.5f) + glm::vec3(0.2f * float(i), 0, 0), 3.0f));
    v.push_back(staticLight(worldAt(cam, 20.0 * i, 15.0 * i, cam.nearPlane * 0.999), 0.01f * float(i + 1)));
  }
  v.push_back(staticLight(cam.position, 0.05f));  // within the near plane: touches nothing visible
  v.push_back(staticLight(cam.position, 30.0f));
  expectListsMatchReference(renderAndCapture(scene, cam, LightSet(v)));
}

TEST_P(CullingListsTest, SkyTilesAndLongDepthRanges) {
  // Looking up past the arcade: sky (empty) tiles, and tiles spanning near pillars and far walls;
  // the far plane fitted to the scene.
  Scene scene = makeCourtyardScene({.textureSize = 16});
  Camera cam;
  cam.position = glm::vec3(-14.0f, 0.6f, 10.5f);
  cam.target = glm::vec3(-6.0f, 5.5f, -11.0f);
  cam.nearPlane = 0.05f;
  LightSet lights = LightSet::procedural({.count = 400, .seed = 5, .radius = 2.5f}, scene.bounds.min, scene.bounds.max);
  const Capture c = renderAndCapture(scene, cam, lights);
  const size_t sky = size_t(std::count(c.depth.begin(), c.depth.end(), 0.0f));
  EXPECT_GT(sky, c.depth.size() / 8) << "the view must show sky";
  if (!clustered(c)) {
    size_t emptyTiles = 0;
    for (const gs::TileDepth& td : c.culling.tileDepth)
      emptyTiles += std::bit_cast<float>(td.minDepthBits) > std::bit_cast<float>(td.maxDepthBits);
    EXPECT_GT(emptyTiles, 0u) << "the view must have empty tiles";
  }
  expectListsMatchReference(c);
}

// Spot lights are culled by their cone's bounding sphere, directional lights not at all (they are
// added to every pixel outside the lists): every spot that reaches a pixel through its cone is in
// the pixel's list, no directional light is in any, and the spots hold far fewer entries than
// their range spheres would.
TEST_P(CullingListsTest, SpotLightsByTheirConeAndDirectionalLightsInNoList) {
  Scene scene = makeCourtyardScene({.textureSize = 16});
  const Camera cam = *scene.camera;
  const CameraMatrices m = cameraMatrices(cam, scene.bounds, kW, kH);
  std::vector<PointLight> v;
  for (int k = 0; k < 48; ++k) {
    // 1.5 m above the floor where the ray through a spread of pixels meets it, pointing down,
    // sideways or at the camera; cones from 3 to 85 degrees.
    const std::optional<glm::dvec3> floor = unprojectToPlaneY(m, 4.0 + (k * 29) % (kW - 8), kH * 0.45 + (k * 13) % (kH / 2));
    PointLight l = staticLight(floor ? glm::vec3(*floor) + glm::vec3(0, 1.5f, 0) : worldAt(cam, kW / 2, kH / 2, 10.0),
                               k % 4 == 3 ? 6.0f : 2.5f);
    l.type = LightType::Spot;
    const glm::vec3 towardCamera = glm::normalize(cam.position - l.position);
    l.direction = k % 3 == 0 ? glm::vec3(0, -1, 0) : (k % 3 == 1 ? glm::vec3(1, -0.3f, 0.2f) : towardCamera);
    l.outerConeAngle = 0.05f + 1.43f * float(k % 8) / 7.0f;
    l.innerConeAngle = 0.5f * l.outerConeAngle;
    if (k % 2) l.falloff = LightFalloff::InverseSquareWindow;
    v.push_back(l);
    if (k % 16 == 0) {
      PointLight sun;
      sun.type = LightType::Directional;
      sun.direction = {0.2f, -1.0f, 0.1f * float(k)};
      v.push_back(sun);
    }
  }
  // 16 narrow spots 1 m above the floor, pointing up: their range spheres reach the floor, their
  // cones do not.
  const size_t firstUpward = v.size();
  for (int k = 0; k < 16; ++k) {
    const std::optional<glm::dvec3> floor = unprojectToPlaneY(m, 6.0 + (k * 37) % (kW - 12), kH * 0.55 + (k * 11) % (kH / 3));
    if (!floor) continue;
    PointLight l = staticLight(glm::vec3(*floor) + glm::vec3(0, 1.0f, 0), 3.0f);
    l.type = LightType::Spot;
    l.direction = {0.1f * float(k % 3), 1.0f, 0.3f};
    l.outerConeAngle = 0.2f;
    v.push_back(l);
  }
  ASSERT_GE(v.size() - firstUpward, 12u);
  const LightSet lights(v);
  const Capture c = renderAndCapture(scene, cam, lights);
  expectListsMatchReference(c);
  auto narrow = [&](uint32_t i) { return i >= firstUpward; };
  size_t gpuEntries = 0;
  for (const std::vector<uint32_t>& list : c.culling.lists)
    for (uint32_t i : list) {
      EXPECT_NE(lights[i].type, LightType::Directional) << "directional light " << i << " in a list";
      gpuEntries += narrow(i);
    }
  // Reference lists (the same exact test for both bounds) with the cone's spheres and with range spheres.
  size_t coneEntries = 0;
  for (const core::ReferenceLightList& list : core::referenceLightLists(c.frame, c.lights, tileDepthOf(c)))
    for (uint32_t i : list.required) coneEntries += narrow(i);
  // The same spots culled as point lights of their range: the cone's sphere must save much.
  std::vector<gs::GpuPointLight> asRangeSpheres = c.lights;
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i].type == LightType::Spot) asRangeSpheres[i].positionRange = glm::vec4(v[i].position, v[i].range);
  size_t rangeEntries = 0;
  for (const core::ReferenceLightList& list : core::referenceLightLists(c.frame, asRangeSpheres, tileDepthOf(c)))
    for (uint32_t i : list.required) rangeEntries += narrow(i);
  std::printf("%s: the upward spots need %zu list entries by their cones' spheres (the GPU wrote %zu), %zu by "
              "their range spheres\n",
              GetParam().c_str(), coneEntries, gpuEntries, rangeEntries);
  EXPECT_GT(coneEntries, 0u);
  EXPECT_LT(double(coneEntries), 0.6 * double(rangeEntries));
  EXPECT_LT(gpuEntries, rangeEntries) << "the lists must be culled by the cones' spheres, not the ranges'";
}

// The lists' ordered compaction (ordered_append.glsl: subgroup ballots and prefix sums) at this
// device's subgroup size: light counts just under and over one and two subgroups, one fine step
// (UL_CULL_WORKGROUP) and one coarse step (UL_COARSE_WORKGROUP x UL_CULL_ITEMS), each a mix of
// lights every list holds (100 m) and short floor lights that pass the coarse test but few fine
// tiles, so that steps end part-full and subgroups pass part of their lights.
// Lavapipe runs this at 8; tests/device/run-gpu-suite.sh at the GPU's size (32 on the H100).
TEST_P(CullingListsTest, CompactionAtTheDeviceSubgroupSize) {
  const uint32_t s = detail::EngineAccess::device(engine()).subgroupSize();  // the fixture's device
  RecordProperty("subgroup_size", int(s));
  std::printf("device subgroup size: %u\n", s);
  ASSERT_GE(s, 4u);
  Scene scene = makeCourtyardScene({.textureSize = 16});
  const Camera cam = *scene.camera;
  const CameraMatrices m = cameraMatrices(cam, scene.bounds, kW, kH);
  constexpr uint32_t kCoarseStep = UL_COARSE_WORKGROUP * UL_CULL_ITEMS;
  for (uint32_t n : {s - 1, s + 1, 2 * s + 1, uint32_t(UL_CULL_WORKGROUP) - 1, uint32_t(UL_CULL_WORKGROUP) + 1,
                     kCoarseStep - 1, kCoarseStep + 1, 1031u}) {
    SCOPED_TRACE(::testing::Message() << n << " lights, subgroup size " << s);
    std::vector<PointLight> v;
    for (uint32_t i = 0; i < n; ++i) {
      if (i % 3 == 1) {
        const std::optional<glm::dvec3> floor = unprojectToPlaneY(m, (i * 37) % kW + 0.5, kH / 2 + (i * 17) % (kH / 2) + 0.5);
        v.push_back(staticLight(floor ? glm::vec3(*floor) + glm::vec3(0, 0.1f, 0) : worldAt(cam, kW / 2, kH / 2, 12.0),
                                0.3f));
      } else {
        const glm::vec3 t = glm::vec3((i * 7) % 11, (i * 3) % 5, (i * 5) % 13) / glm::vec3(11, 5, 13);
        v.push_back(staticLight(glm::mix(scene.bounds.min, scene.bounds.max, t), 100.0f));
      }
    }
    const Capture c = renderAndCapture(scene, cam, LightSet(v));
    expectListsMatchReference(c);
    size_t full = 0;  // lists that hold every 100 m light: the long, part-full steps were checked
    const size_t big = n - (n + 1) / 3;
    for (const auto& list : c.culling.lists) full += list.size() >= big;
    EXPECT_GT(full, 0u);
  }
}

// The culling workgroups a device does not pick, on this one: the wide GPU groups (lavapipe picks
// one subgroup; GPUs' fine pass also takes longer segments, culler_internal.h) and two subgroups,
// each with two coarse segments and lists that end steps part-full.
TEST_P(CullingListsTest, EveryCullingWorkgroupSize) {
  Scene scene = makeCourtyardScene({.textureSize = 16});
  const uint32_t s = detail::EngineAccess::device(engine()).subgroupSize();  // the fixture's device
  for (int32_t group : {0, int32_t(s), int32_t(2 * s)}) {
    SCOPED_TRACE(::testing::Message() << "culling workgroup " << group << " (0: the wide GPU groups)");
    const uint32_t segment = group == 0 ? LightCuller::Impl::kGpuSegmentLights : uint32_t(UL_COARSE_SEGMENT);
    const LightSet lights = LightSet::procedural({.count = segment + 900, .seed = 21, .radius = 1.5f},
                                                 scene.bounds.min, scene.bounds.max);
    const Capture c = renderAndCapture(scene, *scene.camera, lights, {.cullGroup = group});
    expectListsMatchReference(c);
    size_t second = 0;  // lists holding a light of the second segment
    for (const auto& list : c.culling.lists) second += !list.empty() && list.back() >= segment;
    EXPECT_GT(second, 0u);
  }
}

// The fine pass's blocks (a workgroup culls 2x2 tiles, or 4 depth slices of a cluster tile: CPU
// devices' pick; one list GPUs'), both on this device: with an odd number of tiles each way (11 x 7
// at 168x104) the last blocks hold tiles past the grid's edge, whose lists do not exist; with lists
// longer than the scratch (K = 3) a block's long and short lists take the second culling together.
TEST_P(CullingListsTest, BlocksOfTilesAtTheGridsEdgeAndPastTheScratch) {
  Scene scene = makeCourtyardScene({.textureSize = 16});
  const LightSet lights = LightSet::procedural({.count = 3000, .seed = 13, .radius = 1.5f}, scene.bounds.min,
                                               scene.bounds.max);
  for (int32_t block : {1, 2})
    for (uint32_t scratch : {0u, 3u}) {
      SCOPED_TRACE(::testing::Message() << "block " << block << ", scratch " << scratch);
      const Capture c = renderAndCapture(scene, *scene.camera, lights,
                                         {.cullScratchEntries = scratch, .cullBlock = block}, 168, 104);
      const bool clusters = GetParam() == "clustered";
      EXPECT_EQ(c.culling.tilesX, clusters ? 6u : 11u);
      EXPECT_EQ(c.culling.tilesY, clusters ? 4u : 7u);
      expectListsMatchReference(c);
      if (scratch) EXPECT_GT(c.culling.state.longLists, 0u);
    }
}

// The coarse entries' rectangles of cells (tested before a sphere is read where UL_SPEC_CULL_CELL_TEST
// is on; off by default), both settings on this device, with one list and with blocks: lights all
// over the view, and lights whose sphere holds the eye or reaches behind it (every cell). A
// rectangle half a cell short fails here.
TEST_P(CullingListsTest, CoarseEntriesCellRectanglesKeepEveryLight) {
  Scene scene = makeCourtyardScene({.textureSize = 16});
  const Camera cam = *scene.camera;
  const LightSet procedural =
      LightSet::procedural({.count = 3000, .seed = 21, .radius = 1.2f}, scene.bounds.min, scene.bounds.max);
  std::vector<PointLight> lights(procedural.lights().begin(), procedural.lights().end());
  const glm::vec3 forward = glm::normalize(cam.target - cam.position);
  for (int i = 0; i < 40; ++i) {  // near the eye: spheres that hold it, or reach behind it
    const float a = float(i) * 0.7f, d = 0.2f + 0.15f * float(i % 8);
    glm::vec3 p = cam.position + forward * (float(i % 5) - 1.5f) + glm::vec3(std::cos(a), 0.3f * std::sin(a), std::sin(a)) * d;
    lights.push_back(staticLight(p, 0.5f + 0.1f * float(i % 6)));
  }
  const LightSet set(std::move(lights));
  for (int32_t cells : {0, 1})
    for (int32_t block : {1, 2}) {
      SCOPED_TRACE(::testing::Message() << "cell test " << cells << ", block " << block);
      const Capture c = renderAndCapture(scene, cam, set, {.cullBlock = block, .cullCellTest = cells}, 168, 104);
      expectListsMatchReference(c);
    }
}

// The lists from bitmasks (ordered_append.glsl's bitmask form: the fine pass's cullBlockByBits and
// the coarse pass's), on this device: chunks of one word and of three (many chunks a segment, the
// last one part-full) and the GPUs' chunk; the fine pass's with blocks of one list and of 2x2 (at
// 168x104 the last blocks hold tiles past the grid's edge), with the cell test and with lists
// longer than the scratch (K = 5: the second culling from the bits too); the coarse pass's with
// either pass's blocks, and from lists of capacity 1 (every coarse and fine list cut, then grown);
// and both with the wide GPU workgroups (several subgroups, so the barriers between marking and
// appending matter) over two of their segments: GPUs' chunks, short chunks with blocks, and the
// second culling.
TEST_P(CullingListsTest, ListsFromBitmasksOfChunks) {
  Scene scene = makeCourtyardScene({.textureSize = 16});
  const LightSet lights = LightSet::procedural({.count = 3000, .seed = 17, .radius = 1.5f}, scene.bounds.min,
                                               scene.bounds.max);
  struct Case {
    int32_t words, coarseWords, block, cells;
    uint32_t scratch;
    uint64_t capacity;
  };
  constexpr int32_t kChunk = UL_CULL_BITMASK_CHUNK / 32;
  for (const Case k : {Case{1, 0, 1, 0, 0, 0}, Case{3, 0, 1, 0, 0, 0}, Case{kChunk, 0, 1, 0, 0, 0},
                       Case{3, 0, 1, 1, 0, 0}, Case{3, 0, 1, 0, 5, 0}, Case{1, 0, 2, 0, 0, 0}, Case{kChunk, 0, 2, 0, 0, 0},
                       Case{3, 0, 2, 1, 0, 0}, Case{3, 0, 2, 0, 5, 0}, Case{0, 1, 2, 0, 0, 0}, Case{0, 3, 2, 1, 0, 0},
                       Case{kChunk, kChunk, 1, 0, 0, 0}, Case{3, 3, 1, 0, 0, 1}, Case{3, 3, 2, 0, 0, 1}}) {
    SCOPED_TRACE(::testing::Message() << "fine chunks of " << k.words << " words, coarse " << k.coarseWords
                                      << ", block " << k.block << ", cell test " << k.cells << ", scratch "
                                      << k.scratch << ", capacity " << k.capacity);
    const Capture c = renderAndCapture(scene, *scene.camera, lights,
                                       {.initialListCapacity = k.capacity,
                                        .cullScratchEntries = k.scratch,
                                        .cullBlock = k.block,
                                        .cullCellTest = k.cells,
                                        .cullBitmask = k.words,
                                        .cullCoarseBitmask = k.coarseWords},
                                       168, 104);
    expectListsMatchReference(c);
    if (k.scratch) EXPECT_GT(c.culling.state.longLists, 0u);
  }
  {  // capacity 1: the first frame's lists are cut, grow and the frame runs again
    auto r = techniques::createRendererForTesting(
        engine(), scene, {.technique = tech(GetParam()), .width = 168, .height = 104},
        {.initialListCapacity = 1, .cullBlock = 1, .cullBitmask = 3, .cullCoarseBitmask = 3});
    EXPECT_GT(r->renderFrame(*scene.camera, lights, 0.0).listGrowths, 0u);
  }
  const uint32_t segment = LightCuller::Impl::kGpuSegmentLights;
  const LightSet two = LightSet::procedural({.count = segment + 900, .seed = 21, .radius = 1.5f}, scene.bounds.min,
                                            scene.bounds.max);
  struct Wide {
    int32_t block, words, coarseWords;
    uint32_t scratch;
  };
  for (const Wide w : {Wide{1, kChunk, kChunk, 0}, Wide{2, 5, 7, 0}, Wide{1, 64, kChunk, 5}}) {
    SCOPED_TRACE(::testing::Message() << "the wide GPU workgroups, block " << w.block << ", chunks of " << w.words
                                      << " and " << w.coarseWords << " words, scratch " << w.scratch);
    const Capture c = renderAndCapture(scene, *scene.camera, two,
                                       {.cullGroup = 0,
                                        .cullScratchEntries = w.scratch,
                                        .cullBlock = w.block,
                                        .cullBitmask = w.words,
                                        .cullCoarseBitmask = w.coarseWords});
    expectListsMatchReference(c);
    if (w.scratch) EXPECT_GT(c.culling.state.longLists, 0u);
    size_t second = 0;  // lists holding a light of the second segment
    for (const auto& list : c.culling.lists) second += !list.empty() && list.back() >= segment;
    EXPECT_GT(second, 0u);
  }
}

// More coarse segments than a one-subgroup workgroup has lanes, many of them empty in a tile:
// lists hold lights from segments past the first subgroup's worth, in order.
TEST_P(CullingListsTest, MoreSegmentsThanAWorkgroupHasLanes) {
  Scene scene = makeCourtyardScene({.textureSize = 16});
  const uint32_t s = detail::EngineAccess::device(engine()).subgroupSize();  // the fixture's device
  const uint32_t count = (s + 2u) * uint32_t(UL_COARSE_SEGMENT) + 100u;
  const LightSet lights = LightSet::procedural({.count = count, .seed = 5, .radius = 0.4f}, scene.bounds.min,
                                               scene.bounds.max);
  const Capture c = renderAndCapture(scene, *scene.camera, lights, {.cullGroup = int32_t(s)});
  expectListsMatchReference(c);
  size_t lastChunk = 0;  // lists holding a light of a segment past the first s
  for (const auto& list : c.culling.lists)
    lastChunk += !list.empty() && list.back() >= s * uint32_t(UL_COARSE_SEGMENT);
  EXPECT_GT(lastChunk, 0u);
}

// Lists longer than the fine pass's scratch (K entries a list; the budget gives thousands, so on
// this small view only the test knob makes them): the first K lights are copied from the scratch,
// the rest culled a second time straight into place. K = 1: every list that holds a light takes
// both paths; 6: short lists the copy alone. Lists reach several times K, across culling steps.
TEST_P(CullingListsTest, ListsLongerThanTheScratchAreCulledTwice) {
  Scene scene = makeCourtyardScene({.textureSize = 16});
  const LightSet lights = LightSet::procedural({.count = 1200, .seed = 7, .radius = 2.5f}, scene.bounds.min,
                                               scene.bounds.max);
  for (uint32_t scratch : {1u, 6u}) {
    SCOPED_TRACE(::testing::Message() << "scratch of " << scratch << " entries a list");
    const Capture c = renderAndCapture(scene, *scene.camera, lights, {.cullScratchEntries = scratch});
    expectListsMatchReference(c);
    size_t longer = 0, shorter = 0;
    for (const auto& list : c.culling.lists) {
      longer += list.size() > scratch;
      shorter += !list.empty() && list.size() <= scratch;
    }
    EXPECT_GT(longer, c.culling.lists.size() / 8) << "lists longer than the scratch";
    if (scratch > 1) {
      EXPECT_GT(shorter, 0u) << "lists the scratch holds whole";
    }
    EXPECT_GT(c.culling.state.maxListLength, 4 * scratch);
  }
}

// Every technique that culls on the GPU (tiled, clustered, deferred, visibility, ...): the culled
// ones but unified-culled, whose per-draw lists come from the CPU (test_culled.cpp).
std::vector<std::string> gpuCulledTechniques() {
  std::vector<std::string> out;
  for (const std::string& n : techniqueNames())
    if (techniqueIsCulled(n) && n != "unified-culled") out.push_back(n);
  return out;
}

INSTANTIATE_TEST_SUITE_P(GpuCulled, CullingListsTest, ::testing::ValuesIn(gpuCulledTechniques()),
                         [](const auto& info) { return testName(info.param); });

// The comparisons can fail: corrupted copies of real lists are reported.
class CullingListsSelfCheck : public GpuTest {};

TEST_F(CullingListsSelfCheck, CorruptedListsAreReported) {
  Scene scene = makeCourtyardScene({.textureSize = 16});
  LightSet lights =
      LightSet::procedural({.count = 300, .seed = 11, .radius = 1.16f}, scene.bounds.min, scene.bounds.max);
  for (const char* t : {"tiled", "clustered"}) {
    SCOPED_TRACE(t);
    const Capture c = renderAndCapture(engine(), scene, t, *scene.camera, lights);
    const auto reference = core::referenceLightLists(c.frame, c.lights, tileDepthOf(c));
    ASSERT_EQ(compareLists(c, c.culling.lists, reference).problems, 0u);
    ASSERT_EQ(checkPixels(c, c.culling.lists).problems, 0u);

    // A light that reaches a covered pixel, dropped from that pixel's list.
    Lists dropped = c.culling.lists;
    bool found = false;
    for (uint32_t p = 0; p < kW * kH && !found; ++p) {
      if (!(c.depth[p] > 0.0f)) continue;
      const glm::dvec3 pos = core::viewPositionFromDepth(c.frame, glm::dvec2(p % kW, p / kW) + 0.5, c.depth[p]);
      const size_t tile = size_t(p / kW / c.culling.tileSize) * c.culling.tilesX + p % kW / c.culling.tileSize;
      const size_t list =
          tile +
          (clustered(c) ? size_t(core::clusterSliceOfDepth(c.frame, -pos.z)) * c.culling.tilesX * c.culling.tilesY : 0);
      for (size_t j = 0; j < dropped[list].size() && !found; ++j) {
        const core::ViewSphere s = core::viewSphereOf(c.frame, c.lights[dropped[list][j]]);
        if (glm::length(pos - s.centre) < s.radius * 0.5) {
          dropped[list].erase(dropped[list].begin() + std::ptrdiff_t(j));
          found = true;
        }
      }
    }
    ASSERT_TRUE(found) << "no light reaches a pixel: the self-check needs one";
    const Report missing = compareLists(c, dropped, reference);
    EXPECT_GT(missing.problems, 0u);
    EXPECT_NE(missing.firstProblems.find("misses light"), std::string::npos) << missing.firstProblems;
    EXPECT_GT(checkPixels(c, dropped).problems, 0u);

    // Every light in every list: complete, but not tight.
    Lists everything(c.culling.lists.size(), std::vector<uint32_t>(c.lights.size()));
    for (auto& l : everything)
      for (uint32_t i = 0; i < l.size(); ++i) l[i] = i;
    const Report loose = compareLists(c, everything, reference);
    EXPECT_GT(loose.problems, 0u);
    EXPECT_NE(loose.firstProblems.find("misses the culling box"), std::string::npos) << loose.firstProblems;
    EXPECT_EQ(checkPixels(c, everything).problems, 0u);

    // Out of order, a duplicate, an index past the lights.
    for (auto& l : c.culling.lists)
      if (l.size() >= 2) {
        Lists bad = c.culling.lists;
        auto& b = bad[size_t(&l - c.culling.lists.data())];
        std::swap(b[0], b[1]);
        EXPECT_NE(compareLists(c, bad, reference).firstProblems.find("not strictly increasing"), std::string::npos);
        b = l;
        b.insert(b.begin(), b.front());
        EXPECT_NE(compareLists(c, bad, reference).firstProblems.find("not strictly increasing"), std::string::npos);
        b = l;
        b.push_back(uint32_t(c.lights.size()));
        EXPECT_NE(compareLists(c, bad, reference).firstProblems.find(">= light count"), std::string::npos);
        break;
      }
  }
}

// The reference's exact distance to a sub-frustum, against dense samples of its six faces.
TEST(CullingReference, SubFrustumDistanceIsExact) {
  gs::FrameUniforms f{};
  const glm::mat4 clipFromView = glm::perspectiveRH_ZO(glm::radians(60.0f), float(kW) / kH, 80.0f, 0.1f);
  f.viewFromClip = glm::inverse(glm::mat4(clipFromView[0], -clipFromView[1], clipFromView[2], clipFromView[3]));
  f.viewport = glm::vec4(kW, kH, 1.0f / kW, 1.0f / kH);
  std::mt19937 rng(3);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  for (int trial = 0; trial < 40; ++trial) {
    const glm::dvec2 p0(uniform(0, kW - 20), uniform(0, kH - 20));
    const glm::dvec2 p1 = p0 + glm::dvec2(uniform(1, 20), uniform(1, 20));
    const double z0 = trial % 4 == 0 ? 0.0 : uniform(0.1, 10.0), z1 = z0 + (trial % 5 == 0 ? 0.0 : uniform(0.0, 30.0));
    const core::SubFrustum region = core::subFrustumOf(f, p0, p1, z0, z1);
    const core::ViewBox box = core::boundingBoxOf(region);
    // Samples of the faces: points at depth t, fraction (u, v) across the cross-section.
    std::vector<glm::dvec3> samples;
    constexpr int kSteps = 60;
    auto at = [&](double t, double u, double v) {
      return glm::dvec3(glm::mix(region.rayMin.x, region.rayMax.x, u) * t,
                        glm::mix(region.rayMin.y, region.rayMax.y, v) * t, -t);
    };
    for (int a = 0; a <= kSteps; ++a)
      for (int b = 0; b <= kSteps; ++b) {
        const double s = double(a) / kSteps, q = double(b) / kSteps, t = glm::mix(z0, z1, s);
        for (glm::dvec3 p : {at(z0, s, q), at(z1, s, q), at(t, 0, q), at(t, 1, q), at(t, q, 0), at(t, q, 1)})
          samples.push_back(p);
      }
    const double spacing = glm::length(at(z1, 0, 0) - at(z1, 1, 1)) / kSteps + (z1 - z0) / kSteps;
    for (int k = 0; k < 25; ++k) {
      const glm::dvec3 p(uniform(-20, 20), uniform(-15, 15), uniform(-45, 5));
      double sampled = 1e300;
      for (const glm::dvec3& s : samples) sampled = std::min(sampled, glm::dot(p - s, p - s));
      const double exact = core::distanceSquared(region, p);
      const bool inside = -p.z >= z0 && -p.z <= z1 && p.x >= region.rayMin.x * -p.z && p.x <= region.rayMax.x * -p.z &&
                          p.y >= region.rayMin.y * -p.z && p.y <= region.rayMax.y * -p.z;
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " point " << str(p));
      if (inside) {
        EXPECT_EQ(exact, 0.0);
      } else {
        EXPECT_LE(exact, sampled * (1 + 1e-12) + 1e-18);  // never beyond a point of the region
        EXPECT_LE(std::sqrt(sampled) - std::sqrt(exact), spacing);
      }
      EXPECT_LE(core::distanceSquared(box, p), exact * (1 + 1e-12) + 1e-18) << "the box must contain the region";
    }
  }
}

}  // namespace
}  // namespace unilight::test
