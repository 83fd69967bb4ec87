// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of MakeJointStateSpace and JointStateMap: bounds from joint limits, an SO(2)
/// component per continuous joint (wrap-around distance and interpolation), q round trips,
/// sampling within limits, compatibility checks, a stock planner solving in the space, and the
/// weighted metric (Euclidean in scaled coordinates, the matching extent, OMPL's sanity checks,
/// bad weights).
#include <pliant/ompl_bridge/joint_space.h>

#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/model/forward_kinematics.h>
#include <pliant/ompl_bridge/weighted_real_vector_state_space.h>

#include "support/eigen_test_helpers.h"
#include "support/expect_throws_message.h"
#include "support/test_robots.h"

namespace pliant::ompl_bridge {
namespace {

namespace ob = ompl::base;
using model::JointType;
using test::MakeJoint;
using test::MatrixNear;

constexpr double kPi = 3.14159265358979323846;

// base -a (revolute [−1, 2])-> l1 -b (prismatic [0, 0.5])-> l2: no continuous joint.
model::KinematicTree BoundedArm() {
  model::KinematicTreeBuilder b("bounded");
  b.AddLink("base");
  b.AddLink("l1");
  b.AddLink("l2");
  b.AddJoint(MakeJoint("a", JointType::kRevolute, "base", "l1", Eigen::Isometry3d::Identity(), Eigen::Vector3d::UnitZ(),
                       -1.0, 2.0));
  b.AddJoint(MakeJoint("b", JointType::kPrismatic, "l1", "l2", Eigen::Isometry3d::Identity(), Eigen::Vector3d::UnitX(),
                       0.0, 0.5));
  return b.Build();
}

TEST(MakeJointStateSpace, IsABoundedRealVectorSpaceWithoutContinuousJoints) {
  const model::KinematicTree tree = BoundedArm();
  const ob::StateSpacePtr space = MakeJointStateSpace(tree);
  const auto* real = dynamic_cast<const ob::RealVectorStateSpace*>(space.get());
  ASSERT_NE(real, nullptr);
  ASSERT_EQ(real->getDimension(), 2u);
  EXPECT_EQ(real->getBounds().low, (std::vector<double>{-1.0, 0.0}));
  EXPECT_EQ(real->getBounds().high, (std::vector<double>{2.0, 0.5}));
  EXPECT_EQ(real->getDimensionName(0), "a");
  EXPECT_EQ(real->getDimensionName(1), "b");

  const JointStateMap map(tree);
  EXPECT_EQ(map.num_positions(), 2);
  map.CheckCompatible(*space);
  ob::ScopedState<> state(space);
  map.FromConfiguration(Eigen::Vector2d(0.7, 0.2), state.get());
  EXPECT_EQ(state[0], 0.7);
  EXPECT_EQ(state[1], 0.2);
  EXPECT_TRUE(MatrixNear(map.ToConfiguration(state.get()), Eigen::Vector2d(0.7, 0.2), 0.0));
  PLIANT_EXPECT_INVALID_ARGUMENT(map.FromConfiguration(Eigen::Vector3d::Zero(), state.get()),
                                 "q has 3 entries, the space has 2");
}

TEST(MakeJointStateSpace, GivesEachContinuousJointAnSO2Component) {
  const model::KinematicTree tree = test::MakeTestArm();  // q = (yaw, pitch, slide, spin: continuous)
  const ob::StateSpacePtr space = MakeJointStateSpace(tree);
  ASSERT_TRUE(space->isCompound());
  const auto* compound = space->as<ob::CompoundStateSpace>();
  ASSERT_EQ(compound->getSubspaceCount(), 2u);
  const auto* real = compound->getSubspace(0)->as<ob::RealVectorStateSpace>();
  ASSERT_EQ(real->getDimension(), 3u);
  EXPECT_EQ(real->getBounds().low, (std::vector<double>{-2.0, -1.0, 0.0}));
  EXPECT_EQ(real->getBounds().high, (std::vector<double>{2.0, 1.5, 0.05}));
  ASSERT_NE(dynamic_cast<const ob::SO2StateSpace*>(compound->getSubspace(1).get()), nullptr);
  EXPECT_EQ(compound->getSubspace(1)->getName(), "j_spin");

  const JointStateMap map(tree);
  EXPECT_FALSE(map.is_continuous(0));
  EXPECT_TRUE(map.is_continuous(3));
  map.CheckCompatible(*space);
  ob::ScopedState<> a(space), b(space), mid(space);
  map.FromConfiguration(Eigen::Vector4d(0.1, 0.2, 0.03, 3.0), a.get());
  map.FromConfiguration(Eigen::Vector4d(0.1, 0.2, 0.03, -3.0 + 4 * kPi), b.get());  // wrapped to −3
  EXPECT_TRUE(MatrixNear(map.ToConfiguration(a.get()), Eigen::Vector4d(0.1, 0.2, 0.03, 3.0), 0.0));
  EXPECT_NEAR(map.ToConfiguration(b.get())[3], -3.0, 1e-12);
  // Across ±π: distance 2π − 6, and the midpoint lies at ±π, not at 0.
  EXPECT_NEAR(space->distance(a.get(), b.get()), 2 * kPi - 6.0, 1e-12);
  space->interpolate(a.get(), b.get(), 0.5, mid.get());
  EXPECT_NEAR(std::abs(map.ToConfiguration(mid.get())[3]), kPi, 1e-9);
}

TEST(MakeJointStateSpace, SamplesStayWithinTheJointLimits) {
  ompl::RNG::setSeed(5);
  const model::KinematicTree tree = test::MakeTestArm();
  const ob::StateSpacePtr space = MakeJointStateSpace(tree);
  const JointStateMap map(tree);
  ob::StateSamplerPtr sampler = space->allocDefaultStateSampler();
  ob::ScopedState<> s(space);
  Eigen::VectorXd q;
  for (int i = 0; i < 500; ++i) {
    sampler->sampleUniform(s.get());
    map.ToConfiguration(s.get(), &q);
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(q[k], std::max(tree.lower_limits()[k], -kPi));
      EXPECT_LE(q[k], std::min(tree.upper_limits()[k], kPi));
    }
  }
}

TEST(JointStateMap, RejectsSpacesOfAnotherLayoutAndTreesWithoutCoordinates) {
  const JointStateMap bounded(BoundedArm()), arm(test::MakeTestArm());
  const ob::StateSpacePtr bounded_space = MakeJointStateSpace(BoundedArm());
  const ob::StateSpacePtr arm_space = MakeJointStateSpace(test::MakeTestArm());
  PLIANT_EXPECT_INVALID_ARGUMENT(bounded.CheckCompatible(*arm_space),
                                 "is not the joint space of 2 bounded and 0 continuous");
  PLIANT_EXPECT_INVALID_ARGUMENT(arm.CheckCompatible(*bounded_space),
                                 "is not the joint space of 3 bounded and 1 continuous");
  PLIANT_EXPECT_INVALID_ARGUMENT(arm.CheckCompatible(ob::RealVectorStateSpace(4)), "3 bounded and 1 continuous");
  model::KinematicTreeBuilder b("rigid");
  b.AddLink("only");
  PLIANT_EXPECT_INVALID_ARGUMENT(JointStateMap(b.Build()), "tree 'rigid' has no moving joints");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeJointStateSpace(b.Build()), "has no moving joints");
}

