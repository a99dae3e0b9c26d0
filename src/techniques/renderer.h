// The Renderer implementation shared by every technique: scene upload (scene_upload.cpp), the
// per-frame light upload (GpuLights), frame uniforms, targets, the resolve pass, timing and
// readback (renderer.cpp, the frame loop).
#pragma once

#include <memory>

#include "gpu/frame_timer.h"
#include "lights/gpu_lights_internal.h"
#include "techniques/display_pass.h"
#include "techniques/technique_culler.h"
#include "techniques/technique.h"
#include "techniques/testing.h"

namespace unilight::techniques {

class TechniqueRenderer : public Renderer {
 public:
  // options.technique is resolved (not Auto) and supported on this device (Engine checks both).
  TechniqueRenderer(gpu::Device& device, const Scene& scene, const RendererOptions& options,
                    const RendererTestingOptions& testing = {});
  ~TechniqueRenderer() override;

  FrameStats renderFrame(const Camera& camera, const LightSet& lights, double timeSeconds) override;
  Image readback() override;
  LightCountStats lightCountStats() override;
  LightCountStats countLightsInRange() override;
  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const override;
  unilight::Technique technique() const override { return options_.technique; }
  Shading shading() const override { return options_.shading; }
  RenderTarget displayImage() const override;

  // Tests and debugging: the last frame's inputs and GPU culling output, read back (waits for
  // the GPU). Throws InvalidArgument for techniques that do not cull on the GPU.
  struct CullingCapture {
    CullingSnapshot culling;
    gs::FrameUniforms frame{};
    std::vector<gs::GpuPointLight> lights;  // as the GPU animated them (ranges resolved)
    std::vector<float> depth;               // reverse-Z depth per pixel, rows top to bottom
  };
  CullingCapture captureCulling();
  // Tests: the last frame's culling spheres as the GPU computed them (slow: waits).
  std::vector<glm::vec4> readLightPositions();
  // Tests: the last frame's HDR image (linear rgba, rows top to bottom) and the auto-exposure
  // result the GPU computed from it (zeros unless autoExposure is on). Waits for the GPU.
  struct ExposureCapture {
    std::vector<glm::vec4> hdr;
    gs::ExposureState gpu{};
  };
  ExposureCapture captureExposure();

 private:
  void uploadScene();
  void createTargets(int32_t resolveToImage);  // resolveToImage: testing.h's knob
  void ensureLightCapacity(size_t count);
  void updateFrameUniforms(const Camera& camera);
  void packLights(const LightSet& lights, double timeSeconds);
  void recordUpload(VkCommandBuffer cmd);

  gpu::Device& device_;
  const Scene scene_;
  RendererOptions options_;
  std::unique_ptr<LightingTechnique> technique_;
  RenderContext ctx_;

  gpu::Buffer vertices_, indices_, materials_, frameUniforms_;
  std::vector<gpu::Image> textures_;
  gpu::Sampler materialSampler_, pointSampler_;
  // Lights (the public GpuLights): motion (48 bytes) and colour, attenuation, type and cone (80 bytes)
  // copied only for the lights the set changed; culling spheres computed on the GPU every frame.
  std::unique_ptr<GpuLights::Impl> lights_;
  gpu::Image hdr_, depth_;
  gpu::Buffer lightCount_;
  uint32_t directionalLights_ = 0;  // frame.counts.y: how many of ctx_.frame.directionalLights are set
  uint64_t walkedRevision_ = 0;  // the LightSet revision directionalLights_ and ctx_.lightKinds were computed from
  gpu::DescriptorSet frameSet_;
  std::vector<gpu::DescriptorSet> materialSets_;
  std::vector<gs::GpuMaterial> gpuMaterials_;  // the materials buffer's contents, pushed per draw
  std::unique_ptr<DisplayPass> display_;  // auto exposure and the resolve; owns the display image
  std::unique_ptr<gpu::FrameRecorder> recorder_;
  bool haveFrame_ = false;
};

}  // namespace unilight::techniques
