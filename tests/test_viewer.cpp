// `unilight view` under Xvfb on the default device (lavapipe in CI), with validation on: its
// screenshots match `unilight render` of the same state, a scripted run goes through every
// technique, light counts, the heat map, two resizes and a minimize, memory stays flat over
// 10,000 frames, and bad input or no display are clear errors.
#include <signal.h>

#include <cstdio>
#include <map>
#include <regex>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb_image.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"

#ifndef UNILIGHT_VIEWER_SCRIPTS
#error "UNILIGHT_VIEWER_SCRIPTS must name tests/viewer"
#endif

namespace unilight::test {
namespace {

// A private X server for one test: Xvfb picks a free display and writes its number to a pipe.
class Xvfb {
 public:
  Xvfb() {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(fds[0]);
      int devnull = ::open("/dev/null", O_WRONLY);
      ::dup2(devnull, 1);
      ::dup2(devnull, 2);
      std::string fd = std::to_string(fds[1]);
      ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp",
               "-noreset", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    std::string number;
    char c;
    while (::read(fds[0], &c, 1) == 1 && c != '\n') number += c;
    ::close(fds[0]);
    if (number.empty()) throw std::runtime_error("Xvfb did not start (Debian: xvfb; make deps installs it)");
    display_ = ":" + number;
  }
  ~Xvfb() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

// Runs the CLI with DISPLAY set, in `dir` (where scripts' relative screenshot paths land).
CliResult runIn(const fs::path& dir, const std::string& display, const std::vector<std::string>& args) {
  const fs::path before = fs::current_path();
  fs::current_path(dir);
  ::setenv("DISPLAY", display.c_str(), 1);
  CliResult r = runCli(args);
  fs::current_path(before);
  return r;
}

struct Png {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

Png loadPng(const fs::path& path) {
  Png png;
  int channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &png.width, &png.height, &channels, 4);
  if (!data) throw std::runtime_error("cannot decode " + path.string());
  png.rgba.assign(data, data + size_t(png.width) * png.height * 4);
  stbi_image_free(data);
  return png;
}

// The largest channel difference of two same-sized images, or 256 when the sizes differ. With
// skipLegend, the bottom-left corner where readback() draws the light-count legend on the host is
// left out: the display image the viewer shows has no legend (the viewer draws its own in the UI).
int maxDifference(const Png& a, const Png& b, bool skipLegend = false) {
  if (a.width != b.width || a.height != b.height) return 256;
  const int scale = std::max(1, a.height / 180);
  const int legendW = a.width / 3 + 16 * scale + 16, legendTop = a.height - 20 * scale;
  int worst = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (skipLegend && x < legendW && y >= legendTop) continue;
      for (int c = 0; c < 4; ++c) {
        size_t i = (size_t(y) * a.width + x) * 4 + c;
        worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
      }
    }
  return worst;
}

void expectClean(const CliResult& r, const std::string& what) {
  EXPECT_EQ(r.exitCode, 0) << what << "\nstdout:\n" << r.out << "\nstderr:\n" << r.err;
  EXPECT_EQ(r.err.find("validation:"), std::string::npos) << what << ": validation messages\n" << r.err;
  EXPECT_EQ(r.err.find("error"), std::string::npos) << what << ": errors\n" << r.err;
}

// "wrote PATH (unilight render ARGS)" lines of the viewer: path -> the state it says it showed.
std::map<std::string, std::string> screenshotsWritten(const std::string& out) {
  std::map<std::string, std::string> written;
  static const std::regex line(R"(wrote (\S+) \(unilight render (.*)\))");
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_match(l, m, line)) written[m[1]] = m[2];
  }
  return written;
}

std::string cameraOf(const std::string& renderArgs) {
  std::smatch m;
  static const std::regex camera(R"((--camera=\S+))");
  return std::regex_search(renderArgs, m, camera) ? m[1].str() : std::string();
}

class Viewer : public ::testing::Test {
 protected:
  Xvfb x;
  ScratchDir dir;
};

