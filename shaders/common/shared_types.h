// The one definition of every structure, binding number and workgroup size that C++ and GLSL share.
// This header compiles as GLSL (included by shaders) and as C++ (included by src/), in the manner of
// nvpro_core: under C++ the GLSL vector types map to glm, and static_asserts in
// src/gpu/shared_layout_check.cpp pin sizes and offsets to the std430/std140 rules.
#ifndef UNILIGHT_SHARED_TYPES_H
#define UNILIGHT_SHARED_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace unilight::gpu_shared {
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
using uint = uint32_t;
#endif

// ---- Descriptor set 0: the frame set, owned by the renderer (what every technique reads) ----
#define UL_FRAME_SET 0
#define UL_BINDING_FRAME 0          // uniform FrameUniforms
#define UL_BINDING_LIGHTS 1         // buffer vec4[]: world position + range per light at the frame's time, written on the GPU from the motion (light_motion.h)
#define UL_BINDING_MATERIALS 2      // readonly buffer GpuMaterial[]
#define UL_BINDING_LIGHT_PARAMS 3   // readonly buffer GpuLightParams[]: uploaded only when the light set changes
#define UL_BINDING_LIGHT_COUNT 13   // buffer uint[] per pixel: lights evaluated (light-count view; the resolve reads it)
#define UL_BINDING_FIRST_LIGHTS 20   // uniform vec4[UL_MAX_UNROLLED_LIGHTS]: UL_BINDING_LIGHTS' first entries (unified's unrolled loop)
#define UL_BINDING_FIRST_LIGHT_PARAMS 21 // uniform GpuLightParams[UL_MAX_UNROLLED_LIGHTS]: UL_BINDING_LIGHT_PARAMS' first entries
#define UL_MAX_UNROLLED_LIGHTS 16   // unified on CPU devices: light counts up to this run an unrolled loop (UL_SPEC_UNROLLED_LIGHTS)
#define UL_MAX_VARYING_LIGHTS 8     // ... and the first this many, when they are point lights of one falloff, reach its fragment shader as flat varyings
#define UL_VARYING_LIGHTS_LOCATION 4 // their locations, after surface_varyings.glsl's (src/techniques/unified/first_lights.glsl):
#define UL_VARYING_TAILS_LOCATION (UL_VARYING_LIGHTS_LOCATION + 2 * UL_MAX_VARYING_LIGHTS)  // two vec4 a light, then its A1, A2
#define UL_VARYING_MATERIAL_LOCATION (UL_VARYING_TAILS_LOCATION + UL_MAX_VARYING_LIGHTS / 2) // then the material and camera
#define UL_VARYING_LOCATIONS_END (UL_VARYING_MATERIAL_LOCATION + 6)
#define UL_BINDING_LIGHT_MOTION 17  // readonly buffer GpuLightMotion[]: base position, range and motion; uploaded only where the light set changed

// ---- Descriptor set 2: each technique's own set, created, written and bound by the technique --
// A technique declares only the bindings below that it uses (the culled ones hold their culler's
// outputs, TechniqueCuller::outputBindings). The light culler's own set (src/culling/) reuses
// these numbers in its set 0: culling.glsl takes the set from UL_CULLING_SET.
#define UL_TECHNIQUE_SET 2
#define UL_BINDING_LIGHT_INDICES 4  // buffer uint[]: light lists (per chunk, or every tile/cluster list packed end to end)
#define UL_BINDING_LIGHT_GRID 5     // buffer uint[]: lights in each tile/cluster list, then each list's first entry
#define UL_BINDING_LIST_STATE 6     // buffer ListState: longest lists and the overflow report
#define UL_BINDING_DEPTH 7          // sampler2D: depth (pre-pass or G-buffer)
#define UL_BINDING_GBUFFER_ALBEDO 8 // sampler2D: G-buffer albedo + shininess
#define UL_BINDING_GBUFFER_NORMAL 9 // sampler2D: G-buffer world normal + specular strength
#define UL_BINDING_HDR_OUT 10       // image2D rgba16f: lighting result written by compute
#define UL_BINDING_COARSE_LISTS 11  // buffer uint[]: coarse-tile counts, then coarse lists
#define UL_BINDING_TILE_DEPTH 12    // buffer TileDepth[] per tile (+ coarse tiles after them)
#define UL_BINDING_GBUFFER_POSITION 14 // sampler2D rgba32f: G-buffer world position (the raster's own P)
#define UL_BINDING_VIEW_SPHERES 15  // buffer vec4[]: each light's culling sphere in view space, once a frame
#define UL_BINDING_VISIBILITY_BUFFER 16 // buffer uvec2[] per pixel (compute raster): x triangle + 1, y depth bits
#define UL_BINDING_GBUFFER_SURFACE 17  // sampler2D: G-buffer metallic, roughness, occlusion (pbr)
#define UL_BINDING_GBUFFER_EMISSIVE 18 // sampler2D: G-buffer emissive radiance
#define UL_BINDING_LIST_SCRATCH 19  // buffer uint[]: the culler's own: each list's first cullSegments.z entries, before its place is known

