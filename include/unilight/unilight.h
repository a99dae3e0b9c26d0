// unilight: per-pixel lighting of a static scene by any number of dynamic point lights, on Vulkan.
#pragma once

#include "unilight/deferred_lighting.h"
#include "unilight/device_context.h"
#include "unilight/engine.h"
#include "unilight/error.h"
#include "unilight/gpu_lights.h"
#include "unilight/image.h"
#include "unilight/light_culler.h"
#include "unilight/lights.h"
#include "unilight/renderer.h"
#include "unilight/scene.h"
#include "unilight/technique.h"

namespace unilight {
const char* versionString();
}
