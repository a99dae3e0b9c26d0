// Small glTF files made by the tests themselves: a builder for a valid scene that each test then
// breaks in one way, and helpers to write .gltf, .glb and PNG files into a temporary folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace unilight::testing {

// A fresh folder under the system temp directory, removed with everything in it at the end.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Writes a file (creating subfolders) and returns its path.
  std::string write(const std::string& name, std::span<const uint8_t> bytes) const;
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// A glTF document with one binary buffer that accessors are appended to.
struct GltfBuilder {
  nlohmann::json json;
  std::vector<uint8_t> bin;

  GltfBuilder();

  // Appends data as a new buffer view + accessor; returns the accessor index.
  int addAccessor(std::span<const float> values, const char* type, int components);
  int addIndices(std::span<const uint32_t> indices);
  // A mesh with one TRIANGLES primitive; uvs and normals may be empty. Returns the mesh index.
  int addMesh(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
              std::span<const glm::vec2> uvs, std::span<const uint32_t> indices, int material = -1);
  // A node (optionally with a mesh) listed as a root of scene 0. Returns the node index.
  int addRootNode(int mesh, nlohmann::json extra = nlohmann::json::object());

  // The single-triangle scene most malformed-file tests start from: one root node, one mesh.
  static GltfBuilder triangle();

  // The file texts: .gltf with the buffer as "<binName>" (or a data: URI when binName is
  // empty), and .glb with the buffer as its BIN chunk.
  std::string gltfText(const std::string& binName = "") const;
  std::vector<uint8_t> glbBytes() const;
  // Writes name.gltf + name.bin (or name.glb) into dir; returns the scene file's path.
  std::string writeGltf(const TempDir& dir, const std::string& name = "scene") const;
  std::string writeGlb(const TempDir& dir, const std::string& name = "scene") const;
};

// The triangle with material 0 whose base colour texture is one image at imageUri.
GltfBuilder texturedTriangle(const std::string& imageUri);

// A GLB container around arbitrary JSON text and BIN bytes (padded as the spec requires).
std::vector<uint8_t> makeGlb(const std::string& json, std::span<const uint8_t> bin);

// An RGBA8 PNG, encoded with stb_image_write.
std::vector<uint8_t> makePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba);

std::string base64(std::span<const uint8_t> bytes);

}  // namespace unilight::testing
