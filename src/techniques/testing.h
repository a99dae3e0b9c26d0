// Test knobs: not part of the public API (include/unilight), for unilight's own tests only.
#pragma once

#include <cstdint>
#include <memory>

#include "unilight/engine.h"

namespace unilight::techniques {

struct RendererTestingOptions {
  // Culled techniques: the initial light-list capacity (and the compute raster's block capacity),
  // so a test can make every list overflow at once; 0 = automatic.
  uint64_t initialListCapacity = 0;
};

// Engine::createRenderer with the knobs above.
std::unique_ptr<Renderer> createRendererForTesting(Engine& engine, const Scene& scene,
                                                   const RendererOptions& options,
                                                   const RendererTestingOptions& testing);

}  // namespace unilight::techniques