// ---- Deferred lighting's own set (unilight::DeferredLighting, src/techniques/deferred/) ---------
// Its pipeline's one set, at 0 (the frame set's index, as lighting.glsl declares the frame and
// lights there), holding the set-0 and set-2 numbers above that the lighting reads: FRAME (its own
// uniforms), LIGHTS, LIGHT_PARAMS, LIGHT_COUNT, LIGHT_INDICES, LIGHT_GRID, DEPTH, GBUFFER_*, HDR_OUT.
#define UL_DEFERRED_SET 0

// ---- Descriptor set 1: one per material (bound per draw) -------------------------------------
#define UL_MATERIAL_SET 1
#define UL_MATERIAL_BINDING_BASE_COLOR 0  // sampler2D, sRGB
#define UL_MATERIAL_BINDING_NORMAL 1      // sampler2D, tangent-space normal map
#define UL_MATERIAL_BINDING_METALLIC_ROUGHNESS 2  // sampler2D, linear: g roughness, b metallic (glTF)
#define UL_MATERIAL_BINDING_OCCLUSION 3   // sampler2D, linear: r ambient occlusion (glTF)
#define UL_MATERIAL_BINDING_EMISSIVE 4    // sampler2D, sRGB: emissive colour

// ---- Descriptor set 1 of the visibility technique's shading pass ------------------------------
#define UL_VIS_SET 1
#define UL_VIS_BINDING_VERTICES 0   // buffer float[]: the scene's Vertex array, 12 floats each
#define UL_VIS_BINDING_INDICES 1    // buffer uint[]: the index buffer
#define UL_VIS_BINDING_TRIANGLE_MATERIALS 2  // buffer uint[]: material of each triangle
#define UL_VIS_BINDING_VISIBILITY 3 // usampler2D r32ui: triangle index + 1 per pixel (0: nothing)
#define UL_VIS_BINDING_TEXTURES 4   // sampler2D[UL_VIS_MAX_TEXTURES]: every scene texture
#define UL_VIS_MAX_TEXTURES 24      // within lavapipe's 32 samplers per stage, with the visibility image
#define UL_VIS_MAX_MATERIALS 256    // materials a tile can name (bit mask in shared memory)
#define UL_VERTEX_FLOATS 12         // sizeof(Vertex) / 4

// ---- The compute rasterizer (visibility-compute) ---------------------------------------------
// Setup: one invocation per scene triangle clips it (near plane, guard band), snaps it to the
// subpixel grid and appends its pieces and their 16x16-pixel blocks; raster: one workgroup per
// block tests its pixels with exact integer edge functions (top-left rule) and keeps the nearest
// (depth << 32 | triangle + 1) with a 64-bit atomicMax.
#define UL_SWR_SETUP_WORKGROUP 64   // triangles per setup workgroup
#define UL_SWR_BLOCK 16             // pixels per raster block side (one invocation a pixel)
#define UL_SWR_SUBPIXEL_BITS 8      // the subpixel grid (as subPixelPrecisionBits on NVIDIA and lavapipe)
#define UL_SWR_GUARD_BAND 16384.0   // pixels beyond the viewport before a triangle is clipped in x/y
#define UL_SWR_DISPATCH_WIDTH 32768 // raster workgroups per row of the indirect dispatch
#define UL_SWR_SET 1
#define UL_SWR_BINDING_VERTICES 0   // buffer float[]: the scene's Vertex array
#define UL_SWR_BINDING_INDICES 1    // buffer uint[]
#define UL_SWR_BINDING_TRIANGLES 2  // buffer RasterTriangle[]: set-up pieces
#define UL_SWR_BINDING_BLOCKS 3     // buffer uvec2[]: (piece, block index within its box) to raster
#define UL_SWR_BINDING_STATE 4      // buffer RasterState
#define UL_SWR_BINDING_VISIBILITY 5 // buffer uint64_t[] per pixel: the visibility buffer it writes (depth << 32 | triangle + 1)
#define UL_SWR_BINDING_BACK_FACE_CULL 6 // buffer uint[]: bit t set if triangle t is single-sided (glTF: its back face is not drawn)
#define UL_SWR_BINDING_TRIANGLE_MATERIALS 7 // buffer uint[]: material of each triangle (alphaMode MASK's alpha test), or:
#define UL_SWR_UNDRAWN_TRIANGLE 0xFFFFFFFFu  // a triangle of the index buffer that no draw holds (not rasterized)
#define UL_SWR_BINDING_TEXTURES 8    // sampler2D[UL_VIS_MAX_TEXTURES]: every scene texture (MASK's base-colour alpha)

