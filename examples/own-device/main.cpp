// unilight's light culler inside a renderer that owns its Vulkan device: this program makes its
// own instance (validation + synchronization validation on) and device (DeviceRequirements), draws
// a small room into its own depth and G-buffer with its own shaders, culls 300 point lights with
// unilight::LightCuller using that depth, shades with its own compute shader through
// unilight/glsl/lights.glsl (a directional light first, from the directional-index buffer, then
// the pixel's list), and writes own-device.png. It then checks every pixel against a brute-force
// loop over all lights on the CPU (the same point_light.h) within 2/255, and exits 1 on a
// mismatch or any validation message.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <unilight/unilight.h>

#include "shared_types.h"  // GpuLightParams: the layout lights.glsl reads (installed with it)

namespace cpu {
using namespace glm;
#include "point_light.h"  // the GLSL include's equation, compiled as C++
}  // namespace cpu

namespace {

constexpr uint32_t kW = 160, kH = 96, kLights = 300;
std::vector<std::string> gMessages;

void check(VkResult r, const char* what) {
  if (r != VK_SUCCESS) throw std::runtime_error(std::string(what) + " failed: " + std::to_string(int(r)));
}

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
  gMessages.push_back(data->pMessage ? data->pMessage : "");
  std::fprintf(stderr, "validation: %s\n", gMessages.back().c_str());
  return VK_FALSE;
}

struct Vulkan {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t family = 0;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties memory{};

  uint32_t memoryType(uint32_t bits, VkMemoryPropertyFlags want) const {
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
      if ((bits >> i & 1u) && (memory.memoryTypes[i].propertyFlags & want) == want) return i;
    throw std::runtime_error("no memory type");
  }
};

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
};
Buffer makeBuffer(const Vulkan& vk, VkDeviceSize size, VkBufferUsageFlags usage) {
  Buffer b;
  b.size = size;
  VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = size;
  ci.usage = usage;
  check(vkCreateBuffer(vk.device, &ci, nullptr, &b.buffer), "vkCreateBuffer");
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(vk.device, b.buffer, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = vk.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                            VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  check(vkAllocateMemory(vk.device, &ai, nullptr, &b.memory), "vkAllocateMemory");
  vkBindBufferMemory(vk.device, b.buffer, b.memory, 0);
  vkMapMemory(vk.device, b.memory, 0, size, 0, &b.mapped);
  return b;
}
void destroy(const Vulkan& vk, Buffer& b) {
  vkDestroyBuffer(vk.device, b.buffer, nullptr);
  vkFreeMemory(vk.device, b.memory, nullptr);
}

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
};
Image makeImage(const Vulkan& vk, VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect) {
  Image img;
  VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = format;
  ci.extent = {kW, kH, 1};
  ci.mipLevels = 1;
  ci.arrayLayers = 1;
  ci.samples = VK_SAMPLE_COUNT_1_BIT;
  ci.usage = usage;
  check(vkCreateImage(vk.device, &ci, nullptr, &img.image), "vkCreateImage");
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(vk.device, img.image, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = vk.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  check(vkAllocateMemory(vk.device, &ai, nullptr, &img.memory), "vkAllocateMemory");
  vkBindImageMemory(vk.device, img.image, img.memory, 0);
  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = img.image;
  vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vi.format = format;
  vi.subresourceRange = {aspect, 0, 1, 0, 1};
  check(vkCreateImageView(vk.device, &vi, nullptr, &img.view), "vkCreateImageView");
  return img;
}
void destroy(const Vulkan& vk, Image& i) {
  vkDestroyImageView(vk.device, i.view, nullptr);
  vkDestroyImage(vk.device, i.image, nullptr);
  vkFreeMemory(vk.device, i.memory, nullptr);
}

VkShaderModule loadShader(const Vulkan& vk, const std::string& name) {
  std::ifstream f(std::string(SHADER_DIR) + "/" + name + ".spv", std::ios::binary);
  std::vector<char> code((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (code.empty()) throw std::runtime_error("missing shader " + name);
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = code.size();
  ci.pCode = reinterpret_cast<const uint32_t*>(code.data());
  VkShaderModule m;
  check(vkCreateShaderModule(vk.device, &ci, nullptr, &m), "vkCreateShaderModule");
  return m;
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dst,
                   VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  b.srcStageMask = src;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dst;
  b.dstAccessMask = dstAccess;
  VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  d.memoryBarrierCount = 1;
  d.pMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &d);
}

void toGeneral(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = VK_PIPELINE_STAGE_2_NONE;
  b.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  b.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
  b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  b.newLayout = VK_IMAGE_LAYOUT_GENERAL;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  d.imageMemoryBarrierCount = 1;
  d.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &d);
}

struct Vertex {
  glm::vec3 position, normal, albedo;
};
// A floor and two walls of a 12 m room, each a quad of two triangles.
std::vector<Vertex> roomGeometry() {
  std::vector<Vertex> v;
  auto quad = [&](glm::vec3 o, glm::vec3 a, glm::vec3 b, glm::vec3 n, glm::vec3 albedo) {
    const glm::vec3 p[4] = {o, o + a, o + a + b, o + b};
    for (int i : {0, 1, 2, 0, 2, 3}) v.push_back({p[i], n, albedo});
  };
  quad({-6, 0, -6}, {0, 0, 12}, {12, 0, 0}, {0, 1, 0}, {0.8f, 0.8f, 0.75f});   // floor
  quad({-6, 0, -6}, {12, 0, 0}, {0, 6, 0}, {0, 0, 1}, {0.7f, 0.3f, 0.3f});     // back wall
  quad({-6, 0, -6}, {0, 6, 0}, {0, 0, 12}, {1, 0, 0}, {0.3f, 0.6f, 0.3f});     // left wall
  return v;
}

}  // namespace