TEST(MakeJointStateSpace, WeightedSpaceScalesEachCoordinate) {
  const model::KinematicTree tree = test::MakeTestArm();  // q = (yaw, pitch, slide, spin: continuous)
  const std::vector<double> w{0.9, 0.6, 1.0, 0.2};
  const ob::StateSpacePtr space = MakeJointStateSpace(tree, w);
  const JointStateMap map(tree);
  map.CheckCompatible(*space);  // same layout as the unweighted space
  const auto* compound = space->as<ob::CompoundStateSpace>();
  const auto* real = dynamic_cast<const WeightedRealVectorStateSpace*>(compound->getSubspace(0).get());
  ASSERT_NE(real, nullptr);
  EXPECT_EQ(real->weights(), (std::vector<double>{0.9, 0.6, 1.0}));
  EXPECT_EQ(real->getBounds().low, (std::vector<double>{-2.0, -1.0, 0.0}));
  EXPECT_EQ(compound->getSubspaceWeight(1), 0.2);
  // Extent: the scaled box's diagonal over the bounded coordinates, plus w·π for the SO(2) one.
  EXPECT_NEAR(space->getMaximumExtent(), std::hypot(0.9 * 4.0, 0.6 * 2.5, 1.0 * 0.05) + 0.2 * kPi, 1e-12);
  ob::ScopedState<> a(space), b(space), mid(space);
  map.FromConfiguration(Eigen::Vector4d(0.1, 0.2, 0.03, 3.0), a.get());
  map.FromConfiguration(Eigen::Vector4d(-0.4, 0.5, 0.01, -3.0), b.get());
  // The continuous coordinate takes the short arc across ±π.
  const double d = std::hypot(0.9 * 0.5, 0.6 * 0.3, 1.0 * 0.02) + 0.2 * (2 * kPi - 6.0);
  EXPECT_NEAR(space->distance(a.get(), b.get()), d, 1e-12);
  EXPECT_NEAR(space->distance(b.get(), a.get()), d, 1e-12);
  space->interpolate(a.get(), b.get(), 0.25, mid.get());  // interpolation is unchanged (linear per coordinate)
  EXPECT_NEAR(space->distance(a.get(), mid.get()), 0.25 * d, 1e-12);
  EXPECT_NEAR(map.ToConfiguration(mid.get())[0], 0.1 - 0.25 * 0.5, 1e-12);
  // OMPL's own checks of a state space (distance, interpolation, bounds) pass.
  ompl::RNG::setSeed(11);
  space->setup();
  EXPECT_NO_THROW(space->sanityChecks());
  // Without continuous joints the space is the weighted R^n itself.
  const ob::StateSpacePtr bounded = MakeJointStateSpace(BoundedArm(), {2.0, 1.0});
  ASSERT_NE(dynamic_cast<const WeightedRealVectorStateSpace*>(bounded.get()), nullptr);
  EXPECT_NEAR(bounded->getMaximumExtent(), std::hypot(2.0 * 3.0, 1.0 * 0.5), 1e-12);
}

