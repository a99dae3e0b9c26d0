#include "techniques/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include "core/gpu_light.h"
#include "core/parallel.h"
#include "embedded_shaders.h"
#include "gpu/vk_check.h"
#include "lights/exact_light_count.h"
#include "techniques/heatmap_legend.h"

namespace unilight::techniques {
namespace {

constexpr VkShaderStageFlags kAllStages = VK_SHADER_STAGE_VERTEX_BIT |
                                          VK_SHADER_STAGE_FRAGMENT_BIT |
                                          VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkShaderStageFlags kRasterStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_SRC_BIT;

// Brute-force frames beyond this many light evaluations would run for tens of seconds: refused
// rather than risking a device loss. (lavapipe: ~0.36 G/s; an H100's fragment path: ~28 G/s.)
constexpr double kMaxBruteForceEvaluationsCpu = 4e9;
constexpr double kMaxBruteForceEvaluationsGpu = 4e11;
// llvmpipe (Mesa 22.3) ends a shader invocation's loops once they have run 65,535 iterations in
// all (LP_MAX_TGSI_LOOP_ITERATIONS), silently: a shading loop over more lights than that would
// leave the rest out. The culler keeps its own loops within it (shared_types.h,
// UL_SPEC_CULL_ONE_SUBGROUP); a shading loop takes up to 10 iterations for 8 lights (the tile
// loop's lanes and their ballot), so CPU devices refuse a frame whose lights, or whose longest
// list, pass this.
constexpr size_t kMaxLoopLightsCpu = 50000;

std::string cpuLoopLimit(size_t lights) {
  return fmt::format("{} lights; on a CPU Vulkan device (llvmpipe) a shader's loops stop after 65,535 "
                     "iterations, so at most {} lights are shaded in one loop: use fewer lights, a smaller "
                     "radius or a GPU",
                     lights, kMaxLoopLightsCpu);
}

bool finite3(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void validateCamera(const Camera& c) {
  auto fail = [](const std::string& what) { throw Error(ErrorKind::InvalidArgument, "camera: " + what); };
  if (!finite3(c.position) || !finite3(c.target)) fail("position and target must be finite");
  if (glm::length(c.target - c.position) < 1e-6f) fail("position and target coincide");
  if (!(c.fovYDegrees > 0.5f && c.fovYDegrees < 179.0f))
    fail(fmt::format("field of view {} degrees is outside (0.5, 179)", c.fovYDegrees));
  if (!(c.nearPlane > 0.0f) || !std::isfinite(c.nearPlane))
    fail(fmt::format("near plane {} must be > 0", c.nearPlane));
  if (c.farPlane != 0.0f && !(c.farPlane > c.nearPlane && std::isfinite(c.farPlane)))
    fail(fmt::format("far plane {} must be beyond the near plane", c.farPlane));
}

// The scene with its draws in glTF's order of alpha modes: opaque, then MASK, then BLEND, so that
// what a cut-out or blended surface shows behind it is already drawn (forward techniques).
Scene inDrawOrder(const Scene& scene) {
  Scene ordered = scene;
  auto modeOf = [&](const DrawChunk& d) {
    return d.material < scene.materials.size() ? uint32_t(scene.materials[d.material].alphaMode) : 0u;
  };
  std::stable_sort(ordered.draws.begin(), ordered.draws.end(),
                   [&](const DrawChunk& a, const DrawChunk& b) { return modeOf(a) < modeOf(b); });
  return ordered;
}

uint32_t shadingModelOf(Shading shading) {
  switch (shading) {
    case Shading::BlinnPhong: return UL_SHADING_BLINN_PHONG;
    case Shading::Pbr: return UL_SHADING_PBR;
    default: return UL_SHADING_LAMBERT;
  }
}

// The UL_LIGHT_KINDS_* bits of a set's lights: what its lighting pipelines must handle.
uint32_t lightKindsOf(const LightSet& lights) {
  uint32_t kinds = 0;
  for (const PointLight& l : lights.lights()) {
    if (l.type == LightType::Directional) {
      kinds |= UL_LIGHT_KINDS_DIRECTIONAL;
      continue;
    }
    if (l.type == LightType::Spot) kinds |= UL_LIGHT_KINDS_SPOT;
    kinds |= l.falloff == LightFalloff::InverseSquareWindow ? UL_LIGHT_KINDS_WINDOW : UL_LIGHT_KINDS_ATTENUATION;
  }
  return kinds;
}

}  // namespace

TechniqueRenderer::TechniqueRenderer(gpu::Device& device, const Scene& scene,
                                     const RendererOptions& options, const RendererTestingOptions& testing)
    : device_(device), scene_(inDrawOrder(scene)), options_(options) {
  const TechniqueInfo* info = findTechnique(options.technique);
  if (!info)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("technique id {} is not a technique (Auto is resolved by the Engine)",
                            uint32_t(options.technique)));
  const uint32_t maxDim = std::min(device.limits().maxImageDimension2D, 16384u);
  if (options.width == 0 || options.height == 0 || options.width > maxDim || options.height > maxDim)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("size {}x{} is outside 1x1 .. {}x{}", options.width, options.height,
                            maxDim, maxDim));
  if (options.lightsPerPass < 1 || options.lightsPerPass > UL_MAX_LIGHTS_PER_PASS)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("lights per pass {} is outside 1..{}", options.lightsPerPass,
                            UL_MAX_LIGHTS_PER_PASS));
  if (!(options.lightThreshold > 0.0f && options.lightThreshold < 1.0f))
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("light threshold {} is outside (0, 1)", options.lightThreshold));
  if (!(options.exposure > 0.0f) || !std::isfinite(options.exposure) ||
      !std::isfinite(options.ambient) || options.ambient < 0.0f)
    throw Error(ErrorKind::InvalidArgument, "exposure must be > 0 and ambient >= 0, both finite");
  if (options.view == ViewMode::LightCount && !info->culled)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("the light-count view is for culled techniques; '{}' evaluates every "
                            "light everywhere",
                            info->name));
  if (uint32_t(options.shading) > uint32_t(Shading::Pbr))
    throw Error(ErrorKind::InvalidArgument, fmt::format("shading id {} is not a shading model", uint32_t(options.shading)));
  scene_.validate();
  options_.shading = resolveShading(options.shading, scene_, options.specular);
  technique_ = info->create();
  recorder_ = std::make_unique<gpu::FrameRecorder>(device, device.info().gpuTimestamps);
  uploadScene();
  createTargets(testing.resolveToImage);
  ensureLightCapacity(std::max<uint64_t>(options.maxLights, 1024));

  ctx_.device = &device_;
  ctx_.scene = &scene_;
  ctx_.options = options_;
  ctx_.initialListCapacity = testing.initialListCapacity;
  ctx_.shadeLanes = testing.shadeLanes;
  ctx_.subgroupSkip = testing.subgroupSkip;
  ctx_.cullGroup = testing.cullGroup;
  ctx_.unrollLights = testing.unrollLights;
  ctx_.cullScratchEntries = testing.cullScratchEntries;
  ctx_.cullBlock = testing.cullBlock;
  ctx_.cullCellTest = testing.cullCellTest;
  ctx_.cullBitmask = testing.cullBitmask;
  ctx_.cullCoarseBitmask = testing.cullCoarseBitmask;
  ctx_.vertices = &vertices_;
  ctx_.lightPositions = &lights_->positions;
  ctx_.lightMotion = &lights_->motion;
  ctx_.lightParams = &lights_->params;
  ctx_.hostLightPositions = [this] { return lights_->hostPositions().data(); };
  ctx_.indices = &indices_;
  ctx_.textures = &textures_;
  ctx_.materialSampler = materialSampler_.handle();
  ctx_.hdr = &hdr_;
  ctx_.depth = &depth_;
  ctx_.frameSet = &frameSet_;
  ctx_.materialSets = &materialSets_;
  ctx_.gpuMaterials = &gpuMaterials_;
  ctx_.lightCountBuffer = &lightCount_;
  ctx_.recorder = recorder_.get();
  technique_->create(ctx_);
}

