#include "core/loaders/gltf_prevalidate.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "core/loaders/file_access.h"
#include "core/loaders/loader_util.h"

namespace unilight::loaders {

namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;     // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;      // "BIN\0"
constexpr size_t kGlbHeaderBytes = 12;
constexpr size_t kChunkHeaderBytes = 8;

uint32_t readLe32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

}  // namespace

GlbChunks splitGlb(std::span<const uint8_t> bytes, const std::string& fileName) {
  if (bytes.size() < kGlbHeaderBytes)
    failFile(fileName, fmt::format("truncated .glb: {} bytes, the GLB header alone needs {}",
                                   bytes.size(), kGlbHeaderBytes));
  uint32_t magic = readLe32(bytes.data());
  if (magic != kGlbMagic)
    failFile(fileName, fmt::format("not a binary glTF: wrong magic 0x{:08x} (expected 0x{:08x}, \"glTF\")",
                                   magic, kGlbMagic));
  uint32_t version = readLe32(bytes.data() + 4);
  if (version != 2) failFile(fileName, fmt::format("unsupported GLB version {} (expected 2)", version));
  uint64_t length = readLe32(bytes.data() + 8);
  if (length > bytes.size())
    failFile(fileName, fmt::format("truncated .glb: the header says {} bytes but the file has {}",
                                   length, bytes.size()));
  if (length < bytes.size())
    failFile(fileName, fmt::format("the GLB header says {} bytes but the file has {}", length,
                                   bytes.size()));
  GlbChunks chunks;
  uint64_t offset = kGlbHeaderBytes;
  for (int index = 0; offset < length; ++index) {
    if (length - offset < kChunkHeaderBytes)
      failFile(fileName, fmt::format("truncated .glb: chunk {} at byte {} has no room for its header",
                                     index, offset));
    uint64_t chunkLength = readLe32(bytes.data() + offset);
    uint32_t chunkType = readLe32(bytes.data() + offset + 4);
    uint64_t dataOffset = offset + kChunkHeaderBytes;
    if (chunkLength > length - dataOffset)
      failFile(fileName, fmt::format("truncated .glb: chunk {} claims {} bytes at byte {}, past the "
                                     "end of the {}-byte file", index, chunkLength, dataOffset, length));
    std::span<const uint8_t> data = bytes.subspan(size_t(dataOffset), size_t(chunkLength));
    if (index == 0) {
      if (chunkType != kChunkJson)
        failFile(fileName, fmt::format("the first GLB chunk has type 0x{:08x}, not JSON", chunkType));
      if (chunkLength == 0) failFile(fileName, "the GLB JSON chunk is empty");
      chunks.json = data;
    } else if (index == 1 && chunkType == kChunkBin) {
      chunks.bin = data;
    }  // The spec lets readers ignore chunks of other types.
    offset = dataOffset + chunkLength;
    // The spec requires every chunk to start and end on a 4-byte boundary (writers pad).
    if (offset % 4 != 0)
      failFile(fileName, fmt::format("GLB chunk {} ends at byte {}, not on a 4-byte boundary", index,
                                     offset));
  }
  if (chunks.json.empty()) failFile(fileName, "truncated .glb: no JSON chunk");
  return chunks;
}

