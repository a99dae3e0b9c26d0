// The lights file: {"lights": [{"position": [x, y, z], ...}, ...]}, documented in
// docs/lights-file.md. Strict: unknown keys and wrong types are errors, so a typo ("colour") is
// reported rather than silently left at its default.
#include <array>
#include <initializer_list>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/loaders/file_access.h"
#include "core/loaders/gltf_prevalidate.h"
#include "core/loaders/loader_util.h"
#include "unilight/error.h"
#include "unilight/loaders.h"

namespace unilight {

namespace {

using loaders::failFile;
using loaders::quoteForMessage;
using Json = nlohmann::json;

const char* typeOf(const Json& value) {
  if (value.is_boolean()) return "a boolean";
  if (value.is_number()) return "a number";
  return value.type_name();  // "null", "string", "array", "object"
}

void rejectUnknownKeys(const Json& object, std::initializer_list<const char*> known,
                       const std::string& path, const std::string& where) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool isKnown = false;
    for (const char* key : known) isKnown = isKnown || it.key() == key;
    if (!isKnown) {
      std::string expected;
      for (const char* key : known) expected += std::string(expected.empty() ? "" : ", ") + key;
      failFile(path, fmt::format("{}: unknown key {} (expected one of: {})", where,
                                 quoteForMessage(it.key(), 80), expected));
    }
  }
}

float number(const Json& value, const std::string& path, const std::string& where) {
  if (!value.is_number())
    failFile(path, fmt::format("{}: expected a number, got {}", where, typeOf(value)));
  return loaders::narrowToFloat(value.get<double>());
}

glm::vec3 vector3(const Json& value, const std::string& path, const std::string& where) {
  if (!value.is_array() || value.size() != 3)
    failFile(path, fmt::format("{}: expected an array of 3 numbers, got {}{}", where, typeOf(value),
                               value.is_array() ? fmt::format(" of {} elements", value.size()) : ""));
  glm::vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = number(value[size_t(i)], path, fmt::format("{}[{}]", where, i));
  return v;
}

LightMotion parseMotion(const Json& value, const std::string& path, const std::string& where) {
  if (!value.is_object()) failFile(path, fmt::format("{}: expected an object, got {}", where, typeOf(value)));
  rejectUnknownKeys(value, {"orbitRadius", "orbitSpeed", "orbitPhase", "bobHeight", "bobSpeed", "bobPhase"},
                    path, where);
  LightMotion motion;
  auto field = [&](const char* key, float& out) {
    if (auto it = value.find(key); it != value.end()) out = number(*it, path, where + "." + key);
  };
  field("orbitRadius", motion.orbitRadius);
  field("orbitSpeed", motion.orbitSpeed);
  field("orbitPhase", motion.orbitPhase);
  field("bobHeight", motion.bobHeight);
  field("bobSpeed", motion.bobSpeed);
  field("bobPhase", motion.bobPhase);
  return motion;
}

PointLight parseLight(const Json& value, size_t index, const std::string& path) {
  const std::string where = fmt::format("lights[{}]", index);
  if (!value.is_object()) failFile(path, fmt::format("{}: expected an object, got {}", where, typeOf(value)));
  rejectUnknownKeys(value, {"position", "color", "intensity", "attenuation", "range", "motion"}, path, where);
  PointLight light;
  if (auto it = value.find("position"); it != value.end()) light.position = vector3(*it, path, where + ".position");
  if (auto it = value.find("color"); it != value.end()) light.color = vector3(*it, path, where + ".color");
  if (auto it = value.find("intensity"); it != value.end()) light.intensity = number(*it, path, where + ".intensity");
  if (auto it = value.find("attenuation"); it != value.end())
    light.attenuation = vector3(*it, path, where + ".attenuation");
  if (auto it = value.find("range"); it != value.end()) light.range = number(*it, path, where + ".range");
  if (auto it = value.find("motion"); it != value.end()) light.motion = parseMotion(*it, path, where + ".motion");
  try {
    validateLight(light, index);
  } catch (const Error& e) {
    failFile(path, e.what());  // "light 3: colour (...) must be finite and >= 0"
  }
  return light;
}

}  // namespace

LightSet loadLightsFile(const std::string& path) {
  std::vector<uint8_t> bytes = loaders::readWholeFile(path, kMaxLightsFileBytes);
  loaders::checkJsonNesting(bytes, path);
  Json doc;
  try {
    doc = Json::parse(bytes.begin(), bytes.end());
  } catch (const Json::exception& e) {
    failFile(path, fmt::format("invalid JSON: {}", e.what()));
  }
  if (!doc.is_object()) failFile(path, fmt::format("expected a JSON object at the top, got {}", typeOf(doc)));
  rejectUnknownKeys(doc, {"lights"}, path, "top level");
  auto lights = doc.find("lights");
  if (lights == doc.end()) failFile(path, "no \"lights\" array");
  if (!lights->is_array()) failFile(path, fmt::format("\"lights\": expected an array, got {}", typeOf(*lights)));
  if (lights->size() > kMaxLights)
    failFile(path, fmt::format("{} lights; at most {} are supported", lights->size(), kMaxLights));
  std::vector<PointLight> parsed;
  parsed.reserve(lights->size());
  for (size_t i = 0; i < lights->size(); ++i) parsed.push_back(parseLight((*lights)[i], i, path));
  return LightSet(std::move(parsed));
}

}  // namespace unilight
