// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of deformation_objectives.h on hand-computed motions in the thin-wall scene: a single
/// rigid point; the soft slab (y cells 3–5) costs 2 per state, the wall (y cell 10) is infeasible.
#include <pliant/ompl_bridge/deformation_objectives.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include "ompl_bridge/planning_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
using deform::PathCostVariant;
using testing::MakeProblem;
using testing::SetPosition;

class ObjectivesTest : public ::testing::Test {
 protected:
  ObjectivesTest() : p_(MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3)) {}
  /// A state at y (metres) on the line x = z = 0.105.
  ob::ScopedState<> At(double y) const {
    ob::ScopedState<> s(p_->si);
    SetPosition(*p_, {0.105, y, 0.105}, s.get());
    return s;
  }
  double Distance(double y0, double y1) const { return p_->si->distance(At(y0).get(), At(y1).get()); }

  std::unique_ptr<testing::Problem> p_;
};

TEST_F(ObjectivesTest, IntegralOfConstantAndSteppedCost) {
  const DeformationIntegralObjective objective(p_->si, p_->model, *p_->map);
  EXPECT_DOUBLE_EQ(objective.stateCost(At(0.015).get()).value(), 0.0);
  EXPECT_DOUBLE_EQ(objective.stateCost(At(0.045).get()).value(), 2.0);
  // Entirely inside the slab: 2 · length.
  EXPECT_NEAR(objective.motionCost(At(0.032).get(), At(0.058).get()).value(), 2.0 * 0.026, 1e-15);
  // 1.5 → 8.0 cells in 7 steps of 0.065/7: sub-states 2, 3, 4 are in the slab; trapezoid
  // segments weigh ½·2, 2, 2, ½·2 → 6 steps' worth of cost 1.
  EXPECT_NEAR(objective.motionCost(At(0.015).get(), At(0.080).get()).value(), 6.0 * 0.065 / 7.0, 1e-15);
  EXPECT_DOUBLE_EQ(objective.motionCost(At(0.015).get(), At(0.015).get()).value(), 0.0);
  EXPECT_TRUE(objective.isSymmetric());
}

TEST_F(ObjectivesTest, WorkIsPositiveUphillAndZeroDownhill) {
  const double w = 1e-5;
  const DeformationWorkObjective objective(p_->si, p_->model, *p_->map);
  EXPECT_DOUBLE_EQ(objective.getPathLengthWeight(), w);
  EXPECT_FALSE(objective.isSymmetric());
  // Into the slab: one increment of 2.
  EXPECT_NEAR(objective.motionCost(At(0.015).get(), At(0.045).get()).value(), 2.0 + w * Distance(0.015, 0.045), 1e-15);
  // Out of the slab (downhill): only the length term.
  EXPECT_NEAR(objective.motionCost(At(0.045).get(), At(0.080).get()).value(), w * Distance(0.045, 0.080), 1e-15);
  // Over the slab, endpoints at cost 0: the interpolated ridge still costs 2 (OMPL's
  // endpoint-only MechanicalWork would charge w·length only).
  EXPECT_NEAR(objective.motionCost(At(0.015).get(), At(0.080).get()).value(), 2.0 + w * Distance(0.015, 0.080), 1e-15);
  const DeformationWorkObjective pure(p_->si, p_->model, *p_->map, 0.0);
  for (double y0 : {0.015, 0.035, 0.055, 0.085}) {
    for (double y1 : {0.012, 0.041, 0.066, 0.095}) {
      const double c = pure.motionCost(At(y0).get(), At(y1).get()).value();
      EXPECT_GE(c, 0.0);
      if (pure.stateCost(At(y1).get()).value() < pure.stateCost(At(y0).get()).value() && y1 > y0) {
        EXPECT_EQ(c, 0.0);  // downhill and monotone in y
      }
    }
  }
  EXPECT_THROW(DeformationWorkObjective(p_->si, p_->model, *p_->map, -1.0), std::invalid_argument);
}

