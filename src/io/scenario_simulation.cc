// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Reader of `[pliant.sim]` (scenario_simulation.h).
#include <pliant/io/scenario_simulation.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <pliant/io/velocity_samples.h>

#include "scenario_internal.h"

namespace pliant::io {
namespace {

// Number of whitespace/comma separated fields of a value.
std::size_t FieldCount(const std::string& value) {
  std::string s = value;
  for (char& c : s)
    if (c == ',') c = ' ';
  std::istringstream in(s);
  std::size_t n = 0;
  for (std::string field; in >> field;) ++n;
  return n;
}

// One value for every axis, or one per axis; each checked by `ok` (else Fail(`rule`)).
template <typename Ok>
Eigen::VectorXd PerAxis(const IniEntry& e, int axes, Ok&& ok, const char* rule) {
  const std::size_t n = FieldCount(e.value);
  Eigen::VectorXd v(axes);
  if (n == 1) {
    v.setConstant(e.AsDouble());
  } else if (n == static_cast<std::size_t>(axes)) {
    const std::vector<double> d = e.AsDoubles(n);
    for (int k = 0; k < axes; ++k) v[k] = d[static_cast<std::size_t>(k)];
  } else {
    e.Fail("needs 1 value or " + std::to_string(axes) + " (one per tangent axis), got " + std::to_string(n));
  }
  for (int k = 0; k < axes; ++k)
    if (!ok(v[k])) e.Fail(std::string(rule) + " (axis " + std::to_string(k) + ")");
  return v;
}

}  // namespace

ScenarioSimulation ReadScenarioSimulation(const IniSection& s, int num_velocities, double threshold,
                                          const std::string& base_dir, std::size_t num_regions) {
  s.MarkConsumed();
  ScenarioSimulation out;
  out.line = s.line();
  const int n = num_velocities;
  const auto non_negative = [](double v) { return v >= 0.0; };
  const auto positive = [](double v) { return v > 0.0; };
  sim::ContactSimulatorParams& p = out.params;
  p.controller.kp = PerAxis(s.Get("kp"), n, non_negative, "kp must be >= 0");
  p.controller.velocity_limit = PerAxis(s.Get("velocity_limit"), n, positive, "velocity_limit must be > 0");
  p.controller.ki = Eigen::VectorXd::Zero(n);
  p.controller.kd = Eigen::VectorXd::Zero(n);
  if (const IniEntry* e = s.Find("ki")) p.controller.ki = PerAxis(*e, n, non_negative, "ki must be >= 0");
  if (const IniEntry* e = s.Find("kd")) p.controller.kd = PerAxis(*e, n, non_negative, "kd must be >= 0");
  p.controller_frequency = internal::PositiveOr(s, "controller_frequency", p.controller_frequency);
  p.duration = internal::PositiveOr(s, "duration", p.duration);
  if (const IniEntry* e = s.Find("micro_step_cells")) {
    p.micro_step_cells = e->AsDouble();
    if (!(p.micro_step_cells > 0.0 && p.micro_step_cells <= 1.0)) e->Fail("must be in (0, 1]");
  }
  if (const IniEntry* e = s.Find("collision_tolerance_cells")) {
    p.collision_tolerance_cells = e->AsDouble();
    if (!(p.collision_tolerance_cells >= 0.0 && p.collision_tolerance_cells < 1.0)) e->Fail("must be in [0, 1)");
  }
  if (const IniEntry* e = s.Find("max_resolver_iterations")) {
    p.max_resolver_iterations = e->AsInt();
    if (p.max_resolver_iterations < 1) e->Fail("must be >= 1");
  }
  p.reached_distance = threshold;
  if (const IniEntry* e = s.Find("reached_distance")) {
    p.reached_distance = e->AsDouble();
    if (!(*p.reached_distance >= 0.0)) e->Fail("must be >= 0");
  }
  if (const IniEntry* e = s.Find("contact_controller")) p.contact_controller = e->AsBool();
  if (const IniEntry* e = s.Find("allow_contacts")) p.allow_contacts = e->AsBool();
  if (const IniEntry* e = s.Find("stop_on_resolve_failure")) p.stop_on_resolve_failure = e->AsBool();
  if (const IniEntry* e = s.Find("particles")) {
    out.particles = e->AsInt();
    if (out.particles < 1 || out.particles > 1000000) e->Fail("must be in [1, 1000000]");
  }
  // Convex-region labels.
  out.regions = num_regions > 0 ? ScenarioRegionSource::kGiven : ScenarioRegionSource::kAutomatic;
  if (const IniEntry* e = s.Find("regions")) {
    out.regions =
        e->AsChoice({"given", "automatic"}) == 0 ? ScenarioRegionSource::kGiven : ScenarioRegionSource::kAutomatic;
    if (out.regions == ScenarioRegionSource::kGiven && num_regions == 0)
      e->Fail("needs at least one [pliant.region.NAME] section");
  }
  if (const IniEntry* e = s.Find("regions.threshold")) {
    if (out.regions == ScenarioRegionSource::kGiven) e->Fail("is not used by regions = given");
    out.regions_threshold = e->AsDouble();
    if (!(*out.regions_threshold >= 0.0)) e->Fail("must be >= 0 (metres)");
  }
  try {
    sim::Validate(p);
  } catch (const std::invalid_argument& error) {  // e.g. too many control steps
    s.Fail(error.what());
  }

  // Noise.
  static const std::vector<std::string> kModels = {"none", "additive", "proportional", "thesis", "binned"};
  const IniEntry* model = s.Find("noise");
  out.noise_model = model ? kModels[model->AsChoice(kModels)] : "none";
  const auto require = [&](const char* key) -> const IniEntry& {
    const IniEntry* e = s.Find(key);
    if (e == nullptr) s.Fail("noise = " + out.noise_model + " needs '" + key + "'");
    return *e;
  };
  double stddev = 0.5;
  if (const IniEntry* e = s.Find("noise.stddev")) {
    stddev = e->AsDouble();
    if (!(stddev > 0.0 && stddev <= sim::kMaxTruncatedNormalStddev))
      e->Fail("must be in (0, " + std::to_string(sim::kMaxTruncatedNormalStddev) + "]");
  }
  if (out.noise_model == "additive" || out.noise_model == "proportional") {
    const Eigen::VectorXd bound = PerAxis(require("noise.bound"), n, non_negative, "noise.bound must be >= 0");
    for (int k = 0; k < n; ++k)
      out.noise.push_back(out.noise_model == "additive"
                              ? sim::ActuationNoise(sim::AdditiveNoise{stddev, bound[k]})
                              : sim::ActuationNoise(sim::ProportionalNoise{stddev, bound[k]}));
  } else if (out.noise_model == "thesis") {
    const Eigen::VectorXd k_prop = PerAxis(require("noise.k_prop"), n, non_negative, "noise.k_prop must be >= 0");
    const Eigen::VectorXd k_min = PerAxis(require("noise.k_min"), n, non_negative, "noise.k_min must be >= 0");
    for (int k = 0; k < n; ++k) out.noise.push_back(sim::ThesisNoise{stddev, k_prop[k], k_min[k]});
  } else if (out.noise_model == "binned") {
    const IniEntry& samples = require("noise.samples");
    int bins = 10;
    if (const IniEntry* e = s.Find("noise.bins")) {
      bins = e->AsInt();
      if (bins < 1) e->Fail("must be >= 1");
    }
    std::filesystem::path path(samples.AsString());
    if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
    const VelocitySamplesByAxis by_axis = ReadVelocitySamples(path.string());
    for (int k = 0; k < n; ++k) {
      const auto it = by_axis.find(k);
      if (it == by_axis.end()) {
        out.noise.push_back(sim::NoActuationNoise{});  // an axis without samples is exact
        continue;
      }
      try {
        out.noise.push_back(sim::BinnedNoise(it->second, bins));
      } catch (const std::invalid_argument& error) {
        samples.Fail(std::string("axis ") + std::to_string(k) + ": " + error.what());
      }
    }
    for (const auto& [axis, rows] : by_axis)
      if (axis >= n)
        samples.Fail("has samples of axis " + std::to_string(axis) + ", the robot has " + std::to_string(n) + " axes");
  }
  for (const char* key : {"noise.stddev", "noise.bound", "noise.k_prop", "noise.k_min", "noise.samples", "noise.bins"})
    if (const IniEntry* e = s.Find(key); e != nullptr) {
      const std::string k = key;
      const bool used = (k == "noise.stddev" && out.noise_model != "none" && out.noise_model != "binned") ||
                        (k == "noise.bound" && (out.noise_model == "additive" || out.noise_model == "proportional")) ||
                        ((k == "noise.k_prop" || k == "noise.k_min") && out.noise_model == "thesis") ||
                        ((k == "noise.samples" || k == "noise.bins") && out.noise_model == "binned");
      // `noise = none` (e.g. `--noise none`) switches noise off and leaves the parameters be.
      if (!used && out.noise_model != "none") e->Fail("is not used by noise = " + out.noise_model);
    }
  s.CheckAllConsumed();
  return out;
}

}  // namespace pliant::io
