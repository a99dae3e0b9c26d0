#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include <sys/stat.h>

#include <fmt/format.h>
#include <stb_image_write.h>
#include <unistd.h>

#include "unilight/engine.h"

namespace unilight {

namespace {
void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  out->insert(out->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
}
}  // namespace

void writePng(const Image& image, const std::string& path) {
  if (image.width == 0 || image.height == 0 ||
      image.rgba.size() != size_t(image.width) * image.height * 4)
    throw Error(ErrorKind::InvalidArgument, fmt::format("{}: image to write is empty", path));
  std::vector<unsigned char> png;
  if (!stbi_write_png_to_func(appendBytes, &png, int(image.width), int(image.height), 4, image.rgba.data(),
                              int(image.width * 4)))
    throw Error(ErrorKind::Io, fmt::format("{}: could not encode the PNG", path));
  // A fresh, uniquely named temporary file beside the destination (mkstemp: O_EXCL, never an
  // existing entry or a link), written whole, then renamed: readers see the old file or the new.
  std::string tmp = path + ".tmp-XXXXXX";
  int fd = ::mkstemp(tmp.data());
  if (fd < 0)
    throw Error(ErrorKind::Io, fmt::format("{}: cannot create a temporary file: {}", path, std::strerror(errno)));
  size_t written = 0;
  while (written < png.size()) {
    ssize_t n = ::write(fd, png.data() + written, png.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    written += size_t(n);
  }
  bool ok = written == png.size() && ::fsync(fd) == 0;
  ok = (::close(fd) == 0) && ok;
  if (!ok) {
    ::unlink(tmp.c_str());
    throw Error(ErrorKind::Io, fmt::format("{}: could not write the PNG", path));
  }
  ::chmod(tmp.c_str(), 0644);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    throw Error(ErrorKind::Io, fmt::format("{}: could not rename into place: {}", path, std::strerror(err)));
  }
}

}  // namespace unilight