// ---- Shared pass descriptor set (resolve and light-count view) -------------------------------
#define UL_RESOLVE_BINDING_HDR 0    // rgba16f storage image: the frame's lighting result
#define UL_RESOLVE_BINDING_EXPOSURE_UNIFORM 1 // uniform ExposureState: the auto-exposure result, as the resolve reads it
#define UL_RESOLVE_BINDING_COUNT 2  // buffer uint[]: lights evaluated per pixel (debug view)
#define UL_RESOLVE_WORKGROUP 8      // resolve runs in 8x8 workgroups
#define UL_RESOLVE_PIXELS_X 4       // pixels of a row each resolve invocation writes (one uvec4 of display words)
#define UL_RESOLVE_BINDING_EXPOSURE 3 // buffer ExposureState: the auto-exposure result (read with UL_RESOLVE_AUTO_EXPOSURE)
#define UL_RESOLVE_BINDING_PARTIALS 4 // buffer vec2[]: per-workgroup sum of log luminance and pixel count
// The resolve writes packed RGBA8 words to a buffer that a copy moves into the display image:
// lavapipe's storage-image stores cost ~5x its buffer stores (measured in the commit that made this).
#define UL_RESOLVE_BINDING_DISPLAY_WORDS 5 // buffer uvec4[]: RGBA8 display words, rows padded to UL_RESOLVE_PIXELS_X
#define UL_RESOLVE_BINDING_SRGB_TABLE 6 // uniform uvec4[UL_SRGB_TABLE_SIZE / 4]: the sRGB encoding's buckets (tonemap.h)
#define UL_RESOLVE_BINDING_DISPLAY_IMAGE 7 // rgba8 storage image: the display image, written directly on GPUs (UL_SPEC_RESOLVE_TO_IMAGE)
#define UL_RESOLVE_BINDING_SRGB_TABLE_STORAGE 8 // buffer uvec4[]: the same table as a storage buffer, as GPUs read it (UL_SPEC_SRGB_TABLE_STORAGE)
#define UL_SRGB_TABLE_SIZE 4096     // buckets over [0, 1]: each narrower than the closest two 8-bit sRGB thresholds

// Tone curves (the resolve's UL_SPEC_TONEMAP), applied to the exposed HDR colour before sRGB encoding.
#define UL_TONEMAP_NONE 0u          // clamp to [0, 1] (the seed's display transform)
#define UL_TONEMAP_ACES 1u          // ACES filmic, Narkowicz's 2015 fit
#define UL_TONEMAP_PBR_NEUTRAL 2u   // Khronos PBR Neutral (2024)
#define UL_TONEMAP_AGX 3u           // AgX (Sobotka), as Blender 4 / three.js apply it

// Auto exposure: a reduction over the HDR image, then one workgroup that turns it into an exposure.
#define UL_EXPOSURE_TILE_X 64       // pixels a reduce workgroup covers across (one invocation a column; CPU devices: a subgroup's width)
#define UL_EXPOSURE_TILE_Y 16       // pixels each reduce invocation sums down its column
#define UL_EXPOSURE_FINAL_WORKGROUP 256
#define UL_EXPOSURE_MIN_LUMINANCE 1.0e-4f // pixels darker than this (the unlit background) are left out

