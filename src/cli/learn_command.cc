// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// `pliant learn`: the active-learning loop of Phillips-Grafflin 2017, ch. 4 (§4.4; research
/// notes §2.4) on a probe scenario — learning::RunActiveLearning with a TaskGenerator over the
/// scenario's environment, a SensitivityLearner over its model and the probe problem's sample
/// predicate — with demonstrations from a folder, the planner under the scenario's hidden
/// sensitivities, or a person (a `.task` file and exit code 3 until its `.demo` is recorded).
/// Progress on stderr, the run as one JSON object, and `learning.json` / `learning.svg`.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include <ompl/util/RandomNumbers.h>
#include <nlohmann/json.hpp>

#include <pliant/app/probe_learning.h>
#include <pliant/app/scenario_problem.h>
#include <pliant/core/random.h>
#include <pliant/deform/object_sensitivities.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/io/scenario.h>
#include <pliant/io/sensitivity_ensemble_file.h>
#include <pliant/learning/active_learning.h>
#include <pliant/learning/insertion_demonstrator.h>

#include "cli_support.h"
#include "commands.h"
#include "demonstration_folder.h"
#include "learning_drawing.h"

namespace pliant::cli {
namespace {

// Quantiles of the replicas' relative sensitivities: Φ(−1) and Φ(+1), as pair_selection's
// central interval.
constexpr double kLowQuantile = 0.15865525393145707;
constexpr double kHighQuantile = 0.8413447460685429;

/// What one estimate says, relative to one reference object.
struct RelativeEstimate {
  std::vector<std::uint32_t> ids;  ///< Objects (the estimate's order); empty: no estimate yet.
  std::uint32_t reference = 0;     ///< The object whose sensitivity is 1.
  std::vector<double> value;       ///< Point estimate of S_k / S_reference.
  std::vector<double> low, high;   ///< 16 and 84 % replica quantiles of the same ratio.
  double max_spread = std::numeric_limits<double>::quiet_NaN();       ///< Over the served pairs.
  double max_ratio_error = std::numeric_limits<double>::quiet_NaN();  ///< Against the truth.
};

/// Nearest-rank quantile of `values` (sorted in place; NaN ranks as +inf).
double LearnQuantile(std::vector<double> values, double q) {
  for (double& v : values)
    if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

/// The estimate relative to its least sensitive object (the smallest positive estimate; the
/// first object if none is positive), each replica on the same reference.
RelativeEstimate Relative(const learning::SensitivityEstimate& e, const std::vector<learning::ObjectPair>& served,
                          const std::map<std::uint32_t, double>& truth, learning::SpreadMeasure measure) {
  RelativeEstimate r;
  if (e.object_ids.empty()) return r;
  r.ids = e.object_ids;
  Eigen::Index ref = 0;
  for (Eigen::Index k = 0; k < e.sensitivities.size(); ++k)
    if (e.sensitivities[k] > 0.0 && (!(e.sensitivities[ref] > 0.0) || e.sensitivities[k] < e.sensitivities[ref]))
      ref = k;
  r.reference = e.object_ids[static_cast<std::size_t>(ref)];
  for (Eigen::Index k = 0; k < e.sensitivities.size(); ++k) {
    r.value.push_back(e.sensitivities[k] / e.sensitivities[ref]);
    std::vector<double> ratios;
    for (Eigen::Index b = 0; b < e.replicas.rows(); ++b) ratios.push_back(e.replicas(b, k) / e.replicas(b, ref));
    r.low.push_back(ratios.empty() ? r.value.back() : LearnQuantile(ratios, kLowQuantile));
    r.high.push_back(ratios.empty() ? r.value.back() : LearnQuantile(ratios, kHighQuantile));
  }
  if (e.replicas.rows() >= 2 && e.object_ids.size() >= 2) {
    learning::PairSelectionParams selection;
    selection.measure = measure;
    r.max_spread = 0.0;
    for (const learning::PairUncertainty& u : learning::ComputePairUncertainty(e.replicas, e.object_ids, {}, selection))
      if (std::find(served.begin(), served.end(), u.pair) != served.end())
        r.max_spread = std::max(r.max_spread, u.spread);
  }
  r.max_ratio_error = learning::MaxRatioError(e, truth);
  return r;
}

std::string ObjectLabel(std::uint32_t id, const std::map<std::uint32_t, std::string>& names) {
  const auto it = names.find(id);
  return it == names.end() ? std::to_string(id) : it->second + "(" + std::to_string(id) + ")";
}

nlohmann::json ById(const std::vector<std::uint32_t>& ids, const std::vector<double>& values) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t k = 0; k < ids.size(); ++k) j[std::to_string(ids[k])] = values[k];
  return j;
}

nlohmann::json EstimateJson(const RelativeEstimate& r) {
  if (r.ids.empty()) return nullptr;
  nlohmann::json quantiles = nlohmann::json::object();
  for (std::size_t k = 0; k < r.ids.size(); ++k) quantiles[std::to_string(r.ids[k])] = {r.low[k], r.high[k]};
  return {{"reference", r.reference},
          {"sensitivities", ById(r.ids, r.value)},
          {"quantiles_16_84", quantiles},
          {"max_spread", r.max_spread},
          {"max_ratio_error", r.max_ratio_error}};
}

/// The progress line of one step (stderr).
std::string ProgressLine(const learning::LearningStep& step, const learning::LearnedDemonstration& record,
                         const RelativeEstimate& r, const std::map<std::uint32_t, std::string>& names,
                         const std::string& origin) {
  std::ostringstream os;
  const learning::ObjectPair& pair = step.request.task.pair;
  os << step.request.task_id << "  pair " << ObjectLabel(pair.first(), names) << "-"
     << ObjectLabel(pair.second(), names) << "  " << origin << " demo " << record.demonstration.poses.size()
     << " poses  samples " << record.piirl.samples.size() << "/" << record.sample_attempts;
  if (r.ids.empty()) {
    os << "  no estimate yet";
  } else {
    os << "  S/S_" << ObjectLabel(r.reference, names) << " [";
    for (std::size_t k = 0; k < r.ids.size(); ++k)
      os << (k == 0 ? "" : " ") << ObjectLabel(r.ids[k], names) << " " << FormatNumber(r.value[k]);
    os << "]  max spread " << FormatNumber(r.max_spread) << "  max ratio error " << FormatNumber(r.max_ratio_error);
  }
  os << "  update " << std::fixed << std::setprecision(2) << step.update_seconds << " s";
  return os.str();
}

learning::TaskRule LearnRule(const LearnOptions& options) {
  return options.random ? learning::TaskRule::kRandom : learning::TaskRule::kActive;
}

/// The file `pliant learn --out DIR` writes the final estimate's replicas to.
constexpr const char* kEnsembleFileName = "sensitivities.ens";

/// Writes the final estimate's bootstrap replicas (relative to its reference object) to `path`;
/// returns the learning JSON's "sensitivity_file" entry, null (and no file) without an estimate.
nlohmann::json WriteEnsemble(const learning::SensitivityEstimate& estimate, const io::Scenario& scenario,
                             const std::map<std::uint32_t, std::string>& names, const LearnOptions& options,
                             std::size_t demonstrations, const std::string& path) {
  io::EnsembleOfEstimateResult made = io::EnsembleOfEstimate(estimate);
  if (!made.file) {
    std::cerr << "no " << kEnsembleFileName << ": no estimate with a positive reference sensitivity" << std::endl;
    std::error_code ignored;  // a file of an earlier run must not pass for this run's
    std::filesystem::remove(path, ignored);
    return nullptr;
  }
  io::SensitivityEnsembleFile& file = *made.file;
  for (const std::uint32_t id : file.object_ids)
    if (const auto it = names.find(id); it != names.end()) file.names.emplace(id, it->second);
  file.scenario = scenario.problem.name;
  std::ostringstream source;
  source << "pliant learn " << options.scenario << ", rule " << learning::ToString(LearnRule(options)) << ", seed "
         << options.seed << ", demonstrator " << options.demonstrator << ", " << demonstrations << " demonstrations, "
         << (made.point_estimate ? "the point estimate" : "bootstrap replicas");
  std::string text = source.str();  // a scenario path may hold anything: keep the field one line
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  file.source = text;
  if (made.dropped_replicas > 0)
    file.notes = std::to_string(made.dropped_replicas) + " of " + std::to_string(estimate.replicas.rows()) +
                 " bootstrap replicas left out: reference value 0 or a ratio not finite";
  io::WriteSensitivityEnsemble(path, file);
  return {{"path", path},
          {"replicas", file.replicas.rows()},
          {"dropped_replicas", made.dropped_replicas},
          {"point_estimate", made.point_estimate},
          {"reference", *file.reference}};
}

}  // namespace

