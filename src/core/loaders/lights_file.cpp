// The lights file: {"lights": [{"position": [x, y, z], ...}, ...]}, documented in
// docs/lights-file.md. Strict: unknown keys and wrong types are errors, so a typo ("colour") is
// reported rather than silently left at its default. Streamed (LightsSax below): memory follows
// the lights kept, not the size of the JSON.
#include <array>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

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

// A string naming one of `names` (whose index is the enum's value).
template <typename Enum, size_t N>
Enum choice(const Json& value, const std::array<const char*, N>& names, const std::string& path,
            const std::string& where) {
  std::string expected;
  for (const char* name : names) expected += std::string(expected.empty() ? "" : ", ") + "'" + name + "'";
  if (!value.is_string())
    failFile(path, fmt::format("{}: expected one of {}, got {}", where, expected, typeOf(value)));
  const std::string& text = value.get_ref<const std::string&>();
  for (size_t i = 0; i < N; ++i)
    if (text == names[i]) return Enum(i);
  failFile(path, fmt::format("{}: {} is not one of {}", where, quoteForMessage(text, 80), expected));
}

constexpr std::array<const char*, 3> kTypeNames = {"point", "spot", "directional"};  // LightType's order
constexpr std::array<const char*, 2> kFalloffNames = {"attenuation", "gltf"};         // LightFalloff's

