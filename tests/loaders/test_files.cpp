#include "test_files.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include <stb_image_write.h>

namespace unilight::testing {

namespace fs = std::filesystem;

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "unilight-loader-test-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, std::span<const uint8_t> bytes) const {
  fs::path file = path_ / name;
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  // UNILIGHT_DUMP_TEST_FILES=DIR keeps a copy of every file a test writes (the fuzz corpora are
  // grown from them: fuzz/README.md).
  if (const char* dump = std::getenv("UNILIGHT_DUMP_TEST_FILES")) {
    static int counter = 0;
    const fs::path copy = fs::path(dump) / (std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
                                            fs::path(name).filename().string());
    std::ofstream(copy, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                std::streamsize(bytes.size()));
  }
  return file.string();
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  return write(name, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

GltfBuilder::GltfBuilder() {
  json = {{"asset", {{"version", "2.0"}}},
          {"scene", 0},
          {"scenes", {{{"nodes", nlohmann::json::array()}}}},
          {"nodes", nlohmann::json::array()},
          {"meshes", nlohmann::json::array()},
          {"accessors", nlohmann::json::array()},
          {"bufferViews", nlohmann::json::array()},
          {"buffers", {{{"byteLength", 0}}}}};
}

int GltfBuilder::addAccessor(std::span<const float> values, const char* type, int components) {
  while (bin.size() % 4) bin.push_back(0);
  size_t offset = bin.size();
  bin.resize(offset + values.size_bytes());
  std::memcpy(bin.data() + offset, values.data(), values.size_bytes());
  json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size_bytes()}});
  nlohmann::json accessor = {{"bufferView", json["bufferViews"].size() - 1},
                             {"componentType", 5126},
                             {"count", values.size() / size_t(components)},
                             {"type", type}};
  if (std::string(type) == "VEC3" && !values.empty()) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (size_t i = 0; i + 2 < values.size(); i += 3) {
      lo = glm::min(lo, glm::vec3(values[i], values[i + 1], values[i + 2]));
      hi = glm::max(hi, glm::vec3(values[i], values[i + 1], values[i + 2]));
    }
    accessor["min"] = {lo.x, lo.y, lo.z};
    accessor["max"] = {hi.x, hi.y, hi.z};
  }
  json["accessors"].push_back(accessor);
  json["buffers"][0]["byteLength"] = bin.size();
  return int(json["accessors"].size() - 1);
}

int GltfBuilder::addIndices(std::span<const uint32_t> indices) {
  while (bin.size() % 4) bin.push_back(0);
  size_t offset = bin.size();
  bin.resize(offset + indices.size_bytes());
  std::memcpy(bin.data() + offset, indices.data(), indices.size_bytes());
  json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", indices.size_bytes()}});
  json["accessors"].push_back({{"bufferView", json["bufferViews"].size() - 1},
                               {"componentType", 5125},
                               {"count", indices.size()},
                               {"type", "SCALAR"}});
  json["buffers"][0]["byteLength"] = bin.size();
  return int(json["accessors"].size() - 1);
}

int GltfBuilder::addMesh(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                         std::span<const glm::vec2> uvs, std::span<const uint32_t> indices, int material) {
  nlohmann::json attributes;
  attributes["POSITION"] = addAccessor(std::span(&positions[0].x, positions.size() * 3), "VEC3", 3);
  if (!normals.empty()) attributes["NORMAL"] = addAccessor(std::span(&normals[0].x, normals.size() * 3), "VEC3", 3);
  if (!uvs.empty()) attributes["TEXCOORD_0"] = addAccessor(std::span(&uvs[0].x, uvs.size() * 2), "VEC2", 2);
  nlohmann::json primitive = {{"attributes", attributes}};
  if (!indices.empty()) primitive["indices"] = addIndices(indices);
  if (material >= 0) primitive["material"] = material;
  json["meshes"].push_back({{"primitives", {primitive}}});
  return int(json["meshes"].size() - 1);
}

int GltfBuilder::addRootNode(int mesh, nlohmann::json extra) {
  nlohmann::json node = std::move(extra);
  if (mesh >= 0) node["mesh"] = mesh;
  json["nodes"].push_back(node);
  int index = int(json["nodes"].size() - 1);
  json["scenes"][0]["nodes"].push_back(index);
  return index;
}

GltfBuilder GltfBuilder::triangle() {
  GltfBuilder b;
  const glm::vec3 positions[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const glm::vec3 normals[] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const glm::vec2 uvs[] = {{0, 1}, {1, 1}, {0, 0}};
  const uint32_t indices[] = {0, 1, 2};
  b.addRootNode(b.addMesh(positions, normals, uvs, indices));
  return b;
}

GltfBuilder texturedTriangle(const std::string& imageUri) {
  GltfBuilder b = GltfBuilder::triangle();
  b.json["images"] = {{{"uri", imageUri}}};
  b.json["textures"] = {{{"source", 0}}};
  b.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  b.json["meshes"][0]["primitives"][0]["material"] = 0;
  return b;
}

std::string GltfBuilder::gltfText(const std::string& binName) const {
  nlohmann::json out = json;
  out["buffers"][0]["uri"] = binName.empty() ? "data:application/octet-stream;base64," + base64(bin) : binName;
  return out.dump();
}

std::vector<uint8_t> GltfBuilder::glbBytes() const { return makeGlb(json.dump(), bin); }

std::string GltfBuilder::writeGltf(const TempDir& dir, const std::string& name) const {
  dir.write(name + ".bin", bin);
  return dir.write(name + ".gltf", gltfText(name + ".bin"));
}

std::string GltfBuilder::writeGlb(const TempDir& dir, const std::string& name) const {
  return dir.write(name + ".glb", glbBytes());
}

std::vector<uint8_t> makeGlb(const std::string& jsonText, std::span<const uint8_t> bin) {
  std::vector<uint8_t> out;
  auto put32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
  };
  std::string jsonChunk = jsonText;
  while (jsonChunk.size() % 4) jsonChunk += ' ';
  std::vector<uint8_t> binChunk(bin.begin(), bin.end());
  while (binChunk.size() % 4) binChunk.push_back(0);
  uint32_t length = uint32_t(12 + 8 + jsonChunk.size() + (binChunk.empty() ? 0 : 8 + binChunk.size()));
  put32(0x46546C67);
  put32(2);
  put32(length);
  put32(uint32_t(jsonChunk.size()));
  put32(0x4E4F534A);
  out.insert(out.end(), jsonChunk.begin(), jsonChunk.end());
  if (!binChunk.empty()) {
    put32(uint32_t(binChunk.size()));
    put32(0x004E4942);
    out.insert(out.end(), binChunk.begin(), binChunk.end());
  }
  return out;
}

std::vector<uint8_t> makePng(uint32_t width, uint32_t height, std::span<const uint8_t> rgba) {
  std::vector<uint8_t> out;
  auto append = [](void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<uint8_t>*>(context);
    bytes->insert(bytes->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  if (!stbi_write_png_to_func(append, &out, int(width), int(height), 4, rgba.data(), int(width * 4)))
    throw std::runtime_error("stbi_write_png_to_func failed");
  return out;
}

std::string base64(std::span<const uint8_t> bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];
    for (int k = 3; k >= 0; --k) out += kAlphabet[(v >> (6 * k)) & 63];
  }
  if (i + 1 == bytes.size()) {
    uint32_t v = uint32_t(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

}  // namespace unilight::testing
