// unilight bench: technique x light count x resolution sweeps in two modes. 'fixed' keeps one
// radius (chosen so about C lights touch a surface point at the reference count: more lights,
// more overlap); 'coverage' shrinks the radius as the count grows so coverage stays about C (does
// cost follow total lights?). Per point: medians over F frames after W warm-up frames, per pass;
// mean/max lights evaluated per pixel; the ideal lighting time from the device's measured
// brute-force evaluation rate. Writes JSON, CSV and one SVG chart per mode and resolution.
#include "bench_command.h"

#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace unilight::cli {
namespace {

struct Point {
  std::string technique, mode;
  uint32_t width = 0, height = 0;
  uint64_t lights = 0;
  float radius = 0;
  std::string status = "ok";
  Summary frame;
  std::map<std::string, double> passMedian;
  double cpuMs = 0;
  double meanLightsPerPixel = 0;
  uint32_t maxLightsPerPixel = 0;
  double idealLightingMs = 0;
  uint32_t frames = 0;
  TimingClock clock = TimingClock::WallClock;
};

void progress(size_t done, size_t total, const std::string& what) {
  const int width = 30;
  int filled = total ? int(double(done) / double(total) * width) : width;
  std::cerr << "\r[" << std::string(size_t(filled), '#') << std::string(size_t(width - filled), '.') << "] "
            << done << "/" << total << " " << what << std::string(20, ' ') << std::flush;
  if (done == total) std::cerr << "\n";
}

// Mean distance-free coverage: a surface point inside the lights' volume V is touched by about
// N * (4/3 pi r^3) / V / 2 lights (half the sphere lies behind the surface).
float radiusForCoverage(double coverage, uint64_t lights, const Aabb& b) {
  glm::vec3 e = b.extent();
  double volume = double(0.9f * e.x) * double(0.56f * e.y) * double(0.9f * e.z);
  double r3 = coverage * 2.0 * volume / (double(std::max<uint64_t>(lights, 1)) * 4.0 / 3.0 * M_PI);
  return float(std::cbrt(r3));
}

std::string svgChart(const std::vector<Point>& points, const std::string& mode, uint32_t w, uint32_t h,
                     const std::string& device) {
  std::map<std::string, std::vector<const Point*>> lines;
  double minX = 1e30, maxX = 0, minY = 1e30, maxY = 0;
  for (const Point& p : points)
    if (p.mode == mode && p.width == w && p.height == h && p.status == "ok" && p.frame.median > 0) {
      lines[p.technique].push_back(&p);
      double x = double(std::max<uint64_t>(p.lights, 1));
      minX = std::min(minX, x); maxX = std::max(maxX, x);
      minY = std::min(minY, p.frame.median); maxY = std::max(maxY, p.frame.median);
    }
  const int W = 760, H = 480, L = 70, R = 170, T = 40, B = 50;
  std::string svg = fmt::format("<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' font-family='sans-serif' font-size='12'>\n", W, H);
  svg += fmt::format("<rect width='{}' height='{}' fill='white'/>\n", W, H);
  svg += fmt::format("<text x='{}' y='20' font-size='14'>frame time vs lights ({} mode, {}x{}, {})</text>\n", L, mode, w, h, device);
  if (lines.empty()) return svg + "</svg>\n";
  double lx0 = std::floor(std::log10(minX)), lx1 = std::max(lx0 + 1, std::ceil(std::log10(maxX)));
  double ly0 = std::floor(std::log10(minY)), ly1 = std::max(ly0 + 1, std::ceil(std::log10(maxY)));
  auto px = [&](double x) { return L + (std::log10(x) - lx0) / (lx1 - lx0) * (W - L - R); };
  auto py = [&](double y) { return H - B - (std::log10(y) - ly0) / (ly1 - ly0) * (H - T - B); };
  for (double e = lx0; e <= lx1; ++e)
    svg += fmt::format("<line x1='{0}' x2='{0}' y1='{1}' y2='{2}' stroke='#ddd'/><text x='{0}' y='{3}' text-anchor='middle'>1e{4}</text>\n",
                       px(std::pow(10, e)), T, H - B, H - B + 16, int(e));
  for (double e = ly0; e <= ly1; ++e)
    svg += fmt::format("<line x1='{0}' x2='{1}' y1='{2}' y2='{2}' stroke='#ddd'/><text x='{3}' y='{2}' text-anchor='end'>{4} ms</text>\n",
                       L, W - R, py(std::pow(10, e)), L - 4, std::pow(10, e));
  svg += fmt::format("<text x='{}' y='{}' text-anchor='middle'>lights</text>\n", (L + W - R) / 2, H - 12);
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  int i = 0;
  for (const auto& [tech, pts] : lines) {
    std::string path;
    for (const Point* p : pts)
      path += fmt::format("{}{:.1f},{:.1f} ", path.empty() ? "M" : "L", px(double(std::max<uint64_t>(p->lights, 1))), py(p->frame.median));
    const char* c = colors[i % 8];
    svg += fmt::format("<path d='{}' fill='none' stroke='{}' stroke-width='2'/>\n", path, c);
    svg += fmt::format("<text x='{}' y='{}' fill='{}'>{}</text>\n", W - R + 10, T + 16 * i, c, tech);
    ++i;
  }
  return svg + "</svg>\n";
}

}  // namespace

