// VkResult to unilight::Error: every failing Vulkan call throws with the call's name.
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "unilight/error.h"

namespace unilight::gpu {

const char* vkResultName(VkResult r);

inline void vkCheck(VkResult r, const char* what) {
  if (r == VK_SUCCESS) return;
  ErrorKind kind = (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
                       ? ErrorKind::OutOfMemory
                       : ErrorKind::Vulkan;
  throw Error(kind, std::string(what) + " failed: " + vkResultName(r));
}

}  // namespace unilight::gpu
