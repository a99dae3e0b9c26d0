// CPU-only: the range a light uses (effectiveRange), the checks on caller-supplied lights
// (validateLight, LightSet::validate), and the procedural light set's determinism and placement.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "unilight/unilight.h"

namespace unilight {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

PointLight whiteLight(glm::vec3 attenuation, float intensity = 1.0f) {
  PointLight l;
  l.position = {1.0f, 2.0f, 3.0f};
  l.intensity = intensity;
  l.attenuation = attenuation;
  return l;
}

// Brightest channel x attenuation at distance d.
double brightnessAt(const PointLight& l, double d) {
  double brightest = std::max({l.color.r, l.color.g, l.color.b}) * double(l.intensity);
  return brightest / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
}

// ---- effectiveRange ----------------------------------------------------------------------------

TEST(EffectiveRange, ExplicitRangeWins) {
  PointLight l = whiteLight({0, 1, 0});
  l.range = 3.5f;
  EXPECT_EQ(effectiveRange(l), 3.5f);
  EXPECT_EQ(effectiveRange(l, 0.5f), 3.5f);
}

TEST(EffectiveRange, InverseLinearFallsToThresholdAtRange) {
  PointLight l = whiteLight({0, 1, 0}, 2.0f);
  // 2 / d = 1/256  ->  d = 512
  EXPECT_NEAR(effectiveRange(l), 512.0f, 512.0f * 1e-5f);
  EXPECT_NEAR(effectiveRange(l, 0.1f), 20.0f, 20.0f * 1e-5f);
}

TEST(EffectiveRange, QuadraticAndAffineAttenuationReachThresholdExactly) {
  for (glm::vec3 a : {glm::vec3(1, 0.5f, 0.25f), glm::vec3(0, 0, 1), glm::vec3(2, 0.3f, 0),
                      glm::vec3(0.5f, 0, 0.01f)}) {
    PointLight l = whiteLight(a, 3.0f);
    l.color = {0.2f, 0.9f, 0.4f};  // the brightest channel decides
    const float threshold = 1.0f / 256.0f;
    const float r = effectiveRange(l, threshold);
    ASSERT_GT(r, 0.0f);
    EXPECT_NEAR(brightnessAt(l, r), threshold, threshold * 1e-4)
        << "A = (" << a.x << ", " << a.y << ", " << a.z << ")";
  }
}

TEST(EffectiveRange, ConstantAttenuationIsUnbounded) {
  EXPECT_EQ(effectiveRange(whiteLight({1, 0, 0})), kUnboundedRange);
}

TEST(EffectiveRange, LightBelowThresholdEverywhereHasNoRange) {
  EXPECT_EQ(effectiveRange(whiteLight({0, 1, 0}, 0.0f)), 0.0f);         // zero intensity
  EXPECT_EQ(effectiveRange(whiteLight({1000, 1, 0}, 1.0f)), 0.0f);      // 1 / 1000 < 1 / 256 at d = 0
  PointLight black = whiteLight({0, 1, 0});
  black.color = glm::vec3(0.0f);
  EXPECT_EQ(effectiveRange(black), 0.0f);
}

// ---- validateLight -----------------------------------------------------------------------------

// Expects validateLight to throw InvalidArgument with a message naming the light and `field`.
void expectInvalid(const PointLight& l, size_t index, const std::string& field) {
  try {
    validateLight(l, index);
    ADD_FAILURE() << "no error for a bad " << field;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    const std::string what = e.what();
    EXPECT_NE(what.find(field), std::string::npos) << "message does not name '" << field << "': " << what;
    EXPECT_NE(what.find("light " + std::to_string(index)), std::string::npos)
        << "message does not name the light: " << what;
  }
}

TEST(ValidateLight, AcceptsGoodLights) {
  EXPECT_NO_THROW(validateLight(whiteLight({0, 1, 0}), 0));
  EXPECT_NO_THROW(validateLight(whiteLight({1, 0, 0}), 0));
  EXPECT_NO_THROW(validateLight(whiteLight({0, 0, 1}, 0.0f), 0));
  PointLight l = whiteLight({0, 1, 0});
  l.range = 5.0f;
  l.motion.orbitRadius = 1.0f;
  l.motion.bobSpeed = -2.0f;
  EXPECT_NO_THROW(validateLight(l, 0));
}

TEST(ValidateLight, NamesTheBadField) {
  PointLight l = whiteLight({0, 1, 0});
  l.position.y = kNaN;
  expectInvalid(l, 7, "position");
  l = whiteLight({0, 1, 0});
  l.position.x = kInf;
  expectInvalid(l, 7, "position");

  l = whiteLight({0, 1, 0});
  l.color.g = -0.5f;
  expectInvalid(l, 3, "colour");
  l.color.g = kNaN;
  expectInvalid(l, 3, "colour");

  expectInvalid(whiteLight({0, 1, 0}, -1.0f), 2, "intensity");
  expectInvalid(whiteLight({0, 1, 0}, kInf), 2, "intensity");

  expectInvalid(whiteLight({0, 0, 0}), 1, "attenuation");
  expectInvalid(whiteLight({0, -1, 0}), 1, "attenuation");
  expectInvalid(whiteLight({0, kNaN, 0}), 1, "attenuation");

  for (float range : {-1.0f, kNaN, kInf, -kInf}) {
    l = whiteLight({0, 1, 0});
    l.range = range;
    expectInvalid(l, 4, "range");
  }

  l = whiteLight({0, 1, 0});
  l.motion.orbitSpeed = kNaN;
  expectInvalid(l, 5, "motion");
}

TEST(ValidateLight, LightSetNamesTheFirstBadLight) {
  LightSet set;
  set.add(whiteLight({0, 1, 0}));
  set.add(whiteLight({0, 1, 0}));
  PointLight bad = whiteLight({0, 1, 0});
  bad.range = -2.0f;
  set.add(bad);
  try {
    set.validate();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("light 2"), std::string::npos) << e.what();
  }
}

