// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The fast kinematic contact simulator (sim::ContactSimulator, Phillips-Grafflin 2017 App. B)
/// measured side by side in one run (docs/benchmarks.md, "Contact simulator"):
///
///  1. single-particle simulations per second of one noise-free 10 s command through contact,
///     for the L-robot in se2_maze, the peg in peg_in_hole and the Panda with its peg in
///     panda_peg_in_hole (self-collision on; skipped without the shared data);
///  2. the wall-clock speed-up of SimulateParticles on 2 threads over 1, with 24 and 100 noisy
///     particles (interleaved 1/2-thread pairs, median and quartiles of the pair ratios);
///  3. against Bullet 3.24 (libbullet-dev) stepping the same peg as a frictionless rigid box with
///     the same PID velocity commands into the same hole, for the same simulated time: the ratio
///     of simulations per second, and how far apart the final poses end (so the speed is not
///     bought with nonsense). The Bullet peg is the box the peg's points span (0.375 x 0.375 x
///     0.875): points have no size, so that box has the clearance the points have in the hole.
///
/// A plain executable: `build/sim_benchmark [--pairs N] [--commands N]`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include <pliant/app/simulation_problem.h>
#include <pliant/io/scenario.h>
#include <pliant/sim/pid_controller.h>
#include <pliant/sim/simulate_particles.h>

namespace pliant::bench {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

struct Quartiles {
  double q1, median, q3;
};
Quartiles QuartilesOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto at = [&](double f) {
    const double x = f * static_cast<double>(v.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(x));
    const double t = x - static_cast<double>(i);
    return i + 1 < v.size() ? (1 - t) * v[i] + t * v[i + 1] : v[i];
  };
  return {at(0.25), at(0.5), at(0.75)};
}

std::string Format(const Eigen::Vector3d& v) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return buffer;
}

app::SimulationProblem Load(const std::string& file) {
  return app::MakeSimulationProblem(io::LoadScenario(std::string(PLIANT_SOURCE_DATA_DIR) + "/scenarios/" + file));
}

// Simulations per second of `command` repeated for at least `seconds` of wall time.
template <typename Command>
double Rate(Command&& command, double seconds) {
  int n = 0;
  const auto t0 = Clock::now();
  double elapsed = 0.0;
  do {
    command();
    ++n;
    elapsed = Seconds(t0, Clock::now());
  } while (elapsed < seconds);
  return n / elapsed;
}

// ------------------------------------------------------------------------------ Bullet peg

/// An axis-aligned static box.
struct StaticBox {
  Eigen::Vector3d lo, hi;
};

/// peg_in_hole as Bullet's best case: the 2-unit border, the block around the hole and the
/// hole's floor as 11 analytic boxes.
std::vector<StaticBox> AnalyticBoxes() {
  return {{{-2, -2, -2}, {0, 12, 12}}, {{10, -2, -2}, {12, 12, 12}},  {{0, -2, -2}, {10, 0, 12}},
          {{0, 10, -2}, {10, 12, 12}}, {{0, 0, -2}, {10, 10, 0}},     {{0, 0, 10}, {10, 10, 12}},
          {{0, 0, 0}, {2, 10, 3}},     {{2.5, 0, 0}, {10, 10, 3}},    {{2, 0, 0}, {2.5, 2, 3}},
          {{2, 2.5, 0}, {2.5, 10, 3}}, {{2, 2, 0}, {2.5, 2.5, 0.125}}};
}

/// The same scene as our simulator reads it: one box per material cell of the grid that has a
/// free face neighbour (the cells a point can touch).
std::vector<StaticBox> SurfaceVoxelBoxes(const grid::VoxelGrid<deform::DeformationVoxel>& environment) {
  const grid::GridGeometry& g = environment.geometry();
  std::vector<StaticBox> boxes;
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * g.resolution());
  for (std::int64_t linear = 0; linear < g.num_cells(); ++linear) {
    if (!environment[linear].is_material()) continue;
    const grid::GridIndex c = g.IndexOf(linear);
    bool surface = false;
    for (int axis = 0; axis < 3 && !surface; ++axis)
      for (int side : {-1, 1}) {
        grid::GridIndex n = c;
        n[axis] += side;
        if (g.Contains(n) && !environment[g.LinearIndex(n)].is_material()) surface = true;
      }
    if (!surface) continue;
    const Eigen::Vector3d centre = g.CellCenter(c);
    boxes.push_back({centre - half, centre + half});
  }
  return boxes;
}