TEST(MakeJointStateSpace, RejectsBadWeights) {
  const model::KinematicTree tree = test::MakeTestArm();
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeJointStateSpace(tree, {}), "no weights for the 4 coordinates");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeJointStateSpace(tree, {1.0, 1.0}), "2 weights for the 4 coordinates");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeJointStateSpace(tree, {1.0, 0.0, 1.0, 1.0}), "weight 1 ('j_pitch') must be");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeJointStateSpace(tree, {1.0, 1.0, 1.0, -2.0}), "weight 3 ('j_spin')");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeJointStateSpace(tree, {std::nan(""), 1.0, 1.0, 1.0}), "weight 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(WeightedRealVectorStateSpace({1.0, INFINITY}), "weights[1] must be finite and > 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(WeightedRealVectorStateSpace({}), "weights is empty");
}

TEST(ReachJointWeights, KeepsLeverArmsAndRaisesZerosToTheSmallest) {
  EXPECT_EQ(ReachJointWeights({1.2, 0.0, 0.3, 2.0}), (std::vector<double>{1.2, 0.3, 0.3, 2.0}));
  EXPECT_EQ(ReachJointWeights({0.0, 0.0}), (std::vector<double>{1.0, 1.0}));
  PLIANT_EXPECT_INVALID_ARGUMENT(ReachJointWeights({}), "lever_arms is empty");
  PLIANT_EXPECT_INVALID_ARGUMENT(ReachJointWeights({1.0, -0.1}), "lever_arms[1] must be finite and >= 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(ReachJointWeights({std::nan("")}), "lever_arms[0]");
}

TEST(MakeJointStateSpace, RRTConnectPlansAroundAnObstacleInJointSpace) {
  // The tool of the test arm must stay out of a ball; the state map turns states into q.
  ompl::RNG::setSeed(3);
  const model::KinematicTree tree = test::MakeTestArm();
  const ob::StateSpacePtr space = MakeJointStateSpace(tree);
  const JointStateMap map(tree);
  ompl::geometric::SimpleSetup setup(space);
  const int tool = tree.LinkIndex("l4");
  const Eigen::Vector3d obstacle(0.0, 0.15, 0.15);
  setup.setStateValidityChecker([&](const ob::State* s) {
    model::KinematicData data(tree);
    model::ForwardKinematics(tree, map.ToConfiguration(s), &data);
    return (data.X_WL[tool].translation() - obstacle).norm() > 0.06;
  });
  ob::ScopedState<> start(space), goal(space);
  map.FromConfiguration(Eigen::Vector4d(-1.5, 0.5, 0.0, 0.0), start.get());
  map.FromConfiguration(Eigen::Vector4d(1.5, 0.5, 0.04, 3.0), goal.get());
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup.getSpaceInformation()));
  setup.setup();
  ASSERT_FALSE(setup.getSpaceInformation()->checkMotion(start.get(), goal.get()));  // the direct motion is blocked
  ASSERT_EQ(setup.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
  setup.getSolutionPath().interpolate(200);
  for (const ob::State* s : setup.getSolutionPath().getStates())
    EXPECT_TRUE(setup.getStateValidityChecker()->isValid(s));
}

}  // namespace
}  // namespace pliant::ompl_bridge
