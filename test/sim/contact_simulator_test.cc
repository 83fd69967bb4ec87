// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The contact simulator: a point pushed diagonally into a floor slides to the projection of
/// its target and ends out of material; a body pushed into a corner sticks; the resolver's fail
/// rule returns the last valid configuration; zero noise is deterministic; noisy particles are
/// identical for 1, 2 and 4 threads; the broad phase never changes a result; the §4.5 contact
/// controller slides with fewer micro-steps; an arm's link slides through the same seam; a
/// self-collision pair stops one link at another; bad inputs are rejected.
#include <pliant/sim/contact_simulator.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/model/articulated_cost_model.h>
#include <pliant/model/kinematic_tree.h>
#include <pliant/model/rigid_body_cost_model.h>
#include <pliant/sim/simulate_particles.h>

#include <support/expect_throws_message.h>
#include <support/test_robots.h>

namespace pliant::sim {
namespace {

constexpr double kWorldResolution = 0.1;

/// A 20³ grid of 0.1 m cells from the origin, rigid where `inside(cell centre)`.
std::shared_ptr<const grid::VoxelGrid<deform::DeformationVoxel>> World(
    const std::function<bool(const Eigen::Vector3d&)>& inside) {
  const grid::GridGeometry g(Eigen::Isometry3d::Identity(), kWorldResolution, grid::GridIndex(20, 20, 20));
  auto world = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(g, deform::DeformationVoxel::Empty());
  for (std::int64_t i = 0; i < g.num_cells(); ++i)
    if (inside(g.CellCenter(g.IndexOf(i)))) (*world)[i] = deform::DeformationVoxel::Rigid(1.0f, 1);
  return world;
}

/// A rigid body of points (each rigid) in `space` over `world`.
std::shared_ptr<const model::CostModel> Body(std::shared_ptr<const grid::VoxelGrid<deform::DeformationVoxel>> world,
                                             const std::vector<Eigen::Vector3d>& points, model::RigidBodySpace space,
                                             double plane_z = 0.0) {
  auto body = std::make_shared<const deform::PointBody>(
      points, std::vector<deform::DeformationVoxel>(points.size(), deform::DeformationVoxel::Rigid()));
  return std::make_shared<const model::RigidBodyCostModel>(
      std::make_shared<const deform::DeformationCostModel>(std::move(world), std::move(body)),
      model::RigidBodyPoseMap(space, plane_z));
}

/// kp = 1, v_max = 1 on every axis.
ContactSimulatorParams Params(int axes) {
  ContactSimulatorParams p;
  p.controller.kp = Eigen::VectorXd::Ones(axes);
  p.controller.ki = Eigen::VectorXd::Zero(axes);
  p.controller.kd = Eigen::VectorXd::Zero(axes);
  p.controller.velocity_limit = Eigen::VectorXd::Ones(axes);
  return p;
}

const auto kFloor = [](const Eigen::Vector3d& c) { return c.z() < 0.5; };  // surface at z = 0.5
const auto kCorner = [](const Eigen::Vector3d& c) { return c.x() < 0.5 || c.y() < 0.5 || c.z() < 0.5; };

/// A 3 x 3 x 3 peg, points 0.1 m apart around its origin.
std::vector<Eigen::Vector3d> Peg() {
  std::vector<Eigen::Vector3d> peg;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) peg.emplace_back(0.1 * i, 0.1 * j, 0.1 * k);
  return peg;
}

double Sdf(const ContactSimulator& sim, const Eigen::Vector3d& p) { return sim.normals().sdf().Value(p); }

TEST(ContactSimulator, APointPushedDiagonallyIntoAFloorSlidesToTheTargetsProjection) {
  const ContactSimulator sim(Body(World(kFloor), {Eigen::Vector3d::Zero()}, model::RigidBodySpace::kTranslation3),
                             nullptr, Params(3));
  const Eigen::Vector3d start(0.5, 0.5, 0.8), target(1.2, 0.9, 0.2);
  const SimulationResult r = sim.Simulate(start, target, {}, nullptr);
  EXPECT_TRUE(r.contact);
  EXPECT_FALSE(r.reached);
  EXPECT_TRUE(r.stuck) << "pressing into the floor at the projection is a stall";
  EXPECT_NEAR(r.q.x(), 1.2, 1e-3);
  EXPECT_NEAR(r.q.y(), 0.9, 1e-3);
  EXPECT_NEAR(r.q.z(), 0.5, 0.125 * kWorldResolution) << "on the surface, within a micro-step";
  EXPECT_GE(Sdf(sim, r.q), -0.001 * kWorldResolution) << "no penetration beyond the tolerance";
  EXPECT_EQ(r.resolver_failures, 0);
  EXPECT_EQ(r.stop, SimulationStop::kDuration);
}

TEST(ContactSimulator, EveryRecordedConfigurationIsOutOfMaterial) {
  ContactSimulatorParams p = Params(3);
  p.record_trajectory = true;
  const ContactSimulator sim(Body(World(kFloor), {Eigen::Vector3d::Zero()}, model::RigidBodySpace::kTranslation3),
                             nullptr, p);
  const SimulationResult r = sim.Simulate(Eigen::Vector3d(0.5, 0.5, 0.8), Eigen::Vector3d(1.5, 1.0, 0.0), {}, nullptr);
  ASSERT_EQ(static_cast<int>(r.trajectory.size()), r.control_steps + 1);
  EXPECT_EQ(r.trajectory.front(), Eigen::VectorXd(Eigen::Vector3d(0.5, 0.5, 0.8)));
  EXPECT_EQ(r.trajectory.back(), r.q);
  for (const Eigen::VectorXd& q : r.trajectory) EXPECT_GE(Sdf(sim, q), -0.001 * kWorldResolution) << q.transpose();
}

TEST(ContactSimulator, AFreeMotionReachesItsTargetAndStopsAtTheShortcut) {
  const ContactSimulator sim(Body(World(kFloor), {Eigen::Vector3d::Zero()}, model::RigidBodySpace::kTranslation3),
                             nullptr, Params(3));
  const SimulationResult r = sim.Simulate(Eigen::Vector3d(0.5, 0.5, 0.8), Eigen::Vector3d(1.5, 1.2, 1.4), {}, nullptr);
  EXPECT_FALSE(r.contact);
  EXPECT_TRUE(r.reached);
  EXPECT_FALSE(r.stuck);
  EXPECT_EQ(r.stop, SimulationStop::kShortcut);
  EXPECT_LE((r.q - Eigen::Vector3d(1.5, 1.2, 1.4)).norm(), kWorldResolution);  // shortcut: half of two cells
  EXPECT_LT(r.control_steps, 100);
}

// An SE(3) peg (3×3×3 points, 0.1 m apart) pushed into the corner of a floor and two walls.
TEST(ContactSimulator, APegPushedIntoACornerSticksOutOfMaterial) {
  const std::vector<Eigen::Vector3d> peg = Peg();
  auto robot = Body(World(kCorner), peg, model::RigidBodySpace::kSE3);
  ContactSimulatorParams p = Params(6);
  const ContactSimulator sim(robot, nullptr, p);
  Eigen::VectorXd start(7), target(7);
  start << 1.2, 1.3, 1.1, 0, 0, 0, 1;
  target << 0.3, 0.3, 0.3, 0, 0, 0, 1;
  const SimulationResult r = sim.Simulate(start, target, {}, nullptr);
  EXPECT_TRUE(r.contact);
  EXPECT_TRUE(r.stuck);
  EXPECT_FALSE(r.reached);
  // Pressed into the corner: the peg rests against the three surfaces, within the rounding of
  // a concave corner by the trilinear SDF (its zero level cuts the corner by up to ~1/3 cell).
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(r.q[axis], 0.6, 0.4 * kWorldResolution) << "axis " << axis;
  const Eigen::Isometry3d X = robot->BodyPoses(r.q)[0];
  for (const Eigen::Vector3d& p_B : peg) EXPECT_GE(Sdf(sim, X * p_B), -0.001 * kWorldResolution);
}

// Normals that point into the floor (a mesh of its top face wound inward) make every resolve
// fail: the robot stays at its last configuration out of material.
TEST(ContactSimulator, AFailedResolveReturnsTheLastValidConfiguration) {
  auto robot = Body(World(kFloor), {Eigen::Vector3d::Zero()}, model::RigidBodySpace::kTranslation3);
  auto normals = std::make_shared<SurfaceNormalGrid>(robot->environment_model().sdf_ptr());
  model::TriangleMesh inward;
  inward.vertices = {{0, 0, 0.5}, {2, 0, 0.5}, {2, 2, 0.5}, {0, 2, 0.5}};
  inward.triangles = {{0, 2, 1}, {0, 3, 2}};  // clockwise seen from above: normal −z
  normals->AddTriangles(inward);
  const Eigen::Vector3d start(1.0, 1.0, 0.8), target(1.0, 1.0, 0.0);
  {
    const ContactSimulator sim(robot, normals, Params(3));
    const SimulationResult r = sim.Simulate(start, target, {}, nullptr);
    EXPECT_EQ(r.stop, SimulationStop::kResolveFailed);
    EXPECT_EQ(r.resolver_failures, 1);
    EXPECT_TRUE(r.stuck);
    EXPECT_GE(Sdf(sim, r.q), -0.001 * kWorldResolution);
    EXPECT_LE(r.q.z(), 0.5 + 0.125 * kWorldResolution + 1e-9) << "the micro-step before the contact";
    EXPECT_GE(r.resolver_iterations, sim.params().max_resolver_iterations);
  }
  {
    ContactSimulatorParams p = Params(3);
    p.stop_on_resolve_failure = false;
    const ContactSimulator sim(robot, normals, p);
    const SimulationResult r = sim.Simulate(start, target, {}, nullptr);
    EXPECT_EQ(r.stop, SimulationStop::kDuration);
    EXPECT_GT(r.resolver_failures, 1);
    EXPECT_GE(Sdf(sim, r.q), -0.001 * kWorldResolution);
  }
}

TEST(ContactSimulator, ForbiddenContactsEndTheMotionBeforeTheContact) {
  ContactSimulatorParams p = Params(3);
  p.allow_contacts = false;
  const ContactSimulator sim(Body(World(kFloor), {Eigen::Vector3d::Zero()}, model::RigidBodySpace::kTranslation3),
                             nullptr, p);
  const SimulationResult r = sim.Simulate(Eigen::Vector3d(0.5, 0.5, 0.8), Eigen::Vector3d(1.2, 0.9, 0.2), {}, nullptr);
  EXPECT_EQ(r.stop, SimulationStop::kContactForbidden);
  EXPECT_TRUE(r.contact);
  EXPECT_EQ(r.resolver_iterations, 0);
  EXPECT_GE(Sdf(sim, r.q), -0.001 * kWorldResolution);
}

// An L-shaped SE(2) body in a room, with noise on every axis.
struct NoisyRoom {
  NoisyRoom() {
    std::vector<Eigen::Vector3d> l;
    for (int i = 0; i < 4; ++i) l.emplace_back(0.1 * i, 0.0, 0.05);
    for (int j = 1; j < 3; ++j) l.emplace_back(0.0, 0.1 * j, 0.05);
    const auto room = [](const Eigen::Vector3d& c) { return c.x() < 0.3 || c.y() < 0.3 || c.x() > 1.7; };
    robot = Body(World(room), l, model::RigidBodySpace::kSE2, 1.0);
    start = Eigen::Vector3d(1.0, 1.0, 0.0);
    target = Eigen::Vector3d(0.2, 0.5, 1.0);  // into the left wall, turning
    noise.assign(3, AdditiveNoise{0.5, 0.2});
  }
  std::shared_ptr<const model::CostModel> robot;
  Eigen::VectorXd start, target;
  AxisNoise noise;
};

TEST(ContactSimulator, ZeroNoiseIsDeterministicAndDrawsNothing) {
  NoisyRoom room;
  const ContactSimulator sim(room.robot, nullptr, Params(3));
  const SimulationResult a = sim.Simulate(room.start, room.target, {}, nullptr);
  core::Rng rng(5);
  const SimulationResult b = sim.Simulate(room.start, room.target, AxisNoise(3, NoActuationNoise{}), &rng);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.micro_steps, b.micro_steps);
  EXPECT_EQ(a.resolver_iterations, b.resolver_iterations);
  core::Rng fresh(5);
  EXPECT_EQ(rng.NextSeed(), fresh.NextSeed()) << "a noise-free run consumed random numbers";
  EXPECT_TRUE(a.contact);
}

