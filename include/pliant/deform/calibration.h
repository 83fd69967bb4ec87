// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Calibration of computed deformation costs against measured deformation (paired samples).
///
/// Phillips-Grafflin 2017 (WPI PhD thesis), §3.3.5 / the ICRA 2014 physical experiment: planned
/// paths are executed several times while the deformation is measured at
/// every state (e.g. changed pixels); the scale between computed cost and measurement is
///
/// - the thesis factor: for each state where both the computed cost c and the measurement m'
///   are non-zero, the ratio m'/c; per path the mean (and the median) of the ratios of all its
///   runs pooled; the final factor is the mean of the chosen paths' mean ratios (the thesis
///   chose its "moderate" and "highest" paths). A path without such a state (e.g. the
///   deformation-free path) has no factor and is not chosen by default;
/// - a least-squares scale through the origin over every sample of the chosen paths,
///   k = Σ c·m' / Σ c², with R² = 1 − Σ(m' − k·c)² / Σ(m' − mean m')² (centred, so it can be
///   negative when a line through the origin fits worse than the mean);
/// - per path, the error the thesis reports: the relative error of the calibrated total cost
///   against the measured total, (f·C − M)/M, with C and M the per-run totals Σc and Σm'
///   averaged over the path's runs.
///
/// Measurements are used as m' = max(0, |m| − noise_floor): the thesis' camera counts are
/// negative pixel changes (the script takes absolute values) and a noise floor estimated from
/// static measurements is subtracted.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <pliant/core/error.h>

namespace pliant::deform {

/// One paired sample: a state of one execution (run) of one path.
struct CalibrationSample {
  std::string path;        ///< Path id.
  std::string run;         ///< Run id (unique within the path).
  std::int64_t state = -1; ///< State index along the path (−1 = not given; informative only).
  double computed = 0.0;   ///< Computed deformation cost of the state, finite and >= 0.
  double measured = 0.0;   ///< Measured deformation, finite (any sign; |m| is used).
};

/// Options of Calibrate.
struct CalibrationParams {
  /// Paths whose factors form the final factor (and whose samples the least-squares fit uses);
  /// empty: every path with at least one ratio, in order of first appearance.
  std::vector<std::string> paths;
  /// Subtracted from |measured|, clamped at 0; finite and >= 0.
  double noise_floor = 0.0;
};

/// Per-path figures.
struct PathCalibration {
  std::string path;                    ///< Path id.
  std::size_t runs = 0;                ///< Distinct runs.
  std::size_t samples = 0;             ///< Samples (all runs).
  std::size_t ratio_samples = 0;       ///< Samples with c > 0 and m' > 0.
  std::optional<double> mean_ratio;    ///< Mean of m'/c over ratio_samples (none without any).
  std::optional<double> median_ratio;  ///< Median of the same ratios.
  double computed_total = 0.0;         ///< Mean over runs of Σ c.
  double measured_total = 0.0;         ///< Mean over runs of Σ m'.
  bool chosen = false;                 ///< Used for the final factor.
  /// (factor·computed_total − measured_total) / measured_total; none if measured_total == 0.
  std::optional<double> relative_error;
  /// The same with the least-squares scale.
  std::optional<double> least_squares_relative_error;
};

/// Result of Calibrate.
struct CalibrationResult {
  std::vector<PathCalibration> paths;     ///< In order of first appearance in the samples.
  std::vector<std::string> chosen_paths;  ///< Paths forming the factors.
  double factor = 0.0;                    ///< Thesis factor: mean of the chosen mean ratios.
  double median_factor = 0.0;             ///< Mean of the chosen median ratios.
  double least_squares_scale = 0.0;       ///< k = Σ c·m' / Σ c² over the chosen paths' samples.
  std::optional<double> r_squared;        ///< Centred R² of m' ≈ k·c (none if all m' are equal and the fit is not exact).
  std::size_t least_squares_samples = 0;  ///< Samples in the fit.
};

/// m' = max(0, |m| − noise_floor).
inline double CalibratedMeasurement(double measured, double noise_floor) {
  return std::max(0.0, std::abs(measured) - noise_floor);
}

/// Fits the factors (see the file comment).
/// @throws std::invalid_argument for no samples, a bad noise floor, a non-finite or negative
///         computed cost, a non-finite measurement, an empty path or run id, a chosen path
///         that is unknown or has no ratio, or no usable path at all (each naming the value).
CalibrationResult Calibrate(const std::vector<CalibrationSample>& samples, const CalibrationParams& params);

}  // namespace pliant::deform
