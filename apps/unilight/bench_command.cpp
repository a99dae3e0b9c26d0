// unilight bench: technique x light count x resolution sweeps in two modes. 'fixed' keeps one
// radius (chosen so about C lights touch a surface point at the reference count: more lights,
// more overlap); 'coverage' shrinks the radius as the count grows so coverage stays about C (does
// cost follow total lights?). Per point: medians over F frames after W warm-up frames, per pass;
// mean/max lights evaluated per pixel; two ideal lighting times at the device's measured
// brute-force evaluation rate: from the list entries the shading walks, and exact (the lights that
// reach each pixel's surface point as the shading decides it: within range, inside a spot's cone,
// every directional light; counted once, untimed, by brute force on the GPU);
// the list efficiency (exact / walked). Writes JSON, CSV and one SVG chart per mode and resolution.
// By default each technique runs in a bench process of its own (this binary, run again) and the
// parent merges their bench.json files; --single-process keeps them in one.
#include "bench_command.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;  // the children's environment: ours

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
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
  double idealLightingMs = 0;    // from list entries: mean lights walked per pixel x pixels / rate
  uint32_t frames = 0;
  TimingClock clock = TimingClock::WallClock;
  // The exact count (the same for every technique at a point: one surface, one light set).
  std::string exactStatus = "not run";
  double listPairs = 0;          // (pixel, light) pairs the shading walks: light-count view; brute force N x pixels
  double exactPairs = 0;         // (pixel, light) pairs with the pixel's surface point in the light's range
  double exactLightsPerPixel = 0;
  uint32_t exactMaxLightsPerPixel = 0;
  double exactIdealLightingMs = 0;  // exactPairs / rate
  double listEfficiency = 0;        // exactPairs / listPairs
  double evaluationsPerSecond = 0;  // the rate both ideals use: this point's bench process measured it

  double pass(const char* name) const {
    auto it = passMedian.find(name);
    return it == passMedian.end() ? 0.0 : it->second;
  }
  double lightingMs() const { return pass("lighting") + pass("raster+lighting"); }
  bool exact() const { return exactStatus == "ok" && exactIdealLightingMs > 0; }
};

// The exact count's cost is pixels x lights tests; at the device's evaluation rate (a test costs
// less than an evaluation, so this overestimates) it is skipped past this.
constexpr double kMaxExactCountSeconds = 10.0;

nlohmann::json toJson(const Point& p) {
  auto ratio = [&](double a, double b) { return p.exact() && b > 0 ? nlohmann::json(a / b) : nlohmann::json(); };
  return {{"mode", p.mode}, {"technique", p.technique}, {"width", p.width}, {"height", p.height},
          {"lights", p.lights}, {"radius", p.radius}, {"status", p.status}, {"frames", p.frames},
          {"medianMs", p.frame.median}, {"minMs", p.frame.min}, {"maxMs", p.frame.max},
          {"passesMedianMs", p.passMedian}, {"cpuMs", p.cpuMs},
          {"meanLightsPerPixel", p.meanLightsPerPixel}, {"maxLightsPerPixel", p.maxLightsPerPixel},
          {"idealLightingMs", p.idealLightingMs}, {"evaluationsPerSecond", p.evaluationsPerSecond},
          {"exactStatus", p.exactStatus}, {"listPairs", p.listPairs}, {"exactPairs", p.exactPairs},
          {"exactLightsPerPixel", p.exactLightsPerPixel}, {"exactMaxLightsPerPixel", p.exactMaxLightsPerPixel},
          {"exactIdealLightingMs", p.exactIdealLightingMs}, {"listEfficiency", ratio(p.exactPairs, p.listPairs)},
          {"frameVsExactIdeal", ratio(p.frame.median, p.exactIdealLightingMs)},
          {"lightingVsExactIdeal", ratio(p.lightingMs(), p.exactIdealLightingMs)},
          {"lightingVsListIdeal", p.idealLightingMs > 0 && p.status == "ok" ? nlohmann::json(p.lightingMs() / p.idealLightingMs)
                                                                            : nlohmann::json()}};
}

