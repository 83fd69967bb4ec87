// SPDX-License-Identifier: BSD-3-Clause
// `pliant calibrate`: the scale between computed deformation cost and measured deformation
// (deform::Calibrate; thesis §3.3.5) from a samples CSV.
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include <pliant/deform/calibration.h>
#include <pliant/io/calibration_samples.h>

#include "cli_support.h"
#include "commands.h"

namespace pliant::cli {
namespace {

nlohmann::json Optional(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

std::string OptionalText(const std::optional<double>& v) { return v ? FormatNumber(*v) : "-"; }

}  // namespace

int RunCalibrate(const CalibrateOptions& options) {
  const std::vector<deform::CalibrationSample> samples = io::ReadCalibrationSamples(options.samples);
  deform::CalibrationParams params;
  params.paths = options.paths;
  params.noise_floor = options.noise_floor;
  const deform::CalibrationResult r = deform::Calibrate(samples, params);
  if (options.json) {
    nlohmann::json paths = nlohmann::json::array();
    for (const deform::PathCalibration& p : r.paths)
      paths.push_back({{"path", p.path},
                       {"runs", p.runs},
                       {"samples", p.samples},
                       {"ratio_samples", p.ratio_samples},
                       {"mean_ratio", Optional(p.mean_ratio)},
                       {"median_ratio", Optional(p.median_ratio)},
                       {"computed_total", p.computed_total},
                       {"measured_total", p.measured_total},
                       {"chosen", p.chosen},
                       {"relative_error", Optional(p.relative_error)},
                       {"least_squares_relative_error", Optional(p.least_squares_relative_error)}});
    nlohmann::json j;
    j["samples_file"] = options.samples;
    j["samples"] = samples.size();
    j["noise_floor"] = options.noise_floor;
    j["chosen_paths"] = r.chosen_paths;
    j["factor"] = r.factor;
    j["median_factor"] = r.median_factor;
    j["least_squares_scale"] = r.least_squares_scale;
    j["r_squared"] = Optional(r.r_squared);
    j["least_squares_samples"] = r.least_squares_samples;
    j["paths"] = paths;
    std::cout << j.dump() << std::endl;
    return 0;
  }
  std::cout << "samples    " << samples.size() << " from " << options.samples << ", noise floor "
            << FormatNumber(options.noise_floor) << "\n\n";
  std::printf("%-16s %5s %8s %8s %11s %11s %14s %14s %6s %10s %10s\n", "path", "runs", "samples", "ratios",
              "mean ratio", "median", "computed/run", "measured/run", "chosen", "rel.err", "LS rel.err");
  for (const deform::PathCalibration& p : r.paths)
    std::printf("%-16s %5zu %8zu %8zu %11s %11s %14s %14s %6s %10s %10s\n", p.path.c_str(), p.runs, p.samples,
                p.ratio_samples, OptionalText(p.mean_ratio).c_str(), OptionalText(p.median_ratio).c_str(),
                FormatNumber(p.computed_total).c_str(), FormatNumber(p.measured_total).c_str(), p.chosen ? "yes" : "",
                OptionalText(p.relative_error).c_str(), OptionalText(p.least_squares_relative_error).c_str());
  std::cout << "\nfactor     " << FormatNumber(r.factor) << " (mean of the chosen paths' mean ratios; medians give "
            << FormatNumber(r.median_factor) << ")\n"
            << "LS scale   " << FormatNumber(r.least_squares_scale) << " through the origin, R^2 "
            << OptionalText(r.r_squared) << " over " << r.least_squares_samples << " samples\n";
  return 0;
}

}  // namespace pliant::cli
