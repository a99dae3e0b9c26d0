// A lighting pipeline specialized for the kinds of light its frame holds (UL_SPEC_LIGHT_KINDS,
// shaders/common/lighting.glsl): a set of point lights of one falloff compiles away the spots',
// the directional lights' and the other falloff's branches, and loads and stages 48 bytes a light
// instead of 96. One pipeline per set of kinds met, made on first use (at most 16), so a frame
// whose set gains a kind pays one pipeline creation, once. Measured on the H100 at 1M courtyard
// lights: visibility-compute's lighting pass 8.25 ms with every kind, 6.39 with the set's one
// (docs/benchmarks.md, 2026-12-15).
#pragma once

#include <array>
#include <functional>
#include <utility>
#include <vector>

#include "gpu/pipeline.h"
#include "shared_types.h"

namespace unilight::techniques {

// lighting.glsl's UL_KINDS_NEED_* read the kinds as these bits, in integer arithmetic.
static_assert(UL_LIGHT_KINDS_SPOT == 1u && UL_LIGHT_KINDS_DIRECTIONAL == 2u && UL_LIGHT_KINDS_ATTENUATION == 4u &&
                  UL_LIGHT_KINDS_WINDOW == 8u,
              "lighting.glsl's UL_KINDS_NEED_* arithmetic reads the kinds as these bits");

class KindsPipeline {
 public:
  // make: the pipeline with the given specialization (the technique's own plus UL_SPEC_LIGHT_KINDS).
  using Make = std::function<gpu::Pipeline(std::vector<gpu::SpecializationValue>)>;

  KindsPipeline() = default;
  KindsPipeline(std::vector<gpu::SpecializationValue> specialization, Make make)
      : specialization_(std::move(specialization)), make_(std::move(make)) {}

  // The pipeline for lights of `kinds` (UL_LIGHT_KINDS_* bits; made now if it is the first use).
  // An empty pipeline when `make` gives none (a blended pipeline of a scene with no BLEND draw).
  const gpu::Pipeline& get(uint32_t kinds) {
    kinds &= UL_LIGHT_KINDS_ALL;
    if (!made_[kinds]) {
      std::vector<gpu::SpecializationValue> spec = specialization_;
      spec.push_back({UL_SPEC_LIGHT_KINDS, kinds});
      pipelines_[kinds] = make_(std::move(spec));
      made_[kinds] = true;
    }
    return pipelines_[kinds];
  }

 private:
  std::vector<gpu::SpecializationValue> specialization_;
  Make make_;
  std::array<gpu::Pipeline, UL_LIGHT_KINDS_ALL + 1> pipelines_;
  std::array<bool, UL_LIGHT_KINDS_ALL + 1> made_{};
};

}  // namespace unilight::techniques
