// The shading loop of the techniques that light in compute (deferred, visibility,
// visibility-compute): a workgroup is one tile, and every covered pixel sums the tile's list in
// list order (the brute-force order), so each light is read once per tile, not once per pixel.
// Two ways to hand a light to the tile's pixels, picked per device (TileShading,
// src/techniques/tile_shading.h) and giving the same image:
//  - shared memory (kShadeLanes 0): the workgroup stages UL_SHADE_BATCH lights, a barrier, then
//    every pixel reads them;
//  - subgroup lanes (kShadeLanes n): lane j of each subgroup loads light first + j and broadcasts
//    it to the others, no barrier. On lavapipe (llvmpipe runs a subgroup as one 8-wide SIMD
//    register) a load inside a loop is one scalar load per lane and component, so staging cost a
//    light's components x 8 loads per light and subgroup; lanes cost its components, and a
//    broadcast is one extract (docs/benchmarks.md, lavapipe 2026-12-15).
//  The lights' kinds are the pipeline's UL_SPEC_LIGHT_KINDS (lighting.glsl): a list never holds a
//  directional light, and the kinds a set lacks compile away.
// Either way, on CPU devices (kSubgroupSkip), each subgroup evaluates only the lights whose sphere
// meets the box of its covered surface points (subgroupPointBox below): the others add nothing at
// any of its pixels. GPUs walk every list light: there the ballot cost more than it skipped (H200,
// 2026-12-15: lighting 3-8% slower with it, deferred and visibility-compute, 1k to 1M lights).
// The shading model is lighting.glsl's shadingModel() (a specialization constant where the
// technique knows it): llvmpipe runs both sides of every branch, so a specular term switched off
// by a uniform still cost its pow per evaluation.
// The staged lights take 48 bytes of shared memory each for point lights of one falloff, not 96:
// on the H100 the 24 KiB workgroups of all six parts held visibility-compute's lighting at 6.39 ms
// at 1M lights, 3.77 with 12 KiB (docs/benchmarks.md, 2026-12-15).
// Include after the light-list bindings (lightListCounts, lightLists), lighting.glsl and
// light_lists.glsl; call from uniform control flow (barriers, subgroup broadcasts).
#ifndef UNILIGHT_TILE_LIGHT_LOOP_GLSL
#define UNILIGHT_TILE_LIGHT_LOOP_GLSL
#include "surface_point.glsl"
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require

layout(constant_id = UL_SPEC_SHADE_LANES) const uint kShadeLanes = 0u;
layout(constant_id = UL_SPEC_SUBGROUP_SKIP) const uint kSubgroupSkip = 1u;

// The staged lights, a part an array: a pipeline stores and reads only the parts its light kinds
// need (lighting.glsl's kindsNeed*), 48 bytes a light for point lights of one falloff.
// The parts a pipeline never reads get one slot: the NVIDIA driver keeps a declared shared array
// whether or not it is used (24 KiB a workgroup for all six, 12 KiB for the three).
const uint kDirectionSlots = 1u + UL_KINDS_NEED_DIRECTION(kListLightKinds) * (UL_SHADE_BATCH - 1u);
const uint kConeSlots = 1u + UL_KINDS_NEED_CONE(kListLightKinds) * (UL_SHADE_BATCH - 1u);
const uint kKindSlots = 1u + UL_KINDS_NEED_KIND(kListLightKinds) * (UL_SHADE_BATCH - 1u);
shared vec4 sLightSphere[UL_SHADE_BATCH], sLightColor[UL_SHADE_BATCH], sLightAttenuation[UL_SHADE_BATCH];
shared vec4 sLightDirection[kDirectionSlots], sLightCone[kConeSlots];
shared uvec4 sLightKind[kKindSlots];

void stageListLight(uint slot, GpuPointLight l) {
  sLightSphere[slot] = l.positionRange;
  sLightColor[slot] = l.color;
  sLightAttenuation[slot] = l.attenuation;
  if (kindsNeedDirection(kListLightKinds)) sLightDirection[slot] = l.direction;
  if (kindsNeedCone(kListLightKinds)) sLightCone[slot] = l.cone;
  if (kindsNeedKind(kListLightKinds)) sLightKind[slot] = l.kind;
}
GpuPointLight stagedListLight(uint slot) {
  return GpuPointLight(sLightSphere[slot], sLightColor[slot], sLightAttenuation[slot],
                       kindsNeedDirection(kListLightKinds) ? sLightDirection[slot] : vec4(0.0),
                       kindsNeedCone(kListLightKinds) ? sLightCone[slot] : vec4(0.0),
                       kindsNeedKind(kListLightKinds) ? sLightKind[slot] : uvec4(0u));
}
// Lane j's light, broadcast to the subgroup (only the parts the kinds need).
GpuPointLight broadcastListLight(GpuPointLight l, uint j) {
  return GpuPointLight(subgroupBroadcast(l.positionRange, j), subgroupBroadcast(l.color, j),
                       subgroupBroadcast(l.attenuation, j),
                       kindsNeedDirection(kListLightKinds) ? subgroupBroadcast(l.direction, j) : vec4(0.0),
                       kindsNeedCone(kListLightKinds) ? subgroupBroadcast(l.cone, j) : vec4(0.0),
                       kindsNeedKind(kListLightKinds) ? subgroupBroadcast(l.kind, j) : uvec4(0u));
}


