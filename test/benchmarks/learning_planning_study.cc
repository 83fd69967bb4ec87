// SPDX-License-Identifier: BSD-3-Clause
// Planning with the recovered sensitivities (issue 12; thesis ch. 4, Table 4.1 and Fig. 4.6).
// For each seed the active loop of learning_study runs to MAX_DEMOS demonstrations on
// probe_insertion.cfg (truth L 1, M 3, H 9; learning_study's defaults, nothing tuned here); then
// paths are planned with what was learned and charged under the TRUE sensitivities:
//
//  * Table 4.1 shape: for the demonstrated targets, the per-class (L, M, H) deformation of the
//    demonstrations (the expert's) against paths planned with the recovered weights.
//  * Fig. 4.6 shape: for new targets (the task generator on another random stream of the same
//    seed, TARGETS per served pair), the true cost of each planner's path over the optimum (the
//    expert's, which plans with the truth), and how often the path deforms the pair's softer
//    object at least as much as the stiffer one.
//
// The planners are the expert's own search (learning::InsertionDemonstrator: straight insertions
// in a cone, the cheapest the puncture re-check accepts) with other weights over the features
// (path length, swept voxels per object):
//   truth     (1 − p, p·S_true)                     — the expert (p = 0.5)
//   learned   PIIRL's normalised weights as they are (length weight included)
//   ratios    (1 − p, p·c·ŝ): the learned ratios at the truth's scale, c = ΣS_true/Σŝ (an
//             oracle for the scale, which PIIRL cannot know; it isolates the ratios)
//   uniform   (1 − p, p·mean S_true): all objects equal — what planning without learning gets,
//             at the same oracle scale as `ratios`
//
//   learning_planning_study [SEEDS [MAX_DEMOS [TARGETS]]] [--ompl SECONDS [--ompl-targets N] [--ompl-planner P]
//   [--ompl-presample G]]
//
// --ompl also plans the first N demonstrated targets of every seed with `probeinsertion` (inner
// planner P, default rrtstar; G goals presampled, default 20) and LearnedDeformationObjective (mean over
// the bootstrap replicas).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <pliant/app/probe_learning.h>
#include <pliant/app/scenario_problem.h>
#include <pliant/core/random.h>
#include <pliant/io/scenario.h>
#include <pliant/learning/active_learning.h>
#include <pliant/learning/insertion_demonstrator.h>
#include <pliant/learning/sensitivity_classes.h>
#include <pliant/learning/task_generator.h>
#include <pliant/ompl_bridge/learned_deformation_objective.h>
#include <pliant/ompl_bridge/planner_registry.h>

#include "bench_stats.h"
#include "probe_learning_setup.h"

namespace {

using namespace pliant;

using bench::Quantile;

constexpr double kP = 0.5;                        // the expert's Pareto weight (InsertionDemonstratorParams)
constexpr std::uint64_t kNewTargetStream = 4146;  // DeriveSeed index of the new targets' generator
const char* const kPlanners[] = {"truth", "learned", "ratios", "uniform"};
constexpr int kNumPlanners = 4;
constexpr int kTruth = 0;

// The expert's family for one target, with every candidate's features, so each planner's choice
// is a re-ranking (no candidate featurised twice) and each predicate call happens at most once.
class Family {
 public:
  Family(const learning::InsertionDemonstrator& expert, const deform::DeformationCostModel& model,
         const learning::ProbeTask& task, const Eigen::Vector3d& target, double tolerance,
         const learning::SampleAcceptance& accept)
      : candidates_(expert.Candidates(target)), accept_(&accept), accepted_(candidates_.size(), -1) {
    const learning::TrajectoryFeatureParams fp = learning::InsertionDemonstratorParams{}.features;
    for (const learning::InsertionCandidate& c : candidates_) {
      features_.push_back(learning::ComputeTrajectoryFeatures(model, c.poses, fp));
      in_goal_.push_back((task.Tip(c.poses.back()) - target).norm() <= tolerance);
    }
  }

