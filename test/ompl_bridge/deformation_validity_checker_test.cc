// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of deformation_validity_checker.h on the triple-wall scene.
#include <pliant/ompl_bridge/deformation_validity_checker.h>

#include <stdexcept>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include "ompl_bridge/planning_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
using testing::MakeProblem;
constexpr double kCell = 0.008;  // triple-wall resolution

void SetCell(const testing::Problem& p, const Eigen::Vector3d& cell, ob::State* s) {
  p.map->FromPose(Eigen::Isometry3d(Eigen::Translation3d(cell * kCell)), s);
}

TEST(DeformationValidityChecker, RigidWallsAreInvalidSoftWallsValid) {
  const auto rigid = MakeProblem(test::TripleWall(0), RigidBodySpace::kTranslation3);
  const auto soft = MakeProblem(test::TripleWall(1), RigidBodySpace::kTranslation3);
  for (const auto* p : {rigid.get(), soft.get()}) {
    EXPECT_TRUE(p->si->isValid(p->start));
    EXPECT_TRUE(p->si->isValid(p->goal));
  }
  ob::ScopedState<> in_wall(rigid->si);
  SetCell(*rigid, {24.5, 15.0, 24.5}, in_wall.get());  // middle of wall 0, away from its holes
  EXPECT_FALSE(rigid->si->isValid(in_wall.get()));
  EXPECT_TRUE(soft->si->isValid(in_wall.get()));
  // The same point in wall 0's big hole (z < 12 cells) is free in both.
  SetCell(*rigid, {24.5, 15.0, 6.0}, in_wall.get());
  EXPECT_TRUE(rigid->si->isValid(in_wall.get()));
}

TEST(DeformationValidityChecker, OutsideStateBoundsIsInvalid) {
  const auto p = MakeProblem(test::TripleWall(1), RigidBodySpace::kTranslation3);
  ob::ScopedState<> s(p->si);
  SetCell(*p, {24.5, 6.5, 24.5}, s.get());
  EXPECT_TRUE(p->si->isValid(s.get()));
  s[0] = -1.0;  // the model would call this infeasible too; the bounds test comes first
  EXPECT_FALSE(p->si->isValid(s.get()));
  // A translation inside the grid but outside the (tighter) state bounds.
  SetCell(*p, {2.0, 6.5, 24.5}, s.get());
  EXPECT_FALSE(p->si->satisfiesBounds(s.get()));
  EXPECT_FALSE(p->si->isValid(s.get()));
}

TEST(DeformationValidityChecker, ClearanceSignAndOverloads) {
  const auto p = MakeProblem(test::TripleWall(1), RigidBodySpace::kTranslation3);
  const auto checker = std::static_pointer_cast<DeformationValidityChecker>(p->si->getStateValidityChecker());
  EXPECT_EQ(checker->getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::APPROXIMATE);
  ob::ScopedState<> s(p->si);
  SetCell(*p, {24.5, 6.5, 24.5}, s.get());  // start: 5.5 cells in front of wall 0 minus puck radius
  EXPECT_GT(checker->clearance(s.get()), 0.0);
  SetCell(*p, {24.5, 15.0, 24.5}, s.get());
  EXPECT_LT(checker->clearance(s.get()), 0.0);
  double dist = 0.0;
  EXPECT_TRUE(checker->isValid(s.get(), dist));  // the base overloads stay visible
  EXPECT_DOUBLE_EQ(dist, checker->clearance(s.get()));
  EXPECT_DOUBLE_EQ(dist, p->model->Clearance(p->map->ToPose(s.get())));
}

TEST(DeformationValidityChecker, RejectsNullModelAndWrongSpace) {
  const auto p = MakeProblem(test::TripleWall(1), RigidBodySpace::kTranslation3);
  EXPECT_THROW(DeformationValidityChecker(p->si, nullptr, *p->map), std::invalid_argument);
  EXPECT_THROW(DeformationValidityChecker(p->si, p->model, RigidBodyStateMap(RigidBodySpace::kSE3)),
               std::invalid_argument);
  EXPECT_THROW(DeformationValidityChecker(nullptr, p->model, *p->map), std::invalid_argument);
}

}  // namespace
}  // namespace pliant::ompl_bridge
