// Pieces the CLI's subcommands share: strict parsing of user values, exit codes, the scene and
// light options, and the timing summary.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/output_file.h"
#include "unilight/unilight.h"

namespace unilight::cli {

// Exit codes: 0 success, 1 a runtime failure (Vulkan), 2 bad input (a value, a file, a request
// that does not fit the device), 3 validation-layer messages were reported.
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

uint64_t parseCount(const std::string& option, const std::string& text, uint64_t max);
void parseSize(const std::string& text, uint32_t* width, uint32_t* height);
float parseFloat(const std::string& option, const std::string& text);
Camera parseCamera(const std::string& text);

// Options that select a scene, its lights and the device, shared by render and bench.
struct SceneOptions {
  std::string scenePath;        // empty: the built-in courtyard
  std::string lightsFile;
  std::string lightsText = "64";
  std::string radiusText = "0";
  std::string intensityText = "0";
  std::string attenuationText = "0,1,0";
  std::string cameraText;
  uint32_t seed = 1;
  bool staticLights = false;
  std::string device;
  bool validation = false;
  bool verbose = false;
};
void addSceneOptions(CLI::App& cmd, SceneOptions& o);

// The files a run reads, which no output may be: --scene and --lights-file.
std::vector<std::string> inputFiles(const SceneOptions& o);

struct LoadedScene {
  Scene scene;
  LightSet lights;
  Camera camera;
};
LoadedScene loadScene(const SceneOptions& o);
// Lights for a scene: the procedural set of --lights/--seed/--radius, or the file's.
LightSet makeLights(const SceneOptions& o, const Scene& scene, uint64_t count);

struct Summary {
  double median = 0, min = 0, max = 0;
};
Summary summarize(std::vector<double> values);

// Writes files[i] to paths[i] through `outputs`, all or none; a failure is a RuntimeFailure
// naming the file.
void writeOutputs(core::OutputSet& outputs, const std::vector<std::string>& paths,
                  const std::vector<std::vector<uint8_t>>& files);

int runCompare(const std::string& a, const std::string& b, int tolerance, const std::string& diffPath);

// Prints validation messages; returns true if there were any.
bool reportValidation(const Engine& engine);

}  // namespace unilight::cli