PointLight parseLight(const Json& value, size_t index, const std::string& path) {
  const std::string where = fmt::format("lights[{}]", index);
  if (!value.is_object()) failFile(path, fmt::format("{}: expected an object, got {}", where, typeOf(value)));
  rejectUnknownKeys(value,
                    {"type", "position", "direction", "color", "intensity", "attenuation", "falloff", "range",
                     "innerConeAngle", "outerConeAngle", "motion"},
                    path, where);
  PointLight light;
  if (auto it = value.find("type"); it != value.end())
    light.type = choice<LightType>(*it, kTypeNames, path, where + ".type");
  if (auto it = value.find("falloff"); it != value.end())
    light.falloff = choice<LightFalloff>(*it, kFalloffNames, path, where + ".falloff");
  if (auto it = value.find("direction"); it != value.end())
    light.direction = vector3(*it, path, where + ".direction");
  if (auto it = value.find("innerConeAngle"); it != value.end())
    light.innerConeAngle = number(*it, path, where + ".innerConeAngle");
  if (auto it = value.find("outerConeAngle"); it != value.end())
    light.outerConeAngle = number(*it, path, where + ".outerConeAngle");
  if (light.type != LightType::Spot)  // a cone on another light is a mistake, not a no-op
    for (const char* key : {"innerConeAngle", "outerConeAngle"})
      if (value.contains(key))
        failFile(path, fmt::format("{}.{}: only a spot light has a cone (type is '{}')", where, key,
                                   lightTypeName(light.type)));
  if (light.type == LightType::Point && value.contains("direction"))
    failFile(path, fmt::format("{}.direction: a point light has no direction (give \"type\": \"spot\" or "
                               "\"directional\")",
                               where));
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

// The file is read as a stream of SAX events, never as one tree: the top object and the
// "lights" array are walked by state, and each light alone is built as a small tree (at most
// kMaxValuesPerLight values) for parseLight. So a file of a million `{}` costs a million lights,
// not a gigabyte of JSON nodes, and the count limit stops the parse at light kMaxLights + 1.
class LightsSax : public nlohmann::json_sax<Json> {
 public:
  // A fully specified light has 30 values (docs/lights-file.md); room for some slack, not a tree.
  static constexpr size_t kMaxValuesPerLight = 64;

  explicit LightsSax(const std::string& path) : path_(path) {}
  std::vector<PointLight> take() { return std::move(lights_); }

  bool null() override { return value(Json(nullptr)); }
  bool boolean(bool v) override { return value(Json(v)); }
  bool number_integer(number_integer_t v) override { return value(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return value(Json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return value(Json(v)); }
  bool string(string_t& v) override { return value(Json(std::move(v))); }
  bool binary(binary_t&) override { return value(Json::binary({})); }
  bool start_object(std::size_t) override { return start(Json::object()); }
  bool start_array(std::size_t) override { return start(Json::array()); }
  bool end_object() override { return end(); }
  bool end_array() override { return end(); }

  bool key(string_t& k) override {
    if (state_ == State::TopObject) {
      if (k != "lights")
        failFile(path_, fmt::format("top level: unknown key {} (expected one of: lights)", quoteForMessage(k, 80)));
      if (sawLights_) failFile(path_, "\"lights\" appears twice");
      sawLights_ = true;
      state_ = State::LightsValue;
    } else {
      pendingKey_ = std::move(k);
    }
    return true;
  }

  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    failFile(path_, fmt::format("invalid JSON: {}", e.what()));
  }

  void finish() {
    if (state_ != State::Done) failFile(path_, "invalid JSON: the document ends early");
    if (!sawLights_) failFile(path_, "no \"lights\" array");
  }

 private:
  enum class State { Top, TopObject, LightsValue, LightsArray, InLight, Done };

  // A light (or whatever stands where one should) begins: index checked against the limit.
  void beginLight() {
    if (lights_.size() >= kMaxLights)
      failFile(path_, fmt::format("at least {} lights; at most {} are supported", lights_.size() + 1, kMaxLights));
    light_ = Json();
    stack_.clear();
    values_ = 0;
  }

  void countValue() {
    if (++values_ > kMaxValuesPerLight)
      failFile(path_, fmt::format("lights[{}]: more than {} JSON values; a fully specified light has 30", lights_.size(),
                                  kMaxValuesPerLight));
  }

  // Adds v to the light being built; returns where it went (for containers pushed on the stack).
  Json* place(Json v) {
    countValue();
    if (stack_.empty()) {
      light_ = std::move(v);
      return &light_;
    }
    Json& parent = *stack_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(v));
      return &parent.back();
    }
    Json& slot = parent[pendingKey_];
    slot = std::move(v);
    return &slot;
  }

  void completeLight() {
    lights_.push_back(parseLight(light_, lights_.size(), path_));
    light_ = Json();
    if (lights_.back().type == LightType::Directional && ++directional_ > kMaxDirectionalLights)
      failFile(path_, fmt::format("lights[{}]: more than {} directional lights (each lights every pixel; at "
                                  "most {} are supported)",
                                  lights_.size() - 1, kMaxDirectionalLights, kMaxDirectionalLights));
  }

  bool value(Json v) {
    switch (state_) {
      case State::Top:
        failFile(path_, fmt::format("expected a JSON object at the top, got {}", typeOf(v)));
      case State::LightsValue:
        failFile(path_, fmt::format("\"lights\": expected an array, got {}", typeOf(v)));
      case State::LightsArray:
        beginLight();
        place(std::move(v));
        completeLight();
        return true;
      case State::InLight:
        place(std::move(v));
        return true;
      default:
        failFile(path_, "invalid JSON");  // unreachable: the parser reports syntax errors
    }
  }

  bool start(Json container) {
    switch (state_) {
      case State::Top:
        if (!container.is_object())
          failFile(path_, fmt::format("expected a JSON object at the top, got {}", typeOf(container)));
        state_ = State::TopObject;
        return true;
      case State::LightsValue:
        if (!container.is_array())
          failFile(path_, fmt::format("\"lights\": expected an array, got {}", typeOf(container)));
        state_ = State::LightsArray;
        return true;
      case State::LightsArray:
        beginLight();
        stack_.push_back(place(std::move(container)));
        state_ = State::InLight;
        return true;
      case State::InLight:
        stack_.push_back(place(std::move(container)));
        return true;
      default:
        failFile(path_, "invalid JSON");
    }
  }

  bool end() {
    switch (state_) {
      case State::TopObject:
        state_ = State::Done;
        return true;
      case State::LightsArray:
        state_ = State::TopObject;
        return true;
      case State::InLight:
        stack_.pop_back();
        if (stack_.empty()) {
          completeLight();
          state_ = State::LightsArray;
        }
        return true;
      default:
        failFile(path_, "invalid JSON");
    }
  }

  const std::string& path_;
  State state_ = State::Top;
  bool sawLights_ = false;
  std::vector<PointLight> lights_;
  Json light_;
  std::vector<Json*> stack_;
  std::string pendingKey_;
  size_t values_ = 0;
  uint32_t directional_ = 0;
};

}  // namespace

LightSet loadLightsFromMemory(std::span<const uint8_t> bytes, const std::string& name) {
  loaders::checkJsonText(bytes, name);
  LightsSax sax(name);
  Json::sax_parse(bytes.begin(), bytes.end(), &sax);
  sax.finish();
  return LightSet(sax.take());
}

LightSet loadLightsFile(const std::string& path) {
  std::vector<uint8_t> bytes = loaders::readWholeFile(path, kMaxLightsFileBytes);
  return loadLightsFromMemory(bytes, path);
}

}  // namespace unilight
