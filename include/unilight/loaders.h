// Scene and light files: glTF 2.0 (.gltf + .bin + images, .glb, data: URIs) and the lights JSON
// format (docs/lights-file.md). Both treat their input as untrusted: every malformed or unsafe file
// is reported as Error(ErrorKind::InvalidFile, "<file>: <what was wrong>"), an unreadable one as
// ErrorKind::Io; the loaders never read outside the scene's folder. docs/gltf-loader.md describes
// what is loaded, what is skipped with a warning and why.
//
//   std::vector<std::string> warnings;
//   unilight::Scene scene = unilight::loadGltfScene("scenes/room.gltf", {.warnings = &warnings});
//   unilight::LightSet lights = unilight::loadLightsFile("scenes/room-lights.json");
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "unilight/error.h"
#include "unilight/lights.h"
#include "unilight/scene.h"

namespace unilight {

struct GltfLoadOptions {
  // Largest texture side accepted, in texels; the renderer passes the device's limit. A larger
  // image is an error that names its size and this limit.
  uint32_t maxTextureSize = 16384;
  // Bounds on what one file may make the loader allocate; checked before allocating.
  uint64_t maxGeometryBytes = 2ull << 30;  // flattened vertices + indices
  uint64_t maxTextureBytes = 4ull << 30;   // decoded RGBA8 texels, all mips of all textures
  uint64_t maxFileBytes = 2ull << 30;      // any one file read: .gltf/.glb, .bin, image (< 4 GiB)
  // Draws are split into spatially coherent chunks of at most this many triangles.
  uint32_t maxTrianglesPerChunk = 4096;
  // Compute tangents even where the file has TANGENT (to compare the two; off for rendering).
  bool ignoreFileTangents = false;
  // Receives one line per thing skipped or approximated (spot lights, line primitives, ...).
  std::vector<std::string>* warnings = nullptr;
};

// Loads a glTF 2.0 scene and flattens it to world space: node transforms baked into the vertices,
// one copy of a mesh per node that instances it, draws split into chunks with tight bounds,
// textures decoded to RGBA8 with full mip chains (textures 0 and 1 are the white and flat-normal
// defaults), the first perspective camera as scene.camera and KHR_lights_punctual point lights as
// scene.lights. A .glb is told from a .gltf by its extension (any other extension: by content).
// Throws Error(InvalidFile) for a malformed or unsafe file, Error(Io) when it cannot be read.
Scene loadGltfScene(const std::string& path, const GltfLoadOptions& options = {});

enum class GltfFormat {
  Detect,  // binary if the bytes start with the GLB magic "glTF"
  Binary,  // .glb
  Text,    // .gltf (JSON)
};

// The same loader for a file already in memory. `name` stands for the file in error messages;
// relative URIs are resolved inside `baseDir`, and with an empty baseDir every external URI is
// rejected (only data: URIs and a GLB's own BIN chunk are read).
Scene loadGltfSceneFromMemory(std::span<const uint8_t> bytes, const std::string& name,
                              GltfFormat format, const std::string& baseDir = "",
                              const GltfLoadOptions& options = {});

// Largest lights file accepted; 1,048,576 fully specified lights take about 300 MiB of JSON.
inline constexpr uint64_t kMaxLightsFileBytes = 512ull << 20;

// Loads a lights file (docs/lights-file.md): {"lights": [{"position": [x, y, z], ...}, ...]}.
// Missing fields take PointLight's defaults; unknown keys, wrong types, more than kMaxLights lights
// and lights that fail validateLight are errors naming the file and the light.
// The file is parsed as a stream (never as one JSON tree) and the count is checked as each light
// starts, so memory stays proportional to the lights kept.
LightSet loadLightsFile(const std::string& path);

// The same parser for bytes already in memory (the fuzz target's entry point); `name` stands for
// the file in error messages.
LightSet loadLightsFromMemory(std::span<const uint8_t> bytes, const std::string& name);

}  // namespace unilight
