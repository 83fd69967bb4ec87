// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The motion validator and the objectives agree on which motions exist: on random motions (a
/// valid state to a random one, RRT*'s range and the whole space) in R^3, SE(2), SE(3) and
/// joint-space scenes with rigid, soft and out-of-grid regions, a motion checkMotion accepts
/// has a finite cost under every objective, and — where every rigid part is in the grid — a
/// motion it rejects has an infinite one. (With exact FCL checks of rigid meshes or links the
/// objectives see only the grid, by design: the rigid parts forbid through the checker.)
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/app.h>
#include <pliant/ompl_bridge.h>

#include "pliant_test/test_data.h"

#include "support/data_files.h"

namespace pliant::app {
namespace {

namespace ob = ompl::base;
using ompl_bridge::ObjectiveKind;

struct Objective {
  ObjectiveKind kind;
  deform::PathCostVariant variant;
};
const Objective kObjectives[] = {{ObjectiveKind::kWeighted, deform::PathCostVariant::kSweptOnce},
                                 {ObjectiveKind::kWeighted, deform::PathCostVariant::kPerState},
                                 {ObjectiveKind::kWork, deform::PathCostVariant::kSweptOnce},
                                 {ObjectiveKind::kRelativeWork, deform::PathCostVariant::kSweptOnce},
                                 {ObjectiveKind::kIntegral, deform::PathCostVariant::kSweptOnce}};

// Checks `motions` random motions of the problems' space (all problems share one scenario) and
// returns how many checkMotion accepted.
template <typename Problem>
int ExpectAgreement(const std::vector<Problem>& problems, bool rejections_cost_infinity, int motions,
                    const std::string& scene) {
  const ob::SpaceInformationPtr& si = problems.front().setup->getSpaceInformation();
  const ob::StateSamplerPtr sampler = si->allocStateSampler();
  const double range = 0.2 * si->getMaximumExtent();
  int accepted = 0;
  for (int m = 0; m < motions; ++m) {
    ob::ScopedState<> a(si), b(si);
    do sampler->sampleUniform(a.get());
    while (!si->isValid(a.get()));
    sampler->sampleUniform(b.get());
    const double d = si->distance(a.get(), b.get());
    if (m % 2 == 0 && d > range) si->getStateSpace()->interpolate(a.get(), b.get(), range / d, b.get());
    const bool valid = si->checkMotion(a.get(), b.get());
    accepted += valid ? 1 : 0;
    for (std::size_t o = 0; o < problems.size(); ++o) {
      const ob::OptimizationObjective& objective = *problems[o].setup->getOptimizationObjective();
      const bool finite = objective.isFinite(objective.motionCost(a.get(), b.get()));
      if ((valid || rejections_cost_infinity) && finite != valid) {
        ADD_FAILURE() << scene << ", " << objective.getDescription() << ", motion " << m << ": checkMotion "
                      << (valid ? "accepts" : "rejects") << " it, the cost is " << (finite ? "finite" : "infinite");
        return accepted;
      }
    }
  }
  return accepted;
}

using test::DataScenario;

TEST(MotionCostConsistency, RigidBodyScenes) {
  ompl::RNG::setSeed(5);
  const struct {
    std::string file;
    std::vector<std::string> overrides;
    RigidCheck check;
  } scenes[] = {{DataScenario("triple_wall.cfg"), {}, RigidCheck::kExact},
                {DataScenario("multi_cost.cfg"), {}, RigidCheck::kExact},
                {DataScenario("cube_wall.cfg"), {}, RigidCheck::kExact},
                {DataScenario("halfsoft.cfg"), {}, RigidCheck::kExact},
                // SE(2) with every mesh node in the grid, so the objectives see every rigid part.
                {std::string(PLIANT_SHARED_DATA_DIR) + "/omplapp/2D/BugTrap_planar.cfg", {}, RigidCheck::kVoxel}};
  for (const auto& s : scenes) {
    if (!std::filesystem::exists(s.file)) continue;  // the shared OMPL.app data
    const io::Scenario scenario = io::LoadOmplAppProblem(s.file, s.overrides);
    std::vector<DeformationProblem> problems;
    for (const Objective& o : kObjectives) {
      ProblemOptions options;
      options.objective = o.kind;
      options.variant = o.variant;
      options.rigid_check = s.check;
      problems.push_back(MakeDeformationProblem(scenario, options));
    }
    const int accepted = ExpectAgreement(problems, /*rejections_cost_infinity=*/true, 100, s.file);
    EXPECT_GT(accepted, 5) << s.file;   // both outcomes are exercised
    EXPECT_LT(accepted, 100) << s.file;
  }
}

TEST(MotionCostConsistency, RobotScenes) {
  ompl::RNG::setSeed(6);
  std::vector<std::pair<std::string, std::vector<std::string>>> scenes = {
      {std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios/folding_arm.cfg", {}}};
  if (std::filesystem::exists(std::string(PLIANT_SHARED_DATA_DIR) + "/example-robot-data"))
    scenes.push_back(
        {DataScenario("panda_soft_reach.cfg"), {"pliant.robot:data_dir=" + std::string(PLIANT_SHARED_DATA_DIR)}});
  for (const auto& [file, overrides] : scenes) {
    const io::RobotScenario scenario = io::LoadRobotScenario(file, overrides);
    std::vector<RobotProblem> problems;
    for (const ObjectiveKind kind :
         {ObjectiveKind::kWeighted, ObjectiveKind::kWork, ObjectiveKind::kRelativeWork, ObjectiveKind::kIntegral}) {
      ProblemOptions options;
      options.objective = kind;
      problems.push_back(MakeRobotProblem(scenario, options));
    }
    // Exact self-collision and rigid-shape checks: only acceptance implies a finite cost.
    const int accepted = ExpectAgreement(problems, /*rejections_cost_infinity=*/false, 60, file);
    EXPECT_GT(accepted, 3) << file;
  }
}

}  // namespace
}  // namespace pliant::app
