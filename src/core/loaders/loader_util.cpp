#include "core/loaders/loader_util.h"

#include <fmt/format.h>

#include "unilight/error.h"

namespace unilight::loaders {

void failFile(const std::string& fileName, const std::string& what) {
  throw Error(ErrorKind::InvalidFile, fileName + ": " + what);
}

std::string quoteForMessage(std::string_view text, size_t maxChars) {
  std::string quoted = "'";
  for (size_t i = 0; i < text.size() && i < maxChars; ++i) {
    auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f || c == '\'' || c == '\\') quoted += fmt::format("\\x{:02x}", c);
    else quoted += static_cast<char>(c);
  }
  quoted += "'";
  if (text.size() > maxChars) quoted += fmt::format(" (first {} of {} bytes)", maxChars, text.size());
  return quoted;
}

void warnFile(std::vector<std::string>* warnings, const std::string& fileName, const std::string& what) {
  if (warnings) warnings->push_back(fileName + ": " + what);
}

}  // namespace unilight::loaders
