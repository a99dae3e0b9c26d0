#include "unilight/lights.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/light_motion_cpp.h"
#include "core/parallel.h"
#include "core/random.h"
#include "unilight/error.h"

namespace unilight {
namespace {

bool finite3(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string str3(glm::vec3 v) { return fmt::format("({}, {}, {})", v.x, v.y, v.z); }

glm::vec3 hueToRgb(float h) {
  float r = std::fabs(h * 6.0f - 3.0f) - 1.0f;
  float g = 2.0f - std::fabs(h * 6.0f - 2.0f);
  float b = 2.0f - std::fabs(h * 6.0f - 4.0f);
  return glm::clamp(glm::vec3(r, g, b), 0.0f, 1.0f);
}

}  // namespace

const char* lightTypeName(LightType type) {
  switch (type) {
    case LightType::Point: return "point";
    case LightType::Spot: return "spot";
    case LightType::Directional: return "directional";
  }
  return "unknown";
}

float effectiveRange(const PointLight& light, float threshold) {
  if (light.type == LightType::Directional) return kUnboundedRange;
  if (light.range > 0.0f) return light.range;
  float brightest = std::max({light.color.r, light.color.g, light.color.b}) * light.intensity;
  if (brightest <= 0.0f) return 0.0f;
  // Solve A2 d^2 + A1 d + A0 = brightest / threshold for the smallest d > 0 (the window falloff
  // always has a range; without one, glTF's inverse square is A2 = 1).
  double k = double(brightest) / double(threshold);
  double a0 = light.attenuation.x, a1 = light.attenuation.y, a2 = light.attenuation.z;
  double c = a0 - k;
  if (c >= 0.0) return 0.0f;  // below the threshold everywhere: the light adds nothing
  double d;
  if (a2 > 0.0) {
    d = (-a1 + std::sqrt(a1 * a1 - 4.0 * a2 * c)) / (2.0 * a2);
  } else if (a1 > 0.0) {
    d = -c / a1;
  } else {
    return kUnboundedRange;  // constant attenuation never falls off
  }
  return float(std::min(d, double(kUnboundedRange)));
}

void validateLight(const PointLight& l, size_t index) {
  auto fail = [&](const std::string& what) {
    throw Error(ErrorKind::InvalidArgument, fmt::format("light {}: {}", index, what));
  };
  if (l.type != LightType::Point && l.type != LightType::Spot && l.type != LightType::Directional)
    fail(fmt::format("type {} is not point (0), spot (1) or directional (2)", uint32_t(l.type)));
  if (l.falloff != LightFalloff::Attenuation && l.falloff != LightFalloff::InverseSquareWindow)
    fail(fmt::format("falloff {} is not attenuation (0) or the glTF window (1)", uint32_t(l.falloff)));
  if (!finite3(l.position)) fail("position " + str3(l.position) + " is not finite");
  if (!finite3(l.color) || l.color.r < 0 || l.color.g < 0 || l.color.b < 0)
    fail("colour " + str3(l.color) + " must be finite and >= 0");
  if (!std::isfinite(l.intensity) || l.intensity < 0)
    fail(fmt::format("intensity {} must be finite and >= 0", l.intensity));
  glm::vec3 a = l.attenuation;
  if (!finite3(a) || a.x < 0 || a.y < 0 || a.z < 0)
    fail("attenuation " + str3(a) + " must be finite and >= 0");
  if (a.x == 0 && a.y == 0 && a.z == 0)
    fail("attenuation A0 = A1 = A2 = 0 divides by zero (att = 1 / (A0 + A1 d + A2 d^2))");
  if (std::isnan(l.range) || std::isinf(l.range) || l.range < 0)
    fail(fmt::format("range {} must be finite and > 0 (or 0 to derive it)", l.range));
  if (l.falloff == LightFalloff::InverseSquareWindow && l.type != LightType::Directional && !(l.range > 0))
    fail("the glTF window falloff needs a range > 0");
  if (l.type != LightType::Point) {
    // Squared length in double: a finite float vector's can overflow a float.
    const double lengthSquared = glm::dot(glm::dvec3(l.direction), glm::dvec3(l.direction));
    if (!finite3(l.direction) || !(lengthSquared > 1e-24))
      fail("direction " + str3(l.direction) + " must be finite and not zero");
  }
  if (l.type == LightType::Spot) {
    const float inner = l.innerConeAngle, outer = l.outerConeAngle;
    constexpr float kHalfPi = 1.57079633f;
    if (!std::isfinite(inner) || !std::isfinite(outer) || !(inner >= 0.0f) || !(inner < outer) ||
        !(outer <= kHalfPi))
      fail(fmt::format("cone angles inner {} and outer {} must satisfy 0 <= inner < outer <= pi/2 (radians)",
                       inner, outer));
  }
  const LightMotion& m = l.motion;
  for (float v : {m.orbitRadius, m.orbitSpeed, m.orbitPhase, m.bobHeight, m.bobSpeed, m.bobPhase})
    if (!std::isfinite(v)) fail("motion parameters must be finite");
}

LightTypeCounts countLightTypes(std::span<const PointLight> lights) {
  LightTypeCounts counts;
  for (const PointLight& l : lights) {
    if (l.type == LightType::Spot) ++counts.spot;
    else if (l.type == LightType::Directional) ++counts.directional;
    else ++counts.point;
  }
  return counts;
}

std::string describeLightTypes(std::span<const PointLight> lights) {
  const LightTypeCounts counts = countLightTypes(lights);
  std::string out;
  for (auto [n, name] : {std::pair{counts.point, "point"}, {counts.spot, "spot"}, {counts.directional, "directional"}})
    if (n > 0) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", n, name);
  return out.empty() ? "no lights" : out;
}

LightSet::LightSet(std::vector<PointLight> lights) : lights_(std::move(lights)) {}

uint64_t LightSet::nextRevision() {
  static std::atomic<uint64_t> counter{0};
  return ++counter;
}

namespace {
// Changes a set remembers: beyond them, a GPU copy that old is uploaded whole.
constexpr size_t kMaxRecordedChanges = 4096;
}  // namespace

void LightSet::recordChange(uint32_t first, uint32_t count) {
  revision_ = nextRevision();
  if (changes_.size() >= kMaxRecordedChanges) {  // forget the older half
    const size_t drop = changes_.size() / 2;
    recordStart_ = changes_[drop - 1].revision;
    changes_.erase(changes_.begin(), changes_.begin() + ptrdiff_t(drop));
  }
  changes_.push_back({revision_, {first, count}});
}

void LightSet::add(const PointLight& light) {
  lights_.push_back(light);
  recordChange(uint32_t(lights_.size() - 1), 1);
}

void LightSet::set(size_t i, const PointLight& light) {
  if (i >= lights_.size())
    throw Error(ErrorKind::InvalidArgument, fmt::format("LightSet::set: light {} of a set of {}", i, lights_.size()));
  lights_[i] = light;
  recordChange(uint32_t(i), 1);
}

std::span<PointLight> LightSet::edit(size_t first, size_t count) {
  if (first > lights_.size() || count > lights_.size() - first)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("LightSet::edit: lights {}..{} of a set of {}", first, first + count, lights_.size()));
  recordChange(uint32_t(first), uint32_t(count));
  return std::span<PointLight>(lights_).subspan(first, count);
}

std::optional<std::vector<LightRange>> LightSet::changesSince(uint64_t revision) const {
  if (revision == revision_) return std::vector<LightRange>{};
  // Revisions are process-wide and increase: the changes after `revision`, if it is in the record.
  size_t from = 0;
  if (revision != recordStart_) {
    auto it = std::find_if(changes_.begin(), changes_.end(), [&](const Change& c) { return c.revision == revision; });
    if (it == changes_.end()) return std::nullopt;
    from = size_t(it - changes_.begin()) + 1;
  }
  std::vector<LightRange> ranges;
  for (size_t k = from; k < changes_.size(); ++k)
    if (changes_[k].lights.count > 0) ranges.push_back(changes_[k].lights);
  std::sort(ranges.begin(), ranges.end(), [](LightRange a, LightRange b) { return a.first < b.first; });
  std::vector<LightRange> merged;
  for (LightRange r : ranges) {
    if (!merged.empty() && r.first <= merged.back().first + merged.back().count) {
      LightRange& m = merged.back();
      m.count = std::max(m.first + m.count, r.first + r.count) - m.first;
    } else {
      merged.push_back(r);
    }
  }
  return merged;
}

void LightSet::validate(size_t first, size_t count) const {
  if (first > lights_.size() || count > lights_.size() - first)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("LightSet::validate: lights {}..{} of a set of {}", first, first + count, lights_.size()));
  for (size_t i = first; i < first + count; ++i) validateLight(lights_[i], i);
}

