// An image on the host, as readback() returns it, and the PNG writer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace unilight {

struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;  // sRGB-encoded, 4 bytes a pixel, rows top to bottom
};

// Writes a PNG through a temporary file and a rename, so no half-written image is ever left.
// Throws Error (Io) naming the path when it cannot.
void writePng(const Image& image, const std::string& path);

}  // namespace unilight