// This invocation's pixel of the workgroup's 16x16 tile. Where subgroups skip lights (CPU
// devices), laid out so that a subgroup's pixels are a compact block (4x2 for 8 lanes, 8x4 for 32,
// 8x8 for 64), not a row: the subgroup's point box below is then smaller, and fewer lights reach
// it (invocation index bits 0-1, 3 and 5 are x; bits 2, 4, 6 and 7 are y). GPUs, which walk every
// list light, take rows, the layout their tile loop was measured with on the H100 (2026-12-25,
// docs/benchmarks.md: rows alone changed nothing, deferred's 1M lights lit in 3.63 ms against 3.57).
uvec2 tilePixel() {
  uint i = gl_LocalInvocationIndex;
  if (kSubgroupSkip == 0u) return gl_WorkGroupID.xy * uint(UL_TILE_SIZE) + uvec2(i & 15u, i >> 4u);
  uint x = (i & 3u) | (((i >> 3u) & 1u) << 2u) | (((i >> 5u) & 1u) << 3u);
  uint y = ((i >> 2u) & 1u) | (((i >> 4u) & 1u) << 1u) | ((i >> 6u) << 2u);
  return gl_WorkGroupID.xy * uint(UL_TILE_SIZE) + uvec2(x, y);
}

// The subgroup's covered surface points as a box, so that a light whose sphere misses the box is
// skipped by the whole subgroup: lanes evaluate only the list's lights that reach one of them.
// A list is culled against the tile's box (16x16 pixels and their depth bounds); a subgroup's
// pixels are a part of the tile, and most of a list lies beyond the range of every one of them
// (about 70% of the list entries at a pixel, courtyard, 1M lights). Skipped lights are ones each
// lane's own range test (point_light.h) rejects: the sums are the same, in the same order.
struct PointBox {
  vec3 lo, hi;
  float slack;  // float error of the lanes' own tests against the box's: well above it
};
PointBox subgroupPointBox(bool covered, vec3 P) {
  const float kFar = 3.0e38;
  PointBox b;
  b.lo = subgroupMin(covered ? P : vec3(kFar));
  b.hi = subgroupMax(covered ? P : vec3(-kFar));  // no covered lane: lo > hi, which no light reaches
  vec3 m = max(abs(b.lo), abs(b.hi));
  b.slack = 1.0e-5 * max(m.x, max(m.y, m.z));
  return b;
}
// Whether the sphere (centre, radius) may reach a point of the box (conservative by its slack and
// the radius's 1e-4; NaN or infinite parts count as reaching).
bool sphereReachesPointBox(vec4 sphere, PointBox b) {
  if (b.lo.x > b.hi.x) return false;
  vec3 d = max(max(b.lo - sphere.xyz, sphere.xyz - b.hi), vec3(0.0));
  float c = max(abs(sphere.x), max(abs(sphere.y), abs(sphere.z)));
  return !(length(d) > sphere.w * 1.0001 + b.slack + 1.0e-5 * c);
}

// Whether a light whose culling sphere is `sphere` may add at P: false only where P lies beyond
// the sphere by more than float rounding, so the sum is the same without the light. A point
// light's sphere is its range: the squared distance against the squared radius, 1e-4 wide, is
// well within the rounding of its own test (point_light.h). A spot's sphere bounds its cone, whose
// apex may lie on the sphere: where the pipeline has spots, the radius also gets the slack of the
// coordinates' size (as sphereReachesPointBox's). NaN parts count as reaching.
bool mayReach(vec4 sphere, vec3 P) {
  vec3 d = P - sphere.xyz;
  float r = sphere.w * 1.0001;
  if (kindsNeedCone(kListLightKinds)) {
    vec3 m = max(abs(sphere.xyz), abs(P));
    r += 1.0e-5 * max(m.x, max(m.y, m.z));
  }
  return !(dot(d, d) > r * r);
}

// Word w of a ballot (a component picked by a constant, not a dynamic index: llvmpipe spills a
// dynamically indexed vector to memory).
uint ballotWord(uvec4 ballot, uint w) { return w == 0u ? ballot.x : w == 1u ? ballot.y : w == 2u ? ballot.z : ballot.w; }