int RunLearn(const LearnOptions& options) {
  // OMPL 1.5.2 honours the seed only before its first RNG exists: seed before building anything.
  ompl::RNG::setSeed(options.seed);
  RouteOmplLogToStderr(options.verbose);
  PLIANT_THROW_UNLESS(
      options.demonstrator == "insertion" || options.demonstrator == "planner" || options.demonstrator == "files",
      "--demonstrator must be insertion, planner or files, got '" << options.demonstrator << "'");
  PLIANT_THROW_UNLESS(
      !io::IsRobotScenario(options.scenario),
      options.scenario << ": pliant learn needs a probe scenario ([pliant.probe]), not a robot scenario");
  const io::Scenario scenario = io::LoadOmplAppProblem(options.scenario, options.defines);
  PLIANT_THROW_UNLESS(scenario.probe.has_value(),
                      options.scenario << ": pliant learn needs a probe scenario (a [pliant.probe] section)");

  // The probe problem, built once: its model is the learner's, its validator the samples' judge.
  const auto problem =
      std::make_shared<const app::DeformationProblem>(app::MakeDeformationProblem(scenario, app::ProblemOptions{}));
  const std::map<std::uint32_t, double> truth = deform::ObjectSensitivities(problem->model->environment());
  std::map<std::uint32_t, std::string> names;
  for (const io::ScenarioMaterial& m : scenario.materials)
    if (truth.count(m.voxel.object_id) == 1) names.emplace(m.voxel.object_id, m.name);

  // The environment, kept alive by the problem that owns it (no copy).
  const std::shared_ptr<const grid::VoxelGrid<deform::DeformationVoxel>> environment(problem,
                                                                                     &problem->model->environment());
  const learning::TaskGenerator generator(environment);
  learning::SensitivityLearnerParams learner_params;
  learner_params.sampler.num_samples = options.samples;
  learner_params.bootstrap_replicas = options.replicas;
  learner_params.seed = core::DeriveSeed(options.seed, 1);
  learner_params.tip_B = Eigen::Vector3d(0.0, 0.0, 0.5 * scenario.probe->probe_length);
  learning::SensitivityLearner learner(problem->model, learner_params);
  learning::ActiveLearningParams params;
  params.rule = LearnRule(options);
  params.max_demonstrations = options.max_demos;
  params.min_demonstrations = options.min_demos;
  params.seed = core::DeriveSeed(options.seed, 0);
  params.Validate();

  const learning::SampleAcceptance accept = app::MakeProbeSampleAcceptance(problem);
  // The synthetic expert: straight insertions (default), or an OMPL planner (--time each).
  learning::Demonstrator planner;
  if (options.demonstrator == "insertion") {
    const Eigen::Isometry3d start = problem->map.ToPose(problem->setup->getProblemDefinition()->getStartState(0));
    planner = learning::InsertionDemonstrator(problem->model, *scenario.probe, start, {}, accept);
  } else if (options.demonstrator == "planner") {
    app::PlannedDemonstratorParams planner_params;
    planner_params.time = options.time;
    planner = app::PlannedDemonstrator(scenario, planner_params);
  }
  DemonstrationFolder folder(options.demos, planner, scenario.probe->target_tolerance, names);
  const std::vector<learning::ObjectPair> served = generator.PairsWithEdgePoints();

  std::cerr << "learn " << scenario.problem.name << ": " << truth.size() << " objects, " << served.size()
            << " pairs across gaps, rule " << learning::ToString(params.rule) << ", seed " << options.seed
            << ", demonstrator " << options.demonstrator << (options.demos.empty() ? "" : " (" + options.demos + ")")
            << std::endl;
  nlohmann::json steps = nlohmann::json::array();
  std::vector<RelativeEstimate> relatives;
  learning::SensitivityEstimate final_estimate;  // the last step's
  const auto progress = [&](const learning::LearningStep& step) {
    const learning::LearnedDemonstration& record = learner.demonstrations().back();
    final_estimate = step.estimate;
    relatives.push_back(Relative(step.estimate, served, truth, params.selection.measure));
    const RelativeEstimate& r = relatives.back();
    const auto origin = folder.origins().find(step.request.task_id);
    const std::string source = origin == folder.origins().end() ? "unknown" : ToString(origin->second);
    std::cerr << ProgressLine(step, record, r, names, source) << std::endl;
    const learning::DemonstrationTask& task = step.request.task;
    steps.push_back({{"task_id", step.request.task_id},
                     {"pair", {task.pair.first(), task.pair.second()}},
                     {"target", {task.target.x(), task.target.y(), task.target.z()}},
                     {"edge_point", {task.edge_point.x(), task.edge_point.y(), task.edge_point.z()}},
                     {"selected_spread", step.selected ? nlohmann::json(step.selected->spread) : nlohmann::json()},
                     {"demo_source", source},
                     {"demo_poses", record.demonstration.poses.size()},
                     {"samples_accepted", record.piirl.samples.size()},
                     {"samples_drawn", record.sample_attempts},
                     {"estimate", EstimateJson(r)},
                     {"update_seconds", step.update_seconds}});
  };

  nlohmann::json truth_json = nlohmann::json::object(), names_json = nlohmann::json::object();
  for (const auto& [id, s] : truth) truth_json[std::to_string(id)] = s;
  for (const auto& [id, name] : names) names_json[std::to_string(id)] = name;
  nlohmann::json result = {{"scenario", scenario.problem.name},
                           {"scenario_file", options.scenario},
                           {"rule", learning::ToString(params.rule)},
                           {"seed", options.seed},
                           {"demonstrator", options.demonstrator},
                           {"max_demos", options.max_demos},
                           {"min_demos", options.min_demos},
                           {"samples", options.samples},
                           {"replicas", options.replicas},
                           {"served_pairs", nlohmann::json::array()},
                           {"truth", truth_json},
                           {"names", names_json}};
  for (const learning::ObjectPair& p : served) result["served_pairs"].push_back({p.first(), p.second()});

  learning::LearningResult run;
  int exit_code = 0;
  try {
    run = learning::RunActiveLearning(
        learner, generator, [&folder](const learning::DemonstrationRequest& r) { return folder(r); }, accept, params,
        progress);
    result["stop"] = learning::ToString(run.stop);
  } catch (const AwaitingDemonstration& waiting) {
    std::cerr << "waiting for a demonstration: record " << waiting.demo_path()
              << " (what to demonstrate: " << waiting.task_path() << "), then run the same command again to go on"
              << std::endl;
    result["stop"] = "awaiting-demonstration";
    result["awaiting"] = {{"demo_file", waiting.demo_path()}, {"task_file", waiting.task_path()}};
    exit_code = 3;
  }
  result["steps"] = steps;
  result["final"] = relatives.empty() ? nlohmann::json() : EstimateJson(relatives.back());
  result["failures"] = run.failures;
  std::cerr << "stop: " << result["stop"].get<std::string>() << " after " << steps.size() << " demonstrations"
            << (run.failures.empty() ? "" : ", " + std::to_string(run.failures.size()) + " failures") << std::endl;
  for (const std::string& f : run.failures) std::cerr << "  failure: " << f << std::endl;

  if (!options.out_dir.empty()) {
    CreateOutputFolder(options.out_dir);
    result["out_dir"] = options.out_dir;
    result["sensitivity_file"] = WriteEnsemble(final_estimate, scenario, names, options, steps.size(),
                                               options.out_dir + "/" + kEnsembleFileName);
    WriteFileAtomically(options.out_dir + "/learning.json", [&](std::ostream& out) { out << result.dump(2) << "\n"; });
    LearningPicture picture;
    picture.title = scenario.problem.name + ": " + std::to_string(steps.size()) + " demonstrations, rule " +
                    learning::ToString(params.rule) + ", stop " + result["stop"].get<std::string>();
    picture.names = names;
    const double half_length = scenario.probe->probe_length / 2.0;
    for (const learning::LearnedDemonstration& d : learner.demonstrations()) {
      picture.targets.push_back(d.demonstration.target);
      const std::string& id = d.demonstration.task_id;  // "task-07" -> "7"
      const std::size_t digits = id.find_first_not_of('0', id.find_last_not_of("0123456789") + 1);
      picture.target_labels.push_back(digits == std::string::npos ? id : id.substr(digits));
      picture.tip_paths.emplace_back();
      for (const Eigen::Isometry3d& X : d.demonstration.poses)
        picture.tip_paths.back().push_back(X * Eigen::Vector3d(0.0, 0.0, half_length));
    }
    if (!relatives.empty() && !relatives.back().ids.empty()) {
      const RelativeEstimate& r = relatives.back();
      for (std::size_t k = 0; k < r.ids.size(); ++k)
        picture.bars.push_back({r.ids[k], r.value[k], r.low[k], r.high[k], truth.at(r.ids[k]) / truth.at(r.reference)});
      picture.reference = r.reference;
    }
    WriteFileAtomically(options.out_dir + "/learning.svg",
                        [&](std::ostream& out) { WriteLearningSvg(*environment, picture, out); });
  }
  if (options.json) {
    std::cout << result.dump() << std::endl;
    return exit_code;
  }
  std::cout << "scenario   " << scenario.problem.name << " (" << options.scenario << ")\n"
            << "rule       " << learning::ToString(params.rule) << ", seed " << options.seed << "\n"
            << "stop       " << result["stop"].get<std::string>() << " after " << steps.size() << " demonstrations\n";
  if (!relatives.empty() && !relatives.back().ids.empty()) {
    const RelativeEstimate& r = relatives.back();
    std::cout << std::left << std::setw(13) << "object" << std::setw(10) << "S/S_ref" << std::setw(24)
              << "16-84 % of replicas"
              << "truth\n";
    for (std::size_t k = 0; k < r.ids.size(); ++k)
      std::cout << std::setw(13) << ObjectLabel(r.ids[k], names) << std::setw(10) << FormatNumber(r.value[k])
                << std::setw(24) << "[" + FormatNumber(r.low[k]) + ", " + FormatNumber(r.high[k]) + "]"
                << FormatNumber(truth.at(r.ids[k]) / truth.at(r.reference)) << "\n";
    std::cout << "max ratio error " << FormatNumber(r.max_ratio_error) << "\n";
  }
  if (!options.out_dir.empty())
    std::cout << "wrote      " << options.out_dir << "/{learning.json,learning.svg"
              << (result["sensitivity_file"].is_null() ? "" : std::string(",") + kEnsembleFileName) << "}\n";
  return exit_code;
}

}  // namespace pliant::cli
