// Lights on the GPU, in the two arrays unilight's shaders and culler read: positions (a vec4 a
// light: the sphere culling tests, a point light's world xyz and range w, a spot's cone bound),
// uploaded every frame because lights move, and colour x intensity, attenuation, type, direction
// and cone (GpuLightParams, 80 bytes), uploaded only when the light set's revision changes.
//
//   unilight::GpuLights gpuLights(engine);
//   gpuLights.stage(lights, timeSeconds);          // host: animate, derive ranges, pack
//   gpuLights.recordUpload(cmd);                   // before the culler and your shading
//   culler.record(cmd, {gpuLights.positions(), gpuLights.count()}, view);
//   ... submit, wait ...
//   gpuLights.uploadCompleted();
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

  // Stages every light at timeSeconds (positions always; colours and attenuation when
  // lights.revision() differs from what the GPU holds). Grows the buffers to fit: returns true when
  // positions() and params() are new buffers (rebind them). Throws Error for invalid lights.
  bool stage(const LightSet& lights, double timeSeconds, float threshold = kDefaultLightThreshold);
  // Stages only lights [first, first + count) of `lights` (positions, colours and attenuation), for
  // a caller that edited a few: the next recordUpload copies that range alone. `lights` must have
  // the size last staged. Throws Error (InvalidArgument) for a range outside it.
  void stageRange(const LightSet& lights, size_t first, size_t count, double timeSeconds,
                  float threshold = kDefaultLightThreshold);
  // Records the copies of what was staged (transfer), then a barrier from those copies to vertex,
  // fragment and compute shader reads. The previous upload must have completed (one frame in flight).
  void recordUpload(VkCommandBuffer cmd);
  // After the submission holding recordUpload completed: what it copied is on the GPU.
  void uploadCompleted();

  uint32_t count() const;      // lights staged
  uint64_t revision() const;   // LightSet::revision() of the colours on the GPU; 0: none yet
  VkBuffer positions() const;  // storage buffer: vec4 a light
  VkBuffer params() const;     // storage buffer: GpuLightParams a light

  // Library-internal (the renderer holds its lights through the implementation).
  struct Impl;
  explicit GpuLights(std::unique_ptr<Impl> impl);
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace unilight