TEST(ContactSimulator, NoisyParticlesAreIdenticalForOneTwoAndFourThreads) {
  NoisyRoom room;
  const ContactSimulator sim(room.robot, nullptr, Params(3));
  const auto one = SimulateParticles(sim, {room.start}, room.target, 24, room.noise, 77, 1);
  for (int threads : {2, 4}) {
    const auto many = SimulateParticles(sim, {room.start}, room.target, 24, room.noise, 77, threads);
    ASSERT_EQ(many.size(), one.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      EXPECT_EQ(many[i].q, one[i].q) << "particle " << i << ", " << threads << " threads";
      EXPECT_EQ(many[i].contact, one[i].contact);
      EXPECT_EQ(many[i].micro_steps, one[i].micro_steps);
    }
  }
  // The noise spreads the particles, and another seed gives other outcomes.
  double spread = 0.0;
  for (const SimulationResult& r : one) spread = std::max(spread, (r.q - one[0].q).norm());
  EXPECT_GT(spread, 0.01);
  const auto other = SimulateParticles(sim, {room.start}, room.target, 24, room.noise, 78, 2);
  EXPECT_NE(other[0].q, one[0].q);
  for (const SimulationResult& r : one) EXPECT_GE(room.robot->Clearance(r.q), -0.001 * kWorldResolution - 1e-9);
}