void addBenchCommand(CLI::App& app, BenchOptions& o) {
  CLI::App* cmd = app.add_subcommand("bench", "sweep techniques x light counts x resolutions; JSON, CSV and SVG charts");
  addTyped(*cmd, "--techniques", o.techniques, [](const std::string& t) {
    if (t == "all") return std::vector<Technique>(allTechniques().begin(), allTechniques().end());
    std::vector<Technique> list;
    for (const auto& name : splitList(t)) {
      std::optional<Technique> technique = parseTechnique(name);
      if (!technique || *technique == Technique::Auto)
        throw Error(ErrorKind::InvalidArgument, fmt::format("--techniques: unknown technique '{}'", name));
      list.push_back(*technique);
    }
    return list;
  }, "comma-separated techniques, or all", "all");
  addTyped(*cmd, "--light-counts", o.lightCounts, [](const std::string& t) {
    std::vector<uint64_t> counts;
    for (const auto& c : splitList(t)) counts.push_back(parseCount("--light-counts", c, kMaxLights));
    return counts;
  }, "comma-separated light counts", "1,10,100,1000,10000,100000,1000000");
  addTyped(*cmd, "--sizes", o.sizes, [](const std::string& t) {
    std::vector<std::pair<uint32_t, uint32_t>> sizes;
    for (const auto& s : splitList(t)) sizes.push_back(parseSize("--sizes", s));
    return sizes;
  }, "comma-separated WIDTHxHEIGHT", "1920x1080");
  addTyped(*cmd, "--modes", o.modes, [](const std::string& t) {
    std::vector<std::string> modes = splitList(t);
    for (const auto& m : modes)
      if (m != "fixed" && m != "coverage")
        throw Error(ErrorKind::InvalidArgument, fmt::format("--modes: '{}' is neither fixed nor coverage", m));
    return modes;
  }, "fixed, coverage or both (comma-separated)", "fixed,coverage");
  addTyped(*cmd, "--frames", o.frames, [](const std::string& t) {
    uint64_t frames = parseCount("--frames", t, 100000);
    if (frames < 1) throw Error(ErrorKind::InvalidArgument, "--frames 0: at least one frame is needed");
    return frames;
  }, "timed frames per point (median reported)", "50");
  addTyped(*cmd, "--warmup", o.warmup, [](const std::string& t) { return parseCount("--warmup", t, 1000); },
           "untimed frames before each point", "5");
  cmd->add_option("--out-dir", o.outDir, "where bench.json, bench.csv and the charts go")->default_str(o.outDir);
  addTyped(*cmd, "--reference-lights", o.referenceLights,
           [](const std::string& t) { return std::max<uint64_t>(1, parseCount("--reference-lights", t, kMaxLights)); },
           "fixed mode: the count at which the coverage holds", "100000");
  addTyped(*cmd, "--coverage", o.coverage, [](const std::string& t) { return parsePositive("--coverage", t); },
           "lights touching a surface point (fixed: at the reference count)", "64");
  addTyped(*cmd, "--max-brute-force-lights", o.maxBruteForce,
           [](const std::string& t) { return parseCount("--max-brute-force-lights", t, kMaxLights); },
           "skip vertex, normalmap and unified above this many lights (they evaluate every light everywhere)", "10000");
  cmd->add_flag("--quick", o.quick, "a small sweep for lavapipe: 256x144, 1..10000 lights, 10 frames, brute force to 1000 lights");
  addSceneOptions(*cmd, o.scene);
}

