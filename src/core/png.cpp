#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>
#include <stb_image_write.h>
#include <unistd.h>

#include "unilight/engine.h"

namespace unilight {

void writePng(const Image& image, const std::string& path) {
  if (image.width == 0 || image.height == 0 ||
      image.rgba.size() != size_t(image.width) * image.height * 4)
    throw Error(ErrorKind::InvalidArgument, fmt::format("{}: image to write is empty", path));
  // Write next to the destination, then rename: readers see the old file or the whole new one.
  std::string tmp = fmt::format("{}.tmp-{}", path, ::getpid());
  int ok = stbi_write_png(tmp.c_str(), int(image.width), int(image.height), 4, image.rgba.data(),
                          int(image.width * 4));
  if (!ok) {
    std::remove(tmp.c_str());
    throw Error(ErrorKind::Io, fmt::format("{}: could not write the PNG", path));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(ErrorKind::Io, fmt::format("{}: could not rename into place: {}", path, ec.message()));
  }
}

}  // namespace unilight
