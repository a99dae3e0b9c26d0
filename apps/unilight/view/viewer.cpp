#include "viewer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <malloc.h>
#include <map>

#include <fmt/format.h>
#include <imgui.h>

#include "camera_controller.h"
#include "imgui_layer.h"
#include "swapchain.h"
#include "vk_util.h"
#include "vulkan_context.h"
#include "window.h"

namespace unilight::view {
namespace {

using Clock = std::chrono::steady_clock;

// Scripted runs and --frames advance time by a fixed step, so that frame F shows time F/60 as
// `unilight render` does; interactive runs follow the wall clock.
constexpr double kFixedStepSeconds = 1.0 / 60.0;
constexpr size_t kHistory = 240;  // frames of the timing graphs

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  uint64_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1 << 20);
}

// Bytes the process's heap holds in use (glibc), unlike the resident size blind to how the
// allocator's arenas happen to be laid out: a leak grows it, arena growth under load does not.
double heapInUseMiB() {
  const struct mallinfo2 m = ::mallinfo2();
  return double(m.uordblks + m.hblkhd) / (1 << 20);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The settings the UI changes while the viewer runs. Grouped by what a change rebuilds.
struct RendererSettings {
  Technique technique = Technique::Auto;
  ViewMode view = ViewMode::Lit;
  bool specular = false;
  float exposure = 1.0f;
  uint32_t lightsPerPass = 4;
  bool autoExposure = false;
  ToneMap toneMap = ToneMap::None;
  Shading shading = Shading::Auto;  // --shading; Auto: pbr for glTF materials, lambert for the courtyard
  bool operator==(const RendererSettings&) const = default;
};

struct LightSettings {
  uint64_t count = 64;
  uint32_t seed = 1;
  float radius = 0.0f;
  float intensity = 0.0f;
  glm::vec3 attenuation{0.0f, 1.0f, 0.0f};
  bool operator==(const LightSettings&) const = default;
};

// A scrolling series for the timing graphs.
struct History {
  std::array<float, kHistory> values{};
  size_t next = 0, count = 0;
  void push(float v) {
    values[next] = v;
    next = (next + 1) % kHistory;
    count = std::min(count + 1, kHistory);
  }
  float latest() const { return count ? values[(next + kHistory - 1) % kHistory] : 0.0f; }
  float max() const { return count ? *std::max_element(values.begin(), values.end()) : 0.0f; }
};

// Builds light sets off the UI thread: a slider drag asks for a new set every frame, the viewer
// keeps drawing the last finished one, and only the newest request is built next.
class LightBuilder {
 public:
  void request(cli::SceneOptions options, LightSettings settings) { pending_ = {std::move(options), settings}; }
  bool busy() const { return running_.valid() || pending_.has_value(); }
  // Drops every request and waits for the one running: it reads the scene, which is about to change.
  void cancel() {
    pending_.reset();
    if (running_.valid()) running_.wait();
    running_ = {};
  }

  // A finished set, if any; wait: block until every request is built (scripted runs).
  std::optional<LightSet> poll(const Scene& scene, bool wait, std::string* error) {
    std::optional<LightSet> done;
    for (;;) {
      if (running_.valid()) {
        if (!wait && running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return done;
        try {
          done = running_.get();
          error->clear();
        } catch (const Error& e) {
          *error = e.what();
          if (wait) throw;
        }
      }
      if (!pending_) return done;
      auto [options, settings] = std::move(*pending_);
      pending_.reset();
      running_ = std::async(std::launch::async, [options, settings, &scene] {
        return cli::makeLights(options, scene, settings.count, settings.radius);
      });
    }
  }

 private:
  std::optional<std::pair<cli::SceneOptions, LightSettings>> pending_;
  std::future<LightSet> running_;
};

// The CLI's options with the viewer's light settings, so that the viewer's lights are the very
// ones that `unilight render` builds from the same options.
cli::SceneOptions lightOptions(cli::SceneOptions o, const LightSettings& s) {
  o.procedural.count = s.count;
  o.procedural.seed = s.seed;
  o.procedural.radius = s.radius;
  o.procedural.intensity = s.intensity;
  o.procedural.attenuation = s.attenuation;
  return o;
}

std::string lightArguments(const LightSettings& s, bool staticLights) {
  return fmt::format("--lights {} --seed {} --radius {} --intensity {} --attenuation {},{},{}{}", s.count, s.seed,
                     s.radius, s.intensity, s.attenuation.x, s.attenuation.y, s.attenuation.z,
                     staticLights ? " --static-lights" : "");
}

// The viewer's own per-frame objects: one command buffer, the acquire semaphore and the fence of
// the one frame in flight.
struct FrameObjects {
  explicit FrameObjects(const VulkanContext& context) : device(context.device()) {
    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pci.queueFamilyIndex = context.queueFamily();
    try {
      vkCheck(vkCreateCommandPool(device, &pci, nullptr, &pool), "vkCreateCommandPool (viewer)");
      VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      ai.commandPool = pool;
      ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      ai.commandBufferCount = 1;
      vkCheck(vkAllocateCommandBuffers(device, &ai, &cmd), "vkAllocateCommandBuffers (viewer)");
      VkSemaphoreCreateInfo sci{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
      vkCheck(vkCreateSemaphore(device, &sci, nullptr, &acquired), "vkCreateSemaphore (viewer)");
      VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      fci.flags = VK_FENCE_CREATE_SIGNALED_BIT;  // the first frame waits on no earlier one
      vkCheck(vkCreateFence(device, &fci, nullptr, &frameDone), "vkCreateFence (viewer)");
    } catch (...) {
      release();
      throw;
    }
  }
  ~FrameObjects() { release(); }
  FrameObjects(const FrameObjects&) = delete;
  FrameObjects& operator=(const FrameObjects&) = delete;
  void release() {
    vkDeviceWaitIdle(device);
    if (frameDone) vkDestroyFence(device, frameDone, nullptr);
    if (acquired) vkDestroySemaphore(device, acquired, nullptr);
    if (pool) vkDestroyCommandPool(device, pool, nullptr);
    frameDone = VK_NULL_HANDLE;
    acquired = VK_NULL_HANDLE;
    pool = VK_NULL_HANDLE;
  }
  // The last submitted frame is done (or none was submitted).
  void waitForFrame() const { vkCheck(vkWaitForFences(device, 1, &frameDone, VK_TRUE, UINT64_MAX), "vkWaitForFences"); }

  VkDevice device;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkSemaphore acquired = VK_NULL_HANDLE;
  VkFence frameDone = VK_NULL_HANDLE;
};

class Viewer {
 public:
  explicit Viewer(const ViewerConfig& config);
  int run();

 private:
  struct Capture {
    std::string path;
    bool withUi = false;
  };

  void runScript(uint64_t frame);
  void applySetting(const std::string& name, const nlohmann::json& value);
  void handleInput(const InputEvent& e);
  void applyChanges();
  Technique resolvedTechnique() const;
  void drawLegend();
  void recreateRenderer();
  void openScene(const std::string& path);
  bool drawFrame();
  bool renderScene();
  void recordFrame(VkCommandBuffer cmd, uint32_t imageIndex, bool rendered, bool captureScene, bool captureUi);
  void writeCapture(const HostBuffer& buffer, VkExtent2D extent, const std::string& path);
  void buildUi();
  void uiTechnique();
  void uiLights();
  void uiView();
  void uiScene();
  void uiReadouts();
  void fail(const std::string& message);
  std::string nextScreenshotPath() const;
  std::string renderArguments() const;

  const ViewerConfig& config_;
  const bool scripted_;
  cli::SceneOptions sceneOptions_;
  Scene scene_;
  LightSet lights_;
  bool lightsFromFile_ = false;

  // Destroyed in reverse: frame_ first (it waits for the device to be idle, so that nothing below
  // goes while a frame still reads it), the engine before the device it borrows, the window last.
  Window window_;
  VulkanContext context_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<Swapchain> swapchain_;
  std::unique_ptr<ImGuiLayer> imgui_;
  std::unique_ptr<Renderer> renderer_;
  HostBuffer sceneCapture_, uiCapture_;
  std::unique_ptr<FrameObjects> frame_;
  VkExtent2D captureExtent_{};
  bool haveFinalCapture_ = false;

  CameraController camera_;
  RendererSettings rendererSettings_, appliedRenderer_;
  LightSettings lightSettings_, appliedLights_;
  LightBuilder lightBuilder_;
  uint32_t rendererWidth_ = 0, rendererHeight_ = 0;
  bool vsync_ = true, appliedVsync_ = true;
  bool showUi_ = true;
  bool paused_ = false;
  float speed_ = 1.0f;
  double animationSeconds_ = 0.0;
  bool swapchainDirty_ = false;
  std::vector<Capture> captures_;
  std::string status_;  // the last error or notice, shown in the UI
  std::string firstRefusal_;  // the first frame the renderer refused: a scripted run ends with exit 2
  std::string lastRefusal_;   // the refusal last printed (printed again only when it changes)
  std::string lightError_;
  char openPath_[1024] = {};
  ImVec2 panelPlacedFor_{0, 0};  // the window size the panel was last placed for
  float exposureEdit_ = 1.0f;  // slider values while dragged; applied on release
  int lightsPerPassEdit_ = 4;

  // Readouts.
  FrameStats stats_;
  std::map<std::string, History> passHistory_;
  History frameHistory_, loopHistory_;
  uint64_t listGrowths_ = 0;
  LightCountStats lightCount_;
  std::vector<double> loopMs_, renderCallMs_, rendererFrameMs_;
  double lastLoopMs_ = 0.0, lastRenderCallMs_ = 0.0;
  uint64_t framesPresented_ = 0, swapchainRecreations_ = 0;
};

Viewer::Viewer(const ViewerConfig& config)
    : config_(config),
      scripted_(config.frames.has_value() || !config.script.empty()),
      sceneOptions_(config.scene),
      scene_(config.loaded.scene),
      lights_(config.loaded.lights),
      lightsFromFile_(!config.scene.lightsFile.empty()),
      window_(config.width, config.height, "unilight view"),
      context_(window_.handle(), config.scene.device, config.scene.validation) {
  DeviceRequirements requirements(context_.physicalDevice());
  context_.createDevice(requirements.chain(), requirements.extensions);
  DeviceContext external;
  external.instance = context_.instance();
  external.physicalDevice = context_.physicalDevice();
  external.device = context_.device();
  external.queue = context_.queue();
  external.queueFamily = context_.queueFamily();
  external.getInstanceProcAddr = vkGetInstanceProcAddr;
  engine_ = std::make_unique<Engine>(external);

  uint32_t w = 0, h = 0;
  window_.framebufferSize(&w, &h);
  swapchain_ = std::make_unique<Swapchain>(context_, std::max(w, 1u), std::max(h, 1u), config.vsync);
  frame_ = std::make_unique<FrameObjects>(context_);
  imgui_ = std::make_unique<ImGuiLayer>(context_, window_.handle(), *swapchain_, frame_->cmd);

  camera_.reset(config.loaded.camera, scene_.bounds);
  rendererSettings_ = {config.technique, config.view,         config.specular, config.exposure,
                       config.lightsPerPass, config.autoExposure, config.toneMap, config.scene.shading};
  lightSettings_.count = config.scene.procedural.count;
  lightSettings_.seed = config.scene.procedural.seed;
  lightSettings_.radius = config.scene.procedural.radius;
  lightSettings_.intensity = config.scene.procedural.intensity;
  lightSettings_.attenuation = config.scene.procedural.attenuation;
  appliedLights_ = lightSettings_;
  vsync_ = appliedVsync_ = config.vsync;
  showUi_ = config.showUi;
  std::snprintf(openPath_, sizeof openPath_, "%s", config.scene.scenePath.c_str());
  rendererWidth_ = swapchain_->extent().width;
  rendererHeight_ = swapchain_->extent().height;
  recreateRenderer();
  if (!renderer_) throw Error(ErrorKind::Unsupported, status_);
}

// A problem a user can fix in the UI is shown there; in a scripted run it ends the run.
void Viewer::fail(const std::string& message) {
  if (scripted_) throw Error(ErrorKind::InvalidArgument, message);
  status_ = message;
  std::cerr << "unilight view: " << message << "\n";
}

void Viewer::recreateRenderer() {
  RendererOptions ro;
  ro.technique = resolvedTechnique();
  ro.width = rendererWidth_;
  ro.height = rendererHeight_;
  ro.specular = rendererSettings_.specular;
  ro.shading = rendererSettings_.shading;
  ro.ambient = config_.ambient;
  ro.exposure = rendererSettings_.exposure;
  ro.autoExposure = rendererSettings_.autoExposure;
  ro.toneMap = rendererSettings_.toneMap;
  ro.lightsPerPass = rendererSettings_.lightsPerPass;
  ro.view = rendererSettings_.view;
  frame_->waitForFrame();
  try {
    // Made before the old one goes, so that a failure leaves the old one running.
    renderer_ = engine_->createRenderer(scene_, ro);
    appliedRenderer_ = rendererSettings_;
    passHistory_.clear();
    listGrowths_ = 0;
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Vulkan) throw;
    std::string what = fmt::format("{}: {}", techniqueName(rendererSettings_.technique), e.what());
    rendererSettings_ = appliedRenderer_;  // back to what runs
    fail(what);
  }
}

void Viewer::openScene(const std::string& path) {
  cli::SceneOptions options = sceneOptions_;
  options.scenePath = path;
  options.camera.reset();
  try {
    cli::LoadedScene loaded = cli::loadScene(lightOptions(options, lightSettings_));
    frame_->waitForFrame();
    renderer_.reset();
    lightBuilder_.cancel();
    scene_ = std::move(loaded.scene);
    lights_ = std::move(loaded.lights);
    sceneOptions_ = options;
    appliedLights_ = lightSettings_;
    camera_.reset(loaded.camera, scene_.bounds);
    status_ = fmt::format("opened {}", path.empty() ? "the built-in courtyard" : path);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Vulkan) throw;
    fail(fmt::format("open {}: {}", path, e.what()));
    if (renderer_) return;
  }
  recreateRenderer();
  if (!renderer_) throw Error(ErrorKind::Unsupported, status_);
}

void Viewer::applySetting(const std::string& name, const nlohmann::json& v) {
  checkSetting(name, v, "set");
  if (name == "technique") {
    Technique t = *parseTechnique(v.get<std::string>());
    if (t != Technique::Auto)
      if (auto reason = engine_->unsupportedReason(t, &scene_)) return fail(fmt::format("{}: {}", techniqueName(t), *reason));
    rendererSettings_.technique = t;
  } else if (name == "lights") {
    lightSettings_.count = v.get<uint64_t>();
  } else if (name == "seed") {
    lightSettings_.seed = v.get<uint32_t>();
  } else if (name == "lights_per_pass") {
    rendererSettings_.lightsPerPass = v.get<uint32_t>();
  } else if (name == "radius") {
    lightSettings_.radius = v.get<float>();
  } else if (name == "intensity") {
    lightSettings_.intensity = v.get<float>();
  } else if (name == "attenuation") {
    lightSettings_.attenuation = {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
  } else if (name == "speed") {
    speed_ = v.get<float>();
  } else if (name == "exposure") {
    rendererSettings_.exposure = v.get<float>();
  } else if (name == "auto_exposure") {
    rendererSettings_.autoExposure = v.get<bool>();
  } else if (name == "tonemap") {
    rendererSettings_.toneMap = *parseToneMap(v.get<std::string>());  // checked by the script loader
  } else if (name == "shading") {
    rendererSettings_.shading = *shadingFromName(v.get<std::string>());  // checked by the script loader
  } else if (name == "paused") {
    paused_ = v.get<bool>();
  } else if (name == "specular") {
    rendererSettings_.specular = v.get<bool>();
  } else if (name == "vsync") {
    vsync_ = v.get<bool>();
  } else if (name == "ui") {
    showUi_ = v.get<bool>();
  } else if (name == "view") {
    rendererSettings_.view = v.get<std::string>() == "light-count" ? ViewMode::LightCount : ViewMode::Lit;
  } else if (name == "open") {
    openScene(v.get<std::string>());
  } else if (name == "camera") {
    try {
      camera_.reset(cli::parseCamera("camera", v.get<std::string>()), scene_.bounds);
    } catch (const Error& e) {
      fail(e.what());
    }
  }
}

void Viewer::runScript(uint64_t frame) {
  for (const ScriptEvent& e : config_.script) {
    if (e.frame != frame) continue;
    switch (e.kind) {
      case ScriptEvent::Kind::Input:
        for (const InputEvent& in : e.input) handleInput(in);
        break;
      case ScriptEvent::Kind::Set:
        for (const auto& [name, value] : e.settings.items()) applySetting(name, value);
        break;
      case ScriptEvent::Kind::Resize:
        glfwSetWindowSize(window_.handle(), int(e.width), int(e.height));
        break;
      case ScriptEvent::Kind::Minimize:
        window_.setMinimized(e.minimize);
        break;
      case ScriptEvent::Kind::Screenshot:
        captures_.push_back({e.path, e.withUi});
        break;
      case ScriptEvent::Kind::PrintCamera:
        std::cout << "camera: " << camera_.cameraArgument() << std::endl;
        break;
      case ScriptEvent::Kind::Close:
        window_.requestClose();
        break;
    }
  }
}

std::string Viewer::nextScreenshotPath() const {
  for (int i = 1;; ++i) {
    std::string path = fmt::format("unilight-view-{:04}.png", i);
    if (!std::filesystem::exists(path)) return path;
  }
}

// The viewer's keys work when the UI is not typing into a field.
void Viewer::handleInput(const InputEvent& e) {
  const bool uiKeyboard = showUi_ && imgui_->wantsKeyboard();
  const bool uiMouse = showUi_ && imgui_->wantsMouse();
  camera_.handle(e, uiMouse, uiKeyboard);
  if (e.kind != InputEvent::Kind::Key || !e.pressed || uiKeyboard) return;
  switch (e.code) {
    case GLFW_KEY_F: camera_.frameScene(scene_.bounds); break;
    case GLFW_KEY_C: std::cout << "camera: " << camera_.cameraArgument() << std::endl; break;
    case GLFW_KEY_P:
    case GLFW_KEY_F12: captures_.push_back({nextScreenshotPath(), false}); break;
    case GLFW_KEY_H:
      rendererSettings_.view = rendererSettings_.view == ViewMode::Lit ? ViewMode::LightCount : ViewMode::Lit;
      break;
    case GLFW_KEY_SPACE: paused_ = !paused_; break;
    case GLFW_KEY_V: vsync_ = !vsync_; break;
    case GLFW_KEY_R: ++lightSettings_.seed; break;
    case GLFW_KEY_TAB: showUi_ = !showUi_; break;
    case GLFW_KEY_ESCAPE: window_.requestClose(); break;
    default: break;
  }
}

// Auto is the library's pick for the light count: it may change as the count does.
Technique Viewer::resolvedTechnique() const {
  const Technique t = rendererSettings_.technique;
  return t == Technique::Auto ? engine_->resolveAuto(lightSettings_.count, &scene_, rendererSettings_.view) : t;
}

void Viewer::applyChanges() {
  if (!(rendererSettings_ == appliedRenderer_) || resolvedTechnique() != renderer_->technique()) recreateRenderer();
  if (!lightsFromFile_ && !(lightSettings_ == appliedLights_)) {
    lightBuilder_.request(lightOptions(sceneOptions_, lightSettings_), lightSettings_);
    appliedLights_ = lightSettings_;
  }
  if (std::optional<LightSet> built = lightBuilder_.poll(scene_, scripted_, &lightError_)) lights_ = std::move(*built);
  if (vsync_ != appliedVsync_) {
    appliedVsync_ = vsync_;
    swapchainDirty_ = true;
  }
}

std::string Viewer::renderArguments() const {
  const RendererSettings& r = appliedRenderer_;
  std::string args = fmt::format("--technique {} --size {}x{} {}", techniqueName(renderer_->technique()),
                                 rendererWidth_, rendererHeight_, camera_.cameraArgument());
  if (!lightsFromFile_) args += " " + lightArguments(appliedLights_, !sceneOptions_.procedural.animate);
  if (r.view == ViewMode::LightCount) args += " --view light-count";
  if (r.specular) args += " --specular";
  args += fmt::format(" --tonemap {}", toneMapName(r.toneMap));
  if (r.autoExposure) args += r.exposure == 1.0f ? " --exposure auto" : fmt::format(" --exposure auto{:+g}ev", std::log2(r.exposure));
  else args += fmt::format(" --exposure {}", r.exposure);
  if (r.shading != Shading::Auto) args += fmt::format(" --shading {}", shadingName(r.shading));
  if (r.lightsPerPass != 4) args += fmt::format(" --lights-per-pass {}", r.lightsPerPass);
  if (!sceneOptions_.scenePath.empty()) args += " --scene " + sceneOptions_.scenePath;
  return args;
}

// One frame: returns false when the window should close.
bool Viewer::drawFrame() {
  VkDevice device = context_.device();
  uint32_t fbWidth = 0, fbHeight = 0;
  window_.framebufferSize(&fbWidth, &fbHeight);
  if (fbWidth == 0 || fbHeight == 0) {  // minimized: nothing to draw, nothing to present
    camera_.releaseAll();
    return true;
  }
  if (swapchainDirty_ || fbWidth != swapchain_->extent().width || fbHeight != swapchain_->extent().height) {
    frame_->waitForFrame();
    swapchain_->recreate(fbWidth, fbHeight, appliedVsync_);
    imgui_->onSwapchainRecreated(*swapchain_);
    swapchainDirty_ = false;
    ++swapchainRecreations_;
  }
  const VkExtent2D extent = swapchain_->extent();
  if (extent.width != rendererWidth_ || extent.height != rendererHeight_) {
    rendererWidth_ = extent.width;
    rendererHeight_ = extent.height;
    recreateRenderer();
  }

  // The previous frame read the display image and used the command buffer: both free once it is done.
  frame_->waitForFrame();
  uint32_t imageIndex = 0;
  VkResult acquired = vkAcquireNextImageKHR(device, swapchain_->handle(), UINT64_MAX, frame_->acquired, VK_NULL_HANDLE,
                                            &imageIndex);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
    swapchainDirty_ = true;
    return true;
  }
  if (acquired != VK_SUBOPTIMAL_KHR) vkCheck(acquired, "vkAcquireNextImageKHR");

  Clock::time_point renderStart = Clock::now();
  const bool rendered = renderScene();
  lastRenderCallMs_ = msSince(renderStart);
  if (rendered) {
    if (framesPresented_ > 0) {  // the first frame compiles and uploads
      renderCallMs_.push_back(lastRenderCallMs_);
      rendererFrameMs_.push_back(stats_.frameMs);
    }
    listGrowths_ += stats_.listGrowths;
    frameHistory_.push(float(stats_.frameMs));
    for (const PassTiming& p : stats_.passes) passHistory_[p.name].push(float(p.ms));
    if (appliedRenderer_.view == ViewMode::LightCount && framesPresented_ % 30 == 0)
      lightCount_ = renderer_->lightCountStats();
  }

  imgui_->beginFrame();
  if (appliedRenderer_.view == ViewMode::LightCount) drawLegend();
  if (showUi_) buildUi();

  const bool finalCapture = !config_.screenshot.empty();
  bool captureScene = finalCapture && !config_.screenshotUi, captureUi = finalCapture && config_.screenshotUi;
  for (const Capture& c : captures_) (c.withUi ? captureUi : captureScene) = true;
  // A refused frame shows no scene: screenshots of the scene wait for one that does, those with the
  // UI are taken (they show what the window shows).
  if (!rendered) captureScene = false;
  const VkDeviceSize captureBytes = VkDeviceSize(extent.width) * extent.height * 4;
  if (captureScene && sceneCapture_.size() != captureBytes)
    sceneCapture_ = HostBuffer(context_.physicalDevice(), device, captureBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  if (captureUi && uiCapture_.size() != captureBytes)
    uiCapture_ = HostBuffer(context_.physicalDevice(), device, captureBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  vkCheck(vkResetCommandBuffer(frame_->cmd, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkCheck(vkBeginCommandBuffer(frame_->cmd, &bi), "vkBeginCommandBuffer");
  recordFrame(frame_->cmd, imageIndex, rendered, captureScene, captureUi);
  vkCheck(vkEndCommandBuffer(frame_->cmd), "vkEndCommandBuffer");

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = frame_->acquired;
  wait.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = swapchain_->image(imageIndex).renderDone;
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = frame_->cmd;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.waitSemaphoreInfoCount = 1;
  si.pWaitSemaphoreInfos = &wait;
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  si.signalSemaphoreInfoCount = 1;
  si.pSignalSemaphoreInfos = &signal;
  vkCheck(vkResetFences(device, 1, &frame_->frameDone), "vkResetFences");
  vkCheck(vkQueueSubmit2(context_.queue(), 1, &si, frame_->frameDone), "vkQueueSubmit2 (viewer frame)");

  VkSwapchainKHR swapchain = swapchain_->handle();
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &signal.semaphore;
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain;
  pi.pImageIndices = &imageIndex;
  VkResult presented = vkQueuePresentKHR(context_.queue(), &pi);
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) swapchainDirty_ = true;
  else vkCheck(presented, "vkQueuePresentKHR");
  ++framesPresented_;

  if (captureScene || captureUi) {
    frame_->waitForFrame();
    if (finalCapture && (config_.screenshotUi ? captureUi : captureScene)) {
      captureExtent_ = extent;
      haveFinalCapture_ = true;
    }
    std::vector<Capture> waiting;
    for (const Capture& c : captures_) {
      if (!(c.withUi ? captureUi : captureScene)) {
        waiting.push_back(c);
        continue;
      }
      writeCapture(c.withUi ? uiCapture_ : sceneCapture_, extent, c.path);
      std::cout << fmt::format("wrote {} (unilight render {})", c.path, renderArguments()) << std::endl;
    }
    captures_ = std::move(waiting);
  }
  return true;
}

// The renderer's frame; a frame it refuses (an Error other than a Vulkan failure: InvalidArgument
// for more lights than this device shades in one loop, OutOfMemory for light lists past the
// device's memory) shows no scene and says why in the UI, and the viewer goes on, so the user can
// change what was refused. A scripted run goes on too, and ends with exit 2 (run()).
bool Viewer::renderScene() {
  try {
    stats_ = renderer_->renderFrame(camera_.camera(), lights_, animationSeconds_);
    lastRefusal_.clear();
    return true;
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Vulkan) throw;
    const std::string message = fmt::format("frame refused: {}", e.what());
    if (message != lastRefusal_) std::cerr << "unilight view: " << message << "\n";  // once, not every frame
    lastRefusal_ = message;
    status_ = message;
    if (firstRefusal_.empty()) firstRefusal_ = message;
    return false;
  }
}

void Viewer::recordFrame(VkCommandBuffer cmd, uint32_t imageIndex, bool rendered, bool captureScene,
                         bool captureUi) {
  const SwapchainImage& target = swapchain_->image(imageIndex);
  const VkExtent2D extent = swapchain_->extent();
  imageBarrier(cmd, target.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE,
               rendered ? VK_PIPELINE_STAGE_2_BLIT_BIT : VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkPipelineStageFlags2 lastStage = VK_PIPELINE_STAGE_2_BLIT_BIT;
  if (rendered) {
    // renderFrame waited for its work; the barrier makes its writes visible to the blit.
    const RenderTarget display = renderer_->displayImage();
    imageBarrier(cmd, display.image, display.layout, display.layout, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                 VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    // Same size but for the frame of a resize that has not reached the renderer yet: then it scales.
    VkImageBlit blit{};
    blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.srcOffsets[1] = {int32_t(display.width), int32_t(display.height), 1};
    blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.dstOffsets[1] = {int32_t(extent.width), int32_t(extent.height), 1};
    vkCmdBlitImage(cmd, display.image, display.layout, target.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &blit, VK_FILTER_NEAREST);
    // The next renderFrame writes the display image: it must wait for this read.
    imageBarrier(cmd, display.image, display.layout, display.layout, VK_PIPELINE_STAGE_2_BLIT_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE);
  } else {  // no scene this frame: a dark grey behind the UI
    const VkClearColorValue grey = {{0.05f, 0.05f, 0.05f, 1.0f}};
    const VkImageSubresourceRange all = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &grey, 1, &all);
    lastStage = VK_PIPELINE_STAGE_2_CLEAR_BIT;
  }

  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  VkAccessFlags2 lastAccess = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  if (captureScene) {
    imageBarrier(cmd, target.image, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, lastStage, lastAccess,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    vkCmdCopyImageToBuffer(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, sceneCapture_.buffer(), 1, &region);
    layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    lastStage = VK_PIPELINE_STAGE_2_COPY_BIT;
    lastAccess = VK_ACCESS_2_NONE;  // a read: only an execution dependency before the pass writes
  }
  imageBarrier(cmd, target.image, layout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, lastStage, lastAccess,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);

  VkRenderPassBeginInfo rbi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rbi.renderPass = swapchain_->renderPass();
  rbi.framebuffer = target.framebuffer;
  rbi.renderArea = {{0, 0}, extent};
  vkCmdBeginRenderPass(cmd, &rbi, VK_SUBPASS_CONTENTS_INLINE);
  imgui_->record(cmd);
  vkCmdEndRenderPass(cmd);

  if (captureUi) {
    imageBarrier(cmd, target.image, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    vkCmdCopyImageToBuffer(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, uiCapture_.buffer(), 1, &region);
    imageBarrier(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                 VK_ACCESS_2_NONE);
  }
  if (captureScene || captureUi) {
    VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &toHost;
    vkCmdPipelineBarrier2(cmd, &dep);
  }
}

// Swapchain bytes (B8G8R8A8 or R8G8B8A8 UNORM, already sRGB-encoded) to an RGBA PNG, written all
// or nothing by writePng.
void Viewer::writeCapture(const HostBuffer& buffer, VkExtent2D extent, const std::string& path) {
  Image image;
  image.width = extent.width;
  image.height = extent.height;
  image.rgba.assign(buffer.data(), buffer.data() + size_t(extent.width) * extent.height * 4);
  const bool bgra = swapchain_->bgra();
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    if (bgra) std::swap(image.rgba[i], image.rgba[i + 2]);
    image.rgba[i + 3] = 255;  // an opaque window: the alpha the compositor saw is not the image's
  }
  try {
    writePng(image, path);
  } catch (const Error& e) {
    if (scripted_) throw;
    fail(e.what());
  }
}

int Viewer::run() {
  Clock::time_point last = Clock::now();
  for (uint64_t frame = 0; !config_.frames || frame < *config_.frames; ++frame) {
    Clock::time_point loopStart = Clock::now();
    // A minimized interactive window sleeps until something happens.
    if (window_.minimized() && !scripted_) glfwWaitEventsTimeout(0.25);
    else glfwPollEvents();
    runScript(frame);
    for (const InputEvent& e : window_.takeEvents()) handleInput(e);
    if (window_.shouldClose()) break;

    double dt = scripted_ ? kFixedStepSeconds : std::min(msSince(last) / 1000.0, 0.25);
    last = Clock::now();
    camera_.update(dt);
    applyChanges();
    drawFrame();
    // Time moves after the frame, so frame F shows F steps, as render's frame F does.
    if (!paused_ && !!sceneOptions_.procedural.animate) animationSeconds_ += dt * speed_;

    lastLoopMs_ = msSince(loopStart);
    loopHistory_.push(float(lastLoopMs_));
    if (frame > 0) loopMs_.push_back(lastLoopMs_);
    if (config_.memoryReportEvery && (frame + 1) % config_.memoryReportEvery == 0) {
      uint64_t deviceBytes = 0;
      for (const auto& [what, bytes] : renderer_->memoryUsage()) deviceBytes += bytes;
      std::cout << fmt::format("memory at frame {}: resident {:.2f} MiB, heap in use {:.2f} MiB, renderer device "
                               "memory {:.2f} MiB\n",
                               frame + 1, residentMiB(), heapInUseMiB(), double(deviceBytes) / (1 << 20))
                << std::flush;
    }
  }
  vkCheck(vkDeviceWaitIdle(context_.device()), "vkDeviceWaitIdle");

  for (const Capture& c : captures_)  // asked for, but no frame showed the scene after
    std::cerr << fmt::format("unilight view: {} not written: no frame after it was asked for showed the scene\n",
                             c.path);
  // A scripted run with a refused frame ends with exit 2 naming it (before a missing screenshot's error).
  const bool endRefused = scripted_ && !firstRefusal_.empty();
  const auto throwRefusal = [&] {
    throw Error(ErrorKind::InvalidArgument, fmt::format("{} (the script ran on to its end)", firstRefusal_));
  };
  if (endRefused && !config_.screenshot.empty() && !haveFinalCapture_) throwRefusal();
  if (!config_.screenshot.empty()) {
    if (!haveFinalCapture_)
      throw Error(ErrorKind::InvalidArgument,
                  fmt::format("--screenshot {}: no frame was presented (minimized the whole run?)", config_.screenshot));
    writeCapture(config_.screenshotUi ? uiCapture_ : sceneCapture_, captureExtent_, config_.screenshot);
    std::cout << fmt::format("wrote {} (unilight render {})\n", config_.screenshot, renderArguments());
  }
  std::cout << fmt::format("view: {} frames presented, {} swapchain recreations; median over frames 2..: loop "
                           "{:.3f} ms, renderFrame call {:.3f} ms, renderer frame {:.3f} ms ({})\n",
                           framesPresented_, swapchainRecreations_, median(loopMs_), median(renderCallMs_),
                           median(rendererFrameMs_),
                           stats_.clock == TimingClock::GpuTimestamps ? "GPU timestamps" : "wall clock");
  std::cout << "last view: " << camera_.cameraArgument() << "\n";

  std::vector<std::string> messages = context_.validationMessages();
  for (const std::string& m : engine_->validationMessages()) messages.push_back(m);
  if (!messages.empty()) {
    std::cerr << "unilight view: " << messages.size() << " validation message(s), printed above\n";
    return cli::kExitValidation;
  }
  if (endRefused) throwRefusal();
  return cli::kExitOk;
}



// The heat map's legend. The display image has none (readback() draws it on the host), so the
// viewer draws it in the UI pass, where the host draws it: a bar along the bottom left, 0 to the
// full scale, which is the light count rounded up to a power of two, at most 256.
void Viewer::drawLegend() {
  // The colour stops of the resolve shader's scale (shaders/common/heatmap.h), not in the public API.
  static constexpr ImU32 kStops[7] = {IM_COL32(0, 0, 0, 255),     IM_COL32(0, 0, 255, 255),   IM_COL32(0, 255, 255, 255),
                                      IM_COL32(0, 255, 0, 255),   IM_COL32(255, 255, 0, 255), IM_COL32(255, 0, 0, 255),
                                      IM_COL32(255, 255, 255, 255)};
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float fontSize = ImGui::GetFontSize();
  const float pad = 4.0f, barH = fontSize * 0.6f, barW = std::max(96.0f, size.x / 3.0f);
  const float x0 = pad, y0 = size.y - pad - fontSize - barH - pad;
  const uint32_t fullScale = std::bit_ceil(uint32_t(std::clamp<uint64_t>(lights_.size(), 1, 256)));
  const std::string full = fmt::format("{}+ lights", fullScale);
  const float textW = ImGui::CalcTextSize(full.c_str()).x;
  draw->AddRectFilled(ImVec2(0, y0 - pad), ImVec2(x0 + std::max(barW, textW + 24.0f) + pad, size.y), IM_COL32(0, 0, 0, 255));
  for (int i = 0; i < 6; ++i)
    draw->AddRectFilledMultiColor(ImVec2(x0 + barW * float(i) / 6.0f, y0), ImVec2(x0 + barW * float(i + 1) / 6.0f, y0 + barH),
                                  kStops[i], kStops[i + 1], kStops[i + 1], kStops[i]);
  draw->AddText(ImVec2(x0, y0 + barH + 1), IM_COL32_WHITE, "0");
  draw->AddText(ImVec2(x0 + std::max(barW, textW + 24.0f) - textW, y0 + barH + 1), IM_COL32_WHITE, full.c_str());
}

// ---- The UI: one panel, sections in the order a user tunes a frame ----

void Viewer::buildUi() {
  const ImGuiIO& io = ImGui::GetIO();
  // Readable at any window size: the panel takes at most the window's height and scrolls.
  // Top right (the heat map's legend sits at the bottom left), placed again whenever the window
  // changes size so that it is never left outside; in between the user may move and size it.
  const ImGuiCond place = io.DisplaySize.x != panelPlacedFor_.x || io.DisplaySize.y != panelPlacedFor_.y
                              ? ImGuiCond_Always
                              : ImGuiCond_FirstUseEver;
  panelPlacedFor_ = io.DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 8, 8), place, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(std::clamp(io.DisplaySize.x - 16, 120.0f, 360.0f),
                                  std::clamp(io.DisplaySize.y - 16, 60.0f, 640.0f)),
                           place);
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (!ImGui::Begin("unilight")) {
    ImGui::End();
    return;
  }
  ImGui::TextUnformatted(engine_->device().name.c_str());
  if (!status_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.6f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", status_.c_str());
    ImGui::PopStyleColor();
    if (ImGui::SmallButton("dismiss")) status_.clear();
  }
  if (ImGui::CollapsingHeader("Timings", ImGuiTreeNodeFlags_DefaultOpen)) uiReadouts();
  if (ImGui::CollapsingHeader("Technique", ImGuiTreeNodeFlags_DefaultOpen)) uiTechnique();
  if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) uiLights();
  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) uiView();
  if (ImGui::CollapsingHeader("Scene and camera")) uiScene();
  ImGui::End();
}

void Viewer::uiTechnique() {
  const Technique current = rendererSettings_.technique;
  auto label = [&](Technique t) { return std::string(techniqueName(t)); };
  std::string preview = label(current);
  if (current == Technique::Auto) preview += fmt::format(" ({})", techniqueName(renderer_->technique()));
  if (ImGui::BeginCombo("technique", preview.c_str())) {
    std::vector<Technique> choices{Technique::Auto};
    for (Technique t : allTechniques()) choices.push_back(t);
    for (Technique t : choices) {
      std::optional<std::string> reason;
      if (t != Technique::Auto) reason = engine_->unsupportedReason(t, &scene_);
      ImGui::BeginDisabled(reason.has_value());
      std::string name = label(t);
      if (t == Technique::Auto)
        name += fmt::format(" ({} for {} lights)", techniqueName(engine_->resolveAuto(lightSettings_.count, &scene_, rendererSettings_.view)),
                            lightSettings_.count);
      if (ImGui::Selectable(name.c_str(), t == current)) rendererSettings_.technique = t;
      ImGui::EndDisabled();
      if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", reason ? reason->c_str() : std::string(techniqueDescription(t == Technique::Auto ? renderer_->technique() : t)).c_str());
      if (reason) {
        ImGui::SameLine();
        ImGui::TextDisabled("(%s)", reason->c_str());
      }
    }
    ImGui::EndCombo();
  }
  ImGui::TextWrapped("%s", std::string(techniqueDescription(renderer_->technique())).c_str());
}

void Viewer::uiLights() {
  if (lightsFromFile_) {
    ImGui::Text("%zu lights from %s", lights_.size(), sceneOptions_.lightsFile.c_str());
    return;
  }
  // A log slider: each pixel of the drag is the same ratio of lights from 1 to 1,048,576.
  int count = int(std::clamp<uint64_t>(lightSettings_.count, 1, kMaxLights));
  if (ImGui::SliderInt("lights", &count, 1, int(kMaxLights), "%d", ImGuiSliderFlags_Logarithmic))
    lightSettings_.count = uint64_t(std::clamp(count, 1, int(kMaxLights)));
  ImGui::SliderFloat("radius", &lightSettings_.radius, 0.0f, 50.0f, lightSettings_.radius == 0 ? "derived" : "%.2f m",
                     ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("intensity", &lightSettings_.intensity, 0.0f, 100.0f,
                     lightSettings_.intensity == 0 ? "from count" : "%.3f", ImGuiSliderFlags_Logarithmic);
  glm::vec3 a = lightSettings_.attenuation;
  if (ImGui::DragFloat3("A0 A1 A2", &a.x, 0.01f, 0.0f, 100.0f, "%.3f") && (a.x > 0 || a.y > 0 || a.z > 0))
    lightSettings_.attenuation = glm::max(a, glm::vec3(0.0f));
  if (ImGui::Button("reseed")) ++lightSettings_.seed;
  ImGui::SameLine();
  ImGui::Text("seed %u", lightSettings_.seed);
  if (lightBuilder_.busy()) {
    ImGui::SameLine();
    ImGui::TextDisabled("building...");
  }
  if (!lightError_.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", lightError_.c_str());
  ImGui::Checkbox("pause", &paused_);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140);
  ImGui::SliderFloat("speed", &speed_, 0.0f, 8.0f, "%.2fx");
  if (!sceneOptions_.procedural.animate) ImGui::TextDisabled("--static-lights: the lights do not move");
}

void Viewer::uiView() {
  int view = rendererSettings_.view == ViewMode::LightCount ? 1 : 0;
  ImGui::RadioButton("lit", &view, 0);
  ImGui::SameLine();
  // Only techniques that cull have per-pixel light lists to count.
  const bool culled = techniqueIsCulled(renderer_->technique());
  ImGui::BeginDisabled(!culled);
  ImGui::RadioButton("light-count heat map", &view, 1);
  ImGui::EndDisabled();
  if (!culled && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("%s does not cull lights: no light lists to count", std::string(techniqueName(renderer_->technique())).c_str());
  rendererSettings_.view = view ? ViewMode::LightCount : ViewMode::Lit;
  if (appliedRenderer_.view == ViewMode::LightCount)
    ImGui::Text("lights per pixel: mean %.2f, max %u", lightCount_.mean, lightCount_.max);
  ImGui::Checkbox("specular", &rendererSettings_.specular);
  // Renderer options rebuild the renderer: applied when the drag ends, not on every step of it.
  if (!ImGui::IsAnyItemActive()) {
    exposureEdit_ = rendererSettings_.exposure;
    lightsPerPassEdit_ = int(rendererSettings_.lightsPerPass);
  }
  // The display transform (README, "Defaults"): the tone curve, auto exposure (the GPU's
  // log-average luminance, key 0.18) and the exposure multiplier, on top of auto when it is on.
  int toneMap = int(rendererSettings_.toneMap);
  ImGui::Combo("tone map", &toneMap, "none (clamp)\0aces (Narkowicz 2015)\0pbr-neutral (Khronos)\0agx (Sobotka)\0");
  rendererSettings_.toneMap = ToneMap(toneMap);
  // The surface response (--shading). It shows what runs (auto resolved); picking one fixes it.
  constexpr Shading kShadings[] = {Shading::Lambert, Shading::BlinnPhong, Shading::Pbr};
  const Shading running = renderer_->shading();
  int shading = int(std::find(std::begin(kShadings), std::end(kShadings), running) - std::begin(kShadings));
  if (ImGui::Combo("shading", &shading, "lambert\0blinn-phong\0pbr (glTF metallic-roughness)\0") &&
      kShadings[shading] != running)
    rendererSettings_.shading = kShadings[shading];
  ImGui::Checkbox("auto exposure", &rendererSettings_.autoExposure);
  ImGui::SliderFloat(rendererSettings_.autoExposure ? "exposure x auto" : "exposure", &exposureEdit_, 0.05f, 20.0f,
                     "%.2f", ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemDeactivatedAfterEdit()) rendererSettings_.exposure = exposureEdit_;
  ImGui::BeginDisabled(appliedRenderer_.technique != Technique::Normalmap && renderer_->technique() != Technique::Normalmap);
  ImGui::SliderInt("normalmap K", &lightsPerPassEdit_, 1, 8);
  if (ImGui::IsItemDeactivatedAfterEdit()) rendererSettings_.lightsPerPass = uint32_t(lightsPerPassEdit_);
  ImGui::EndDisabled();
  ImGui::Checkbox("vsync", &vsync_);
  ImGui::SameLine();
  ImGui::TextDisabled("(P screenshot, H heat map, Tab hides this)");
}

void Viewer::uiReadouts() {
  ImGui::TextWrapped("frame %.2f ms (%s), CPU %.2f ms, viewer loop %.2f ms", stats_.frameMs,
              stats_.clock == TimingClock::GpuTimestamps ? "GPU" : "wall clock", stats_.cpuMs, lastLoopMs_);
  const float width = ImGui::GetContentRegionAvail().x;
  auto plot = [&](const char* name, const History& h) {
    std::string overlay = fmt::format("{} {:.3f} ms", name, h.latest());
    // Oldest first: the ring until it is full, then from its write position.
    const int offset = h.count < kHistory ? 0 : int(h.next);
    ImGui::PlotLines(fmt::format("##{}", name).c_str(), h.values.data(), int(h.count), offset, overlay.c_str(),
                     0.0f, std::max(h.max() * 1.1f, 0.01f), ImVec2(width, 36));
  };
  plot("frame", frameHistory_);
  // The passes in frame order, as the renderer reports them.
  for (const PassTiming& p : stats_.passes) plot(p.name.c_str(), passHistory_[p.name]);
  plot("viewer loop", loopHistory_);
  uint64_t total = 0;
  for (const auto& [what, bytes] : renderer_->memoryUsage()) total += bytes;
  ImGui::TextWrapped("memory %.1f MiB, list growths %llu, %zu lights", double(total) / (1 << 20),
              static_cast<unsigned long long>(listGrowths_), lights_.size());
  if (ImGui::TreeNode("memory by use")) {
    for (const auto& [what, bytes] : renderer_->memoryUsage())
      ImGui::Text("%-28s %9.2f MiB", what.c_str(), double(bytes) / (1 << 20));
    ImGui::TreePop();
  }
}

void Viewer::uiScene() {
  ImGui::InputText("glTF", openPath_, sizeof openPath_);
  ImGui::SameLine();
  if (ImGui::Button("Open")) openScene(openPath_);
  ImGui::Text("%s: %zu triangles, %zu draws", scene_.name.c_str(), scene_.indices.size() / 3, scene_.draws.size());
  std::string arg = camera_.cameraArgument();
  ImGui::TextWrapped("%s", arg.c_str());
  if (ImGui::SmallButton("copy")) ImGui::SetClipboardText(arg.c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("frame scene (F)")) camera_.frameScene(scene_.bounds);
  float fov = camera_.camera().fovYDegrees;
  if (ImGui::SliderFloat("fov", &fov, 10.0f, 120.0f, "%.0f deg")) camera_.setFov(fov);
  ImGui::TextDisabled("drag: orbit, right drag: pan, wheel: zoom, WASD QE: fly");
}

}  // namespace

int runViewer(const ViewerConfig& config) {
  Viewer viewer(config);
  return viewer.run();
}

}  // namespace unilight::view
