// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The Panda soft-reach robot scenario through the articulated OMPL seams: the goal has
/// positive deformation cost (no deformation-free path exists), the lever-arm bound of the
/// motion validator holds (and bounds the reach-weighted metric of `joint_weight = auto`), the
/// exact self-collision and table checks accept the start and goal and reject a folded arm, and
/// stock RRTConnect and T-RRT solve it with re-validated paths.
/// Needs the shared example-robot-data (PLIANT_SHARED_DATA_DIR); skips when absent.
#include <pliant/app/robot_problem.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/ompl_bridge/deformation_objectives.h>
#include <pliant/ompl_bridge/gradient_trrt_planner.h>
#include <pliant/ompl_bridge/motion_sampler.h>
#include <pliant/ompl_bridge/planner_registry.h>

#include "pliant_test/test_data.h"
#include "support/data_files.h"

namespace pliant::app {
using namespace ompl_bridge;
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const std::string kScenario = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/panda_soft_reach.cfg";
using test::kSharedDataDir;

class PandaSoftReach : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string urdf = kSharedDataDir + "/example-robot-data/robots/panda_description/urdf/panda.urdf";
    if (!std::ifstream(urdf).good())
      GTEST_SKIP() << "Panda URDF not found at " << urdf << " (set PLIANT_SHARED_DATA_DIR)";
    ompl::RNG::setSeed(7);
    scenario_ = io::LoadRobotScenario(kScenario, {"pliant.robot:data_dir=" + kSharedDataDir});
  }
  RobotProblem Make(const std::string& planner, const std::vector<std::string>& overrides = {},
                    ObjectiveKind objective = ObjectiveKind::kAuto) const {
    ProblemOptions options;
    options.planner_name = planner;
    options.objective = objective;
    if (overrides.empty()) return MakeRobotProblem(scenario_, options);
    std::vector<std::string> all{"pliant.robot:data_dir=" + kSharedDataDir};
    all.insert(all.end(), overrides.begin(), overrides.end());
    return MakeRobotProblem(io::LoadRobotScenario(kScenario, all), options);
  }
  double Cost(const RobotProblem& p, const Eigen::VectorXd& q) const {
    model::KinematicData data(*p.tree);
    model::ForwardKinematics(*p.tree, q, &data);
    const deform::StateCost c = p.model->EvaluateState(data);
    EXPECT_TRUE(c.feasible);
    return c.cost;
  }
  io::RobotScenario scenario_;
};

TEST_F(PandaSoftReach, StartIsFreeAndTheGoalDeformsTheSoftBlock) {
  const RobotProblem p = Make("rrtconnect");
  EXPECT_EQ(p.tree->num_positions(), 8);
  EXPECT_EQ(Cost(p, scenario_.start_q), 0.0);
  // The goal lies inside the soft region: any path ends with positive deformation cost.
  EXPECT_GT(Cost(p, scenario_.goal_q), 0.0);
  // Every link with a collision mesh got points (link0..7, hand, two fingers).
  int links_with_points = 0;
  for (int l = 0; l < p.tree->num_links(); ++l) links_with_points += p.model->link_model(l) != nullptr;
  EXPECT_EQ(links_with_points, 11);
}

std::vector<std::string> CollidingPairs(const RobotProblem& p, const Eigen::VectorXd& q) {
  model::KinematicData data(*p.tree);
  model::ForwardKinematics(*p.tree, q, &data);
  std::vector<std::string> pairs;
  for (const collision::LinkCollision& c : p.rigid->FindCollisions(data.X_WL))
    pairs.push_back(c.link_name + "-" + c.other_name);
  return pairs;
}