  // Index of the cheapest accepted candidate under `weights` (ties: the expert's order), or -1.
  int Choose(const Eigen::VectorXd& weights) {
    std::vector<double> cost(candidates_.size());
    for (std::size_t i = 0; i < cost.size(); ++i) cost[i] = weights.dot(features_[i].totals);
    std::vector<int> order(candidates_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost[a] < cost[b]; });
    for (const int i : order) {
      if (!in_goal_[i]) continue;
      if (accepted_[i] < 0) accepted_[i] = (*accept_)(candidates_[i].poses) ? 1 : 0;
      if (accepted_[i] == 1) return i;
    }
    return -1;
  }

  const learning::TrajectoryFeatures& features(int i) const { return features_[static_cast<std::size_t>(i)]; }
  const std::vector<Eigen::Isometry3d>& poses(int i) const { return candidates_[static_cast<std::size_t>(i)].poses; }

 private:
  std::vector<learning::InsertionCandidate> candidates_;
  const learning::SampleAcceptance* accept_;
  std::vector<learning::TrajectoryFeatures> features_;
  std::vector<bool> in_goal_;
  std::vector<int> accepted_;  // -1 not asked, 0 refused, 1 accepted
};

// What one planned (or demonstrated) path costs under the truth.
struct Charged {
  double cost = 0.0;          // (1 − p)·length + p·Σ S_k n_k
  Eigen::VectorXd by_class;   // Σ_{k∈c} S_k n_k, classes ascending (L, M, H)
  bool softer_first = false;  // the pair's lower-S object swept at least as much as the other
  int side = 0;               // sign(n_softer − n_stiffer)
};

Charged Charge(const learning::TrajectoryFeatures& f, const Eigen::VectorXd& truth_weights,
               const std::vector<learning::SensitivityClass>& classes, const learning::ObjectPair& pair,
               const std::map<std::uint32_t, double>& truth) {
  Charged c;
  c.cost = truth_weights.dot(f.totals);
  c.by_class = learning::ClassDeformationCosts(f, classes);
  std::uint32_t soft = pair.first(), stiff = pair.second();
  if (truth.at(soft) > truth.at(stiff)) std::swap(soft, stiff);
  const auto column = [&](std::uint32_t id) {
    return f.totals(1 + (std::find(f.object_ids.begin(), f.object_ids.end(), id) - f.object_ids.begin()));
  };
  const double d = column(soft) - column(stiff);
  c.softer_first = d >= 0.0;
  c.side = (d > 0.0) - (d < 0.0);
  return c;
}

// Feature weights (length, objects of `ids`) of cost (1 − p)·length + p·Σ S_k n_k.
Eigen::VectorXd Weights(const std::vector<std::uint32_t>& ids, const std::map<std::uint32_t, double>& s) {
  Eigen::VectorXd w(1 + static_cast<Eigen::Index>(ids.size()));
  w(0) = 1.0 - kP;
  for (std::size_t k = 0; k < ids.size(); ++k) w(1 + static_cast<Eigen::Index>(k)) = kP * s.at(ids[k]);
  return w;
}

struct OmplOutcome {
  bool exact = false;
  double seconds = 0.0;
  double true_cost = std::numeric_limits<double>::quiet_NaN();  // of the path found (exact only)
  double demo_cost = std::numeric_limits<double>::quiet_NaN();
  std::string status;  // the planner's
};

struct SeedResult {
  // Demonstrated targets: per planner (index 0 = the demonstrations themselves), per task.
  std::vector<std::vector<Charged>> demonstrated{kNumPlanners};
  int truth_matches_demo = 0;  // planning with the truth reproduced the demonstration exactly
  // New targets: per planner, per target.
  std::vector<std::vector<Charged>> fresh{kNumPlanners};
  Eigen::VectorXd learned_ratio;  // ŝ relative to the smallest positive ŝ, object_ids order
  double scale = 0.0;             // c of `ratios`: ΣS_true / Σŝ (1: PIIRL found the truth's scale)
  double max_ratio_error = 0.0;   // learning::MaxRatioError of the final estimate
  std::vector<OmplOutcome> ompl;
  double seconds = 0.0;
};

