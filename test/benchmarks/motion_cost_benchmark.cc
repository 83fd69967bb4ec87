// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// What a motion costs the planner: DeformationMotionValidator::checkMotion against each
/// objective's motionCost on the same motions, the ones RRT* asks about (a valid state and a
/// random state steered to RRT*'s default range, 0.2 × the space's extent; valid and invalid
/// motions alike, since RRT* with delay_collision_checking costs its neighbours before it checks
/// them). Interleaved in blocks on the thread's CPU clock; each ratio is the median over blocks
/// of time(objective) / time(checkMotion). docs/benchmarks.md "Motion cost" has the figures.
///
/// Usage: motion_cost_benchmark [motions=400] [repeats=5]
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/app/scenario_problem.h>
#include <pliant/io/scenario.h>
#include <pliant/ompl_bridge/deformation_objectives.h>

#include "bench_stats.h"

namespace ob = ompl::base;
using namespace pliant;

namespace {

using bench::Median;
const auto CpuNs = bench::ThreadCpuNanoseconds;

struct Objective {
  std::string name;
  app::ProblemOptions options;
};

}  // namespace

int main(int argc, char** argv) {
  const int motions = argc > 1 ? std::stoi(argv[1]) : 400;
  const int repeats = argc > 2 ? std::stoi(argv[2]) : 5;
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(7);
  std::vector<Objective> objectives(4);
  objectives[0].name = "weighted swept";
  objectives[0].options.objective = ompl_bridge::ObjectiveKind::kWeighted;
  objectives[0].options.variant = deform::PathCostVariant::kSweptOnce;
  objectives[1].name = "weighted per state";
  objectives[1].options.objective = ompl_bridge::ObjectiveKind::kWeighted;
  objectives[1].options.variant = deform::PathCostVariant::kPerState;
  objectives[2].name = "work";
  objectives[2].options.objective = ompl_bridge::ObjectiveKind::kWork;
  objectives[3].name = "integral";
  objectives[3].options.objective = ompl_bridge::ObjectiveKind::kIntegral;

  std::printf("| scenario | valid motions | sub-states / motion | checkMotion µs |");
  for (const Objective& o : objectives) std::printf(" %s / check |", o.name.c_str());
  std::printf("\n|---|---:|---:|---:|");
  for (std::size_t i = 0; i < objectives.size(); ++i) std::printf("---:|");
  std::printf("\n");
  // "halfsoft crossing": every motion crosses the soft half of the wall (x 0.08 → 0.32 m,
  // y > 0.23 m, any rotation), the worst case for the swept-once objective.
  for (const std::string row : {"triple_wall", "multi_cost", "cube_wall", "halfsoft", "halfsoft crossing"}) {
    const bool crossing = row == "halfsoft crossing";
    const std::string name = crossing ? "halfsoft" : row;
    const io::Scenario scenario =
        io::LoadScenario(std::string(PLIANT_SOURCE_DATA_DIR) + "/scenarios/" + name + ".cfg", {});
    std::vector<app::DeformationProblem> problems;
    for (const Objective& o : objectives) problems.push_back(app::MakeDeformationProblem(scenario, o.options));
    const ob::SpaceInformationPtr si = problems[0].setup->getSpaceInformation();
    const double range = 0.2 * si->getMaximumExtent();
    ob::StateSamplerPtr sampler = si->allocStateSampler();
    std::vector<ob::ScopedState<>> from, to;
    int valid = 0;
    double sub_states = 0.0;
    const auto* motion_sampler =
        &dynamic_cast<const ompl_bridge::WeightedDeformationObjective&>(*problems[0].setup->getOptimizationObjective())
             .sampler();
    while (static_cast<int>(from.size()) < motions) {
      ob::ScopedState<> a(si), b(si);
      sampler->sampleUniform(a.get());
      if (crossing) {
        a[0] = 0.08;
        a[1] = std::max(a[1], 0.23);
        b = a;
        b[0] = 0.32;
      }
      if (!si->isValid(a.get())) continue;
      if (!crossing) {
        sampler->sampleUniform(b.get());
        const double d = si->distance(a.get(), b.get());
        if (d > range) si->getStateSpace()->interpolate(a.get(), b.get(), range / d, b.get());
      }
      valid += si->checkMotion(a.get(), b.get()) ? 1 : 0;
      sub_states += motion_sampler->SegmentCount(a.get(), b.get()) + 1;
      from.push_back(a);
      to.push_back(b);
    }
    // Contender 0: checkMotion; then each objective's motionCost, each on its own problem.
    std::vector<std::function<double(std::size_t)>> contenders;
    contenders.push_back([&](std::size_t i) { return si->checkMotion(from[i].get(), to[i].get()) ? 1.0 : 0.0; });
    for (const app::DeformationProblem& p : problems) {
      const ob::OptimizationObjective* objective = p.setup->getOptimizationObjective().get();
      contenders.push_back(
          [objective, &from, &to](std::size_t i) { return objective->motionCost(from[i].get(), to[i].get()).value(); });
    }
    const std::size_t block = 20;
    std::vector<std::vector<double>> ratios(contenders.size());
    std::vector<double> total(contenders.size(), 0.0);
    double sink = 0.0;
    for (int r = 0; r < repeats; ++r)
      for (std::size_t start = 0; start < from.size(); start += block) {
        const std::size_t end = std::min(from.size(), start + block);
        std::vector<double> t(contenders.size());
        for (std::size_t c = 0; c < contenders.size(); ++c) {
          const double t0 = CpuNs();
          for (std::size_t i = start; i < end; ++i) sink += contenders[c](i);
          t[c] = CpuNs() - t0;
          total[c] += t[c];
        }
        for (std::size_t c = 1; c < contenders.size(); ++c) ratios[c].push_back(t[c] / t[0]);
      }
    std::printf("| %s | %d/%d | %.1f | %.1f |", row.c_str(), valid, motions, sub_states / motions,
                total[0] / 1e3 / (repeats * static_cast<double>(from.size())));
    for (std::size_t c = 1; c < contenders.size(); ++c) std::printf(" %.2f |", Median(ratios[c]));
    std::printf("\n");
    if (sink == 12345.678) std::printf(" ");  // keeps the calls
  }
  return 0;
}