TEST_F(PandaSoftReach, StartAndGoalAreFreeOfExactSelfAndTableCollisions) {
  const RobotProblem p = Make("rrtconnect");
  ASSERT_NE(p.rigid, nullptr);
  EXPECT_EQ(p.rigid->num_environment_triangles(), 12u);  // the rigid table; the foam stays in the grid
  EXPECT_EQ(p.rigid->geometry_links().size(), 11u);
  const int left = p.tree->LinkIndex("panda_leftfinger"), right = p.tree->LinkIndex("panda_rightfinger");
  const int link7 = p.tree->LinkIndex("panda_link7"), hand = p.tree->LinkIndex("panda_hand");
  for (const auto& [a, b] : p.rigid->self_pairs()) {
    EXPECT_FALSE(a == left && b == right) << "the fingers are in self_collision.ignore";
    EXPECT_FALSE(a == link7 && b == hand) << "welded by fixed joints";
  }
  EXPECT_TRUE(CollidingPairs(p, scenario_.start_q).empty());
  EXPECT_TRUE(CollidingPairs(p, scenario_.goal_q).empty());
  // Closed fingers touch each other: only the pair list keeps that valid.
  Eigen::VectorXd closed = scenario_.start_q;
  closed[7] = 0.0;
  EXPECT_TRUE(CollidingPairs(p, closed).empty());
  EXPECT_EQ(CollidingPairs(Make("rrtconnect", {"pliant.robot:self_collision.ignore=panda_link0 panda_link1"}), closed),
            (std::vector<std::string>{"panda_leftfinger-panda_rightfinger"}));
}

TEST_F(PandaSoftReach, AFoldedArmSelfCollides) {
  const RobotProblem p = Make("rrtconnect");
  Eigen::VectorXd folded(8);
  folded << 0, 0, 0, -3.0, 0, 0.5, 0.785, 0.02;  // elbow folded fully: the hand comes back onto link1/link2
  const std::vector<std::string> pairs = CollidingPairs(p, folded);
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), "panda_link1-panda_link7"), pairs.end());
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), "panda_link2-panda_hand"), pairs.end());
  ob::ScopedState<> s(p.setup->getStateSpace());
  p.map->FromConfiguration(folded, s.get());
  EXPECT_TRUE(p.setup->getSpaceInformation()->satisfiesBounds(s.get()));
  EXPECT_FALSE(p.setup->getSpaceInformation()->isValid(s.get()));
  // The zero pose (q4 = 0 is outside its limits): the hand and link7 touch link5 at q6 = 0; kept
  // checked on purpose (panda_soft_reach.cfg says why).
  EXPECT_EQ(CollidingPairs(p, Eigen::VectorXd::Zero(8)),
            (std::vector<std::string>{"panda_link5-panda_link7", "panda_link5-panda_hand"}));
}

// The largest displacement of any body point of any link between configurations qa and qb.
double LargestPointDisplacement(const RobotProblem& p, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                                model::KinematicData* da, model::KinematicData* db) {
  model::ForwardKinematics(*p.tree, qa, da);
  model::ForwardKinematics(*p.tree, qb, db);
  double moved = 0.0;
  for (int l = 0; l < p.tree->num_links(); ++l) {
    const deform::DeformationCostModel* m = p.model->link_model(l);
    if (m == nullptr) continue;
    for (int i = 0; i < m->body().size(); ++i)
      moved = std::max(moved, (db->X_WL[l] * m->body().point(i) - da->X_WL[l] * m->body().point(i)).norm());
  }
  return moved;
}

