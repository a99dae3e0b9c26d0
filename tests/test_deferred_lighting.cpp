// The public DeferredLighting on the caller's own device: the caller's G-buffer (its images, filled
// by its own copies from a ray-cast scene: a floor, a wall and a sphere, sky above), its own light
// buffers, the public LightCuller's tile lists; the lit target matches a brute-force loop over every
// light (point_light.h on the CPU) within 2/255 after display encoding, the light counts equal the
// tiles' list lengths, overflow follows the culler's protocol, and the caller's validation layer
// (with synchronization validation) stays silent.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>

#include "caller_device.h"
#include "expect_invalid.h"
#include "core/gpu_light.h"
#include "core/lighting_reference.h"
#include "shared_types.h"

namespace unilight::test {
namespace {

namespace gs = unilight::gpu_shared;
constexpr uint32_t kW = 120, kH = 72;  // 7.5 x 4.5 tiles: partial tiles on both edges

// A device-local 2D image of the caller, with its view.
struct CallerImage {
  VkDevice device = VK_NULL_HANDLE;
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  CallerImage(CallerDevice& c, VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags a) : device(c.device), aspect(a) {
    VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ci.imageType = VK_IMAGE_TYPE_2D;
    ci.format = format;
    ci.extent = {kW, kH, 1};
    ci.mipLevels = 1;
    ci.arrayLayers = 1;
    ci.samples = VK_SAMPLE_COUNT_1_BIT;
    ci.usage = usage;
    if (vkCreateImage(device, &ci, nullptr, &image) != VK_SUCCESS) throw std::runtime_error("vkCreateImage");
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device, image, &req);
    VkPhysicalDeviceMemoryProperties mem;
    vkGetPhysicalDeviceMemoryProperties(c.physical, &mem);
    uint32_t type = 0;
    while (!((req.memoryTypeBits >> type) & 1u) ||
           !(mem.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT))
      ++type;
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = type;
    vkAllocateMemory(device, &ai, nullptr, &memory);
    vkBindImageMemory(device, image, memory, 0);
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format;
    vi.subresourceRange = {aspect, 0, 1, 0, 1};
    vkCreateImageView(device, &vi, nullptr, &view);
  }
  ~CallerImage() {
    vkDestroyImageView(device, view, nullptr);
    vkDestroyImage(device, image, nullptr);
    vkFreeMemory(device, memory, nullptr);
  }
  CallerImage(const CallerImage&) = delete;
  CallerImage& operator=(const CallerImage&) = delete;

  void toGeneral(VkCommandBuffer cmd) const {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = VK_PIPELINE_STAGE_2_NONE;
    b.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    b.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    b.newLayout = VK_IMAGE_LAYOUT_GENERAL;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, 1, 0, 1};
    VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    d.imageMemoryBarrierCount = 1;
    d.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &d);
  }
  void copyFrom(VkCommandBuffer cmd, VkBuffer buffer) const {
    VkBufferImageCopy region{};
    region.imageSubresource = {aspect, 0, 0, 1};
    region.imageExtent = {kW, kH, 1};
    vkCmdCopyBufferToImage(cmd, buffer, image, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
  }
  void copyTo(VkCommandBuffer cmd, VkBuffer buffer) const {
    VkBufferImageCopy region{};
    region.imageSubresource = {aspect, 0, 0, 1};
    region.imageExtent = {kW, kH, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_GENERAL, buffer, 1, &region);
  }
};

// The caller's scene, ray-cast per pixel centre: world position, normal, material and reverse-Z depth.
struct GBufferTexels {
  std::vector<float> depth;
  std::vector<glm::vec4> position, normal, albedo;
  glm::vec3 eye{0.0f, 2.0f, 8.0f};
  CullView view;
};