// The issue's own check: the viewer's presented frame is render's image.
TEST_F(Viewer, MatchesRender) {
  const std::vector<std::string> scene = {"--technique", "deferred", "--lights", "300", "--seed", "5",
                                          "--size", "480x270", "--static-lights", "--validation"};
  std::vector<std::string> view = {"view", "--frames", "40", "--screenshot", (dir / "S.png").string()};
  view.insert(view.end(), scene.begin(), scene.end());
  expectClean(runIn(dir.path(), x.display(), view), "view");
  // Static lights: every frame is the same image, so render needs only 2 of the viewer's 40.
  std::vector<std::string> render = {"render", "--frames", "2", "--out", (dir / "R.png").string()};
  render.insert(render.end(), scene.begin(), scene.end());
  expectClean(runCli(render), "render");
  ASSERT_TRUE(fs::exists(dir / "S.png"));
  EXPECT_LE(maxDifference(loadPng(dir / "S.png"), loadPng(dir / "R.png")), 2);
}

// tests/viewer/whole_ui.json: every technique, 1 and 100,000 lights, the heat map, two resizes, a
// minimize, a vsync toggle, a mouse orbit, a zoom, a step of flight and two shading models. Every screenshot is rendered again headless from the state
// the script asked for (its expect_render) at the camera the viewer reports, and must match.
TEST_F(Viewer, ScriptedRunMatchesRenderAtEveryStep) {
  const fs::path scriptPath = fs::path(UNILIGHT_VIEWER_SCRIPTS) / "whole_ui.json";
  const std::vector<std::string> common = {"--seed", "3", "--radius", "1", "--static-lights", "--validation"};
  std::vector<std::string> view = {"view",   "--script", scriptPath.string(), "--frames", "49", "--size",
                                   "192x108", "--technique", "vertex", "--lights", "64"};
  view.insert(view.end(), common.begin(), common.end());
  const CliResult r = runIn(dir.path(), x.display(), view);
  expectClean(r, "view --script");
  // Frames 38..41 are minimized: nothing is drawn or presented while the window has no pixels.
  EXPECT_NE(r.out.find("view: 45 frames presented"), std::string::npos) << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"((\d+) swapchain recreations)"))) << r.out;
  EXPECT_GE(std::stoi(m[1]), 3) << "two resizes and a vsync toggle";

  const std::map<std::string, std::string> written = screenshotsWritten(r.out);
  std::ifstream in(scriptPath);
  const nlohmann::json script = nlohmann::json::parse(in);
  int checked = 0;
  for (const auto& event : script) {
    if (!event.contains("screenshot")) continue;
    const std::string name = event["screenshot"];
    SCOPED_TRACE(name);
    auto it = written.find(name);
    ASSERT_NE(it, written.end()) << "the viewer did not write " << name << "\n" << r.out;
    const std::string camera = cameraOf(it->second);
    ASSERT_FALSE(camera.empty()) << it->second;
    EXPECT_NE(camera, "--camera=-15,3.4,17.5:3,1.6,-4:60") << "the scripted orbit and zoom did not move the camera";

    std::vector<std::string> render = {"render", "--frames", "1", "--out", (dir / ("render-" + name)).string()};
    bool lightCountView = false;
    for (const auto& arg : event["expect_render"]) {
      std::string a = arg;
      lightCountView |= a == "light-count";
      render.push_back(a == "$CAMERA" ? camera : a);
      // The viewer's own account of its state must name what the script asked for.
      if (a.rfind("--", 0) != 0 && a != "$CAMERA" && render.size() >= 2) {
        EXPECT_NE(it->second.find(render[render.size() - 2] + " " + a), std::string::npos)
            << "viewer state: " << it->second;
      }
    }
    render.insert(render.end(), common.begin(), common.end());
    expectClean(runCli(render), "render for " + name);
    EXPECT_LE(maxDifference(loadPng(dir / name), loadPng(dir / ("render-" + name)), lightCountView), 2);
    ++checked;
  }
  EXPECT_EQ(checked, 17);
}