Point pointFromJson(const nlohmann::json& j) {
  Point p;
  p.mode = j.at("mode");
  p.technique = j.at("technique");
  p.width = j.at("width");
  p.height = j.at("height");
  p.lights = j.at("lights");
  p.radius = j.at("radius");
  p.status = j.at("status");
  p.frames = j.at("frames");
  p.frame.median = j.at("medianMs");
  p.frame.min = j.at("minMs");
  p.frame.max = j.at("maxMs");
  p.passMedian = j.at("passesMedianMs").get<std::map<std::string, double>>();
  p.cpuMs = j.at("cpuMs");
  p.meanLightsPerPixel = j.at("meanLightsPerPixel");
  p.maxLightsPerPixel = j.at("maxLightsPerPixel");
  p.idealLightingMs = j.at("idealLightingMs");
  p.evaluationsPerSecond = j.at("evaluationsPerSecond");
  p.exactStatus = j.at("exactStatus");
  p.listPairs = j.at("listPairs");
  p.exactPairs = j.at("exactPairs");
  p.exactLightsPerPixel = j.at("exactLightsPerPixel");
  p.exactMaxLightsPerPixel = j.at("exactMaxLightsPerPixel");
  p.exactIdealLightingMs = j.at("exactIdealLightingMs");
  p.listEfficiency = p.listPairs > 0 ? p.exactPairs / p.listPairs : 0.0;
  return p;
}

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


std::vector<std::string> benchOutputPaths(const BenchOptions& o) {
  const std::string outDir = o.outDir.empty() ? "." : o.outDir;
  std::vector<std::string> paths = {outDir + "/bench.json", outDir + "/bench.csv"};
  for (const auto& [w, h] : o.sizes)
    for (const auto& mode : o.modes) paths.push_back(fmt::format("{}/chart-{}-{}x{}.svg", outDir, mode, w, h));
  return paths;
}

// bench.json, bench.csv and the charts, all or none.
void writeBenchFiles(const BenchOptions& o, const std::vector<std::string>& paths, const nlohmann::json& header,
                     const std::vector<Point>& points) {
  nlohmann::json j = header;
  j["points"] = nlohmann::json::array();
  std::string csv =
      "mode,technique,width,height,lights,radius,frames,median_ms,min_ms,max_ms,upload_ms,cull_ms,raster_ms,"
      "raster_lighting_ms,lighting_ms,resolve_ms,cpu_ms,mean_lights_per_pixel,max_lights_per_pixel,ideal_lighting_ms,"
      "exact_lights_per_pixel,exact_ideal_lighting_ms,list_efficiency,frame_vs_exact_ideal,lighting_vs_exact_ideal,"
      "lighting_vs_list_ideal,status,exact_status\n";
  for (const Point& p : points) {
    j["points"].push_back(toJson(p));
    auto orBlank = [](bool ok, double v) { return ok ? fmt::format("{:.4f}", v) : std::string(); };
    const bool exact = p.exact() && p.status == "ok";
    csv += fmt::format(
        "{},{},{},{},{},{:.4f},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.3f},{},{:.4f},"
        "{},{},{},{},{},{},\"{}\",\"{}\"\n",
        p.mode, p.technique, p.width, p.height, p.lights, p.radius, p.frames, p.frame.median, p.frame.min, p.frame.max,
        p.pass("upload"), p.pass("cull"), p.pass("raster"), p.pass("raster+lighting"), p.pass("lighting"),
        p.pass("resolve"), p.cpuMs, p.meanLightsPerPixel, p.maxLightsPerPixel, p.idealLightingMs,
        orBlank(p.exact(), p.exactLightsPerPixel), orBlank(p.exact(), p.exactIdealLightingMs),
        orBlank(exact && p.listPairs > 0, p.exactPairs / std::max(p.listPairs, 1.0)),
        orBlank(exact, p.frame.median / p.exactIdealLightingMs), orBlank(exact, p.lightingMs() / p.exactIdealLightingMs),
        orBlank(p.status == "ok" && p.idealLightingMs > 0, p.lightingMs() / std::max(p.idealLightingMs, 1e-30)),
        p.status, p.exactStatus);
  }
  auto bytes = [](const std::string& text) { return std::vector<uint8_t>(text.begin(), text.end()); };
  std::vector<std::vector<uint8_t>> files = {bytes(j.dump(2) + "\n"), bytes(csv)};
  const std::string device = header.contains("device") ? header["device"].value("name", "") : "";
  for (const auto& [w, h] : o.sizes)
    for (const auto& mode : o.modes) files.push_back(bytes(svgChart(points, mode, w, h, device)));
  core::OutputSet outputs("--out-dir", inputFiles(o.scene));
  writeOutputs(outputs, paths, files);
}

