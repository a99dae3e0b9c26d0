// Defaults that show a user's scene (README, "Defaults"): with no --camera, no --lights and no
// display options, `unilight render --scene` of a closed room, a sparse outdoor set and a single
// object each gives an image that is neither black nor clipped (mean brightness >= 6/255, at most
// 5% of pixels with a channel at 255). And the pieces behind it: defaultCamera goes inside a closed
// room and stays outside an object; placeLightsOnSurfaces puts lights near the surfaces, on the
// side that faces into a room; a scene's own lights get no generated ones unless --lights is given.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb_image.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "unilight/loaders.h"
#include "unilight/unilight.h"

namespace unilight::test {
namespace {

const fs::path kData(std::getenv("UNILIGHT_ASSETS_DIR") ? std::getenv("UNILIGHT_ASSETS_DIR") : UNILIGHT_ASSETS_DIR);

struct Brightness {
  double mean = 0.0;     // of (r + g + b) / 3, out of 255
  double clipped = 0.0;  // fraction of pixels with a channel at 255
};

Brightness measure(const fs::path& png) {
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(png.c_str(), &w, &h, &n, 3);
  if (!px) throw std::runtime_error("cannot read " + png.string());
  Brightness b;
  for (int i = 0; i < w * h; ++i) {
    const unsigned char* p = px + i * 3;
    b.mean += (p[0] + p[1] + p[2]) / 3.0;
    b.clipped += (p[0] == 255 || p[1] == 255 || p[2] == 255) ? 1.0 : 0.0;
  }
  stbi_image_free(px);
  b.mean /= double(w) * h;
  b.clipped /= double(w) * h;
  return b;
}

struct ViewCase {
  std::string name;
  std::string file;  // under tests/data
};
void PrintTo(const ViewCase& c, std::ostream* os) { *os << c.name; }

class DefaultView : public ::testing::TestWithParam<ViewCase> {};

TEST_P(DefaultView, IsNeitherBlackNorClipped) {
  ScratchDir dir;
  const fs::path out = dir / "view.png";
  const CliResult r = runCli({"render", "--scene", (kData / GetParam().file).string(), "--technique", "tiled",
                              "--size", "160x90", "--frames", "2", "--validation", "--out", out.string()});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("display: tone map pbr-neutral, exposure auto"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("64 generated (seed 1, near the surfaces)"), std::string::npos) << r.out;
  const Brightness b = measure(out);
  EXPECT_GE(b.mean, 6.0) << "mean brightness " << b.mean << "/255: the default view is (nearly) black";
  EXPECT_LE(b.clipped, 0.05) << b.clipped * 100 << "% of pixels clipped";
  std::cout << fmt::format("{}: mean {:.1f}/255, {:.2f}% clipped\n", GetParam().name, b.mean, b.clipped * 100);
}

INSTANTIATE_TEST_SUITE_P(Scenes, DefaultView,
                         ::testing::Values(ViewCase{"ClosedRoom", "generated/closed-room.gltf"},
                                           ViewCase{"SparseOutdoor", "generated/sparse-outdoor.gltf"},
                                           ViewCase{"SingleObject", "avocado/Avocado.gltf"},
                                           // In millimetres: lights fitted to the scene's scale (it was black).
                                           ViewCase{"MillimetreRoom", "hotel-room-lotus-carpet/scene.gltf"}),
                         [](const auto& info) { return info.param.name; });

bool inside(const Aabb& box, glm::vec3 p) {
  return glm::all(glm::greaterThan(p, box.min)) && glm::all(glm::lessThan(p, box.max));
}

// The room's interior is 0..6 x 0..3 x 0..5 m (make_scenes.py).
const Aabb kRoomInterior{glm::vec3(0.0f), glm::vec3(6.0f, 3.0f, 5.0f)};

TEST(DefaultCamera, GoesInsideAClosedRoomAndStaysOutsideAnObject) {
  const Scene room = loadGltfScene((kData / "generated/closed-room.gltf").string());
  const Camera inRoom = defaultCamera(room);
  EXPECT_TRUE(inside(kRoomInterior, inRoom.position))
      << fmt::format("camera at ({}, {}, {})", inRoom.position.x, inRoom.position.y, inRoom.position.z);
  EXPECT_GT(inRoom.position.y, 1.5f) << "not a view from above";

  const Scene avocado = loadGltfScene((kData / "avocado/Avocado.gltf").string());
  const Camera outside = defaultCamera(avocado);
  EXPECT_FALSE(inside(avocado.bounds, outside.position));
  EXPECT_GT(outside.position.y, avocado.bounds.center().y) << "not a view from above";

  Scene withOwn = avocado;
  withOwn.camera = Camera{.position = glm::vec3(1, 2, 3), .target = glm::vec3(0), .fovYDegrees = 40.0f};
  EXPECT_EQ(defaultCamera(withOwn).position, glm::vec3(1, 2, 3)) << "the scene's own camera comes first";
}

TEST(SurfaceLights, LieNearTheSurfacesOnTheRoomsInside) {
  const Scene room = loadGltfScene((kData / "generated/closed-room.gltf").string());
  const LightSet lights = placeLightsOnSurfaces({.count = 200, .seed = 4, .animate = false}, room);
  ASSERT_EQ(lights.size(), 200u);
  const float diagonal = glm::length(room.bounds.extent());
  // Inside the bounds, and all but a few inside the room: the slabs overlap at the edges, and a
  // point on a hidden strip (the floor under a wall) lifts into the wall.
  size_t outsideTheRoom = 0;
  for (size_t i = 0; i < lights.size(); ++i) {
    const glm::vec3 p = lights[i].position;
    ASSERT_TRUE(inside(room.bounds, p)) << "light " << i << " is outside the scene's bounds";
    outsideTheRoom += !inside(kRoomInterior, p);
    // Near a surface: within 10% of the diagonal of the floor, roof, a wall, the table or the cabinet.
    const glm::vec3 toWall = glm::abs(glm::min(p - kRoomInterior.min, kRoomInterior.max - p));
    auto toBox = [p](glm::vec3 lo, glm::vec3 hi) { return glm::length(glm::max(glm::max(lo - p, p - hi), 0.0f)); };
    const float nearest = std::min({toWall.x, toWall.y, toWall.z, toBox({2.2f, 0.0f, 1.8f}, {3.8f, 0.78f, 2.8f}),
                                    toBox({0.1f, 0.0f, 3.6f}, {0.7f, 1.8f, 4.8f})});
    EXPECT_LE(nearest, 0.1f * diagonal + 1e-3f) << "light " << i;
  }
  std::cout << outsideTheRoom << " of " << lights.size() << " lights inside the walls\n";
  EXPECT_LE(outsideTheRoom, lights.size() * 3 / 20) << "lights outside the room, on the far side of its walls";
  // Weighted by area: the floor (30 m^2 of the room's 126) gets roughly its share.
  size_t nearFloor = 0;
  for (const PointLight& l : lights.lights()) nearFloor += l.position.y < 0.11f * diagonal && l.position.y < 1.5f;
  EXPECT_GT(nearFloor, 20u);
  EXPECT_LT(nearFloor, 120u);
  // Deterministic for a seed, and the seed matters.
  const LightSet again = placeLightsOnSurfaces({.count = 200, .seed = 4, .animate = false}, room);
  const LightSet other = placeLightsOnSurfaces({.count = 200, .seed = 5, .animate = false}, room);
  EXPECT_EQ(again[17].position, lights[17].position);
  EXPECT_NE(other[17].position, lights[17].position);
}

// Fitted to the scene (no radius, intensity or attenuation given): the same room modelled in
// millimetres gets the same lights, 1,000 times as far apart and reaching 1,000 times as far, and
// with 100 times the count each reaches a tenth as far (about 8 lights a surface point).
TEST(SurfaceLights, AreFittedToTheScenesScaleAndCount) {
  const Scene room = loadGltfScene((kData / "generated/closed-room.gltf").string());
  Scene millimetres = room;
  for (Vertex& v : millimetres.vertices) v.position *= 1000.0f;
  millimetres.bounds = {room.bounds.min * 1000.0f, room.bounds.max * 1000.0f};
  const LightSet metres = placeLightsOnSurfaces({.count = 64, .seed = 2}, room);
  const LightSet mm = placeLightsOnSurfaces({.count = 64, .seed = 2}, millimetres);
  ASSERT_EQ(mm.size(), metres.size());
  const float diagonal = glm::length(room.bounds.extent());
  for (size_t i = 0; i < metres.size(); ++i) {
    EXPECT_LE(glm::length(mm[i].position - metres[i].position * 1000.0f), 1e-3f * diagonal * 1000.0f) << i;
    EXPECT_NEAR(effectiveRange(mm[i]), 1000.0f * effectiveRange(metres[i]), 1e-3f * effectiveRange(mm[i])) << i;
    EXPECT_EQ(mm[i].falloff, LightFalloff::InverseSquareWindow);
  }
  // sqrt(8 A / (pi N)) over the area of every triangle (the walls' outsides too: 311 m^2).
  double area = 0.0;
  for (size_t k = 0; k + 2 < room.indices.size(); k += 3) {
    const glm::vec3 a = room.vertices[room.indices[k]].position;
    area += 0.5 * glm::length(glm::cross(room.vertices[room.indices[k + 1]].position - a,
                                         room.vertices[room.indices[k + 2]].position - a));
  }
  const float range = effectiveRange(metres[0]);
  EXPECT_NEAR(range, std::sqrt(8.0 * area / (3.14159265 * 64.0)), 1e-3 * range) << "area " << area;
  const LightSet many = placeLightsOnSurfaces({.count = 6400, .seed = 2}, room);
  EXPECT_NEAR(effectiveRange(many[0]), 0.1f * range, 1e-3f * range);
  // Any of range, intensity or attenuation given: the seed's lights, as LightSet::procedural.
  const LightSet given = placeLightsOnSurfaces({.count = 64, .seed = 2, .radius = 3.0f}, room);
  EXPECT_EQ(given[0].falloff, LightFalloff::Attenuation);
  EXPECT_EQ(given[0].range, 3.0f);
}

// A scene with lights of its own gets generated lights only when --lights is given; the banner
// says how many came from the file and how many were generated.
TEST(SceneLights, GetGeneratedLightsOnlyWhenAsked) {
  ScratchDir dir;
  // The room with one KHR_lights_punctual point light under its roof.
  nlohmann::json gltf = nlohmann::json::parse(readFile(kData / "generated/closed-room.gltf"));
  gltf["extensionsUsed"] = {"KHR_lights_punctual"};
  gltf["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 5.0}}};
  gltf["nodes"].push_back({{"name", "lamp"}, {"translation", {3.0, 2.5, 2.5}},
                           {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  gltf["scenes"][0]["nodes"].push_back(gltf["nodes"].size() - 1);
  writeFile(dir / "lit-room.gltf", gltf.dump());
  const std::vector<std::string> base = {"render", "--scene", (dir / "lit-room.gltf").string(), "--size", "32x32",
                                         "--frames", "1", "--out", (dir / "o.png").string()};
  CliResult own = runCli(base);
  ASSERT_EQ(own.exitCode, 0) << own.err;
  EXPECT_NE(own.out.find("lights: 0 generated (seed 1, near the surfaces) + 1 from the scene file"), std::string::npos)
      << own.out;
  std::vector<std::string> more = base;
  more.insert(more.end(), {"--lights", "8"});
  CliResult both = runCli(more);
  ASSERT_EQ(both.exitCode, 0) << both.err;
  EXPECT_NE(both.out.find("lights: 8 generated (seed 1, near the surfaces) + 1 from the scene file"), std::string::npos)
      << both.out;
}

}  // namespace
}  // namespace unilight::test
