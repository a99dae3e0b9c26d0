// unilight compare A.png B.png: the largest per-channel difference, how many pixels exceed the
// tolerance, and optionally a diff image (differences x 16). Exit 0 within tolerance, 1 if not,
// 2 for bad input: a file that is not a regular file (a FIFO would block forever), not a PNG
// (whatever its name), too large, or a --diff that is one of the inputs.
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <stb_image.h>

#include "cli_common.h"

namespace unilight::cli {

namespace {

// Larger than any image unilight writes (16384 x 16384 pixels) would be refused anyway.
constexpr uint64_t kMaxCompareFileBytes = 1ull << 30;
constexpr uint64_t kMaxComparePixels = 16384ull * 16384ull;

std::vector<uint8_t> readRegularFile(const std::string& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Error(ErrorKind::Io, fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  std::unique_ptr<int, void (*)(int*)> closer(&fd, [](int* f) { ::close(*f); });
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw Error(ErrorKind::Io, fmt::format("{}: cannot stat: {}", path, std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) throw Error(ErrorKind::InvalidFile, fmt::format("{}: not a regular file", path));
  if (uint64_t(st.st_size) > kMaxCompareFileBytes)
    throw Error(ErrorKind::InvalidFile, fmt::format("{}: {} bytes, more than the {} a compared PNG may have", path,
                                                    st.st_size, kMaxCompareFileBytes));
  std::vector<uint8_t> bytes(size_t(st.st_size));
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(ErrorKind::Io, fmt::format("{}: read {} of {} bytes", path, done, bytes.size()));
    done += size_t(n);
  }
  return bytes;
}

Image loadPng(const std::string& path) {
  std::vector<uint8_t> bytes = readRegularFile(path);
  static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0)
    throw Error(ErrorKind::InvalidFile, fmt::format("{}: not a PNG file (no PNG signature)", path));
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n))
    throw Error(ErrorKind::InvalidFile, fmt::format("{}: cannot read the PNG header ({})", path, stbi_failure_reason()));
  if (uint64_t(w) * uint64_t(h) > kMaxComparePixels)
    throw Error(ErrorKind::InvalidFile,
                fmt::format("{}: {}x{} pixels, more than the {} compare accepts", path, w, h, kMaxComparePixels));
  std::unique_ptr<unsigned char, void (*)(void*)> data(
      stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n, 4), stbi_image_free);
  if (!data) throw Error(ErrorKind::InvalidFile, fmt::format("{}: cannot decode the PNG ({})", path, stbi_failure_reason()));
  Image img;
  img.width = uint32_t(w);
  img.height = uint32_t(h);
  img.rgba.assign(data.get(), data.get() + size_t(w) * h * 4);
  return img;
}

}  // namespace

void addCompareCommand(CLI::App& app, CompareOptions& o) {
  CLI::App* cmd = app.add_subcommand("compare", "compare two PNGs channel by channel");
  cmd->add_option("a", o.a, "first PNG")->required();
  cmd->add_option("b", o.b, "second PNG")->required();
  addTyped(*cmd, "--tolerance", o.tolerance, [](const std::string& t) { return int(parseCount("--tolerance", t, 255)); },
           "largest allowed difference per channel (0..255)", "2");
  cmd->add_option("--diff", o.diff, "write |a - b| x 16 as a PNG");
}

int runCompare(const CompareOptions& o) {
  const std::string &a = o.a, &b = o.b, &diffPath = o.diff;
  const int tolerance = o.tolerance;
  core::OutputSet outputs("--diff", {a, b});
  if (!diffPath.empty()) outputs.check(diffPath);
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
  if (!diffPath.empty()) writeOutputs(outputs, {diffPath}, {core::encodePng(diff, diffPath)});
  return over == 0 ? kExitOk : kExitFailure;
}

}  // namespace unilight::cli
