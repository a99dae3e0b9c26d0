// PNG encoding (stb_image_write) and the library's one-image writer, a set of one output.
#include <vector>

#include <fmt/format.h>
#include <stb_image_write.h>

#include "core/output_file.h"

namespace unilight::core {

namespace {
void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

}  // namespace

std::vector<uint8_t> encodePng(const Image& image, const std::string& nameForErrors) {
  if (image.width == 0 || image.height == 0 ||
      image.rgba.size() != size_t(image.width) * image.height * 4)
    throw Error(ErrorKind::InvalidArgument, fmt::format("{}: image to write is empty", nameForErrors));
  std::vector<uint8_t> png;
  if (!stbi_write_png_to_func(appendBytes, &png, int(image.width), int(image.height), 4, image.rgba.data(),
                              int(image.width * 4)))
    throw Error(ErrorKind::Io, fmt::format("{}: could not encode the PNG", nameForErrors));
  return png;
}

}  // namespace unilight::core

namespace unilight {

void writePng(const Image& image, const std::string& path) {
  core::OutputSet out;
  out.add(path, core::encodePng(image, path));
  out.commit();
}

}  // namespace unilight