// ---- LightSet::procedural ----------------------------------------------------------------------

bool sameLights(const LightSet& a, const LightSet& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const PointLight &x = a[i], &y = b[i];
    if (x.position != y.position || x.color != y.color || x.intensity != y.intensity ||
        x.attenuation != y.attenuation || x.range != y.range ||
        x.motion.orbitRadius != y.motion.orbitRadius || x.motion.orbitSpeed != y.motion.orbitSpeed ||
        x.motion.orbitPhase != y.motion.orbitPhase || x.motion.bobHeight != y.motion.bobHeight ||
        x.motion.bobSpeed != y.motion.bobSpeed || x.motion.bobPhase != y.motion.bobPhase)
      return false;
  }
  return true;
}

const glm::vec3 kLo(-10.0f, 0.0f, -6.0f), kHi(10.0f, 5.0f, 6.0f);

TEST(ProceduralLights, SameSeedSameLights) {
  LightSet a = LightSet::procedural({.count = 500, .seed = 42}, kLo, kHi);
  LightSet b = LightSet::procedural({.count = 500, .seed = 42}, kLo, kHi);
  ASSERT_EQ(a.size(), 500u);
  EXPECT_TRUE(sameLights(a, b));
  for (size_t i = 0; i < a.size(); i += 37)
    EXPECT_EQ(a.positionAt(i, 12.25), b.positionAt(i, 12.25));
}

TEST(ProceduralLights, DifferentSeedDifferentLights) {
  LightSet a = LightSet::procedural({.count = 64, .seed = 1}, kLo, kHi);
  LightSet b = LightSet::procedural({.count = 64, .seed = 2}, kLo, kHi);
  EXPECT_FALSE(sameLights(a, b));
  size_t samePositions = 0;
  for (size_t i = 0; i < a.size(); ++i) samePositions += a[i].position == b[i].position;
  EXPECT_EQ(samePositions, 0u);
}

