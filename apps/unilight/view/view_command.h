// `unilight view`: the interactive viewer's command-line options (render's scene, light and
// technique options, plus window and scripted-run ones).
#pragma once

#include <CLI/CLI.hpp>

#include "../cli_common.h"

namespace unilight::cli {

struct ViewOptions {
  SceneOptions scene;
  std::string technique = "auto";
  std::string sizeText = "1280x720";
  std::string view = "lit";
  bool specular = false;
  std::string ambientText = "0";
  DisplayOptions display;  // --tonemap, --exposure (render's, with its defaults by scene)
  uint32_t lightsPerPass = 4;
  std::string vsync = "on";
  bool hideUi = false;
  std::string framesText;
  std::string screenshot;
  bool screenshotUi = false;
  std::string script;
  std::string memoryReportText = "0";
};

void addViewCommand(CLI::App& app, ViewOptions& options);
int runView(const ViewOptions& options);

}  // namespace unilight::cli