// ---- Light culling ---------------------------------------------------------------------------
// Two levels: lights are first culled per coarse tile (128 px, whole light set), then per tile
// or cluster (only the coarse tile's list): the cost follows lights near the view, not N x tiles.
#define UL_TILE_SIZE 16             // pixels per tile side: tiled and deferred
#define UL_CLUSTER_TILE_SIZE 32     // pixels per cluster side: clustered
#define UL_COARSE_TILE_SIZE 128     // pixels per coarse tile side
#define UL_CLUSTER_SLICES 24        // exponential depth slices for clustered shading
#define UL_CULL_WORKGROUP 64        // invocations of a fine (tile/cluster) culling workgroup (a step tests this x UL_SPEC_CULL_LANE_ITEMS lights); GPUs' fine pass: the culler's kGpuListsWorkgroup
#define UL_COARSE_WORKGROUP 64      // invocations of a coarse culling workgroup (>= UL_CULL_WORKGROUP)
#define UL_CULL_ITEMS 4             // lights each culling invocation tests per step (loads in flight)
#define UL_COARSE_SEGMENT 4096      // lights per coarse-culling workgroup: many workgroups per coarse tile (CPU devices; GPUs: the culler's kGpuSegmentLights)
// A coarse list entry: the light's index in bits 0-19 (kMaxLights is 2^20), then the rectangle of
// the coarse tile's cells (fine tiles, or cluster tiles) its sphere's side planes reach, 3 bits each:
// first column, last column, first row, last row (culling.glsl's packCoarseEntry), where
// UL_SPEC_CULL_CELL_TEST is on; else the bare index.
#define UL_COARSE_ENTRY_INDEX_BITS 20
#define UL_COARSE_ENTRY_CELL_BITS 3
#define UL_DEPTH_MASK_BINS 32       // 2.5D culling: depth bins per tile, one bit each
#define UL_SHADE_BATCH 256          // deferred: lights staged in shared memory per step
#define UL_ANIMATE_WORKGROUP 64     // lights per workgroup of GpuLights' animation pass (src/lights/animate_lights.comp)
#define UL_EXACT_COUNT_WORKGROUP 8  // pixels per side of a workgroup of the exact light count (src/lights/exact_light_count.comp)

