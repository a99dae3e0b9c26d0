// DeviceRequirements: the one list of what unilight enables on a device, used by the engine's own
// device (gpu::Device) and handed to a caller who creates theirs.
#include <fmt/format.h>

#include "unilight/device_context.h"
#include "unilight/error.h"

namespace unilight {

struct DeviceRequirements::Chain {
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  VkPhysicalDeviceVulkan11Features f11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  void link() {
    f2.pNext = &f11;
    f11.pNext = &f12;
    f12.pNext = &f13;
    f13.pNext = nullptr;
  }
};

DeviceRequirements::DeviceRequirements(VkPhysicalDevice physicalDevice) : chain_(std::make_unique<Chain>()) {
  if (!physicalDevice) throw Error(ErrorKind::InvalidArgument, "DeviceRequirements: physicalDevice is VK_NULL_HANDLE");
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(physicalDevice, &props);
  const std::string name = props.properties.deviceName;
  const uint32_t v = props.properties.apiVersion;
  if (v < VK_API_VERSION_1_3)
    throw Error(ErrorKind::Unsupported, fmt::format("device '{}' supports Vulkan {}.{}, unilight needs 1.3", name,
                                                    VK_API_VERSION_MAJOR(v), VK_API_VERSION_MINOR(v)));
  // Light culling compacts its lists with subgroup ballots and prefix sums in compute.
  const VkSubgroupFeatureFlags needed =
      VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_BALLOT_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;
  if ((subgroup.supportedOperations & needed) != needed || !(subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) ||
      subgroup.subgroupSize < 4)
    throw Error(ErrorKind::Unsupported,
                fmt::format("device '{}' lacks compute subgroup basic, ballot and arithmetic operations "
                            "(subgroups of at least 4) that light culling uses", name));

  Chain have;
  have.link();
  vkGetPhysicalDeviceFeatures2(physicalDevice, &have.f2);
  if (!have.f13.dynamicRendering || !have.f13.synchronization2)
    throw Error(ErrorKind::Unsupported, fmt::format("device '{}' lacks dynamicRendering or synchronization2", name));
  if (!have.f2.features.fragmentStoresAndAtomics)
    throw Error(ErrorKind::Unsupported, fmt::format("device '{}' lacks fragmentStoresAndAtomics", name));

  Chain& want = *chain_;
  want.f13.dynamicRendering = VK_TRUE;
  want.f13.synchronization2 = VK_TRUE;
  want.f13.maintenance4 = have.f13.maintenance4;
  want.f12.hostQueryReset = have.f12.hostQueryReset;
  // 64-bit atomics: the compute rasterizer's depth + triangle-id visibility buffer.
  want.f12.shaderBufferInt64Atomics = have.f12.shaderBufferInt64Atomics;
  want.f2.features.fragmentStoresAndAtomics = VK_TRUE;
  want.f2.features.geometryShader = have.f2.features.geometryShader;  // gl_PrimitiveID in fragment shaders
  want.f2.features.samplerAnisotropy = have.f2.features.samplerAnisotropy;
  want.f2.features.shaderInt64 = have.f2.features.shaderInt64;
  want.f2.features.shaderSampledImageArrayDynamicIndexing = have.f2.features.shaderSampledImageArrayDynamicIndexing;
  want.link();
}

DeviceRequirements::DeviceRequirements(const DeviceRequirements& other)
    : extensions(other.extensions), chain_(std::make_unique<Chain>(*other.chain_)) {
  chain_->link();
}

DeviceRequirements& DeviceRequirements::operator=(const DeviceRequirements& other) {
  if (this != &other) {
    extensions = other.extensions;
    *chain_ = *other.chain_;
    chain_->link();
  }
  return *this;
}

DeviceRequirements::~DeviceRequirements() = default;

const void* DeviceRequirements::chain() const { return &chain_->f2; }

bool DeviceRequirements::int64Atomics() const {
  return chain_->f12.shaderBufferInt64Atomics && chain_->f2.features.shaderInt64;
}

bool DeviceRequirements::geometryShader() const { return chain_->f2.features.geometryShader; }

}  // namespace unilight
