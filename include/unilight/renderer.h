// A renderer: one scene lit by one technique into images it owns. Made by Engine::createRenderer.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "unilight/image.h"
#include "unilight/lights.h"
#include "unilight/scene.h"
#include "unilight/technique.h"

namespace unilight {

// Which clock a figure came from.
enum class TimingClock { GpuTimestamps, WallClock };

struct PassTiming {
  std::string name;  // "upload", "cull", "raster", "lighting", "exposure" (auto exposure), "resolve"
  double ms = 0.0;
};

struct FrameStats {
  TimingClock clock = TimingClock::WallClock;
  double frameMs = 0.0;          // GPU work of the frame: the sum of its passes
  std::vector<PassTiming> passes;
  std::vector<PassTiming> details;  // GPU timestamps only: steps inside passes ("cull.coarse"), not summed again
  double cpuMs = 0.0;            // host work before submit: animation, packing, CPU culling
  uint32_t listGrowths = 0;      // times the light-list pool grew (and the frame re-ran)
  uint64_t listEntries = 0;      // light-list entries written by culling this frame
  uint32_t longestList = 0;      // GPU culling: the longest tile/cluster list this frame
  uint32_t listsCulledTwice = 0; // GPU culling: lists longer than the scratch (listScratch a list)
  uint32_t listScratch = 0;
  // Light data sent host-to-device this frame: the changed lights' motion and colours (80 bytes a
  // light) and the animation's 16 bytes of push constants (the time); 16 for lights only moving.
  uint64_t lightUploadBytes = 0;
};

enum class ViewMode {
  Lit,         // the lit image
  LightCount,  // a heat map of lights evaluated per pixel, with a legend
};

// The tone curve of the display transform (shaders/common/tonemap.h cites each one's source).
enum class ToneMap {
  None,        // clamp to [0, 1]: the seed's display transform (the built-in courtyard's default)
  Aces,        // ACES filmic, Narkowicz's 2015 fit
  PbrNeutral,  // Khronos PBR Neutral (2024)
  AgX,         // AgX (Sobotka), as Blender 4 and three.js apply it
};
// "none", "aces", "pbr-neutral", "agx"; parseToneMap returns nullopt for any other name.
const char* toneMapName(ToneMap toneMap);
std::optional<ToneMap> parseToneMap(std::string_view name);
// Auto exposure's default key: the log-average luminance maps to this (Reinhard et al. 2002's 0.18).
inline constexpr float kDefaultExposureKey = 0.18f;
// The surface response every technique shades with (shaders/common/brdf.h).
enum class Shading {
  Auto,        // Pbr for glTF materials (Scene::physicalMaterials), else Lambert; BlinnPhong with `specular`
  Lambert,     // the seed's model: albedo x (ambient + sum of E N.L)
  BlinnPhong,  // the seed's model with its Blinn-Phong specular term
  Pbr,         // glTF 2.0 metallic-roughness: Lambert diffuse + GGX / Smith / Schlick specular
};
// "lambert", "blinn-phong", "pbr" (and "auto").
std::string_view shadingName(Shading shading);
std::optional<Shading> shadingFromName(std::string_view name);
// What Auto means for this scene: BlinnPhong if `specular`, else Pbr for physical materials, else
// Lambert. Any other value is returned as is.
Shading resolveShading(Shading shading, const Scene& scene, bool specular);

struct RendererOptions {
  Technique technique = Technique::Auto;  // Auto: Engine::resolveAuto, at createRenderer
  uint32_t width = 1280;
  uint32_t height = 720;
  bool specular = false;         // with Shading::Auto: BlinnPhong (the seed's --specular)
  Shading shading = Shading::Auto;
  float ambient = 0.0f;
  float exposure = 1.0f;         // multiplier before the tone curve; with autoExposure, on top of it
  ToneMap toneMap = ToneMap::None;
  // Each frame, on the GPU: exposure x= exposureKey / log-average luminance of the lit pixels.
  bool autoExposure = false;
  float exposureKey = kDefaultExposureKey;
  float lightThreshold = kDefaultLightThreshold;  // cut-off used to derive light ranges
  uint32_t lightsPerPass = 4;    // normalmap: K, lights carried by one pass's interpolators
  ViewMode view = ViewMode::Lit;
  uint64_t maxLights = 0;        // light capacity to allocate up front; 0 = grow on demand
};

// Per-pixel statistics of the light-count view.
struct LightCountStats {
  double mean = 0.0;
  uint32_t max = 0;
  uint64_t total = 0;
};

// A Vulkan image the renderer owns (the caller may read it, never destroy it).
struct RenderTarget {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  uint32_t width = 0, height = 0;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Animates the lights to timeSeconds, uploads them, culls, draws and shades one frame, and
  // waits for it. Throws Error for bad lights or camera.
  virtual FrameStats renderFrame(const Camera& camera, const LightSet& lights,
                                 double timeSeconds) = 0;
  // The last frame's pixels (lit image, or heat map with legend in LightCount view).
  virtual Image readback() = 0;
  // Light-count view only: statistics over the last frame's pixels (each pixel's count holds the
  // lights of its list and the directional lights, which every pixel evaluates).
  virtual LightCountStats lightCountStats() = 0;
  // The exact count of the last frame: per pixel, the lights that reach its surface point (rebuilt
  // from depth): point lights within range, spots within range and their outer cone, directional
  // lights everywhere; by brute force over every light on the GPU: pixels x lights tests,
  // untimed, slow at large counts (bench's exact ideal). Throws Error (Unsupported) for
  // visibility-compute, whose frame has no depth image.
  virtual LightCountStats countLightsInRange() = 0;
  // Bytes of device memory this renderer holds, by use ("lights", "light lists", ...).
  virtual std::vector<std::pair<std::string, uint64_t>> memoryUsage() const = 0;
  // The technique this renderer runs: the resolved one, never Auto.
  virtual Technique technique() const = 0;
  // The surface response it shades with: the resolved one, never Auto.
  virtual Shading shading() const = 0;
  // The last frame's display image: RGBA8 UNORM holding sRGB-encoded values (the same pixels as
  // readback(), less the light-count legend, which readback() draws on the host), in `layout`
  // (VK_IMAGE_LAYOUT_GENERAL), with VK_IMAGE_USAGE_TRANSFER_SRC_BIT. renderFrame() waits for its
  // GPU work, so after it returns the image is idle: the caller may copy or blit from it on the
  // same queue, after a barrier from VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT /
  // VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT (the resolve pass's last write is a copy into it, which
  // that pass's own closing barrier orders before any later compute work, so the barrier chains), and
  // must leave it in `layout` before the next renderFrame(), whose first barrier orders every
  // earlier command on that queue before its writes (docs/library.md).
  virtual RenderTarget displayImage() const = 0;
};

}  // namespace unilight