// Specialization constant ids
#define UL_SPEC_LIGHTS_PER_PASS 0   // normalmap: K, the lights one pass carries in interpolators
#define UL_SPEC_COUNT_LIGHTS 1      // 1: write lights-evaluated-per-pixel into the count buffer
#define UL_SPEC_CULL_MODE 2         // culling: 0 tiles with depth bounds, 1 clusters (depth slices)
#define UL_SPEC_DEPTH_SOURCE 3      // tile depth: 0 the depth image, 1 the compute raster's buffer
#define UL_SPEC_SHADE_LANES 4       // tile light loop: 0 lights staged in shared memory, n: n lanes of a subgroup hold them
#define UL_SPEC_SPECULAR 5          // lighting's shading model: 0 Lambert, 1 Blinn-Phong, 3 PBR, 2 the frame's flags.y
#define UL_MAX_SHADE_LANES 16       // tile light loop: the most subgroup lanes one step broadcasts
#define UL_SPEC_CULL_GROUP 6        // coarse and fine culling: invocations of a workgroup (default UL_COARSE_WORKGROUP, UL_CULL_WORKGROUP)
// llvmpipe ends a shader invocation's loops once they have run 65535 iterations in all, every loop
// together (LP_MAX_TGSI_LOOP_ITERATIONS; a loop costs its iterations + 1, run under a false branch
// too): a fine culling workgroup that walks a coarse list of 550k lights (1M courtyard lights)
// met it. On CPU devices the culler compiles the loop over subgroups away and tests several
// lights a lane per step, so a step costs one iteration for UL_SPEC_CULL_LANE_ITEMS lights.
#define UL_SPEC_CULL_ONE_SUBGROUP 20 // coarse and fine culling: 1 the workgroup is one subgroup (CPU devices), 0 any
#define UL_SPEC_CULL_LANE_ITEMS 21  // fine culling: lights each invocation tests per step (CPU devices 8, GPUs 4)
#define UL_MAX_CULL_LANE_ITEMS 8    // fine culling: the most lights an invocation tests per step (CPU devices' count)
#define UL_SPEC_CULL_BLOCK 22       // fine culling: a workgroup culls n x n tiles, or n x n depth slices of a cluster tile (1 or 2)
#define UL_MAX_CULL_BLOCK 2         // fine culling: the largest block side (its lists' pass bits fill a uint with UL_MAX_CULL_LANE_ITEMS)
#define UL_SPEC_CULL_CELL_TEST 23   // fine culling: 1 a coarse entry's rectangle of cells is tested before its sphere is read, 0 not (the default: light_culler.cpp says what the GPUs measured)
#define UL_SPEC_CULL_BITMASK 24     // coarse and fine culling: n > 0 chunks of n x 32 lights or coarse entries are tested with no barrier, the passing ones marked in a bitmask a list, then appended in order (GPUs); 0 steps of ordered appends (CPU devices; light_culler.cpp)
#define UL_CULL_BITMASK_CHUNK 16384 // UL_SPEC_CULL_BITMASK's largest chunk (GPUs' chunk): its bits take 2 KiB of shared memory a list
// The resolve's modes are fixed per renderer: as specialization constants the unused curves
// compile away (as a run-time switch, lavapipe ran every curve for every pixel).
#define UL_SPEC_TONEMAP 7           // resolve: UL_TONEMAP_*
#define UL_SPEC_AUTO_EXPOSURE 8     // resolve: 1 multiplies the exposure by ExposureState.exposure
#define UL_SPEC_HEATMAP 9           // resolve: 1 draws the light-count heat map instead of the lit image
// Which kinds of light a lighting pipeline can meet (a superset of the frame's): llvmpipe runs both
// sides of every branch, so the spot cone, the other falloff and the directional loop cost every
// evaluation unless compiled out. Default (a pipeline that does not set it): UL_LIGHT_KINDS_ALL.
#define UL_SPEC_LIGHT_KINDS 10      // lighting: UL_LIGHT_KINDS_* bits
#define UL_LIGHT_KINDS_SPOT 1u          // a spot light
#define UL_LIGHT_KINDS_DIRECTIONAL 2u   // a directional light
#define UL_LIGHT_KINDS_ATTENUATION 4u   // a point or spot light with UL_FALLOFF_ATTENUATION
#define UL_LIGHT_KINDS_WINDOW 8u        // a point or spot light with UL_FALLOFF_WINDOW
#define UL_LIGHT_KINDS_ALL 15u
// The parts of a light that lights of `kinds` need beyond position, range, colour and attenuation
// (48 bytes): a pipeline of point lights with one falloff reads no more, which halves what the
// culled loops load and stage per light (the H100 lighting passes ran 2x slower reading all 96).
// 1 or 0, in integer arithmetic so that specialization-constant expressions can use them too
// (tile_light_loop.glsl sizes its staging by them; such an expression cannot branch): SPOT is
// bit 0, DIRECTIONAL bit 1, the two falloffs bits 2 and 3 (kinds_pipeline.h asserts it).
#define UL_KINDS_NEED_DIRECTION(kinds) ((((kinds) & 3u) + 3u) / 4u)  // spot or directional
#define UL_KINDS_NEED_CONE(kinds) ((kinds) & 1u)                       // spot
#define UL_KINDS_NEED_KIND(kinds) /* spot, directional, or both falloffs */ \
  ((UL_KINDS_NEED_DIRECTION(kinds) + (((kinds) >> 2u) & ((kinds) >> 3u) & 1u) + 1u) / 2u)
// 1 where lights of `kinds` are point lights of one falloff, which need none of the three.
#define UL_KINDS_POINTS_OF_ONE_FALLOFF(kinds) \
  ((1u - UL_KINDS_NEED_DIRECTION(kinds)) * (1u - UL_KINDS_NEED_CONE(kinds)) * (1u - UL_KINDS_NEED_KIND(kinds)))
