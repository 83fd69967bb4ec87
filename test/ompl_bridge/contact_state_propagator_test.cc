// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The contact simulator through OMPL's control seam: a propagation is the simulator's command,
/// held axes stay put, the checker accepts exactly the simulator's free states, bad arguments
/// are rejected, and ompl::control::SST plans the thesis' peg_in_hole through contact,
/// noise-free, with a path that replays state for state.
#include <pliant/ompl_bridge/contact_state_propagator.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/io/scenario.h>
#include <pliant/model/rigid_body_cost_model.h>
#include <pliant/ompl_bridge/rigid_body_space.h>

#include "pliant_test/test_data.h"
#include "support/expect_throws_message.h"

namespace pliant::ompl_bridge {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;

/// peg_in_hole.cfg with the thesis' SE(3) controller (kp 1, v_max 1 and 0.25 rad/s, 10 Hz),
/// commands of 3 s, translation commanded up to the thesis' step size (3 units), rotation held.
struct PegInHole {
  PegInHole() {
    scenario = io::LoadScenario(std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/peg_in_hole.cfg");
    const model::RigidBodyPoseMap pose_map(RigidBodySpace::kSE3);
    robot = std::make_shared<const model::RigidBodyCostModel>(
        std::make_shared<const deform::DeformationCostModel>(io::BuildEnvironment(scenario), io::BuildBody(scenario)),
        pose_map);
    sim::ContactSimulatorParams p;
    p.controller.kp = Eigen::VectorXd::Ones(6);
    p.controller.ki = p.controller.kd = Eigen::VectorXd::Zero(6);
    p.controller.velocity_limit = (Eigen::VectorXd(6) << 1, 1, 1, 0.25, 0.25, 0.25).finished();
    p.duration = 3.0;
    p.reached_distance = 5 * 0.125;
    simulator = std::make_shared<const sim::ContactSimulator>(robot, nullptr, p);
    map = std::make_shared<const RigidBodyStateMap>(RigidBodySpace::kSE3);
    space = MakeRigidBodyStateSpace(RigidBodySpace::kSE3,
                                    Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(10.0)));
    max_offset = (Eigen::VectorXd(6) << 3, 3, 3, 0, 0, 0).finished();
    si = MakeContactControlSpaceInformation(space, simulator, map, max_offset);
    si->setup();
    start = pose_map.FromPose(scenario.problem.start.ToIsometry());
    goal = pose_map.FromPose(scenario.problem.goal.ToIsometry());
  }
  io::Scenario scenario;
  std::shared_ptr<const model::CostModel> robot;
  std::shared_ptr<const sim::ContactSimulator> simulator;
  std::shared_ptr<const StateMap> map;
  ob::StateSpacePtr space;
  Eigen::VectorXd max_offset;
  oc::SpaceInformationPtr si;
  Eigen::VectorXd start, goal;
};

TEST(ContactStatePropagator, APropagationIsOneSimulatedCommandAndHeldAxesStayPut) {
  const PegInHole peg;
  ob::ScopedState<> from(peg.si), to(peg.si);
  Eigen::VectorXd q = peg.start;
  q.head<3>() = Eigen::Vector3d(4.0, 4.0, 3.6);  // just above the block
  peg.map->FromConfiguration(q, from.get());
  oc::Control* control = peg.si->allocControl();
  double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  u[0] = -1.5;
  u[1] = 0.5;
  u[2] = -2.0;  // into the block: slides on its top
  peg.si->getStatePropagator()->propagate(from.get(), control, 3.0, to.get());
  const auto& prop = static_cast<const ContactStatePropagator&>(*peg.si->getStatePropagator());
  const Eigen::VectorXd offset = prop.Offset(control);
  EXPECT_EQ(offset, (Eigen::VectorXd(6) << -1.5, 0.5, -2.0, 0, 0, 0).finished());
  const sim::SimulationResult direct = peg.simulator->Simulate(q, peg.robot->Integrate(q, offset), {}, nullptr, 3.0);
  const Eigen::VectorXd reached = peg.map->ToConfiguration(to.get());
  EXPECT_TRUE(reached.isApprox(direct.q, 1e-12));
  EXPECT_TRUE(direct.contact);
  EXPECT_LT(std::abs(reached[2] - 3.375), 0.02)
      << "the peg's lowest layer (0.375 below the origin) on the block (z = 3)";
  EXPECT_LT(Eigen::Quaterniond(reached[6], reached[3], reached[4], reached[5])
                .angularDistance(Eigen::Quaterniond::Identity()),
            1e-6)
      << "rotation is not commanded: the controller holds it";
  EXPECT_TRUE(peg.si->isValid(to.get()));
  EXPECT_FALSE(prop.canPropagateBackward());
  peg.si->freeControl(control);
}

TEST(ContactStatePropagator, TheCheckerAcceptsExactlyTheSimulatorsFreeStates) {
  const PegInHole peg;
  ob::ScopedState<> s(peg.si);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(5, 5, 5), Eigen::Vector3d(5, 5, 3.0),
                                   Eigen::Vector3d(2.1875, 2.1875, 0.5625), Eigen::Vector3d(2.3125, 2.1875, 0.5625)}) {
    Eigen::VectorXd q = peg.goal;
    q.head<3>() = p;
    peg.map->FromConfiguration(q, s.get());
    EXPECT_EQ(peg.si->isValid(s.get()), peg.simulator->IsFree(q)) << p.transpose();
  }
  Eigen::VectorXd q = peg.goal;
  peg.map->FromConfiguration(q, s.get());
  EXPECT_TRUE(peg.si->isValid(s.get())) << "the goal, in the hole";
  q[0] += 0.125;
  peg.map->FromConfiguration(q, s.get());
  EXPECT_FALSE(peg.si->isValid(s.get())) << "one cell sideways in the hole";
}

