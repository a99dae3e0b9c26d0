// libFuzzer target: every input goes through the glTF loader twice, as a .glb and as a .gltf.
// The loader may throw unilight::Error and nothing else; anything else escaping, a sanitizer
// report, a timeout or running out of memory is a finding.
//
// External URIs resolve in a scratch folder made at start-up holding the files the seed corpus
// refers to (scratch.bin, scratch.png), so the guarded file access is exercised too.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>

#include "unilight/loaders.h"

namespace {

std::string scratchFolder;

void writeFile(const std::filesystem::path& path, std::span<const uint8_t> bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::string pattern = (std::filesystem::temp_directory_path() / "unilight-fuzz-XXXXXX").string();
  if (!mkdtemp(pattern.data())) std::abort();
  scratchFolder = pattern;
  // The same bytes as fuzz/make_corpus.py's SCRATCH_BIN and SCRATCH_PNG.
  const float triangle[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint16_t indices[4] = {0, 1, 2, 0};  // padded to 4 bytes
  std::vector<uint8_t> bin(sizeof(triangle) + sizeof(indices));
  std::memcpy(bin.data(), triangle, sizeof(triangle));
  std::memcpy(bin.data() + sizeof(triangle), indices, sizeof(indices));
  writeFile(std::filesystem::path(scratchFolder) / "scratch.bin", bin);
  // A 1x1 RGBA PNG (opaque red).
  static const uint8_t png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52,
      0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0x1f, 0x15, 0xc4,
      0x89, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xf0,
      0x1f, 0x00, 0x05, 0x00, 0x01, 0xff, 0x89, 0x99, 0x3d, 0x1d, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45,
      0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  writeFile(std::filesystem::path(scratchFolder) / "scratch.png", png);
  std::atexit([] {
    std::error_code ec;
    std::filesystem::remove_all(scratchFolder, ec);
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Small limits keep each run fast and inside libFuzzer's memory limit; the checks are the same.
  static const unilight::GltfLoadOptions options{.maxTextureSize = 1024,
                                                 .maxGeometryBytes = 64ull << 20,
                                                 .maxTextureBytes = 64ull << 20,
                                                 .maxFileBytes = 16ull << 20,
                                                 .maxTrianglesPerChunk = 64};
  std::span<const uint8_t> bytes(data, size);
  for (unilight::GltfFormat format : {unilight::GltfFormat::Binary, unilight::GltfFormat::Text}) {
    try {
      unilight::Scene scene = unilight::loadGltfSceneFromMemory(bytes, "fuzz-input", format, scratchFolder, options);
      // What the renderer relies on: every index and material reference inside its array.
      for (uint32_t index : scene.indices)
        if (index >= scene.vertices.size()) std::abort();
      for (const unilight::DrawChunk& draw : scene.draws)
        if (draw.material >= scene.materials.size() ||
            uint64_t(draw.firstIndex) + draw.indexCount > scene.indices.size())
          std::abort();
      for (const unilight::Material& material : scene.materials)
        if (material.baseColorTexture >= scene.textures.size() || material.normalTexture >= scene.textures.size())
          std::abort();
    } catch (const unilight::Error&) {
      // The expected outcome for almost every input.
    }
  }
  return 0;
}
