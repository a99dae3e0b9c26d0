#include "cli_common.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <regex>

#include <fmt/format.h>

#include "core/loaders/loader_util.h"

#if __has_include("unilight/loaders.h")
#include "unilight/loaders.h"
#define UNILIGHT_HAVE_LOADERS 1
#endif

namespace unilight::cli {

int exitCodeFor(const Error& e) { return e.kind() == ErrorKind::Vulkan ? kExitFailure : kExitBadInput; }

uint64_t parseCount(const std::string& option, const std::string& text, uint64_t max) {
  static const std::regex digits("[0-9]+");
  if (!std::regex_match(text, digits))
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("{} {}: expected a whole number from 0 to {}", option, text, max));
  errno = 0;
  unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v > max)
    throw Error(ErrorKind::InvalidArgument, fmt::format("{} {}: at most {} is supported", option, text, max));
  return v;
}

void parseSize(const std::string& text, uint32_t* width, uint32_t* height) {
  static const std::regex size("([0-9]{1,9})x([0-9]{1,9})");
  std::smatch m;
  if (!std::regex_match(text, m, size))
    throw Error(ErrorKind::InvalidArgument, fmt::format("--size {}: expected WIDTHxHEIGHT, e.g. 1280x720", text));
  uint64_t w = std::stoull(m[1]), h = std::stoull(m[2]);
  if (w < 1 || h < 1 || w > 16384 || h > 16384)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("--size {}: each side must be from 1 to 16384 pixels", text));
  *width = uint32_t(w);
  *height = uint32_t(h);
}

float parseFloat(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  float v = std::strtof(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    throw Error(ErrorKind::InvalidArgument, fmt::format("{} {}: expected a finite number", option, text));
  return v;
}

namespace {
glm::vec3 parseVec3(const std::string& option, const std::string& text) {
  glm::vec3 v;
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos))
      throw Error(ErrorKind::InvalidArgument, fmt::format("{} {}: expected x,y,z", option, text));
    v[i] = parseFloat(option, text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    start = comma + 1;
  }
  return v;
}
}  // namespace

Camera parseCamera(const std::string& text) {
  // x,y,z:tx,ty,tz:fov
  size_t a = text.find(':'), b = text.find(':', a == std::string::npos ? 0 : a + 1);
  if (a == std::string::npos || b == std::string::npos)
    throw Error(ErrorKind::InvalidArgument, fmt::format("--camera {}: expected x,y,z:tx,ty,tz:fov", text));
  Camera c;
  c.position = parseVec3("--camera", text.substr(0, a));
  c.target = parseVec3("--camera", text.substr(a + 1, b - a - 1));
  c.fovYDegrees = parseFloat("--camera", text.substr(b + 1));
  if (!(c.fovYDegrees > 0.5f && c.fovYDegrees < 179.0f))
    throw Error(ErrorKind::InvalidArgument, fmt::format("--camera {}: fov must be in (0.5, 179) degrees", text));
  return c;
}

void addSceneOptions(CLI::App& cmd, SceneOptions& o) {
  cmd.add_option("--scene", o.scenePath, "glTF 2.0 scene (.gltf or .glb); default: the built-in courtyard");
  cmd.add_option("--lights", o.lightsText, "number of procedural point lights (0 .. 1048576)")->default_str("64");
  cmd.add_option("--lights-file", o.lightsFile, "JSON light set (docs/lights-file.md) instead of procedural lights");
  cmd.add_option("--seed", o.seed, "seed of the procedural lights' placement and colours")->default_str("1");
  cmd.add_option("--radius", o.radiusText, "explicit range of every procedural light in metres (0: derived from attenuation)")
      ->default_str("0");
  cmd.add_option("--intensity", o.intensityText, "intensity of every procedural light (0: chosen from the count)")
      ->default_str("0");
  cmd.add_option("--attenuation", o.attenuationText, "A0,A1,A2 of att = 1/(A0 + A1 d + A2 d^2)")->default_str("0,1,0");
  cmd.add_flag("--static-lights", o.staticLights, "do not animate the procedural lights");
  cmd.add_option("--camera", o.cameraText, "camera as x,y,z:tx,ty,tz:fov (default: the scene's own or one framing it)");
  cmd.add_option("--device", o.device, "Vulkan device: index or part of the name (see 'unilight devices')");
  cmd.add_flag("--validation", o.validation, "enable the Khronos validation layer; any message fails the run (exit 3)");
  cmd.add_flag("-v,--verbose", o.verbose, "print memory use and per-pass details");
}

