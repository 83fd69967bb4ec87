// SPDX-License-Identifier: BSD-3-Clause
// The contract every cost model behind the one seam (model::CostModel) must keep, and the
// contract of the OMPL objectives written over it: one suite, run for a rigid body in R^3
// (rigid walls), SE(2) (soft walls) and SE(3) (a soft cube through a rigid wall), a rigid mesh robot with exact FCL checks (collision::HybridCostModel), an
// arm with its link bodies on the grid, and an arm with exact self- and environment checks.
//
// Model: sizes, the configuration → pose map, EvaluateState vs both path-cost variants and the
// contacts, the gradient's size, DisplacementBound as a bound on every body point's motion,
// clearance vs cost, size errors, and thread safety. Objectives: on random motions each of the
// three objectives is finite iff every MotionSampler sub-state is feasible, and equals its
// formula evaluated state by state on the model; stateCost is infinite iff the state is
// infeasible; the weighted heuristic is a lower bound. For the rigid bodies with rigid points
// (the objective takes no other model), LearnedDeformationObjective's worst case over the
// grid's sensitivities and twice them is the swept-once objective with the deformation doubled.
#include <pliant/model/cost_model.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/collision/hybrid_cost_model.h>
#include <pliant/deform/material_shape.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/model/rigid_body_cost_model.h>
#include <pliant/model/voxelize.h>
#include <pliant/ompl_bridge/deformation_motion_validator.h>
#include <pliant/ompl_bridge/deformation_objectives.h>
#include <pliant/ompl_bridge/deformation_validity_checker.h>
#include <pliant/ompl_bridge/learned_deformation_objective.h>
#include <pliant/app/robot_problem.h>

#include "pliant_test/test_data.h"
#include "support/test_meshes.h"
#include "support/test_scenes.h"

namespace pliant::ompl_bridge {
using namespace app;  // scenario files in, OMPL problems out
namespace {

namespace ob = ompl::base;

/// One cost model behind the seam, with an OMPL space whose states it evaluates.
struct ModelCase {
  std::string name;
  std::shared_ptr<StateCostModel> cost;
  ob::SpaceInformationPtr si;
  std::vector<std::shared_ptr<const void>> keep_alive;  // problems owning the si
};

/// A rigid body of `scene` in `space`, translations keeping the body in the grid.
ModelCase RigidCase(const std::string& name, const test::TestScene& scene, RigidBodySpace space) {
  ModelCase c;
  c.name = name;
  auto model = std::make_shared<const deform::DeformationCostModel>(scene.environment, scene.body);
  const RigidBodyStateMap map(space, scene.start.z());
  const grid::GridGeometry& g = scene.environment->geometry();
  const Eigen::Vector3d extent = g.dims().cast<double>() * g.resolution();
  const double r = scene.body->radius();
  c.si = std::make_shared<ob::SpaceInformation>(MakeRigidBodyStateSpace(
      space, Eigen::AlignedBox3d(Eigen::Vector3d::Constant(r), extent - Eigen::Vector3d::Constant(r + 1e-9))));
  c.cost = std::make_shared<StateCostModel>(model, map);
  return c;
}

/// A rigid box robot against a rigid box wall (exact, FCL) beside a soft slab on the grid.
ModelCase HybridRigidCase() {
  ModelCase c;
  c.name = "hybrid_rigid_se3";
  const model::TriangleMesh robot = test::MakeBoxMesh(Eigen::Vector3d::Constant(-0.1), Eigen::Vector3d::Constant(0.1));
  const model::TriangleMesh wall = test::MakeBoxMesh(Eigen::Vector3d(1.2, 0.0, 0.0), Eigen::Vector3d(1.4, 2.0, 2.0));
  auto grid = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), 0.05, {40, 40, 40}), deform::DeformationVoxel::Empty());
  model::RasterizeMesh(test::MakeBoxMesh(Eigen::Vector3d(0.4, 0.0, 0.0), Eigen::Vector3d(0.7, 2.0, 2.0)),
                       deform::DeformationVoxel{0.5f, 2.0f, 2u}, {}, grid.get());
  auto body = std::make_shared<deform::PointBody>(
      model::SampleMeshBody(robot, 0.05, deform::DeformationVoxel::Rigid(1.0f, 1u)));
  const RigidBodyStateMap map(RigidBodySpace::kSE3);
  auto soft = std::make_shared<const model::RigidBodyCostModel>(
      std::make_shared<const deform::DeformationCostModel>(grid, body), map.pose_map());
  auto hybrid = std::make_shared<const collision::HybridCostModel>(
      soft, std::make_shared<const collision::MeshCollisionChecker>(robot, wall));
  c.si = std::make_shared<ob::SpaceInformation>(MakeRigidBodyStateSpace(
      RigidBodySpace::kSE3, Eigen::AlignedBox3d(Eigen::Vector3d::Constant(0.2), Eigen::Vector3d::Constant(1.8))));
  c.cost = std::make_shared<StateCostModel>(hybrid, map);
  return c;
}

