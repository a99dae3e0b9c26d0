// A lighting pipeline specialized for the kinds of light its frame holds (UL_SPEC_LIGHT_KINDS,
// shaders/common/lighting.glsl): a set of point lights of one falloff compiles away the spots',
// the directional lights' and the other falloff's branches, and loads and stages 48 bytes a light
// instead of 96. One pipeline per set of kinds met, made on first use (at most 16), so a frame
// whose set gains a kind pays one pipeline creation, once. Measured on the H100 at 1M courtyard
// lights: visibility-compute's lighting pass 8.25 ms with every kind, 6.39 with the set's one
// (docs/benchmarks.md, 2026-12-15).
#pragma once

#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "gpu/pipeline.h"
#include "shared_types.h"

namespace unilight::techniques {

// shared_types.h's UL_KINDS_NEED_* read the kinds as these bits, in integer arithmetic.
static_assert(UL_LIGHT_KINDS_SPOT == 1u && UL_LIGHT_KINDS_DIRECTIONAL == 2u && UL_LIGHT_KINDS_ATTENUATION == 4u &&
                  UL_LIGHT_KINDS_WINDOW == 8u,
              "shared_types.h's UL_KINDS_NEED_* arithmetic reads the kinds as these bits");

class KindsPipeline {
 public:
  // make: the pipeline with the given specialization (the technique's own plus UL_SPEC_LIGHT_KINDS).
  using Make = std::function<gpu::Pipeline(std::vector<gpu::SpecializationValue>)>;

  KindsPipeline() = default;
  KindsPipeline(std::vector<gpu::SpecializationValue> specialization, Make make)
      : specialization_(std::move(specialization)), make_(std::move(make)) {}

  // The pipeline for lights of `kinds` (UL_LIGHT_KINDS_* bits; made now if it is the first use).
  // unrolledLights > 0 (unified on CPU devices, at most UL_MAX_UNROLLED_LIGHTS): a pipeline made
  // for exactly that many lights (UL_SPEC_UNROLLED_LIGHTS), one per count met.
  // An empty pipeline when `make` gives none (a blended pipeline of a scene with no BLEND draw).
  const gpu::Pipeline& get(uint32_t kinds, uint32_t unrolledLights = 0) {
    kinds &= UL_LIGHT_KINDS_ALL;
    const uint32_t key = kinds | unrolledLights << 4u;
    auto it = pipelines_.find(key);
    if (it == pipelines_.end()) {
      std::vector<gpu::SpecializationValue> spec = specialization_;
      spec.push_back({UL_SPEC_LIGHT_KINDS, kinds});
      if (unrolledLights > 0) spec.push_back({UL_SPEC_UNROLLED_LIGHTS, unrolledLights});
      it = pipelines_.emplace(key, make_(std::move(spec))).first;
    }
    return it->second;
  }

 private:
  std::vector<gpu::SpecializationValue> specialization_;
  Make make_;
  std::map<uint32_t, gpu::Pipeline> pipelines_;  // by kinds | unrolledLights << 4
};

}  // namespace unilight::techniques
