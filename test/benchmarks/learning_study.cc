// SPDX-License-Identifier: BSD-3-Clause
// The learning study of issue 12 (thesis ch. 4, §4.5): sensitivities recovered from
// demonstrations of the six-object probe task, active task choice against random, over seeds.
// Demonstrations come from learning::InsertionDemonstrator under the scenario's own (hidden)
// sensitivities; samples are kept valid and puncture-free by the PunctureMotionValidator.
//
//   learning_study [SEEDS [MAX_DEMOS [--pstd M] [--rstd RAD] [--l1 L] [--samples K] [SECTION:KEY=VALUE ...]]]
//
// --pstd/--rstd/--l1/--samples set the sampler's position and rotation noise, PIIRL's L1 weight
// and the samples per demonstration (defaults: the library's).
//
// For each rule and seed it runs RunActiveLearning up to MAX_DEMOS demonstrations (the active
// rule's own stop is reported, and the run goes on to MAX_DEMOS so both curves have every point)
// and prints, per number of demonstrations, the median and quartiles over seeds of the largest
// sensitivity-ratio error, then the demonstrations each seed needed to reach 10 % (and stay
// there), the update times, and the active rule's stop points. Overrides change the scene (e.g.
// another set of sensitivities to tune on: docs/benchmarks.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/app/probe_learning.h>
#include <pliant/app/scenario_problem.h>
#include <pliant/io/scenario.h>
#include <pliant/learning/active_learning.h>
#include <pliant/learning/insertion_demonstrator.h>

#include "bench_stats.h"
#include "probe_learning_setup.h"

namespace {

using namespace pliant;

using bench::Quantile;

struct Run {
  std::vector<double> errors;  // after 1, 2, … demonstrations
  std::vector<double> seconds;
  int stopped_at = 0;  // demonstrations when the active rule said "determined" (0: never)
  double stop_error = std::numeric_limits<double>::quiet_NaN();
  int failures = 0;
};

Run RunOne(const io::Scenario& scenario, learning::SensitivityLearnerParams lp, learning::TaskRule rule,
           std::uint64_t seed, int max_demos) {
  bench::ProbeLearningSetup setup(scenario, lp, seed);
  const learning::InsertionDemonstrator& expert = setup.expert;
  const learning::TaskGenerator& generator = setup.generator;
  Run run;
  learning::ActiveLearningParams ap;
  ap.rule = rule;
  ap.seed = seed;
  ap.max_demonstrations = max_demos;
  // Keep going after "determined" so every seed has max_demos points; remember where it stopped.
  ap.selection.tolerance = 1e-12;
  learning::PairSelectionParams stop_rule;
  const auto progress = [&](const learning::LearningStep& step) {
    run.errors.push_back(learning::MaxRatioError(step.estimate, expert.true_sensitivities()));
    run.seconds.push_back(step.update_seconds);
    if (rule == learning::TaskRule::kActive && run.stopped_at == 0 &&
        static_cast<int>(run.errors.size()) >= ap.min_demonstrations && step.estimate.replicas.rows() >= 2) {
      // The stop rule of SelectNextPair at its default tolerance, on the served pairs.
      const learning::PairSelectionResult check = learning::SelectNextPair(
          step.estimate.replicas, step.estimate.object_ids, generator.PairsWithEdgePoints(), {}, stop_rule);
      if (check.status == learning::PairSelectionStatus::kStop) {
        run.stopped_at = static_cast<int>(run.errors.size());
        run.stop_error = run.errors.back();
      }
    }
  };
  const learning::LearningResult result =
      learning::RunActiveLearning(setup.learner, generator, expert, setup.accept, ap, progress);
  run.failures = static_cast<int>(result.failures.size());
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const int seeds = argc > 1 ? std::stoi(argv[1]) : 10;
  const int max_demos = argc > 2 ? std::stoi(argv[2]) : 12;
  std::vector<std::string> overrides;
  learning::SensitivityLearnerParams lp;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 < argc && (a == "--pstd" || a == "--rstd" || a == "--l1" || a == "--samples")) {
      const double v = std::stod(argv[++i]);
      if (a == "--pstd") lp.sampler.position_stddev = v;
      if (a == "--rstd") lp.sampler.rotation_stddev = v;
      if (a == "--l1") lp.piirl.l1_weight = v;
      if (a == "--samples") lp.sampler.num_samples = static_cast<int>(v);
    } else {
      overrides.push_back(a);
    }
  }
  lp.Validate();
  const io::Scenario scenario =
      io::LoadScenario(std::string(PLIANT_SOURCE_DATA_DIR) + "/scenarios/probe_insertion.cfg", overrides);
  std::printf("learning_study: %d seeds, up to %d demonstrations, probe_insertion.cfg", seeds, max_demos);
  for (const std::string& o : overrides) std::printf(" -D %s", o.c_str());
  std::printf("; samples %d, position noise %g m, rotation noise %g rad, L1 weight %g\n", lp.sampler.num_samples,
              lp.sampler.position_stddev, lp.sampler.rotation_stddev, lp.piirl.l1_weight);

  for (const learning::TaskRule rule : {learning::TaskRule::kActive, learning::TaskRule::kRandom}) {
    std::vector<Run> runs;
    for (int s = 1; s <= seeds; ++s)
      runs.push_back(RunOne(scenario, lp, rule, static_cast<std::uint64_t>(s), max_demos));
    std::printf("\nrule %s: largest ratio error after n demonstrations (median [q1, q3] over seeds; within 10 %%)\n",
                learning::ToString(rule));
    for (int n = 1; n <= max_demos; ++n) {
      std::vector<double> e;
      int within = 0;
      for (const Run& r : runs)
        if (static_cast<int>(r.errors.size()) >= n) {
          e.push_back(r.errors[static_cast<std::size_t>(n - 1)]);
          within += r.errors[static_cast<std::size_t>(n - 1)] <= 0.10;
        }
      std::printf("  n %2d: %8.3f [%8.3f, %8.3f]   %d/%zu\n", n, Quantile(e, 0.5), Quantile(e, 0.25), Quantile(e, 0.75),
                  within, e.size());
    }
    std::vector<double> reach, secs, stops, stop_errors;
    int never = 0, failures = 0;
    for (const Run& r : runs) {
      int first = 0;  // first n from which the error stays <= 10 %
      for (int n = static_cast<int>(r.errors.size()); n >= 1 && r.errors[static_cast<std::size_t>(n - 1)] <= 0.10; --n)
        first = n;
      if (first > 0) {
        reach.push_back(first);
      } else {
        ++never;
      }
      for (double t : r.seconds) secs.push_back(t);
      if (r.stopped_at > 0) {
        stops.push_back(r.stopped_at);
        stop_errors.push_back(r.stop_error);
      }
      failures += r.failures;
    }
    std::printf("  demonstrations to reach 10 %% for good: median %.1f [%.1f, %.1f] over %zu seeds; never: %d\n",
                Quantile(reach, 0.5), Quantile(reach, 0.25), Quantile(reach, 0.75), reach.size(), never);
    std::printf("  update time per demonstration: median %.3f s [%.3f, %.3f]; failed tasks: %d\n", Quantile(secs, 0.5),
                Quantile(secs, 0.25), Quantile(secs, 0.75), failures);
    if (rule == learning::TaskRule::kActive)
      std::printf("  the stop rule fired in %zu of %d seeds: at n median %.1f, error there median %.3f\n", stops.size(),
                  seeds, Quantile(stops, 0.5), Quantile(stop_errors, 0.5));
  }
  return 0;
}
