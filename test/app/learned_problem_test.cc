// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Learned sensitivities in a scenario (app/learned_problem.h): a relative file scaled by the
/// scenario's S of its reference, an absolute one unchanged, ids and names checked against the
/// scenario; the learned objective installed in place of the scenario's (threshold kept, probe
/// problems too); a path's per-replica costs, their mean, worst case and CVaR; the risk words.
#include <pliant/app/learned_problem.h>

#include <algorithm>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include <support/expect_throws_message.h>

#include "pliant_test/test_data.h"

#include "support/data_files.h"

namespace pliant::app {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using test::DataScenario;

// Relative to M1 (id 3, S 3 in the probe scene): L1, M1 and H1.
io::SensitivityEnsembleFile ProbeFile() {
  io::SensitivityEnsembleFile f;
  f.object_ids = {1, 3, 5};
  f.names = {{1, "L1"}, {5, "H1"}};
  f.replicas.resize(2, 3);
  f.replicas << 0.5, 1.0, 4.0,  //
      0.25, 1.0, 2.0;
  f.reference = 3;
  return f;
}

TEST(ScenarioEnsemble, ScalesARelativeFileByTheReferencesSensitivityAndKeepsAnAbsoluteOne) {
  const io::Scenario scenario = io::LoadScenario(DataScenario("probe_insertion.cfg"));
  const DeformationProblem problem = MakeDeformationProblem(scenario, ProblemOptions{});
  const ScenarioEnsembleResult r = ScenarioEnsemble(ProbeFile(), "f.ens", scenario, problem.model->environment());
  EXPECT_EQ(r.scale, 3.0) << "M1's sensitivity";
  EXPECT_EQ(r.ensemble.object_ids, ProbeFile().object_ids);
  EXPECT_EQ(r.ensemble.replicas, ProbeFile().replicas * 3.0);
  EXPECT_EQ(r.unlearned_objects, (std::vector<std::uint32_t>{2, 4, 6}));

  io::SensitivityEnsembleFile absolute = ProbeFile();
  absolute.reference.reset();
  absolute.replicas(0, 1) = 7.0;
  const ScenarioEnsembleResult a = ScenarioEnsemble(absolute, "a.ens", scenario, problem.model->environment());
  EXPECT_EQ(a.scale, 1.0);
  EXPECT_EQ(a.ensemble.replicas, absolute.replicas);
}

TEST(ScenarioEnsemble, RefusesObjectsNamesAndReferencesThatDoNotFitTheScenario) {
  const io::Scenario scenario = io::LoadScenario(DataScenario("probe_insertion.cfg"));
  const DeformationProblem problem = MakeDeformationProblem(scenario, ProblemOptions{});
  const auto& env = problem.model->environment();
  io::SensitivityEnsembleFile f = ProbeFile();
  f.object_ids[0] = 9;
  f.names.erase(1);
  PLIANT_EXPECT_INVALID_ARGUMENT(ScenarioEnsemble(f, "f.ens", scenario, env),
                                 "f.ens: object 9 is not a material object of " + DataScenario("probe_insertion.cfg") +
                                     " (its objects: 1 2 3 4 5 6)");
  f = ProbeFile();
  f.names[5] = "M2";
  PLIANT_EXPECT_INVALID_ARGUMENT(ScenarioEnsemble(f, "f.ens", scenario, env),
                                 "f.ens: object 5 is named 'M2' in the file but 'H1'");
  f = ProbeFile();
  f.replicas(1, 1) = 0.5;  // not relative to the reference: Validate's error, under the file's name
  PLIANT_EXPECT_INVALID_ARGUMENT(ScenarioEnsemble(f, "f.ens", scenario, env), "f.ens: sensitivity ensemble: replica 1");
  // A reference that cannot scale: S inf, or S 0, in the scenario.
  for (const char* s : {"inf", "0"}) {
    const io::Scenario odd =
        io::LoadScenario(DataScenario("probe_insertion.cfg"), {std::string("pliant.material.M1:sensitivity=") + s});
    ProblemOptions unchecked;  // M1 at S inf is rigid, and the goal pose touches it
    unchecked.check_start_and_goal = false;
    const DeformationProblem odd_problem = MakeDeformationProblem(odd, unchecked);
    PLIANT_EXPECT_INVALID_ARGUMENT(ScenarioEnsemble(ProbeFile(), "f.ens", odd, odd_problem.model->environment()),
                                   "f.ens: the values are relative to object 3");
  }
}

TEST(InstallLearnedObjective, ReplacesTheObjectiveKeepsItsThresholdAndPlansProbes) {
  const io::Scenario scenario = io::LoadScenario(DataScenario("triple_wall.cfg"), {"problem:objective.threshold=0.5"});
  DeformationProblem problem = MakeDeformationProblem(scenario, ProblemOptions{});
  ompl_bridge::LearnedDeformationObjectiveParams params;
  params.risk = ompl_bridge::SensitivityRisk::kWorstCase;
  InstallLearnedObjective({{1}, Eigen::MatrixXd::Constant(2, 1, 0.5)}, params, &problem);
  ASSERT_NE(problem.learned, nullptr);
  EXPECT_EQ(problem.setup->getOptimizationObjective().get(), problem.learned.get());
  EXPECT_EQ(problem.learned->getCostThreshold().value(), 0.5);
  EXPECT_EQ(problem.learned->params().risk, ompl_bridge::SensitivityRisk::kWorstCase);
  EXPECT_EQ(problem.objective, ompl_bridge::ObjectiveKind::kWeighted);
  PLIANT_EXPECT_INVALID_ARGUMENT(InstallLearnedObjective({{1}, Eigen::MatrixXd::Ones(1, 1)}, params, nullptr),
                                 "no problem");
  // An id without material voxels is the objective's error.
  PLIANT_EXPECT_INVALID_ARGUMENT(InstallLearnedObjective({{4}, Eigen::MatrixXd::Ones(1, 1)}, params, &problem), "4");

  DeformationProblem probe =
      MakeDeformationProblem(io::LoadScenario(DataScenario("probe_insertion.cfg")), ProblemOptions{});
  InstallLearnedObjective({{1, 3}, Eigen::MatrixXd::Ones(1, 2)}, {}, &probe);
  EXPECT_NE(probe.learned, nullptr);
  EXPECT_NE(probe.probe, nullptr) << "still the probe task";
}

TEST(EvaluateLearnedPath, SumsEachReplicaAlongThePathAndAppliesTheRisk) {
  const io::Scenario scenario = io::LoadScenario(DataScenario("triple_wall.cfg"));
  const Eigen::Vector3d S(0.5, 2.0, 4.0);  // replicas of the wall's S; 0.5 is the scenario's
  double risks[3];
  Eigen::VectorXd costs;
  const ompl_bridge::SensitivityRisk modes[3] = {ompl_bridge::SensitivityRisk::kMean,
                                                 ompl_bridge::SensitivityRisk::kWorstCase,
                                                 ompl_bridge::SensitivityRisk::kCvar};
  for (int m = 0; m < 3; ++m) {
    DeformationProblem problem = MakeDeformationProblem(scenario, ProblemOptions{});
    ompl_bridge::LearnedDeformationObjectiveParams params;
    params.risk = modes[m];
    params.cvar_alpha = 0.5;  // ⌈0.5·3⌉ = 2 replicas: the two largest
    InstallLearnedObjective({{1}, Eigen::MatrixXd(S)}, params, &problem);
    // Start, the middle of the volume, goal: straight through the walls.
    const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
    og::PathGeometric path(si);
    ob::ScopedState<> a(si), mid(si), b(si);
    problem.map.FromConfiguration(Eigen::Vector3d(0.196, 0.052, 0.196), a.get());
    problem.map.FromConfiguration(Eigen::Vector3d(0.12, 0.264, 0.196), mid.get());
    problem.map.FromConfiguration(Eigen::Vector3d(0.052, 0.484, 0.196), b.get());
    path.append(a.get());
    path.append(mid.get());
    path.append(b.get());
    const LearnedPathReport r = EvaluateLearnedPath(*problem.learned, path);
    ASSERT_EQ(r.replica_costs.size(), 3);
    const Eigen::VectorXd expected = problem.learned->ReplicaMotionCosts(a.get(), mid.get()) +
                                     problem.learned->ReplicaMotionCosts(mid.get(), b.get());
    EXPECT_EQ(r.replica_costs, expected);
    EXPECT_GT(r.replica_costs[1], r.replica_costs[0]) << "the path deforms the wall";
    // Linear in S: equal steps of S are equal steps of cost.
    EXPECT_NEAR((r.replica_costs[2] - r.replica_costs[1]) / (r.replica_costs[1] - r.replica_costs[0]),
                (S[2] - S[1]) / (S[1] - S[0]), 1e-9);
    EXPECT_DOUBLE_EQ(r.mean, r.replica_costs.mean());
    EXPECT_EQ(r.worst, r.replica_costs.maxCoeff());
    risks[m] = r.risk;
    costs = r.replica_costs;
  }
  EXPECT_DOUBLE_EQ(risks[0], costs.mean());
  EXPECT_EQ(risks[1], costs.maxCoeff());
  EXPECT_DOUBLE_EQ(risks[2], (costs[1] + costs[2]) / 2.0);
}

TEST(SensitivityRiskWords, RoundTripAndRefuseOthers) {
  for (const auto risk : {ompl_bridge::SensitivityRisk::kMean, ompl_bridge::SensitivityRisk::kWorstCase,
                          ompl_bridge::SensitivityRisk::kCvar})
    EXPECT_EQ(ParseSensitivityRisk(RiskName(risk)), risk);
  EXPECT_EQ(RiskName(ompl_bridge::SensitivityRisk::kWorstCase), "worst");
  PLIANT_EXPECT_INVALID_ARGUMENT(ParseSensitivityRisk("Mean"), "--risk must be mean, worst or cvar, got 'Mean'");
}

}  // namespace
}  // namespace pliant::app
