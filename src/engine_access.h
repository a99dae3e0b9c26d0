// Library-internal access to an Engine's device, for the components built on it (LightCuller,
// GpuLights) and the testing entry points. Not installed.
#pragma once

#include "gpu/device.h"
#include "unilight/engine.h"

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

}  // namespace unilight