GBufferTexels castScene() {
  GBufferTexels g;
  g.view.nearPlane = 0.1f;
  g.view.farPlane = 40.0f;
  g.view.viewFromWorld = glm::lookAt(g.eye, glm::vec3(0.0f, 1.5f, 0.0f), glm::vec3(0, 1, 0));
  g.view.clipFromView = glm::perspectiveRH_ZO(glm::radians(60.0f), float(kW) / float(kH), g.view.farPlane, g.view.nearPlane);
  g.view.clipFromView[1][1] *= -1.0f;
  const glm::mat4 clipFromWorld = g.view.clipFromView * g.view.viewFromWorld;
  const glm::mat4 worldFromClip = glm::inverse(clipFromWorld);
  const glm::vec3 sphere(1.0f, 1.0f, 0.0f);
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const glm::vec2 ndc((x + 0.5f) / kW * 2.0f - 1.0f, (y + 0.5f) / kH * 2.0f - 1.0f);
      glm::vec4 far = worldFromClip * glm::vec4(ndc, 0.5f, 1.0f);
      const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - g.eye);
      std::optional<float> t;
      glm::vec3 n(0.0f);
      auto take = [&](float candidate, glm::vec3 normal) {
        if (candidate > 0.0f && (!t || candidate < *t)) t = candidate, n = normal;
      };
      if (dir.y < 0.0f) take(-g.eye.y / dir.y, glm::vec3(0, 1, 0));  // the floor, y = 0
      if (dir.z < 0.0f) {  // the wall z = -6, 5 m high: sky above it
        const float tw = (-6.0f - g.eye.z) / dir.z;
        if ((g.eye + dir * tw).y < 5.0f) take(tw, glm::vec3(0, 0, 1));
      }
      const glm::vec3 oc = g.eye - sphere;  // the sphere, radius 1
      const float b = glm::dot(oc, dir), disc = b * b - (glm::dot(oc, oc) - 1.0f);
      if (disc > 0.0f) {
        const float ts = -b - std::sqrt(disc);
        take(ts, glm::normalize(g.eye + dir * ts - sphere));
      }
      if (!t) {
        g.depth.push_back(0.0f);
        g.position.push_back(glm::vec4(0.0f));
        g.normal.push_back(glm::vec4(0.0f));
        g.albedo.push_back(glm::vec4(0.0f));
        continue;
      }
      const glm::vec3 P = g.eye + dir * *t;
      const glm::vec4 clip = clipFromWorld * glm::vec4(P, 1.0f);
      g.depth.push_back(clip.z / clip.w);
      g.position.push_back(glm::vec4(P, 1.0f));
      g.normal.push_back(glm::vec4(n, 0.25f + 0.5f * float((x / 5 + y / 7) % 2)));  // w: specular strength
      g.albedo.push_back(glm::vec4(0.3f + 0.6f * float(x) / kW, 0.8f, 0.3f + 0.6f * float(y) / kH,
                                   8.0f + float((x * 7 + y * 3) % 56)));  // a: shininess
    }
  return g;
}

// Procedural point lights, a directional light among them (in no list: passed by index) and a spot.
struct Lights {
  LightSet set;
  std::vector<glm::vec4> positions;  // culling spheres
  std::vector<gs::GpuLightParams> params;
  std::vector<uint32_t> directional;
};
Lights makeLights(uint32_t count, float radius) {
  const LightSet procedural = LightSet::procedural({.count = count, .seed = 5, .radius = radius},
                                                   glm::vec3(-6.0f, 0.2f, -6.0f), glm::vec3(6.0f, 4.5f, 3.0f));
  std::vector<PointLight> all(procedural.lights().begin(), procedural.lights().end());
  PointLight sun;
  sun.type = LightType::Directional;
  sun.direction = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.4f));
  sun.color = glm::vec3(1.0f, 0.9f, 0.7f);
  sun.intensity = 0.15f;
  all.insert(all.begin() + count / 2, sun);
  PointLight spot;
  spot.type = LightType::Spot;
  spot.position = glm::vec3(-1.5f, 3.5f, 0.5f);
  spot.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  spot.outerConeAngle = 0.5f;
  spot.intensity = 4.0f;
  all.push_back(spot);
  Lights l{LightSet(all), {}, {}, {}};
  for (size_t i = 0; i < l.set.size(); ++i) {
    l.positions.push_back(core::gpuLightSphere(l.set[i], l.set.positionAt(i, 0.0), kDefaultLightThreshold));
    l.params.push_back(core::gpuLightParams(l.set[i], kDefaultLightThreshold));
    if (l.set[i].type == LightType::Directional) l.directional.push_back(uint32_t(i));
  }
  return l;
}

template <typename T>
std::unique_ptr<CallerDevice::HostBuffer> upload(CallerDevice& c, const std::vector<T>& data) {
  auto b = c.hostBuffer(data.size() * sizeof(T));
  std::memcpy(b->mapped, data.data(), b->size);
  return b;
}