TechniqueRenderer::~TechniqueRenderer() {
  try {
    device_.waitIdle();
  } catch (...) {
  }
}

void TechniqueRenderer::createTargets(int32_t resolveToImage) {
  const uint32_t w = options_.width, h = options_.height;
  // Targets live in GENERAL: each is a colour/depth attachment, a storage image and a texture
  // over one frame; pass boundaries carry the barriers.
  gpu::ImageDesc hdr{w, h, 1, VK_FORMAT_R16G16B16A16_SFLOAT,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                         VK_IMAGE_USAGE_TRANSFER_SRC_BIT};  // read back by captureExposure (tests)
  hdr_ = gpu::createImageInLayout(device_, hdr, VK_IMAGE_LAYOUT_GENERAL, "HDR target");
  gpu::ImageDesc depth{w, h, 1, VK_FORMAT_D32_SFLOAT,
                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                       VK_IMAGE_ASPECT_DEPTH_BIT};
  depth_ = gpu::createImageInLayout(device_, depth, VK_IMAGE_LAYOUT_GENERAL, "depth buffer");
  lightCount_ = gpu::Buffer(device_, size_t(w) * h * 4, kStorage, gpu::MemoryUse::DeviceLocal,
                            "light-count buffer");
  VkCommandBuffer cmd = device_.beginOneShot();
  vkCmdFillBuffer(cmd, lightCount_.handle(), 0, VK_WHOLE_SIZE, 0);
  device_.submitOneShot(cmd);

  // The frame set: what every technique reads. Each technique binds its own set beside it.
  const gpu::DescriptorBinding frame[] = {
      {UL_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kAllStages},
      {UL_BINDING_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kAllStages},
      {UL_BINDING_LIGHT_PARAMS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kAllStages},
      {UL_BINDING_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kAllStages},
      {UL_BINDING_LIGHT_COUNT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kAllStages},
      // The first UL_MAX_UNROLLED_LIGHTS of LIGHTS and LIGHT_PARAMS again, as uniform buffers
      // (unified's unrolled loop on CPU devices, src/techniques/unified/first_lights.glsl: its
      // fragment shader reads them, or its vertex shader hands them on as flat varyings).
      {UL_BINDING_FIRST_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kRasterStages},
      {UL_BINDING_FIRST_LIGHT_PARAMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kRasterStages},
  };
  frameSet_ = gpu::DescriptorSet(device_, frame);
  constexpr VkDescriptorType kBuf = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  constexpr VkDescriptorType kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  frameSet_.writeBuffer(UL_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frameUniforms_.handle());
  frameSet_.writeBuffer(UL_BINDING_MATERIALS, kBuf, materials_.handle());
  frameSet_.writeBuffer(UL_BINDING_LIGHT_COUNT, kBuf, lightCount_.handle());
  const gpu::DescriptorBinding material[] = {
      {UL_MATERIAL_BINDING_BASE_COLOR, kTex, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
      {UL_MATERIAL_BINDING_NORMAL, kTex, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
      {UL_MATERIAL_BINDING_METALLIC_ROUGHNESS, kTex, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
      {UL_MATERIAL_BINDING_OCCLUSION, kTex, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
      {UL_MATERIAL_BINDING_EMISSIVE, kTex, 1, VK_SHADER_STAGE_FRAGMENT_BIT},
  };
  for (const Material& m : scene_.materials) {
    gpu::DescriptorSet& set = materialSets_.emplace_back(device_, material);
    const std::pair<uint32_t, uint32_t> textureOf[] = {
        {UL_MATERIAL_BINDING_BASE_COLOR, m.baseColorTexture}, {UL_MATERIAL_BINDING_NORMAL, m.normalTexture},
        {UL_MATERIAL_BINDING_METALLIC_ROUGHNESS, m.metallicRoughnessTexture},
        {UL_MATERIAL_BINDING_OCCLUSION, m.occlusionTexture}, {UL_MATERIAL_BINDING_EMISSIVE, m.emissiveTexture}};
    for (auto [binding, texture] : textureOf)
      set.writeImage(binding, kTex, textures_[texture].view(), materialSampler_.handle(),
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  }

  display_ = std::make_unique<DisplayPass>(device_, options_, hdr_, lightCount_, resolveToImage);
}

void TechniqueRenderer::ensureLightCapacity(size_t count) {
  if (!lights_) lights_ = std::make_unique<GpuLights::Impl>(device_, count);
  else if (!lights_->ensureCapacity(count)) return;
  if (frameSet_.set()) {
    frameSet_.writeBuffer(UL_BINDING_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lights_->positions.handle());
    frameSet_.writeBuffer(UL_BINDING_LIGHT_PARAMS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lights_->params.handle());
    frameSet_.writeBuffer(UL_BINDING_FIRST_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, lights_->positions.handle(), 0,
                          UL_MAX_UNROLLED_LIGHTS * sizeof(glm::vec4));
    frameSet_.writeBuffer(UL_BINDING_FIRST_LIGHT_PARAMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, lights_->params.handle(), 0,
                          UL_MAX_UNROLLED_LIGHTS * sizeof(gs::GpuLightParams));
  }
}

void TechniqueRenderer::packLights(const LightSet& lights, double t) {
  // The walks of the whole set (its directional lights, its kinds) only when it changed: at a
  // million lights a frame's host work was 5 ms on the H100's host and 13 ms on lavapipe's, nearly
  // all of it the directional walk (docs/benchmarks.md, 2026-12-15 21:30 UTC).
  const bool changed = lights.revision() != walkedRevision_;
  if (changed) directionalLights_ = core::packDirectionalLights(lights.lights(), ctx_.frame);  // throws before staging
  // Only what changed since the last frame's set (nothing, for the same lights moving): the
  // culling spheres at t are computed on the GPU.
  lights_->stage(lights, options_.lightThreshold);
  lights_->setTime(t);
  ctx_.lightCount = uint32_t(lights.size());
  if (changed) {
    ctx_.lightKinds = lightKindsOf(lights);
    walkedRevision_ = lights.revision();
  }
  ctx_.lightAnimation = lights_->animationConstants();
}

void TechniqueRenderer::updateFrameUniforms(const Camera& camera) {
  const float aspect = float(options_.width) / float(options_.height);
  float farPlane = camera.farPlane;
  if (farPlane == 0.0f) {
    // Fit the far plane to the scene: the farthest corner of its bounds, with a margin.
    const Aabb& b = scene_.bounds;
    for (int i = 0; i < 8; ++i) {
      glm::vec3 c((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
      farPlane = std::max(farPlane, glm::length(c - camera.position) * 1.05f);
    }
    farPlane = std::max(farPlane, camera.nearPlane * 2.0f);
  }
  const float nearPlane = camera.nearPlane;
  const float tanHalf = std::tan(glm::radians(camera.fovYDegrees) * 0.5f);
  glm::mat4 viewFromWorld = glm::lookAt(camera.position, camera.target, glm::vec3(0, 1, 0));
  if (std::fabs(glm::dot(glm::normalize(camera.target - camera.position), glm::vec3(0, 1, 0))) > 0.999f)
    viewFromWorld = glm::lookAt(camera.position, camera.target, glm::vec3(0, 0, -1));
  // Reverse-Z (near -> 1, far -> 0) for even depth precision; y flipped for Vulkan's clip space.
  glm::mat4 clipFromView = glm::perspectiveRH_ZO(glm::radians(camera.fovYDegrees), aspect, farPlane, nearPlane);
  clipFromView[1][1] *= -1.0f;
  gs::FrameUniforms& f = ctx_.frame;
  f.clipFromWorld = clipFromView * viewFromWorld;
  f.viewFromWorld = viewFromWorld;
  f.viewFromClip = glm::inverse(clipFromView);
  f.worldFromView = glm::inverse(viewFromWorld);
  f.cameraPosition = glm::vec4(camera.position, 1.0f);
  f.viewport = glm::vec4(float(options_.width), float(options_.height), 1.0f / float(options_.width),
                         1.0f / float(options_.height));
  f.projection = glm::vec4(nearPlane, farPlane, tanHalf * aspect, tanHalf);
  f.shading = glm::vec4(options_.ambient, 0.0f, 0.0f, 0.0f);
  ctx_.clipFromView = clipFromView;
  const float logDepth = std::log(farPlane / nearPlane);
  f.clusterDepth = glm::vec4(logDepth / float(UL_CLUSTER_SLICES), nearPlane,
                             float(UL_CLUSTER_SLICES) / logDepth, 0.0f);
  f.counts = glm::uvec4(ctx_.lightCount, directionalLights_, 0u, 0u);  // the list grid is the culler's (cullGrid)
  f.flags = glm::uvec4(options_.shading == Shading::BlinnPhong ? UL_FLAG_SPECULAR : 0u, shadingModelOf(options_.shading), 0u, 0u);
}

void TechniqueRenderer::recordUpload(VkCommandBuffer cmd) {
  lights_->recordCopies(cmd);  // the upload pass's own barriers order it
  // A culled technique's culler animates the lights in its sphere pass; the others read the
  // positions GpuLights' animation pass writes here (the next pass's barrier orders the reads).
  if (!technique_->culler()) {
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    lights_->recordAnimate(cmd);
  }
  if (ctx_.countLights()) vkCmdFillBuffer(cmd, lightCount_.handle(), 0, VK_WHOLE_SIZE, 0);
}

FrameStats TechniqueRenderer::renderFrame(const Camera& camera, const LightSet& lights, double t) {
  validateCamera(camera);
  if (!std::isfinite(t)) throw Error(ErrorKind::InvalidArgument, "frame time must be finite");
  if (technique_->evaluatesAllLights()) {
    double points = options_.technique == unilight::Technique::Vertex ? double(scene_.vertices.size())
                                                   : double(options_.width) * options_.height;
    double work = points * double(lights.size());
    double limit = device_.isLavapipe() ? kMaxBruteForceEvaluationsCpu : kMaxBruteForceEvaluationsGpu;
    if (work > limit)
      throw Error(ErrorKind::InvalidArgument,
                  fmt::format("'{}' with {} lights at {}x{} is {:.3g} light evaluations a frame, over "
                              "the {:.0e} this device runs safely in one frame; use a culled "
                              "technique (tiled, clustered, deferred) or fewer lights",
                              techniqueName(options_.technique), lights.size(), options_.width, options_.height,
                              work, limit));
  }
  if (technique_->evaluatesAllLights() && device_.isCpu() && lights.size() > kMaxLoopLightsCpu)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("'{}' loops over every light, and this frame has {}",
                            techniqueName(options_.technique), cpuLoopLimit(lights.size())));
  FrameStats stats;
  auto cpu0 = std::chrono::steady_clock::now();
  ensureLightCapacity(lights.size());
  packLights(lights, t);
  updateFrameUniforms(camera);
  technique_->prepare(ctx_);
  std::memcpy(frameUniforms_.mapped(), &ctx_.frame, sizeof(ctx_.frame));
  stats.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cpu0).count();

  // A culled technique whose light lists overflowed grows them and runs the frame again.
  for (int attempt = 0;; ++attempt) {
    recorder_->beginFrame();
    recordUpload(recorder_->beginPass("upload"));
    technique_->record(ctx_, *recorder_);
    if (display_->autoExposure()) display_->recordExposure(recorder_->beginPass("exposure"));
    display_->recordResolve(recorder_->beginPass("resolve"), heatmapFullScale(ctx_.lightCount));
    stats.passes = recorder_->submitAndWait();
    stats.details = recorder_->details();
    if (!technique_->finishFrame(ctx_, stats) || attempt >= 8) break;
    std::memcpy(frameUniforms_.mapped(), &ctx_.frame, sizeof(ctx_.frame));
  }
  lights_->uploadCompleted();
  if (device_.isCpu() && stats.longestList > kMaxLoopLightsCpu) {
    haveFrame_ = false;  // the frame's image is cut short: no readback shows it
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("'{}': the longest light list holds {}", techniqueName(options_.technique),
                            cpuLoopLimit(stats.longestList)));
  }
  stats.lightUploadBytes = lights_->uploadBytes;
  stats.clock = recorder_->clock();
  stats.frameMs = 0.0;
  for (const PassTiming& p : stats.passes) stats.frameMs += p.ms;
  haveFrame_ = true;
  return stats;
}

Image TechniqueRenderer::readback() {
  if (!haveFrame_) throw Error(ErrorKind::InvalidArgument, "readback before any frame was rendered");
  std::vector<uint8_t> pixels =
      gpu::readImage(device_, display_->image().handle(), VK_IMAGE_ASPECT_COLOR_BIT, options_.width, options_.height, 4);
  Image image;
  image.width = options_.width;
  image.height = options_.height;
  image.rgba = std::move(pixels);
  if (options_.view == ViewMode::LightCount) drawHeatmapLegend(image, heatmapFullScale(ctx_.lightCount));
  return image;
}

RenderTarget TechniqueRenderer::displayImage() const {
  // Written by the resolve pass each frame; lives in GENERAL from creation (DisplayPass).
  const gpu::Image& display = display_->image();
  return {display.handle(), display.view(), display.desc().format, VK_IMAGE_LAYOUT_GENERAL,
          options_.width, options_.height};
}

TechniqueRenderer::CullingCapture TechniqueRenderer::captureCulling() {
  const TechniqueCuller* culler = technique_->culler();
  if (!culler) throw Error(ErrorKind::InvalidArgument, "'" + std::string(techniqueName(options_.technique)) + "' does not cull on the GPU");
  if (!haveFrame_) throw Error(ErrorKind::InvalidArgument, "no frame rendered yet");
  CullingCapture out;
  out.culling = culler->snapshot(device_);
  out.frame = ctx_.frame;
  // The positions the GPU computed and culled with, read back.
  const std::vector<glm::vec4> positions = readLightPositions();
  out.lights.resize(ctx_.lightCount);
  for (uint32_t i = 0; i < ctx_.lightCount; ++i)
    out.lights[i] = core::gpuLight(positions[i], lights_->stagedParams(i));
  size_t pixels = size_t(options_.width) * options_.height;
  const gpu::Buffer* visibility = technique_->visibilityBuffer();
  std::vector<uint8_t> bytes =
      visibility ? gpu::readBuffer(device_, *visibility, pixels * 8)
                 : gpu::readImage(device_, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, options_.width, options_.height, 4);
  const auto* words = reinterpret_cast<const uint32_t*>(bytes.data());
  out.depth.resize(pixels);
  for (size_t i = 0; i < pixels; ++i)  // the visibility buffer's depth bits are the high word
    std::memcpy(&out.depth[i], visibility ? &words[i * 2 + 1] : &words[i], 4);
  return out;
}

LightCountStats TechniqueRenderer::countLightsInRange() {
  if (!haveFrame_) throw Error(ErrorKind::InvalidArgument, "no frame rendered yet");
  if (technique_->visibilityBuffer())
    throw Error(ErrorKind::Unsupported,
                fmt::format("'{}' keeps its depth in its visibility buffer, not a depth image: count the lights "
                            "in range with another technique (the surfaces are the same)",
                            techniqueName(options_.technique)));
  return unilight::countLightsInRange(device_, {&frameUniforms_, &lights_->positions, &lights_->params,
                                                ctx_.lightCount, &depth_, pointSampler_.handle(), options_.width,
                                                options_.height});
}

std::vector<glm::vec4> TechniqueRenderer::readLightPositions() {
  std::vector<glm::vec4> out(ctx_.lightCount);
  if (out.empty()) return out;
  std::vector<uint8_t> bytes = gpu::readBuffer(device_, lights_->positions, out.size() * sizeof(glm::vec4));
  std::memcpy(out.data(), bytes.data(), bytes.size());
  return out;
}

TechniqueRenderer::ExposureCapture TechniqueRenderer::captureExposure() {
  if (!haveFrame_) throw Error(ErrorKind::InvalidArgument, "no frame rendered yet");
  ExposureCapture out;
  const size_t pixels = size_t(options_.width) * options_.height;
  std::vector<uint8_t> bytes =
      gpu::readImage(device_, hdr_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, options_.width, options_.height, 8);
  std::vector<uint16_t> halves(pixels * 4);
  std::memcpy(halves.data(), bytes.data(), halves.size() * 2);
  out.hdr.resize(pixels);
  for (size_t i = 0; i < pixels; ++i)
    for (int c = 0; c < 4; ++c) out.hdr[i][c] = glm::unpackHalf1x16(halves[i * 4 + c]);
  if (options_.autoExposure) out.gpu = display_->readExposure();
  return out;
}

LightCountStats TechniqueRenderer::lightCountStats() {
  if (options_.view != ViewMode::LightCount)
    throw Error(ErrorKind::InvalidArgument, "light-count statistics need the light-count view");
  if (!haveFrame_) throw Error(ErrorKind::InvalidArgument, "no frame rendered yet");
  size_t pixels = size_t(options_.width) * options_.height;
  std::vector<uint8_t> bytes = gpu::readBuffer(device_, lightCount_, pixels * 4);
  const auto* counts = reinterpret_cast<const uint32_t*>(bytes.data());
  LightCountStats s;
  for (size_t i = 0; i < pixels; ++i) {
    s.total += counts[i];
    s.max = std::max(s.max, counts[i]);
  }
  s.mean = double(s.total) / double(pixels);
  return s;
}

std::vector<std::pair<std::string, uint64_t>> TechniqueRenderer::memoryUsage() const {
  uint64_t textureBytes = 0;
  for (const gpu::Image& t : textures_) textureBytes += t.bytes();
  std::vector<std::pair<std::string, uint64_t>> out = {
      {"scene geometry", vertices_.size() + indices_.size()},
      {"textures", textureBytes},
      {"lights (positions, motion and params on the device, motion and params staging)",
       lights_->positions.size() + lights_->motion.size() + lights_->motionStaging.size() + lights_->params.size() +
           lights_->paramsStaging.size()},
      {"targets (HDR, depth, light counts)", hdr_.bytes() + depth_.bytes() + lightCount_.size()},
      {"display (image, resolve words, auto exposure)", display_->bytes()},
  };
  for (auto& e : technique_->memoryUsage()) out.push_back(e);
  return out;
}

}  // namespace unilight::techniques

namespace unilight {

std::string_view shadingName(Shading shading) {
  switch (shading) {
    case Shading::Auto: return "auto";
    case Shading::Lambert: return "lambert";
    case Shading::BlinnPhong: return "blinn-phong";
    case Shading::Pbr: return "pbr";
  }
  return "?";
}

std::optional<Shading> shadingFromName(std::string_view name) {
  for (Shading s : {Shading::Auto, Shading::Lambert, Shading::BlinnPhong, Shading::Pbr})
    if (shadingName(s) == name) return s;
  return std::nullopt;
}

Shading resolveShading(Shading shading, const Scene& scene, bool specular) {
  if (shading != Shading::Auto) return shading;
  if (specular) return Shading::BlinnPhong;
  return scene.physicalMaterials ? Shading::Pbr : Shading::Lambert;
}

}  // namespace unilight