// A fast push deep into a floor (5 cells of into-surface motion per control step): the §4.5
// controller removes the into-surface motion beyond one cell from the command itself, so the
// robot needs fewer micro-steps and resolver iterations and still slides to the same place.
// The broad phase skips only points that cannot touch material: every result is the same, bit
// for bit, with it off (noisy SE(2) particles into a wall, and the peg into its corner).
TEST(ContactSimulator, TheBroadPhaseNeverChangesAResult) {
  NoisyRoom room;
  ContactSimulatorParams p = Params(3);
  const ContactSimulator fast(room.robot, nullptr, p);
  p.broad_phase = false;
  const ContactSimulator slow(room.robot, nullptr, p);
  const auto a = SimulateParticles(fast, {room.start}, room.target, 12, room.noise, 5, 2);
  const auto b = SimulateParticles(slow, {room.start}, room.target, 12, room.noise, 5, 2);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].q, b[i].q) << "particle " << i;
    EXPECT_EQ(a[i].resolver_iterations, b[i].resolver_iterations) << "particle " << i;
  }
  const std::vector<Eigen::Vector3d> peg = Peg();
  auto robot = Body(World(kCorner), peg, model::RigidBodySpace::kSE3);
  Eigen::VectorXd start(7), target(7);
  start << 1.2, 1.3, 1.1, 0, 0, 0, 1;
  target << 0.3, 0.3, 0.3, 0, 0, 0, 1;
  ContactSimulatorParams q = Params(6);
  const SimulationResult with = ContactSimulator(robot, nullptr, q).Simulate(start, target, {}, nullptr);
  q.broad_phase = false;
  const SimulationResult without = ContactSimulator(robot, nullptr, q).Simulate(start, target, {}, nullptr);
  EXPECT_EQ(with.q, without.q);
  EXPECT_EQ(with.micro_steps, without.micro_steps);
}

