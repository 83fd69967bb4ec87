// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// LearnedDeformationObjective::motionCost against WeightedDeformationObjective(kSweptOnce)
/// on the same motions of the six-object probe insertion (data/scenarios/probe_insertion.cfg):
/// the learned objective counts each motion's charges per object once and prices B replicas
/// with dot products, so its cost should stay near the weighted one's for B = 1 and B = 50.
/// Motions: RRT*'s (a valid state and a random state steered to 0.2 × the space's extent), and
/// "descending" ones (the probe lowered 4 cm into the boxes, every one deforming). Each motion
/// is evaluated once per objective (the objectives memoise motion costs, so repeating a motion
/// would time the memo), interleaved in blocks on the thread's CPU clock; each ratio is the
/// median over blocks of time(learned) / time(weighted). docs/benchmarks.md has the figures.
///
/// Usage: learned_objective_benchmark [motions=4000]
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/app/scenario_problem.h>
#include <pliant/io/scenario.h>
#include <pliant/learning/trajectory_features.h>
#include <pliant/ompl_bridge/deformation_objectives.h>
#include <pliant/ompl_bridge/learned_deformation_objective.h>

#include "bench_stats.h"

namespace ob = ompl::base;
using namespace pliant;

namespace {

using bench::Median;
const auto CpuNs = bench::ThreadCpuNanoseconds;

// B replicas of the grid's per-object S, each entry scaled by a log-normal factor (σ 0.3).
ompl_bridge::SensitivityEnsemble Replicas(const grid::VoxelGrid<deform::DeformationVoxel>& env, int b) {
  ompl_bridge::SensitivityEnsemble e;
  e.object_ids = learning::MaterialObjectIds(env);
  std::vector<double> s(e.object_ids.size(), 0.0);
  for (std::int64_t c = 0; c < env.num_cells(); ++c)
    if (env[c].is_material())
      s[static_cast<std::size_t>(std::find(e.object_ids.begin(), e.object_ids.end(), env[c].object_id) -
                                 e.object_ids.begin())] = env[c].sensitivity;
  std::mt19937 rng(3);
  std::lognormal_distribution<double> noise(0.0, 0.3);
  e.replicas.resize(b, static_cast<Eigen::Index>(s.size()));
  for (int r = 0; r < b; ++r)
    for (std::size_t k = 0; k < s.size(); ++k)
      e.replicas(r, static_cast<Eigen::Index>(k)) = s[k] * (b == 1 ? 1.0 : noise(rng));
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  const int motions = argc > 1 ? std::stoi(argv[1]) : 4000;
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(7);
  const io::Scenario scenario =
      io::LoadScenario(std::string(PLIANT_SOURCE_DATA_DIR) + "/scenarios/probe_insertion.cfg", {});
  app::ProblemOptions options;
  options.objective = ompl_bridge::ObjectiveKind::kWeighted;
  const app::DeformationProblem problem = app::MakeDeformationProblem(scenario, options);
  const ob::SpaceInformationPtr si = problem.setup->getSpaceInformation();
  const ompl_bridge::StateCostModel cost = problem.cost();

  std::printf(
      "| motions | sub-states / motion | deforming | weighted swept µs |"
      " learned B 1 mean / weighted | B 50 mean / weighted | B 50 worst / weighted | B 50 CVaR 0.1 / weighted |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const bool descending : {false, true}) {
    ob::StateSamplerPtr sampler = si->allocStateSampler();
    const double range = 0.2 * si->getMaximumExtent();
    std::vector<ob::ScopedState<>> from, to;
    while (static_cast<int>(from.size()) < motions) {
      ob::ScopedState<> a(si), b(si);
      sampler->sampleUniform(a.get());
      if (descending) {  // vertical probe over the boxes, lowered from above them into them
        a = ob::ScopedState<>(si);
        std::uniform_real_distribution<double> u(-0.09, 0.09), v(-0.06, 0.06);
        static std::mt19937 rng(11);
        a[0] = u(rng);
        a[1] = v(rng);
        a[2] = 0.115;
        a[3] = 1.0;  // quaternion (x, y, z, w) = π about x: tip down
        a[4] = a[5] = a[6] = 0.0;
        b = a;
        b[2] = 0.075;
      }
      if (!si->isValid(a.get())) continue;
      if (!descending) {
        sampler->sampleUniform(b.get());
        const double d = si->distance(a.get(), b.get());
        if (d > range) si->getStateSpace()->interpolate(a.get(), b.get(), range / d, b.get());
      }
      from.push_back(a);
      to.push_back(b);
    }
    const ompl_bridge::WeightedDeformationObjective weighted(si, cost, 0.5, deform::PathCostVariant::kSweptOnce);
    ompl_bridge::LearnedDeformationObjectiveParams mean, worst, cvar;
    worst.risk = ompl_bridge::SensitivityRisk::kWorstCase;
    cvar.risk = ompl_bridge::SensitivityRisk::kCvar;
    const auto& env = problem.model->environment();
    const ompl_bridge::LearnedDeformationObjective one(si, cost, Replicas(env, 1), mean);
    const ompl_bridge::LearnedDeformationObjective fifty_mean(si, cost, Replicas(env, 50), mean);
    const ompl_bridge::LearnedDeformationObjective fifty_worst(si, cost, Replicas(env, 50), worst);
    const ompl_bridge::LearnedDeformationObjective fifty_cvar(si, cost, Replicas(env, 50), cvar);
    const std::vector<const ob::OptimizationObjective*> contenders = {&weighted, &one, &fifty_mean, &fifty_worst,
                                                                      &fifty_cvar};
    int deforming = 0;
    double sub_states = 0.0;
    for (std::size_t i = 0; i < from.size(); ++i) {
      const ompl_bridge::LearnedMotionCharges c = one.Charges(from[i].get(), to[i].get());
      deforming += c.feasible && c.counts.sum() > 0.0 ? 1 : 0;
      sub_states += one.sampler().SegmentCount(from[i].get(), to[i].get()) + 1;
    }
    const std::size_t block = 40;
    std::vector<std::vector<double>> ratios(contenders.size());
    double weighted_total = 0.0, sink = 0.0;
    for (std::size_t start = 0; start < from.size(); start += block) {
      const std::size_t end = std::min(from.size(), start + block);
      std::vector<double> t(contenders.size());
      for (std::size_t c = 0; c < contenders.size(); ++c) {
        const double t0 = CpuNs();
        for (std::size_t i = start; i < end; ++i) sink += contenders[c]->motionCost(from[i].get(), to[i].get()).value();
        t[c] = CpuNs() - t0;
      }
      weighted_total += t[0];
      for (std::size_t c = 1; c < contenders.size(); ++c) ratios[c].push_back(t[c] / t[0]);
    }
    std::printf("| %s | %.1f | %d/%d | %.2f |", descending ? "descending" : "RRT*'s", sub_states / motions, deforming,
                motions, weighted_total / 1e3 / motions);
    for (std::size_t c = 1; c < contenders.size(); ++c) std::printf(" %.2f |", Median(ratios[c]));
    std::printf("\n");
    if (sink == 12345.678) std::printf(" ");  // keeps the calls
  }
  return 0;
}
