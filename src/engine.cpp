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
  // Measured (docs/benchmarks.md): on the H100, visibility is fastest from 64 to 1,000,000
  // lights (its raster is triangle ids only; everything else runs in compute on every SM); on
  // lavapipe (a CPU) deferred is, 0.61 s against visibility's 4.6 s at 10,000 lights, 1280x720.
  return device.type == "CPU" ? "deferred" : "visibility";
}

const char* versionString() { return UNILIGHT_VERSION; }

}  // namespace unilight