// No growth over 10,000 frames: resident memory (the viewer, ImGui, the driver) and the renderer's
// device memory at frame 2,000 and at frame 10,000. Without validation, whose object tracking
// would slow 10,000 frames past the test's budget.
TEST_F(Viewer, MemoryStaysFlatOver10000Frames) {
  const CliResult r = runIn(dir.path(), x.display(),
                            {"view", "--technique", "vertex", "--lights", "4", "--size", "64x48", "--static-lights",
                             "--vsync", "off", "--frames", "10000", "--memory-report", "2000"});
  expectClean(r, "view --frames 10000");
  // Leaks show in the heap's bytes in use (malloc's own count) and in device memory. The resident
  // size is held loosely: under load glibc's arenas grow in steps of about 2 MiB that are no leak
  // (seen: 2.2 to 5.0 MiB over these 8,000 frames on 2 busy cores), while a leak of 1 KiB a frame
  // adds 8 MiB to the heap.
  struct Sample {
    double resident, heap, device;
  };
  std::map<int, Sample> samples;
  static const std::regex line(
      R"(memory at frame (\d+): resident ([0-9.]+) MiB, heap in use ([0-9.]+) MiB, renderer device memory ([0-9.]+) MiB)");
  for (std::sregex_iterator it(r.out.begin(), r.out.end(), line), end; it != end; ++it)
    samples[std::stoi((*it)[1])] = {std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4])};
  ASSERT_TRUE(samples.count(2000) && samples.count(10000)) << r.out;
  EXPECT_LE(samples[10000].heap - samples[2000].heap, 1.0) << "heap in use grew (MiB)\n" << r.out;
  EXPECT_LE(samples[10000].resident - samples[2000].resident, 16.0) << "resident MiB grew\n" << r.out;
  EXPECT_EQ(samples[10000].device, samples[2000].device) << "device memory changed\n" << r.out;
}

