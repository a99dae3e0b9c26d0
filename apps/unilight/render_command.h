#pragma once

#include <CLI/CLI.hpp>

#include "cli_common.h"

namespace unilight::cli {

// `unilight render`, parsed and checked (see cli_common.h).
struct RenderOptions {
  SceneOptions scene;
  std::string technique = "auto";  // auto, all, or a technique name
  uint32_t width = 1280, height = 720;
  uint64_t frames = 10;
  std::string out = "out/unilight.png";
  ViewMode view = ViewMode::Lit;
  bool specular = false;
  float ambient = 0.0f;
  DisplayOptions display;  // --tonemap, --exposure (defaults by scene: cli_common.h)
  uint32_t lightsPerPass = 4;
};

void addRenderCommand(CLI::App& app, RenderOptions& options);
int runRender(const RenderOptions& options);

}  // namespace unilight::cli
