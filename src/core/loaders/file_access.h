// Reading untrusted scene files: size-capped reads, and the checks that keep every external file
// a glTF references inside the scene's own folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace unilight::loaders {

// The whole file. Error(Io) if it cannot be opened or read or is not a regular file;
// Error(InvalidFile) if it is larger than maxBytes (checked before reading).
std::vector<uint8_t> readWholeFile(const std::string& path, uint64_t maxBytes);

// Percent-decodes a URI exactly as tinygltf does before it opens the file ('+' -> ' ', "%xy" ->
// one byte, a bad hex digit counting as 0), so our checks judge the path tinygltf will open.
std::string decodeUriLikeTinygltf(const std::string& uri);

// Why a decoded relative URI may not be opened ("is an absolute path", "escapes the scene folder
// with '..'", ...), or an empty string when it names a path inside the folder.
std::string unsafeRelativeUriReason(const std::string& decodedUri);

// The folder that every external file of a scene must lie in, symlinks resolved.
class SceneFolder {
 public:
  SceneFolder() = default;  // no folder: nothing is inside
  explicit SceneFolder(const std::string& folder);

  bool empty() const { return root_.empty(); }
  const std::filesystem::path& root() const { return root_; }
  // True when `path` (absolute, or relative to the working directory) resolves inside the folder.
  bool contains(const std::string& path) const;

 private:
  std::filesystem::path root_;  // canonical
};

}  // namespace unilight::loaders