void LightSet::validate() const {
  if (lights_.size() > kMaxLights)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("{} lights requested; at most {} are supported", lights_.size(), kMaxLights));
  // Throws for the first bad light in index order, whichever thread finds it first.
  std::atomic<size_t> firstBad{lights_.size()};
  core::parallelFor(lights_.size(), 65536, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end && i < firstBad.load(); ++i) {
      try {
        validateLight(lights_[i], i);
      } catch (const Error&) {
        size_t cur = firstBad.load();
        while (i < cur && !firstBad.compare_exchange_weak(cur, i)) {}
        return;
      }
    }
  });
  if (firstBad.load() < lights_.size()) validateLight(lights_[firstBad.load()], firstBad.load());
}

glm::vec3 LightSet::positionAt(size_t i, double t) const {
  return glm::vec3(motion::lightPositionAt(motion::packMotion(glm::vec4(lights_[i].position, 0.0f), lights_[i].motion), float(t)));
}

LightSet LightSet::procedural(const ProceduralLightOptions& o, glm::vec3 lo, glm::vec3 hi) {
  if (o.count > kMaxLights)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("--lights {}: at most {} lights are supported", o.count, kMaxLights));
  if (!std::isfinite(o.radius) || o.radius < 0)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("light radius {} must be finite and > 0 (0 derives it)", o.radius));
  if (!std::isfinite(o.intensity) || o.intensity < 0)
    throw Error(ErrorKind::InvalidArgument,
                fmt::format("light intensity {} must be finite and >= 0", o.intensity));
  core::Random rng(o.seed);
  // Inverse-linear lights sum roughly as count x intensity / distance: scale so the image keeps
  // about the same exposure from a few lights to many.
  float intensity = o.intensity > 0.0f ? o.intensity
                                       : 3.0f / std::sqrt(float(std::max<uint64_t>(o.count, 1)));
  glm::vec3 extent = hi - lo;
  std::vector<PointLight> lights;
  lights.reserve(o.count);
  for (uint64_t i = 0; i < o.count; ++i) {
    PointLight l;
    l.position = lo + glm::vec3(rng.uniform(0.05f, 0.95f), rng.uniform(0.04f, 0.6f),
                                rng.uniform(0.05f, 0.95f)) * extent;
    l.color = glm::mix(glm::vec3(1.0f), hueToRgb(rng.uniform()), 0.65f);
    l.intensity = intensity;
    l.attenuation = o.attenuation;
    l.range = o.radius;
    if (o.animate) {
      l.motion.orbitRadius = rng.uniform(0.02f, 0.08f) * std::max(extent.x, extent.z);
      l.motion.orbitSpeed = rng.uniform(0.3f, 1.2f) * (rng.uniform() < 0.5f ? -1.0f : 1.0f);
      l.motion.orbitPhase = rng.uniform(0.0f, 6.2831853f);
      l.motion.bobHeight = rng.uniform(0.0f, 0.08f) * extent.y;
      l.motion.bobSpeed = rng.uniform(0.5f, 2.0f);
      l.motion.bobPhase = rng.uniform(0.0f, 6.2831853f);
    }
    lights.push_back(l);
  }
  return LightSet(std::move(lights));
}

}  // namespace unilight
