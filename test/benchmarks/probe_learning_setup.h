// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The chapter-4 loop's parts on a probe scenario as the learning benchmarks build them
/// (learning_study, learning_planning_study): one set-up, so both run the same loop.
#pragma once

#include <cstdint>
#include <memory>

#include <Eigen/Geometry>

#include <pliant/app/probe_learning.h>
#include <pliant/app/scenario_problem.h>
#include <pliant/io/scenario.h>
#include <pliant/learning/insertion_demonstrator.h>
#include <pliant/learning/sensitivity_learner.h>
#include <pliant/learning/task_generator.h>

namespace pliant::bench {

/// The weighted-objective probe problem, its puncture-checked sample predicate, the
/// straight-insertion expert under the scenario's own sensitivities, the learner (`params` with
/// `seed` and the tip at half the probe's length) and the §2.4 task generator.
struct ProbeLearningSetup {
  ProbeLearningSetup(const io::Scenario& scenario, learning::SensitivityLearnerParams params, std::uint64_t seed)
      : problem(MakeProblem(scenario)),
        accept(app::MakeProbeSampleAcceptance(problem)),
        expert(problem->model, *scenario.probe,
               problem->map.ToPose(problem->setup->getProblemDefinition()->getStartState(0)), {}, accept),
        learner(problem->model, WithSeedAndTip(params, scenario, seed)),
        generator(std::shared_ptr<const grid::VoxelGrid<deform::DeformationVoxel>>(problem->model,
                                                                                   &problem->model->environment())) {}

  std::shared_ptr<const app::DeformationProblem> problem;
  learning::SampleAcceptance accept;
  learning::InsertionDemonstrator expert;
  learning::SensitivityLearner learner;
  learning::TaskGenerator generator;

 private:
  static std::shared_ptr<const app::DeformationProblem> MakeProblem(const io::Scenario& scenario) {
    app::ProblemOptions options;
    options.objective = ompl_bridge::ObjectiveKind::kWeighted;
    return std::make_shared<const app::DeformationProblem>(app::MakeDeformationProblem(scenario, options));
  }
  static learning::SensitivityLearnerParams WithSeedAndTip(learning::SensitivityLearnerParams p,
                                                           const io::Scenario& scenario, std::uint64_t seed) {
    p.seed = seed;
    p.tip_B = Eigen::Vector3d(0.0, 0.0, 0.5 * scenario.probe->probe_length);
    return p;
  }
};

}  // namespace pliant::bench