TEST(PublicDeferredLighting, LightsTheCallersGBufferAsBruteForceDoes) {
  CallerDevice caller;
  Engine engine(caller.context());
  const GBufferTexels texels = castScene();
  // 600 lights of 4 m: tiles along the floor want more than the culler's first 256 a list.
  const Lights lights = makeLights(600, 4.0f);
  const DeferredShading shading{.cameraPosition = texels.eye, .ambient = 0.03f, .specular = true};

  constexpr VkImageUsageFlags kIn = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  CallerImage depth(caller, VK_FORMAT_D32_SFLOAT, kIn, VK_IMAGE_ASPECT_DEPTH_BIT);
  CallerImage position(caller, VK_FORMAT_R32G32B32A32_SFLOAT, kIn, VK_IMAGE_ASPECT_COLOR_BIT);
  CallerImage normal(caller, VK_FORMAT_R32G32B32A32_SFLOAT, kIn, VK_IMAGE_ASPECT_COLOR_BIT);
  CallerImage albedo(caller, VK_FORMAT_R32G32B32A32_SFLOAT, kIn, VK_IMAGE_ASPECT_COLOR_BIT);
  CallerImage target(caller, VK_FORMAT_R16G16B16A16_SFLOAT, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                     VK_IMAGE_ASPECT_COLOR_BIT);
  auto depthTexels = upload(caller, texels.depth), positionTexels = upload(caller, texels.position);
  auto normalTexels = upload(caller, texels.normal), albedoTexels = upload(caller, texels.albedo);
  auto positions = upload(caller, lights.positions), params = upload(caller, lights.params);
  auto lightCounts = caller.hostBuffer(VkDeviceSize(kW) * kH * 4);
  auto lit = caller.hostBuffer(VkDeviceSize(kW) * kH * 8);
  caller.submit([&](VkCommandBuffer cmd) {
    for (const CallerImage* i : {&depth, &position, &normal, &albedo, &target}) i->toGeneral(cmd);
  });

  LightCuller culler(engine, {.width = kW, .height = kH, .depth = CullDepth::Image});
  culler.setDepth(depth.view, VK_IMAGE_LAYOUT_GENERAL);
  DeferredLighting lighting(engine, {.width = kW, .height = kH, .countLights = true});
  std::vector<uint32_t> tileCounts;
  int rounds = 0;
  CullResult result;
  do {
    const CullOutput out = culler.output();
    auto tileCountCopy = caller.hostBuffer(VkDeviceSize(out.tilesX) * out.tilesY * 4);
    caller.submit([&](VkCommandBuffer cmd) {
      // The caller's depth pass, the culling, then its G-buffer pass: the lighting's leading
      // barrier is what orders these copies before its reads.
      depth.copyFrom(cmd, depthTexels->buffer);
      culler.record(cmd, {positions->buffer, uint32_t(lights.positions.size())}, texels.view);
      position.copyFrom(cmd, positionTexels->buffer);
      normal.copyFrom(cmd, normalTexels->buffer);
      albedo.copyFrom(cmd, albedoTexels->buffer);
      lighting.record(cmd, {.gbuffer = {.depth = depth.view, .position = position.view, .normal = normal.view,
                                        .albedo = albedo.view},
                            .target = target.view,
                            .lists = culler.output(),
                            .lights = {positions->buffer, params->buffer, lights.directional},
                            .shading = shading,
                            .lightCounts = lightCounts->buffer});
      // The contract covers shader reads after record(); copies need the caller's own barrier.
      CallerDevice::barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      target.copyTo(cmd, lit->buffer);
      VkBufferCopy c{0, 0, tileCountCopy->size};
      vkCmdCopyBuffer(cmd, out.counts, tileCountCopy->buffer, 1, &c);
      CallerDevice::barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                            VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    result = culler.finishFrame();
    tileCounts.resize(size_t(out.tilesX) * out.tilesY);
    std::memcpy(tileCounts.data(), tileCountCopy->mapped, tileCountCopy->size);
    if (rounds == 0) {
      EXPECT_TRUE(result.recordAgain) << "600 lights of 4 m must overflow lists of 256";
    }
  } while (result.recordAgain && ++rounds < 8);
  ASSERT_FALSE(result.recordAgain) << "the grown lists must hold the frame";

  const auto* gpu = static_cast<const uint16_t*>(lit->mapped);
  const auto* counts = static_cast<const uint32_t*>(lightCounts->mapped);
  const uint32_t tilesX = culler.output().tilesX;
  int worst = 0;
  size_t covered = 0, brightPixels = 0, countMismatches = 0;
  for (uint32_t p = 0; p < kW * kH; ++p) {
    glm::vec3 expected(0.0f);
    const uint32_t x = p % kW, y = p / kW;
    const uint32_t tileCount = tileCounts[(y / UL_TILE_SIZE) * tilesX + x / UL_TILE_SIZE];
    if (texels.depth[p] > 0.0f) {
      ++covered;
      const glm::vec3 P(texels.position[p]), N = glm::normalize(glm::vec3(texels.normal[p]));
      const glm::vec3 V = glm::normalize(texels.eye - P);
      expected = reference::shadePoint(P, N, V, glm::vec3(texels.albedo[p]), lights.set, 0.0, kDefaultLightThreshold,
                                       shading.ambient, true, texels.albedo[p].a, texels.normal[p].w);
      countMismatches += counts[p] != tileCount + lights.directional.size() ? 1 : 0;  // its list and every directional light
    } else {
      countMismatches += counts[p] != 0u ? 1 : 0;
    }
    const glm::vec3 actual(glm::unpackHalf1x16(gpu[p * 4]), glm::unpackHalf1x16(gpu[p * 4 + 1]),
                           glm::unpackHalf1x16(gpu[p * 4 + 2]));
    const glm::vec3 e = reference::encodeDisplay(expected, 1.0f), a = reference::encodeDisplay(actual, 1.0f);
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(int(std::lround(e[c] * 255.0f)) - int(std::lround(a[c] * 255.0f))));
    brightPixels += e.x + e.y + e.z > 0.3f ? 1 : 0;
  }
  std::printf("deferred lighting %ux%u, %zu lights: %d round(s) of growth, %zu pixels covered, longest list %u, "
              "worst difference from brute force %d/255\n",
              kW, kH, lights.positions.size(), rounds, covered,
              *std::max_element(tileCounts.begin(), tileCounts.end()), worst);
  EXPECT_LE(worst, 2) << "worst difference from brute force, in 1/255";
  EXPECT_GT(covered, size_t(kW) * kH / 2) << "floor, wall and sphere cover most of the view";
  EXPECT_LT(covered, size_t(kW) * kH) << "some sky is left";
  EXPECT_GT(brightPixels, covered / 4) << "the lights light the scene";
  EXPECT_EQ(countMismatches, 0u) << "light counts are the tiles' list lengths plus the directional lights (0 in the sky)";
  EXPECT_GT(*std::max_element(tileCounts.begin(), tileCounts.end()), 256u) << "lists grew past 256";
  const std::vector<std::string> messages = caller.takeMessages();
  EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s), first: " << messages.front();
}

