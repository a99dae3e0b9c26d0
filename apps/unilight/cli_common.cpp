#include "cli_common.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "core/loaders/loader_util.h"

#if __has_include("unilight/loaders.h")
#include "unilight/loaders.h"
#define UNILIGHT_HAVE_LOADERS 1
#endif

namespace unilight::cli {

int exitCodeFor(const Error& e) { return e.kind() == ErrorKind::Vulkan ? kExitFailure : kExitBadInput; }

namespace {
Error badValue(const std::string& option, const std::string& text, const std::string& what) {
  return Error(ErrorKind::InvalidArgument, fmt::format("{} {}: {}", option, text, what));
}
}  // namespace

uint64_t parseCount(const std::string& option, const std::string& text, uint64_t max) {
  static const std::regex digits("[0-9]+");
  if (!std::regex_match(text, digits)) throw badValue(option, text, fmt::format("expected a whole number from 0 to {}", max));
  errno = 0;
  unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v > max) throw badValue(option, text, fmt::format("at most {} is supported", max));
  return v;
}

std::pair<uint32_t, uint32_t> parseSize(const std::string& option, const std::string& text) {
  static const std::regex size("([0-9]{1,9})x([0-9]{1,9})");
  std::smatch m;
  if (!std::regex_match(text, m, size)) throw badValue(option, text, "expected WIDTHxHEIGHT, e.g. 1280x720");
  uint64_t w = std::stoull(m[1]), h = std::stoull(m[2]);
  if (w < 1 || h < 1 || w > 16384 || h > 16384) throw badValue(option, text, "each side must be from 1 to 16384 pixels");
  return {uint32_t(w), uint32_t(h)};
}

namespace {
// Why text is not a usable float (an empty string if it is); the value goes to *out.
std::string floatProblem(const std::string& text, float* out) {
  char* end = nullptr;
  errno = 0;
  *out = std::strtof(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return "expected a number";
  if (errno == ERANGE) {  // strtof's overflow is infinite, its underflow denormal or 0
    if (std::fabs(*out) < 1.0f)
      return fmt::format("too close to 0 for a float (the smallest normal float is {:g})",
                         std::numeric_limits<float>::min());
    return fmt::format("too large for a float (at most {:g})", std::numeric_limits<float>::max());
  }
  if (!std::isfinite(*out)) return "must be finite";
  return {};
}
}  // namespace

float parseFloat(const std::string& option, const std::string& text) {
  float v = 0.0f;
  std::string problem = floatProblem(text, &v);
  if (!problem.empty()) throw badValue(option, text, problem);
  return v;
}

float parseNonNegative(const std::string& option, const std::string& text) {
  float v = parseFloat(option, text);
  if (v < 0.0f) throw badValue(option, text, "must be >= 0");
  return v;
}

float parsePositive(const std::string& option, const std::string& text) {
  float v = parseFloat(option, text);
  if (!(v > 0.0f)) throw badValue(option, text, "must be > 0");
  return v;
}

glm::vec3 parseVec3(const std::string& option, const std::string& text) {
  glm::vec3 v;
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos)) throw badValue(option, text, "expected x,y,z");
    std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    std::string problem = floatProblem(part, &v[i]);
    if (!problem.empty()) throw badValue(option, text, fmt::format("component {} ({}): {}", i + 1, part, problem));
    start = comma + 1;
  }
  return v;
}

