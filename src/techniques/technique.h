// The one interface every lighting technique implements, and the registry of techniques.
// A technique reads top to bottom as the story of one frame: what it uploads, what it culls,
// what it draws. It records into the render context (render_context.h), which the renderer
// fills with what all techniques share: the scene on the GPU, the frame set (frame uniforms,
// lights, materials), the HDR target, the depth buffer; the renderer then resolves and times the
// frame. The raster techniques' shared passes are in scene_pass.h.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "techniques/render_context.h"

namespace unilight::techniques {

// What the renderer asks of a technique.
class LightingTechnique {
 public:
  virtual ~LightingTechnique() = default;

  // Creates pipelines and per-resolution resources; called once.
  virtual void create(RenderContext& ctx) = 0;
  // Host work before the GPU frame (per-object culling on the CPU, list uploads). Timed as CPU.
  virtual void prepare(RenderContext&) {}
  // Records the technique's passes (after the renderer's upload pass).
  virtual void record(RenderContext& ctx, gpu::FrameRecorder& recorder) = 0;
  // After the frame completed: returns true if the frame must run again (light lists grew).
  virtual bool finishFrame(RenderContext&, FrameStats&) { return false; }
  // Device memory this technique holds, by use.
  virtual std::vector<std::pair<std::string, uint64_t>> memoryUsage() const { return {}; }
  // Brute-force techniques evaluate every light at every pixel (or vertex): the renderer refuses
  // frames whose work would run for tens of seconds and risk a device loss.
  virtual bool evaluatesAllLights() const { return false; }
  // Techniques that cull on the GPU: their culler (tests read its lists back).
  virtual const class TechniqueCuller* culler() const { return nullptr; }
  // Techniques that rasterize in compute: their 64-bit visibility buffer (y: depth bits), which
  // holds the frame's depth instead of the depth image.
  virtual const gpu::Buffer* visibilityBuffer() const { return nullptr; }
};

struct TechniqueInfo {
  unilight::Technique id;   // set by the registry, from the technique's line in techniques.inc
  std::string name;         // the CLI's name
  std::string description;  // one line
  bool culled = false;      // culls lights (supports the light-count view)
  std::unique_ptr<LightingTechnique> (*create)() = nullptr;
};

// Each technique's folder defines its entry: describeVertex(), ..., describeVisibilityCompute().
#define UNILIGHT_TECHNIQUE(id) TechniqueInfo describe##id();
#include "unilight/techniques.inc"
#undef UNILIGHT_TECHNIQUE

// name -> factory, shared by the CLI, the bench and the tests.
const std::vector<TechniqueInfo>& registry();
const TechniqueInfo* findTechnique(unilight::Technique id);

}  // namespace unilight::techniques