void checkJsonNesting(std::span<const uint8_t> json, const std::string& fileName) {
  size_t depth = 0;
  bool inString = false;
  for (size_t i = 0; i < json.size(); ++i) {
    uint8_t c = json[i];
    if (inString) {
      if (c == '\\') ++i;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        failFile(fileName, fmt::format("JSON nests deeper than {} levels (at byte {})", kMaxJsonDepth, i));
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

void checkJsonText(std::span<const uint8_t> json, const std::string& fileName) {
  const auto nul = std::find(json.begin(), json.end(), uint8_t(0));
  if (nul != json.end())
    failFile(fileName, fmt::format("byte {} of the JSON is a NUL byte; JSON text has none (the text may be "
                                   "followed by garbage)", nul - json.begin()));
  checkJsonNesting(json, fileName);
}

namespace {

class BudgetSax : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit BudgetSax(const std::string& fileName) : fileName_(fileName) {}

  bool null() override { return count(false); }
  bool boolean(bool) override { return count(false); }
  bool number_integer(number_integer_t) override { return count(false); }
  bool number_unsigned(number_unsigned_t) override { return count(false); }
  bool number_float(number_float_t, const string_t&) override { return count(false); }
  bool string(string_t&) override { return count(false); }
  bool binary(binary_t&) override { return count(false); }
  bool start_object(std::size_t) override { return count(true); }
  bool start_array(std::size_t) override { return count(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Kind here = open_.empty() ? Kind::Plain : open_.back();
    if (here == Kind::Plain && (k == "extras" || k == "extensions"))
      next_ = k == "extras" ? Kind::Unread : Kind::Extensions;
    else if (here == Kind::Extensions)
      next_ = k == "KHR_lights_punctual" ? Kind::Plain : Kind::Unread;
    return count(false, /*isKey=*/true);
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    failFile(fileName_, fmt::format("invalid JSON: {}", e.what()));
  }

 private:
  // Plain: read by the loader. Extensions: an "extensions" object, whose members are Unread
  // except KHR_lights_punctual. Unread: inside "extras" or an extension the loader ignores.
  enum class Kind : uint8_t { Plain, Extensions, Unread };

  bool count(bool opens, bool isKey = false) {
    Kind here = open_.empty() ? Kind::Plain : open_.back();
    Kind kind = isKey ? here : next_ != Kind::Plain ? next_ : here == Kind::Extensions ? Kind::Plain : here;
    if (!isKey) next_ = Kind::Plain;
    if (++values_ > kMaxGltfJsonValues)
      failFile(fileName_, fmt::format("the JSON holds more than {} values and keys, the limit", kMaxGltfJsonValues));
    if (kind == Kind::Unread && ++unread_ > kMaxGltfExtraValues)
      failFile(fileName_, fmt::format("\"extras\" and unsupported extensions hold more than {} JSON values and "
                                      "keys, the limit (the loader reads none of them)", kMaxGltfExtraValues));
    if (opens) open_.push_back(kind);
    return true;
  }
  bool close() {
    if (!open_.empty()) open_.pop_back();
    return true;
  }

  const std::string& fileName_;
  std::vector<Kind> open_;
  Kind next_ = Kind::Plain;
  uint64_t values_ = 0, unread_ = 0;
};

}  // namespace

void checkGltfJsonBudget(std::span<const uint8_t> json, const std::string& fileName) {
  BudgetSax sax(fileName);
  nlohmann::json::sax_parse(json.begin(), json.end(), &sax);
}

namespace {

// A URI of buffer or image `what` must be a data: URI tinygltf can decode, or (when external
// files are allowed) a relative path that stays inside the scene folder.
void checkUri(const std::string& fileName, const std::string& what, const std::string& uri,
              bool allowExternalFiles) {
  if (uri.rfind("data:", 0) == 0) {
    if (!tinygltf::IsDataURI(uri))
      failFile(fileName, fmt::format("{}: unsupported data URI {} (base64 with type "
                                     "application/octet-stream, application/gltf-buffer, image/png, "
                                     "image/jpeg, ... expected)", what, quoteForMessage(uri, 60)));
    return;
  }
  if (!allowExternalFiles)
    failFile(fileName, fmt::format("{}: external URI {} cannot be opened: the file was loaded from "
                                   "memory without a folder", what, quoteForMessage(uri)));
  std::string reason = unsafeRelativeUriReason(decodeUriLikeTinygltf(uri));
  if (!reason.empty())
    failFile(fileName, fmt::format("{}: URI {} {}; only relative paths inside the scene's folder "
                                   "and data: URIs are allowed", what, quoteForMessage(uri), reason));
}

// tinygltf reads an index as static_cast<int>(get<int64_t>()); mirror it so that we judge the
// index it will use.
std::optional<int> indexLikeTinygltf(const nlohmann::json& object, const char* key) {
  auto it = object.find(key);
  if (it == object.end() || !(it->is_number_integer())) return std::nullopt;
  return static_cast<int>(it->get<int64_t>());
}

std::optional<uint64_t> unsignedMember(const nlohmann::json& object, const char* key) {
  auto it = object.find(key);
  if (it == object.end() || !it->is_number_unsigned()) return std::nullopt;
  return it->get<uint64_t>();
}

}  // namespace

void prevalidateGltfJson(std::span<const uint8_t> json, const std::string& fileName,
                         bool allowExternalFiles) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json.begin(), json.end());
  } catch (const nlohmann::json::exception& e) {
    failFile(fileName, fmt::format("invalid JSON: {}", e.what()));
  }
  if (!doc.is_object()) failFile(fileName, "the JSON's top level is not an object");
  // tinygltf skips a value of the wrong type here, so a required extension given as a string
  // would be ignored and the file drawn without it.
  for (const char* key : {"extensionsRequired", "extensionsUsed"}) {
    auto list = doc.find(key);
    if (list == doc.end()) continue;
    if (!list->is_array())
      failFile(fileName, fmt::format("{} must be an array of extension names, not {}", key, list->type_name()));
    for (size_t i = 0; i < list->size(); ++i)
      if (!(*list)[i].is_string())
        failFile(fileName, fmt::format("{}[{}] must be a string (an extension name), not {}", key, i,
                                       (*list)[i].type_name()));
  }

  std::vector<std::optional<uint64_t>> bufferBytes;
  if (auto buffers = doc.find("buffers"); buffers != doc.end() && buffers->is_array()) {
    for (size_t i = 0; i < buffers->size(); ++i) {
      const nlohmann::json& buffer = (*buffers)[i];
      if (!buffer.is_object()) failFile(fileName, fmt::format("buffer {} is not a JSON object", i));
      bufferBytes.push_back(unsignedMember(buffer, "byteLength"));
      if (auto uri = buffer.find("uri"); uri != buffer.end() && uri->is_string())
        checkUri(fileName, fmt::format("buffer {}", i), uri->get<std::string>(), allowExternalFiles);
    }
  }
  if (auto images = doc.find("images"); images != doc.end() && images->is_array()) {
    for (size_t i = 0; i < images->size(); ++i) {
      const nlohmann::json& image = (*images)[i];
      if (!image.is_object()) continue;  // tinygltf rejects it
      if (auto uri = image.find("uri"); uri != image.end() && uri->is_string())
        checkUri(fileName, fmt::format("image {}", i), uri->get<std::string>(), allowExternalFiles);
    }
  }
  // tinygltf hands an image's buffer view to the image loader as a raw pointer and length
  // without checking them against the buffer, so every view must fit before it parses.
  if (auto views = doc.find("bufferViews"); views != doc.end() && views->is_array()) {
    for (size_t i = 0; i < views->size(); ++i) {
      const nlohmann::json& view = (*views)[i];
      if (!view.is_object()) continue;  // tinygltf rejects it
      std::optional<int> buffer = indexLikeTinygltf(view, "buffer");
      std::optional<uint64_t> byteLength = unsignedMember(view, "byteLength");
      if (!buffer || !byteLength || *buffer < 0 || size_t(*buffer) >= bufferBytes.size() ||
          !bufferBytes[size_t(*buffer)])
        continue;  // not a view tinygltf accepts; it or the loader reports it
      uint64_t byteOffset = unsignedMember(view, "byteOffset").value_or(0);
      uint64_t available = *bufferBytes[size_t(*buffer)];
      if (byteOffset > available || *byteLength > available - byteOffset)
        failFile(fileName, fmt::format("buffer view {}: byteOffset {} + byteLength {} runs past the "
                                       "end of buffer {} ({} bytes)", i, byteOffset, *byteLength,
                                       *buffer, available));
    }
  }
}

}  // namespace unilight::loaders