LightSet makeLights(const SceneOptions& o, const Scene& scene, uint64_t count) {
  if (!o.lightsFile.empty()) {
#ifdef UNILIGHT_HAVE_LOADERS
    return loadLightsFile(o.lightsFile);
#else
    throw Error(ErrorKind::Unsupported, "--lights-file: this build has no light-file loader");
#endif
  }
  ProceduralLightOptions p;
  p.count = count;
  p.seed = o.seed;
  p.radius = parseFloat("--radius", o.radiusText);
  if (p.radius < 0.0f) throw Error(ErrorKind::InvalidArgument, fmt::format("--radius {}: must be >= 0", o.radiusText));
  p.intensity = parseFloat("--intensity", o.intensityText);
  if (p.intensity < 0.0f)
    throw Error(ErrorKind::InvalidArgument, fmt::format("--intensity {}: must be >= 0", o.intensityText));
  p.attenuation = parseVec3("--attenuation", o.attenuationText);
  if (p.attenuation.x < 0 || p.attenuation.y < 0 || p.attenuation.z < 0 ||
      (p.attenuation.x == 0 && p.attenuation.y == 0 && p.attenuation.z == 0))
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("--attenuation {}: A0, A1, A2 must be >= 0 and not all 0", o.attenuationText));
  p.animate = !o.staticLights;
  LightSet lights = LightSet::procedural(p, scene.bounds.min, scene.bounds.max);
  for (const PointLight& l : scene.lights.lights()) lights.add(l);
  return lights;
}

std::vector<std::string> inputFiles(const SceneOptions& o) {
  std::vector<std::string> files;
  for (const std::string& f : {o.scenePath, o.lightsFile})
    if (!f.empty()) files.push_back(f);
  return files;
}

void writeOutputs(core::OutputSet& outputs, const std::vector<std::string>& paths,
                  const std::vector<std::vector<uint8_t>>& files) {
  try {
    outputs.createMissingFolders(true);
    for (size_t i = 0; i < paths.size(); ++i) outputs.add(paths[i], files[i]);
    outputs.commit();
  } catch (const Error& e) {
    throw RuntimeFailure(e.what());
  }
}

LoadedScene loadScene(const SceneOptions& o) {
  LoadedScene s;
  if (o.scenePath.empty()) {
    s.scene = makeCourtyardScene();
  } else {
#ifdef UNILIGHT_HAVE_LOADERS
    std::vector<std::string> warnings;
    GltfLoadOptions lo;
    lo.warnings = &warnings;
    s.scene = loadGltfScene(o.scenePath, lo);
    for (const auto& w : warnings) std::cerr << "warning: " << loaders::printableText(w) << "\n";
#else
    throw Error(ErrorKind::Unsupported, "--scene: this build has no glTF loader");
#endif
  }
  uint64_t count = parseCount("--lights", o.lightsText, kMaxLights);
  s.lights = makeLights(o, s.scene, count);
  s.camera = !o.cameraText.empty() ? parseCamera(o.cameraText)
             : s.scene.camera     ? *s.scene.camera
                                  : frameBounds(s.scene.bounds);
  return s;
}

Summary summarize(std::vector<double> v) {
  Summary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return s;
}

bool reportValidation(const Engine& engine) {
  auto messages = engine.validationMessages();
  if (!messages.empty())
    std::cerr << "unilight: " << messages.size() << " validation message(s), printed above\n";
  return !messages.empty();
}

}  // namespace unilight::cli
