// Checks made on a glTF file's bytes before tinygltf parses them. tinygltf 2.7 trusts parts of
// its input: it slices images out of buffer views without a bounds check, converts "extras" to
// its own tree recursively, and opens any URI it is given. What it would trip on is rejected
// here, with a message that names the file and the problem.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace unilight::loaders {

// The chunks of a .glb, after checking the header (magic, version 2, length == file size) and
// that every chunk lies inside the file.
struct GlbChunks {
  std::span<const uint8_t> json;
  std::span<const uint8_t> bin;  // empty when the file has no BIN chunk
};
GlbChunks splitGlb(std::span<const uint8_t> bytes, const std::string& fileName);

// JSON nesting deeper than this is rejected: glTF needs about 8 levels; tinygltf recurses per level.
inline constexpr size_t kMaxJsonDepth = 64;

// Throws Error(InvalidFile) if the JSON nests deeper than kMaxJsonDepth.
void checkJsonNesting(std::span<const uint8_t> json, const std::string& fileName);

// Throws Error(InvalidFile) if the JSON text holds a NUL byte (nlohmann's parser ends the input
// there and would accept whatever garbage follows) or nests deeper than kMaxJsonDepth.
void checkJsonText(std::span<const uint8_t> json, const std::string& fileName);

// What one glTF's JSON may cost before any tree is built (counted by a SAX pass that builds
// nothing): every value and key becomes a node in our tree and in tinygltf's; "extras" and the
// extensions unilight does not read are converted by tinygltf into trees of its own, so a file
// of ten million `{}` in "extras" would cost a gigabyte and be thrown away.
inline constexpr uint64_t kMaxGltfJsonValues = 8u << 20;
inline constexpr uint64_t kMaxGltfExtraValues = 1u << 20;

// Throws Error(InvalidFile) naming the file and the limit when the JSON has more values (keys
// included) than kMaxGltfJsonValues, or more than kMaxGltfExtraValues inside "extras" and
// extensions other than KHR_lights_punctual; also for invalid JSON.
void checkGltfJsonBudget(std::span<const uint8_t> json, const std::string& fileName);

// Parses the JSON (nlohmann) and checks, before tinygltf sees it: every buffer and image URI is a
// supported data: URI or a relative path inside the scene folder (no external URI at all when
// allowExternalFiles is false), and every buffer view lies inside its buffer. Throws
// Error(InvalidFile) naming the file, the buffer/image and the problem.
void prevalidateGltfJson(std::span<const uint8_t> json, const std::string& fileName,
                         bool allowExternalFiles);

}  // namespace unilight::loaders
