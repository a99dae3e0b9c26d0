#include "core/loaders/loader_util.h"

#include <fmt/format.h>

#include "unilight/error.h"

namespace unilight::loaders {

void failFile(const std::string& fileName, const std::string& what) {
  throw Error(ErrorKind::InvalidFile, fileName + ": " + what);
}

std::string printableText(std::string_view text, std::string_view alsoEscape) {
  std::string out;
  out.reserve(text.size());
  auto escape = [&](unsigned char c) { out += fmt::format("\\x{:02x}", c); };
  for (size_t i = 0; i < text.size();) {
    auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f || (c < 0x80 && alsoEscape.find(char(c)) != std::string_view::npos)) {
      escape(c);
      ++i;
      continue;
    }
    if (c < 0x80) {
      out += char(c);
      ++i;
      continue;
    }
    // A UTF-8 sequence passes whole, except U+0080..U+009F (C1 controls: CSI is U+009B); a byte
    // that starts no valid sequence (a raw 0x9B is CSI to an 8-bit terminal) is escaped.
    size_t length = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    bool valid = length > 0 && i + length <= text.size();
    for (size_t k = 1; valid && k < length; ++k) valid = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    if (valid && c == 0xc2 && static_cast<unsigned char>(text[i + 1]) < 0xa0) valid = false;
    if (!valid) {
      escape(c);
      ++i;
      continue;
    }
    out.append(text.substr(i, length));
    i += length;
  }
  return out;
}

std::string quoteForMessage(std::string_view text, size_t maxChars) {
  std::string quoted = "'" + printableText(text.substr(0, maxChars), "'\\") + "'";
  if (text.size() > maxChars) quoted += fmt::format(" (first {} of {} bytes)", maxChars, text.size());
  return quoted;
}

void warnFile(std::vector<std::string>* warnings, const std::string& fileName, const std::string& what) {
  if (warnings) warnings->push_back(fileName + ": " + what);
}

}  // namespace unilight::loaders
