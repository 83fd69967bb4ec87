// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of deform::Calibrate: exact recovery of a known scale, the structure of the thesis'
/// three-path experiment (research notes §1.9), noise floor, least squares, bad inputs.
#include <pliant/deform/calibration.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <support/expect_throws_message.h>

namespace pliant::deform {
namespace {

// `runs` runs of a path whose state i has computed cost costs[i] and measured −scale·cost.
void AddPath(std::vector<CalibrationSample>* samples, const std::string& path, const std::vector<double>& costs,
             double scale, int runs, double offset = 0.0) {
  for (int run = 1; run <= runs; ++run)
    for (std::size_t i = 0; i < costs.size(); ++i)
      samples->push_back({path, "run" + std::to_string(run), static_cast<std::int64_t>(i), costs[i],
                          -(scale * costs[i] + (costs[i] > 0.0 ? offset : 0.0))});
}

TEST(CalibrationTest, RecoversAKnownScaleExactly) {
  std::vector<CalibrationSample> samples;
  AddPath(&samples, "a", {0.0, 0.5, 1.5, 4.0, 0.0}, 2.5, 3);
  AddPath(&samples, "b", {1.0, 2.0, 8.0}, 2.5, 2);
  const CalibrationResult r = Calibrate(samples, {});
  ASSERT_EQ(r.paths.size(), 2u);
  EXPECT_EQ(r.chosen_paths, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(r.factor, 2.5);
  EXPECT_EQ(r.median_factor, 2.5);
  EXPECT_EQ(r.least_squares_scale, 2.5);
  ASSERT_TRUE(r.r_squared.has_value());
  EXPECT_EQ(*r.r_squared, 1.0);
  EXPECT_EQ(r.least_squares_samples, samples.size());
  const PathCalibration& a = r.paths[0];
  EXPECT_EQ(a.runs, 3u);
  EXPECT_EQ(a.samples, 15u);
  EXPECT_EQ(a.ratio_samples, 9u);  // the zero-cost states give no ratio
  EXPECT_EQ(a.computed_total, 6.0);
  EXPECT_EQ(a.measured_total, 15.0);
  ASSERT_TRUE(a.relative_error.has_value());
  EXPECT_EQ(*a.relative_error, 0.0);
  EXPECT_EQ(*a.least_squares_relative_error, 0.0);
}

// The thesis' own figures (§3.3.5): computed costs 581 and 1240 against measured deformations
// 23 000 and 51 000 on its moderate and highest paths. One factor (the mean of the two paths'
// ratios, 39.59 and 41.13) calibrates both totals within 2 %.
TEST(CalibrationTest, ReproducesTheThesisFactorFromItsFigures) {
  std::vector<CalibrationSample> samples;
  // Each path spread over 4 states with the path's own ratio (the per-state split does not
  // change a path's mean ratio when the ratio is constant along it).
  AddPath(&samples, "moderate", {100.0, 200.0, 181.0, 100.0}, 23000.0 / 581.0, 1);
  AddPath(&samples, "highest", {400.0, 300.0, 340.0, 200.0}, 51000.0 / 1240.0, 1);
  const CalibrationResult r = Calibrate(samples, {});
  const double expected = 0.5 * (23000.0 / 581.0 + 51000.0 / 1240.0);  // 40.358
  EXPECT_NEAR(r.factor, expected, 1e-9);
  ASSERT_EQ(r.paths.size(), 2u);
  EXPECT_NEAR(r.paths[0].computed_total, 581.0, 1e-9);
  EXPECT_NEAR(r.paths[0].measured_total, 23000.0, 1e-6);
  EXPECT_NEAR(r.paths[1].computed_total, 1240.0, 1e-9);
  EXPECT_NEAR(r.paths[1].measured_total, 51000.0, 1e-6);
  // f·581 = 23 448 (+1.9 %), f·1240 = 50 044 (−1.9 %).
  EXPECT_NEAR(*r.paths[0].relative_error, expected * 581.0 / 23000.0 - 1.0, 1e-12);
  EXPECT_NEAR(*r.paths[1].relative_error, expected * 1240.0 / 51000.0 - 1.0, 1e-12);
  EXPECT_LT(std::abs(*r.paths[0].relative_error), 0.02);
  EXPECT_LT(std::abs(*r.paths[1].relative_error), 0.02);
}

TEST(CalibrationTest, ThesisStructureExcludesTheDeformationFreePath) {
  // Notes §1.9: "lowest" (154 states, computed 0, measured noise), "middle" (106 states) and
  // "worst" (79 states), 6 runs each; ratios 31 and 51 here, so the factor is their mean, 41.
  std::vector<CalibrationSample> samples;
  for (int run = 1; run <= 6; ++run)
    for (int i = 0; i < 154; ++i) samples.push_back({"lowest", std::to_string(run), i, 0.0, -30.0 - (i % 7)});
  std::vector<double> middle(106, 0.0), worst(79, 0.0);
  for (int i = 30; i < 66; ++i) middle[static_cast<std::size_t>(i)] = 25.0;  // 36 states × 25 = 900
  for (int i = 20; i < 60; ++i) worst[static_cast<std::size_t>(i)] = 41.5;   // 40 states × 41.5 = 1660
  AddPath(&samples, "middle", middle, 31.0, 6);
  AddPath(&samples, "worst", worst, 51.0, 6);
  const CalibrationResult r = Calibrate(samples, {});
  ASSERT_EQ(r.paths.size(), 3u);
  const PathCalibration& lowest = r.paths[0];
  EXPECT_EQ(lowest.path, "lowest");
  EXPECT_FALSE(lowest.chosen);
  EXPECT_FALSE(lowest.mean_ratio.has_value());
  EXPECT_EQ(lowest.computed_total, 0.0);
  EXPECT_EQ(*lowest.relative_error, -1.0);  // calibrated 0 against the noise it measured
  EXPECT_EQ(r.paths[1].computed_total, 900.0);
  EXPECT_EQ(r.paths[2].computed_total, 1660.0);
  EXPECT_EQ(r.chosen_paths, (std::vector<std::string>{"middle", "worst"}));
  EXPECT_DOUBLE_EQ(*r.paths[1].mean_ratio, 31.0);
  EXPECT_DOUBLE_EQ(*r.paths[2].median_ratio, 51.0);
  EXPECT_DOUBLE_EQ(r.factor, 41.0);
  EXPECT_DOUBLE_EQ(r.median_factor, 41.0);
  // Calibrated totals: 41·900 against 31·900 (+32 %), 41·1660 against 51·1660 (−19.6 %).
  EXPECT_NEAR(*r.paths[1].relative_error, 41.0 / 31.0 - 1.0, 1e-12);
  EXPECT_NEAR(*r.paths[2].relative_error, 41.0 / 51.0 - 1.0, 1e-12);
  // Least squares weights the costlier states: between 31 and 51, nearer 51.
  EXPECT_GT(r.least_squares_scale, 41.0);
  EXPECT_LT(r.least_squares_scale, 51.0);
  EXPECT_LT(*r.r_squared, 1.0);
  EXPECT_EQ(r.least_squares_samples, 6u * (106 + 79));
  // One path chosen: its own factor, zero error on it.
  CalibrationParams params;
  params.paths = {"worst"};
  const CalibrationResult w = Calibrate(samples, params);
  EXPECT_DOUBLE_EQ(w.factor, 51.0);
  EXPECT_DOUBLE_EQ(w.least_squares_scale, 51.0);
  EXPECT_NEAR(*w.paths[2].relative_error, 0.0, 1e-12);
  EXPECT_TRUE(w.paths[2].chosen);
  EXPECT_FALSE(w.paths[1].chosen);
}

TEST(CalibrationTest, NoiseFloorIsSubtractedFromTheMagnitude) {
  std::vector<CalibrationSample> samples;
  AddPath(&samples, "p", {0.0, 1.0, 2.0, 4.0}, 3.0, 2, 5.0);  // measured −(3c + 5) where c > 0
  samples.push_back({"p", "run1", 9, 0.0, 4.0});             // noise below the floor
  CalibrationParams params;
  params.noise_floor = 5.0;
  const CalibrationResult r = Calibrate(samples, params);
  EXPECT_EQ(r.factor, 3.0);
  EXPECT_EQ(r.least_squares_scale, 3.0);
  EXPECT_EQ(*r.r_squared, 1.0);
  EXPECT_EQ(CalibratedMeasurement(-7.0, 5.0), 2.0);
  EXPECT_EQ(CalibratedMeasurement(3.0, 5.0), 0.0);
  // Without the floor the ratios are larger and no longer constant.
  const CalibrationResult raw = Calibrate(samples, {});
  EXPECT_GT(raw.factor, 3.0);
  EXPECT_GT(*raw.paths[0].median_ratio, 3.0);
}

TEST(CalibrationTest, RejectsBadInputs) {
  std::vector<CalibrationSample> good;
  AddPath(&good, "a", {1.0, 2.0}, 2.0, 1);
  good.push_back({"free", "1", 0, 0.0, -3.0});
  PLIANT_EXPECT_INVALID_ARGUMENT(Calibrate({}, {}), "no samples");
  CalibrationParams params;
  params.noise_floor = -1.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(Calibrate(good, params), "noise_floor must be finite and >= 0, got -1");
  params = {};
  params.paths = {"missing"};
  PLIANT_EXPECT_INVALID_ARGUMENT(Calibrate(good, params), "chosen path 'missing' is not in the samples");
  params.paths = {"free"};
  PLIANT_EXPECT_INVALID_ARGUMENT(Calibrate(good, params), "chosen path 'free' has no state");
  params = {};
  params.noise_floor = 100.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(Calibrate(good, params), "no path has a state");
  std::vector<CalibrationSample> bad = good;
  bad[0].computed = -1.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(Calibrate(bad, {}), "computed cost must be finite and >= 0, got -1");
  bad = good;
  bad[1].measured = std::numeric_limits<double>::quiet_NaN();
  PLIANT_EXPECT_INVALID_ARGUMENT(Calibrate(bad, {}), "measured value must be finite");
  bad = good;
  bad[0].path.clear();
  PLIANT_EXPECT_INVALID_ARGUMENT(Calibrate(bad, {}), "empty path id");
  bad = good;
  bad[0].run.clear();
  PLIANT_EXPECT_INVALID_ARGUMENT(Calibrate(bad, {}), "empty run id");
}

}  // namespace
}  // namespace pliant::deform
