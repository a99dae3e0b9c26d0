// unilight render: renders F frames of moving lights with one technique (or all of them), writes
// the last frame as PNG and prints the time per frame over frames 2..F.
#include "render_command.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <iostream>

#include <fmt/format.h>

#include "core/image_ops.h"

namespace unilight::cli {
namespace {

const char* clockName(TimingClock c) {
  return c == TimingClock::GpuTimestamps ? "GPU timestamps" : "wall clock around fences";
}

std::string withSuffix(const std::string& path, const std::string& suffix) {
  std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-" + suffix + p.extension().string())).string();
}

}  // namespace

void addRenderCommand(CLI::App& app, RenderOptions& o) {
  CLI::App* cmd = app.add_subcommand("render", "render the scene and write the last frame as PNG");
  std::string names = "auto|all";
  for (Technique t : allTechniques()) names += "|" + std::string(techniqueName(t));
  cmd->add_option("-t,--technique", o.technique, "technique: " + names)->default_str(o.technique);
  cmd->add_option("--size", o.sizeText, "image size WIDTHxHEIGHT")->default_str(o.sizeText);
  cmd->add_option("--frames", o.framesText, "frames to render (lights move every frame)")->default_str(o.framesText);
  cmd->add_option("-o,--out", o.out, "output PNG (with --technique all: the sheet; one PNG per technique beside it)")
      ->default_str(o.out);
  cmd->add_option("--view", o.view, "lit | light-count (heat map of lights evaluated per pixel)")->default_str("lit");
  cmd->add_flag("--specular", o.specular, "add Blinn-Phong specular (off by default, as in the article)");
  cmd->add_option("--ambient", o.ambientText, "ambient term added to every surface")->default_str("0");
  cmd->add_option("--exposure", o.exposureText, "exposure applied before display encoding")->default_str("1");
  cmd->add_option("--lights-per-pass", o.lightsPerPass, "normalmap: K lights per pass (1..8)")->default_str("4");
  addSceneOptions(*cmd, o.scene);
}

int runRender(const RenderOptions& o) {
  RendererOptions ro;
  parseSize(o.sizeText, &ro.width, &ro.height);
  const uint64_t frames = parseCount("--frames", o.framesText, 100000);
  if (frames < 1) throw Error(ErrorKind::InvalidArgument, "--frames 0: at least one frame is needed");
  ro.specular = o.specular;
  ro.ambient = parseFloat("--ambient", o.ambientText);
  ro.exposure = parseFloat("--exposure", o.exposureText);
  ro.lightsPerPass = o.lightsPerPass;
  if (o.view == "light-count") ro.view = ViewMode::LightCount;
  else if (o.view != "lit")
    throw Error(ErrorKind::InvalidArgument, fmt::format("--view {}: expected lit or light-count", o.view));

  std::vector<Technique> techniques;
  if (o.technique == "all") {
    for (Technique t : allTechniques())
      if (ro.view == ViewMode::Lit || techniqueIsCulled(t)) techniques.push_back(t);
  } else if (std::optional<Technique> t = parseTechnique(o.technique)) {
    techniques.push_back(*t);
  } else {
    std::string known = "auto, all";
    for (Technique k : allTechniques()) known += ", " + std::string(techniqueName(k));
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("--technique {}: unknown technique (known: {})", o.technique, known));
  }
  if (o.out.empty()) throw Error(ErrorKind::InvalidArgument, "--out: empty path");

  LoadedScene loaded = loadScene(o.scene);
  Engine engine(EngineOptions{o.scene.device, o.scene.validation});
  const DeviceInfo& dev = engine.device();
  std::cout << fmt::format("device: {} ({}, {}, Vulkan {})\n", dev.name, dev.type, dev.driver, dev.apiVersion);
  std::cout << fmt::format("scene: {} ({} triangles, {} draws), {} lights, {}x{}, {} frames\n",
                           loaded.scene.name, loaded.scene.indices.size() / 3, loaded.scene.draws.size(),
                           loaded.lights.size(), ro.width, ro.height, frames);

  std::vector<Image> images;
  std::vector<std::string> labels;
  for (Technique technique : techniques) {
    if (technique == Technique::Auto) {
      // The library's policy (Engine::resolveAuto, docs/library.md): measured fastest on this kind
      // of device, or deferred where the device or scene cannot take that.
      technique = engine.resolveAuto(loaded.lights.size(), &loaded.scene);
      std::cout << fmt::format("--technique auto: {}\n", techniqueName(technique));
    }
    const std::string name(techniqueName(technique));
    ro.technique = technique;
    std::unique_ptr<Renderer> renderer = engine.createRenderer(loaded.scene, ro);
    std::vector<double> frameMs;
    std::map<std::string, std::vector<double>> passMs, detailMs;
    TimingClock clock = TimingClock::WallClock;
    for (uint64_t f = 0; f < frames; ++f) {
      FrameStats s = renderer->renderFrame(loaded.camera, loaded.lights, double(f) / 60.0);
      clock = s.clock;
      if (f == 0 && frames > 1) continue;  // frame 1 warms up caches and pipelines
      frameMs.push_back(s.frameMs);
      for (const auto& p : s.passes) passMs[p.name].push_back(p.ms);
      for (const auto& p : s.details) detailMs[p.name].push_back(p.ms);
    }
    Summary sum = summarize(frameMs);
    std::cout << fmt::format("{:<16} frame {:9.3f} ms median, {:9.3f} min, {:9.3f} max over frames {}..{} ({})\n",
                             name, sum.median, sum.min, sum.max, frames > 1 ? 2 : 1, frames, clockName(clock));
    std::string passes;
    for (const auto& [pass, v] : passMs) passes += fmt::format(" {} {:.3f}", pass, summarize(v).median);
    std::cout << fmt::format("{:<16} passes (median ms):{}\n", "", passes);
    if (o.scene.verbose && !detailMs.empty()) {  // GPU timestamps inside the passes
      std::string steps;
      for (const auto& [step, v] : detailMs) steps += fmt::format(" {} {:.3f}", step, summarize(v).median);
      std::cout << fmt::format("{:<16} steps (median ms):{}\n", "", steps);
    }
    if (ro.view == ViewMode::LightCount) {
      LightCountStats lc = renderer->lightCountStats();
      std::cout << fmt::format("{:<16} lights evaluated per pixel: mean {:.2f}, max {}\n", "", lc.mean, lc.max);
    }
    if (o.scene.verbose) {
      uint64_t total = 0;
      for (const auto& [what, bytes] : renderer->memoryUsage()) {
        std::cout << fmt::format("{:<16} memory: {:<40} {:10.2f} MiB\n", "", what, double(bytes) / (1 << 20));
        total += bytes;
      }
      std::cout << fmt::format("{:<16} memory: {:<40} {:10.2f} MiB\n", "", "total", double(total) / (1 << 20));
    }
    images.push_back(renderer->readback());
    labels.push_back(name);
  }
  if (reportValidation(engine)) return kExitValidation;

  std::filesystem::path outPath(o.out);
  if (outPath.has_parent_path()) std::filesystem::create_directories(outPath.parent_path());
  if (techniques.size() == 1) {
    writePng(images[0], o.out);
    std::cout << "wrote " << o.out << "\n";
  } else {
    for (size_t i = 0; i < images.size(); ++i) {
      std::string path = withSuffix(o.out, labels[i]);
      writePng(images[i], path);
      std::cout << "wrote " << path << "\n";
    }
    writePng(core::composeSheet(images, labels), o.out);
    std::cout << "wrote " << o.out << " (side-by-side sheet)\n";
  }
  return kExitOk;
}

}  // namespace unilight::cli
