#include "script.h"

#include <algorithm>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <unilight/lights.h>
#include <unilight/unilight.h>

#include <unilight/error.h>

namespace unilight::view {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw Error(ErrorKind::InvalidArgument, fmt::format("{}: {}", where, what));
}

double number(const json& v, const std::string& where, double min, double max) {
  if (!v.is_number()) bad(where, "expected a number");
  double d = v.get<double>();
  if (!(d >= min && d <= max)) bad(where, fmt::format("{} is outside [{}, {}]", d, min, max));
  return d;
}

uint64_t integer(const json& v, const std::string& where, uint64_t min, uint64_t max) {
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
    bad(where, fmt::format("expected a whole number from {} to {}", min, max));
  uint64_t n = v.get<uint64_t>();
  if (n < min || n > max) bad(where, fmt::format("{} is outside [{}, {}]", n, min, max));
  return n;
}

void boolean(const json& v, const std::string& where) {
  if (!v.is_boolean()) bad(where, "expected true or false");
}

std::string text(const json& v, const std::string& where) {
  if (!v.is_string()) bad(where, "expected a string");
  return v.get<std::string>();
}


}  // namespace

std::optional<int> keyFromName(const std::string& name) {
  if (name.size() == 1 && ((name[0] >= 'A' && name[0] <= 'Z') || (name[0] >= '0' && name[0] <= '9')))
    return int(name[0]);  // GLFW_KEY_A..Z and 0..9 are their ASCII codes
  static const std::map<std::string, int> named = {
      {"SPACE", GLFW_KEY_SPACE},     {"ESCAPE", GLFW_KEY_ESCAPE},         {"TAB", GLFW_KEY_TAB},
      {"ENTER", GLFW_KEY_ENTER},     {"LEFT_SHIFT", GLFW_KEY_LEFT_SHIFT}, {"RIGHT_SHIFT", GLFW_KEY_RIGHT_SHIFT},
      {"F1", GLFW_KEY_F1},           {"F12", GLFW_KEY_F12},               {"UP", GLFW_KEY_UP},
      {"DOWN", GLFW_KEY_DOWN},       {"LEFT", GLFW_KEY_LEFT},             {"RIGHT", GLFW_KEY_RIGHT}};
  auto it = named.find(name);
  if (it == named.end()) return std::nullopt;
  return it->second;
}

void checkSetting(const std::string& name, const json& v, const std::string& where) {
  const std::string at = fmt::format("{} \"{}\"", where, name);
  if (name == "technique") {
    std::string t = text(v, at);
    if (!parseTechnique(t)) bad(at, fmt::format("unknown technique '{}'", t));
  } else if (name == "lights") {
    integer(v, at, 0, kMaxLights);
  } else if (name == "seed") {
    integer(v, at, 0, UINT32_MAX);
  } else if (name == "lights_per_pass") {
    integer(v, at, 1, 8);
  } else if (name == "radius" || name == "intensity") {
    number(v, at, 0.0, 1e6);
  } else if (name == "attenuation") {
    if (!v.is_array() || v.size() != 3) bad(at, "expected [A0, A1, A2]");
    double sum = 0;
    for (const json& a : v) sum += number(a, at, 0.0, 1e6);
    if (sum == 0) bad(at, "A0, A1 and A2 must not all be 0");
  } else if (name == "speed") {
    number(v, at, 0.0, 100.0);
  } else if (name == "exposure") {
    number(v, at, 1e-3, 1e3);
  } else if (name == "tonemap") {
    std::string s = text(v, at);
    if (!parseToneMap(s)) bad(at, fmt::format("'{}': expected none, aces, pbr-neutral or agx", s));
  } else if (name == "shading") {
    std::string s = text(v, at);
    if (!shadingFromName(s)) bad(at, fmt::format("'{}': expected lambert, blinn-phong, pbr or auto", s));
  } else if (name == "paused" || name == "specular" || name == "vsync" || name == "ui" || name == "auto_exposure") {
    boolean(v, at);
  } else if (name == "view") {
    std::string s = text(v, at);
    if (s != "lit" && s != "light-count") bad(at, fmt::format("'{}': expected lit or light-count", s));
  } else if (name == "open" || name == "camera") {
    if (text(v, at).empty()) bad(at, "empty");
  } else {
    bad(at, "unknown setting (known: technique, lights, seed, radius, intensity, attenuation, paused, speed, "
            "view, specular, lights_per_pass, exposure, auto_exposure, tonemap, shading, vsync, ui, open, camera)");
  }
}