/// The folding arm (test/data/scenarios/folding_arm.cfg); `exact`: with the exact rigid checks.
ModelCase ArmCase(bool exact) {
  ModelCase c;
  c.name = exact ? "hybrid_arm" : "arm";
  ProblemOptions options;
  options.planner_name = "rrtconnect";
  const std::vector<std::string> overrides =
      exact ? std::vector<std::string>{}
            : std::vector<std::string>{"pliant.robot:self_collision=false", "pliant.robot:rigid_environment=voxel"};
  auto problem = std::make_shared<const RobotProblem>(MakeRobotProblem(
      io::LoadRobotScenario(std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios/folding_arm.cfg", overrides), options));
  c.si = problem->setup->getSpaceInformation();
  c.cost = std::make_shared<StateCostModel>(problem->checked());
  c.keep_alive.push_back(problem);
  return c;
}

/// For a rigid body whose material points are all rigid, in a grid where each object's material
/// has one sensitivity: the point-estimate ensemble of the grid's own sensitivities, under which
/// LearnedDeformationObjective must equal the swept-once weighted objective. Else nullopt (the
/// objective refuses other cost models).
std::optional<SensitivityEnsemble> GridEnsemble(const model::CostModel& m) {
  const auto* rigid = dynamic_cast<const model::RigidBodyCostModel*>(&m);
  if (rigid == nullptr) return std::nullopt;
  const deform::PointBody& body = rigid->model().body();
  for (int i = 0; i < body.size(); ++i)
    if (body.material(i).is_material() && !body.material(i).is_rigid()) return std::nullopt;
  std::map<std::uint32_t, float> s;
  const auto& env = rigid->model().environment();
  for (std::int64_t c = 0; c < env.num_cells(); ++c) {
    if (!env[c].is_material()) continue;
    const auto it = s.emplace(env[c].object_id, env[c].sensitivity).first;
    if (it->second != env[c].sensitivity) return std::nullopt;
  }
  if (s.empty()) return std::nullopt;
  SensitivityEnsemble e;
  e.replicas.resize(1, static_cast<Eigen::Index>(s.size()));
  for (const auto& [id, value] : s) {
    e.replicas(0, static_cast<Eigen::Index>(e.object_ids.size())) = value;
    e.object_ids.push_back(id);
  }
  return e;
}

/// The cases by name (names are read at test discovery, so building a case waits for its test).
const std::vector<std::pair<std::string, std::function<ModelCase()>>>& Cases() {
  static const std::vector<std::pair<std::string, std::function<ModelCase()>>> cases = {
      {"rigid_r3_triple_wall",
       [] { return RigidCase("rigid_r3_triple_wall", test::TripleWall(0), RigidBodySpace::kTranslation3); }},
      {"rigid_se2_triple_wall", [] { return RigidCase("rigid_se2_triple_wall", test::TripleWall(1), RigidBodySpace::kSE2); }},
      {"rigid_se3_cube_wall", [] { return RigidCase("rigid_se3_cube_wall", test::CubeWall(false), RigidBodySpace::kSE3); }},
      {"hybrid_rigid_se3", [] { return HybridRigidCase(); }},
      {"arm", [] { return ArmCase(false); }},
      {"hybrid_arm", [] { return ArmCase(true); }},
  };
  return cases;
}

class CostModelConformance : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    ompl::RNG::setSeed(101);
    case_ = Cases()[static_cast<std::size_t>(GetParam())].second();
    case_.si->setStateValidityChecker(std::make_shared<DeformationValidityChecker>(case_.si, *case_.cost));
    case_.si->setMotionValidator(std::make_shared<DeformationMotionValidator>(case_.si, *case_.cost));
    case_.si->setup();
    sampler_ = case_.si->allocStateSampler();
  }

  const model::CostModel& model() const { return case_.cost->model(); }

  /// Random configurations: uniform states, plus states near the previous one (contacts are rare
  /// among uniform samples in some scenes), half of them feasible at least.
  std::vector<Eigen::VectorXd> Configurations(int count) {
    std::vector<Eigen::VectorXd> qs;
    ob::ScopedState<> s(case_.si), near(case_.si);
    for (int i = 0; i < count; ++i) {
      sampler_->sampleUniform(s.get());
      if (i % 2 == 1) {
        sampler_->sampleUniformNear(near.get(), s.get(), 0.05 * case_.si->getMaximumExtent());
        qs.push_back(case_.cost->Configuration(near.get()));
      } else {
        qs.push_back(case_.cost->Configuration(s.get()));
      }
    }
    return qs;
  }

  ModelCase case_;
  ob::StateSamplerPtr sampler_;
};

TEST_P(CostModelConformance, SizesAndPoses) {
  const model::CostModel& m = model();
  ASSERT_GT(m.num_positions(), 0);
  ASSERT_GT(m.num_velocities(), 0);
  ASSERT_GT(m.num_bodies(), 0);
  EXPECT_GT(m.resolution(), 0.0);
  for (const Eigen::VectorXd& q : Configurations(20)) {
    const std::vector<Eigen::Isometry3d> poses = m.BodyPoses(q);
    ASSERT_EQ(static_cast<int>(poses.size()), m.num_bodies());
    for (const Eigen::Isometry3d& X : poses) EXPECT_TRUE(X.matrix().allFinite());
    EXPECT_EQ(m.ComputeCostGradient(q).size(), m.num_velocities());
    EXPECT_EQ(m.Integrate(q, Eigen::VectorXd::Zero(m.num_velocities())).size(), m.num_positions());
    const std::vector<Eigen::Isometry3d> same = m.BodyPoses(m.Integrate(q, Eigen::VectorXd::Zero(m.num_velocities())));
    for (int b = 0; b < m.num_bodies(); ++b) EXPECT_TRUE(same[b].isApprox(poses[b], 1e-12)) << "body " << b;
    EXPECT_EQ(m.DisplacementBound(q, q), 0.0);
  }
}

TEST_P(CostModelConformance, StateCostAgreesWithPathCostsAndContacts) {
  const model::CostModel& m = model();
  int feasible = 0, paying = 0;
  for (const Eigen::VectorXd& q : Configurations(60)) {
    const deform::StateCost c = m.EvaluateState(q);
    EXPECT_EQ(m.IsFeasible(q), c.feasible);
    const double expected = c.feasible ? c.cost : std::numeric_limits<double>::infinity();
    EXPECT_EQ(m.StateCostOrInfinity(q), expected);
    for (deform::PathCostVariant v : {deform::PathCostVariant::kPerState, deform::PathCostVariant::kSweptOnce}) {
      const deform::PathCost single = m.EvaluatePathCost({q}, v);
      EXPECT_EQ(single.feasible, c.feasible) << "variant " << static_cast<int>(v);
      if (c.feasible) {
        EXPECT_NEAR(single.cost, c.cost, 1e-6 * (1.0 + c.cost)) << "variant " << static_cast<int>(v);
      }
      EXPECT_EQ(m.EvaluatePathCost({q}, v, /*charge_first_state=*/false).cost, 0.0);
    }
    if (!c.feasible) continue;
    ++feasible;
    EXPECT_GE(c.cost, 0.0);
    EXPECT_TRUE(std::isfinite(c.cost));
    double contact_cost = 0.0;
    for (const model::LinkContact& contact : m.ComputeContacts(q)) {
      ASSERT_GE(contact.link, 0);
      ASSERT_LT(contact.link, m.num_bodies());
      ASSERT_TRUE(contact.contact.cost.has_value()) << "a feasible state has no infeasible contact";
      contact_cost += *contact.contact.cost;
    }
    EXPECT_NEAR(contact_cost, c.cost, 1e-6 * (1.0 + c.cost));
    const Eigen::VectorXd g = m.ComputeCostGradient(q);
    EXPECT_TRUE(g.allFinite());
    if (c.cost == 0.0 && m.ComputeContacts(q).empty()) {
      EXPECT_TRUE(g.isZero(0.0));
    }
    if (c.cost > 0.0) ++paying;
  }
  EXPECT_GT(feasible, 0) << "the sampled configurations should include feasible ones";
  std::printf("[conformance] %s: %d of 60 samples feasible, %d paying\n", case_.name.c_str(), feasible, paying);
}

TEST_P(CostModelConformance, DisplacementBoundsEveryBodyPoint) {
  const model::CostModel& m = model();
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (const Eigen::VectorXd& q : Configurations(30)) {
    Eigen::VectorXd v(m.num_velocities());
    for (int k = 0; k < v.size(); ++k) v[k] = 0.05 * normal(rng);
    const Eigen::VectorXd q2 = m.Integrate(q, v);
    const std::vector<Eigen::Isometry3d> a = m.BodyPoses(q), b = m.BodyPoses(q2);
    double moved = 0.0;
    for (int body = 0; body < m.num_bodies(); ++body)
      if (const deform::DeformationCostModel* bm = m.body_model(body))
        for (int i = 0; i < bm->body().size(); ++i)
          moved = std::max(moved, (b[body] * bm->body().point(i) - a[body] * bm->body().point(i)).norm());
    EXPECT_LE(moved, m.DisplacementBound(q, q2) * (1.0 + 1e-9) + 1e-12);
    EXPECT_NEAR(m.DisplacementBound(q, q2), m.DisplacementBound(q2, q), 1e-9 * (1.0 + m.DisplacementBound(q, q2)));
  }
}

TEST_P(CostModelConformance, DifferenceInvertsIntegrateAndPointJacobiansAreDerivatives) {
  const model::CostModel& m = model();
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  int checked_points = 0;
  for (const Eigen::VectorXd& q : Configurations(12)) {
    Eigen::VectorXd v(m.num_velocities());
    for (int k = 0; k < v.size(); ++k) v[k] = 0.05 * normal(rng);
    const Eigen::VectorXd q2 = m.Integrate(q, v);
    EXPECT_TRUE(m.Difference(q, q2).isApprox(v, 1e-9)) << m.Difference(q, q2).transpose() << " vs " << v.transpose();
    EXPECT_NEAR(m.Distance(q, q2), m.Distance(q2, q), 1e-9);
    EXPECT_GT(m.Distance(q, q2), 0.0);
    EXPECT_NEAR(m.Distance(q, q), 0.0, 1e-7);
    const std::vector<Eigen::Isometry3d> poses = m.BodyPoses(q);
    for (int b = 0; b < m.num_bodies(); ++b) {
      const deform::DeformationCostModel* bm = m.body_model(b);
      if (bm == nullptr) continue;
      for (int i = 0; i < bm->body().size(); i += std::max(1, bm->body().size() / 3)) {
        const Eigen::Vector3d p_B = bm->body().point(i), p_W = poses[b] * p_B;
        const Eigen::Matrix3Xd J = m.PointJacobian(q, poses, b, p_W);
        ASSERT_EQ(J.cols(), m.num_velocities());
        for (int k = 0; k < m.num_velocities(); ++k) {
          const double h = 1e-6;
          Eigen::VectorXd e = Eigen::VectorXd::Zero(m.num_velocities());
          e[k] = h;
          const Eigen::Vector3d plus = m.BodyPoses(m.Integrate(q, e))[b] * p_B;
          const Eigen::Vector3d minus = m.BodyPoses(m.Integrate(q, -e))[b] * p_B;
          EXPECT_TRUE(((plus - minus) / (2 * h) - J.col(k)).norm() <= 1e-5 * (1.0 + J.col(k).norm()))
              << "body " << b << " point " << i << " axis " << k << ": " << ((plus - minus) / (2 * h)).transpose()
              << " vs " << J.col(k).transpose();
        }
        ++checked_points;
      }
    }
  }
  EXPECT_GT(checked_points, 0);
  const Eigen::VectorXd q = Configurations(1).front();
  EXPECT_THROW(m.PointJacobian(q, m.BodyPoses(q), m.num_bodies(), Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(m.PointJacobian(q, {}, 0, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(m.Difference(q, Eigen::VectorXd::Zero(m.num_positions() + 1)), std::invalid_argument);
}

TEST_P(CostModelConformance, LargeClearanceMeansNoCost) {
  const model::CostModel& m = model();
  const double margin = 2.0 * std::sqrt(3.0) * m.resolution();
  for (const Eigen::VectorXd& q : Configurations(60)) {
    const deform::StateCost c = m.EvaluateState(q);
    if (c.feasible && m.Clearance(q) > margin) {
      EXPECT_EQ(c.cost, 0.0);
    }
    if (c.feasible && c.cost > 0.0) {
      EXPECT_LE(m.Clearance(q), margin);
    }
  }
}

TEST_P(CostModelConformance, RejectsConfigurationsOfTheWrongSize) {
  const model::CostModel& m = model();
  const Eigen::VectorXd bad = Eigen::VectorXd::Zero(m.num_positions() + 1);
  EXPECT_THROW(m.EvaluateState(bad), std::invalid_argument);
  EXPECT_THROW(m.BodyPoses(bad), std::invalid_argument);
  EXPECT_THROW(m.ComputeCostGradient(bad), std::invalid_argument);
  EXPECT_THROW(m.Clearance(bad), std::invalid_argument);
  EXPECT_THROW(m.ComputeContacts(bad), std::invalid_argument);
  EXPECT_THROW(m.DisplacementBound(bad, bad), std::invalid_argument);
  EXPECT_THROW(m.EvaluatePathCost({bad}, deform::PathCostVariant::kPerState), std::invalid_argument);
  const Eigen::VectorXd q = Configurations(1).front();
  EXPECT_THROW(m.Integrate(q, Eigen::VectorXd::Zero(m.num_velocities() + 1)), std::invalid_argument);
  EXPECT_THROW(m.body_model(m.num_bodies()), std::invalid_argument);
  EXPECT_THROW(m.body_model(-1), std::invalid_argument);
}

TEST_P(CostModelConformance, ConcurrentQueriesAgreeWithSerialOnes) {
  const model::CostModel& m = model();
  const std::vector<Eigen::VectorXd> qs = Configurations(40);
  std::vector<double> serial;
  for (const Eigen::VectorXd& q : qs) serial.push_back(m.StateCostOrInfinity(q) + m.ComputeCostGradient(q).sum());
  std::vector<double> a(qs.size()), b(qs.size());
  auto run = [&](std::vector<double>* out) {
    for (std::size_t i = 0; i < qs.size(); ++i) (*out)[i] = m.StateCostOrInfinity(qs[i]) + m.ComputeCostGradient(qs[i]).sum();
  };
  std::thread t1(run, &a), t2(run, &b);
  t1.join();
  t2.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

TEST_P(CostModelConformance, ObjectivesAreTheirFormulasAndInfiniteExactlyWhenInfeasible) {
  const StateCostModel& cost = *case_.cost;
  const ob::SpaceInformationPtr& si = case_.si;
  const DeformationIntegralObjective integral(si, cost);
  const DeformationWorkObjective work(si, cost);
  const WeightedDeformationObjective weighted(si, cost, 0.5, deform::PathCostVariant::kPerState);
  const WeightedDeformationObjective swept(si, cost, 0.5, deform::PathCostVariant::kSweptOnce);
  const WeightedDeformationObjective length_only(si, cost, 0.0);
  // Rigid bodies only (see GridEnsemble); a worst case over the grid's S and twice it.
  std::optional<LearnedDeformationObjective> learned;
  const std::optional<SensitivityEnsemble> ensemble = GridEnsemble(cost.model());
  if (ensemble) {
    SensitivityEnsemble two = *ensemble;
    two.replicas.resize(2, ensemble->replicas.cols());
    two.replicas << ensemble->replicas, 2.0 * ensemble->replicas;
    LearnedDeformationObjectiveParams params;
    params.risk = SensitivityRisk::kWorstCase;
    learned.emplace(si, cost, two, params);
  }
  const MotionSampler& sampler = integral.sampler();
  ob::ScopedState<> a(si), b(si);
  int finite = 0, infinite = 0;
  for (int trial = 0; trial < 40; ++trial) {
    sampler_->sampleUniform(a.get());
    sampler_->sampleUniformNear(b.get(), a.get(), 0.1 * si->getMaximumExtent());
    const bool a_ok = cost.Evaluate(a.get()).feasible;
    EXPECT_EQ(std::isinf(work.stateCost(a.get()).value()), !a_ok);
    EXPECT_EQ(std::isinf(weighted.stateCost(a.get()).value()), !a_ok);
    if (learned) {
      EXPECT_EQ(std::isinf(learned->stateCost(a.get()).value()), !a_ok);
    }
    if (!a_ok) continue;  // motions start in the tree: at a feasible state
    std::vector<double> c;
    for (const Eigen::VectorXd& q : sampler.Configurations(a.get(), b.get())) c.push_back(cost.model().StateCostOrInfinity(q));
    const bool feasible = std::none_of(c.begin(), c.end(), [](double x) { return std::isinf(x); });
    const double d = si->distance(a.get(), b.get());
    const std::size_t n = c.size() - 1;
    double trapezoid = 0.0, uphill = 0.0, per_state = 0.0;
    for (std::size_t k = 1; feasible && k <= n; ++k) {
      trapezoid += 0.5 * (c[k - 1] + c[k]) * d / static_cast<double>(n);
      uphill += std::max(c[k] - c[k - 1], 0.0);
      per_state += c[k];
    }
    const double tol = 1e-6;
    if (feasible) {
      ++finite;
      EXPECT_NEAR(integral.motionCost(a.get(), b.get()).value(), trapezoid, tol * (1.0 + trapezoid));
      EXPECT_NEAR(work.motionCost(a.get(), b.get()).value(), uphill + 1e-5 * d, tol * (1.0 + uphill));
      EXPECT_NEAR(weighted.motionCost(a.get(), b.get()).value(), 0.5 * d + 0.5 * per_state, tol * (1.0 + per_state));
      const double swept_cost = swept.motionCost(a.get(), b.get()).value();
      EXPECT_TRUE(std::isfinite(swept_cost));
      EXPECT_LE(swept_cost, 0.5 * d + 0.5 * per_state + tol * (1.0 + per_state));  // each cell at most once
      EXPECT_LE(weighted.motionCostHeuristic(a.get(), b.get()).value(), swept_cost + 1e-12);
      EXPECT_DOUBLE_EQ(length_only.motionCost(a.get(), b.get()).value(), d);
      if (learned) {  // the worst replica is the one at twice the grid's S: length + 2·p·D
        const double twice = 0.5 * d + 2.0 * (swept_cost - 0.5 * d);
        EXPECT_NEAR(learned->motionCost(a.get(), b.get()).value(), twice, tol * (1.0 + twice));
      }
      // The validator sees the same sub-states: it accepts exactly the motions that cost finitely.
      EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
    } else {
      ++infinite;
      EXPECT_TRUE(std::isinf(integral.motionCost(a.get(), b.get()).value()));
      EXPECT_TRUE(std::isinf(work.motionCost(a.get(), b.get()).value()));
      EXPECT_TRUE(std::isinf(weighted.motionCost(a.get(), b.get()).value()));
      EXPECT_TRUE(std::isinf(swept.motionCost(a.get(), b.get()).value()));
      if (learned) {
        EXPECT_TRUE(std::isinf(learned->motionCost(a.get(), b.get()).value()));
      }
      EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
    }
  }
  std::printf("[conformance] %s: %d finite and %d infinite motions%s\n", case_.name.c_str(), finite, infinite,
              learned ? " (with the learned objective)" : "");
  EXPECT_GT(finite, 0);
}

INSTANTIATE_TEST_SUITE_P(EveryCostModel, CostModelConformance, ::testing::Range(0, static_cast<int>(Cases().size())),
                         [](const ::testing::TestParamInfo<int>& param_info) {
                           return Cases()[static_cast<std::size_t>(param_info.param)].first;
                         });

}  // namespace
}  // namespace pliant::ompl_bridge