TEST_F(ObjectivesTest, RelativeWorkClimbsRatiosOfTheSmallestPointCost) {
  const double w = 1e-5;
  const DeformationWorkObjective linear(p_->si, p_->model, *p_->map);
  const DeformationWorkObjective relative(p_->si, p_->model, *p_->map, w, 0.0, WorkScale::kRelative);
  EXPECT_EQ(linear.scale(), WorkScale::kLinear);
  EXPECT_EQ(relative.scale(), WorkScale::kRelative);
  EXPECT_DOUBLE_EQ(relative.cost_unit(), 2.0);  // the rigid point in the D 0.5, S 2 slab
  EXPECT_FALSE(relative.isSymmetric());
  // g = ln(1 + c/u): 0 outside, ln 2 in the slab, +inf in the wall.
  EXPECT_DOUBLE_EQ(relative.stateCost(At(0.015).get()).value(), 0.0);
  EXPECT_DOUBLE_EQ(relative.stateCost(At(0.045).get()).value(), std::log(2.0));
  EXPECT_TRUE(std::isinf(relative.stateCost(At(0.105).get()).value()));
  // Into the slab ln 2, out of it only the length term, over it the interpolated ridge ln 2.
  EXPECT_NEAR(relative.motionCost(At(0.015).get(), At(0.045).get()).value(), std::log(2.0) + w * Distance(0.015, 0.045),
              1e-15);
  EXPECT_NEAR(relative.motionCost(At(0.045).get(), At(0.080).get()).value(), w * Distance(0.045, 0.080), 1e-15);
  EXPECT_NEAR(relative.motionCost(At(0.015).get(), At(0.080).get()).value(), std::log(2.0) + w * Distance(0.015, 0.080),
              1e-15);
  EXPECT_FALSE(relative.isFinite(relative.motionCost(At(0.015).get(), At(0.185).get())));
  EXPECT_THROW(DeformationWorkObjective(p_->si, p_->model, *p_->map, w, 0.0, static_cast<WorkScale>(7)),
               std::invalid_argument);
}

TEST(Objectives, RelativeWorkDoesNotDependOnTheCostUnit) {
  // The same scene with every sensitivity ×37: linear work scales by 37, relative work not at all.
  const auto p = MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3);
  test::TestScene scaled_scene = testing::ThinWallScene();
  auto grid = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(*scaled_scene.environment);
  for (std::int64_t i = 0; i < grid->num_cells(); ++i) (*grid)[i].sensitivity *= 37.0f;
  scaled_scene.environment = grid;
  const auto q = MakeProblem(scaled_scene, RigidBodySpace::kTranslation3);
  const DeformationWorkObjective linear_p(p->si, p->model, *p->map, 0.0);
  const DeformationWorkObjective linear_q(q->si, q->model, *q->map, 0.0);
  const DeformationWorkObjective relative_p(p->si, p->model, *p->map, 0.0, 0.0, WorkScale::kRelative);
  const DeformationWorkObjective relative_q(q->si, q->model, *q->map, 0.0, 0.0, WorkScale::kRelative);
  EXPECT_DOUBLE_EQ(relative_q.cost_unit(), 37.0 * relative_p.cost_unit());
  ob::ScopedState<> a(p->si), b(p->si);
  int climbs = 0;
  for (int trial = 0; trial < 200; ++trial) {
    a.random();
    b.random();
    const double lp = linear_p.motionCost(a.get(), b.get()).value();
    const double rp = relative_p.motionCost(a.get(), b.get()).value();
    EXPECT_DOUBLE_EQ(linear_q.motionCost(a.get(), b.get()).value(), 37.0 * lp) << trial;
    EXPECT_DOUBLE_EQ(relative_q.motionCost(a.get(), b.get()).value(), rp) << trial;
    EXPECT_EQ(std::isinf(lp), std::isinf(rp)) << trial;
    climbs += std::isfinite(rp) && rp > 0.0 ? 1 : 0;
  }
  EXPECT_GT(climbs, 0);  // some random motions do climb into the slab
}

