// Deferred lighting of the caller's G-buffer on the caller's device: one compute pass, one 16x16
// workgroup per tile, that lights every pixel of the G-buffer with the lights of its tile's list
// (from a LightCuller made with CullDepth::Image) and writes the lit colour into the caller's HDR
// target. The renderer's deferred technique runs this same class.
//
//   unilight::DeferredLighting lighting(engine, {.width = w, .height = h});
//   // each frame, outside a render pass, after culler.record():
//   lighting.record(cmd, {.gbuffer = {.depth = depthView, .position = positionView,
//                                     .normal = normalView, .albedo = albedoView},
//                         .target = hdrView,
//                         .lists = culler.output(),
//                         .lights = {gpuLights.positions(), gpuLights.params()},
//                         .shading = {.cameraPosition = eye}});
//   // ... submit, wait; if culler.finishFrame().recordAgain, record both again ...
//
// The colour is the light equation of every other technique (unilight/glsl/point_light.h) with its
// surface response (brdf.h): albedo x (ambient + sum of diffuse) + specular strength x sum of
// Blinn-Phong specular, or with `shading.pbr` the glTF metallic-roughness BRDF.
// docs/library.md, "DeferredLighting", has the synchronization contract.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "unilight/light_culler.h"

namespace unilight {

class Engine;

struct DeferredLightingOptions {
  uint32_t width = 0, height = 0;  // the G-buffer and target size: the culler's viewport
  // Also write, per pixel, the number of lights it evaluated (its tile's list length; 0 where the
  // depth is 0) into DeferredFrame::lightCounts: a heat map of the culling.
  bool countLights = false;
};

// The caller's G-buffer: width x height views, read with texelFetch (nearest, no filtering).
// Channels the PBR shading adds come as further optional views at the end (null: not given), so
// code that names its fields (designated initializers, as above) keeps compiling.
struct DeferredGBuffer {
  VkImageView depth = VK_NULL_HANDLE;     // reverse-Z depth (D32 or R32F): 0 where nothing was drawn
  VkImageView position = VK_NULL_HANDLE;  // xyz: world position (R32G32B32A32 keeps the range cut-off exact)
  VkImageView normal = VK_NULL_HANDLE;    // xyz: world normal (normalized here), w: specular strength
  VkImageView albedo = VK_NULL_HANDLE;    // rgb: linear albedo, a: Blinn-Phong shininess
  // Layouts the views are in while the pass reads them: GENERAL, SHADER_READ_ONLY_OPTIMAL or
  // READ_ONLY_OPTIMAL (depth also DEPTH_STENCIL_READ_ONLY_OPTIMAL or DEPTH_READ_ONLY_OPTIMAL).
  VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL;
  VkImageLayout depthLayout = VK_IMAGE_LAYOUT_GENERAL;
  // The PBR channels (both or neither; in `layout`): without them a pixel is metallic 0,
  // roughness 1, occlusion 1 and emits nothing.
  VkImageView surface = VK_NULL_HANDLE;   // x: metallic, y: roughness, z: occlusion
  VkImageView emissive = VK_NULL_HANDLE;  // rgb: linear emitted radiance, added after the lights
};

// The light buffers: GpuLights' or the caller's own, in the same layout (GpuLights' header).
struct DeferredLights {
  VkBuffer positions = VK_NULL_HANDLE;  // vec4 a light: its culling sphere (world xyz, radius w)
  VkBuffer params = VK_NULL_HANDLE;     // GpuLightParams a light (unilight/glsl/shared_types.h)
  // The indices of the directional lights, at most 16: they reach every pixel, so no list holds
  // them; every covered pixel adds them before its tile's list.
  std::span<const uint32_t> directional;
};

struct DeferredShading {
  glm::vec3 cameraPosition{0.0f};  // the eye in world space (view vector of the specular term)
  float ambient = 0.0f;            // added to the diffuse sum, times albedo
  bool specular = false;           // Blinn-Phong specular on
  // glTF 2.0 metallic-roughness (unilight/glsl/brdf.h) instead of Lambert / Blinn-Phong: base
  // colour in albedo.rgb, metallic and roughness from gbuffer.surface.
  bool pbr = false;
};

struct DeferredFrame {
  DeferredGBuffer gbuffer;
  VkImageView target = VK_NULL_HANDLE;  // rgba16f storage image in GENERAL: every pixel written (0 where depth is 0)
  CullOutput lists;                     // the culler's output() of this frame (tiles: CullDepth::Image)
  DeferredLights lights;
  DeferredShading shading;
  VkBuffer lightCounts = VK_NULL_HANDLE;  // countLights only: width x height uints, row by row
};

class DeferredLighting {
 public:
  // Throws Error (InvalidArgument) for a 0 or oversized size.
  DeferredLighting(Engine& engine, const DeferredLightingOptions& options);
  ~DeferredLighting();
  DeferredLighting(const DeferredLighting&) = delete;
  DeferredLighting& operator=(const DeferredLighting&) = delete;

  // Records the lighting into cmd (a primary command buffer on the engine's queue family, outside
  // a render pass). Points its own descriptor set at frame's views and buffers and writes its own
  // uniform buffer on the host now: the previous frame recorded with this object must have
  // completed (one frame in flight). Throws Error (InvalidArgument) naming a missing view or
  // buffer, over 16 directional lights, or lists that are not the 16 px tiles of a
  // CullDepth::Image culler of this size.
  void record(VkCommandBuffer cmd, const DeferredFrame& frame);

  const DeferredLightingOptions& options() const;

  // Library-internal (the renderer's deferred technique makes its own from the implementation).
  struct Impl;
  explicit DeferredLighting(std::unique_ptr<Impl> impl);
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace unilight
