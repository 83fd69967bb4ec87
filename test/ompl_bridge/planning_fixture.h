// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Shared set-up of the ompl_bridge tests: a test scene behind our OMPL seams, one solve call,
/// and path measurements (dense deformation cost, where the path crosses a plane).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <pliant/ompl_bridge.h>
#include <support/test_scenes.h>

namespace pliant::ompl_bridge::testing {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// Translations that keep every body point (at the identity orientation) inside the grid.
inline Eigen::AlignedBox3d BodyInsideGridBox(const test::TestScene& scene) {
  Eigen::AlignedBox3d body;
  for (int i = 0; i < scene.body->size(); ++i) body.extend(scene.body->point(i));
  const grid::GridGeometry& g = scene.environment->geometry();
  const Eigen::Vector3d extent = g.dims().cast<double>() * g.resolution();
  return Eigen::AlignedBox3d(-body.min(), extent - body.max() - Eigen::Vector3d::Constant(1e-9));
}

/// A scene behind DeformationValidityChecker and DeformationMotionValidator.
struct Problem {
  std::shared_ptr<const deform::DeformationCostModel> model;
  std::shared_ptr<RigidBodyStateMap> map;
  ob::SpaceInformationPtr si;
  ob::State* start = nullptr;  // owned by si (freed in the destructor)
  ob::State* goal = nullptr;

  /// The model and map behind the seam.
  StateCostModel cost() const { return StateCostModel(model, *map); }

  Problem() = default;
  Problem(const Problem&) = delete;
  Problem& operator=(const Problem&) = delete;
  ~Problem() {
    if (si) {
      si->freeState(start);
      si->freeState(goal);
    }
  }
};

/// Builds the problem: bounds = BodyInsideGridBox, identity orientation at start and goal.
inline std::unique_ptr<Problem> MakeProblem(const test::TestScene& scene, RigidBodySpace kind) {
  auto p = std::make_unique<Problem>();
  p->model = std::make_shared<deform::DeformationCostModel>(scene.environment, scene.body);
  p->map = std::make_shared<RigidBodyStateMap>(kind, scene.start.z());
  p->si = std::make_shared<ob::SpaceInformation>(MakeRigidBodyStateSpace(kind, BodyInsideGridBox(scene)));
  p->si->setStateValidityChecker(std::make_shared<DeformationValidityChecker>(p->si, p->model, *p->map));
  p->si->setMotionValidator(std::make_shared<DeformationMotionValidator>(p->si, p->model, *p->map));
  p->si->setup();
  p->start = p->si->allocState();
  p->goal = p->si->allocState();
  p->map->FromPose(Eigen::Isometry3d(Eigen::Translation3d(scene.start)), p->start);
  p->map->FromPose(Eigen::Isometry3d(Eigen::Translation3d(scene.goal)), p->goal);
  return p;
}

/// Factor on the tests' wall-clock caps: sanitizer builds (-DPLIANT_SANITIZE, scripts/sanitize.sh)
/// plan about 10× slower. A cap only bounds a run that ends on its own (first solution or an
/// iteration count), so stretching it leaves what the tests assert unchanged.
#ifdef PLIANT_SANITIZE
inline constexpr double kTimeCapScale = 10.0;
#else
inline constexpr double kTimeCapScale = 1.0;
#endif

/// Stops after kTimeCapScale × `seconds`.
inline ob::PlannerTerminationCondition TimeCap(double seconds) {
  return ob::timedPlannerTerminationCondition(kTimeCapScale * seconds);
}

/// Stops after `iterations` evaluations or kTimeCapScale × `seconds`, whichever comes first. (OMPL's
/// IterationTerminationCondition converts to a PTC that points at itself, so a temporary one
/// dangles; this counter is shared by the PTC and atomic for multi-threaded planners.)
inline ob::PlannerTerminationCondition IterationsOrSeconds(unsigned iterations, double seconds) {
  auto count = std::make_shared<std::atomic<unsigned>>(0u);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kTimeCapScale * seconds);
  return ob::PlannerTerminationCondition(
      [count, iterations, deadline] { return ++*count > iterations || std::chrono::steady_clock::now() > deadline; });
}

/// Result of one solve.
struct Outcome {
  ob::PlannerStatus status;
  double seconds = 0.0;
  std::shared_ptr<og::PathGeometric> path;  // null unless solved
};

/// Solves start → goal (within `goal_tolerance` of the goal state, in the space's metric) with
/// `objective` (may be null) on a fresh problem definition.
inline Outcome Solve(const Problem& problem, const ob::PlannerPtr& planner,
                     const ob::OptimizationObjectivePtr& objective, const ob::PlannerTerminationCondition& ptc,
                     double goal_tolerance = 1e-6) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(problem.si);
  pdef->setStartAndGoalStates(problem.start, problem.goal, goal_tolerance);
  if (objective) pdef->setOptimizationObjective(objective);
  planner->setProblemDefinition(pdef);
  planner->setup();
  Outcome out;
  const auto t0 = std::chrono::steady_clock::now();
  out.status = planner->solve(ptc);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (out.status == ob::PlannerStatus::EXACT_SOLUTION)
    out.path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  return out;
}

/// Body poses of the sub-states of a → b (MotionSampler::Configurations through the rigid map).
inline std::vector<Eigen::Isometry3d> Poses(const Problem& problem, const MotionSampler& sampler, const ob::State* a,
                                            const ob::State* b) {
  std::vector<Eigen::Isometry3d> poses;
  for (const Eigen::VectorXd& q : sampler.Configurations(a, b)) poses.push_back(problem.map->pose_map().ToPose(q));
  return poses;
}

