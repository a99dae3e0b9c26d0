// libFuzzer target: every input is written to a scratch file and read by the public lights-file
// loader, unilight::loadLightsFile(path) (docs/lights-file.md), the only entry point it has. The
// loader may throw unilight::Error and nothing else; a light set it returns must hold at most
// kMaxLights lights, each of which passes validateLight. Anything else escaping, a sanitizer
// report, a timeout or running out of memory is a finding.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "unilight/loaders.h"

namespace {

std::string scratchFile;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // /dev/shm when there is one: a write and a read per input, in memory.
  const std::filesystem::path base =
      std::filesystem::is_directory("/dev/shm") ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
  std::string pattern = (base / "unilight-fuzz-lights-XXXXXX").string();
  if (!mkdtemp(pattern.data())) std::abort();
  static std::string folder = pattern;
  scratchFile = (std::filesystem::path(folder) / "lights.json").string();
  std::atexit([] {
    std::error_code ec;
    std::filesystem::remove_all(folder, ec);
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(scratchFile, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) std::abort();
  }
  try {
    const unilight::LightSet lights = unilight::loadLightsFile(scratchFile);
    if (lights.size() > unilight::kMaxLights) std::abort();
    for (size_t i = 0; i < lights.size(); ++i) {
      try {
        unilight::validateLight(lights[i], i);
      } catch (const unilight::Error&) {
        std::abort();  // the loader returned a light the renderer would reject
      }
    }
  } catch (const unilight::Error&) {
    // The expected outcome for most inputs.
  }
  return 0;
}