#define UL_SPEC_GBUFFER_SURFACE 11  // deferred lighting: 1 reads the G-buffer's PBR channels (surface, emissive), 0 has none
#define UL_SPEC_EXPOSURE_GROUP 12   // auto-exposure reduce: invocations of a workgroup (default UL_EXPOSURE_TILE_X; CPU devices: one subgroup)
#define UL_SPEC_RESOLVE_TO_IMAGE 13 // resolve: 1 stores into the display image (GPUs), 0 writes the words the copy moves there (CPU devices)
#define UL_SPEC_SRGB_TABLE_STORAGE 14 // resolve: 1 reads the sRGB table as a storage buffer (GPUs: with UL_SPEC_RESOLVE_TO_IMAGE), 0 as a uniform buffer (CPU devices)
#define UL_SPEC_SCENE_TEXTURES 15   // visibility's texture array: the slots the scene fills (sampleSceneTexture's cases past it compile away)
#define UL_SPEC_SUBGROUP_SKIP 16    // tile light loop: 1 each subgroup skips the list lights its points' box misses (CPU devices), 0 it walks them all (GPUs)
#define UL_SPEC_ALPHA_MASK 17       // forward and G-buffer fragment shaders, the compute raster's blocks: 1 the scene has an alphaMode MASK material (the shader may discard), 0 none (the depth test may run early; the cut-out test compiles away)
#define UL_SPEC_MATERIAL_TEXTURES 18 // the raster passes' and visibility's shading pass's material sampling: bit UL_MATERIAL_BINDING_k set where some material of the scene has a texture of its own in slot k (material.glsl: a clear bit reads the slot's 1x1 default as a constant)
#define UL_MATERIAL_TEXTURES_ALL 31u
#define UL_SPEC_UNROLLED_LIGHTS 19  // unified: n > 0 its loop is unrolled for exactly the frame's n lights, read from uniform buffers at constant offsets (CPU devices); 0 the loop over the frame's count

#define UL_DEFAULT_LIGHTS_PER_PASS 4
#define UL_MAX_LIGHTS_PER_PASS 8    // interpolator budget: 8 x vec3 + uv + view vector

// Frame flags (FrameUniforms.flags.x)
#define UL_FLAG_SPECULAR 1u

// Shading models (FrameUniforms.flags.y): the surface response of brdf.h
#define UL_SHADING_LAMBERT 0u
#define UL_SHADING_BLINN_PHONG 1u
#define UL_SHADING_PBR 2u

// Material alpha modes (GpuMaterial.modes.x), as glTF's alphaMode
#define UL_ALPHA_OPAQUE 0u
#define UL_ALPHA_MASK 1u
#define UL_ALPHA_BLEND 2u

// Light types (GpuLightParams.kind.x) and falloffs (kind.y): unilight::LightType, LightFalloff.
#define UL_LIGHT_POINT 0u
#define UL_LIGHT_SPOT 1u
#define UL_LIGHT_DIRECTIONAL 2u
#define UL_FALLOFF_ATTENUATION 0u   // att = 1 / (A0 + A1 d + A2 d^2), cut off at the range
#define UL_FALLOFF_WINDOW 1u        // glTF: att = clamp(1 - (d / range)^4, 0, 1)^2 / d^2
// Directional lights reach every pixel, so no list holds them: FrameUniforms carries their indices.
#define UL_MAX_DIRECTIONAL_LIGHTS 16
// A directional light's culling sphere is a point this far from the origin (metres): it touches no
// tile or cluster, and its view-space coordinates stay far inside a float's range.
#define UL_UNCULLED_DISTANCE 1.0e30

// A light (point, spot or directional). On the GPU it lives in arrays: positionRange in
// UL_BINDING_LIGHTS (written on the GPU each frame from GpuLightMotion), the rest (GpuLightParams)
// in UL_BINDING_LIGHT_PARAMS. Shaders assemble it with loadLight(i) (lighting.glsl), and take its
// position and range with lightPosition / lightRange (point_light.h): positionRange is the sphere
// the culling passes test, which is the light's own position and range only for point lights.
struct GpuPointLight {
  vec4 positionRange;   // xyz, w: the culling sphere's centre and radius (point: position, range)
  vec4 color;           // rgb: colour x intensity (directional: the illuminance), a: unused
  vec4 attenuation;     // x: A0, y: A1, z: A2 (att = 1 / (A0 + A1 d + A2 d^2)), w: unused
  vec4 direction;       // xyz: unit direction the light travels in (spot, directional), w: unused
  vec4 cone;            // spot: x, y: cone scale and offset (factor clamp(cos * x + y, 0, 1)^2),
                        // z: range, w: distance from the light's position to the sphere's centre
  uvec4 kind;           // x: UL_LIGHT_*, y: UL_FALLOFF_*, z, w: unused
};
struct GpuLightParams {  // GpuPointLight without positionRange; all zero is a seed point light
  vec4 color;
  vec4 attenuation;
  vec4 direction;
  vec4 cone;
  uvec4 kind;
};

