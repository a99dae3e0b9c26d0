// The engine: a Vulkan device (headless), and renderers that light a scene with one technique.
//
//   unilight::Engine engine;                                    // first device, headless
//   unilight::Scene scene = unilight::makeCourtyardScene();
//   unilight::LightSet lights = unilight::LightSet::procedural({.count = 1000}, scene.bounds.min,
//                                                              scene.bounds.max);
//   auto renderer = engine.createRenderer(scene, {.technique = "deferred", .width = 1280,
//                                                 .height = 720});
//   unilight::FrameStats stats = renderer->renderFrame(unilight::frameBounds(scene.bounds),
//                                                      lights, /*timeSeconds=*/0.0);
//   unilight::writePng(renderer->readback(), "out.png");
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "unilight/error.h"
#include "unilight/lights.h"
#include "unilight/scene.h"

namespace unilight {

struct DeviceInfo {
  uint32_t index = 0;
  std::string name;
  std::string type;        // "discrete GPU", "CPU", ...
  std::string driver;      // driver name and version
  std::string apiVersion;
  bool gpuTimestamps = false;  // true when timestamps cover every pass (not on Mesa lavapipe)
  uint64_t deviceLocalBytes = 0;
};

struct EngineOptions {
  std::string device;        // index or a substring of the name; empty: prefer a discrete GPU
  bool validation = false;   // Khronos validation layer (+ synchronization validation)
};

// Which clock a figure came from.
enum class TimingClock { GpuTimestamps, WallClock };

struct PassTiming {
  std::string name;  // "upload", "cull", "raster", "lighting", "resolve"
  double ms = 0.0;
};

struct FrameStats {
  TimingClock clock = TimingClock::WallClock;
  double frameMs = 0.0;          // GPU work of the frame: the sum of its passes
  std::vector<PassTiming> passes;
  std::vector<PassTiming> details;  // GPU timestamps only: steps inside passes ("cull.coarse"), not summed again
  double cpuMs = 0.0;            // host work before submit: animation, packing, CPU culling
  uint32_t listGrowths = 0;      // times the light-list pool grew (and the frame re-ran)
  uint64_t listEntries = 0;      // light-list entries written by culling this frame
};

enum class ViewMode {
  Lit,         // the lit image
  LightCount,  // a heat map of lights evaluated per pixel, with a legend
};

struct RendererOptions {
  std::string technique = "unified";
  uint32_t width = 1280;
  uint32_t height = 720;
  bool specular = false;
  float ambient = 0.0f;
  float exposure = 1.0f;
  float lightThreshold = kDefaultLightThreshold;  // cut-off used to derive light ranges
  uint32_t lightsPerPass = 4;    // normalmap: K, lights carried by one pass's interpolators
  ViewMode view = ViewMode::Lit;
  uint64_t initialListCapacity = 0;  // culled techniques: light-list (and compute-raster) capacity; 0 = automatic
  uint64_t maxLights = 0;        // light capacity to allocate up front; 0 = grow on demand
};

struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;  // sRGB-encoded, 4 bytes a pixel, rows top to bottom
};

// Writes a PNG through a temporary file and a rename, so no half-written image is ever left.
void writePng(const Image& image, const std::string& path);

// Per-pixel statistics of the light-count view.
struct LightCountStats {
  double mean = 0.0;
  uint32_t max = 0;
  uint64_t total = 0;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Animates the lights to timeSeconds, uploads them, culls, draws and shades one frame, and
  // waits for it. Throws Error for bad lights or camera.
  virtual FrameStats renderFrame(const Camera& camera, const LightSet& lights,
                                 double timeSeconds) = 0;
  // The last frame's pixels (lit image, or heat map with legend in LightCount view).
  virtual Image readback() = 0;
  // Light-count view only: statistics over the last frame's pixels.
  virtual LightCountStats lightCountStats() = 0;
  // Bytes of device memory this renderer holds, by use ("lights", "light lists", ...).
  virtual std::vector<std::pair<std::string, uint64_t>> memoryUsage() const = 0;
  virtual const std::string& technique() const = 0;
};

class Engine {
 public:
  explicit Engine(const EngineOptions& options = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  static std::vector<DeviceInfo> enumerateDevices();
  const DeviceInfo& device() const;

  std::unique_ptr<Renderer> createRenderer(const Scene& scene, const RendererOptions& options);

  // Messages from the validation layer since the engine was created (empty without validation).
  std::vector<std::string> validationMessages() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// Every technique name the engine knows, in the order the CLI lists them.
std::vector<std::string> techniqueNames();
// One-line description of a technique.
std::string techniqueDescription(const std::string& name);
// The technique measured fastest on this kind of device (docs/benchmarks.md): visibility on GPUs
// (measured on the H100), deferred on CPU devices (lavapipe). Both light in compute.
std::string recommendedTechnique(const DeviceInfo& device);
// True for techniques that cull lights (and support the light-count view).
bool techniqueIsCulled(const std::string& name);

}  // namespace unilight
