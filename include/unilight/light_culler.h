// GPU light culling as a component on the caller's device: lights are culled per 16x16 screen tile
// (bounded by the caller's depth image) or per 32x32 tile x 24 exponential depth slices (clusters,
// no depth needed), into lists ordered by light index and packed end to end, that the caller's
// shaders bind and loop over (unilight/glsl/lights.glsl). The renderer's culled techniques use this same
// class. Proven equal to brute force in unilight's tests.
//
//   unilight::LightCuller culler(engine, {.width = w, .height = h, .depth = unilight::CullDepth::None});
//   // each frame, outside a render pass, after the lights' upload:
//   culler.record(cmd, {.positions = lightBuffer, .count = n}, view);
//   // ... your shading reads culler.output() ..., submit, wait, then:
//   if (culler.finishFrame().recordAgain) { /* lists grew: rebind output(), record the frame again */ }
//
// docs/library.md, "LightCuller", has the synchronization contract of every call.
#pragma once

#include <cstdint>
#include <memory>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

namespace unilight {

class Engine;

// What bounds the tiles in depth.
enum class CullDepth : uint32_t {
  None,   // clusters: 32x32 px tiles x 24 exponential depth slices between near and far
  Image,  // tiles: 16x16 px, each bounded by the depth image's min/max and a 32-bin 2.5D mask
};

struct CullerOptions {
  uint32_t width = 0, height = 0;  // the viewport, in pixels
  CullDepth depth = CullDepth::None;
};

// The camera of the frame. Reverse-Z: depth 1 at near, 0 at far (clear depth to 0, test GREATER);
// y down in clip space, as Vulkan's viewport maps it. clipFromView must be a perspective projection
// whose clip x depends on view x and z only, and clip y on view y and z only (an off-centre or
// jittered frustum is fine; a sheared or orthographic one is not): culling tests lights against
// planes through the eye and a screen row or column.
struct CullView {
  glm::mat4 viewFromWorld{1.0f};
  glm::mat4 clipFromView{1.0f};
  float nearPlane = 0.1f, farPlane = 100.0f;
};

// The lights, in the caller's (or GpuLights') buffer: `count` vec4s, world xyz and range w.
struct CullLights {
  VkBuffer positions = VK_NULL_HANDLE;
  uint32_t count = 0;
};

// The culler's output: buffers the caller binds in its own shaders (storage buffers, read-only).
// List i of tile (x, y) and slice s is i = (s * tilesY + y) * tilesX + x, of n = tilesX * tilesY *
// slices lists; its lights are lists[counts[n + i] + k] for k < counts[i]. The lists are packed
// end to end (counts[n + i] + counts[i] <= entryCapacity), each one contiguous and in light
// order, but not in list order: where a list lies in the buffer varies from frame to frame.
struct CullOutput {
  VkBuffer lists = VK_NULL_HANDLE;   // uint per entry
  VkBuffer counts = VK_NULL_HANDLE;  // uint per list: its length; then uint per list: its first entry
  VkBuffer grid = VK_NULL_HANDLE;    // uniform: CullGrid (unilight/glsl/lights.glsl), for the shaders
  uint32_t tilesX = 0, tilesY = 0, slices = 1, tileSize = 0;
  uint32_t entryCapacity = 0;        // entries `lists` holds, over all lists
};

// Read after the frame that recorded the culling completed.
struct CullResult {
  // The lists wanted more than the buffers hold: nothing was written past them (lists are cut
  // short, no entry is wrong), the buffers grew to fit, and output() may name new buffers. Rebind
  // them and record the frame again; the next record() culls into the grown lists. Repeat until
  // false: the coarse lists grow first, so the fine lists may need one more round (unilight's
  // renderer allows 8).
  bool recordAgain = false;
  uint64_t entries = 0;        // list entries written (all lists)
  uint32_t longestList = 0;    // the longest list wanted
  // Lists longer than the culler's scratch (scratchEntries a list) are culled a second time.
  uint32_t listsCulledTwice = 0;
  uint32_t scratchEntries = 0;
};

class LightCuller {
 public:
  // Throws Error (InvalidArgument) for a 0 or oversized viewport.
  LightCuller(Engine& engine, const CullerOptions& options);
  ~LightCuller();
  LightCuller(const LightCuller&) = delete;
  LightCuller& operator=(const LightCuller&) = delete;

  // CullDepth::Image: the reverse-Z depth image to bound tiles with, sampled (nearest) as a
  // combined image sampler in `layout` (GENERAL, DEPTH_STENCIL_READ_ONLY_OPTIMAL or
  // SHADER_READ_ONLY_OPTIMAL). Set it before the first record() and whenever the view changes.
  void setDepth(VkImageView depth, VkImageLayout layout);

  // Records the culling into cmd (a primary command buffer on the engine's queue family, outside a
  // render pass). Writes the culler's own uniform buffer on the host now: the previous frame
  // recorded with this culler must have completed (one frame in flight).
  void record(VkCommandBuffer cmd, const CullLights& lights, const CullView& view);

  // After the submission holding record()'s commands completed: the overflow protocol above.
  CullResult finishFrame();

  const CullOutput& output() const;
  const CullerOptions& options() const;

  // Library-internal (the renderer's techniques make theirs from the implementation).
  struct Impl;
  explicit LightCuller(std::unique_ptr<Impl> impl);
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
  bool depthSet_ = false;
};

}  // namespace unilight
