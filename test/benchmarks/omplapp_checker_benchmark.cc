// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Voxel checker vs exact FCL on the OMPL.app problems, side by side in one process: solved rate
/// of a stock planner over N seeded runs per problem with (a) every mesh part in the voxel grid
/// (RigidCheck::kVoxel, DeformationValidityChecker) and (b) FCL mesh–mesh (RigidCheck::kExact,
/// collision::HybridCostModel; all materials rigid, so it is a plain collision checker). Every path
/// the voxel checker accepts is then re-checked with FCL at a step of resolution/8 and the
/// largest FCL contact depth is reported against the documented voxel tolerance (√3 cells).
/// Not a Google Benchmark: planning runs are seconds long. docs/benchmarks.md has the figures.
///
/// Usage: omplapp_checker_benchmark [runs=10] [time_limit_s=5] [planner=rrtconnect] [problem filter]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/collision/mesh_collision_checker.h>
#include <pliant/io/scenario.h>
#include <pliant/ompl_bridge/planner_registry.h>
#include <pliant/app/scenario_problem.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pliant;

namespace {

struct Tally {
  int solved = 0;
  int fcl_colliding_paths = 0;
  double max_depth = 0.0;
  double seconds = 0.0;
};

Tally RunAll(const io::Scenario& scenario, app::RigidCheck check, int runs, double time_limit,
             const std::string& planner, const collision::MeshCollisionChecker& exact) {
  app::ProblemOptions options;
  options.planner_name = planner;
  options.rigid_check = check;
  const app::DeformationProblem problem = app::MakeDeformationProblem(scenario, options);
  Tally tally;
  for (int run = 0; run < runs; ++run) {
    problem.setup->clear();
    problem.setup->setPlanner(
        ompl_bridge::PlannerRegistry::Default().Allocate(planner, problem.setup->getSpaceInformation(), {}));
    const ob::PlannerStatus status = problem.setup->solve(time_limit);
    tally.seconds += problem.setup->getLastPlanComputationTime();
    if (status != ob::PlannerStatus::EXACT_SOLUTION) continue;
    ++tally.solved;
    og::PathGeometric path = problem.setup->getSolutionPath();
    const ompl_bridge::PathReport report = app::EvaluatePath(problem, path);
    const std::vector<Eigen::Isometry3d> poses = problem.Poses(report.configurations);
    double depth = 0.0;
    bool collides = false;
    // EvaluatePath's samples move no body point more than one cell; subdivide each 8 times.
    for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
      const Eigen::Isometry3d& a = poses[i];
      const Eigen::Isometry3d& b = poses[i + 1];
      const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
      for (int k = 0; k < 8; ++k) {
        const double t = k / 8.0;
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.linear() = qa.slerp(t, qb).toRotationMatrix();
        X.translation() = (1 - t) * a.translation() + t * b.translation();
        if (exact.Collides(X)) {
          collides = true;
          depth = std::max(depth, exact.MaxContactDepth(X));
        }
      }
    }
    tally.fcl_colliding_paths += collides ? 1 : 0;
    tally.max_depth = std::max(tally.max_depth, depth);
  }
  return tally;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::stoi(argv[1]) : 10;
  const double time_limit = argc > 2 ? std::stod(argv[2]) : 5.0;
  const std::string planner = argc > 3 ? argv[3] : "rrtconnect";
  const std::string filter = argc > 4 ? argv[4] : "";
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);  // one seed for the process: the run sequence is reproducible as a whole
  const std::filesystem::path root = std::filesystem::path(PLIANT_SHARED_DATA_DIR) / "omplapp";
  std::printf("planner %s, %d runs per checker, %.1f s each\n", planner.c_str(), runs, time_limit);
  std::printf(
      "| problem | resolution | voxel solved | FCL solved | voxel s/run | FCL s/run | voxel paths colliding in FCL | "
      "max FCL depth | tolerance (sqrt3 cells) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const char* name : {"3D/Easy.cfg", "3D/cubicles.cfg", "3D/Twistycool.cfg", "2D/BugTrap_planar.cfg"}) {
    if (std::string(name).find(filter) == std::string::npos) continue;
    const std::filesystem::path cfg = root / name;
    if (!std::filesystem::exists(cfg)) {
      std::printf("| %s | skipped: %s not found |\n", name, cfg.string().c_str());
      continue;
    }
    const io::Scenario scenario = io::LoadOmplAppProblem(cfg.string());
    const io::ScenarioMeshData meshes = io::LoadScenarioMeshes(scenario);
    const collision::MeshCollisionChecker exact(meshes.robot_B, meshes.rigid_world_W);
    app::ProblemOptions probe;
    probe.rigid_check = app::RigidCheck::kVoxel;
    const double resolution =
        app::MakeDeformationProblem(scenario, probe).model->environment().geometry().resolution();
    const Tally voxel = RunAll(scenario, app::RigidCheck::kVoxel, runs, time_limit, planner, exact);
    const Tally fcl = RunAll(scenario, app::RigidCheck::kExact, runs, time_limit, planner, exact);
    std::printf("| %s | %.3g | %d/%d | %d/%d | %.2f | %.2f | %d | %.3g | %.3g |\n", name, resolution, voxel.solved,
                runs, fcl.solved, runs, voxel.seconds / runs, fcl.seconds / runs, voxel.fcl_colliding_paths,
                voxel.max_depth, std::sqrt(3.0) * resolution);
    std::fflush(stdout);
  }
  return 0;
}
