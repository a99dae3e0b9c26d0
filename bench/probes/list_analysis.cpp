// Probe: how tight are deferred's tile lists, and what would a subgroup or a smaller tile walk?
// Renders the courtyard (bench's fixed set-up: lights moving, range R) on the first Vulkan device,
// reads back deferred's tile lists and depth, and counts per covered pixel, on the CPU:
//   exact      lights of its list whose range reaches its surface point (the bench's exact count);
//   list       its tile's list length (what the tile loop walks);
//   tile       lights of the list that reach one covered pixel of the tile (a perfect 16x16 list);
//   8x8, 8x4   the same for the 8x8 block and the 8x4 block (a 32-lane subgroup) holding it;
//   16x2       the same for the 16x2 row block (the GPUs' subgroup of 32 rows in the tile loop);
//   box8x4     lights whose sphere meets the box of the 8x4 block's surface points.
// A subgroup executes a light where one of its lanes needs it, so the blocks' counts, not the
// exact one, are what a branch in the loop saves down to.
// Build: see bench/probes/README.md.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/culling_reference.h"
#include "techniques/renderer.h"
#include "techniques/testing.h"
#include "unilight/unilight.h"

using namespace unilight;
namespace gs = unilight::gpu_shared;

int main(int argc, char** argv) {
  const uint64_t count = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000;
  const float radius = argc > 2 ? std::strtof(argv[2], nullptr) : 1.16f;
  const uint32_t width = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 1920;
  const uint32_t height = argc > 4 ? std::strtoul(argv[4], nullptr, 10) : 1080;
  Engine engine(EngineOptions{});
  Scene scene = makeCourtyardScene({.textureSize = 16});
  ProceduralLightOptions p;
  p.count = count;
  p.radius = radius;
  LightSet lights = LightSet::procedural(p, scene.bounds.min, scene.bounds.max);
  auto renderer = techniques::createRendererForTesting(
      engine, scene, {.technique = Technique::Deferred, .width = width, .height = height}, {});
  const Camera cam = defaultCamera(scene);
  renderer->renderFrame(cam, lights, 1.0 / 60.0);
  auto* tr = dynamic_cast<techniques::TechniqueRenderer*>(renderer.get());
  const auto c = tr->captureCulling();
  const gs::FrameUniforms& f = c.frame;
  const uint32_t T = c.culling.tileSize, tx = c.culling.tilesX, ty = c.culling.tilesY;
  std::vector<glm::vec4> spheres(c.lights.size());
  for (size_t i = 0; i < c.lights.size(); ++i) {
    core::ViewSphere s = core::viewSphereOf(f, c.lights[i]);
    spheres[i] = glm::vec4(glm::vec3(s.centre), float(s.radius));
  }
  double covered = 0, exact = 0, list = 0, tile = 0, b88 = 0, b84 = 0, r162 = 0, box84 = 0;
  std::vector<glm::vec3> P(T * T);
  std::vector<uint8_t> cov(T * T);
  for (uint32_t y = 0; y < ty; ++y)
    for (uint32_t x = 0; x < tx; ++x) {
      const auto& L = c.culling.lists[size_t(y) * tx + x];
      uint32_t n = 0;
      for (uint32_t q = 0; q < T * T; ++q) {
        uint32_t px = x * T + q % T, py = y * T + q / T;
        cov[q] = 0;
        if (px >= width || py >= height) continue;
        double d = c.depth[size_t(py) * width + px];
        if (!(d > 0.0)) continue;
        P[q] = glm::vec3(core::viewPositionFromDepth(f, glm::dvec2(px, py) + 0.5, d));
        cov[q] = 1;
        ++n;
      }
      if (!n) continue;
      covered += n;
      list += double(n) * L.size();
      // Blocks: 8x8 (4 a tile), 8x4 (8), 16x2 (8); their covered pixel counts and boxes.
      auto blockOf = [&](uint32_t q, uint32_t bw, uint32_t bh) { return (q / T / bh) * (T / bw) + (q % T) / bw; };
      uint32_t n88[4] = {}, n84[8] = {}, n162[8] = {};
      glm::vec3 lo[8], hi[8];
      for (int b = 0; b < 8; ++b) lo[b] = glm::vec3(1e30f), hi[b] = glm::vec3(-1e30f);
      for (uint32_t q = 0; q < T * T; ++q)
        if (cov[q]) {
          ++n88[blockOf(q, 8, 8)];
          uint32_t b = blockOf(q, 8, 4);
          ++n84[b];
          lo[b] = glm::min(lo[b], P[q]);
          hi[b] = glm::max(hi[b], P[q]);
          ++n162[blockOf(q, 16, 2)];
        }
      for (uint32_t i : L) {
        const glm::vec4 s = spheres[i];
        const glm::vec3 C(s);
        const float r2 = s.w * s.w;
        bool any = false, a88[4] = {}, a84[8] = {}, a162[8] = {};
        for (uint32_t q = 0; q < T * T; ++q) {
          if (!cov[q]) continue;
          glm::vec3 d = P[q] - C;
          if (glm::dot(d, d) <= r2) {
            exact += 1;
            any = true;
            a88[blockOf(q, 8, 8)] = true;
            a84[blockOf(q, 8, 4)] = true;
            a162[blockOf(q, 16, 2)] = true;
          }
        }
        if (any) tile += n;
        for (int b = 0; b < 4; ++b) b88 += a88[b] ? n88[b] : 0;
        for (int b = 0; b < 8; ++b) {
          b84 += a84[b] ? n84[b] : 0;
          r162 += a162[b] ? n162[b] : 0;
          if (n84[b]) {
            glm::vec3 d = glm::max(glm::max(lo[b] - C, C - hi[b]), glm::vec3(0.0f));
            if (glm::dot(d, d) <= r2) box84 += n84[b];
          }
        }
      }
    }
  // Coarse tiles (128 px): their lights (sphere within the sub-frustum over the coarse depth
  // range, exact: the GPU's test is looser), and per fine tile how many coarse entries a depth-bin
  // test (NB linear bins over the coarse range; a light's bins from its sphere's depth extent)
  // would leave for the sphere test.
  {
    const uint32_t CT = UL_COARSE_TILE_SIZE, per = CT / T;
    const uint32_t cx = (width + CT - 1) / CT, cy = (height + CT - 1) / CT;
    double mid32Walk = 0, fine32Walk = 0, mid64Walk = 0, fine64Walk = 0;
    double walked = 0, bins16 = 0, bins64 = 0, finalEntries = 0, coarseEntries = 0;
    for (uint32_t y = 0; y < cy; ++y)
      for (uint32_t x = 0; x < cx; ++x) {
        float z0 = 1e30f, z1 = 0;
        for (uint32_t j = y * per; j < std::min(ty, (y + 1) * per); ++j)
          for (uint32_t i = x * per; i < std::min(tx, (x + 1) * per); ++i) {
            const gs::TileDepth& d = c.culling.tileDepth[size_t(j) * tx + i];
            if (d.minDepthBits > d.maxDepthBits) continue;
            z0 = std::min(z0, std::bit_cast<float>(d.minDepthBits));
            z1 = std::max(z1, std::bit_cast<float>(d.maxDepthBits));
          }
        if (z0 > z1) continue;
        core::SubFrustum sf = core::subFrustumOf(f, glm::dvec2(x * CT, y * CT),
                                                 glm::dvec2(std::min(width, (x + 1) * CT), std::min(height, (y + 1) * CT)), z0, z1);
        std::vector<uint32_t> cl;
        for (uint32_t i = 0; i < spheres.size(); ++i)
          if (core::distanceSquared(sf, glm::dvec3(glm::vec3(spheres[i]))) <= double(spheres[i].w) * spheres[i].w) cl.push_back(i);
        coarseEntries += cl.size();
        // Mid tiles of M px inside this coarse tile: their list (exact sub-frustum over their depth range).
        for (uint32_t M : {32u, 64u}) {
          const uint32_t pm = M / T;
          double &midW = M == 32 ? mid32Walk : mid64Walk, &fineW = M == 32 ? fine32Walk : fine64Walk;
          for (uint32_t my = y * (CT / M); my < (y + 1) * (CT / M); ++my)
            for (uint32_t mx = x * (CT / M); mx < (x + 1) * (CT / M); ++mx) {
              float m0 = 1e30f, m1 = 0;
              uint32_t fineTiles = 0;
              for (uint32_t j = my * pm; j < std::min(ty, (my + 1) * pm); ++j)
                for (uint32_t i = mx * pm; i < std::min(tx, (mx + 1) * pm); ++i) {
                  const gs::TileDepth& d = c.culling.tileDepth[size_t(j) * tx + i];
                  if (d.minDepthBits > d.maxDepthBits) continue;
                  ++fineTiles;
                  m0 = std::min(m0, std::bit_cast<float>(d.minDepthBits));
                  m1 = std::max(m1, std::bit_cast<float>(d.maxDepthBits));
                }
              if (!fineTiles) continue;
              midW += cl.size();
              core::SubFrustum ms = core::subFrustumOf(f, glm::dvec2(mx * M, my * M),
                                                       glm::dvec2(std::min(width, (mx + 1) * M), std::min(height, (my + 1) * M)), m0, m1);
              size_t n = 0;
              for (uint32_t l : cl)
                if (core::distanceSquared(ms, glm::dvec3(glm::vec3(spheres[l]))) <= double(spheres[l].w) * spheres[l].w) ++n;
              fineW += double(n) * fineTiles;
            }
        }
        auto bin = [&](float z, int nb) { return std::clamp(int(std::floor((z - z0) / std::max(z1 - z0, 1e-6f) * nb)), 0, nb - 1); };
        for (uint32_t j = y * per; j < std::min(ty, (y + 1) * per); ++j)
          for (uint32_t i = x * per; i < std::min(tx, (x + 1) * per); ++i) {
            const gs::TileDepth& d = c.culling.tileDepth[size_t(j) * tx + i];
            if (d.minDepthBits > d.maxDepthBits) continue;
            float t0 = std::bit_cast<float>(d.minDepthBits), t1 = std::bit_cast<float>(d.maxDepthBits);
            walked += cl.size();
            finalEntries += c.culling.lists[size_t(j) * tx + i].size();
            for (uint32_t l : cl) {
              float lz0 = -spheres[l].z - spheres[l].w, lz1 = -spheres[l].z + spheres[l].w;
              if (bin(lz0, 16) <= bin(t1, 16) && bin(lz1, 16) >= bin(t0, 16)) ++bins16;
              if (bin(lz0, 64) <= bin(t1, 64) && bin(lz1, 64) >= bin(t0, 64)) ++bins64;
            }
          }
      }
    std::printf("fine pass per non-empty tile: coarse entries walked %.0f, after 16 bins %.0f, after 64 bins %.0f, "
                "list %.0f (coarse lists: %.0f entries)\n",
                walked / (tx * ty), bins16 / (tx * ty), bins64 / (tx * ty), finalEntries / (tx * ty), coarseEntries);
    std::printf("tests per fine tile of the grid: now %.0f; with 32 px mid tiles: mid pass %.0f + fine %.0f; "
                "with 64 px: mid %.0f + fine %.0f\n", walked / (tx * ty), mid32Walk / (tx * ty), fine32Walk / (tx * ty),
                mid64Walk / (tx * ty), fine64Walk / (tx * ty));
  }
  // Fine tests on the tile's lights (all lights whose sphere meets the tile's box over its depth
  // range, which the GPU's list holds with the mask's cut): the GPU's box and mask; side planes,
  // box and mask; the exact sub-frustum over each marked bin (the tightest 2.5D list).
  {
    double boxMask = 0, planesMask = 0, binSlabs = 0, rangeBox = 0, n = 0;
    for (uint32_t y = 0; y < ty; ++y)
      for (uint32_t x = 0; x < tx; ++x) {
        const gs::TileDepth& d = c.culling.tileDepth[size_t(y) * tx + x];
        if (d.minDepthBits > d.maxDepthBits) continue;
        const double z0 = std::bit_cast<float>(d.minDepthBits), z1 = std::bit_cast<float>(d.maxDepthBits);
        const glm::dvec2 p0(x * T, y * T), p1(std::min(width, (x + 1) * T), std::min(height, (y + 1) * T));
        core::SubFrustum sf = core::subFrustumOf(f, p0, p1, z0, z1);
        core::ViewBox box = core::boundingBoxOf(sf);
        std::vector<core::SubFrustum> slabs;
        for (uint32_t b = 0; b < 32; ++b)
          if (d.depthMask & (1u << b)) {
            glm::dvec2 r = core::depthBinRange(b, z0, z1);
            slabs.push_back(core::subFrustumOf(f, p0, p1, r.x, r.y));
          }
        ++n;
        for (uint32_t i : c.culling.lists[size_t(y) * tx + x]) {
          const glm::dvec3 C(glm::vec3(spheres[i]));
          const double r = spheres[i].w, r2 = r * r;
          const bool mask = (core::depthMaskOfRange(-C.z - r, -C.z + r, z0, z1) & d.depthMask) != 0;
          if (!mask) continue;
          if (core::distanceSquared(box, C) <= r2) ++boxMask;
          // side planes: the sub-frustum over all depths
          core::SubFrustum wide = sf;
          wide.z0 = std::max(1e-3, -C.z - r);
          wide.z1 = std::max(wide.z0, -C.z + r);
          if (core::distanceSquared(box, C) <= r2 && core::distanceSquared(wide, C) <= r2) ++planesMask;
          {
            // the box over the marked bins within the light's depth range only
            uint32_t m = core::depthMaskOfRange(-C.z - r, -C.z + r, z0, z1) & d.depthMask;
            glm::dvec2 a = core::depthBinRange(std::countr_zero(m), z0, z1), b = core::depthBinRange(31 - std::countl_zero(m), z0, z1);
            core::ViewBox nb = core::boundingBoxOf(core::subFrustumOf(f, p0, p1, a.x, b.y));
            if (core::distanceSquared(box, C) <= r2 && core::distanceSquared(wide, C) <= r2 && core::distanceSquared(nb, C) <= r2) ++rangeBox;
          }
          for (const auto& slab : slabs)
            if (core::distanceSquared(slab, C) <= r2) { ++binSlabs; break; }
        }
      }
    std::printf("fine tests, entries per non-empty tile: box+mask %.1f (GPU list %.1f), +side planes %.1f, "
                "+box of the light's marked bins %.1f, exact slabs of marked bins %.1f\n", boxMask / n, 0.0, planesMask / n,
                rangeBox / n, binSlabs / n);
  }
  std::printf("lights %llu radius %.3g %ux%u covered %.0f px\n", (unsigned long long)count, radius, width, height,
              covered);
  std::printf("per covered pixel: exact %.1f list %.1f tile %.1f 8x8 %.1f 8x4 %.1f 16x2 %.1f box8x4 %.1f\n",
              exact / covered, list / covered, tile / covered, b88 / covered, b84 / covered, r162 / covered,
              box84 / covered);
  std::printf("efficiency (exact / walked): list %.3f tile %.3f 8x8 %.3f 8x4 %.3f 16x2 %.3f box8x4 %.3f\n",
              exact / list, exact / tile, exact / b88, exact / b84, exact / r162, exact / box84);
  return 0;
}
