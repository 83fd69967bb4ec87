// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Calibrate (calibration.h).

#include <pliant/deform/calibration.h>

#include <map>
#include <utility>

#include <pliant/core/error.h>

namespace pliant::deform {

CalibrationResult Calibrate(const std::vector<CalibrationSample>& samples, const CalibrationParams& params) {
  PLIANT_THROW_UNLESS(!samples.empty(), "Calibrate: no samples");
  PLIANT_THROW_UNLESS(std::isfinite(params.noise_floor) && params.noise_floor >= 0.0,
                      "Calibrate: noise_floor must be finite and >= 0, got " << params.noise_floor);
  struct Accumulator {
    std::vector<double> ratios;
    std::map<std::string, std::pair<double, double>> run_totals;  // run -> (Σc, Σm')
    std::size_t samples = 0;
  };
  CalibrationResult result;
  std::map<std::string, std::size_t> index;
  std::vector<Accumulator> acc;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const CalibrationSample& s = samples[i];
    PLIANT_THROW_UNLESS(!s.path.empty(), "Calibrate: sample " << i << " has an empty path id");
    PLIANT_THROW_UNLESS(!s.run.empty(), "Calibrate: sample " << i << " (path '" << s.path << "') has an empty run id");
    PLIANT_THROW_UNLESS(std::isfinite(s.computed) && s.computed >= 0.0,
                        "Calibrate: sample " << i << " (path '" << s.path << "'): computed cost must be finite and "
                                             << ">= 0, got " << s.computed);
    PLIANT_THROW_UNLESS(std::isfinite(s.measured), "Calibrate: sample " << i << " (path '" << s.path
                                                                        << "'): measured value must be finite, got "
                                                                        << s.measured);
    auto [it, inserted] = index.try_emplace(s.path, acc.size());
    if (inserted) {
      acc.emplace_back();
      result.paths.emplace_back();
      result.paths.back().path = s.path;
    }
    Accumulator& a = acc[it->second];
    const double m = CalibratedMeasurement(s.measured, params.noise_floor);
    ++a.samples;
    if (s.computed > 0.0 && m > 0.0) a.ratios.push_back(m / s.computed);
    auto& totals = a.run_totals[s.run];
    totals.first += s.computed;
    totals.second += m;
  }
  for (std::size_t k = 0; k < acc.size(); ++k) {
    PathCalibration& p = result.paths[k];
    Accumulator& a = acc[k];
    p.samples = a.samples;
    p.runs = a.run_totals.size();
    p.ratio_samples = a.ratios.size();
    for (const auto& [run, totals] : a.run_totals) {
      p.computed_total += totals.first;
      p.measured_total += totals.second;
    }
    p.computed_total /= static_cast<double>(p.runs);
    p.measured_total /= static_cast<double>(p.runs);
    if (a.ratios.empty()) continue;
    double sum = 0.0;
    for (double r : a.ratios) sum += r;
    p.mean_ratio = sum / static_cast<double>(a.ratios.size());
    std::sort(a.ratios.begin(), a.ratios.end());
    const std::size_t n = a.ratios.size();
    p.median_ratio = n % 2 == 1 ? a.ratios[n / 2] : 0.5 * (a.ratios[n / 2 - 1] + a.ratios[n / 2]);
  }
  // Chosen paths.
  if (params.paths.empty()) {
    for (PathCalibration& p : result.paths) p.chosen = p.mean_ratio.has_value();
  } else {
    for (const std::string& name : params.paths) {
      const auto it = index.find(name);
      PLIANT_THROW_UNLESS(it != index.end(), "Calibrate: chosen path '" << name << "' is not in the samples");
      PathCalibration& p = result.paths[it->second];
      PLIANT_THROW_UNLESS(p.mean_ratio.has_value(), "Calibrate: chosen path '" << name << "' has no state where both "
                                                    << "the computed cost and the measurement are non-zero");
      p.chosen = true;
    }
  }
  std::size_t chosen = 0;
  for (const PathCalibration& p : result.paths) {
    if (!p.chosen) continue;
    ++chosen;
    result.chosen_paths.push_back(p.path);
    result.factor += *p.mean_ratio;
    result.median_factor += *p.median_ratio;
  }
  PLIANT_THROW_UNLESS(chosen > 0, "Calibrate: no path has a state where both the computed cost and the measurement "
                                  "are non-zero (noise floor " << params.noise_floor << ")");
  result.factor /= static_cast<double>(chosen);
  result.median_factor /= static_cast<double>(chosen);
  // Least squares through the origin over the chosen paths' samples.
  double scc = 0.0, scm = 0.0, sm = 0.0;
  for (const CalibrationSample& s : samples) {
    if (!result.paths[index[s.path]].chosen) continue;
    const double m = CalibratedMeasurement(s.measured, params.noise_floor);
    scc += s.computed * s.computed;
    scm += s.computed * m;
    sm += m;
    ++result.least_squares_samples;
  }
  result.least_squares_scale = scm / scc;  // scc > 0: a chosen path has a sample with c > 0
  const double mean_m = sm / static_cast<double>(result.least_squares_samples);
  double ss_res = 0.0, ss_tot = 0.0;
  for (const CalibrationSample& s : samples) {
    if (!result.paths[index[s.path]].chosen) continue;
    const double m = CalibratedMeasurement(s.measured, params.noise_floor);
    ss_res += (m - result.least_squares_scale * s.computed) * (m - result.least_squares_scale * s.computed);
    ss_tot += (m - mean_m) * (m - mean_m);
  }
  if (ss_tot > 0.0) result.r_squared = 1.0 - ss_res / ss_tot;
  else if (ss_res == 0.0) result.r_squared = 1.0;
  for (PathCalibration& p : result.paths) {
    if (p.measured_total == 0.0) continue;
    p.relative_error = (result.factor * p.computed_total - p.measured_total) / p.measured_total;
    p.least_squares_relative_error = (result.least_squares_scale * p.computed_total - p.measured_total) / p.measured_total;
  }
  return result;
}

}  // namespace pliant::deform
