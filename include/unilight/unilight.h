// unilight: per-pixel lighting of a static scene by any number of dynamic point lights, on Vulkan.
#pragma once

#include "unilight/engine.h"
#include "unilight/error.h"
#include "unilight/lights.h"
#include "unilight/scene.h"

namespace unilight {
const char* versionString();
}
