// unilight compare A.png B.png: the largest per-channel difference, how many pixels exceed the
// tolerance, and optionally a diff image (differences x 16). Exit 0 within tolerance, 1 if not.
#include <cstdlib>
#include <iostream>

#include <fmt/format.h>
#include <stb_image.h>

#include "cli_common.h"

namespace unilight::cli {

Image loadPng(const std::string& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) throw Error(ErrorKind::Io, fmt::format("{}: cannot read the PNG ({})", path, stbi_failure_reason()));
  Image img;
  img.width = uint32_t(w);
  img.height = uint32_t(h);
  img.rgba.assign(data, data + size_t(w) * h * 4);
  stbi_image_free(data);
  return img;
}

int runCompare(const std::string& a, const std::string& b, int tolerance, const std::string& diffPath) {
  Image ia = loadPng(a), ib = loadPng(b);
  if (ia.width != ib.width || ia.height != ib.height)
    throw Error(ErrorKind::InvalidArgument, fmt::format("{} is {}x{} but {} is {}x{}", a, ia.width,
                                                        ia.height, b, ib.width, ib.height));
  int maxDiff = 0;
  size_t over = 0;
  Image diff = ia;
  for (size_t p = 0; p < size_t(ia.width) * ia.height; ++p) {
    int pixelMax = 0;
    for (int c = 0; c < 3; ++c) {
      int d = std::abs(int(ia.rgba[p * 4 + c]) - int(ib.rgba[p * 4 + c]));
      pixelMax = std::max(pixelMax, d);
      diff.rgba[p * 4 + c] = uint8_t(std::min(255, d * 16));
    }
    diff.rgba[p * 4 + 3] = 255;
    maxDiff = std::max(maxDiff, pixelMax);
    if (pixelMax > tolerance) ++over;
  }
  std::cout << fmt::format("max channel difference {}/255; {} of {} pixels over {}/255\n", maxDiff, over,
                           size_t(ia.width) * ia.height, tolerance);
  if (!diffPath.empty()) writePng(diff, diffPath);
  return over == 0 ? kExitOk : kExitFailure;
}

}  // namespace unilight::cli
