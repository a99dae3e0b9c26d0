// Reading untrusted scene files: size-capped reads from the descriptor that was checked, and
// opens that cannot leave the scene's own folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace unilight::loaders {

// The whole file. Error(Io) if it cannot be opened or read or is not a regular file;
// Error(InvalidFile) if it is larger than maxBytes. The checks are made on the opened descriptor
// (fstat), never on the name before opening it; a FIFO is opened without blocking and refused.
std::vector<uint8_t> readWholeFile(const std::string& path, uint64_t maxBytes);

// Percent-decodes a URI exactly as tinygltf does before it opens the file ('+' -> ' ', "%xy" ->
// one byte, a bad hex digit counting as 0), so our checks judge the path tinygltf will open.
std::string decodeUriLikeTinygltf(const std::string& uri);

// Why a decoded relative URI may not be opened ("is an absolute path", "escapes the scene folder
// with '..'", ...), or an empty string when it names a path inside the folder.
std::string unsafeRelativeUriReason(const std::string& decodedUri);

// The folder that every external file of a scene must lie in, held open as a directory
// descriptor. Files are opened relative to it with openat2(RESOLVE_BENEATH |
// RESOLVE_NO_MAGICLINKS) where the kernel has it (Linux 5.6+): symlinks that stay inside are
// followed, any step outside (an absolute link, a '..' too many) fails. Older kernels walk the
// path one component at a time with O_NOFOLLOW, refusing every symlink. The opened descriptor is
// then fstat-ed and read, so a file swapped for a link between a check and the open cannot be
// read: there is no second open by name.
class SceneFolder {
 public:
  SceneFolder() = default;  // no folder: nothing is inside
  explicit SceneFolder(const std::string& folder);
  ~SceneFolder();
  SceneFolder(SceneFolder&& other) noexcept;
  SceneFolder& operator=(SceneFolder&& other) noexcept;
  SceneFolder(const SceneFolder&) = delete;
  SceneFolder& operator=(const SceneFolder&) = delete;

  bool empty() const { return fd_ < 0; }
  const std::filesystem::path& root() const { return root_; }

  enum class Status {
    Ok,
    Missing,  // no such file (tinygltf may look elsewhere)
    Outside,  // resolving it would leave the folder (a symlink out, or any symlink on old kernels)
    Failed,   // opened or found but unusable: not a regular file, too large, unreadable
  };
  struct Read {
    Status status = Status::Missing;
    std::vector<uint8_t> bytes;
    std::string error;  // for Failed: why, naming nothing but the problem
  };
  // Reads `relative` (a path below the folder) through a descriptor opened beneath it.
  Read readBeneath(const std::string& relative, uint64_t maxBytes) const;

 private:
  std::filesystem::path root_;  // canonical, as tinygltf joins URIs to it
  int fd_ = -1;                 // O_PATH | O_DIRECTORY
};

}  // namespace unilight::loaders
