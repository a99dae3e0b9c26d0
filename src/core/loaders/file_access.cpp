#include "core/loaders/file_access.h"

#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "unilight/error.h"

namespace unilight::loaders {

namespace fs = std::filesystem;

std::vector<uint8_t> readWholeFile(const std::string& path, uint64_t maxBytes) {
  std::error_code ec;
  fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
    throw Error(ErrorKind::Io, fmt::format("{}: cannot open: {}", path,
                                           ec ? ec.message() : "no such file"));
  // A directory, FIFO or device could block or never end; only plain files are scene files.
  if (!fs::is_regular_file(status))
    throw Error(ErrorKind::Io, fmt::format("{}: not a regular file", path));
  uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error(ErrorKind::Io, fmt::format("{}: cannot read its size: {}", path, ec.message()));
  if (size > maxBytes)
    throw Error(ErrorKind::InvalidFile,
                fmt::format("{}: the file is {} bytes, more than the limit of {}", path, size, maxBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::Io, fmt::format("{}: cannot open for reading", path));
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<uintmax_t>(in.gcount()) != size)
    throw Error(ErrorKind::Io, fmt::format("{}: read {} of {} bytes", path, in.gcount(), size));
  return bytes;
}

namespace {

// tinygltf's dlib::from_hex: anything but a hex digit decodes as 0.
unsigned char fromHex(unsigned char ch) {
  if (ch <= '9' && ch >= '0') return ch - '0';
  if (ch <= 'f' && ch >= 'a') return ch - 'a' + 10;
  if (ch <= 'F' && ch >= 'A') return ch - 'A' + 10;
  return 0;
}

}  // namespace

std::string decodeUriLikeTinygltf(const std::string& uri) {
  std::string decoded;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      decoded += ' ';
    } else if (uri[i] == '%' && uri.size() > i + 2) {
      auto hi = fromHex(static_cast<unsigned char>(uri[i + 1]));
      auto lo = fromHex(static_cast<unsigned char>(uri[i + 2]));
      decoded += static_cast<char>((hi << 4) | lo);
      i += 2;
    } else {
      decoded += uri[i];
    }
  }
  return decoded;
}

std::string unsafeRelativeUriReason(const std::string& path) {
  if (path.empty()) return "is empty";
  if (path.find('\0') != std::string::npos) return "contains a NUL byte";
  if (path.front() == '/' || path.front() == '\\') return "is an absolute path";
  // "C:\..." or "file://...", "http://...": schemes and drive letters are not relative paths.
  if (path.find(':') != std::string::npos) return "has a scheme or drive letter (':')";
  if (path.find('\\') != std::string::npos) return "contains a backslash";
  if (path.front() == '~') return "starts with '~'";
  // Walk the components: ".." may step back only into a folder the path entered before.
  int depth = 0;
  size_t start = 0;
  while (start <= path.size()) {
    size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    std::string_view part(path.data() + start, end - start);
    if (part == "..") {
      if (--depth < 0) return "escapes the scene folder with '..'";
    } else if (!part.empty() && part != ".") {
      ++depth;
    }
    start = end + 1;
  }
  if (depth == 0) return "names the scene folder itself, not a file";
  return {};
}

SceneFolder::SceneFolder(const std::string& folder) {
  if (folder.empty()) return;
  std::error_code ec;
  root_ = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) root_.clear();
}

bool SceneFolder::contains(const std::string& path) const {
  if (root_.empty() || path.empty()) return false;
  std::error_code ec;
  // Resolves "..", "." and symlinks (a link inside the folder may point outside it).
  fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  fs::path relative = resolved.lexically_relative(root_);
  if (relative.empty() || relative == ".") return false;
  return *relative.begin() != "..";
}

}  // namespace unilight::loaders
