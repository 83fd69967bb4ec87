// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The deformable OMPL.app variant (data/benchmarks/easy_soft_wall_p.cfg: 3D/Easy with its inner
/// wall of foam) under the Pareto-weighted objective (1 − p)·length + p·deformation
/// (Phillips-Grafflin 2017, §3.2.3): at high p the paths go through the wall's hole, at low p
/// they push through the foam, shorter and with more deformation. LazyPRM* runs a fixed number
/// of iterations (ompl::base::IterationTerminationCondition) from one process seed, so the runs
/// do not depend on the machine's speed. Needs the shared OMPL.app meshes; skips when absent.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/io/benchmark_config.h>
#include <pliant/ompl_bridge/planner_registry.h>
#include <pliant/app/scenario_problem.h>

#include "pliant_test/test_data.h"
#include "support/read_text.h"

namespace pliant::ompl_bridge {
using namespace app;  // scenario files in, OMPL problems out
namespace {

namespace ob = ompl::base;
namespace fs = std::filesystem;

const std::string kVariant = std::string(PLIANT_TEST_DATA_DIR) + "/benchmarks/easy_soft_wall.cfg";
const std::string kSweep = std::string(PLIANT_TEST_DATA_DIR) + "/benchmarks/easy_soft_wall_p.cfg";
const std::string kMeshes = std::string(PLIANT_SHARED_DATA_DIR) + "/omplapp/3D";

constexpr int kSeeds = 3;  // runs per p (consecutive seeds of one process seed)

std::string FileText(const std::string& path) { return test::ReadText(path); }

// The scene sections of a config: from `[problem]` up to `[benchmark]`.
std::string SceneSections(const std::string& path) {
  const std::string text = FileText(path);
  const std::size_t from = text.find("\n[problem]\n"), to = text.find("\n[benchmark]\n");
  EXPECT_NE(from, std::string::npos) << path;
  EXPECT_NE(to, std::string::npos) << path;
  return from == std::string::npos || to == std::string::npos ? "" : text.substr(from, to - from);
}

// The foam wall: a slab normal to z. `wall` spans its cells (faces, not centres); `hole` the
// empty cells of its mid-plane layer inside it.
struct Wall {
  Eigen::AlignedBox3d wall;
  Eigen::AlignedBox2d hole;
};

Wall FindWall(const deform::DeformationCostModel& model) {
  const auto& env = model.environment();
  const grid::GridGeometry& g = env.geometry();
  const Eigen::Vector3d half_cell = Eigen::Vector3d::Constant(0.5 * g.resolution());
  Wall w;
  for (std::int64_t i = 0; i < env.num_cells(); ++i)
    if (env[i].is_material()) {
      const Eigen::Vector3d c = g.CellCenter(g.IndexOf(i));
      w.wall.extend(c - half_cell);
      w.wall.extend(c + half_cell);
    }
  if (w.wall.isEmpty()) return w;
  const Eigen::Vector3d mid = w.wall.center();
  const std::optional<grid::GridIndex> layer = g.WorldToIndex(mid);
  if (!layer) return w;
  for (int i = 0; i < g.dims().x(); ++i)
    for (int j = 0; j < g.dims().y(); ++j) {
      const Eigen::Vector3d c = g.CellCenter(grid::GridIndex(i, j, layer->z()));
      const bool inside = (c.head<2>() - w.wall.min().head<2>()).minCoeff() > g.resolution() &&
                          (w.wall.max().head<2>() - c.head<2>()).minCoeff() > g.resolution();
      if (inside && !env.at(grid::GridIndex(i, j, layer->z())).is_material()) {
        w.hole.extend(c.head<2>() - half_cell.head<2>());
        w.hole.extend(c.head<2>() + half_cell.head<2>());
      }
    }
  return w;
}

// How a path crosses the wall's mid-plane, judged by the body's xy footprint (the bounding box
// of its points) at the sampled pose nearest the crossing.
enum class Crossing {
  kHole,  ///< The footprint overlaps the hole.
  kEdge,  ///< It sticks out past the wall's outer edge (Easy's wall ends at x 456 and y 324).
  kFoam,  ///< It lies wholly over foam: the body pushes through the wall.
};

Crossing Classify(const deform::PointBody& body, const Eigen::Isometry3d& X_WB, const Wall& w) {
  Eigen::AlignedBox2d footprint;
  for (int i = 0; i < body.size(); ++i) footprint.extend((X_WB * body.point(i)).head<2>());
  if (footprint.intersects(w.hole)) return Crossing::kHole;
  const Eigen::AlignedBox2d wall_xy(w.wall.min().head<2>(), w.wall.max().head<2>());
  return wall_xy.contains(footprint) ? Crossing::kFoam : Crossing::kEdge;
}

// One planning run, measured by EvaluatePath.
struct PlanRun {
  bool exact = false;
  double length = 0.0;
  double deformation = 0.0;
  std::vector<Crossing> crossings;  // of the wall's mid-plane, start to goal
};

PlanRun Plan(const io::Scenario& scenario, double p, unsigned max_iterations, const Wall& wall) {
  ProblemOptions options;
  options.objective = ObjectiveKind::kWeighted;
  options.planner_name = "lazyprmstar";
  options.p = p;
  const DeformationProblem problem = MakeDeformationProblem(scenario, options);
  ompl::geometric::SimpleSetup& setup = *problem.setup;
  setup.setPlanner(PlannerRegistry::Default().Allocate("lazyprmstar", setup.getSpaceInformation()));
  ob::IterationTerminationCondition iterations(max_iterations);
  const ob::PlannerStatus status = setup.solve(iterations);
  PlanRun run;
  run.exact = status == ob::PlannerStatus::EXACT_SOLUTION && setup.haveExactSolutionPath();
  if (!run.exact) return run;
  const PathReport report = EvaluatePath(problem, setup.getSolutionPath());
  EXPECT_TRUE(report.feasible);
  const std::vector<Eigen::Isometry3d> poses = problem.Poses(report.configurations);
  run.length = report.length;
  run.deformation = report.deformation_cost;
  const double z = wall.wall.center().z();
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    const double za = poses[k].translation().z(), zb = poses[k + 1].translation().z();
    if ((za - z) * (zb - z) > 0.0 || za == zb) continue;
    const Eigen::Isometry3d& nearest = std::abs(za - z) <= std::abs(zb - z) ? poses[k] : poses[k + 1];
    run.crossings.push_back(Classify(problem.model->body(), nearest, wall));
  }
  return run;
}

int Count(const std::vector<Crossing>& crossings, Crossing kind) {
  return static_cast<int>(std::count(crossings.begin(), crossings.end(), kind));
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(EasySoftWall, SweepConfigHasTheVariantsSceneAndOnePPerPlannerConfig) {
  EXPECT_EQ(SceneSections(kSweep), SceneSections(kVariant));
  // Read without loading meshes: the p of every planner config, in file order.
  const io::BenchmarkConfig config = io::LoadBenchmarkConfig(kSweep, {"pliant.mesh:data_dir=" + kMeshes});
  EXPECT_EQ(config.benchmark.objective, "weighted");
  std::vector<double> p;
  for (const io::BenchmarkPlanner& planner : config.planners) {
    ASSERT_TRUE(planner.p.has_value()) << planner.alias;
    p.push_back(*planner.p);
  }
  const std::vector<double> sweep = {1.0, 0.9, 0.5, 0.1, 0.01};
  std::vector<double> expected = sweep;
  expected.insert(expected.end(), sweep.begin(), sweep.end());  // LazyPRM*, then RRT*
  EXPECT_EQ(p, expected);
}

TEST(EasySoftWall, LowerPTradesDeformationForLength) {
  if (!fs::exists(fs::path(kMeshes) / "Easy_env.dae"))
    GTEST_SKIP() << "OMPL.app meshes not found at " << kMeshes << " (set PLIANT_SHARED_DATA_DIR)";
  ompl::RNG::setSeed(1);  // one process seed: the runs below take consecutive seeds from it
  const io::BenchmarkConfig config = io::LoadBenchmarkConfig(kSweep, {"pliant.mesh:data_dir=" + kMeshes});

  // The foam wall is a slab normal to z with one hole; paths are judged where they cross its
  // mid-plane.
  ProblemOptions probe;
  probe.objective = ObjectiveKind::kWeighted;
  const Wall wall = FindWall(*MakeDeformationProblem(config.scenario, probe).model);
  ASSERT_FALSE(wall.wall.isEmpty());
  ASSERT_LT(wall.wall.sizes().z(), 0.1 * wall.wall.sizes().x());
  ASSERT_FALSE(wall.hole.isEmpty());
  ASSERT_TRUE(
      wall.wall.contains(Eigen::Vector3d(wall.hole.center().x(), wall.hole.center().y(), wall.wall.center().z())));
  std::printf("wall x %g..%g, y %g..%g, z %g..%g; hole x %g..%g, y %g..%g\n", wall.wall.min().x(), wall.wall.max().x(),
              wall.wall.min().y(), wall.wall.max().y(), wall.wall.min().z(), wall.wall.max().z(), wall.hole.min().x(),
              wall.hole.max().x(), wall.hole.min().y(), wall.hole.max().y());

  // LazyPRM* iterations (samples) per run. p = 1 prices deformation only: measured, 300–800
  // samples give paths through the hole costing 0–25. At p = 0.1 the first solution is the
  // straight push through the foam (the start–goal edge), found within the first samples.
  struct Sweep {
    double p;
    unsigned iterations;
    std::vector<double> length, deformation;
    int through_foam = 0, around = 0;  // paths with a crossing through foam; with none
  };
  std::vector<Sweep> sweeps = {{1.0, 800, {}, {}}, {0.1, 300, {}, {}}};
  for (Sweep& s : sweeps) {
    for (int seed = 0; seed < kSeeds; ++seed) {
      SCOPED_TRACE("p " + std::to_string(s.p) + ", run " + std::to_string(seed));
      const PlanRun run = Plan(config.scenario, s.p, s.iterations, wall);
      ASSERT_TRUE(run.exact);
      // Start and goal lie on either side of the wall: every path crosses it at least once.
      EXPECT_GE(run.crossings.size(), 1u);
      s.length.push_back(run.length);
      s.deformation.push_back(run.deformation);
      const int foam = Count(run.crossings, Crossing::kFoam);
      (foam > 0 ? s.through_foam : s.around) += 1;
      std::printf("p %.2f run %d: length %.1f, deformation %.1f, crossings: %d foam, %d hole, %d edge\n", s.p, seed,
                  run.length, run.deformation, foam, Count(run.crossings, Crossing::kHole),
                  Count(run.crossings, Crossing::kEdge));
    }
  }
  const Sweep& high = sweeps[0];
  const Sweep& low = sweeps[1];
  // p = 0.1: every path pushes through the foam. p = 1: none does; they use the hole (or slip
  // past the wall's edge), where a sampled path may still graze soft material, so their
  // deformation is small, not always 0.
  EXPECT_EQ(low.through_foam, kSeeds);
  EXPECT_EQ(high.around, kSeeds);
  EXPECT_LT(Median(low.length), 0.75 * Median(high.length));  // measured: 200 against 525–655
  EXPECT_GT(Median(low.deformation), 0.0);
  EXPECT_LT(Median(high.deformation), 0.25 * Median(low.deformation));  // measured: 0–25 against 49.5
  // At p = 0.1 the push is (nearly) the straight line between start and goal (length 200).
  const double straight = (config.scenario.problem.goal.position - config.scenario.problem.start.position).norm();
  EXPECT_LT(Median(low.length), 1.05 * straight);
}

}  // namespace
}  // namespace pliant::ompl_bridge
