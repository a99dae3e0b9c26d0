// Lights: what a light is (point, spot or directional), how it moves, and the procedural light sets
// of the built-in scene.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace unilight {

// Deterministic motion: the light circles its base position in the horizontal plane and bobs
// vertically. All zero means a static light.
struct LightMotion {
  float orbitRadius = 0.0f;   // metres
  float orbitSpeed = 0.0f;    // radians per second
  float orbitPhase = 0.0f;    // radians
  float bobHeight = 0.0f;     // metres
  float bobSpeed = 0.0f;      // radians per second
  float bobPhase = 0.0f;      // radians
};

// The three kinds of light of glTF's KHR_lights_punctual.
enum class LightType : uint32_t {
  Point = 0,        // shines in every direction from its position
  Spot = 1,         // shines along `direction` from its position, in a cone (innerConeAngle, outerConeAngle)
  Directional = 2,  // shines along `direction` from infinitely far: no position, no falloff, no range
};

// How a point or spot light falls off with distance d.
enum class LightFalloff : uint32_t {
  // The article's attenuation, att = 1 / (A0 + A1 d + A2 d^2), cut off at the range: procedural
  // lights and lights files.
  Attenuation = 0,
  // glTF's inverse square with the specification's recommended window at the range,
  // att = clamp(1 - (d / range)^4, 0, 1)^2 / d^2 (glTF lights with a range; needs range > 0).
  InverseSquareWindow = 1,
};

// A light. The name is the seed's; spot and directional lights are PointLights of another `type`.
// Point and spot lights: colour x intensity is in the file's units (glTF: candela), attenuated with
// distance by `falloff`; range == 0 means "derive it": the distance at which the light's brightest
// channel falls to the cut-off threshold. Directional lights: colour x intensity is the illuminance
// (glTF: lux) of every surface facing them; position, attenuation, range and motion are unused.
struct PointLight {
  glm::vec3 position{0.0f};
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  glm::vec3 attenuation{0.0f, 1.0f, 0.0f};  // A0, A1, A2; default inverse-linear
  float range = 0.0f;
  LightMotion motion;
  LightType type = LightType::Point;
  LightFalloff falloff = LightFalloff::Attenuation;
  // Spot and directional: the direction the light travels in (world space; normalised on upload).
  glm::vec3 direction{0.0f, -1.0f, 0.0f};
  // Spot: full intensity within innerConeAngle of `direction`, none beyond outerConeAngle, a smooth
  // blend between (radians; 0 <= inner < outer <= pi / 2; glTF's defaults).
  float innerConeAngle = 0.0f;
  float outerConeAngle = 0.785398163f;  // pi / 4
};

// Default cut-off: a light ends where it would add less than 1/256 to any channel, under one
// step of an 8-bit image; every technique applies the same cut-off.
inline constexpr float kDefaultLightThreshold = 1.0f / 256.0f;
// Range used for lights whose attenuation never falls to the threshold (A1 = A2 = 0).
inline constexpr float kUnboundedRange = 1.0e30f;
// Largest light set the engine accepts.
inline constexpr uint64_t kMaxLights = 1u << 20;  // 1,048,576
// Directional lights reach every pixel, outside the culled lists: the frame uniforms carry their
// indices (shared_types.h, UL_MAX_DIRECTIONAL_LIGHTS), so a light set has at most this many.
inline constexpr uint32_t kMaxDirectionalLights = 16;

const char* lightTypeName(LightType type);  // "point", "spot", "directional"

// The range a light uses: its explicit range, or the one derived from its falloff and threshold.
// Directional lights: kUnboundedRange.
float effectiveRange(const PointLight& light, float threshold = kDefaultLightThreshold);

// Throws Error(InvalidArgument) naming the light and the field when a value is NaN, infinite,
// negative where it must not be, when A0 = A1 = A2 = 0, when a spot or directional light's direction
// is zero, when a spot's cone angles are not 0 <= inner < outer <= pi / 2, or when the glTF window
// falloff has no range.
void validateLight(const PointLight& light, size_t index);

// How many lights of each type a set holds (the banner's "200 point, 50 spot, 6 directional").
struct LightTypeCounts {
  size_t point = 0, spot = 0, directional = 0;
};
LightTypeCounts countLightTypes(std::span<const PointLight> lights);
// "200 point, 50 spot, 6 directional": the types present, in that order ("no lights" for none).
std::string describeLightTypes(std::span<const PointLight> lights);

// Options of the procedural light set placed in a scene's volume.
struct ProceduralLightOptions {
  uint64_t count = 64;
  uint32_t seed = 1;
  float intensity = 0.0f;        // 0: chosen from the count so the scene stays well exposed
  float radius = 0.0f;           // explicit range for every light; 0: derived from attenuation
  glm::vec3 attenuation{0.0f, 1.0f, 0.0f};
  bool animate = true;
};

// Lights [first, first + count) of a set.
struct LightRange {
  uint32_t first = 0;
  uint32_t count = 0;
};

class LightSet {
 public:
  LightSet() = default;
  explicit LightSet(std::vector<PointLight> lights);

  // count lights inside [boundsMin, boundsMax], deterministic for a seed. Throws on count > kMaxLights.
  static LightSet procedural(const ProceduralLightOptions& options, glm::vec3 boundsMin,
                             glm::vec3 boundsMax);

  // Changes. Each gives the set a new revision and records which lights it touched, so the GPU
  // copy (GpuLights, the renderer) uploads only those: add() the appended light, set() light i,
  // edit() the range it returns.
  void add(const PointLight& light);
  // Replaces light i. Throws Error (InvalidArgument) for i >= size().
  void set(size_t i, const PointLight& light);
  // Lights [first, first + count), to change in place now: the whole range counts as changed
  // (and is validated when next staged). Writes through the span after the next stage (GpuLights,
  // Renderer::renderFrame) are not seen: call edit() again. The span is invalidated by add().
  // Throws Error (InvalidArgument) for a range past size().
  std::span<PointLight> edit(size_t first, size_t count);

  size_t size() const { return lights_.size(); }
  bool empty() const { return lights_.empty(); }
  const PointLight& operator[](size_t i) const { return lights_[i]; }
  std::span<const PointLight> lights() const { return lights_; }

  // The world position of light i at time t (seconds): the GPU's formula (light_motion.h), in
  // float, t included (its precision note says what that costs at large t).
  glm::vec3 positionAt(size_t i, double timeSeconds) const;

  // Validates every light; throws Error naming the first bad one.
  void validate() const;
  // Validates lights [first, first + count) (the ones a change touched).
  void validate(size_t first, size_t count) const;
  // Identifies the content: a new value (process-wide) on construction and on every change, kept
  // by copies.
  uint64_t revision() const { return revision_; }
  // The lights changed between `revision` and now, sorted and merged, when `revision` is one this
  // set (or the set it was copied from) passed through and the record reaches back to it;
  // std::nullopt otherwise (another set, or too old: anything may differ). Empty: no change.
  // Indices may reach past the size the set had at `revision` (lights added since).
  std::optional<std::vector<LightRange>> changesSince(uint64_t revision) const;

 private:
  struct Change {
    uint64_t revision;  // the set's revision after the change
    LightRange lights;
  };
  static uint64_t nextRevision();
  void recordChange(uint32_t first, uint32_t count);
  std::vector<PointLight> lights_;
  uint64_t revision_ = nextRevision();
  uint64_t recordStart_ = revision_;  // the oldest revision changes_ reaches back to
  std::vector<Change> changes_;       // since recordStart_, oldest first (bounded: kept to the newest)
};

}  // namespace unilight
