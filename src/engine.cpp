// The public Engine: owns the Vulkan device and makes renderers; a thin shell over src/gpu and
// src/techniques. No globals: everything lives in the Engine the caller holds.
#include "gpu/device.h"
#include "techniques/renderer.h"
#include "unilight/unilight.h"

namespace unilight {

struct Engine::Impl {
  explicit Impl(const EngineOptions& o) : device(o) {}
  gpu::Device device;
};

Engine::Engine(const EngineOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Engine::~Engine() = default;

std::vector<DeviceInfo> Engine::enumerateDevices() { return gpu::Device::enumerate(); }
const DeviceInfo& Engine::device() const { return impl_->device.info(); }

std::unique_ptr<Renderer> Engine::createRenderer(const Scene& scene, const RendererOptions& options) {
  return std::make_unique<techniques::TechniqueRenderer>(impl_->device, scene, options);
}

std::vector<std::string> Engine::validationMessages() const {
  return impl_->device.validationMessages();
}

std::vector<std::string> techniqueNames() {
  std::vector<std::string> names;
  for (const auto& t : techniques::registry()) names.push_back(t.name);
  return names;
}

std::string techniqueDescription(const std::string& name) {
  const auto* t = techniques::findTechnique(name);
  return t ? t->description : std::string();
}

bool techniqueIsCulled(const std::string& name) {
  const auto* t = techniques::findTechnique(name);
  return t && t->culled;
}

std::string recommendedTechnique(const DeviceInfo& device) {
  // Measured (docs/benchmarks.md, H100 sweep 2): visibility-compute is fastest from 64 to
  // 1,000,000 lights (no pass on the graphics units: its raster takes 0.17 ms where the hardware
  // visibility raster takes 0.69); on lavapipe (a CPU) deferred is, 0.61 s against visibility's
  // 4.6 s at 10,000 lights, 1280x720. A device without 64-bit atomics, or a scene over its
  // texture limit, falls back to deferred (render_command).
  return device.type == "CPU" ? "deferred" : "visibility-compute";
}

const char* versionString() { return UNILIGHT_VERSION; }

}  // namespace unilight