TEST(ContactSimulator, TheContactControllerSlidesWithFewerMicroSteps) {
  auto robot = Body(World(kFloor), {Eigen::Vector3d::Zero()}, model::RigidBodySpace::kTranslation3);
  const Eigen::Vector3d start(0.5, 0.5, 0.8), target(1.4, 1.2, -5.0);
  ContactSimulatorParams p = Params(3);
  p.controller.velocity_limit = Eigen::Vector3d::Constant(5.0);
  const SimulationResult plain = ContactSimulator(robot, nullptr, p).Simulate(start, target, {}, nullptr);
  p.contact_controller = true;
  const ContactSimulator sim(robot, nullptr, p);
  const SimulationResult adjusted = sim.Simulate(start, target, {}, nullptr);
  for (const SimulationResult* r : {&plain, &adjusted}) {
    EXPECT_NEAR(r->q.x(), 1.4, 1e-3);
    EXPECT_NEAR(r->q.y(), 1.2, 1e-3);
    EXPECT_NEAR(r->q.z(), 0.5, 0.125 * kWorldResolution);
    EXPECT_GE(Sdf(sim, r->q), -0.001 * kWorldResolution);
  }
  EXPECT_LT(adjusted.micro_steps, plain.micro_steps);
  EXPECT_LT(adjusted.resolver_iterations, plain.resolver_iterations);
  std::printf("[contact controller] micro-steps %d -> %d, resolver iterations %d -> %d\n", plain.micro_steps,
              adjusted.micro_steps, plain.resolver_iterations, adjusted.resolver_iterations);
}

