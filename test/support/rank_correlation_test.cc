// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of AverageRanks and SpearmanRankCorrelation (test/support/rank_correlation.h).
#include "support/rank_correlation.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace {

using pliant::test::AverageRanks;
using pliant::test::SpearmanRankCorrelation;

TEST(AverageRanks, TiesGetTheMeanOfTheRanksTheySpan) {
  EXPECT_EQ(AverageRanks({2.0, 1.0, 2.0, 3.0, 2.0}), (std::vector<double>{3.0, 1.0, 3.0, 5.0, 3.0}));
  EXPECT_EQ(AverageRanks({0.5, -1.0, 7.0}), (std::vector<double>{2.0, 1.0, 3.0}));
  EXPECT_EQ(AverageRanks({4.0, 4.0}), (std::vector<double>{1.5, 1.5}));
  EXPECT_TRUE(AverageRanks({}).empty());
}

TEST(SpearmanRankCorrelation, MatchesTheClosedFormWithoutTies) {
  // 1 − 6 Σd² / (n (n² − 1)) with d = (−2, 1, 1, −2, 0, 2): 1 − 6·14 / 210 = 0.6.
  const auto rho = SpearmanRankCorrelation({10, 20, 30, 40, 50, 60}, {3, 1, 2, 6, 5, 4});
  ASSERT_TRUE(rho.has_value());
  EXPECT_NEAR(*rho, 0.6, 1e-15);
}

TEST(SpearmanRankCorrelation, UsesAverageRanksForTies) {
  // Ranks of b: (1, 2, 3.5, 5, 3.5); Pearson of the ranks = 8 / sqrt(10 · 9.5) (as scipy's spearmanr).
  const auto rho = SpearmanRankCorrelation({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7});
  ASSERT_TRUE(rho.has_value());
  EXPECT_NEAR(*rho, 8.0 / std::sqrt(95.0), 1e-15);
}

TEST(SpearmanRankCorrelation, IsOneForMonotoneAndMinusOneForReversedOrder) {
  EXPECT_DOUBLE_EQ(*SpearmanRankCorrelation({1, 2, 3, 4}, {1, 10, 100, 1000}), 1.0);
  EXPECT_DOUBLE_EQ(*SpearmanRankCorrelation({1, 2, 3, 4}, {0.4, 0.3, 0.2, -5}), -1.0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(*SpearmanRankCorrelation({0, 1, 2}, {-inf, 0, inf}), 1.0);
}

TEST(SpearmanRankCorrelation, IsUndefinedWhenOneSideIsConstant) {
  EXPECT_FALSE(SpearmanRankCorrelation({1, 2, 3}, {7, 7, 7}).has_value());
  EXPECT_FALSE(SpearmanRankCorrelation({0, 0}, {1, 2}).has_value());
}

TEST(SpearmanRankCorrelation, RejectsBadInput) {
  PLIANT_EXPECT_INVALID_ARGUMENT(SpearmanRankCorrelation({1, 2}, {1, 2, 3}), "a has 2 values but b has 3");
  PLIANT_EXPECT_INVALID_ARGUMENT(SpearmanRankCorrelation({1}, {1}), "need at least 2 pairs, got 1");
  PLIANT_EXPECT_INVALID_ARGUMENT(SpearmanRankCorrelation({1, std::nan("")}, {1, 2}), "values[1] is NaN");
}

}  // namespace
