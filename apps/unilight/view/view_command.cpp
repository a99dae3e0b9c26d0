#include "view_command.h"

#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "viewer.h"

namespace unilight::cli {

void addViewCommand(CLI::App& app, ViewOptions& o) {
  CLI::App* cmd = app.add_subcommand("view", "open an interactive viewer window (GLFW + Dear ImGui)");
  std::string names = "auto";
  for (Technique t : allTechniques()) names += "|" + std::string(techniqueName(t));
  cmd->add_option("-t,--technique", o.technique, "technique to start with: " + names)->default_str(o.technique);
  cmd->add_option("--size", o.sizeText, "window size WIDTHxHEIGHT (the image follows the window)")
      ->default_str(o.sizeText);
  cmd->add_option("--view", o.view, "lit | light-count (heat map of lights evaluated per pixel)")->default_str("lit");
  cmd->add_flag("--specular", o.specular, "add Blinn-Phong specular");
  cmd->add_option("--ambient", o.ambientText, "ambient term added to every surface")->default_str("0");
  addDisplayOptions(*cmd, o.display);
  cmd->add_option("--lights-per-pass", o.lightsPerPass, "normalmap: K lights per pass (1..8)")->default_str("4");
  cmd->add_option("--vsync", o.vsync, "on | off (toggle with V)")->default_str("on");
  cmd->add_flag("--hide-ui", o.hideUi, "start with the UI hidden (toggle with Tab)");
  cmd->add_option("--frames", o.framesText, "exit after this many frames (time then advances 1/60 s a frame)");
  cmd->add_option("--screenshot", o.screenshot, "write the last presented frame as PNG (the scene, without the UI)");
  cmd->add_flag("--screenshot-ui", o.screenshotUi, "--screenshot includes the UI drawn over the scene");
  cmd->add_option("--script", o.script, "replay a JSON list of timed events (apps/unilight/view/README.md)");
  cmd->add_option("--memory-report", o.memoryReportText, "print resident and device memory every N frames")
      ->default_str("0");
  addSceneOptions(*cmd, o.scene);
}

int runView(const ViewOptions& o) {
  // Every option is checked before the window opens: bad input is exit 2 with nothing drawn.
  view::ViewerConfig c;
  c.scene = o.scene;
  std::optional<Technique> technique = parseTechnique(o.technique);
  if (!technique) {
    std::string known = "auto";
    for (Technique t : allTechniques()) known += ", " + std::string(techniqueName(t));
    throw Error(ErrorKind::InvalidArgument, fmt::format("--technique {}: unknown technique (known: {})", o.technique, known));
  }
  c.technique = *technique;
  std::tie(c.width, c.height) = parseSize("--size", o.sizeText);
  if (o.view == "light-count") c.view = ViewMode::LightCount;
  else if (o.view != "lit")
    throw Error(ErrorKind::InvalidArgument, fmt::format("--view {}: expected lit or light-count", o.view));
  c.specular = o.specular;
  c.ambient = parseFloat("--ambient", o.ambientText);
  RendererOptions display;
  applyDisplayOptions(o.display, o.scene.scenePath.empty(), display);
  c.exposure = display.exposure;
  c.autoExposure = display.autoExposure;
  c.toneMap = display.toneMap;
  if (o.lightsPerPass < 1 || o.lightsPerPass > 8)
    throw Error(ErrorKind::InvalidArgument, fmt::format("--lights-per-pass {}: expected 1 to 8", o.lightsPerPass));
  c.lightsPerPass = o.lightsPerPass;
  if (o.vsync != "on" && o.vsync != "off")
    throw Error(ErrorKind::InvalidArgument, fmt::format("--vsync {}: expected on or off", o.vsync));
  c.vsync = o.vsync == "on";
  c.showUi = !o.hideUi;
  if (!o.framesText.empty()) {
    c.frames = parseCount("--frames", o.framesText, 100000000);
    if (*c.frames < 1) throw Error(ErrorKind::InvalidArgument, "--frames 0: at least one frame is needed");
  }
  c.screenshot = o.screenshot;
  c.screenshotUi = o.screenshotUi;
  if (o.screenshotUi && o.screenshot.empty())
    throw Error(ErrorKind::InvalidArgument, "--screenshot-ui: needs --screenshot PATH");
  if (!o.screenshot.empty()) {
    std::filesystem::path dir = std::filesystem::path(o.screenshot).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir))
      throw Error(ErrorKind::Io, fmt::format("--screenshot {}: directory {} does not exist", o.screenshot, dir.string()));
  }
  if (!o.script.empty()) c.script = view::loadScript(o.script);
  c.memoryReportEvery = parseCount("--memory-report", o.memoryReportText, 100000000);
  c.loaded = loadScene(o.scene);
  return view::runViewer(c);
}

}  // namespace unilight::cli
