// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of motion_sampler.h: step counts from the displacement bound, and that no body point
/// moves more than one resolution step between sub-states.
#include <pliant/ompl_bridge/motion_sampler.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_bridge/planning_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
using testing::MakeProblem;
using testing::SetPosition;

TEST(MotionSampler, TranslationStepCount) {
  const auto p = MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3);
  const MotionSampler sampler(p->si.get(), p->cost());
  EXPECT_DOUBLE_EQ(sampler.resolution(), 0.01);
  ob::ScopedState<> a(p->si), b(p->si);
  SetPosition(*p, {0.105, 0.015, 0.105}, a.get());
  SetPosition(*p, {0.105, 0.080, 0.105}, b.get());  // 6.5 cells → 7 steps
  EXPECT_NEAR(sampler.DisplacementBound(a.get(), b.get()), 0.065, 1e-15);
  EXPECT_EQ(sampler.SegmentCount(a.get(), b.get()), 7u);
  EXPECT_EQ(sampler.SegmentCount(a.get(), a.get()), 1u);  // a zero motion still checks its end
  const MotionSampler fine(p->si.get(), p->cost(), 0.0025);
  EXPECT_EQ(fine.SegmentCount(a.get(), b.get()), 26u);
  const std::vector<Eigen::Isometry3d> poses = testing::Poses(*p, sampler, a.get(), b.get());
  ASSERT_EQ(poses.size(), 8u);
  EXPECT_TRUE(poses.front().isApprox(p->map->ToPose(a.get())));
  EXPECT_TRUE(poses.back().isApprox(p->map->ToPose(b.get())));
  EXPECT_NEAR(poses[1].translation().y(), 0.015 + 0.065 / 7, 1e-15);
}

TEST(MotionSampler, VisitsEndpointsThemselvesAndStopsEarly) {
  const auto p = MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3);
  const MotionSampler sampler(p->si.get(), p->cost());
  ob::ScopedState<> a(p->si), b(p->si);
  SetPosition(*p, {0.105, 0.015, 0.105}, a.get());
  SetPosition(*p, {0.105, 0.080, 0.105}, b.get());
  std::vector<unsigned> ks;
  EXPECT_TRUE(sampler.VisitSubStates(a.get(), b.get(), [&](unsigned k, unsigned n, const ob::State* s) {
    EXPECT_EQ(n, 7u);
    if (k == 0) {
      EXPECT_EQ(s, a.get());
    }
    if (k == n) {
      EXPECT_EQ(s, b.get());
    }
    ks.push_back(k);
    return true;
  }));
  EXPECT_EQ(ks, (std::vector<unsigned>{0, 1, 2, 3, 4, 5, 6, 7}));
  int calls = 0;
  EXPECT_FALSE(sampler.VisitSubStates(a.get(), b.get(), [&](unsigned k, unsigned, const ob::State*) {
    ++calls;
    return k < 2;
  }));
  EXPECT_EQ(calls, 3);
}

TEST(MotionSampler, NoBodyPointMovesMoreThanOneStepInSE3) {
  const test::TestScene scene = test::CubeWall(false);
  const auto p = MakeProblem(scene, RigidBodySpace::kSE3);
  const MotionSampler sampler(p->si.get(), p->cost());
  EXPECT_NEAR(p->model->body().radius(), std::sqrt(3.0) * 0.04, 1e-6);
  ob::ScopedState<ob::SE3StateSpace> a(p->si), b(p->si);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, scene.body->size() - 1);
  for (int trial = 0; trial < 20; ++trial) {
    a.random();
    b.random();
    const std::vector<Eigen::Isometry3d> poses = testing::Poses(*p, sampler, a.get(), b.get());
    ASSERT_EQ(poses.size(), sampler.SegmentCount(a.get(), b.get()) + 1u);
    for (std::size_t k = 1; k < poses.size(); ++k) {
      for (int j = 0; j < 10; ++j) {
        const Eigen::Vector3d q = scene.body->point(pick(rng));
        EXPECT_LE((poses[k] * q - poses[k - 1] * q).norm(), sampler.resolution() * (1.0 + 1e-9));
      }
    }
    // Rotation angle: 2·acos|<qa, qb>|, consistent with the poses.
    const Eigen::AngleAxisd delta(poses.front().linear().transpose() * poses.back().linear());
    EXPECT_NEAR(p->map->pose_map().RotationAngle(p->map->ToConfiguration(a.get()), p->map->ToConfiguration(b.get())),
                delta.angle(), 1e-9);
  }
}

TEST(MotionSampler, RejectsBadInputs) {
  const auto p = MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3);
  EXPECT_THROW(MotionSampler(nullptr, p->cost()), std::invalid_argument);
  EXPECT_THROW(MotionSampler(p->si.get(), p->cost(), -0.1), std::invalid_argument);
  EXPECT_THROW(MotionSampler(p->si.get(), p->cost(), std::nan("")), std::invalid_argument);
  EXPECT_THROW(MotionSampler(p->si.get(), StateCostModel(p->model, RigidBodyStateMap(RigidBodySpace::kSE2))),
               std::invalid_argument);
}

}  // namespace
}  // namespace pliant::ompl_bridge