/// Deformation cost of `path` sampled at the grid resolution (each cell charged once or per state).
inline deform::PathCost DensePathCost(const Problem& problem, const og::PathGeometric& path,
                                      deform::PathCostVariant variant) {
  const MotionSampler sampler(problem.si.get(), problem.cost());
  std::vector<Eigen::Isometry3d> poses{problem.map->ToPose(path.getState(0))};
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const std::vector<Eigen::Isometry3d> motion = Poses(problem, sampler, path.getState(i - 1), path.getState(i));
    poses.insert(poses.end(), motion.begin() + 1, motion.end());
  }
  return deform::EvaluatePathCost(*problem.model, poses, variant);
}

/// Body-origin x, y where the path first crosses the horizontal plane at height z (NaN if never).
inline Eigen::Vector2d CrossingXY(const Problem& problem, const og::PathGeometric& path, double z) {
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const Eigen::Vector3d a = problem.map->ToPose(path.getState(i - 1)).translation();
    const Eigen::Vector3d b = problem.map->ToPose(path.getState(i)).translation();
    if ((a.z() - z) * (b.z() - z) <= 0.0 && a.z() != b.z()) {
      const double t = (z - a.z()) / (b.z() - a.z());
      return (a + t * (b - a)).head<2>();
    }
  }
  return Eigen::Vector2d::Constant(std::nan(""));
}

/// One line of the planning report (grep "[plan]" in the test output).
inline void Report(const std::string& what, const Outcome& out, double deformation, double length) {
  std::printf("[plan] %-44s status %-16s time %7.3f s  length %.4f  deformation %.3f\n", what.c_str(),
              out.status.asString().c_str(), out.seconds, length, deformation);
  std::fflush(stdout);
}

}  // namespace pliant::ompl_bridge::testing

namespace pliant::ompl_bridge::testing {

/// 20×20×20 cells of 1 cm with a one-cell rigid wall at y cell 10 (sensitivity 1), a soft
/// (D 0.5, S 2) slab at y cells 3–5, and a single rigid point body. Start y 1.5 cells, goal
/// y 18.5 cells, both at x = z = 10.5 cells.
inline test::TestScene ThinWallScene() {
  const double r = 0.01;
  test::TestScene scene;
  scene.environment = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), r, {20, 20, 20}), deform::DeformationVoxel::Empty());
  deform::RasterizeShapes({test::CellBox("wall", {0, 10, 0}, {20, 11, 20}, r, test::Rigid(1)),
                           test::CellBox("slab", {0, 3, 0}, {20, 6, 20}, r, deform::DeformationVoxel{0.5f, 2.0f, 2})},
                          0.0, scene.environment.get());
  scene.body = std::make_shared<deform::PointBody>(std::vector<Eigen::Vector3d>{Eigen::Vector3d::Zero()},
                                                   std::vector<deform::DeformationVoxel>{test::Rigid(0)});
  scene.start = Eigen::Vector3d(10.5, 1.5, 10.5) * r;
  scene.goal = Eigen::Vector3d(10.5, 18.5, 10.5) * r;
  return scene;
}

/// A state of `problem` at body position `p_W` (identity orientation).
inline void SetPosition(const Problem& problem, const Eigen::Vector3d& p_W, ob::State* state) {
  problem.map->FromPose(Eigen::Isometry3d(Eigen::Translation3d(p_W)), state);
}

}  // namespace pliant::ompl_bridge::testing

namespace pliant::ompl_bridge::testing {

/// Re-validates a solution independently of the planner: OMPL's PathGeometric::check() (our
/// checker and validator), start, goal, bounds, and every sub-state at the grid resolution
/// evaluated directly with the model. The grid-resolution guarantee is that no body point moves
/// more than one cell between checks, so no wall at least one cell thick is ever crossed; a point
/// may still clip the corner of a cell between two checks. A stricter quarter-cell re-check
/// (what OMPL's benchmark calls "correct solution strict") is therefore reported, not asserted.
inline bool RevalidatePath(const Problem& problem, const og::PathGeometric& path, double goal_tolerance) {
  bool ok = true;
  const auto fail = [&](const std::string& why) {
    ADD_FAILURE() << why;
    ok = false;
  };
  if (path.getStateCount() < 2) fail("path has fewer than 2 states");
  if (!path.check()) fail("PathGeometric::check() failed");
  if (problem.si->distance(path.getState(0), problem.start) > 1e-12) fail("path does not start at the start");
  if (problem.si->distance(path.getState(path.getStateCount() - 1), problem.goal) > goal_tolerance)
    fail("path misses the goal");
  const double cell = problem.model->environment().geometry().resolution();
  const MotionSampler sampler(problem.si.get(), problem.cost(), cell);
  const MotionSampler strict(problem.si.get(), problem.cost(), 0.25 * cell);
  int clipping = 0;
  for (std::size_t i = 1; ok && i < path.getStateCount(); ++i) {
    if (!problem.si->satisfiesBounds(path.getState(i))) fail("state " + std::to_string(i) + " is out of bounds");
    for (const Eigen::Isometry3d& X : Poses(problem, sampler, path.getState(i - 1), path.getState(i))) {
      if (!problem.model->IsFeasible(X)) {
        fail("segment " + std::to_string(i) + " has an infeasible pose at the grid resolution");
        break;
      }
    }
    for (const Eigen::Isometry3d& X : Poses(problem, strict, path.getState(i - 1), path.getState(i))) {
      if (!problem.model->IsFeasible(X)) {
        ++clipping;
        break;
      }
    }
  }
  if (clipping > 0) {
    std::printf("[plan]   strict quarter-cell re-check: %d of %zu segments clip a cell corner\n", clipping,
                path.getStateCount() - 1);
  }
  return ok;
}

}  // namespace pliant::ompl_bridge::testing