TEST_F(ObjectivesTest, WeightedEndsAndVariants) {
  const WeightedDeformationObjective length_only(p_->si, p_->model, *p_->map, 0.0);
  EXPECT_DOUBLE_EQ(length_only.motionCost(At(0.015).get(), At(0.080).get()).value(), Distance(0.015, 0.080));
  EXPECT_DOUBLE_EQ(length_only.stateCost(At(0.045).get()).value(), 0.0);
  EXPECT_TRUE(length_only.isSymmetric());

  const WeightedDeformationObjective per_state(p_->si, p_->model, *p_->map, 1.0, PathCostVariant::kPerState);
  EXPECT_DOUBLE_EQ(per_state.motionCost(At(0.015).get(), At(0.080).get()).value(), 6.0);  // 3 sub-states · 2
  EXPECT_FALSE(per_state.isSymmetric());
  // The first state is not charged (its cost was paid by the motion that reached it).
  EXPECT_DOUBLE_EQ(per_state.motionCost(At(0.045).get(), At(0.080).get()).value(), 2.0);

  const double p = 0.25;
  const WeightedDeformationObjective mixed(p_->si, p_->model, *p_->map, p);
  EXPECT_NEAR(mixed.motionCost(At(0.015).get(), At(0.080).get()).value(),
              (1.0 - p) * Distance(0.015, 0.080) + p * 6.0, 1e-15);
  EXPECT_DOUBLE_EQ(mixed.stateCost(At(0.045).get()).value(), p * 2.0);
  EXPECT_DOUBLE_EQ(mixed.motionCostHeuristic(At(0.015).get(), At(0.080).get()).value(),
                   (1.0 - p) * Distance(0.015, 0.080));

  // Inside the slab at a quarter cell: 11 sub-states after the start in cells 3, 4, 5.
  const double fine = 0.0025;
  const WeightedDeformationObjective fine_per_state(p_->si, p_->model, *p_->map, 1.0, PathCostVariant::kPerState, fine);
  const WeightedDeformationObjective fine_swept(p_->si, p_->model, *p_->map, 1.0, PathCostVariant::kSweptOnce, fine);
  ASSERT_EQ(fine_swept.sampler().SegmentCount(At(0.032).get(), At(0.058).get()), 11u);
  EXPECT_DOUBLE_EQ(fine_per_state.motionCost(At(0.032).get(), At(0.058).get()).value(), 22.0);
  EXPECT_DOUBLE_EQ(fine_swept.motionCost(At(0.032).get(), At(0.058).get()).value(), 4.0);  // cells 4 and 5

  EXPECT_THROW(WeightedDeformationObjective(p_->si, p_->model, *p_->map, -0.1), std::invalid_argument);
  EXPECT_THROW(WeightedDeformationObjective(p_->si, p_->model, *p_->map, 1.5), std::invalid_argument);
  EXPECT_THROW(WeightedDeformationObjective(p_->si, p_->model, *p_->map, std::nan("")), std::invalid_argument);
}

TEST_F(ObjectivesTest, InfeasibleIsInfiniteForEveryObjective) {
  const DeformationIntegralObjective integral(p_->si, p_->model, *p_->map);
  const DeformationWorkObjective work(p_->si, p_->model, *p_->map);
  const DeformationWorkObjective relative(p_->si, p_->model, *p_->map, 1e-5, 0.0, WorkScale::kRelative);
  const WeightedDeformationObjective length_only(p_->si, p_->model, *p_->map, 0.0);
  const WeightedDeformationObjective swept(p_->si, p_->model, *p_->map, 0.5, PathCostVariant::kSweptOnce);
  const ob::OptimizationObjective* all[] = {&integral, &work, &relative, &length_only, &swept};
  for (const ob::OptimizationObjective* o : all) {
    SCOPED_TRACE(o->getDescription());
    const ob::Cost in_wall = o->stateCost(At(0.105).get());
    EXPECT_TRUE(std::isinf(in_wall.value()) && in_wall.value() > 0.0);
    EXPECT_FALSE(o->isFinite(in_wall));
    const ob::Cost through = o->motionCost(At(0.015).get(), At(0.185).get());  // endpoints free
    EXPECT_FALSE(std::isnan(through.value()));
    EXPECT_FALSE(o->isFinite(through));
    EXPECT_TRUE(o->isFinite(o->motionCost(At(0.015).get(), At(0.095).get())));
  }
}

TEST(Objectives, RejectNullInputs) {
  const auto p = MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3);
  EXPECT_THROW(DeformationIntegralObjective(p->si, nullptr, *p->map), std::invalid_argument);
  EXPECT_THROW(DeformationWorkObjective(nullptr, p->model, *p->map), std::invalid_argument);
  EXPECT_THROW(WeightedDeformationObjective(p->si, p->model, RigidBodyStateMap(RigidBodySpace::kSE3), 0.5),
               std::invalid_argument);
}

}  // namespace
}  // namespace pliant::ompl_bridge
