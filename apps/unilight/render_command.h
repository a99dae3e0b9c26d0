#pragma once

#include <CLI/CLI.hpp>

#include "cli_common.h"

namespace unilight::cli {

struct RenderOptions {
  SceneOptions scene;
  std::string technique = "auto";
  std::string sizeText = "1280x720";
  std::string framesText = "10";
  std::string out = "out/unilight.png";
  std::string view = "lit";
  bool specular = false;
  std::string ambientText = "0";
  std::string exposureText = "1";
  uint32_t lightsPerPass = 4;
};

void addRenderCommand(CLI::App& app, RenderOptions& options);
int runRender(const RenderOptions& options);

}  // namespace unilight::cli