TEST_F(Viewer, CloseEscapeAndKeys) {
  writeFile(dir / "close.json", R"([{"frame": 2, "close": true}])");
  CliResult r = runIn(dir.path(), x.display(),
                      {"view", "--size", "64x48", "--lights", "4", "--technique", "vertex", "--script", "close.json"});
  expectClean(r, "close event");
  EXPECT_NE(r.out.find("view: 2 frames presented"), std::string::npos) << r.out;
  // C prints the camera, P writes a screenshot into the working directory, Escape closes.
  writeFile(dir / "keys.json", R"([{"frame": 0, "key": "C"}, {"frame": 0, "key": "P"}, {"frame": 1, "key": "ESCAPE"}])");
  r = runIn(dir.path(), x.display(),
            {"view", "--size", "64x48", "--lights", "4", "--technique", "vertex", "--script", "keys.json"});
  expectClean(r, "keys");
  EXPECT_NE(r.out.find("view: 1 frames presented"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("camera: --camera=-15,3.4,17.5:3,1.6,-4:60"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(dir / "unilight-view-0001.png")) << r.out;
  EXPECT_EQ(loadPng(dir / "unilight-view-0001.png").width, 64);
}

// A frame the renderer refuses leaves the viewer running: the window shows why over a grey screen
// (llvmpipe shades at most 50,000 lights in one loop, so 60,000 brute-force lights are refused on
// CPU devices), the scene comes back once the count is lowered, and the scripted run still ends
// with exit 2 naming the refusal.
TEST_F(Viewer, ARefusedFrameKeepsTheViewerRunning) {
  if (runCli({"devices"}).out.find("llvmpipe") == std::string::npos)
    GTEST_SKIP() << "the refusal is llvmpipe's loop budget; the default device is not llvmpipe";
  writeFile(dir / "refused.json", R"([
    {"frame": 1, "set": {"lights": 60000}},
    {"frame": 3, "screenshot": "refused-ui.png", "ui": true},
    {"frame": 4, "set": {"lights": 4}},
    {"frame": 6, "screenshot": "back.png"},
    {"frame": 7, "close": true}])");
  const std::vector<std::string> scene = {"--technique", "unified", "--seed", "5", "--size", "160x120",
                                          "--static-lights", "--validation"};
  std::vector<std::string> view = {"view", "--lights", "4", "--script", "refused.json"};
  view.insert(view.end(), scene.begin(), scene.end());
  const CliResult r = runIn(dir.path(), x.display(), view);
  EXPECT_EQ(r.exitCode, 2) << r.out << "\n" << r.err;
  EXPECT_NE(r.err.find("frame refused: 'unified' loops over every light, and this frame has 60000 lights"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(the script ran on to its end)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("validation:"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("view: 7 frames presented"), std::string::npos) << r.out;
  // What the user saw while refused: the UI over grey, not a stale or cut frame of the scene.
  ASSERT_TRUE(fs::exists(dir / "refused-ui.png")) << r.out;
  const Png refused = loadPng(dir / "refused-ui.png");
  const size_t corner = (size_t(refused.height - 1) * refused.width + refused.width - 1) * 4;
  EXPECT_EQ(int(refused.rgba[corner]), 13);
  EXPECT_EQ(int(refused.rgba[corner + 1]), 13);
  EXPECT_EQ(int(refused.rgba[corner + 2]), 13);
  // Back to 4 lights: the scene is the one render draws.
  ASSERT_TRUE(fs::exists(dir / "back.png")) << r.out;
  std::vector<std::string> render = {"render", "--lights", "4", "--frames", "1", "--out", (dir / "R.png").string()};
  render.insert(render.end(), scene.begin(), scene.end());
  expectClean(runCli(render), "render");
  EXPECT_LE(maxDifference(loadPng(dir / "back.png"), loadPng(dir / "R.png")), 2);
}

// Bad input is exit 2 with a message naming it, before any window opens; no display is exit 1.
TEST_F(Viewer, BadInputIsExit2NamingIt) {
  struct Case {
    std::string script;  // empty: no script
    std::vector<std::string> args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"", {"--technique", "fastest"}, "--technique fastest"},
      {"", {"--vsync", "maybe"}, "--vsync maybe"},
      {"", {"--frames", "0"}, "--frames 0"},
      {"", {"--screenshot-ui"}, "--screenshot-ui"},
      {"", {"--device", "no-such-gpu"}, "--device no-such-gpu: no such device"},
      {"", {"--script", "missing.json"}, "missing.json"},
      {"[{\"frame\": 1}", {}, "not valid JSON"},
      {"[{\"frame\": 1, \"jump\": true}]", {}, "event 0 \"jump\""},
      {"[{\"frame\": 1, \"key\": \"NOPE\"}]", {}, "unknown key 'NOPE'"},
      {"[{\"frame\": 1, \"set\": {\"lights\": 2000000}}]", {}, "\"lights\""},
      {"[{\"frame\": 1, \"set\": {\"technique\": \"fast\"}}]", {}, "unknown technique 'fast'"},
      {"[{\"frame\": 1, \"set\": {\"shading\": \"glossy\"}}]", {}, "'glossy': expected lambert, blinn-phong, pbr or auto"},
      {"[{\"frame\": 0, \"resize\": [0, 10]}]", {}, "\"resize\""},
      {"[{\"frame\": 0, \"key\": \"F\", \"close\": true}]", {}, "exactly one action"},
      // Checked when it runs: the viewer is up, the scene does not load, the run ends with exit 2.
      {"[{\"frame\": 1, \"set\": {\"open\": \"no-such-scene.gltf\"}}]", {"--technique", "vertex", "--lights", "4"},
       "open no-such-scene.gltf"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"view", "--size", "64x48"};
    if (!c.script.empty()) {
      writeFile(dir / "bad.json", c.script);
      args.insert(args.end(), {"--script", "bad.json"});
    }
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CliResult r = runIn(dir.path(), x.display(), args);
    EXPECT_EQ(r.exitCode, 2) << c.expected << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
  ::unsetenv("DISPLAY");
  const CliResult r = runCli({"view", "--size", "64x48", "--frames", "1"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace unilight::test
