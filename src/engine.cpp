// The public Engine: a Vulkan device (its own or the caller's) and renderers; a thin shell over
// src/gpu and src/techniques. No globals: everything lives in the Engine the caller holds.
#include <fmt/format.h>

#include "gpu/device.h"
#include "shared_types.h"
#include "techniques/renderer.h"
#include "techniques/testing.h"
#include "unilight/unilight.h"

namespace unilight {

struct Engine::Impl {
  explicit Impl(const EngineOptions& o) : device(gpu::DeviceOptions{o.device, o.validation}) {}
  explicit Impl(const DeviceContext& c) : device(c) {}
  gpu::Device device;
};

namespace detail {
struct EngineAccess {
  static gpu::Device& device(Engine& engine) { return engine.impl_->device; }
};
}  // namespace detail

Engine::Engine(const EngineOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Engine::Engine(const DeviceContext& external) : impl_(std::make_unique<Impl>(external)) {}
Engine::~Engine() = default;

std::vector<DeviceInfo> Engine::enumerateDevices() { return gpu::Device::enumerate(); }
const DeviceInfo& Engine::device() const { return impl_->device.info(); }

std::optional<std::string> Engine::unsupportedReason(Technique t, const Scene* scene) const {
  if (t == Technique::Auto) return std::nullopt;  // resolveAuto picks one this device runs
  if (!techniques::findTechnique(t))
    return fmt::format("technique id {} is not a technique", uint32_t(t));
  const gpu::Device& d = impl_->device;
  const std::string name(techniqueName(t));
  if (t == Technique::VisibilityCompute && !d.int64Atomics())
    return name + " needs shaderInt64 and shaderBufferInt64Atomics, which this device lacks";
  if (t == Technique::Visibility && !d.geometryShader())
    return name + " needs geometryShader (gl_PrimitiveID in its fragment shader), which this device lacks";
  if ((t == Technique::Visibility || t == Technique::VisibilityCompute) && scene &&
      (scene->textures.size() > UL_VIS_MAX_TEXTURES || scene->materials.size() > UL_VIS_MAX_MATERIALS))
    return fmt::format("{} shades in one compute pass with at most {} textures and {} materials; this scene "
                       "has {} and {} (use deferred)",
                       name, UL_VIS_MAX_TEXTURES, UL_VIS_MAX_MATERIALS, scene->textures.size(),
                       scene->materials.size());
  return std::nullopt;
}

Technique Engine::resolveAuto(uint64_t lightCount, const Scene* scene) const {
  // The table in docs/library.md ("auto"), from docs/benchmarks.md: on the H100 visibility-compute
  // is fastest at every light count measured (64 to 1,000,000; its raster takes 0.17 ms where the
  // hardware visibility raster takes 0.69); on lavapipe (a CPU) deferred is, 0.61 s against
  // visibility's 4.6 s at 10,000 lights, 1280x720. No count measured picks another winner, so
  // lightCount does not change the pick today. A device or scene the pick cannot take gets deferred,
  // which runs everywhere unilight runs.
  (void)lightCount;
  const Technique pick = impl_->device.info().type == "CPU" ? Technique::Deferred : Technique::VisibilityCompute;
  return unsupportedReason(pick, scene) ? Technique::Deferred : pick;
}

namespace techniques {
std::unique_ptr<Renderer> createRendererForTesting(Engine& engine, const Scene& scene,
                                                   const RendererOptions& options,
                                                   const RendererTestingOptions& testing) {
  RendererOptions resolved = options;
  if (resolved.technique == Technique::Auto) resolved.technique = engine.resolveAuto(options.maxLights, &scene);
  if (!findTechnique(resolved.technique))
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("technique id {} is not a technique", uint32_t(resolved.technique)));
  if (auto reason = engine.unsupportedReason(resolved.technique, &scene)) throw Error(ErrorKind::Unsupported, *reason);
  return std::make_unique<TechniqueRenderer>(detail::EngineAccess::device(engine), scene, resolved, testing);
}
}  // namespace techniques

std::unique_ptr<Renderer> Engine::createRenderer(const Scene& scene, const RendererOptions& options) {
  return techniques::createRendererForTesting(*this, scene, options, {});
}

std::vector<std::string> Engine::validationMessages() const {
  return impl_->device.validationMessages();
}

const char* versionString() { return UNILIGHT_VERSION; }

}  // namespace unilight
