// Small helpers shared by the loaders: errors that name the file, and quoting untrusted text.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace unilight::loaders {

// Throws Error(ErrorKind::InvalidFile, "<fileName>: <what>").
[[noreturn]] void failFile(const std::string& fileName, const std::string& what);

// Text for a terminal: every byte a terminal would act on (C0 controls including newline, DEL,
// C1 controls raw or UTF-8 encoded, invalid UTF-8) written as \xNN, and so is each character of
// alsoEscape; valid UTF-8 text passes unchanged.
std::string printableText(std::string_view text, std::string_view alsoEscape = {});

// Untrusted text (a URI, a name) for an error message: quoted, control bytes escaped, cut to
// maxChars so that a megabyte-long URI does not become a megabyte-long message.
std::string quoteForMessage(std::string_view text, size_t maxChars = 200);

// A double from the file as a float. Values beyond float's range become +-infinity (a plain cast
// would be undefined behaviour), so the usual finiteness checks catch them.
inline float narrowToFloat(double value) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (value > kMax) return std::numeric_limits<float>::infinity();
  if (value < -kMax) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(value);  // NaN stays NaN
}

inline glm::vec3 narrowToFloat(const glm::dvec3& v) {
  return glm::vec3(narrowToFloat(v.x), narrowToFloat(v.y), narrowToFloat(v.z));
}

inline bool isFinite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Appends "<fileName>: <what>" to warnings, if the caller asked for them.
void warnFile(std::vector<std::string>* warnings, const std::string& fileName, const std::string& what);

}  // namespace unilight::loaders
