// Scripted runs: a JSON list of events, each at a frame number, replayed through the same paths as
// real input and UI edits (format: README.md in this folder). Parsing checks every event before the
// window opens, so a bad script is an error naming the event, never a half-run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "window.h"

namespace unilight::view {

struct ScriptEvent {
  enum class Kind { Input, Set, Resize, Minimize, Screenshot, PrintCamera, Close };
  uint64_t frame = 0;
  Kind kind = Kind::Input;
  std::vector<InputEvent> input;    // Input: a key tap is a press and a release
  nlohmann::json settings;          // Set: {"name": value, ...}, each checked by checkSetting
  uint32_t width = 0, height = 0;   // Resize
  bool minimize = false;            // Minimize: true minimizes, false restores
  std::string path;                 // Screenshot
  bool withUi = false;              // Screenshot: include the UI overlay
};

// Throws Error(InvalidFile) naming the file, the event's index and what is wrong.
std::vector<ScriptEvent> loadScript(const std::string& path);

// The settings a script (and the UI) can change, checked for name, type and range. Throws
// Error(InvalidArgument) with `where` in the message.
void checkSetting(const std::string& name, const nlohmann::json& value, const std::string& where);

// GLFW_KEY_* for a key name ("W", "F", "SPACE", "F12", "LEFT_SHIFT", ...), nullopt if unknown.
std::optional<int> keyFromName(const std::string& name);

}  // namespace unilight::view
