// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the pair cost of Eq. 3.1: the full rule table and its D/S corner cases.
#include <pliant/deform/pair_cost.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/random.h>

#include "support/non_finite.h"

namespace pliant::deform {
namespace {

using test::kInfFloat;

DeformationVoxel V(float d, float s) { return DeformationVoxel{d, s, 0}; }

// Deformabilities to sweep: the corners, the thesis' 0.5, values whose reciprocal does not
// round-trip in float (0.01f · (1/0.01f) != 1), and the smallest subnormal.
std::vector<float> Deformabilities() {
  std::vector<float> d = {1.0f, 0.5f, 0.25f, 0.3f, 0.7f, 0.9f, 1e-3f, 0.01f, 0.0100000035f, 1e-20f,
                          std::numeric_limits<float>::min(), std::numeric_limits<float>::denorm_min()};
  for (int i = 1; i < 100; ++i) d.push_back(static_cast<float>(i) / 100.0f);
  return d;
}
std::vector<float> Sensitivities() { return {0.0f, 1.0f, 0.5f, 0.7f, 2.0f, 0.123f, 1e-6f, 1e6f, kInfFloat}; }

TEST(PairCost, RigidAgainstRigidIsInfeasibleWhateverTheSensitivities) {
  // The rigid–rigid test comes first: even S = 0 ("empty" rigid cells) is infeasible.
  for (float se : Sensitivities())
    for (float sr : Sensitivities()) {
      EXPECT_FALSE(PairCost(V(0, se), V(0, sr)).has_value()) << se << " " << sr;
    }
  EXPECT_FALSE(PairCost(V(0, 0), V(0, 0)).has_value());
  EXPECT_FALSE(PairCost(V(0, 0), V(0, 1)).has_value());
  EXPECT_FALSE(PairCost(V(0, 1), V(0, 0)).has_value());
  EXPECT_FALSE(PairCost(DeformationVoxel::Rigid(), DeformationVoxel::Rigid()).has_value());
  EXPECT_FALSE(PairCost(V(-0.0f, 1), V(0, 1)).has_value()) << "-0 is rigid";
}

// Eq. 3.1 as the thesis writes it: zero sensitivity does not make a pair free; only empty space
// (D 1, S 0) does. (The original code's "zero if either S is 0" made both cases below free.)
TEST(PairCost, ZeroSensitivityIsNotFreeOnlyEmptySpaceIs) {
  // A rigid robot with S_r = 0 pushing into tissue pays the tissue's S_e.
  EXPECT_EQ(PairCost(V(0.5f, 2.0f), V(0.0f, 0.0f)), std::optional<double>(2.0));
  // A soft robot against a rigid wall with S_e = 0 pays its own S_r.
  EXPECT_EQ(PairCost(V(0.0f, 0.0f), V(0.5f, 3.0f)), std::optional<double>(3.0));
  // Both soft, one side insensitive: the other side's share.
  EXPECT_NEAR(*PairCost(V(0.25f, 0.0f), V(0.75f, 4.0f)), 0.75 * 4.0, 1e-6);
  // Empty space on either side is free, and S = -0 counts as 0.
  for (float d : Deformabilities())
    for (float s : Sensitivities()) {
      EXPECT_EQ(PairCost(V(1.0f, 0.0f), V(d, s)), std::optional<double>(0.0)) << d << " " << s;
      EXPECT_EQ(PairCost(V(d, s), V(1.0f, 0.0f)), std::optional<double>(0.0)) << d << " " << s;
    }
  EXPECT_EQ(PairCost(V(1.0f, -0.0f), V(0.5f, 1)), std::optional<double>(0.0)) << "S = -0 is empty";
  // Rigid against rigid stays infeasible whatever the sensitivities.
  EXPECT_EQ(PairCost(V(0.0f, 0.0f), V(0.0f, 0.0f)), std::nullopt);
}

TEST(PairCost, EmptySpaceAgainstAnythingCostsNothing) {
  const DeformationVoxel empty = DeformationVoxel::Empty();
  for (const DeformationVoxel& other :
       {V(0, 1), V(0, kInfFloat), V(0, 0), V(0.5f, 0.5f), V(1, kInfFloat), V(0.3f, kInfFloat), V(1, 0), V(1e-20f, 3)}) {
    EXPECT_EQ(PairCost(empty, other), std::optional<double>(0.0));
    EXPECT_EQ(PairCost(other, empty), std::optional<double>(0.0));
  }
}

TEST(PairCost, RigidEnvironmentAndSoftBodyCostsExactlyTheBodySensitivity) {
  for (float dr : Deformabilities())
    for (float sr : Sensitivities()) {
      if (sr == kInfFloat) continue;  // infeasible, tested below
      for (float se : {1.0f, 0.5f, 3.0f, kInfFloat}) {
        const std::optional<double> c = PairCost(V(0, se), V(dr, sr));
        ASSERT_TRUE(c.has_value());
        EXPECT_EQ(*c, static_cast<double>(sr)) << "D_r " << dr << " S_r " << sr << " S_e " << se;
      }
    }
}

TEST(PairCost, SoftEnvironmentAndRigidBodyCostsExactlyTheEnvironmentSensitivity) {
  for (float de : Deformabilities())
    for (float se : Sensitivities()) {
      if (se == kInfFloat) continue;
      for (float sr : {1.0f, 0.5f, 3.0f, kInfFloat}) {
        const std::optional<double> c = PairCost(V(de, se), V(0, sr));
        ASSERT_TRUE(c.has_value());
        EXPECT_EQ(*c, static_cast<double>(se)) << "D_e " << de << " S_e " << se << " S_r " << sr;
      }
    }
}

TEST(PairCost, TripleWallOptionsOneToThreeAllCostOneHalf) {
  const DeformationVoxel rigid{0.0f, 1.0f, 1}, soft{0.5f, 0.5f, 1};
  EXPECT_FALSE(PairCost(rigid, rigid).has_value());              // option 0
  EXPECT_EQ(PairCost(soft, rigid), std::optional<double>(0.5));  // option 1: soft env, rigid robot
  EXPECT_EQ(PairCost(rigid, soft), std::optional<double>(0.5));  // option 2: rigid env, soft robot
  EXPECT_EQ(PairCost(soft, soft), std::optional<double>(0.5));   // option 3: soft, soft
}

TEST(PairCost, GeneralFormula) {
  // 0.2/0.8·2 + 0.6/0.8·1 = 0.5 + 0.75.
  EXPECT_NEAR(*PairCost(V(0.2f, 2.0f), V(0.6f, 1.0f)), 1.25, 1e-6);
  // Equal deformabilities: the mean of the sensitivities.
  EXPECT_NEAR(*PairCost(V(0.3f, 1.0f), V(0.3f, 3.0f)), 2.0, 1e-6);
  core::Rng rng(1);
  for (int i = 0; i < 10000; ++i) {
    const float de = static_cast<float>(rng.Uniform(1e-3, 1.0)), dr = static_cast<float>(rng.Uniform(1e-3, 1.0));
    const float se = static_cast<float>(rng.Uniform(1e-3, 10.0)), sr = static_cast<float>(rng.Uniform(1e-3, 10.0));
    const double expected = (double(de) * se + double(dr) * sr) / (double(de) + dr);
    const std::optional<double> c = PairCost(V(de, se), V(dr, sr));
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(*c, expected, 1e-6 * expected);
    // A convex combination: between the two sensitivities.
    EXPECT_GE(*c, std::min(se, sr) * (1 - 1e-6));
    EXPECT_LE(*c, std::max(se, sr) * (1 + 1e-6));
  }
}

TEST(PairCost, IsSymmetric) {
  std::vector<DeformationVoxel> voxels;
  for (float d : {0.0f, 0.01f, 0.3f, 0.5f, 0.77f, 1.0f})
    for (float s : Sensitivities()) voxels.push_back(V(d, s));
  for (const DeformationVoxel& a : voxels)
    for (const DeformationVoxel& b : voxels)
      EXPECT_EQ(PairCost(a, b), PairCost(b, a)) << a.deformability << "," << a.sensitivity << " vs "
                                                << b.deformability << "," << b.sensitivity;
}

TEST(PairCost, InfiniteSensitivityOnADeformableSideIsInfeasible) {
  for (float d : {1e-6f, 0.01f, 0.5f, 1.0f})
    for (float other_d : {0.0f, 0.3f, 1.0f})
      for (float other_s : {1e-3f, 1.0f, kInfFloat}) {
        EXPECT_FALSE(PairCost(V(d, kInfFloat), V(other_d, other_s)).has_value())
            << d << " " << other_d << " " << other_s;
        EXPECT_FALSE(PairCost(V(other_d, other_s), V(d, kInfFloat)).has_value())
            << d << " " << other_d << " " << other_s;
      }
}

TEST(PairCost, InfiniteSensitivityOnARigidSideCostsTheSoftSide) {
  // A rigid voxel never deforms, so its weight D/(D_e+D_r) is 0 and its S does not matter.
  EXPECT_EQ(PairCost(V(0, kInfFloat), V(0.5f, 0.7f)), std::optional<double>(0.7f));
  EXPECT_EQ(PairCost(V(0.4f, 0.3f), V(0, kInfFloat)), std::optional<double>(0.3f));
  EXPECT_EQ(PairCost(V(0, kInfFloat), V(0.01f, 2.0f)), std::optional<double>(2.0));
}

TEST(PairCost, SubnormalDeformabilitiesAreNotMistakenForInfinite) {
  const float tiny = std::numeric_limits<float>::denorm_min();
  EXPECT_EQ(PairCost(V(tiny, 0.5f), V(0, 1)), std::optional<double>(0.5));
  EXPECT_EQ(PairCost(V(tiny, 0.5f), V(tiny, 1.5f)), std::optional<double>(1.0));
}

}  // namespace
}  // namespace pliant::deform
