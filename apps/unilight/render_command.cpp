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
#include "core/output_file.h"

namespace unilight::cli {
namespace {

const char* clockName(TimingClock c) {
  return c == TimingClock::GpuTimestamps ? "GPU timestamps" : "wall clock around fences";
}

std::string withSuffix(const std::string& path, const std::string& suffix) {
  std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-" + suffix + p.extension().string())).string();
}

std::string checkedTechnique(const std::string& text) {
  if (text == "all" || parseTechnique(text)) return text;
  std::string known = "auto, all";
  for (Technique t : allTechniques()) known += ", " + std::string(techniqueName(t));
  throw Error(ErrorKind::InvalidArgument, fmt::format("--technique {}: unknown technique (known: {})", text, known));
}

// A renderer, or an error that says which option asked too much of the device.
std::unique_ptr<Renderer> createRenderer(Engine& engine, const Scene& scene, const RendererOptions& ro) {
  try {
    return engine.createRenderer(scene, ro);
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::OutOfMemory) throw;
    throw Error(ErrorKind::OutOfMemory, fmt::format("--size {}x{}: too large for this device: {}", ro.width,
                                                    ro.height, e.what()));
  }
}

}  // namespace

void addRenderCommand(CLI::App& app, RenderOptions& o) {
  CLI::App* cmd = app.add_subcommand("render", "render the scene and write the last frame as PNG");
  std::string names = "auto|all";
  for (Technique t : allTechniques()) names += "|" + std::string(techniqueName(t));
  addTyped(*cmd, "-t,--technique", o.technique, checkedTechnique, "technique: " + names, o.technique);
  cmd->add_option_function<std::string>(
         "--size", [&o](const std::string& t) { std::tie(o.width, o.height) = parseSize("--size", t); },
         "image size WIDTHxHEIGHT")
      ->default_str("1280x720");
  addTyped(*cmd, "--frames", o.frames, [](const std::string& t) {
    uint64_t frames = parseCount("--frames", t, 100000);
    if (frames < 1) throw Error(ErrorKind::InvalidArgument, "--frames 0: at least one frame is needed");
    return frames;
  }, "frames to render (lights move every frame)", "10");
  cmd->add_option("-o,--out", o.out, "output PNG (with --technique all: the sheet; one PNG per technique beside it)")
      ->default_str(o.out);
  addTyped(*cmd, "--view", o.view, [](const std::string& t) {
    if (t == "lit") return ViewMode::Lit;
    if (t == "light-count") return ViewMode::LightCount;
    throw Error(ErrorKind::InvalidArgument, fmt::format("--view {}: expected lit or light-count", t));
  }, "lit | light-count (heat map of lights evaluated per pixel)", "lit");
  cmd->add_flag("--specular", o.specular, "add Blinn-Phong specular (off by default, as in the article)");
  addTyped(*cmd, "--ambient", o.ambient, [](const std::string& t) { return parseNonNegative("--ambient", t); },
           "ambient term added to every surface (>= 0)", "0");
  addDisplayOptions(*cmd, o.display);
  addTyped(*cmd, "--lights-per-pass", o.lightsPerPass,
           [](const std::string& t) { return uint32_t(parseCount("--lights-per-pass", t, 0xFFFFFFFFu)); },
           "normalmap: K lights per pass (1..8)", "4");
  addSceneOptions(*cmd, o.scene);
}