// A two-link planar arm (revolute about z at the origin and at 0.5 m) with a point at the
// second link's tip; a wall at x >= 1.3 stops the tip, and the arm slides the tip along it.
TEST(ContactSimulator, AnArmsTipSlidesAlongAWallThroughTheSameSeam) {
  model::KinematicTreeBuilder builder("two_link");
  for (const char* link : {"base", "l1", "l2"}) builder.AddLink(link);
  builder.AddJoint(test::MakeJoint("j1", model::JointType::kRevolute, "base", "l1",
                                   Eigen::Isometry3d(Eigen::Translation3d(1.0, 0.5, 1.0)), Eigen::Vector3d::UnitZ(),
                                   -3.0, 3.0));
  builder.AddJoint(test::MakeJoint("j2", model::JointType::kRevolute, "l1", "l2",
                                   Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.5, 0.0)), Eigen::Vector3d::UnitZ(),
                                   -3.0, 3.0));
  const auto tree = std::make_shared<const model::KinematicTree>(builder.Build());
  const int l2 = tree->LinkIndex("l2");
  std::vector<std::shared_ptr<const deform::PointBody>> bodies(static_cast<std::size_t>(tree->num_links()));
  bodies[static_cast<std::size_t>(l2)] = std::make_shared<const deform::PointBody>(
      std::vector<Eigen::Vector3d>{Eigen::Vector3d(0.0, 0.5, 0.0)},
      std::vector<deform::DeformationVoxel>{deform::DeformationVoxel::Rigid()});
  auto robot = std::make_shared<const model::ArticulatedCostModel>(
      tree, model::ArticulatedPointBody(*tree, bodies), World([](const Eigen::Vector3d& c) { return c.x() > 1.3; }));
  const ContactSimulator sim(robot, nullptr, Params(2));
  // Start: both links along +y, the tip at (1, 1.5); the target puts the tip deep in the wall.
  const SimulationResult r = sim.Simulate(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-1.2, 0.6), {}, nullptr);
  const Eigen::Vector3d tip = robot->BodyPoses(r.q)[l2] * Eigen::Vector3d(0.0, 0.5, 0.0);
  EXPECT_TRUE(r.contact);
  EXPECT_NEAR(tip.x(), 1.3, 0.125 * kWorldResolution + 1e-3) << "the tip rests on the wall";
  EXPECT_GE(Sdf(sim, tip), -0.001 * kWorldResolution);
}

