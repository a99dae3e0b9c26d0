// Lights on the GPU, in the arrays unilight's shaders and culler read: positions (a vec4 a light:
// the sphere culling tests, a point light's world xyz and range w, a spot's cone bound), computed
// on the GPU every frame from each light's motion (GpuLightMotion: base sphere, orbit and bob), and
// colour x intensity, attenuation, type, direction and cone (GpuLightParams, 80 bytes). Motion and
// params are uploaded when the light set changes, and then only the lights it changed
// (LightSet::set / edit / add record them): an animated frame uploads 16 bytes of push constants,
// whatever the count.
//
//   unilight::GpuLights gpuLights(engine);
//   gpuLights.stage(lights, timeSeconds);          // host: what changed since the last stage, and the time
//   gpuLights.recordUpload(cmd);                   // copies, then the positions at that time (compute)
//   culler.record(cmd, {gpuLights.positions(), gpuLights.count()}, view);
//   ... submit, wait ...
//   gpuLights.uploadCompleted();
//
// docs/library.md, "GpuLights", has the synchronization contract: who writes positions() and when.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include <vulkan/vulkan.h>

#include "unilight/lights.h"

namespace unilight {

class Engine;

class GpuLights {
 public:
  explicit GpuLights(Engine& engine, size_t initialCapacity = 1024);
  ~GpuLights();
  GpuLights(const GpuLights&) = delete;
  GpuLights& operator=(const GpuLights&) = delete;

  // Stages the lights that differ from what the GPU holds, and sets the time (setTime). The same
  // set again, or one changed through LightSet::set / edit / add since, costs only its changes
  // (validated, packed, copied by the next recordUpload); another set, another threshold or grown
  // buffers restage every light. Returns true when positions(), params() and motion() are new
  // buffers (rebind them). Throws Error for invalid lights (naming the first) and a time that is
  // not finite; nothing is staged then.
  bool stage(const LightSet& lights, double timeSeconds, float threshold = kDefaultLightThreshold);
  // Stages lights [first, first + count) of `lights` whatever their revision, for a caller that
  // changed a LightSet of the same size by other means. Throws Error (InvalidArgument) for a range
  // outside the staged set, or a threshold other than the staged one.
  void stageRange(const LightSet& lights, size_t first, size_t count, double timeSeconds,
                  float threshold = kDefaultLightThreshold);
  // The time the next recordUpload animates to (seconds; float on the GPU: light_motion.h says
  // what that costs at large t). Throws Error (InvalidArgument) when not finite.
  void setTime(double timeSeconds);
  // Records the copies of what was staged (transfer), then the animation pass that writes
  // positions() at the time set (compute), each behind a barrier; it ends with a barrier from both
  // to vertex, fragment and compute shader storage and uniform reads. The previous upload must
  // have completed (one frame in flight).
  void recordUpload(VkCommandBuffer cmd);
  // After the submission holding recordUpload completed: what it copied is on the GPU.
  void uploadCompleted();

  uint32_t count() const;          // lights staged
  uint64_t revision() const;       // LightSet::revision() of the lights on the GPU; 0: none yet
  uint64_t uploadedBytes() const;  // host-to-device bytes the last recordUpload sent (copies + time)
  VkBuffer positions() const;      // storage (and uniform) buffer: vec4 a light, written by recordUpload's animation
  VkBuffer params() const;         // storage (and uniform) buffer: GpuLightParams a light
  VkBuffer motion() const;         // storage buffer: GpuLightMotion a light

  // Library-internal (the renderer holds its lights through the implementation).
  struct Impl;
  explicit GpuLights(std::unique_ptr<Impl> impl);
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace unilight