int runRender(const RenderOptions& o) {
  RendererOptions ro;
  ro.width = o.width;
  ro.height = o.height;
  const uint64_t frames = o.frames;
  ro.specular = o.specular;
  ro.shading = o.scene.shading;
  ro.ambient = o.ambient;
  ro.lightsPerPass = o.lightsPerPass;
  ro.view = o.view;

  std::vector<Technique> techniques;
  if (o.technique == "all") {
    for (Technique t : allTechniques())
      if (ro.view == ViewMode::Lit || techniqueIsCulled(t)) techniques.push_back(t);
  } else {
    techniques.push_back(*parseTechnique(o.technique));  // checked by checkedTechnique
  }
  if (o.out.empty()) throw Error(ErrorKind::InvalidArgument, "--out: empty path");
  // Every file this run writes, checked before any work: the sheet and, with several techniques,
  // one PNG each beside it.
  core::OutputSet outputs("--out", inputFiles(o.scene));
  std::vector<std::string> outPaths;
  if (techniques.size() > 1)
    for (Technique t : techniques) outPaths.push_back(withSuffix(o.out, std::string(techniqueName(t))));
  outPaths.push_back(o.out);
  for (const std::string& path : outPaths) outputs.check(path);

  LoadedScene loaded = loadScene(o.scene);
  Engine engine = openEngine(o.scene);
  const DeviceInfo& dev = engine.device();
  std::cout << fmt::format("device: {} ({}, {}, Vulkan {})\n", dev.name, dev.type, dev.driver, dev.apiVersion);
  std::cout << fmt::format("scene: {} ({} triangles, {} draws), {} lights, {}x{}, {} frames\n",
                           loaded.scene.name, loaded.scene.indices.size() / 3, loaded.scene.draws.size(),
                           loaded.lights.size(), ro.width, ro.height, frames);
  std::cout << fmt::format("lights: {}\n", loaded.lightsDescription);
  applyDisplayOptions(o.display, o.scene.scenePath.empty(), ro);
  std::cout << fmt::format("display: {}\n", describeDisplay(ro));
  std::cout << fmt::format("shading: {}\n", shadingName(resolveShading(ro.shading, loaded.scene, ro.specular)));

  std::vector<Image> images;
  std::vector<std::string> labels;
  for (Technique technique : techniques) {
    if (technique == Technique::Auto) {
      // The library's policy (Engine::resolveAuto, docs/library.md): measured fastest on this kind
      // of device, or deferred where the device or scene cannot take that.
      technique = engine.resolveAuto(loaded.lights.size(), &loaded.scene, ro.view);
      std::cout << fmt::format("--technique auto: {}\n", techniqueName(technique));
    }
    const std::string name(techniqueName(technique));
    ro.technique = technique;
    std::unique_ptr<Renderer> renderer = createRenderer(engine, loaded.scene, ro);
    std::vector<double> frameMs;
    std::map<std::string, std::vector<double>> passMs, detailMs;
    TimingClock clock = TimingClock::WallClock;
    uint64_t firstUploadBytes = 0, lastUploadBytes = 0;
    FrameStats last;
    std::vector<double> hostMs;
    for (uint64_t f = 0; f < frames; ++f) {
      FrameStats s = renderer->renderFrame(loaded.camera, loaded.lights, double(f) / 60.0);
      clock = s.clock;
      (f == 0 ? firstUploadBytes : lastUploadBytes) = s.lightUploadBytes;
      last = s;
      if (f == 0 && frames > 1) continue;  // frame 1 warms up caches and pipelines
      frameMs.push_back(s.frameMs);
      hostMs.push_back(s.cpuMs);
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
    if (o.scene.verbose)
      std::cout << fmt::format("{:<16} light upload: {} bytes in frame 1, {} in frame {} (positions are computed on the "
                               "GPU); host work before submit {:.3f} ms median\n",
                               "", firstUploadBytes, frames > 1 ? lastUploadBytes : firstUploadBytes, frames,
                               summarize(hostMs).median);
    if (o.scene.verbose && last.listScratch > 0)  // GPU culling
      std::cout << fmt::format("{:<16} light lists (frame {}): {} entries, longest {}; {} lists longer than the "
                               "scratch of {} entries were culled twice\n",
                               "", frames, last.listEntries, last.longestList, last.listsCulledTwice,
                               last.listScratch);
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

  // All or nothing: every PNG is written to a temporary first, then all are renamed.
  std::vector<std::vector<uint8_t>> pngs;
  if (images.size() > 1) {
    for (const Image& image : images) pngs.push_back(core::encodePng(image, o.out));
    pngs.push_back(core::encodePng(core::composeSheet(images, labels), o.out));
  } else {
    pngs.push_back(core::encodePng(images[0], o.out));
  }
  writeOutputs(outputs, outPaths, pngs);
  for (size_t i = 0; i < outPaths.size(); ++i)
    std::cout << "wrote " << outPaths[i] << (i + 1 == outPaths.size() && images.size() > 1 ? " (side-by-side sheet)\n" : "\n");
  return kExitOk;
}

}  // namespace unilight::cli
