// The lighting techniques, as a typed ID. Names are the CLI's ("visibility-compute"); the list and
// its descriptions come from the library's one registry, so CLI, viewer and tests agree.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace unilight {

enum class Technique : uint32_t {
  Auto,               // resolved by Engine::resolveAuto: the fastest measured on this kind of device
  Vertex,             // per-vertex lighting, every light
  Normalmap,          // normal-mapped forward passes, K lights a pass
  Unified,            // the article's per-pixel loop over every light (brute force)
  UnifiedCulled,      // the per-pixel loop over per-draw light lists culled on the CPU
  Tiled,              // Forward+: depth pre-pass, 16x16 tiles culled in compute
  Clustered,          // 32x32 tiles x 24 depth slices culled in compute, no pre-pass
  Deferred,           // G-buffer raster, tiled culling and lighting in compute
  Visibility,         // visibility buffer, tiled culling, attribute fetch and lighting in compute
  VisibilityCompute,  // visibility, with the raster in compute too (64-bit atomics)
};

// "auto", "vertex", ..., "visibility-compute".
std::string_view techniqueName(Technique technique);
// The technique of a name, or nullopt for an unknown one ("auto" gives Technique::Auto).
std::optional<Technique> parseTechnique(std::string_view name);
// The nine techniques (not Auto), in the order the CLI lists them.
std::span<const Technique> allTechniques();
// One line on what the technique does ("" for Auto's own line).
std::string_view techniqueDescription(Technique technique);
// True for the techniques that cull lights (and so support the light-count view).
bool techniqueIsCulled(Technique technique);

}  // namespace unilight
