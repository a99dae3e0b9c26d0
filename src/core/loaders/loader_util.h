// Small helpers shared by the loaders: errors that name the file, and quoting untrusted text.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace unilight::loaders {

// Throws Error(ErrorKind::InvalidFile, "<fileName>: <what>").
[[noreturn]] void failFile(const std::string& fileName, const std::string& what);

// Untrusted text (a URI, a name) for an error message: quoted, control bytes escaped, cut to
// maxChars so that a megabyte-long URI does not become a megabyte-long message.
std::string quoteForMessage(std::string_view text, size_t maxChars = 200);

// Appends "<fileName>: <what>" to warnings, if the caller asked for them.
void warnFile(std::vector<std::string>* warnings, const std::string& fileName, const std::string& what);

}  // namespace unilight::loaders