struct Options {
  int seeds = 10;
  int max_demos = 12;
  int targets_per_pair = 2;
  double ompl_seconds = 0.0;  // 0: no OMPL part
  int ompl_targets = 4;
  std::string ompl_planner = "rrtstar";
  int ompl_presample = 20;  // probeinsertion's default
};

OmplOutcome PlanWithOmpl(const io::Scenario& scenario, const learning::SensitivityEstimate& estimate,
                         const Eigen::Vector3d& target, const Options& o, const Eigen::VectorXd& truth_weights,
                         const learning::SampleAcceptance& accept, const deform::DeformationCostModel& model) {
  io::Scenario task = scenario;
  task.probe = learning::WithTarget(*scenario.probe, target);
  app::ProblemOptions options;
  options.objective = ompl_bridge::ObjectiveKind::kWeighted;
  options.p = kP;
  options.variant = deform::PathCostVariant::kSweptOnce;
  options.planner_name = "probeinsertion";
  const app::DeformationProblem problem = app::MakeDeformationProblem(task, options);
  ompl::geometric::SimpleSetup& setup = *problem.setup;
  const auto si = setup.getSpaceInformation();
  ompl_bridge::LearnedDeformationObjectiveParams lp;
  lp.p = kP;
  lp.risk = ompl_bridge::SensitivityRisk::kMean;
  setup.setOptimizationObjective(std::make_shared<ompl_bridge::LearnedDeformationObjective>(
      si, problem.model, problem.map, ompl_bridge::SensitivityEnsemble{estimate.object_ids, estimate.replicas}, lp));
  setup.setPlanner(ompl_bridge::PlannerRegistry::Default().Allocate(
      "probeinsertion", si, {{"planner", o.ompl_planner}, {"presample", std::to_string(o.ompl_presample)}}));
  OmplOutcome out;
  const auto t0 = std::chrono::steady_clock::now();
  const ompl::base::PlannerStatus status = setup.solve(o.ompl_seconds);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.status = status.asString();
  out.exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION && setup.haveExactSolutionPath();
  if (!out.exact) return out;
  std::vector<Eigen::Isometry3d> poses;
  const ompl::geometric::PathGeometric& path = setup.getSolutionPath();
  for (std::size_t i = 0; i < path.getStateCount(); ++i) poses.push_back(problem.map.ToPose(path.getState(i)));
  if (!accept(poses)) {  // the planner re-checks; this is the study's own check with the samples' judge
    out.exact = false;
    out.status = "rejected by the re-check";
    return out;
  }
  out.true_cost = truth_weights.dot(
      learning::ComputeTrajectoryFeatures(model, poses, learning::InsertionDemonstratorParams{}.features).totals);
  return out;
}

