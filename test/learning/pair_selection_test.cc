// SPDX-License-Identifier: BSD-3-Clause
// Tests of learning/pair_selection.h on hand-made bootstrap replicas: the spread of the log
// ratio, the active choice and its tie-breaks, the stop rule, zeros, the random baseline and
// bad input.
#include <pliant/learning/pair_selection.h>

#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"
#include "support/non_finite.h"

namespace pliant::learning {
namespace {

using test::kInf;

// B × 3 replicas for objects (1, 2, 3): S_1 = 1 exactly, S_2 = 3·exp(±spread_2), S_3 = 9·exp(±spread_3)
// (alternating signs, so the log ratio to object 1 has sample sd spread·sqrt(B/(B−1))).
Eigen::MatrixXd Replicas(int b, double spread_2, double spread_3) {
  Eigen::MatrixXd r(b, 3);
  for (int i = 0; i < b; ++i) {
    const double sign = i % 2 == 0 ? 1.0 : -1.0;
    r(i, 0) = 1.0;
    r(i, 1) = 3.0 * std::exp(sign * spread_2);
    r(i, 2) = 9.0 * std::exp(sign * spread_3);
  }
  return r;
}

const std::vector<std::uint32_t> kIds{1, 2, 3};

double SampleSd(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

GTEST_TEST(PairSelection, SpreadIsTheStandardDeviationOfTheLogRatio) {
  const Eigen::VectorXd a = (Eigen::VectorXd(5) << 1.0, 2.0, 1.5, 0.7, 1.1).finished();
  const Eigen::VectorXd b = (Eigen::VectorXd(5) << 3.0, 2.5, 4.0, 3.3, 2.9).finished();
  std::vector<double> log_ratio;
  for (int i = 0; i < 5; ++i) log_ratio.push_back(std::log(a[i] / b[i]));
  EXPECT_NEAR(MeasureLogRatioSpread(a, b, SpreadMeasure::kStandardDeviation), SampleSd(log_ratio), 1e-12);
  // Symmetric in the pair and invariant to a common scale of a replica (PIIRL's scale freedom).
  EXPECT_NEAR(MeasureLogRatioSpread(b, a, SpreadMeasure::kStandardDeviation), SampleSd(log_ratio), 1e-12);
  const Eigen::VectorXd scale = (Eigen::VectorXd(5) << 2.0, 0.1, 7.0, 1.0, 3.0).finished();
  EXPECT_NEAR(MeasureLogRatioSpread(a.cwiseProduct(scale), b.cwiseProduct(scale), SpreadMeasure::kStandardDeviation),
              SampleSd(log_ratio), 1e-12);
  // Identical ratios: no spread (up to the rounding of log).
  EXPECT_NEAR(MeasureLogRatioSpread(a, 3.0 * a, SpreadMeasure::kStandardDeviation), 0.0, 1e-15);
  EXPECT_NEAR(MeasureLogRatioSpread(a, 3.0 * a, SpreadMeasure::kCentralInterval), 0.0, 1e-15);
}

GTEST_TEST(PairSelection, CentralIntervalIsSigmaForANormalAndRobustToOutliers) {
  // Log ratios at the normal's quantiles (i + 0.5)/B: the central interval recovers σ closely.
  const int n = 2001;
  const double sigma = 0.2;
  Eigen::VectorXd a(n), b = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < n; ++i) {
    const double p = (i + 0.5) / n;
    // Inverse normal CDF by bisection on erfc (accurate enough for the test).
    double lo = -10.0, hi = 10.0;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    a[i] = std::exp(sigma * 0.5 * (lo + hi));
  }
  EXPECT_NEAR(MeasureLogRatioSpread(a, b, SpreadMeasure::kCentralInterval), sigma, 0.01 * sigma);
  EXPECT_NEAR(MeasureLogRatioSpread(a, b, SpreadMeasure::kStandardDeviation), sigma, 0.01 * sigma);
  // 5 % of replicas with S_a = 0 (log ratio −inf): the sd is gone, the interval hardly moves.
  for (int i = 0; i < n / 20; ++i) a[i * 20] = 0.0;
  EXPECT_EQ(MeasureLogRatioSpread(a, b, SpreadMeasure::kStandardDeviation), kInf);
  EXPECT_NEAR(MeasureLogRatioSpread(a, b, SpreadMeasure::kCentralInterval), sigma, 0.1 * sigma);
}

GTEST_TEST(PairSelection, ZerosAreInfiniteRatiosAndBothZeroIsUndetermined) {
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(4);
  Eigen::VectorXd a = ones;
  a[2] = 0.0;  // one replica says "object a is free": log ratio −inf
  EXPECT_EQ(MeasureLogRatioSpread(a, ones, SpreadMeasure::kStandardDeviation), kInf);
  EXPECT_EQ(MeasureLogRatioSpread(ones, a, SpreadMeasure::kStandardDeviation), kInf);
  // With one of four at −inf, the central interval's lower end (rank ⌈0.159·4⌉ = 1) is −inf.
  EXPECT_EQ(MeasureLogRatioSpread(a, ones, SpreadMeasure::kCentralInterval), kInf);
  // Every replica says both are free: undetermined, never "known".
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(4);
  EXPECT_EQ(MeasureLogRatioSpread(zeros, zeros, SpreadMeasure::kStandardDeviation), kInf);
  EXPECT_EQ(MeasureLogRatioSpread(zeros, zeros, SpreadMeasure::kCentralInterval), kInf);
  // ComputePairUncertainty counts the undetermined replicas.
  Eigen::MatrixXd r(4, 3);
  r << 0, 0, 1,  //
      0, 0, 2,   //
      1, 0, 3,   //
      1, 1, 4;
  const auto u = ComputePairUncertainty(r, kIds, {});
  ASSERT_EQ(u.size(), 3u);
  EXPECT_EQ(u[0].pair, ObjectPair(1, 2));
  EXPECT_EQ(u[0].num_undetermined, 2);
  EXPECT_EQ(u[0].spread, kInf);
  EXPECT_EQ(u[1].pair, ObjectPair(1, 3));
  EXPECT_EQ(u[1].num_undetermined, 0);
  EXPECT_EQ(u[1].spread, kInf);  // replicas 0 and 1 give −inf
}

GTEST_TEST(PairSelection, ChoosesTheWidestServedPairAndStopsWhenAllAreNarrow) {
  // Ratio 2/1 spread 0.3, 3/1 spread 0.05: pair (1, 2) and (2, 3) are wide, (1, 3) narrow.
  const Eigen::MatrixXd r = Replicas(8, 0.3, 0.05);
  const auto all = ComputePairUncertainty(r, kIds, {});
  ASSERT_EQ(all.size(), 3u);
  const double sd12 = MeasureLogRatioSpread(r.col(0), r.col(1), SpreadMeasure::kStandardDeviation);
  const double sd23 = MeasureLogRatioSpread(r.col(1), r.col(2), SpreadMeasure::kStandardDeviation);
  EXPECT_NEAR(all[0].spread, sd12, 1e-15);
  EXPECT_LT(all[1].spread, all[0].spread);
  EXPECT_GT(sd12, sd23);  // the alternating signs make the 2/3 spread 0.25, below 0.3
  const PairSelectionResult widest =
      SelectNextPair(r, kIds, {ObjectPair(1, 2), ObjectPair(1, 3), ObjectPair(2, 3)}, {});
  EXPECT_EQ(widest.status, PairSelectionStatus::kSelected);
  EXPECT_EQ(widest.choice.pair, ObjectPair(1, 2));
  ASSERT_EQ(widest.served.size(), 3u);
  // Only what is served counts: without (1, 2) the choice is (2, 3).
  EXPECT_EQ(SelectNextPair(r, kIds, {ObjectPair(1, 3), ObjectPair(3, 2)}, {}).choice.pair, ObjectPair(2, 3));
  // Only (1, 3) served, spread 0.05·sqrt(8/7) ≈ 0.053 > log(1.1)/2 ≈ 0.048: go on ...
  const PairSelectionResult narrow = SelectNextPair(r, kIds, {ObjectPair(1, 3)}, {});
  EXPECT_GT(narrow.choice.spread, PairSelectionParams{}.tolerance);
  EXPECT_EQ(narrow.status, PairSelectionStatus::kSelected);
  // ... and with half that spread, stop (the pair is still reported).
  const PairSelectionResult stop = SelectNextPair(Replicas(8, 0.3, 0.02), kIds, {ObjectPair(1, 3)}, {});
  EXPECT_EQ(stop.status, PairSelectionStatus::kStop);
  EXPECT_EQ(stop.choice.pair, ObjectPair(1, 3));
  // The tolerance is the rule's: a looser one stops where the default goes on.
  PairSelectionParams loose;
  loose.tolerance = 0.5;
  EXPECT_EQ(SelectNextPair(r, kIds, {ObjectPair(1, 2), ObjectPair(1, 3)}, {}, loose).status,
            PairSelectionStatus::kStop);
  EXPECT_NEAR(PairSelectionParams{}.tolerance, 0.5 * std::log(1.1), 1e-15);
}

GTEST_TEST(PairSelection, TiesGoToFewestDemonstrationsThenToTheSmallestPair) {
  // Every replica has a zero for object 3: (1, 3) and (2, 3) are both +inf.
  Eigen::MatrixXd r = Replicas(6, 0.1, 0.0);
  r.col(2).setZero();
  const std::vector<ObjectPair> served{ObjectPair(2, 3), ObjectPair(1, 3), ObjectPair(1, 2)};
  EXPECT_EQ(SelectNextPair(r, kIds, served, {}).choice.pair, ObjectPair(1, 3));  // smallest of the tie
  const std::vector<ObjectPair> history{ObjectPair(3, 1), ObjectPair(1, 2), ObjectPair(1, 3)};
  const PairSelectionResult after = SelectNextPair(r, kIds, served, history);
  EXPECT_EQ(after.choice.pair, ObjectPair(2, 3));  // (1, 3) was demonstrated twice, (2, 3) never
  EXPECT_EQ(after.choice.num_demonstrations, 0);
  std::map<ObjectPair, int> counts;
  for (const PairUncertainty& u : after.served) counts[u.pair] = u.num_demonstrations;
  EXPECT_EQ(counts[ObjectPair(1, 3)], 2);
  EXPECT_EQ(counts[ObjectPair(1, 2)], 1);
  // The order of served_pairs does not matter.
  const std::vector<ObjectPair> reversed(served.rbegin(), served.rend());
  EXPECT_EQ(SelectNextPair(r, kIds, reversed, history).choice.pair, ObjectPair(2, 3));
}

GTEST_TEST(PairSelection, RandomRuleIsUniformAndDeterministicPerSeed) {
  const std::vector<ObjectPair> served{ObjectPair(1, 2), ObjectPair(1, 3), ObjectPair(2, 3)};
  core::Rng rng(7), again(7);
  std::map<ObjectPair, int> counts;
  const int n = 3000;
  for (int i = 0; i < n; ++i) {
    const ObjectPair p = SelectRandomPair(served, rng);
    EXPECT_EQ(p, SelectRandomPair(served, again));
    ++counts[p];
  }
  ASSERT_EQ(counts.size(), 3u);
  for (const auto& [pair, c] : counts) EXPECT_NEAR(c, n / 3.0, 5.0 * std::sqrt(n * (1.0 / 3) * (2.0 / 3))) << pair;
}

GTEST_TEST(PairSelection, BadInputThrowsNamingIt) {
  const Eigen::MatrixXd r = Replicas(4, 0.1, 0.1);
  const std::vector<ObjectPair> served{ObjectPair(1, 2)};
  PLIANT_EXPECT_INVALID_ARGUMENT(ObjectPair(2, 2), "must differ");
  PLIANT_EXPECT_INVALID_ARGUMENT(ObjectPair(0, 2), "> 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectNextPair(r, {1, 2}, served, {}), "3 columns for 2 object ids");
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectNextPair(r.topRows(1), kIds, served, {}), "at least 2 replicas");
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectNextPair(r, {1, 2, 2}, served, {}), "appears twice");
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectNextPair(r, {1, 0, 3}, served, {}), "object id 0");
  Eigen::MatrixXd negative = r;
  negative(2, 1) = -0.5;
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectNextPair(negative, kIds, served, {}), "replica 2, column 1");
  Eigen::MatrixXd nan = r;
  nan(0, 0) = std::nan("");
  PLIANT_EXPECT_INVALID_ARGUMENT(ComputePairUncertainty(nan, kIds, {}), "finite and >= 0");
  Eigen::MatrixXd inf = r;
  inf(1, 2) = kInf;
  PLIANT_EXPECT_INVALID_ARGUMENT(ComputePairUncertainty(inf, kIds, {}), "finite and >= 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectNextPair(r, kIds, {}, {}), "served_pairs is empty");
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectNextPair(r, kIds, {ObjectPair(1, 2), ObjectPair(2, 1)}, {}), "appears twice");
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectNextPair(r, kIds, {ObjectPair(1, 4)}, {}), "served pair (1, 4)");
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectNextPair(r, kIds, served, {ObjectPair(5, 1)}), "demonstrated pair (1, 5)");
  PairSelectionParams params;
  params.tolerance = 0.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectNextPair(r, kIds, served, {}, params), "tolerance");
  params.tolerance = std::nan("");
  PLIANT_EXPECT_INVALID_ARGUMENT(ComputePairUncertainty(r, kIds, {}, params), "tolerance");
  PLIANT_EXPECT_INVALID_ARGUMENT(
      MeasureLogRatioSpread(Eigen::VectorXd::Ones(3), Eigen::VectorXd::Ones(4), SpreadMeasure::kStandardDeviation),
      "differ in size");
  core::Rng rng(1);
  PLIANT_EXPECT_INVALID_ARGUMENT(SelectRandomPair({}, rng), "served_pairs is empty");
}

}  // namespace
}  // namespace pliant::learning
