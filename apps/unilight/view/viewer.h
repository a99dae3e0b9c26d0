// unilight view: the interactive viewer. One frame is: input (real or scripted) -> camera and live
// settings -> Renderer::renderFrame (the library's GPU work, waited for) -> one command buffer that
// blits the renderer's display image into the acquired swapchain image and draws the UI over it in
// a render pass -> present.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <unilight/unilight.h>

#include "../cli_common.h"
#include "script.h"

namespace unilight::view {

// Everything `unilight view` was asked for on the command line, parsed and checked.
struct ViewerConfig {
  cli::SceneOptions scene;        // scene, lights, camera, device and validation (the CLI's options)
  cli::LoadedScene loaded;        // the scene, lights and camera those options give
  Technique technique = Technique::Auto;
  uint32_t width = 1280, height = 720;
  ViewMode view = ViewMode::Lit;
  bool specular = false;
  float ambient = 0.0f;
  float exposure = 1.0f;           // multiplier (with autoExposure: on top of it)
  bool autoExposure = false;
  ToneMap toneMap = ToneMap::None;
  uint32_t lightsPerPass = 4;
  bool vsync = true;
  bool showUi = true;
  std::optional<uint64_t> frames;  // exit after this many frames
  std::string screenshot;          // write the last presented image here
  bool screenshotUi = false;       // ... with the UI drawn over it
  std::vector<ScriptEvent> script;
  uint64_t memoryReportEvery = 0;  // print memory use every N frames (0: never)
};

// Runs the viewer until the window closes or --frames is reached. Returns the exit code: 0, or
// cli::kExitValidation when the validation layer reported anything. Throws Error otherwise.
int runViewer(const ViewerConfig& config);

}  // namespace unilight::view