/// Static boxes (one compound shape) and the peg as a dynamic frictionless box driven by
/// velocity commands.
class BulletPeg {
 public:
  BulletPeg(const Eigen::Vector3d& peg_half, const std::vector<StaticBox>& boxes) {
    world_ = std::make_unique<btDiscreteDynamicsWorld>(&dispatcher_, &broadphase_, &solver_, &configuration_);
    world_->setGravity(btVector3(0, 0, 0));
    compound_ = std::make_unique<btCompoundShape>(true, static_cast<int>(boxes.size()));
    for (const StaticBox& b : boxes) {
      const Eigen::Vector3d half = 0.5 * (b.hi - b.lo), c = 0.5 * (b.hi + b.lo);
      shapes_.push_back(std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), half.z())));
      compound_->addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(c.x(), c.y(), c.z())),
                               shapes_.back().get());
    }
    scene_ = std::make_unique<btRigidBody>(0.0, nullptr, compound_.get());
    scene_->setFriction(0.0);
    world_->addRigidBody(scene_.get());
    peg_shape_ = std::make_unique<btBoxShape>(btVector3(peg_half.x(), peg_half.y(), peg_half.z()));
    btVector3 inertia(0, 0, 0);
    peg_shape_->calculateLocalInertia(1.0, inertia);
    peg_ = std::make_unique<btRigidBody>(1.0, nullptr, peg_shape_.get(), inertia);
    peg_->setFriction(0.0);
    peg_->setRestitution(0.0);
    peg_->setActivationState(DISABLE_DEACTIVATION);
    peg_->setDamping(0.0, 0.0);
    world_->addRigidBody(peg_.get());
  }

  /// Places the peg's centre at c, identity orientation, at rest.
  void Reset(const Eigen::Vector3d& c) {
    peg_->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(c.x(), c.y(), c.z())));
    peg_->setLinearVelocity(btVector3(0, 0, 0));
    peg_->setAngularVelocity(btVector3(0, 0, 0));
    peg_->clearForces();
  }
  /// Commands world-frame linear and angular velocities for dt seconds in `substeps` steps.
  void Step(const Eigen::Vector3d& v, const Eigen::Vector3d& w, double dt, int substeps) {
    peg_->setLinearVelocity(btVector3(v.x(), v.y(), v.z()));
    peg_->setAngularVelocity(btVector3(w.x(), w.y(), w.z()));
    world_->stepSimulation(dt, substeps, dt / substeps);
  }
  Eigen::Isometry3d Pose() const {
    const btTransform& t = peg_->getWorldTransform();
    const btQuaternion r = t.getRotation();
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond(r.w(), r.x(), r.y(), r.z()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
    return X;
  }

 private:
  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_{&configuration_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::unique_ptr<btCompoundShape> compound_;
  std::unique_ptr<btRigidBody> scene_;
  std::unique_ptr<btCollisionShape> peg_shape_;
  std::unique_ptr<btRigidBody> peg_;
};

/// Runs our PID (the same gains and limits) on the Bullet peg for `duration` seconds.
Eigen::Isometry3d SimulateBullet(BulletPeg* peg, const sim::PidParams& pid_params, const Eigen::Isometry3d& X_start,
                                 const Eigen::Isometry3d& X_target, double frequency, double duration, int substeps) {
  peg->Reset(X_start.translation());
  sim::PidController pid(pid_params);
  const double dt = 1.0 / frequency;
  const int steps = std::max(1, static_cast<int>(std::floor(duration * frequency)));
  for (int s = 0; s < steps; ++s) {
    const Eigen::Isometry3d X = peg->Pose();
    Eigen::VectorXd error(6);
    error.head<3>() = X_target.translation() - X.translation();
    const Eigen::AngleAxisd r(Eigen::Matrix3d(X_target.linear() * X.linear().transpose()));
    error.tail<3>() = r.angle() * r.axis();
    const Eigen::VectorXd u = pid.Control(error, dt);
    peg->Step(u.head<3>(), u.tail<3>(), dt, substeps);
  }
  return peg->Pose();
}

}  // namespace
}  // namespace pliant::bench