// The table, last, so it is what a terminal shows. "exact/px": lights whose range holds the
// pixel's surface point; "eff": exact / walked; "light/ex", "frame/ex": lighting and frame time
// over the exact ideal; "light/list": lighting over the ideal from list entries.
void printTable(const nlohmann::json& header, const std::vector<Point>& points) {
  std::cout << fmt::format("device: {} ({}); clock: {}; scene: {}; {} frames after {} warm-up\n",
                           header["device"].value("name", ""), header["device"].value("driver", ""),
                           header["device"].value("clock", ""), header.value("scene", ""),
                           header.value("frames", 0), header.value("warmup", 0));
  std::cout << fmt::format("{:<9}{:<19}{:>10}{:>9}{:>7}{:>10}{:>8}{:>8}{:>8}{:>9}{:>10}{:>9}{:>10}{:>9}{:>7}{:>10}{:>10}{:>11}\n",
                           "mode", "technique", "size", "lights", "radius", "median ms", "upload", "cull", "raster",
                           "lighting", "lights/px", "ideal", "exact/px", "exact", "eff", "light/ex", "frame/ex",
                           "light/list");
  for (const Point& p : points) {
    if (p.status != "ok") {
      std::cout << fmt::format("{:<9}{:<19}{:>10}{:>9}  {}\n", p.mode, p.technique,
                               fmt::format("{}x{}", p.width, p.height), p.lights, p.status.substr(0, 90));
      continue;
    }
    const double lighting = p.lightingMs();
    std::string exact = p.exact() ? fmt::format("{:>10.1f}{:>9.3f}{:>7.3f}{:>10.3g}{:>10.3g}", p.exactLightsPerPixel,
                                                p.exactIdealLightingMs, p.exactPairs / std::max(p.listPairs, 1.0),
                                                lighting / p.exactIdealLightingMs, p.frame.median / p.exactIdealLightingMs)
                                  : fmt::format("{:>46}", "-");
    std::cout << fmt::format("{:<9}{:<19}{:>10}{:>9}{:>7.2f}{:>10.3f}{:>8.3f}{:>8.3f}{:>8.3f}{:>9.3f}{:>10.1f}{:>9.3f}{}{:>11.3g}\n",
                             p.mode, p.technique, fmt::format("{}x{}", p.width, p.height), p.lights, p.radius,
                             p.frame.median, p.pass("upload"), p.pass("cull"), p.pass("raster"), lighting,
                             p.meanLightsPerPixel, p.idealLightingMs, exact,
                             p.idealLightingMs > 0 ? lighting / p.idealLightingMs : 0.0);
    if (!p.exact()) std::cout << fmt::format("{:<28}exact: {}\n", "", p.exactStatus);
  }
}