SeedResult RunSeed(const io::Scenario& scenario, std::uint64_t seed, const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  // The loop exactly as learning_study runs it (active rule, library defaults, no early stop).
  bench::ProbeLearningSetup setup(scenario, {}, seed);
  const std::shared_ptr<const app::DeformationProblem>& problem = setup.problem;
  const learning::SampleAcceptance& accept = setup.accept;
  learning::SensitivityLearner& learner = setup.learner;
  const learning::InsertionDemonstrator& expert = setup.expert;
  const learning::TaskGenerator& generator = setup.generator;
  learning::ActiveLearningParams ap;
  ap.seed = seed;
  ap.max_demonstrations = o.max_demos;
  ap.selection.tolerance = 1e-12;
  const learning::LearningResult run = learning::RunActiveLearning(learner, generator, expert, accept, ap);
  SeedResult out;
  if (run.steps.empty()) return out;
  const learning::SensitivityEstimate& estimate = run.steps.back().estimate;

  // The planners' weights over the feature columns.
  const std::map<std::uint32_t, double>& truth = expert.true_sensitivities();
  const std::vector<std::uint32_t>& ids = estimate.object_ids;
  const std::vector<learning::SensitivityClass> classes = learning::GroupBySensitivity(truth);
  std::vector<Eigen::VectorXd> weights(kNumPlanners);
  weights[kTruth] = Weights(ids, truth);
  weights[1] = estimate.fit.normalized_weights;
  const Eigen::VectorXd learned = estimate.fit.normalized_weights.tail(static_cast<Eigen::Index>(ids.size()));
  double truth_sum = 0.0;
  for (const std::uint32_t id : ids) truth_sum += truth.at(id);
  const double scale = learned.sum() > 0.0 ? truth_sum / learned.sum() : 0.0;
  std::map<std::uint32_t, double> rescaled, uniform;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    rescaled[ids[k]] = scale * learned(static_cast<Eigen::Index>(k));
    uniform[ids[k]] = truth_sum / static_cast<double>(ids.size());
  }
  weights[2] = Weights(ids, rescaled);
  weights[3] = Weights(ids, uniform);
  const double smallest =
      learned.maxCoeff() > 0.0
          ? (learned.array() > 0.0).select(learned.array(), std::numeric_limits<double>::infinity()).minCoeff()
          : std::numeric_limits<double>::quiet_NaN();
  out.learned_ratio = learned / smallest;
  out.scale = scale;
  out.max_ratio_error = learning::MaxRatioError(estimate, truth);

  const learning::ProbeTask& task = *problem->probe;
  const double tolerance = scenario.probe->target_tolerance;
  const learning::TrajectoryFeatureParams fp = learning::InsertionDemonstratorParams{}.features;

  // Table 4.1: the demonstrated targets.
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    const learning::DemonstrationTask& t = run.steps[i].request.task;
    const learning::Demonstration& demo = learner.demonstrations()[i].demonstration;
    Family family(expert, *problem->model, task, t.target, tolerance, accept);
    const learning::TrajectoryFeatures demo_features =
        learning::ComputeTrajectoryFeatures(*problem->model, demo.poses, fp);
    out.demonstrated[kTruth].push_back(Charge(demo_features, weights[kTruth], classes, t.pair, truth));
    const int own = family.Choose(weights[kTruth]);
    if (own >= 0 && family.poses(own).size() == demo.poses.size() &&
        std::equal(demo.poses.begin(), demo.poses.end(), family.poses(own).begin(),
                   [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) { return a.isApprox(b, 1e-12); }))
      ++out.truth_matches_demo;
    // The family holds the demonstration (the expert chose it from it), so every planner finds
    // an accepted candidate; if not, the expert was not what this study assumes.
    if (own < 0) throw std::logic_error("learning_planning_study: the expert's family lost its demonstration");
    for (int p = 1; p < kNumPlanners; ++p)
      out.demonstrated[static_cast<std::size_t>(p)].push_back(
          Charge(family.features(family.Choose(weights[static_cast<std::size_t>(p)])), weights[kTruth], classes, t.pair,
                 truth));
  }

  // Fig. 4.6: new targets from the generator on another stream of this seed.
  core::Rng rng(core::DeriveSeed(seed, kNewTargetStream));
  for (const learning::ObjectPair& pair : generator.PairsWithEdgePoints())
    for (int n = 0; n < o.targets_per_pair; ++n) {
      const learning::TaskGenerationResult g = generator.Generate(pair, rng);
      if (g.status != learning::TaskGenerationStatus::kOk) break;  // the corner pairs: no target
      Family family(expert, *problem->model, task, g.task.target, tolerance, accept);
      if (family.Choose(weights[kTruth]) < 0) continue;  // no straight insertion reaches it: no optimum to compare with
      for (int p = 0; p < kNumPlanners; ++p)
        out.fresh[static_cast<std::size_t>(p)].push_back(
            Charge(family.features(family.Choose(weights[static_cast<std::size_t>(p)])), weights[kTruth], classes, pair,
                   truth));
    }

  if (o.ompl_seconds > 0.0)
    for (int i = 0; i < std::min<int>(o.ompl_targets, static_cast<int>(run.steps.size())); ++i) {
      OmplOutcome r = PlanWithOmpl(scenario, estimate, run.steps[static_cast<std::size_t>(i)].request.task.target, o,
                                   weights[kTruth], accept, *problem->model);
      r.demo_cost = out.demonstrated[kTruth][static_cast<std::size_t>(i)].cost;
      out.ompl.push_back(r);
    }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void PrintQuartiles(const char* label, const std::vector<double>& v) {
  std::printf("%s %.3f [%.3f, %.3f] (n %zu)", label, Quantile(v, 0.5), Quantile(v, 0.25), Quantile(v, 0.75), v.size());
}