TEST(PublicDeferredLighting, BadInputIsNamed) {
  CallerDevice caller;
  Engine engine(caller.context());
  expectInvalidArgument([&] { DeferredLighting d(engine, {.width = 64, .height = 0}); }, "64x0");
  DeferredLighting lighting(engine, {.width = 64, .height = 48});
  LightCuller clusters(engine, {.width = 64, .height = 48, .depth = CullDepth::None});
  LightCuller tiles(engine, {.width = 64, .height = 48, .depth = CullDepth::Image});
  auto positions = caller.hostBuffer(64);
  // Handles that must never be read: record() refuses before it touches any of them.
  const auto fake = reinterpret_cast<VkImageView>(uintptr_t(0x1000));
  DeferredFrame good{.gbuffer = {.depth = fake, .position = fake, .normal = fake, .albedo = fake},
                     .target = fake,
                     .lists = tiles.output(),
                     .lights = {positions->buffer, positions->buffer}};
  caller.submit([&](VkCommandBuffer cmd) {
    DeferredFrame f = good;
    f.gbuffer.normal = VK_NULL_HANDLE;
    expectInvalidArgument([&] { lighting.record(cmd, f); }, "gbuffer.normal");
    f = good;
    f.target = VK_NULL_HANDLE;
    expectInvalidArgument([&] { lighting.record(cmd, f); }, "target");
    f = good;
    f.lights.params = VK_NULL_HANDLE;
    expectInvalidArgument([&] { lighting.record(cmd, f); }, "lights.params");
    f = good;
    f.lists = clusters.output();
    expectInvalidArgument([&] { lighting.record(cmd, f); }, "CullDepth::Image");
    f = good;
    f.lightCounts = positions->buffer;
    expectInvalidArgument([&] { lighting.record(cmd, f); }, "countLights is off");
  });
  caller.submit([&](VkCommandBuffer cmd) {
    DeferredFrame f = good;
    const std::vector<uint32_t> suns(17, 0u);
    f.lights.directional = suns;
    expectInvalidArgument([&] { lighting.record(cmd, f); }, "17 directional lights");
  });
  EXPECT_TRUE(caller.takeMessages().empty());
}

}  // namespace
}  // namespace unilight::test