TEST(ProceduralLights, PlacedInsideTheBoundsAndValid) {
  LightSet set = LightSet::procedural({.count = 2000, .seed = 3}, kLo, kHi);
  const glm::vec3 e = kHi - kLo;
  for (size_t i = 0; i < set.size(); ++i) {
    const glm::vec3 p = set[i].position;
    EXPECT_GE(p.x, kLo.x + 0.05f * e.x - 1e-4f);
    EXPECT_LE(p.x, kLo.x + 0.95f * e.x + 1e-4f);
    EXPECT_GE(p.y, kLo.y + 0.04f * e.y - 1e-4f);
    EXPECT_LE(p.y, kLo.y + 0.6f * e.y + 1e-4f);
    EXPECT_GE(p.z, kLo.z + 0.05f * e.z - 1e-4f);
    EXPECT_LE(p.z, kLo.z + 0.95f * e.z + 1e-4f);
    if (HasFailure()) {
      ADD_FAILURE() << "light " << i;
      break;
    }
  }
  EXPECT_NO_THROW(set.validate());
}

TEST(ProceduralLights, OptionsAreApplied) {
  LightSet set = LightSet::procedural(
      {.count = 20, .seed = 5, .intensity = 0.7f, .radius = 2.5f, .attenuation = {1, 0, 0.5f}, .animate = false},
      kLo, kHi);
  for (size_t i = 0; i < set.size(); ++i) {
    EXPECT_EQ(set[i].intensity, 0.7f);
    EXPECT_EQ(set[i].range, 2.5f);
    EXPECT_EQ(set[i].attenuation, glm::vec3(1, 0, 0.5f));
    EXPECT_EQ(set[i].motion.orbitRadius, 0.0f);
    EXPECT_EQ(set[i].motion.bobHeight, 0.0f);
    EXPECT_EQ(set.positionAt(i, 3.0), set[i].position);  // static
  }
}

TEST(ProceduralLights, AnimatedLightsMoveAndStayFinite) {
  LightSet set = LightSet::procedural({.count = 16, .seed = 5}, kLo, kHi);
  size_t moved = 0;
  for (size_t i = 0; i < set.size(); ++i) {
    glm::vec3 p0 = set.positionAt(i, 0.0), p1 = set.positionAt(i, 1.0);
    moved += p0 != p1;
    glm::vec3 far = set.positionAt(i, 1e7);
    EXPECT_TRUE(std::isfinite(far.x) && std::isfinite(far.y) && std::isfinite(far.z));
  }
  EXPECT_EQ(moved, set.size());
}

TEST(ProceduralLights, CountLimits) {
  EXPECT_EQ(LightSet::procedural({.count = 0}, kLo, kHi).size(), 0u);
  try {
    LightSet::procedural({.count = kMaxLights + 1}, kLo, kHi);
    ADD_FAILURE() << "no error for kMaxLights + 1 lights";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
  }
  EXPECT_THROW(LightSet::procedural({.count = 4, .radius = -1.0f}, kLo, kHi), Error);
  EXPECT_THROW(LightSet::procedural({.count = 4, .intensity = kNaN}, kLo, kHi), Error);
}

}  // namespace
}  // namespace unilight