// A fixed rod on the base (x = 1.3, y from 0.4 to 0.8) and a link rod swinging about z at
// (1, 0.5, 1): turning the link by -pi/2 sweeps it through the base rod.
struct SwingingRod {
  std::shared_ptr<const model::ArticulatedCostModel> robot;
  int link = 0;
};
SwingingRod MakeSwingingRod() {
  model::KinematicTreeBuilder builder("swing");
  for (const char* link : {"base", "rod"}) builder.AddLink(link);
  builder.AddJoint(test::MakeJoint("j", model::JointType::kRevolute, "base", "rod",
                                   Eigen::Isometry3d(Eigen::Translation3d(1.0, 0.5, 1.0)), Eigen::Vector3d::UnitZ(),
                                   -3.0, 3.0));
  const auto tree = std::make_shared<const model::KinematicTree>(builder.Build());
  std::vector<Eigen::Vector3d> base, rod;
  for (int k = 0; k <= 4; ++k) base.emplace_back(1.3, 0.4 + 0.1 * k, 1.0);
  for (int k = 1; k <= 5; ++k) rod.emplace_back(0.0, 0.1 * k, 0.0);
  const auto rigid = [](const std::vector<Eigen::Vector3d>& points) {
    return std::make_shared<const deform::PointBody>(
        points, std::vector<deform::DeformationVoxel>(points.size(), deform::DeformationVoxel::Rigid()));
  };
  SwingingRod out;
  out.link = tree->LinkIndex("rod");
  std::vector<std::shared_ptr<const deform::PointBody>> bodies(2);
  bodies[static_cast<std::size_t>(tree->LinkIndex("base"))] = rigid(base);
  bodies[static_cast<std::size_t>(out.link)] = rigid(rod);
  out.robot = std::make_shared<const model::ArticulatedCostModel>(tree, model::ArticulatedPointBody(*tree, bodies),
                                                                  World([](const Eigen::Vector3d&) { return false; }));
  return out;
}

// The smallest distance between a point of the rod and a point of the base at q.
double RodGap(const SwingingRod& arm, const Eigen::VectorXd& q) {
  const std::vector<Eigen::Isometry3d> poses = arm.robot->BodyPoses(q);
  const deform::PointBody &rod = arm.robot->body_model(arm.link)->body(), &base = arm.robot->body_model(0)->body();
  double gap = std::numeric_limits<double>::infinity();
  for (int i = 0; i < rod.size(); ++i)
    for (int j = 0; j < base.size(); ++j)
      gap = std::min(gap, (poses[static_cast<std::size_t>(arm.link)] * rod.point(i) - poses[0] * base.point(j)).norm());
  return gap;
}

TEST(ContactSimulator, SelfCollisionPairsStopALinkAtAnother) {
  const SwingingRod arm = MakeSwingingRod();
  const Eigen::VectorXd start = Eigen::VectorXd::Zero(1), target = Eigen::VectorXd::Constant(1, -1.5);
  // Without the pair the rod swings through the base's rod.
  const SimulationResult through = ContactSimulator(arm.robot, nullptr, Params(1)).Simulate(start, target, {}, nullptr);
  EXPECT_TRUE(through.reached);
  EXPECT_FALSE(through.contact);

  ContactSimulatorParams params = Params(1);
  params.self_collision_pairs = {{0, arm.link}};
  params.record_trajectory = true;
  const ContactSimulator sim(arm.robot, nullptr, params);
  const SimulationResult r = sim.Simulate(start, target, {}, nullptr);
  EXPECT_TRUE(r.contact);
  EXPECT_FALSE(r.reached);
  EXPECT_TRUE(r.stuck) << "a rod pushed into a rod has nowhere to slide";
  // Points stay about half a cell (the field's zero level) from the other body's points.
  for (const Eigen::VectorXd& q : r.trajectory) EXPECT_GT(RodGap(arm, q), 0.4 * kWorldResolution) << q.transpose();
  EXPECT_LT(RodGap(arm, r.q), 0.8 * kWorldResolution) << "it ends against the base's rod";
  EXPECT_FALSE(sim.IsFree(target));
  EXPECT_TRUE(sim.IsFree(start));
  // The self-collision broad phase (cached bounds in the other body's field) changes nothing.
  params.broad_phase = false;
  const SimulationResult exhaustive = ContactSimulator(arm.robot, nullptr, params).Simulate(start, target, {}, nullptr);
  EXPECT_EQ(exhaustive.q, r.q);
  EXPECT_EQ(exhaustive.resolver_iterations, r.resolver_iterations);
  PLIANT_EXPECT_THROWS_MESSAGE(sim.Simulate(target, start, {}, nullptr), std::invalid_argument, "m deep in body");
}

