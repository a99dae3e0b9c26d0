// Pieces the CLI's subcommands share: strict parsing of user values into typed options, exit
// codes, the scene and light options, outputs, and the timing summary.
//
// Every option is parsed once, while CLI11 reads the command line, into the type its users need
// (uint64_t, float, glm::vec3, Camera, ViewMode); a bad value throws Error(InvalidArgument)
// naming the option and the value, and nothing downstream parses text again.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/output_file.h"
#include "unilight/unilight.h"

namespace unilight::cli {

// Exit codes: 0 success, 1 a runtime failure (Vulkan, a write that fails, a missing validation
// layer), 2 bad input (a value, a file, a request that does not fit the device), 3 validation-layer
// messages were reported.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitValidation = 3;

int exitCodeFor(const Error& e);

// A failure after the input was accepted, whatever the library's error kind: a write that fails
// (full disk, unwritable folder), a validation layer that is not installed. Exit 1.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- values ------------------------------------------------------------------------------------

uint64_t parseCount(const std::string& option, const std::string& text, uint64_t max);
std::pair<uint32_t, uint32_t> parseSize(const std::string& option, const std::string& text);
// A finite float; "1e-40" (below float's normal range) and "1e39" are refused as such.
float parseFloat(const std::string& option, const std::string& text);
float parseNonNegative(const std::string& option, const std::string& text);  // >= 0
float parsePositive(const std::string& option, const std::string& text);     // > 0
glm::vec3 parseVec3(const std::string& option, const std::string& text);
Camera parseCamera(const std::string& option, const std::string& text);
std::vector<std::string> splitList(const std::string& text);

// --exposure: "auto" (the GPU's log-average luminance, key 0.18), "auto+1ev" / "auto-0.5ev"
// (auto with a compensation), "1.5ev" / "-2ev" (2^EV), or a plain multiplier "2.5" (> 0).
struct ExposureSetting {
  bool autoExposure = false;
  float multiplier = 1.0f;  // 2^EV, or the multiplier given; with auto, the compensation
};
ExposureSetting parseExposure(const std::string& option, const std::string& text);
ToneMap parseToneMapOption(const std::string& option, const std::string& text);

// The display transform of a run: what was given, else the defaults (README): the built-in
// courtyard keeps the seed's clamp at exposure 1 (its golden images); a glTF scene gets
// auto exposure and Khronos PBR Neutral, so physically lit scenes neither clip nor go black.
struct DisplayOptions {
  std::optional<ToneMap> toneMap;
  std::optional<ExposureSetting> exposure;
};
void addDisplayOptions(CLI::App& cmd, DisplayOptions& o);
void applyDisplayOptions(const DisplayOptions& o, bool builtInScene, RendererOptions& ro);
// "tone map pbr-neutral, exposure auto (key 0.18)", for the banner.
std::string describeDisplay(const RendererOptions& ro);

// Binds a typed option: CLI11 hands the text to parse (which throws Error naming the option).
template <typename T, typename Parse>
CLI::Option* addTyped(CLI::App& cmd, const std::string& names, T& target, Parse parse, const std::string& help,
                      const std::string& defaultText) {
  CLI::Option* option = cmd.add_option_function<std::string>(
      names, [&target, parse](const std::string& text) { target = parse(text); }, help);
  if (!defaultText.empty()) option->default_str(defaultText);
  return option;
}

// ---- the scene and its lights, shared by render and bench ---------------------------------------

struct SceneOptions {
  std::string scenePath;                // empty: the built-in courtyard
  std::string lightsFile;               // the lights instead of the procedural ones
  ProceduralLightOptions procedural;    // count, seed, radius, intensity, attenuation, animate
  std::optional<Camera> camera;         // default: defaultCamera (the scene's own, or one framing it)
  Shading shading = Shading::Auto;      // --shading: pbr for glTF scenes, lambert for the built-in one
  std::string device;
  bool validation = false;
  bool verbose = false;
  // Options that shape the procedural lights, by name, when given on the command line: a
  // lights file cannot be combined with them.
  std::vector<std::string> proceduralOptionsGiven;
};
void addSceneOptions(CLI::App& cmd, SceneOptions& o);

// The files a run reads, which no output may be: --scene and --lights-file.
std::vector<std::string> inputFiles(const SceneOptions& o);

struct LoadedScene {
  Scene scene;
  LightSet lights;
  Camera camera;
  std::string lightsDescription;  // what the lights are, for the banner
};
LoadedScene loadScene(const SceneOptions& o);

// The lights of a run: the file's (--lights-file), or the procedural set of `count` lights of
// `radius` (the rest from o.procedural), and in both cases the scene's own lights after them.
LightSet makeLights(const SceneOptions& o, const Scene& scene, uint64_t count, float radius);
// The procedural lights a run generates: --lights (default 64), except that a scene with lights
// of its own gets none unless --lights is given.
uint64_t proceduralCount(const SceneOptions& o, const Scene& scene);
// "64 generated (seed 1, near the surfaces) + 2 from the scene file (64 point, 2 spot)",
// "12 from lights.json (12 point)", ...
std::string describeLights(const SceneOptions& o, const Scene& scene, const LightSet& lights);

// The engine for a run. A missing validation layer, driver or device feature is a runtime
// failure (exit 1), not bad input.
Engine openEngine(const SceneOptions& o);

// ---- outputs -------------------------------------------------------------------------------------

// Writes files[i] to paths[i] through `outputs`, all or none; a failure is a RuntimeFailure
// naming the file.
void writeOutputs(core::OutputSet& outputs, const std::vector<std::string>& paths,
                  const std::vector<std::vector<uint8_t>>& files);

struct Summary {
  double median = 0, min = 0, max = 0;
};
Summary summarize(std::vector<double> values);

struct CompareOptions {
  std::string a, b, diff;
  int tolerance = 2;
};
void addCompareCommand(CLI::App& app, CompareOptions& o);
int runCompare(const CompareOptions& o);

// Prints validation messages; returns true if there were any.
bool reportValidation(const Engine& engine);

}  // namespace unilight::cli
