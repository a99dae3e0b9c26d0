// name -> factory for every technique; the CLI, the bench and the tests all read this list.
#include <algorithm>
#include <optional>
#include <span>
#include <string_view>

#include "techniques/technique.h"
#include "unilight/technique.h"

namespace unilight::techniques {

std::unique_ptr<LightingTechnique> createVertexTechnique();
std::unique_ptr<LightingTechnique> createNormalMapTechnique();
std::unique_ptr<LightingTechnique> createUnifiedTechnique();
std::unique_ptr<LightingTechnique> createUnifiedCulledTechnique();
std::unique_ptr<LightingTechnique> createTiledTechnique();
std::unique_ptr<LightingTechnique> createClusteredTechnique();
std::unique_ptr<LightingTechnique> createDeferredTechnique();
std::unique_ptr<LightingTechnique> createVisibilityTechnique();
std::unique_ptr<LightingTechnique> createVisibilityComputeTechnique();

const std::vector<TechniqueInfo>& registry() {
  using T = unilight::Technique;
  static const std::vector<TechniqueInfo> kTechniques = {
      {T::Vertex, "vertex", "per-vertex lighting: the vertex shader loops over all lights", false,
       createVertexTechnique},
      {T::Normalmap, "normalmap",
       "tangent-space normal mapping, K lights a pass in interpolators, ceil(N/K) additive passes", false,
       createNormalMapTechnique},
      {T::Unified, "unified", "the article's unified per-pixel loop over every light in one pass (brute force)",
       false, createUnifiedTechnique},
      {T::UnifiedCulled, "unified-culled",
       "the unified loop over per-object light lists culled on the CPU against each draw's bounds", true,
       createUnifiedCulledTechnique},
      {T::Tiled, "tiled",
       "Forward+: depth pre-pass, lights culled per 16x16 tile (depth bounds, 2.5D mask) in compute", true,
       createTiledTechnique},
      {T::Clustered, "clustered",
       "lights culled per 32x32 tile x 24 exponential depth slices in compute; no depth pre-pass", true,
       createClusteredTechnique},
      {T::Deferred, "deferred",
       "G-buffer raster, then tiled culling and all lighting in compute (the fast path where "
       "fragment units are scarce)",
       true, createDeferredTechnique},
      {T::Visibility, "visibility",
       "visibility buffer (triangle ids only in raster), then tiled culling and all attribute "
       "fetch, texturing and lighting in compute",
       true, createVisibilityTechnique},
      {T::VisibilityCompute, "visibility-compute",
       "visibility, with the raster in compute too (exact integer edge functions, 64-bit "
       "atomics): no pass on the graphics units",
       true, createVisibilityComputeTechnique},
  };
  return kTechniques;
}

const TechniqueInfo* findTechnique(unilight::Technique id) {
  const auto& r = registry();
  auto it = std::find_if(r.begin(), r.end(), [&](const TechniqueInfo& t) { return t.id == id; });
  return it == r.end() ? nullptr : &*it;
}

}  // namespace unilight::techniques

namespace unilight {

std::string_view techniqueName(Technique technique) {
  if (technique == Technique::Auto) return "auto";
  const auto* t = techniques::findTechnique(technique);
  return t ? std::string_view(t->name) : std::string_view("unknown");
}

std::optional<Technique> parseTechnique(std::string_view name) {
  if (name == "auto") return Technique::Auto;
  for (const auto& t : techniques::registry())
    if (t.name == name) return t.id;
  return std::nullopt;
}

std::span<const Technique> allTechniques() {
  static const std::vector<Technique> kAll = [] {
    std::vector<Technique> all;
    for (const auto& t : techniques::registry()) all.push_back(t.id);
    return all;
  }();
  return kAll;
}

std::string_view techniqueDescription(Technique technique) {
  if (technique == Technique::Auto) return "the fastest technique measured on this kind of device";
  const auto* t = techniques::findTechnique(technique);
  return t ? std::string_view(t->description) : std::string_view();
}

bool techniqueIsCulled(Technique technique) {
  const auto* t = techniques::findTechnique(technique);
  return t && t->culled;
}

}  // namespace unilight