void accumulateTileLightsShared(uint count, uint base, bool covered, vec3 P, SurfaceBrdf surface,
                                inout vec3 diffuse, inout vec3 specularSum) {
  PointBox box;
  if (kSubgroupSkip != 0u) box = subgroupPointBox(covered, P);
  for (uint first = 0u; first < count; first += UL_SHADE_BATCH) {
    uint k = first + gl_LocalInvocationIndex;
    if (k < count) stageListLight(gl_LocalInvocationIndex, loadLightOfKinds(lightLists[base + k], kListLightKinds));
    barrier();
    uint batch = min(uint(UL_SHADE_BATCH), count - first);
    if (kSubgroupSkip == 0u) {
      // The covered test outside the loop (H100, 2026-12-25: deferred's lighting at 1M lights
      // 3.57 -> 3.13 ms, with rows of pixels), and each light's staged sphere tested first, on
      // the squared distance: most of a list lies beyond the range at a given pixel, and those
      // lights then cost no square root and no read of their other parts.
      if (covered)
        for (uint j = 0u; j < batch; ++j)
          if (mayReach(sLightSphere[j], P)) accumulateListLightAt(stagedListLight(j), P, surface, diffuse, specularSum);
    } else {
      for (uint part = 0u; part < batch; part += gl_SubgroupSize) {
        uint mine = part + gl_SubgroupInvocationID;
        uvec4 reach = subgroupBallot(mine < batch && sphereReachesPointBox(sLightSphere[mine], box));
        for (uint w = 0u; w * 32u < gl_SubgroupSize; ++w) {
          for (uint bits = ballotWord(reach, w); bits != 0u; bits &= bits - 1u) {
            uint j = part + w * 32u + uint(findLSB(bits));
            // The lane's own sphere test first, as the walk above (only GPUs stage and skip).
            if (covered && mayReach(sLightSphere[j], P)) accumulateListLightAt(stagedListLight(j), P, surface, diffuse, specularSum);
          }
        }
      }
    }
    barrier();
  }
}

// The broadcast's lane is dynamically uniform (SPIR-V 1.5): a loop over the ballot's lanes. On
// llvmpipe a loop stops once every lane is done, where an unrolled statement per lane ran all of
// them, masked: at one light a tile the lighting pass took 112 CPU ms unrolled, 63 as a loop (no
// change at 10k; docs/benchmarks.md, lavapipe 2026-12-15, branch cpu3). llvmpipe runs both sides of
// a branch, so the lanes' own range tests saved nothing there: the ballot skips the light itself.
void accumulateTileLightsLanes(uint count, uint base, bool covered, vec3 P, SurfaceBrdf surface,
                               inout vec3 diffuse, inout vec3 specularSum) {
  PointBox box = subgroupPointBox(covered, P);
  uint lanes = min(kShadeLanes, gl_SubgroupSize);
  for (uint first = 0u; first < count; first += lanes) {
    // Lanes past the list's end load its last light, which no step below reads.
    GpuPointLight mine =
        loadLightOfKinds(lightLists[base + min(first + gl_SubgroupInvocationID, count - 1u)], kListLightKinds);
    uint batch = min(lanes, count - first);
    if (kSubgroupSkip == 0u) {
      for (uint j = 0u; j < batch; ++j)
        accumulateListLightAt(broadcastListLight(mine, j), P, surface, diffuse, specularSum);
      continue;
    }
    // lanes <= UL_MAX_SHADE_LANES (16): the ballot's first word holds them all.
    uint reach = subgroupBallot(gl_SubgroupInvocationID < batch && sphereReachesPointBox(mine.positionRange, box)).x;
    for (; reach != 0u; reach &= reach - 1u) {
      accumulateListLightAt(broadcastListLight(mine, uint(findLSB(reach))), P, surface, diffuse, specularSum);
    }
  }
}

// Sums the tile's lights at P into diffuse and specularSum; returns the list's length, the lights
// each covered pixel evaluated. With lanes, uncovered pixels evaluate them too (a broadcast needs
// every lane), and their sums are never used.
uint accumulateTileLights(bool covered, vec3 P, SurfaceBrdf surface, out vec3 diffuse, out vec3 specularSum) {
  surface.model = shadingModel();
  uint list = gl_WorkGroupID.y * frame.cullGrid.x + gl_WorkGroupID.x;
  uint count = lightListCounts[list];
  uint base = listFirstEntry(list);
  diffuse = vec3(0.0);
  specularSum = vec3(0.0);
  if (covered) accumulateDirectionalLights(P, surface, diffuse, specularSum);
  if (kShadeLanes == 0u)
    accumulateTileLightsShared(count, base, covered, P, surface, diffuse, specularSum);
  else
    accumulateTileLightsLanes(count, base, covered, P, surface, diffuse, specularSum);
  return count;
}

// A pixel of a tile lit by its list: the colour to store (black where nothing covers it); records
// the lights it evaluated for the light-count view (its list's and the directional ones). Every pixel of the workgroup calls it, inside
// the image or not (the barriers above).
vec3 shadeTilePixel(bool inside, bool covered, uvec2 pixel, SurfacePoint s) {
  vec3 diffuse, specularSum;
  uint count = accumulateTileLights(covered, s.P, surfaceBrdf(s), diffuse, specularSum);
  if (inside) recordLightCount(pixel, covered ? count + frame.counts.y : 0u);
  if (!covered) return vec3(0.0);
  return composeShaded(shadingModel(), s.albedo, s.metallic, s.occlusion, s.emissive, frame.shading.x, diffuse,
                       specularSum, s.specularStrength);
}
#endif
