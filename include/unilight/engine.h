// The engine: a Vulkan device (its own, headless, or the caller's), and renderers that light a
// scene with one technique.
//
//   unilight::Engine engine;                                    // first device, headless
//   unilight::Scene scene = unilight::makeCourtyardScene();
//   unilight::LightSet lights = unilight::LightSet::procedural({.count = 1000}, scene.bounds.min,
//                                                              scene.bounds.max);
//   auto renderer = engine.createRenderer(scene, {.technique = unilight::Technique::Deferred,
//                                                 .width = 1280, .height = 720});
//   unilight::FrameStats stats = renderer->renderFrame(unilight::frameBounds(scene.bounds),
//                                                      lights, /*timeSeconds=*/0.0);
//   unilight::writePng(renderer->readback(), "out.png");
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "unilight/device_context.h"
#include "unilight/error.h"
#include "unilight/image.h"
#include "unilight/lights.h"
#include "unilight/renderer.h"
#include "unilight/scene.h"
#include "unilight/technique.h"

namespace unilight {

namespace detail {
struct EngineAccess;  // library-internal (tests' knobs)
}

struct EngineOptions {
  std::string device;        // index or a substring of the name; empty: prefer a discrete GPU
  bool validation = false;   // Khronos validation layer (+ synchronization validation)
};

// For a process that runs a CPU Vulkan device (lavapipe): sets glibc's malloc to keep freed memory
// mapped (mallopt M_TRIM_THRESHOLD 64 MiB, M_MMAP_THRESHOLD 16 MiB), so that the allocations such a
// device makes and frees every frame reuse their pages instead of faulting fresh ones in (on
// lavapipe a fixed 10 to 15 ms a frame at 1280x720: docs/library.md, "CPU devices"). Process-wide
// and the application's call, once, early in main (the unilight CLI makes it); the price is up to
// 64 MiB of freed memory kept per malloc arena. Returns false where the C library is not glibc
// (nothing changed).
bool keepFreedHeapMapped();

class Engine {
 public:
  // Creates its own instance and device (headless), destroyed with the engine.
  explicit Engine(const EngineOptions& options = {});
  // Uses the caller's instance, device and queue, created with DeviceRequirements; owns nothing of
  // them (only its own command pool and resources). The caller keeps them alive until the engine
  // and its renderers are destroyed. validationMessages() stays empty: the caller's debug
  // messenger, if any, receives the validation layer's messages.
  explicit Engine(const DeviceContext& external);
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  static std::vector<DeviceInfo> enumerateDevices();
  const DeviceInfo& device() const;

  // nullopt when this device can run t (on scene, when given); else why not, e.g. "visibility-compute
  // needs shaderInt64 and shaderBufferInt64Atomics, which this device lacks". Auto is always runnable.
  std::optional<std::string> unsupportedReason(Technique t, const Scene* scene = nullptr) const;
  // The technique `auto` means on this device for lightCount lights (and scene, when given): the
  // fastest measured on this kind of device among those it can run (docs/library.md, "auto"); a
  // culled one for the light-count view.
  Technique resolveAuto(uint64_t lightCount, const Scene* scene = nullptr, ViewMode view = ViewMode::Lit) const;

  // Throws Error: InvalidArgument for bad options or scene, Unsupported when the device cannot run
  // the technique (unsupportedReason). options.technique Auto resolves with resolveAuto(options.maxLights).
  std::unique_ptr<Renderer> createRenderer(const Scene& scene, const RendererOptions& options);

  // Messages from the validation layer since the engine was created: only for an engine that made
  // its own device with EngineOptions::validation (empty otherwise).
  std::vector<std::string> validationMessages() const;

  struct Impl;

 private:
  friend struct detail::EngineAccess;
  std::unique_ptr<Impl> impl_;
};

}  // namespace unilight