int main() try {
  Vulkan vk;
  // ---- Your instance and device, with what unilight needs -----------------------------------
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_3;
  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* debugUtils = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
  VkValidationFeatureEnableEXT sync = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  mi.pfnUserCallback = onMessage;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT, &mi};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &sync;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, &features};
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = 1;
  ici.ppEnabledLayerNames = &layer;
  ici.enabledExtensionCount = 1;
  ici.ppEnabledExtensionNames = &debugUtils;
  check(vkCreateInstance(&ici, nullptr, &vk.instance), "vkCreateInstance (with VK_LAYER_KHRONOS_validation)");
  auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(vk.instance, "vkCreateDebugUtilsMessengerEXT"));
  check(createMessenger(vk.instance, &mi, nullptr, &vk.messenger), "vkCreateDebugUtilsMessengerEXT");
  uint32_t count = 1;
  vkEnumeratePhysicalDevices(vk.instance, &count, &vk.physical);
  if (count == 0) throw std::runtime_error("no Vulkan device");
  vkGetPhysicalDeviceMemoryProperties(vk.physical, &vk.memory);
  uint32_t families = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(vk.physical, &families, nullptr);
  std::vector<VkQueueFamilyProperties> props(families);
  vkGetPhysicalDeviceQueueFamilyProperties(vk.physical, &families, props.data());
  const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  while (vk.family < families && (props[vk.family].queueFlags & need) != need) ++vk.family;
  unilight::DeviceRequirements requirements(vk.physical);
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = vk.family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, requirements.chain()};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = uint32_t(requirements.extensions.size());
  dci.ppEnabledExtensionNames = requirements.extensions.data();
  check(vkCreateDevice(vk.physical, &dci, nullptr, &vk.device), "vkCreateDevice");
  vkGetDeviceQueue(vk.device, vk.family, 0, &vk.queue);
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.queueFamilyIndex = vk.family;
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  check(vkCreateCommandPool(vk.device, &pci, nullptr, &vk.pool), "vkCreateCommandPool");

  int exitCode = 0;
  {
    unilight::Engine engine(unilight::DeviceContext{vk.instance, vk.physical, vk.device, vk.queue, vk.family});
    unilight::LightCuller culler(engine, {.width = kW, .height = kH, .depth = unilight::CullDepth::Image});

    // ---- Your scene, lights, targets --------------------------------------------------------
    const std::vector<Vertex> vertices = roomGeometry();
    Buffer vertexBuffer = makeBuffer(vk, vertices.size() * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    std::memcpy(vertexBuffer.mapped, vertices.data(), vertexBuffer.size);
    const unilight::LightSet lights = unilight::LightSet::procedural(
        {.count = kLights, .seed = 4, .radius = 2.5f}, glm::vec3(-6, 0.1f, -6), glm::vec3(6, 5, 6));
    std::vector<glm::vec4> positions(kLights + 1);
    std::vector<unilight::gpu_shared::GpuLightParams> params(kLights + 1);
    for (uint32_t i = 0; i < kLights; ++i) {
      positions[i] = glm::vec4(lights.positionAt(i, 0.0), unilight::effectiveRange(lights[i]));
      params[i] = {glm::vec4(lights[i].color * lights[i].intensity, 0), glm::vec4(lights[i].attenuation, 0)};
    }
    // Light kLights: a dim directional light (sun through a window). Its culling sphere is a point
    // UL_UNCULLED_DISTANCE away that reaches no tile (as GpuLights writes it), so it is in no list:
    // the shader adds it from the directional-index buffer.
    const glm::vec3 sunDirection = glm::normalize(glm::vec3(0.3f, -1.0f, 0.45f));
    positions[kLights] = glm::vec4(float(UL_UNCULLED_DISTANCE), 0.0f, 0.0f, 0.0f);
    params[kLights] = {glm::vec4(0.12f, 0.11f, 0.09f, 0), glm::vec4(0), glm::vec4(sunDirection, 0), glm::vec4(0),
                       glm::uvec4(UL_LIGHT_DIRECTIONAL, UL_FALLOFF_ATTENUATION, 0, 0)};
    const uint32_t directionalIndices[] = {kLights};
    Buffer positionBuffer = makeBuffer(vk, positions.size() * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    Buffer paramBuffer = makeBuffer(vk, params.size() * sizeof(params[0]), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    std::memcpy(positionBuffer.mapped, positions.data(), positionBuffer.size);
    std::memcpy(paramBuffer.mapped, params.data(), paramBuffer.size);
    Buffer directionalBuffer = makeBuffer(vk, sizeof(directionalIndices), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    std::memcpy(directionalBuffer.mapped, directionalIndices, sizeof(directionalIndices));
    Buffer shaded = makeBuffer(vk, VkDeviceSize(kW) * kH * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    Buffer gbufferCopy = makeBuffer(vk, VkDeviceSize(kW) * kH * 16 * 3, VK_BUFFER_USAGE_TRANSFER_DST_BIT);

    const VkImageUsageFlags colorUsage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    Image depth = makeImage(vk, VK_FORMAT_D32_SFLOAT,
                            VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                            VK_IMAGE_ASPECT_DEPTH_BIT);
    Image gbuffer[3] = {makeImage(vk, VK_FORMAT_R32G32B32A32_SFLOAT, colorUsage, VK_IMAGE_ASPECT_COLOR_BIT),
                        makeImage(vk, VK_FORMAT_R32G32B32A32_SFLOAT, colorUsage, VK_IMAGE_ASPECT_COLOR_BIT),
                        makeImage(vk, VK_FORMAT_R32G32B32A32_SFLOAT, colorUsage, VK_IMAGE_ASPECT_COLOR_BIT)};
    culler.setDepth(depth.view, VK_IMAGE_LAYOUT_GENERAL);

    // ---- Your camera: reverse-Z, y down (what CullView expects) -----------------------------
    unilight::CullView view;
    view.nearPlane = 0.1f;
    view.farPlane = 40.0f;
    view.viewFromWorld = glm::lookAt(glm::vec3(5, 4, 7), glm::vec3(-2, 1, -3), glm::vec3(0, 1, 0));
    view.clipFromView = glm::perspectiveRH_ZO(glm::radians(60.0f), float(kW) / kH, view.farPlane, view.nearPlane);
    view.clipFromView[1][1] *= -1.0f;
    const glm::mat4 clipFromWorld = view.clipFromView * view.viewFromWorld;

    // ---- Your pipelines --------------------------------------------------------------------
    VkShaderModule vert = loadShader(vk, "gbuffer.vert"), frag = loadShader(vk, "gbuffer.frag"),
                   comp = loadShader(vk, "shade.comp");
    VkPushConstantRange rasterPush{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)};
    VkPipelineLayoutCreateInfo rli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    rli.pushConstantRangeCount = 1;
    rli.pPushConstantRanges = &rasterPush;
    VkPipelineLayout rasterLayout;
    check(vkCreatePipelineLayout(vk.device, &rli, nullptr, &rasterLayout), "vkCreatePipelineLayout");
    VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                                 {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vert;
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = frag;
    stages[1].pName = "main";
    VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription attributes[3] = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, albedo)}};
    VkPipelineVertexInputStateCreateInfo vin{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vin.vertexBindingDescriptionCount = 1;
    vin.pVertexBindingDescriptions = &binding;
    vin.vertexAttributeDescriptionCount = 3;
    vin.pVertexAttributeDescriptions = attributes;
    VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkViewport viewport{0, 0, float(kW), float(kH), 0, 1};
    VkRect2D scissor{{0, 0}, {kW, kH}};
    VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    vp.viewportCount = 1;
    vp.pViewports = &viewport;
    vp.scissorCount = 1;
    vp.pScissors = &scissor;
    VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    rs.polygonMode = VK_POLYGON_MODE_FILL;
    rs.cullMode = VK_CULL_MODE_NONE;
    rs.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    ds.depthTestEnable = VK_TRUE;
    ds.depthWriteEnable = VK_TRUE;
    ds.depthCompareOp = VK_COMPARE_OP_GREATER;  // reverse-Z
    VkPipelineColorBlendAttachmentState blend[3]{};
    for (auto& b : blend) b.colorWriteMask = 0xF;
    VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    cb.attachmentCount = 3;
    cb.pAttachments = blend;
    const VkFormat colorFormats[3] = {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT,
                                      VK_FORMAT_R32G32B32A32_SFLOAT};
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 3;
    rendering.pColorAttachmentFormats = colorFormats;
    rendering.depthAttachmentFormat = VK_FORMAT_D32_SFLOAT;
    VkGraphicsPipelineCreateInfo gpi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    gpi.stageCount = 2;
    gpi.pStages = stages;
    gpi.pVertexInputState = &vin;
    gpi.pInputAssemblyState = &ia;
    gpi.pViewportState = &vp;
    gpi.pRasterizationState = &rs;
    gpi.pMultisampleState = &ms;
    gpi.pDepthStencilState = &ds;
    gpi.pColorBlendState = &cb;
    gpi.layout = rasterLayout;
    VkPipeline rasterPipeline;
    check(vkCreateGraphicsPipelines(vk.device, VK_NULL_HANDLE, 1, &gpi, nullptr, &rasterPipeline), "raster pipeline");

    // The shading set: your light buffers and the culler's output (lights.glsl), your G-buffer,
    // the output and (9) the directional lights' indices.
    std::vector<VkDescriptorSetLayoutBinding> sb;
    for (uint32_t b = 0; b <= 9; ++b)
      sb.push_back({b, b == 4 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                              : (b >= 5 && b <= 7) ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                    1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    VkDescriptorSetLayoutCreateInfo sli{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    sli.bindingCount = uint32_t(sb.size());
    sli.pBindings = sb.data();
    VkDescriptorSetLayout shadeSetLayout;
    check(vkCreateDescriptorSetLayout(vk.device, &sli, nullptr, &shadeSetLayout), "set layout");
    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 6}, {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 3}};
    VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpi.maxSets = 1;
    dpi.poolSizeCount = 3;
    dpi.pPoolSizes = sizes;
    VkDescriptorPool descriptorPool;
    check(vkCreateDescriptorPool(vk.device, &dpi, nullptr, &descriptorPool), "descriptor pool");
    VkDescriptorSetAllocateInfo dsa{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    dsa.descriptorPool = descriptorPool;
    dsa.descriptorSetCount = 1;
    dsa.pSetLayouts = &shadeSetLayout;
    VkDescriptorSet shadeSet;
    check(vkAllocateDescriptorSets(vk.device, &dsa, &shadeSet), "descriptor set");
    VkPushConstantRange shadePush{VK_SHADER_STAGE_COMPUTE_BIT, 0, 12};  // size, directional light count
    VkPipelineLayoutCreateInfo cli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    cli.setLayoutCount = 1;
    cli.pSetLayouts = &shadeSetLayout;
    cli.pushConstantRangeCount = 1;
    cli.pPushConstantRanges = &shadePush;
    VkPipelineLayout shadeLayout;
    check(vkCreatePipelineLayout(vk.device, &cli, nullptr, &shadeLayout), "shade layout");
    VkComputePipelineCreateInfo cpi{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    cpi.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, comp, "main"};
    cpi.layout = shadeLayout;
    VkPipeline shadePipeline;
    check(vkCreateComputePipelines(vk.device, VK_NULL_HANDLE, 1, &cpi, nullptr, &shadePipeline), "shade pipeline");
    // (Re)points the shading set at the culler's current output (it changes when lists grow).
    auto writeShadeSet = [&] {
      const unilight::CullOutput& out = culler.output();
      VkDescriptorBufferInfo buffers[7] = {{positionBuffer.buffer, 0, VK_WHOLE_SIZE}, {paramBuffer.buffer, 0, VK_WHOLE_SIZE},
                                           {out.lists, 0, VK_WHOLE_SIZE},           {out.counts, 0, VK_WHOLE_SIZE},
                                           {out.grid, 0, VK_WHOLE_SIZE},            {shaded.buffer, 0, VK_WHOLE_SIZE},
                                           {directionalBuffer.buffer, 0, VK_WHOLE_SIZE}};
      VkDescriptorImageInfo images[3];
      std::vector<VkWriteDescriptorSet> writes;
      for (uint32_t b = 0; b <= 9; ++b) {
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = shadeSet;
        w.dstBinding = b;
        w.descriptorCount = 1;
        w.descriptorType = sb[b].descriptorType;
        if (b >= 5 && b <= 7) {
          images[b - 5] = {VK_NULL_HANDLE, gbuffer[b - 5].view, VK_IMAGE_LAYOUT_GENERAL};
          w.pImageInfo = &images[b - 5];
        } else {
          w.pBufferInfo = &buffers[b == 8 ? 5 : b == 9 ? 6 : b];
        }
        writes.push_back(w);
      }
      vkUpdateDescriptorSets(vk.device, uint32_t(writes.size()), writes.data(), 0, nullptr);
    };

    // ---- One frame: G-buffer, cull, shade; again while the culler's lists grow -------------
    VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    cai.commandPool = vk.pool;
    cai.commandBufferCount = 1;
    VkCommandBuffer cmd;
    check(vkAllocateCommandBuffers(vk.device, &cai, &cmd), "vkAllocateCommandBuffers");
    int rounds = 0;
    for (bool again = true, first = true; again && rounds < 8; ++rounds, first = false) {
      writeShadeSet();
      VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
      vkBeginCommandBuffer(cmd, &bi);
      if (first) {
        toGeneral(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT);
        for (Image& g : gbuffer) toGeneral(cmd, g.image, VK_IMAGE_ASPECT_COLOR_BIT);
      } else {  // the last round's reads of the G-buffer and depth before this round clears them
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
      }
      VkRenderingAttachmentInfo colors[3];
      for (int i = 0; i < 3; ++i) {
        colors[i] = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        colors[i].imageView = gbuffer[i].view;
        colors[i].imageLayout = VK_IMAGE_LAYOUT_GENERAL;
        colors[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        colors[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      }
      VkRenderingAttachmentInfo depthInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      depthInfo.imageView = depth.view;
      depthInfo.imageLayout = VK_IMAGE_LAYOUT_GENERAL;
      depthInfo.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      depthInfo.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      depthInfo.clearValue.depthStencil = {0.0f, 0};  // reverse-Z: far is 0
      VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
      ri.renderArea = scissor;
      ri.layerCount = 1;
      ri.colorAttachmentCount = 3;
      ri.pColorAttachments = colors;
      ri.pDepthAttachment = &depthInfo;
      vkCmdBeginRendering(cmd, &ri);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, rasterPipeline);
      vkCmdPushConstants(cmd, rasterLayout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(clipFromWorld), &clipFromWorld);
      VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer.buffer, &offset);
      vkCmdDraw(cmd, uint32_t(vertices.size()), 1, 0, 0);
      vkCmdEndRendering(cmd);
      // unilight: its leading barrier makes the depth written above visible to its compute reads.
      culler.record(cmd, {positionBuffer.buffer, kLights + 1}, view);
      // The culler's trailing barrier covers its lists; the G-buffer needs this one.
      memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, shadePipeline);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, shadeLayout, 0, 1, &shadeSet, 0, nullptr);
      const uint32_t constants[3] = {kW, kH, uint32_t(std::size(directionalIndices))};
      vkCmdPushConstants(cmd, shadeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants), constants);
      vkCmdDispatch(cmd, (kW + 7) / 8, (kH + 7) / 8, 1);
      // Results and the G-buffer to the host, for the brute-force check.
      memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
      for (int i = 0; i < 3; ++i) {
        VkBufferImageCopy region{};
        region.bufferOffset = VkDeviceSize(i) * kW * kH * 16;
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {kW, kH, 1};
        vkCmdCopyImageToBuffer(cmd, gbuffer[i].image, VK_IMAGE_LAYOUT_GENERAL, gbufferCopy.buffer, 1, &region);
      }
      memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                    VK_ACCESS_2_HOST_READ_BIT);
      vkEndCommandBuffer(cmd);
      VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
      si.commandBufferCount = 1;
      si.pCommandBuffers = &cmd;
      check(vkQueueSubmit(vk.queue, 1, &si, VK_NULL_HANDLE), "vkQueueSubmit");
      check(vkQueueWaitIdle(vk.queue), "vkQueueWaitIdle");
      again = culler.finishFrame().recordAgain;
    }

    // ---- The brute-force check: every light at every covered pixel, on the CPU -------------
    const auto* g = static_cast<const glm::vec4*>(gbufferCopy.mapped);
    const auto* gpu = static_cast<const glm::vec4*>(shaded.mapped);
    unilight::Image png{kW, kH, std::vector<uint8_t>(size_t(kW) * kH * 4)};
    int worst = 0;
    size_t covered = 0, lit = 0;
    for (uint32_t p = 0; p < kW * kH; ++p) {
      const glm::vec4 P = g[p], N = g[kW * kH + p], albedo = g[2 * kW * kH + p];
      glm::vec3 expected(0.0f);
      if (P.w > 0.0f) {
        ++covered;
        glm::vec3 diffuse(0.0f), specular(0.0f);
        // The sun first, as the shader adds it; its light reaches every point.
        const cpu::SurfaceBrdf surface = cpu::makeSurfaceBrdf(UL_SHADING_LAMBERT, glm::vec3(N), glm::vec3(N),
                                                              glm::vec3(1.0f), 0.0f, 1.0f, 1.0f);
        const unilight::gpu_shared::GpuLightParams& s = params[kLights];
        const unilight::gpu_shared::GpuPointLight sun{positions[kLights], s.color, s.attenuation, s.direction, s.cone, s.kind};
        cpu::accumulateLight(sun, glm::vec3(P) - glm::vec3(positions[kLights]), glm::vec3(s.direction), surface, diffuse,
                             specular);
        for (uint32_t i = 0; i < kLights; ++i)
          cpu::accumulatePointLight(glm::vec3(P) - glm::vec3(positions[i]), glm::vec3(N), glm::vec3(N),
                                    glm::vec3(params[i].color), params[i].attenuation, positions[i].w, false, 1.0f,
                                    diffuse, specular);
        expected = glm::vec3(albedo) * diffuse;
      }
      const glm::vec3 e = cpu::encodeDisplay(expected, 1.0f), a = cpu::encodeDisplay(glm::vec3(gpu[p]), 1.0f);
      for (int c = 0; c < 3; ++c) {
        const int ev = int(std::lround(e[c] * 255.0f)), av = int(std::lround(a[c] * 255.0f));
        worst = std::max(worst, std::abs(ev - av));
        png.rgba[size_t(p) * 4 + c] = uint8_t(av);
      }
      png.rgba[size_t(p) * 4 + 3] = 255;
      lit += (e.x + e.y + e.z) > 0.05f ? 1 : 0;
    }
    unilight::writePng(png, "own-device.png");
    std::printf("own-device: %ux%u, %u point lights + 1 directional, %d culling round(s); %zu pixels covered, %zu lit; "
                "worst difference from brute force %d/255; %zu validation message(s); wrote own-device.png\n",
                kW, kH, kLights, rounds, covered, lit, worst, gMessages.size());
    if (worst > 2 || covered < size_t(kW) * kH / 2 || lit < covered / 4) exitCode = 1;

    vkDestroyPipeline(vk.device, shadePipeline, nullptr);
    vkDestroyPipelineLayout(vk.device, shadeLayout, nullptr);
    vkDestroyDescriptorPool(vk.device, descriptorPool, nullptr);
    vkDestroyDescriptorSetLayout(vk.device, shadeSetLayout, nullptr);
    vkDestroyPipeline(vk.device, rasterPipeline, nullptr);
    vkDestroyPipelineLayout(vk.device, rasterLayout, nullptr);
    for (VkShaderModule m : {vert, frag, comp}) vkDestroyShaderModule(vk.device, m, nullptr);
    for (Image& i : gbuffer) destroy(vk, i);
    destroy(vk, depth);
    for (Buffer* b : {&vertexBuffer, &positionBuffer, &paramBuffer, &directionalBuffer, &shaded, &gbufferCopy}) destroy(vk, *b);
  }  // the culler and the engine go before the device
  vkDestroyCommandPool(vk.device, vk.pool, nullptr);
  vkDestroyDevice(vk.device, nullptr);
  auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(vk.instance, "vkDestroyDebugUtilsMessengerEXT"));
  destroyMessenger(vk.instance, vk.messenger, nullptr);
  vkDestroyInstance(vk.instance, nullptr);
  if (!gMessages.empty()) exitCode = 1;
  return exitCode;
} catch (const std::exception& e) {
  std::fprintf(stderr, "own-device: %s\n", e.what());
  return 2;
}