TEST(ContactSimulator, RejectsBadSelfCollisionPairs) {
  const SwingingRod arm = MakeSwingingRod();
  for (const std::pair<int, int>& pair :
       {std::pair<int, int>{0, 0}, std::pair<int, int>{0, 2}, std::pair<int, int>{-1, 1}}) {
    ContactSimulatorParams params = Params(1);
    params.self_collision_pairs = {pair};
    PLIANT_EXPECT_THROWS_MESSAGE(ContactSimulator(arm.robot, nullptr, params), std::invalid_argument,
                                 "is not a pair of two bodies");
  }
}

TEST(ContactSimulator, RejectsBadInputs) {
  auto robot = Body(World(kFloor), {Eigen::Vector3d::Zero()}, model::RigidBodySpace::kTranslation3);
  const ContactSimulator sim(robot, nullptr, Params(3));
  const Eigen::Vector3d start(0.5, 0.5, 0.8);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PLIANT_EXPECT_THROWS_MESSAGE(sim.Simulate(start, Eigen::Vector3d(nan, 0, 0), {}, nullptr), std::invalid_argument,
                               "target must have 3 finite");
  PLIANT_EXPECT_THROWS_MESSAGE(sim.Simulate(Eigen::Vector3d(0.5, 0.5, 0.3), start, {}, nullptr), std::invalid_argument,
                               "start configuration is in contact");
  PLIANT_EXPECT_THROWS_MESSAGE(sim.Simulate(Eigen::Vector3d(0.5, 0.5, 2.5), start, {}, nullptr), std::invalid_argument,
                               "outside the grid");
  PLIANT_EXPECT_THROWS_MESSAGE(sim.Simulate(start, start, AxisNoise(2, NoActuationNoise{}), nullptr),
                               std::invalid_argument, "noise has 2 axes, the robot 3");
  PLIANT_EXPECT_THROWS_MESSAGE(sim.Simulate(start, start, AxisNoise(3, AdditiveNoise{0.5, 0.1}), nullptr),
                               std::invalid_argument, "needs a random generator");
  PLIANT_EXPECT_THROWS_MESSAGE(SimulateParticles(sim, {start, start}, start, 3, {}, 1, 2), std::invalid_argument,
                               "2 starts for 3 particles");
  ContactSimulatorParams p = Params(3);
  p.duration = -1.0;
  PLIANT_EXPECT_THROWS_MESSAGE(ContactSimulator(robot, nullptr, p), std::invalid_argument, "duration");
  p = Params(3);
  p.micro_step_cells = 2.0;
  PLIANT_EXPECT_THROWS_MESSAGE(ContactSimulator(robot, nullptr, p), std::invalid_argument, "micro_step_cells");
  p = Params(3);
  p.reached_distance = nan;
  PLIANT_EXPECT_THROWS_MESSAGE(ContactSimulator(robot, nullptr, p), std::invalid_argument, "reached_distance");
  PLIANT_EXPECT_THROWS_MESSAGE(ContactSimulator(robot, nullptr, Params(2)), std::invalid_argument,
                               "controller has 2 axes, the robot 3");
  const grid::GridGeometry other(Eigen::Isometry3d::Identity(), kWorldResolution, grid::GridIndex(10, 10, 10));
  auto other_sdf = std::make_shared<const grid::SignedDistanceField>(
      grid::BuildSignedDistanceField(grid::VoxelGrid<std::uint8_t>(other, 0), [](std::uint8_t v) { return v != 0; }));
  PLIANT_EXPECT_THROWS_MESSAGE(ContactSimulator(robot, std::make_shared<const SurfaceNormalGrid>(other_sdf), Params(3)),
                               std::invalid_argument, "another grid");
}

}  // namespace
}  // namespace pliant::sim