// Runs `args` (args[0]: the program) with its stdout on our stderr (the parent's stdout is the
// merged table); its exit code, or 128 + the signal that ended it.
int runChild(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw RuntimeFailure(fmt::format("bench: could not run {}: {}", args[0], std::strerror(err)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// One bench process per technique, this binary with the same options, each writing into
// <out-dir>/per-technique/<technique>/; their points merged, in technique order, into <out-dir>.
int runPerTechnique(const BenchOptions& o, const std::vector<std::string>& outPaths) {
  const std::string outDir = o.outDir.empty() ? "." : o.outDir;
  std::error_code ec;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || o.commandLine.empty()) throw RuntimeFailure("bench: cannot find its own executable; use --single-process");
  // The original options after "bench", less those each child gets its own value of.
  std::vector<std::string> common = {self.string()};
  auto sub = std::find(o.commandLine.begin() + 1, o.commandLine.end(), std::string("bench"));
  common.insert(common.end(), o.commandLine.begin() + 1, sub == o.commandLine.end() ? sub : sub + 1);
  for (auto it = sub == o.commandLine.end() ? sub : sub + 1; it != o.commandLine.end(); ++it) {
    const std::string& a = *it;
    if (a == "--techniques" || a == "--out-dir") {
      if (it + 1 != o.commandLine.end()) ++it;
      continue;
    }
    if (a.rfind("--techniques=", 0) == 0 || a.rfind("--out-dir=", 0) == 0 || a == "--single-process") continue;
    common.push_back(a);
  }
  nlohmann::json header;
  std::vector<Point> points;
  int result = kExitOk;
  for (Technique tech : o.techniques) {
    const std::string name(techniqueName(tech));
    const std::string dir = fmt::format("{}/per-technique/{}", outDir, name);
    std::vector<std::string> args = common;
    for (const char* a : {"--techniques", name.c_str(), "--out-dir", dir.c_str(), "--single-process"}) args.push_back(a);
    std::cerr << fmt::format("bench: {} in a process of its own\n", name);
    const int code = runChild(args);
    if (code == kExitValidation) result = kExitValidation;
    std::vector<Point> mine;
    std::string why = fmt::format("its bench process exited with code {}", code);
    try {
      std::ifstream in(dir + "/bench.json");
      nlohmann::json j = nlohmann::json::parse(in);
      for (const auto& pj : j.at("points")) mine.push_back(pointFromJson(pj));
      if (header.is_null()) {
        header = j;
        header.erase("points");
      }
    } catch (const std::exception& e) {
      why += fmt::format(" and left no readable {}/bench.json ({})", dir, e.what());
      mine.clear();
    }
    if (code != kExitOk && code != kExitValidation) {
      if (result == kExitOk) result = kExitFailure;
      std::cerr << fmt::format("bench: {}: {}\n", name, why);
    }
    if (mine.empty() || (code != kExitOk && code != kExitValidation)) {
      // Whatever the process finished stays; the rest of its points are reported as not run.
      for (const auto& [w, h] : o.sizes)
        for (const auto& mode : o.modes)
          for (uint64_t n : o.lightCounts) {
            bool have = std::any_of(mine.begin(), mine.end(), [&](const Point& p) {
              return p.mode == mode && p.width == w && p.height == h && p.lights == n;
            });
            if (have) continue;
            Point p;
            p.technique = name;
            p.mode = mode;
            p.width = w;
            p.height = h;
            p.lights = n;
            p.status = "not run: " + why;
            mine.push_back(p);
          }
    }
    points.insert(points.end(), mine.begin(), mine.end());
    if (header.is_null()) header = {{"device", nlohmann::json::object()}, {"scene", ""}};
    header["processes"] = "one bench process per technique";
    writeBenchFiles(o, outPaths, header, points);
  }
  printTable(header, points);
  std::cout << "wrote " << outDir << "/bench.json, bench.csv and chart-*.svg (per technique: " << outDir
            << "/per-technique/)\n";
  return result;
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
  cmd->add_flag("--single-process", o.singleProcess,
                "run every technique in this process (default: one bench process per technique, results merged)");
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
  const std::vector<std::string> outPaths = benchOutputPaths(o);
  {
    core::OutputSet check("--out-dir", inputFiles(o.scene));
    for (const std::string& path : outPaths) check.check(path);
  }
  if (!o.singleProcess && techniques.size() > 1) return runPerTechnique(o, outPaths);
  SceneOptions sceneOptions = o.scene;
  sceneOptions.procedural.count = 0;
  LoadedScene loaded = loadScene(sceneOptions);
  Engine engine = openEngine(o.scene);
  const DeviceInfo& dev = engine.device();
  std::cerr << fmt::format("device: {} ({}, {}, Vulkan {})\n", dev.name, dev.type, dev.driver, dev.apiVersion);
  // 'fixed' keeps --radius where it is given (a user's own light size), else the coverage's radius.
  const bool radiusGiven = std::find(o.scene.proceduralOptionsGiven.begin(), o.scene.proceduralOptionsGiven.end(),
                                     "--radius") != o.scene.proceduralOptionsGiven.end();
  const float fixedRadius = radiusGiven && o.scene.procedural.radius > 0.0f
                                ? o.scene.procedural.radius
                                : radiusForCoverage(coverage, referenceLights, loaded.scene.bounds);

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
  nlohmann::json header = {
      {"device", {{"name", dev.name}, {"type", dev.type}, {"driver", dev.driver}, {"vulkan", dev.apiVersion},
                  {"clock", dev.gpuTimestamps ? "GPU timestamps" : "wall clock around fences"}}},
      {"scene", loaded.scene.name}, {"frames", frames}, {"warmup", warmup}, {"fixedRadius", fixedRadius},
      {"coverage", coverage}, {"computeEvaluationsPerSecond", evalRate}};
  auto writeResults = [&]() { writeBenchFiles(o, outPaths, header, points); };
  writeResults();  // an empty sweep: a folder that cannot be written fails before the work
  // The exact count of a point (mode, size, count, radius): the same surfaces and lights for every
  // technique, so counted once, on deferred's frame at the light-count view's time (untimed).
  std::map<std::string, LightCountStats> exactCounts;
  auto exactCount = [&](Point& p, const LightSet& lights) {
    const double tests = double(p.width) * p.height * double(p.lights);
    const double seconds = tests / evalRate;
    if (seconds > kMaxExactCountSeconds) {
      p.exactStatus = fmt::format("skipped: {:.3g} pixel-light tests, about {:.0f} s at the device's rate (> {:.0f} s)",
                                  tests, seconds, kMaxExactCountSeconds);
      return;
    }
    const std::string key = fmt::format("{}/{}x{}/{}/{}", p.mode, p.width, p.height, p.lights, p.radius);
    auto it = exactCounts.find(key);
    if (it == exactCounts.end()) {
      try {
        RendererOptions eo;
        eo.technique = Technique::Deferred;
        eo.width = p.width;
        eo.height = p.height;
        eo.maxLights = p.lights;
        auto counter = engine.createRenderer(loaded.scene, eo);
        counter->renderFrame(loaded.camera, lights, double(warmup) / 60.0);
        it = exactCounts.emplace(key, counter->countLightsInRange()).first;
      } catch (const Error& e) {
        p.exactStatus = std::string("failed: ") + e.what();
        return;
      }
    }
    p.exactStatus = "ok";
    p.exactPairs = double(it->second.total);
    p.exactLightsPerPixel = it->second.mean;
    p.exactMaxLightsPerPixel = it->second.max;
    p.exactIdealLightingMs = p.exactPairs / evalRate * 1e3;
    p.listEfficiency = p.listPairs > 0 ? p.exactPairs / p.listPairs : 0.0;
  };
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
          p.evaluationsPerSecond = evalRate;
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
            p.listPairs = p.meanLightsPerPixel * double(w) * h;
            exactCount(p, lights);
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
  printTable(header, points);
  std::cout << "wrote " << outDir << "/bench.json, bench.csv and chart-*.svg\n";
  return reportValidation(engine) ? kExitValidation : kExitOk;
}

}  // namespace unilight::cli