Camera parseCamera(const std::string& option, const std::string& text) {
  // x,y,z:tx,ty,tz:fov
  size_t a = text.find(':'), b = text.find(':', a == std::string::npos ? 0 : a + 1);
  if (a == std::string::npos || b == std::string::npos) throw badValue(option, text, "expected x,y,z:tx,ty,tz:fov");
  Camera c;
  c.position = parseVec3(option, text.substr(0, a));
  c.target = parseVec3(option, text.substr(a + 1, b - a - 1));
  c.fovYDegrees = parseFloat(option, text.substr(b + 1));
  if (!(c.fovYDegrees > 0.5f && c.fovYDegrees < 179.0f)) throw badValue(option, text, "fov must be in (0.5, 179) degrees");
  return c;
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

ExposureSetting parseExposure(const std::string& option, const std::string& text) {
  static const std::regex autoForm("auto(?:([+-][0-9.]+)ev)?", std::regex::icase);
  static const std::regex evForm("([+-]?[0-9.]+)ev", std::regex::icase);
  const std::string expected = "expected auto, auto+EVev, EVev (e.g. 1.5ev) or a multiplier > 0";
  std::smatch m;
  ExposureSetting e;
  auto ev = [&](const std::string& evText) {
    float v = 0.0f;
    if (!floatProblem(evText, &v).empty() || std::fabs(v) > 64.0f)
      throw badValue(option, text, "the EV must be a number from -64 to 64");
    return std::exp2(v);
  };
  if (std::regex_match(text, m, autoForm)) {
    e.autoExposure = true;
    if (m[1].matched) e.multiplier = ev(m[1]);
  } else if (std::regex_match(text, m, evForm)) {
    e.multiplier = ev(m[1]);
  } else {
    float v = 0.0f;
    std::string problem = floatProblem(text, &v);
    if (problem == "expected a number") throw badValue(option, text, expected);
    if (!problem.empty()) throw badValue(option, text, problem);
    if (!(v > 0.0f)) throw badValue(option, text, "must be > 0 (or auto, or EVev)");
    e.multiplier = v;
  }
  return e;
}

ToneMap parseToneMapOption(const std::string& option, const std::string& text) {
  if (auto t = parseToneMap(text)) return *t;
  throw badValue(option, text, "expected none, aces, pbr-neutral or agx");
}

void addDisplayOptions(CLI::App& cmd, DisplayOptions& o) {
  addTyped(cmd, "--tonemap", o.toneMap, [](const std::string& t) { return parseToneMapOption("--tonemap", t); },
           "tone curve: none (clamp) | aces (Narkowicz 2015) | pbr-neutral (Khronos 2024) | agx (Sobotka, "
           "as Blender 4); default: none for the built-in courtyard, pbr-neutral for --scene",
           "");
  addTyped(cmd, "--exposure", o.exposure, [](const std::string& t) { return parseExposure("--exposure", t); },
           "exposure: auto (log-average luminance on the GPU, key 0.18), auto+1ev, 1.5ev, or a multiplier; "
           "default: 1 for the built-in courtyard, auto for --scene",
           "");
}

void applyDisplayOptions(const DisplayOptions& o, bool builtInScene, RendererOptions& ro) {
  ro.toneMap = o.toneMap ? *o.toneMap : builtInScene ? ToneMap::None : ToneMap::PbrNeutral;
  ExposureSetting e = o.exposure ? *o.exposure : ExposureSetting{!builtInScene, 1.0f};
  ro.autoExposure = e.autoExposure;
  ro.exposure = e.multiplier;
}

std::string describeDisplay(const RendererOptions& ro) {
  std::string exposure = ro.autoExposure ? fmt::format("auto (key {:g})", ro.exposureKey) : fmt::format("{:g}", ro.exposure);
  if (ro.autoExposure && ro.exposure != 1.0f) exposure += fmt::format(" x {:g}", ro.exposure);
  return fmt::format("tone map {}, exposure {}", toneMapName(ro.toneMap), exposure);
}

void addSceneOptions(CLI::App& cmd, SceneOptions& o) {
  ProceduralLightOptions& p = o.procedural;
  auto given = [&o](const char* name) {
    return [&o, name](auto parse) {
      return [&o, name, parse](const std::string& text) {
        o.proceduralOptionsGiven.push_back(name);
        return parse(text);
      };
    };
  };
  cmd.add_option("--scene", o.scenePath, "glTF 2.0 scene (.gltf or .glb); default: the built-in courtyard");
  addTyped(cmd, "--lights", p.count, given("--lights")([](const std::string& t) { return parseCount("--lights", t, kMaxLights); }),
           "number of procedural point lights (0 .. 1048576)", "64");
  cmd.add_option("--lights-file", o.lightsFile,
                 "JSON light set (docs/lights-file.md) instead of procedural lights; the scene's own lights are kept");
  addTyped(cmd, "--seed", p.seed,
           given("--seed")([](const std::string& t) { return uint32_t(parseCount("--seed", t, 0xFFFFFFFFu)); }),
           "seed of the procedural lights' placement and colours", "1");
  addTyped(cmd, "--radius", p.radius, given("--radius")([](const std::string& t) { return parseNonNegative("--radius", t); }),
           "explicit range of every procedural light, in the scene's units (0: derived from attenuation; with --scene and\n"
           "no --intensity or --attenuation: fitted to the scene, README \"Defaults\")", "0");
  addTyped(cmd, "--intensity", p.intensity,
           given("--intensity")([](const std::string& t) { return parseNonNegative("--intensity", t); }),
           "intensity of every procedural light (0: chosen from the count)", "0");
  addTyped(cmd, "--attenuation", p.attenuation, given("--attenuation")([](const std::string& t) {
             glm::vec3 a = parseVec3("--attenuation", t);
             if (a.x < 0 || a.y < 0 || a.z < 0 || (a.x == 0 && a.y == 0 && a.z == 0))
               throw badValue("--attenuation", t, "A0, A1, A2 must be >= 0 and not all 0");
             return a;
           }),
           "A0,A1,A2 of att = 1/(A0 + A1 d + A2 d^2)", "0,1,0");
  cmd.add_flag_callback("--static-lights", [&p] { p.animate = false; },
                        "do not animate the lights (procedural, or the file's motions)");
  addTyped(cmd, "--camera", o.camera, [](const std::string& t) { return parseCamera("--camera", t); },
           "camera as x,y,z:tx,ty,tz:fov (default: the scene's own or one framing it)", "");
  addTyped(cmd, "--shading", o.shading, [](const std::string& t) {
             std::optional<Shading> s = shadingFromName(t);
             if (!s) throw badValue("--shading", t, "expected lambert, blinn-phong, pbr or auto");
             return *s;
           },
           "surface response: lambert | blinn-phong | pbr (auto: pbr for glTF materials, lambert for the built-in "
           "courtyard; blinn-phong with --specular)", "auto");
  cmd.add_option("--device", o.device, "Vulkan device: index or part of the name (see 'unilight devices')");
  cmd.add_flag("--validation", o.validation, "enable the Khronos validation layer; any message fails the run (exit 3)");
  cmd.add_flag("-v,--verbose", o.verbose, "print memory use and per-pass details");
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

LightSet makeLights(const SceneOptions& o, const Scene& scene, uint64_t count, float radius) {
  std::vector<PointLight> lights;
  if (!o.lightsFile.empty()) {
#ifdef UNILIGHT_HAVE_LOADERS
    LightSet file = loadLightsFile(o.lightsFile);
    lights.assign(file.lights().begin(), file.lights().end());
    if (!o.procedural.animate)
      for (PointLight& l : lights) l.motion = {};
#else
    throw Error(ErrorKind::Unsupported, "--lights-file: this build has no light-file loader");
#endif
  } else {
    ProceduralLightOptions p = o.procedural;
    p.count = count;
    p.radius = radius;
    // The built-in courtyard keeps the volume placement its golden images were made with; a
    // glTF scene gets its lights near its surfaces (README, "Defaults").
    LightSet procedural = o.scenePath.empty() ? LightSet::procedural(p, scene.bounds.min, scene.bounds.max)
                                              : placeLightsOnSurfaces(p, scene);
    lights.assign(procedural.lights().begin(), procedural.lights().end());
  }
  lights.insert(lights.end(), scene.lights.lights().begin(), scene.lights.lights().end());
  if (lights.size() > kMaxLights)
    throw Error(ErrorKind::InvalidArgument, fmt::format("{} lights with the scene's own {}; at most {} are supported",
                                                        lights.size(), scene.lights.size(), kMaxLights));
  return LightSet(std::move(lights));
}

std::string describeLights(const SceneOptions& o, const Scene& scene, const LightSet& lights) {
  const size_t own = scene.lights.size();
  std::string first = !o.lightsFile.empty()
                          ? fmt::format("{} from {}{}", lights.size() - own, o.lightsFile,
                                        o.procedural.animate ? "" : " (motion off)")
                          : fmt::format("{} generated (seed {}, {})", lights.size() - own, o.procedural.seed,
                                        o.scenePath.empty() ? "in the courtyard's volume" : "near the surfaces");
  const std::string sources = own == 0 ? first : fmt::format("{} + {} from the scene file", first, own);
  return fmt::format("{} ({})", sources, describeLightTypes(lights.lights()));  // the light types' part
}

uint64_t proceduralCount(const SceneOptions& o, const Scene& scene) {
  const bool countGiven = std::find(o.proceduralOptionsGiven.begin(), o.proceduralOptionsGiven.end(), "--lights") !=
                          o.proceduralOptionsGiven.end();
  return scene.lights.empty() || countGiven ? o.procedural.count : 0;
}

LoadedScene loadScene(const SceneOptions& o) {
  if (!o.lightsFile.empty() && !o.proceduralOptionsGiven.empty())
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("--lights-file {} cannot be combined with {}: the file gives every light's position, "
                            "colour, intensity and range (docs/lights-file.md)",
                            o.lightsFile, o.proceduralOptionsGiven.front()));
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
  s.lights = makeLights(o, s.scene, proceduralCount(o, s.scene), o.procedural.radius);
  s.lightsDescription = describeLights(o, s.scene, s.lights);
  s.camera = o.camera ? *o.camera : defaultCamera(s.scene);
  return s;
}

Engine openEngine(const SceneOptions& o) {
  try {
    return Engine(EngineOptions{o.device, o.validation});
  } catch (const Error& e) {
    // The library's Unsupported here is the installation's fault (no validation layer, no
    // driver, a device without a needed feature), not the user's input.
    if (e.kind() == ErrorKind::Unsupported) throw RuntimeFailure(e.what());
    throw;
  }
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
