// Point lights: what a light is, how it moves, and the procedural light sets of the built-in scene.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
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

// A point light with the article's attenuation, att = 1 / (A0 + A1 d + A2 d^2). range == 0 means
// "derive it": the distance at which the light's brightest channel falls to the cut-off threshold.
struct PointLight {
  glm::vec3 position{0.0f};
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  glm::vec3 attenuation{0.0f, 1.0f, 0.0f};  // A0, A1, A2; default inverse-linear
  float range = 0.0f;
  LightMotion motion;
};

// Default cut-off: a light ends where it would add less than 1/256 to any channel, under one
// step of an 8-bit image; every technique applies the same cut-off.
inline constexpr float kDefaultLightThreshold = 1.0f / 256.0f;
// Range used for lights whose attenuation never falls to the threshold (A1 = A2 = 0).
inline constexpr float kUnboundedRange = 1.0e30f;
// Largest light set the engine accepts.
inline constexpr uint64_t kMaxLights = 1u << 20;  // 1,048,576

// The range a light uses: its explicit range, or the one derived from attenuation and threshold.
float effectiveRange(const PointLight& light, float threshold = kDefaultLightThreshold);

// Throws Error(InvalidArgument) naming the light and the field when a value is NaN, infinite,
// negative where it must not be, or when A0 = A1 = A2 = 0.
void validateLight(const PointLight& light, size_t index);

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