// A light's motion (LightMotion), uploaded once per change of the light set: the GPU derives the
// frame's positions from it (lightPositionAt, light_motion.h), so an animated frame uploads only
// the time. 48 bytes a light.
struct GpuLightMotion {
  vec4 basePositionRange; // xyz, w: the culling sphere at the base position (core::gpuLightSphere)
  vec4 orbit;           // x: orbit radius (m), y: orbit speed (rad/s), z: orbit phase (rad), w: bob height (m)
  vec4 bob;             // x: bob speed (rad/s), y: bob phase (rad), z, w: unused
};

// Push constants of the passes that animate lights: GpuLights' animation pass and the culler's
// sphere pass (cull_prepare.comp), which animates in the same dispatch when `animate` is 1.
struct LightAnimationConstants {
  float timeSeconds;    // the frame's time, rounded to float (light_motion.h: precision)
  uint lightCount;
  uint animate;         // 1: positions from the motion at timeSeconds; 0: the positions buffer as given
  uint pad;
};

struct GpuMaterial {
  vec4 baseColorFactor; // linear rgba multiplier of the base-colour texture
  vec4 params;          // x: normal scale, y: Blinn-Phong shininess, z: specular strength, w: alpha cut-off
  uvec4 textures;       // scene texture indices: x base colour, y normal map, z metallic-roughness, w occlusion
  vec4 pbr;             // x: metallic factor, y: roughness factor, z: occlusion strength, w: unused
  vec4 emissive;        // rgb: emissive factor x KHR_materials_emissive_strength, a: unused
  uvec4 modes;          // x: UL_ALPHA_*, y: 1 reverse a back face's normal (glTF doubleSided), z: emissive texture index, w: unused
};

// Per-frame constants (std140). Matrices are named by direction: clipFromWorld maps world to clip.
// Only what a shader reads (the renderer's passes, or the culler's from its own copy).
struct FrameUniforms {
  mat4 clipFromWorld;
  mat4 viewFromWorld;
  mat4 viewFromClip;
  mat4 worldFromView;
  vec4 cameraPosition;  // xyz: world position of the eye
  vec4 viewport;        // x: width, y: height, z: 1/width, w: 1/height
  vec4 projection;      // x: near, y: far, z: tan(fovY/2) * aspect, w: tan(fovY/2)
  vec4 shading;         // x: ambient, y, z, w: unused (exposure and the heat-map scale are the resolve's push constants)
  vec4 clusterDepth;    // x: log(far/near) / slices, y: near, z: slices / log(far/near), w: unused
  uvec4 counts;         // x: light count, y: directional lights (directionalLights), z, w: unused
  uvec4 flags;          // x: UL_FLAG_*, y: shading model (UL_SHADING_*, brdf.h), z, w: unused (the coarse grid is cullCapacity's z, w)
  // Culled techniques: the light-list grid and capacities (set by the technique each frame).
  uvec4 cullGrid;       // x: tiles x, y: tiles y, z: depth slices (1 for tiles), w: tile size in pixels
  uvec4 cullCapacity;   // x: coarse list capacity (per segment), y: entries the packed tile/cluster lists hold (all lists together), z: coarse tiles x, w: coarse tiles y
  uvec4 cullSegments;   // x: light segments (coarse lists are kept per coarse tile x segment), y: lights a segment (UL_COARSE_SEGMENT), z: entries a list keeps in the scratch (longer lists are culled again for the rest)
  // The indices of the counts.y directional lights, four a vector: directionalLight(k) (lighting.glsl).
  uvec4 directionalLights[UL_MAX_DIRECTIONAL_LIGHTS / 4];
};

// Per-tile view-space depth bounds from the depth buffer (tiled and deferred).
struct TileDepth {
  uint minDepthBits;    // floatBitsToUint(min view depth): positive floats order like uints
  uint maxDepthBits;
  uint depthMask;       // 2.5D: bit i set if a pixel lies in bin i of [min, max]
  uint pad;
};

