// name -> factory for every technique; the CLI, the bench and the tests all read this list. The
// list is unilight/techniques.inc; each entry's name, description and factory are its folder's.
#include <algorithm>
#include <optional>
#include <span>
#include <string_view>

#include "techniques/technique.h"
#include "unilight/technique.h"

namespace unilight::techniques {

const std::vector<TechniqueInfo>& registry() {
  auto entry = [](unilight::Technique id, TechniqueInfo info) {
    info.id = id;
    return info;
  };
  static const std::vector<TechniqueInfo> kTechniques = {
#define UNILIGHT_TECHNIQUE(id) entry(unilight::Technique::id, describe##id()),
#include "unilight/techniques.inc"
#undef UNILIGHT_TECHNIQUE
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