// Mean per class and of the total over all paths of one planner.
void PrintClassMeans(const char* name, const std::vector<Charged>& paths, std::size_t num_classes) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(num_classes));
  double cost = 0.0;
  for (const Charged& c : paths) {
    sum += c.by_class;
    cost += c.cost;
  }
  const double n = std::max<double>(1.0, static_cast<double>(paths.size()));
  std::printf("  %-12s", name);
  for (Eigen::Index c = 0; c < sum.size(); ++c) std::printf(" %9.1f", sum(c) / n);
  std::printf(" %9.1f %9.2f\n", sum.sum() / n, cost / n);
}

}  // namespace

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  Options o;
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--ompl" && i + 1 < argc) {
      o.ompl_seconds = std::stod(argv[++i]);
    } else if (a == "--ompl-targets" && i + 1 < argc) {
      o.ompl_targets = std::stoi(argv[++i]);
    } else if (a == "--ompl-presample" && i + 1 < argc) {
      o.ompl_presample = std::stoi(argv[++i]);
    } else if (a == "--ompl-planner" && i + 1 < argc) {
      o.ompl_planner = argv[++i];
    } else if (positional == 0) {
      o.seeds = std::stoi(a), ++positional;
    } else if (positional == 1) {
      o.max_demos = std::stoi(a), ++positional;
    } else if (positional == 2) {
      o.targets_per_pair = std::stoi(a), ++positional;
    } else {
      std::fprintf(stderr, "learning_planning_study: unexpected argument '%s'\n", a.c_str());
      return 2;
    }
  }
  const io::Scenario scenario =
      io::LoadScenario(std::string(PLIANT_SOURCE_DATA_DIR) + "/scenarios/probe_insertion.cfg");
  std::printf("learning_planning_study: %d seeds, %d demonstrations (active rule), %d new targets per served pair",
              o.seeds, o.max_demos, o.targets_per_pair);
  if (o.ompl_seconds > 0.0)
    std::printf("; OMPL probeinsertion(%s, presample %d) %.1f s on %d demonstrated targets per seed",
                o.ompl_planner.c_str(), o.ompl_presample, o.ompl_seconds, o.ompl_targets);
  std::printf("\n");

  std::vector<SeedResult> seeds;
  for (int s = 1; s <= o.seeds; ++s) {
    seeds.push_back(RunSeed(scenario, static_cast<std::uint64_t>(s), o));
    const SeedResult& r = seeds.back();
    std::printf(
        "seed %2d: %zu demonstrations (truth re-plans %d exactly), %zu new targets, %.1f s; largest ratio error "
        "%.3g, scale c %.3g; learned S/S_min:",
        s, r.demonstrated[kTruth].size(), r.truth_matches_demo, r.fresh[kTruth].size(), r.seconds, r.max_ratio_error,
        r.scale);
    for (Eigen::Index k = 0; k < r.learned_ratio.size(); ++k) std::printf(" %.3g", r.learned_ratio(k));
    std::printf("\n");
    std::fflush(stdout);
  }

  // Classes, for the header (the truth is the scenario's; every seed has the same).
  std::printf("\nTable 4.1 shape: mean true deformation per class on the demonstrated targets (all seeds)\n");
  std::printf("  %-12s %9s %9s %9s %9s %9s\n", "path", "L (S 1)", "M (S 3)", "H (S 9)", "all", "cost");
  const char* const rows[] = {"demonstrated", "learned", "ratios", "uniform"};
  for (int p = 0; p < kNumPlanners; ++p) {
    std::vector<Charged> all;
    for (const SeedResult& r : seeds)
      all.insert(all.end(), r.demonstrated[static_cast<std::size_t>(p)].begin(),
                 r.demonstrated[static_cast<std::size_t>(p)].end());
    PrintClassMeans(rows[p], all, 3);
  }
  std::printf("  per-task true cost over the demonstration's:\n");
  for (int p = 1; p < kNumPlanners; ++p) {
    std::vector<double> ratio;
    int same_side = 0, n = 0;
    for (const SeedResult& r : seeds)
      for (std::size_t i = 0; i < r.demonstrated[kTruth].size(); ++i) {
        ratio.push_back(r.demonstrated[static_cast<std::size_t>(p)][i].cost / r.demonstrated[kTruth][i].cost);
        same_side += r.demonstrated[static_cast<std::size_t>(p)][i].side == r.demonstrated[kTruth][i].side;
        ++n;
      }
    std::printf("    %-8s", kPlanners[p]);
    PrintQuartiles(" median", ratio);
    std::printf("; leans to the same side as the demonstration in %d/%d\n", same_side, n);
  }

  if (o.targets_per_pair > 0) {
    std::printf(
        "\nFig. 4.6 shape: new targets, true cost over the optimum (truth) and the softer object deformed\n"
        "at least as much as the stiffer\n");
    for (int p = 0; p < kNumPlanners; ++p) {
      std::vector<double> ratio;
      int softer = 0, same_side = 0, optimal = 0, n = 0;
      for (const SeedResult& r : seeds)
        for (std::size_t i = 0; i < r.fresh[kTruth].size(); ++i) {
          const Charged& c = r.fresh[static_cast<std::size_t>(p)][i];
          ratio.push_back(c.cost / r.fresh[kTruth][i].cost);
          softer += c.softer_first;
          same_side += c.side == r.fresh[kTruth][i].side;
          optimal += ratio.back() <= 1.0 + 1e-12;
          ++n;
        }
      std::printf("  %-8s", kPlanners[p]);
      PrintQuartiles(" cost/optimal median", ratio);
      std::printf(" q90 %.3f; optimal %d/%d; softer >= stiffer %d/%d; same side as optimum %d/%d\n",
                  Quantile(ratio, 0.9), optimal, n, softer, n, same_side, n);
    }
    std::printf("  mean true deformation per class on the new targets:\n");
    std::printf("  %-12s %9s %9s %9s %9s %9s\n", "path", "L (S 1)", "M (S 3)", "H (S 9)", "all", "cost");
    for (int p = 0; p < kNumPlanners; ++p) {
      std::vector<Charged> all;
      for (const SeedResult& r : seeds)
        all.insert(all.end(), r.fresh[static_cast<std::size_t>(p)].begin(), r.fresh[static_cast<std::size_t>(p)].end());
      PrintClassMeans(kPlanners[p], all, 3);
    }
  }

  if (o.ompl_seconds > 0.0) {
    int exact = 0, n = 0;
    std::vector<double> ratio, secs;
    std::map<std::string, int> statuses;
    for (const SeedResult& r : seeds)
      for (const OmplOutcome& x : r.ompl) {
        ++n;
        ++statuses[x.status];
        secs.push_back(x.seconds);
        if (!x.exact) continue;
        ++exact;
        ratio.push_back(x.true_cost / x.demo_cost);
      }
    std::printf("\nOMPL probeinsertion(%s) with LearnedDeformationObjective (mean), %.1f s: exact %d/%d;",
                o.ompl_planner.c_str(), o.ompl_seconds, exact, n);
    PrintQuartiles(" true cost over the demonstration's median", ratio);
    PrintQuartiles("; seconds median", secs);
    std::printf("\n  statuses:");
    for (const auto& [status, count] : statuses) std::printf(" %s %d;", status.c_str(), count);
    std::printf("\n");
  }
  return 0;
}