// Push constants of the resolve pass (HDR -> display, or the light-count heat map).
// The tone curve, auto exposure and heat map are the resolve's specialization constants.
struct ResolveConstants {
  uvec4 sizeModeScale;  // x: width, y: height, z: unused (the view is UL_SPEC_HEATMAP), w: heat-map full-scale count
  vec4 exposure;        // x: exposure (a multiplier; with auto exposure, applied on top of it), y: auto-exposure key
  uvec4 exposureGrid;   // x: auto-exposure reduce workgroups (partials to add), y, z, w: unused
};

// The auto-exposure result, written on the GPU by exposure_final.comp and read by the resolve.
// Log-average luminance (Reinhard et al. 2002): exp(mean of log L over the pixels above
// UL_EXPOSURE_MIN_LUMINANCE); exposure = key / that (1 when no pixel is lit).
struct ExposureState {
  float logAverage;     // mean of log(L) over the counted pixels
  float pixels;         // pixels counted
  float averageLuminance; // exp(logAverage)
  float exposure;       // key / averageLuminance
};

// Per-draw push constants (shared by every raster pass): 116 bytes, within the 128 every device
// has. The draw's material rides along: the raster passes read its factors from here rather than
// from the materials buffer, which Mesa 22.3's llvmpipe reads in a loop over the lanes with a
// branch per lane and word (about 2 of the small scene's 44 ms of unified raster+lighting at
// 1280x720, 8 lights; docs/benchmarks.md, 2026-12-15 16:40 UTC).
struct DrawConstants {
  GpuMaterial material; // the materials buffer's entry materialIndex
  uint materialIndex;
  uint firstLight;      // normalmap: first light of this pass; unified-culled: offset into the chunk lists
  uint lightCount;      // normalmap: lights in this pass; unified-culled: lights in this chunk's list
  uint drawFlags;       // bit 0: first additive pass (normalmap adds ambient once)
  uint firstTriangle;   // visibility: index of the draw's first triangle in the index buffer
};

// A triangle piece set up for the compute rasterizer: vertices on the subpixel grid (window
// coordinates x 2^UL_SWR_SUBPIXEL_BITS, in the winding whose edge functions are positive inside),
// the pixel box it covers, and its vertices' reverse-Z depths.
struct RasterTriangle {
  ivec4 xy01;           // x0, y0, x1, y1 (subpixels)
  ivec4 xy2;            // x2, y2, box min x | min y << 16, box max x | max y << 16 (pixels)
  vec4 depth;           // xyz: reverse-Z depth of vertices 0, 1, 2; w: 1 / (twice the area in subpixels^2)
  uvec4 info;           // x: scene triangle + 1, y: blocks across the box, z: 1 if its material is alphaMode MASK, w: unused
};

// The compute rasterizer's counters. Setup never writes past a capacity: it counts what it
// wanted, and the host grows the buffers and runs the frame again.
struct RasterState {
  uvec4 dispatch;       // xyz: indirect raster dispatch (written by the args pass), w: 1 if the block counter wrapped
  uint pieces;          // triangle pieces wanted this frame
  uint blocks;          // 16x16 blocks wanted this frame
  uint pieceCapacity;
  uint blockCapacity;
};

// Written by culling. Culling never writes past a list's capacity: it records the longest list
// it wanted, and the host grows the capacity to fit and runs the frame again.
struct ListState {
  uint maxCoarseLength; // longest coarse-tile list wanted this frame
  uint maxListLength;   // longest tile/cluster list wanted this frame
  uint entries;         // tile/cluster list entries wanted: the frame's counter the lists take their places from (the sum of their lengths, mod 2^32)
  uint overflow;        // UL_LIST_OVERFLOW_* bits; 0 when every list was written whole
  uint longLists;       // tile/cluster lists longer than the culler's scratch (culled a second time)
  uint pad0, pad1, pad2;
};
#define UL_LIST_OVERFLOW_CUT 1u     // a list was cut short (coarse: longer than its capacity; fine: more entries than the buffer holds)
#define UL_LIST_OVERFLOW_WRAPPED 2u // the fine lists want 2^32 entries or more (entries wrapped)

#ifdef __cplusplus
}  // namespace unilight::gpu_shared
#endif
#endif