namespace unilight::test {
namespace {

// LightSet's change record: what GpuLights uploads after an edit.
TEST(LightSetChanges, RecordsMergedRangesSinceARevision) {
  LightSet set = LightSet::procedural({.count = 100, .seed = 9}, {-5, 0, -5}, {5, 3, 5});
  const uint64_t start = set.revision();
  ASSERT_TRUE(set.changesSince(start).has_value());
  EXPECT_TRUE(set.changesSince(start)->empty());
  for (PointLight& l : set.edit(10, 5)) l.intensity = 2.0f;
  const uint64_t afterEdit = set.revision();
  EXPECT_NE(afterEdit, start);
  set.set(15, set[3]);  // adjacent to 10..14: merged
  set.set(40, set[3]);
  set.add(set[3]);
  std::optional<std::vector<LightRange>> all = set.changesSince(start);
  ASSERT_TRUE(all.has_value());
  ASSERT_EQ(all->size(), 3u);
  EXPECT_EQ((*all)[0].first, 10u);
  EXPECT_EQ((*all)[0].count, 6u);
  EXPECT_EQ((*all)[1].first, 40u);
  EXPECT_EQ((*all)[1].count, 1u);
  EXPECT_EQ((*all)[2].first, 100u);
  EXPECT_EQ((*all)[2].count, 1u);
  std::optional<std::vector<LightRange>> later = set.changesSince(afterEdit);
  ASSERT_TRUE(later.has_value());
  EXPECT_EQ(later->size(), 3u) << "15, 40 and the added light";
  EXPECT_EQ(set[15].intensity, set[3].intensity);
}

TEST(LightSetChanges, OtherSetsAndDivergedCopiesAreUnknown) {
  LightSet a = LightSet::procedural({.count = 10, .seed = 1}, {-5, 0, -5}, {5, 3, 5});
  const LightSet b = LightSet::procedural({.count = 10, .seed = 1}, {-5, 0, -5}, {5, 3, 5});
  EXPECT_FALSE(a.changesSince(b.revision()).has_value()) << "same lights, but another set";
  LightSet copy = a;
  const uint64_t shared = a.revision();
  EXPECT_EQ(copy.revision(), shared);
  a.set(1, a[2]);
  const uint64_t aRevision = a.revision();
  copy.set(3, a[2]);
  EXPECT_FALSE(copy.changesSince(aRevision).has_value()) << "a's change is not in the copy's history";
  std::optional<std::vector<LightRange>> sinceShared = copy.changesSince(shared);
  ASSERT_TRUE(sinceShared.has_value()) << "the revision both came from";
  ASSERT_EQ(sinceShared->size(), 1u);
  EXPECT_EQ((*sinceShared)[0].first, 3u);
}

TEST(LightSetChanges, OldRevisionsAreForgottenAndBadRangesNamed) {
  LightSet set = LightSet::procedural({.count = 4, .seed = 1}, {-5, 0, -5}, {5, 3, 5});
  const uint64_t start = set.revision();
  for (int k = 0; k < 5000; ++k) set.set(size_t(k % 4), set[size_t(k % 4)]);
  EXPECT_FALSE(set.changesSince(start).has_value()) << "past the record: everything may differ";
  EXPECT_TRUE(set.changesSince(set.revision()).has_value());
  auto expectInvalid = [](auto&& call) {
    try {
      call();
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
      EXPECT_NE(std::string(e.what()).find("of a set of 4"), std::string::npos) << e.what();
    }
  };
  expectInvalid([&] { set.set(4, set[0]); });
  expectInvalid([&] { set.edit(2, 3); });
  expectInvalid([&] { set.validate(3, 2); });
}

// positionAt is light_motion.h's float formula: periodic, and exact for static lights.
TEST(LightSetChanges, PositionAtFollowsTheSharedFormula) {
  PointLight l;
  l.position = {1.0f, 2.0f, 3.0f};
  l.motion = {.orbitRadius = 0.5f, .orbitSpeed = 1.0f, .orbitPhase = 0.0f, .bobHeight = 0.25f, .bobSpeed = 2.0f};
  const LightSet set(std::vector<PointLight>{l});
  const glm::vec3 p = set.positionAt(0, 0.5);
  EXPECT_NEAR(p.x, 1.0f + 0.5f * std::cos(0.5f), 1e-6f);
  EXPECT_NEAR(p.y, 2.0f + 0.25f * std::sin(1.0f), 1e-6f);
  EXPECT_NEAR(p.z, 3.0f + 0.5f * std::sin(0.5f), 1e-6f);
  const glm::vec3 q = set.positionAt(0, 0.5 + 2.0 * M_PI);
  EXPECT_NEAR(glm::length(p - q), 0.0f, 1e-5f);
}

}  // namespace
}  // namespace unilight::test