TEST_F(PandaSoftReach, LeverArmBoundHoldsOnRandomShortMotions) {
  const RobotProblem p = Make("rrtconnect");
  const ob::SpaceInformationPtr& si = p.setup->getSpaceInformation();
  const MotionSampler sampler(si.get(), StateCostModel(p.model, p.map));
  // Revolute joints: the Panda reaches ~1.2 m from joint 1 (bounded by its joint offsets);
  // the finger coordinate drives two prismatic joints (r = 1 each).
  const std::vector<double>& arms = p.model->lever_arms();
  ASSERT_EQ(arms.size(), 8u);
  for (int k = 0; k < 7; ++k) {
    EXPECT_GT(arms[k], 0.1) << k;
    EXPECT_LT(arms[k], 1.5) << k;
  }
  EXPECT_EQ(arms[7], 2.0);
  EXPECT_GE(arms[0], arms[6]);
  ob::ScopedState<> a(si), b(si);
  model::KinematicData da(*p.tree), db(*p.tree);
  for (int trial = 0; trial < 200; ++trial) {
    a.random();
    b.random();
    si->getStateSpace()->interpolate(a.get(), b.get(), 0.02, b.get());  // short motions
    const Eigen::VectorXd qa = p.map->ToConfiguration(a.get()), qb = p.map->ToConfiguration(b.get());
    const double moved = LargestPointDisplacement(p, qa, qb, &da, &db);
    EXPECT_LE(moved, sampler.DisplacementBound(a.get(), b.get()) + 1e-12) << "trial " << trial;
  }
}

// `joint_weight = auto`: the distance is Euclidean in coordinates scaled by the lever arms r_k,
// so d <= Σ_k r_k·|Δq_k| (the bound on any body point's displacement) <= sqrt(8)·d, and OMPL's
// extent (from which T-RRT takes its range) is the scaled joint box's diagonal.
TEST_F(PandaSoftReach, ReachWeightedDistanceBoundsPointMotion) {
  const RobotProblem p = Make("trrt", {"pliant.robot:joint_weight=auto"});
  const RobotProblem plain = Make("trrt");
  const ob::SpaceInformationPtr& si = p.setup->getSpaceInformation();
  const ob::StateSpacePtr& space = si->getStateSpace();
  const std::vector<double>& arms = p.model->lever_arms();
  double extent = 0.0;
  for (int k = 0; k < 8; ++k) extent += std::pow(arms[k] * (p.tree->upper_limits()[k] - p.tree->lower_limits()[k]), 2);
  extent = std::sqrt(extent);
  EXPECT_NEAR(space->getMaximumExtent(), extent, 1e-9 * extent);
  EXPECT_NE(space->getMaximumExtent(), plain.setup->getStateSpace()->getMaximumExtent());
  const MotionSampler sampler(si.get(), StateCostModel(p.model, p.map));
  ob::ScopedState<> a(si), b(si);
  model::KinematicData da(*p.tree), db(*p.tree);
  double tightest = 0.0;  // largest ratio of a point's displacement to the distance
  for (int trial = 0; trial < 200; ++trial) {
    a.random();
    b.random();
    if (trial % 2 == 0) space->interpolate(a.get(), b.get(), 0.02, b.get());  // short and long motions
    const double d = si->distance(a.get(), b.get());
    const double bound = sampler.DisplacementBound(a.get(), b.get());
    EXPECT_LE(d, bound * (1.0 + 1e-12)) << "trial " << trial;
    EXPECT_LE(bound, std::sqrt(8.0) * d * (1.0 + 1e-12)) << "trial " << trial;
    const Eigen::VectorXd qa = p.map->ToConfiguration(a.get()), qb = p.map->ToConfiguration(b.get());
    const double moved = LargestPointDisplacement(p, qa, qb, &da, &db);
    EXPECT_LE(moved, bound + 1e-12) << "trial " << trial;
    tightest = std::max(tightest, moved / d);
  }
  EXPECT_GT(tightest, 0.5);  // the distance measures point motion, not a small multiple of it
  EXPECT_LE(tightest, std::sqrt(8.0));
}