TEST(ContactStatePropagator, RejectsBadArguments) {
  const PegInHole peg;
  PLIANT_EXPECT_THROWS_MESSAGE(MakeTargetOffsetControlSpace(peg.space, Eigen::VectorXd::Zero(6)), std::invalid_argument,
                               "no axis is commanded");
  PLIANT_EXPECT_THROWS_MESSAGE(
      MakeTargetOffsetControlSpace(peg.space, (Eigen::VectorXd(6) << 1, -1, 1, 0, 0, 0).finished()),
      std::invalid_argument, "bound 1 must be finite and >= 0");
  PLIANT_EXPECT_THROWS_MESSAGE(
      MakeContactControlSpaceInformation(peg.space, peg.simulator, peg.map, Eigen::VectorXd::Ones(3)),
      std::invalid_argument, "3 offset bounds, the robot has 6 tangent axes");
  const ob::StateSpacePtr se2 = MakeRigidBodyStateSpace(
      RigidBodySpace::kSE2, Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()));
  EXPECT_THROW(MakeContactControlSpaceInformation(se2, peg.simulator, peg.map, peg.max_offset), std::invalid_argument);
}

// From the thesis' start (9, 9, 9) into the hole. Sanitizer builds simulate about 20x slower
// here (SST then needs minutes): they run SST for a fixed time and check the path it returns,
// exact or approximate, the way the release suite checks the exact one.
#ifdef PLIANT_SANITIZE
constexpr bool kRequireTheHole = false;
constexpr double kSstSeconds = 15.0;
#else
constexpr bool kRequireTheHole = true;
constexpr double kSstSeconds = 60.0;
#endif
TEST(ContactStatePropagator, SstPlansThePegIntoTheHoleThroughContact) {
  ompl::RNG::setSeed(42);  // seeds 1-6: solved in 0.4-3.1 s
  const PegInHole peg;
  oc::SimpleSetup setup(peg.si);
  ob::ScopedState<> start(peg.si), goal(peg.si);
  peg.map->FromConfiguration(peg.start, start.get());
  peg.map->FromConfiguration(peg.goal, goal.get());
  setup.setStartAndGoalStates(start, goal, 5 * 0.125);
  // SST optimises until its objective is satisfied: any path is, so it stops at the first.
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(peg.si);
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  setup.setOptimizationObjective(objective);
  setup.setPlanner(std::make_shared<oc::SST>(peg.si));
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = setup.solve(kSstSeconds);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (kRequireTheHole) {
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
  } else {
    ASSERT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
        << status.asString();
  }
  const oc::PathControl& path = setup.getSolutionPath();
  ASSERT_GE(path.getStateCount(), 2u);
  // Every state is free, the last one is in the hole, and replaying the controls from the
  // start reproduces every state (the propagator is deterministic).
  ob::ScopedState<> replay(peg.si);
  peg.si->copyState(replay.get(), path.getState(0));
  bool touched = false;
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    EXPECT_TRUE(peg.si->isValid(path.getState(i)));
    const Eigen::VectorXd q = peg.map->ToConfiguration(replay.get());
    const auto& prop = static_cast<const ContactStatePropagator&>(*peg.si->getStatePropagator());
    const sim::SimulationResult r = peg.simulator->Simulate(q, peg.robot->Integrate(q, prop.Offset(path.getControl(i))),
                                                            {}, nullptr, path.getControlDuration(i));
    touched = touched || r.contact;
    peg.map->FromConfiguration(r.q, replay.get());
    EXPECT_LT(peg.si->distance(replay.get(), path.getState(i + 1)), 1e-9) << "state " << i + 1;
  }
  if (!kRequireTheHole) return;
  const Eigen::VectorXd end = peg.map->ToConfiguration(path.getState(path.getStateCount() - 1));
  EXPECT_LT(end[2], 3.0 - 0.375) << "the peg's centre is below the block's top: it is in the hole";
  EXPECT_LE(peg.si->distance(path.getState(path.getStateCount() - 1), goal.get()), 5 * 0.125 + 1e-9);
  std::printf("[sst peg_in_hole] %.1f s, %zu states, %s\n", seconds, path.getStateCount(),
              touched ? "through contact" : "without touching");
}

}  // namespace
}  // namespace pliant::ompl_bridge