int runBench(BenchOptions o) {
  if (o.quick) {
    o.lightCounts = {1, 100, 1000, 10000};
    o.sizes = {{256, 144}};
    o.frames = 10;
    o.warmup = 1;
    o.maxBruteForce = 1000;
  }
  if (!o.scene.lightsFile.empty())
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("--lights-file {}: bench sweeps procedural light counts and radii; it takes no lights file",
                            o.scene.lightsFile));
  const uint64_t frames = o.frames, warmup = o.warmup, maxBruteForce = o.maxBruteForce;
  const uint64_t referenceLights = o.referenceLights;
  const double coverage = o.coverage;
  const std::vector<Technique>& techniques = o.techniques;
  const std::vector<uint64_t>& counts = o.lightCounts;
  const std::vector<std::pair<uint32_t, uint32_t>>& sizes = o.sizes;
  const std::vector<std::string>& modes = o.modes;

  // bench.json, bench.csv and one chart per mode and size, checked before the sweep and written
  // (all or none) before it and after every point, so a sweep cut short still leaves its results.
  const std::string outDir = o.outDir.empty() ? "." : o.outDir;
  std::vector<std::string> outPaths = {outDir + "/bench.json", outDir + "/bench.csv"};
  for (const auto& [w, h] : sizes)
    for (const auto& mode : modes) outPaths.push_back(fmt::format("{}/chart-{}-{}x{}.svg", outDir, mode, w, h));
  {
    core::OutputSet check("--out-dir", inputFiles(o.scene));
    for (const std::string& path : outPaths) check.check(path);
  }
  SceneOptions sceneOptions = o.scene;
  sceneOptions.procedural.count = 0;
  LoadedScene loaded = loadScene(sceneOptions);
  Engine engine = openEngine(o.scene);
  const DeviceInfo& dev = engine.device();
  std::cerr << fmt::format("device: {} ({}, {}, Vulkan {})\n", dev.name, dev.type, dev.driver, dev.apiVersion);
  const float fixedRadius = radiusForCoverage(coverage, referenceLights, loaded.scene.bounds);

  // The device's brute-force evaluation rate in compute: deferred with every light reaching
  // every pixel (unbounded range), so each tile list holds all lights.
  double evalRate = 0;
  {
    const uint32_t n = dev.gpuTimestamps ? 4096 : 64;
    RendererOptions ro;
    ro.technique = Technique::Deferred;
    std::tie(ro.width, ro.height) = sizes.front();
    ro.shading = o.scene.shading;
    LightSet all = makeLights(o.scene, loaded.scene, n, o.scene.procedural.radius);
    std::vector<PointLight> unbounded(all.lights().begin(), all.lights().end());
    for (PointLight& l : unbounded) l.range = 1e6f;
    LightSet calib(std::move(unbounded));
    auto r = engine.createRenderer(loaded.scene, ro);
    std::vector<double> lighting;
    for (int f = 0; f < 6; ++f) {
      FrameStats s = r->renderFrame(loaded.camera, calib, f / 60.0);
      for (const auto& p : s.passes)
        if (p.name == "lighting" && f >= 1) lighting.push_back(p.ms);
    }
    double ms = summarize(lighting).median;
    evalRate = double(ro.width) * ro.height * n / (ms * 1e-3);
    std::cerr << fmt::format("brute-force compute evaluation rate: {:.3g} light evaluations/s ({} lights, {}x{})\n",
                             evalRate, n, ro.width, ro.height);
  }

  std::vector<Point> points;
  auto writeResults = [&]() {
    nlohmann::json j;
    j["device"] = {{"name", dev.name}, {"type", dev.type}, {"driver", dev.driver}, {"vulkan", dev.apiVersion},
                   {"clock", dev.gpuTimestamps ? "GPU timestamps" : "wall clock around fences"}};
    j["scene"] = loaded.scene.name;
    j["frames"] = frames;
    j["warmup"] = warmup;
    j["fixedRadius"] = fixedRadius;
    j["coverage"] = coverage;
    j["computeEvaluationsPerSecond"] = evalRate;
    j["points"] = nlohmann::json::array();
    std::string csv =
        "mode,technique,width,height,lights,radius,frames,median_ms,min_ms,max_ms,upload_ms,cull_ms,raster_ms,"
        "raster_lighting_ms,lighting_ms,resolve_ms,cpu_ms,mean_lights_per_pixel,max_lights_per_pixel,ideal_lighting_ms,status\n";
    auto pass = [](const Point& p, const char* n) { auto it = p.passMedian.find(n); return it == p.passMedian.end() ? 0.0 : it->second; };
    for (const Point& p : points) {
      nlohmann::json pj = {{"mode", p.mode}, {"technique", p.technique}, {"width", p.width}, {"height", p.height},
                           {"lights", p.lights}, {"radius", p.radius}, {"status", p.status}, {"frames", p.frames},
                           {"medianMs", p.frame.median}, {"minMs", p.frame.min}, {"maxMs", p.frame.max},
                           {"passesMedianMs", p.passMedian}, {"cpuMs", p.cpuMs},
                           {"meanLightsPerPixel", p.meanLightsPerPixel}, {"maxLightsPerPixel", p.maxLightsPerPixel},
                           {"idealLightingMs", p.idealLightingMs}};
      j["points"].push_back(pj);
      csv += fmt::format("{},{},{},{},{},{:.4f},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.3f},{},{:.4f},\"{}\"\n",
                         p.mode, p.technique, p.width, p.height, p.lights, p.radius, p.frames, p.frame.median, p.frame.min,
                         p.frame.max, pass(p, "upload"), pass(p, "cull"), pass(p, "raster"), pass(p, "raster+lighting"),
                         pass(p, "lighting"), pass(p, "resolve"), p.cpuMs, p.meanLightsPerPixel, p.maxLightsPerPixel,
                         p.idealLightingMs, p.status);
    }
    auto bytes = [](const std::string& text) { return std::vector<uint8_t>(text.begin(), text.end()); };
    std::vector<std::vector<uint8_t>> files = {bytes(j.dump(2) + "\n"), bytes(csv)};
    for (const auto& [w, h] : sizes)
      for (const auto& mode : modes) files.push_back(bytes(svgChart(points, mode, w, h, dev.name)));
    core::OutputSet outputs("--out-dir", inputFiles(o.scene));
    writeOutputs(outputs, outPaths, files);
  };
  writeResults();  // an empty sweep: a folder that cannot be written fails before the work
  const size_t total = techniques.size() * counts.size() * sizes.size() * modes.size();
  size_t done = 0;
  std::map<std::string, bool> tooSlow;  // technique/size/mode whose last point ran past the budget
  for (const auto& [w, h] : sizes) {
    for (const auto& mode : modes) {
      for (const auto& tech : techniques) {
        for (uint64_t n : counts) {
          Point p;
          p.technique = techniqueName(tech);
          p.mode = mode;
          p.width = w;
          p.height = h;
          p.lights = n;
          p.radius = mode == "fixed" ? fixedRadius : radiusForCoverage(coverage, n, loaded.scene.bounds);
          progress(done, total, fmt::format("{} {} {}x{} {} lights", mode, p.technique, w, h, n));
          std::string key = fmt::format("{}/{}x{}/{}", p.technique, w, h, mode);
          try {
            if (!techniqueIsCulled(tech) && n > maxBruteForce)
              throw Error(ErrorKind::InvalidArgument, fmt::format("skipped: brute force above {} lights", maxBruteForce));
            if (tooSlow[key]) throw Error(ErrorKind::InvalidArgument, "skipped: the previous count took over 2 s a frame");
            LightSet lights = makeLights(o.scene, loaded.scene, n, p.radius);
            RendererOptions ro;
            ro.technique = tech;
            ro.width = w;
            ro.height = h;
            ro.maxLights = n;
            ro.shading = o.scene.shading;
            auto r = engine.createRenderer(loaded.scene, ro);
            std::vector<double> frameMs, cpuMs;
            std::map<std::string, std::vector<double>> passMs;
            uint64_t f = 0;
            for (; f < warmup + frames; ++f) {
              FrameStats s = r->renderFrame(loaded.camera, lights, double(f) / 60.0);
              p.clock = s.clock;
              if (f == 0 && s.frameMs > 2000.0) tooSlow[key] = true;
              if (f < warmup) continue;
              frameMs.push_back(s.frameMs);
              cpuMs.push_back(s.cpuMs);
              for (const auto& ps : s.passes) passMs[ps.name].push_back(ps.ms);
              if (tooSlow[key] && f >= warmup + 2) { ++f; break; }  // a few frames suffice to show it
            }
            p.frames = uint32_t(frameMs.size());
            p.frame = summarize(frameMs);
            p.cpuMs = summarize(cpuMs).median;
            for (auto& [name, v] : passMs) p.passMedian[name] = summarize(v).median;
            if (techniqueIsCulled(tech)) {
              RendererOptions co = ro;
              co.view = ViewMode::LightCount;
              auto counter = engine.createRenderer(loaded.scene, co);
              counter->renderFrame(loaded.camera, lights, double(warmup) / 60.0);
              LightCountStats lc = counter->lightCountStats();
              p.meanLightsPerPixel = lc.mean;
              p.maxLightsPerPixel = lc.max;
            } else {
              p.meanLightsPerPixel = double(n);
              p.maxLightsPerPixel = uint32_t(n);
            }
            p.idealLightingMs = p.meanLightsPerPixel * double(w) * h / evalRate * 1e3;
          } catch (const Error& e) {
            p.status = e.what();
          }
          points.push_back(p);
          writeResults();
          ++done;
        }
      }
    }
  }
  progress(total, total, "done");
  auto pass = [](const Point& p, const char* n) { auto it = p.passMedian.find(n); return it == p.passMedian.end() ? 0.0 : it->second; };

  // The table, last, so it is what a terminal shows.
  std::cout << fmt::format("device: {} ({}); clock: {}; scene: {}; {} frames after {} warm-up\n", dev.name, dev.driver,
                           dev.gpuTimestamps ? "GPU timestamps" : "wall clock", loaded.scene.name, frames, warmup);
  std::cout << fmt::format("{:<9}{:<16}{:>10}{:>9}{:>8}{:>11}{:>9}{:>9}{:>9}{:>10}{:>10}{:>9}\n", "mode", "technique", "size",
                           "lights", "radius", "median ms", "upload", "cull", "raster", "lighting", "lights/px", "ideal");
  for (const Point& p : points) {
    if (p.status != "ok") {
      std::cout << fmt::format("{:<9}{:<16}{:>10}{:>9}  {}\n", p.mode, p.technique, fmt::format("{}x{}", p.width, p.height),
                               p.lights, p.status.substr(0, 90));
      continue;
    }
    double lighting = pass(p, "lighting") + pass(p, "raster+lighting");
    std::cout << fmt::format("{:<9}{:<16}{:>10}{:>9}{:>8.2f}{:>11.3f}{:>9.3f}{:>9.3f}{:>9.3f}{:>10.3f}{:>10.1f}{:>9.3f}\n",
                             p.mode, p.technique, fmt::format("{}x{}", p.width, p.height), p.lights, p.radius,
                             p.frame.median, pass(p, "upload"), pass(p, "cull"), pass(p, "raster"), lighting,
                             p.meanLightsPerPixel, p.idealLightingMs);
  }
  std::cout << "wrote " << outDir << "/bench.json, bench.csv and chart-*.svg\n";
  return reportValidation(engine) ? kExitValidation : kExitOk;
}

}  // namespace unilight::cli
