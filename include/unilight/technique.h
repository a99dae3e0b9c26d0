// The lighting techniques, as a typed ID. Names are the CLI's ("visibility-compute"); the list
// (unilight/techniques.inc) and its descriptions come from the library's one registry, so CLI,
// viewer and tests agree.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace unilight {

enum class Technique : uint32_t {
  Auto,  // resolved by Engine::resolveAuto: the fastest measured on this kind of device
#define UNILIGHT_TECHNIQUE(id) id,
#include "unilight/techniques.inc"  // Vertex, Normalmap, ..., VisibilityCompute: one line each
#undef UNILIGHT_TECHNIQUE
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