int main(int argc, char** argv) {
  using namespace pliant;
  using namespace pliant::bench;
  int pairs = 15, commands = 40, substeps = 10;
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--pairs" && i + 1 < argc)
      pairs = std::atoi(argv[++i]);
    else if (a == "--commands" && i + 1 < argc)
      commands = std::atoi(argv[++i]);
    else if (a == "--substeps" && i + 1 < argc)
      substeps = std::atoi(argv[++i]);
    else if (a == "--verbose")
      verbose = true;
    else {
      std::printf("usage: sim_benchmark [--pairs N] [--commands N] [--substeps N] [--verbose]\n");
      return a == "--help" ? 0 : 1;
    }
  }
  const app::SimulationProblem maze = Load("se2_maze.cfg");
  const app::SimulationProblem peg = Load("peg_in_hole.cfg");
  sim::ContactSimulatorParams full = peg.simulator->params();
  full.shortcut_distance = 0.0;  // the whole 10 s, as Bullet simulates it
  const sim::ContactSimulator peg_sim(peg.robot, peg.simulator->normals_ptr(), full);
  sim::ContactSimulatorParams maze_full = maze.simulator->params();
  maze_full.shortcut_distance = 0.0;
  const sim::ContactSimulator maze_sim(maze.robot, maze.simulator->normals_ptr(), maze_full);

  // 1. One command through contact.
  const Eigen::Vector3d maze_from(7.75, 7.75, 0.0), maze_to(5.0, 8.0, 0.3);  // into the wall at x = 7
  Eigen::VectorXd peg_from = peg.goal;
  peg_from.head<3>() = Eigen::Vector3d(3.4375, 3.0625, 4.5625);  // above the block, off the hole
  const sim::SimulationResult maze_r = maze_sim.Simulate(maze_from, maze_to, {}, nullptr);
  const sim::SimulationResult peg_r = peg_sim.Simulate(peg_from, peg.goal, {}, nullptr);
  std::printf("1. one noise-free 10 s command through contact (single thread)\n");
  std::printf("   %-28s %10s %8s %8s %10s %10s\n", "robot", "sims/s", "contact", "stuck", "micro", "resolver");
  const double maze_rate = Rate([&] { (void)maze_sim.Simulate(maze_from, maze_to, {}, nullptr); }, 2.0);
  const double peg_rate = Rate([&] { (void)peg_sim.Simulate(peg_from, peg.goal, {}, nullptr); }, 2.0);
  std::printf("   %-28s %10.0f %8d %8d %10d %10d\n", "se2_maze L (896 points)", maze_rate, maze_r.contact, maze_r.stuck,
              maze_r.micro_steps, maze_r.resolver_iterations);
  std::printf("   %-28s %10.0f %8d %8d %10d %10d\n", "peg_in_hole peg (128 points)", peg_rate, peg_r.contact,
              peg_r.stuck, peg_r.micro_steps, peg_r.resolver_iterations);
  const std::string panda_file = std::string(PLIANT_SOURCE_DATA_DIR) + "/scenarios/panda_peg_in_hole.cfg";
  if (std::ifstream(std::string(PLIANT_SHARED_DATA_DIR) +
                    "/example-robot-data/robots/panda_description/urdf/panda.urdf")) {
    const app::SimulationProblem panda =
        app::LoadSimulationProblem(panda_file, {"pliant.robot:data_dir=" + std::string(PLIANT_SHARED_DATA_DIR)});
    sim::ContactSimulatorParams panda_full = panda.simulator->params();
    panda_full.shortcut_distance = 0.0;
    for (const bool self : {true, false}) {
      sim::ContactSimulatorParams params = panda_full;
      if (!self) params.self_collision_pairs.clear();
      const sim::ContactSimulator panda_sim(panda.robot, panda.simulator->normals_ptr(), params);
      const sim::SimulationResult r = panda_sim.Simulate(panda.start, panda.goal, {}, nullptr);
      const double rate = Rate([&] { (void)panda_sim.Simulate(panda.start, panda.goal, {}, nullptr); }, 2.0);
      int points = 0;
      for (int b = 0; b < panda.robot->num_bodies(); ++b)
        if (const deform::DeformationCostModel* m = panda.robot->body_model(b)) points += m->body().size();
      char label[64];
      std::snprintf(label, sizeof(label), "Panda + peg (%d points)%s", points, self ? "" : ", no self");
      std::printf("   %-28s %10.1f %8d %8d %10d %10d\n", label, rate, r.contact, r.stuck, r.micro_steps,
                  r.resolver_iterations);
    }
  } else {
    std::printf("   Panda: skipped (no example-robot-data under %s)\n", PLIANT_SHARED_DATA_DIR);
  }

  // 2. Thread speed-up of SimulateParticles (the scenario's noise, seeds fixed).
  std::printf("\n2. SimulateParticles wall-clock speed-up, 2 threads over 1 (%d interleaved pairs)\n", pairs);
  std::printf("   %-12s %10s %18s %22s\n", "scene", "particles", "1-thread sims/s", "speed-up q1 / med / q3");
  for (const auto& [name, problem, from, to] :
       {std::tuple<const char*, const app::SimulationProblem*, Eigen::VectorXd, Eigen::VectorXd>{"se2_maze", &maze,
                                                                                                 maze.start, maze_to},
        {"peg_in_hole", &peg, peg_from, peg.goal}}) {
    for (int n : {24, 100}) {
      std::vector<double> ratios;
      double one_rate = 0.0;
      for (int p = 0; p < pairs; ++p) {
        const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(p);
        const auto t0 = Clock::now();
        const auto a = sim::SimulateParticles(*problem->simulator, {from}, to, n, problem->noise, seed, 1);
        const auto t1 = Clock::now();
        const auto b = sim::SimulateParticles(*problem->simulator, {from}, to, n, problem->noise, seed, 2);
        const auto t2 = Clock::now();
        if (a.back().q != b.back().q) std::printf("   WARNING: 1 and 2 threads differ\n");
        ratios.push_back(Seconds(t0, t1) / Seconds(t1, t2));
        one_rate += n / Seconds(t0, t1);
      }
      const Quartiles q = QuartilesOf(ratios);
      std::printf("   %-12s %10d %18.0f %8.2f / %5.2f / %5.2f\n", name, n, one_rate / pairs, q.q1, q.median, q.q3);
    }
  }

  // 3. Against Bullet: the same commands from a grid of starts above the block.
  std::printf("\n3. peg_in_hole against Bullet 3.24 (rigid box, frictionless, %d substeps per 0.1 s control step)\n",
              substeps);
  const Eigen::Vector3d centre_offset(0.0625, 0.0625, 0.0625);  // body origin -> peg centre
  const Eigen::Vector3d peg_half(0.1875, 0.1875, 0.4375);
  std::vector<Eigen::VectorXd> starts;
  for (int i = 0; static_cast<int>(starts.size()) < commands; ++i) {
    Eigen::VectorXd q = peg.goal;
    q.head<3>() = Eigen::Vector3d(1.0 + 0.37 * (i % 7), 1.0 + 0.41 * ((i / 7) % 7), 4.0 + 0.5 * ((i / 49) % 4)) -
                  centre_offset + Eigen::Vector3d(0.0, 0.0, 0.0);
    if (peg_sim.IsFree(q)) starts.push_back(q);
  }
  std::vector<Eigen::Isometry3d> ours;
  const auto t0 = Clock::now();
  for (const Eigen::VectorXd& q : starts)
    ours.push_back(peg.robot->BodyPoses(peg_sim.Simulate(q, peg.goal, {}, nullptr).q)[0]);
  const double ours_rate = starts.size() / Seconds(t0, Clock::now());
  const Eigen::Isometry3d X_goal = peg.robot->BodyPoses(peg.goal)[0];
  // Bullet, twice: the analytic boxes (its best case) and our grid's surface voxels.
  const auto run_bullet = [&](const std::vector<StaticBox>& boxes, double* rate) {
    BulletPeg bullet(peg_half, boxes);
    std::vector<Eigen::Isometry3d> ends;
    const auto b0 = Clock::now();
    for (const Eigen::VectorXd& q : starts) {
      Eigen::Isometry3d X = peg.robot->BodyPoses(q)[0];
      X.translation() += centre_offset;
      Eigen::Isometry3d X_target = X_goal;
      X_target.translation() += centre_offset;
      Eigen::Isometry3d end =
          SimulateBullet(&bullet, full.controller, X, X_target, full.controller_frequency, full.duration, substeps);
      end.translation() -= end.linear() * centre_offset;
      ends.push_back(end);
    }
    *rate = starts.size() / Seconds(b0, Clock::now());
    return ends;
  };
  double analytic_rate = 0.0, voxel_rate = 0.0;
  const std::vector<Eigen::Isometry3d> theirs = run_bullet(AnalyticBoxes(), &analytic_rate);
  const std::vector<StaticBox> voxels = SurfaceVoxelBoxes(peg.robot->environment());
  const std::vector<Eigen::Isometry3d> theirs_voxel = run_bullet(voxels, &voxel_rate);
  // Outcome classes by the body origin's height: in the hole (the peg's centre below the
  // block's top), jammed at the rim (partly in, tilted), or resting on the block.
  const auto outcome = [](const Eigen::Isometry3d& X) {
    const double z = X.translation().z();
    return z < 3.0 - 0.375 ? 0 : z < 3.375 - 0.01 ? 1 : 2;
  };
  const char* names[] = {"in the hole", "jammed at the rim", "on the block"};
  int ours_count[3] = {0, 0, 0}, theirs_count[3] = {0, 0, 0}, agree = 0;
  std::vector<double> gaps, agree_gaps, tilt_ours, tilt_theirs;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const double gap = (ours[i].translation() - theirs[i].translation()).norm();
    gaps.push_back(gap);
    const int a = outcome(ours[i]), b = outcome(theirs[i]);
    ++ours_count[a];
    ++theirs_count[b];
    if (a == b) {
      ++agree;
      agree_gaps.push_back(gap);
    }
    tilt_ours.push_back(Eigen::AngleAxisd(ours[i].linear()).angle());
    tilt_theirs.push_back(Eigen::AngleAxisd(theirs[i].linear()).angle());
    if (verbose)
      std::printf("   start %s: ours %s (%.3f rad, %s), Bullet %s (%.3f rad, %s)\n",
                  Format(starts[i].head<3>()).c_str(), Format(ours[i].translation()).c_str(), tilt_ours.back(),
                  names[a], Format(theirs[i].translation()).c_str(), tilt_theirs.back(), names[b]);
  }
  int voxel_count[3] = {0, 0, 0}, voxel_agree = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    ++voxel_count[outcome(theirs_voxel[i])];
    voxel_agree += outcome(theirs_voxel[i]) == outcome(theirs[i]);
  }
  std::printf("   %zu commands of 10 s from starts above the block toward the goal in the hole\n", starts.size());
  std::printf("   %-8s %10s %12s %18s %13s %18s\n", "", "sims/s", "in the hole", "jammed at the rim", "on the block",
              "tilt median (rad)");
  std::printf("   %-8s %10.0f %12d %18d %13d %18.3f\n", "ours", ours_rate, ours_count[0], ours_count[1], ours_count[2],
              QuartilesOf(tilt_ours).median);
  std::printf("   %-8s %10.0f %12d %18d %13d %18.3f\n", "Bullet", analytic_rate, theirs_count[0], theirs_count[1],
              theirs_count[2], QuartilesOf(tilt_theirs).median);
  std::printf("   %-8s %10.0f %12d %18d %13d   (%zu voxel boxes; its class = the analytic run's in %d of %zu)\n",
              "Bullet-v", voxel_rate, voxel_count[0], voxel_count[1], voxel_count[2], voxels.size(), voxel_agree,
              starts.size());
  std::printf("   speed ratio ours / Bullet: %.2f x (analytic boxes), %.2f x (surface voxels)\n",
              ours_rate / analytic_rate, ours_rate / voxel_rate);
  const Quartiles gap = QuartilesOf(gaps);
  std::printf("   same outcome class: %d of %zu; final position gap (m) q1 %.3f, median %.3f, q3 %.3f", agree,
              starts.size(), gap.q1, gap.median, gap.q3);
  if (!agree_gaps.empty()) std::printf("; median where the class agrees %.3f", QuartilesOf(agree_gaps).median);
  std::printf("\n");
  return 0;
}
