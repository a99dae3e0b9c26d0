// Bounds-checked reading of glTF accessors. Every offset, stride and count from the file is
// checked against its buffer view and buffer, in 64-bit arithmetic that cannot overflow, before
// a byte is read or an element allocated.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace unilight::loaders {

// What the loader reads from an accessor, with the types glTF 2.0 allows for it (without
// KHR_mesh_quantization).
enum class AccessorUse {
  Position,  // VEC3 float
  Normal,    // VEC3 float
  Tangent,   // VEC4 float
  TexCoord,  // VEC2 float, or normalized unsigned byte / short
  Indices,   // SCALAR unsigned byte / short / int
};

// Accessors hold at most this many elements: indices are uint32.
inline constexpr uint64_t kMaxAccessorCount = 0xFFFFFFFFull;

class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& model, const std::string& fileName)
      : model_(model), fileName_(fileName) {}

  // Checks accessor `index` for `use` (type, component type, every element and its sparse data
  // inside their buffers) and returns its element count. Reads nothing. `context` names where it
  // is used ("mesh 2 primitive 0 POSITION") in the error.
  uint64_t check(int index, AccessorUse use, const std::string& context) const;

  // count x components floats (normalized integers converted); throws if one is not finite.
  std::vector<float> readFloats(int index, AccessorUse use, const std::string& context) const;

  std::vector<uint32_t> readIndices(int index, const std::string& context) const;

 private:
  struct Layout;
  Layout layout(int index, AccessorUse use, const std::string& context) const;
  [[noreturn]] void fail(int index, const std::string& context, const std::string& what) const;

  const tinygltf::Model& model_;
  const std::string& fileName_;
};

}  // namespace unilight::loaders