std::vector<ScriptEvent> loadScript(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::Io, fmt::format("--script {}: cannot open the file", path));
  json doc = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) throw Error(ErrorKind::InvalidFile, fmt::format("--script {}: not valid JSON", path));
  if (!doc.is_array())
    throw Error(ErrorKind::InvalidFile, fmt::format("--script {}: expected a JSON list of events", path));

  std::vector<ScriptEvent> events;
  for (size_t i = 0; i < doc.size(); ++i) {
    const json& e = doc[i];
    const std::string where = fmt::format("--script {}: event {}", path, i);
    try {
      if (!e.is_object()) bad(where, "expected an object");
      if (!e.contains("frame")) bad(where, "no \"frame\"");
      ScriptEvent ev;
      ev.frame = integer(e["frame"], where + " \"frame\"", 0, 100000000);
      int actions = 0;
      for (const auto& [field, value] : e.items()) {
        const std::string at = fmt::format("{} \"{}\"", where, field);
        if (field == "frame" || field == "action" || field == "ui" || field == "expect_render") {
          continue;  // modifiers, read with their action; expect_render is for the tests
        }
        ++actions;
        if (field == "key") {
          std::optional<int> key = keyFromName(text(value, at));
          if (!key) bad(at, fmt::format("unknown key '{}'", value.get<std::string>()));
          std::string action = e.value("action", "tap");
          if (action != "tap" && action != "press" && action != "release")
            bad(where + " \"action\"", "expected tap, press or release");
          ev.kind = ScriptEvent::Kind::Input;
          if (action != "release") ev.input.push_back({InputEvent::Kind::Key, *key, true});
          if (action != "press") ev.input.push_back({InputEvent::Kind::Key, *key, false});
        } else if (field == "mouse_move") {
          if (!value.is_array() || value.size() != 2) bad(at, "expected [x, y]");
          ev.kind = ScriptEvent::Kind::Input;
          ev.input.push_back({InputEvent::Kind::MouseMove, 0, false, number(value[0], at, -1e5, 1e5),
                              number(value[1], at, -1e5, 1e5)});
        } else if (field == "mouse_button") {
          std::string b = text(value, at);
          int button = b == "left" ? GLFW_MOUSE_BUTTON_LEFT : b == "right" ? GLFW_MOUSE_BUTTON_RIGHT
                                                           : b == "middle" ? GLFW_MOUSE_BUTTON_MIDDLE : -1;
          if (button < 0) bad(at, "expected left, right or middle");
          std::string action = e.value("action", "");
          if (action != "press" && action != "release") bad(where + " \"action\"", "expected press or release");
          ev.kind = ScriptEvent::Kind::Input;
          ev.input.push_back({InputEvent::Kind::MouseButton, button, action == "press"});
        } else if (field == "scroll") {
          ev.kind = ScriptEvent::Kind::Input;
          ev.input.push_back({InputEvent::Kind::Scroll, 0, false, 0.0, number(value, at, -100, 100)});
        } else if (field == "set") {
          if (!value.is_object() || value.empty()) bad(at, "expected an object of settings");
          for (const auto& [name, v] : value.items()) checkSetting(name, v, at);
          ev.kind = ScriptEvent::Kind::Set;
          ev.settings = value;
        } else if (field == "resize") {
          if (!value.is_array() || value.size() != 2) bad(at, "expected [width, height]");
          ev.kind = ScriptEvent::Kind::Resize;
          ev.width = uint32_t(integer(value[0], at, 1, 16384));
          ev.height = uint32_t(integer(value[1], at, 1, 16384));
        } else if (field == "minimize") {
          boolean(value, at);
          ev.kind = ScriptEvent::Kind::Minimize;
          ev.minimize = value.get<bool>();
        } else if (field == "screenshot") {
          ev.kind = ScriptEvent::Kind::Screenshot;
          ev.path = text(value, at);
          if (ev.path.empty()) bad(at, "empty path");
          if (e.contains("ui")) {
            boolean(e["ui"], where + " \"ui\"");
            ev.withUi = e["ui"].get<bool>();
          }
        } else if (field == "print_camera" || field == "close") {
          if (value != true) bad(at, "expected true");
          ev.kind = field == "close" ? ScriptEvent::Kind::Close : ScriptEvent::Kind::PrintCamera;
        } else {
          bad(at, "unknown field (actions: key, mouse_move, mouse_button, scroll, set, resize, minimize, "
                  "screenshot, print_camera, close)");
        }
      }
      if (actions != 1) bad(where, fmt::format("expected exactly one action, found {}", actions));
      if (e.contains("expect_render") && !e["expect_render"].is_array()) bad(where, "\"expect_render\": expected a list");
      events.push_back(std::move(ev));
    } catch (const Error& err) {
      throw Error(ErrorKind::InvalidFile, err.what());
    }
  }
  // Events of one frame run in file order.
  std::stable_sort(events.begin(), events.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
  return events;
}

}  // namespace unilight::view