void ExpectSolves(const RobotProblem& p, const std::string& planner,
                  const std::map<std::string, std::string>& params = {}) {
  og::SimpleSetup& setup = *p.setup;
  setup.setPlanner(PlannerRegistry::Default().Allocate(planner, setup.getSpaceInformation(), params));
  setup.setup();
  // Seeded and stopping at the first exact solution, so the limit only has to outlast the
  // slowest build: sanitizer builds under a loaded CI machine took over 60 s for what Release
  // does in 2.
#ifdef PLIANT_SANITIZE
  const ob::PlannerStatus status = setup.solve(300.0);
#else
  const ob::PlannerStatus status = setup.solve(60.0);
#endif
  ob::PlannerData data(setup.getSpaceInformation());
  setup.getPlanner()->getPlannerData(data);
  ASSERT_TRUE(setup.haveExactSolutionPath())
      << planner << ": " << status.asString() << " after " << data.numVertices() << " vertices, difference "
      << setup.getProblemDefinition()->getSolutionDifference();
  const PathReport report = EvaluatePath(p, setup.getSolutionPath());
  EXPECT_TRUE(report.feasible) << planner;
  EXPECT_GT(report.configurations.size(), report.states);
  EXPECT_GT(report.max_state_cost, 0.0) << planner << ": the goal is inside the soft block";
  EXPECT_GT(report.deformation_cost, 0.0);
  // Each cell charged once over the path never exceeds charging it at every sample.
  EXPECT_LE(report.deformation_cost, report.deformation_cost_per_state + 1e-9);
}

TEST_F(PandaSoftReach, StockRrtConnectSolvesThroughTheChecker) { ExpectSolves(Make("rrtconnect"), "rrtconnect"); }

TEST_F(PandaSoftReach, StockTrrtWithOmplsDefaultsSolvesWithTheRelativeWork) {
  // T-RRT's auto objective climbs ratios of the cost (WorkScale::kRelative); with it stock T-RRT
  // and every one of OMPL's default parameters reaches the goal inside the foam (goal cost 1052,
  // ln(1 + 1052) = 6.96 in relative work). Seeded, so the run is the same in every build type.
  const RobotProblem p = Make("trrt");
  EXPECT_EQ(p.objective, ObjectiveKind::kRelativeWork);
  const auto* work = dynamic_cast<const DeformationWorkObjective*>(p.setup->getOptimizationObjective().get());
  ASSERT_NE(work, nullptr);
  EXPECT_EQ(work->scale(), WorkScale::kRelative);
  EXPECT_DOUBLE_EQ(work->cost_unit(), 1.0);  // a rigid link point in a foam cell (D 0.8, S 1)
  ExpectSolves(p, "trrt");
  EXPECT_NEAR(p.setup->getSolutionPath().getStates().empty()
                  ? 0.0
                  : work->stateCost(p.setup->getSolutionPath().getStates().back()).value(),
              std::log1p(Cost(p, scenario_.goal_q)), 0.2);  // the path ends in the foam, at the goal
}

TEST_F(PandaSoftReach, StockTrrtSolvesWithTheLinearWorkAndAGoalBias) {
  const RobotProblem p = Make("trrt", {}, ObjectiveKind::kWork);
  EXPECT_EQ(p.objective, ObjectiveKind::kWork);
  // Stock T-RRT's default goal bias (0.05) left it 0.88 rad short of the goal after 50k states
  // in 60 s (measured: its temperature collapses after each small uphill step, so the steep final
  // step into the soft block is rarely tried while cold); with 0.5 it solves in ~400 states.
  ExpectSolves(p, "trrt", {{"goal_bias", "0.5"}});
}

TEST_F(PandaSoftReach, GradientTrrtSolvesThroughTheSeam) {
  // GradienT-RRT plans for arms through the same cost-model seam as for rigid bodies: the Eq. 3.2
  // gradient of the arm (point Jacobians) pushes new states, q ⊕ v = q + v.
  const RobotProblem p = Make("gradienttrrt");
  EXPECT_EQ(p.objective, ObjectiveKind::kWork);
  ExpectSolves(p, "gradienttrrt", {{"goal_bias", "0.5"}});
  const auto* planner = p.setup->getPlanner()->as<GradientTrrtPlanner>();
  EXPECT_GT(planner->stats().iterations, 0);
}

}  // namespace
}  // namespace pliant::app
