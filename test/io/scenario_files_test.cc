// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The shipped scenario files reproduce the in-code scenes of test/support/test_scenes.h cell
/// for cell (all four triple-wall options via overrides), and multi_cost.cfg has the stored
/// layout of the thesis data.
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/io/scenario.h>
#include <pliant/sim/convex_region_grid.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <pliant_test/test_data.h>
#include <support/test_scenes.h>

#include "support/data_files.h"
#include "support/read_text.h"

namespace pliant::io {
namespace {

using deform::DeformationVoxel;

using test::DataScenario;

// Environment grids equal in geometry and in every cell; bodies equal point for point.
void ExpectSameScene(const Scenario& scenario, const test::TestScene& expected) {
  const auto environment = BuildEnvironment(scenario);
  const grid::GridGeometry& g = environment->geometry();
  const grid::GridGeometry& h = expected.environment->geometry();
  ASSERT_EQ(g.dims(), h.dims());
  EXPECT_EQ(g.resolution(), h.resolution());
  EXPECT_TRUE(g.X_WG().isApprox(h.X_WG(), 0.0));
  int differing = 0;
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    if ((*environment)[i] == (*expected.environment)[i]) continue;
    if (++differing <= 5) ADD_FAILURE() << "cell " << g.IndexOf(i).transpose() << " differs";
  }
  EXPECT_EQ(differing, 0);

  const auto body = BuildBody(scenario);
  ASSERT_EQ(body->size(), expected.body->size());
  for (int i = 0; i < body->size(); ++i) {
    EXPECT_EQ(body->point(i), expected.body->point(i)) << "point " << i;
    EXPECT_EQ(body->material(i), expected.body->material(i)) << "point " << i;
  }
  EXPECT_LT((scenario.problem.start.position - expected.start).norm(), 1e-12);
  EXPECT_LT((scenario.problem.goal.position - expected.goal).norm(), 1e-12);
}

// Overrides selecting triple-wall option 0..3 (the file itself is option 1).
std::vector<std::string> TripleWallOverrides(int option) {
  std::vector<std::string> o;
  if (option == 0 || option == 2)
    o = {"pliant.material.wall:deformability=0", "pliant.material.wall:sensitivity=1"};
  if (option == 2 || option == 3) {
    o.push_back("pliant.material.puck:deformability=0.5");
    o.push_back("pliant.material.puck:sensitivity=0.5");
  }
  return o;
}

TEST(ScenarioFiles, TripleWallMatchesTheSceneInCodeForAllFourOptions) {
  for (int option = 0; option < 4; ++option) {
    SCOPED_TRACE("option " + std::to_string(option));
    const Scenario scenario = LoadScenario(DataScenario("triple_wall.cfg"), TripleWallOverrides(option));
    EXPECT_EQ(scenario.problem.state_space, RigidBodySpace::kTranslation3);
    EXPECT_EQ(scenario.grid->out_of_bounds, deform::OutOfBoundsPolicy::kInfeasible);
    ExpectSameScene(scenario, test::TripleWall(option));
  }
}

TEST(ScenarioFiles, TripleWallDefaultIsOptionOne) {
  const Scenario scenario = LoadScenario(DataScenario("triple_wall.cfg"));
  const auto environment = BuildEnvironment(scenario);
  // A wall cell of wall 2 (y 32, z 10, x 5) is soft; the puck's centre point is rigid.
  EXPECT_EQ(environment->at({5, 32, 10}), (DeformationVoxel{0.5f, 0.5f, 1}));
  EXPECT_EQ(environment->at({5, 32, 20}), DeformationVoxel::Empty());  // wall 2's top opening
  EXPECT_EQ(environment->at({16, 14, 28}), DeformationVoxel::Empty());  // wall 1's tiny hole
  EXPECT_EQ(environment->at({13, 14, 28}), (DeformationVoxel{0.5f, 0.5f, 1}));
  const auto body = BuildBody(scenario);
  EXPECT_EQ(body->size(), 9 * 9 * 3);
}

TEST(ScenarioFiles, ComparisonSeesTheOptions) {
  // Option 1 (the file) and option 0 differ exactly in the wall cells' material.
  const auto file = BuildEnvironment(LoadScenario(DataScenario("triple_wall.cfg")));
  const auto option0 = test::TripleWall(0).environment;
  int differing = 0, wall = 0;
  for (std::int64_t i = 0; i < file->num_cells(); ++i) {
    differing += (*file)[i] != (*option0)[i] ? 1 : 0;
    wall += (*file)[i].object_id == 1 ? 1 : 0;
  }
  EXPECT_GT(wall, 0);
  EXPECT_EQ(differing, wall);
}

TEST(ScenarioFiles, CubeWallMatchesTheSceneInCode) {
  const Scenario scenario = LoadScenario(DataScenario("cube_wall.cfg"));
  EXPECT_EQ(scenario.problem.state_space, RigidBodySpace::kSE3);
  EXPECT_TRUE(scenario.problem.start.ToIsometry().linear().isIdentity(0.0));
  ExpectSameScene(scenario, test::CubeWall(false));
  // The overrides documented in the file give the rigid cube.
  ExpectSameScene(LoadScenario(DataScenario("cube_wall.cfg"),
                               {"pliant.material.cube:deformability=0", "pliant.material.core:sensitivity=1"}),
                  test::CubeWall(true));
}

TEST(ScenarioFiles, CubeWallHoleWidthsInCells) {
  const auto environment = BuildEnvironment(LoadScenario(DataScenario("cube_wall.cfg")));
  const auto open_cells_along_x = [&](int x0, int x1) {
    int open = 0;
    for (int i = x0; i < x1; ++i) open += environment->at({i, 24, 23}) == DeformationVoxel::Empty() ? 1 : 0;
    return open;
  };
  EXPECT_EQ(open_cells_along_x(0, 24), 6);    // hole A: 0.06 m, narrower than the 0.1 m cube
  EXPECT_EQ(open_cells_along_x(24, 48), 12);  // hole B: 0.1125 m covers 12 cell centres
}

// The published cube-wall scene (cube_wall_thesis.cfg, issue 10 item 1) is what its header says:
// both padded holes are narrower than the cube and cost, the larger one (B) less; the wall
// between them stops the rigid centre; without the padding the two holes would cost the same.
TEST(ScenarioFiles, CubeWallThesisHolesCostAsDocumented) {
  const auto max_cost_along_line = [](const Scenario& scenario, double x, double y) -> std::optional<double> {
    deform::DeformationCostModelParams params;
    params.out_of_bounds = ScenarioOutOfBounds(scenario);
    const deform::DeformationCostModel model(BuildEnvironment(scenario), BuildBody(scenario), params);
    double worst = 0.0;
    for (int i = 0; i <= 320; ++i) {  // z from 0.08 to 0.40 m in 1 mm steps, cube axis-aligned
      const deform::StateCost c = model.EvaluateState(Eigen::Isometry3d(Eigen::Translation3d(x, y, 0.08 + 0.001 * i)));
      if (!c.feasible) return std::nullopt;
      worst = std::max(worst, c.cost);
    }
    return worst;
  };
  const Scenario padded = LoadScenario(DataScenario("cube_wall_thesis.cfg"));
  ASSERT_TRUE(padded.grid.has_value());
  EXPECT_EQ(padded.grid->padding, 0.01);
  EXPECT_EQ(BuildBody(padded)->size(), 125);
  // 3 layers of the 5 x 5 cube in the 6 cm padded wall: 24 (A) and 16 (B) shell points per layer.
  EXPECT_EQ(max_cost_along_line(padded, 0.165, 0.245), std::optional<double>(72.0));
  EXPECT_EQ(max_cost_along_line(padded, 0.325, 0.245), std::optional<double>(48.0));
  EXPECT_EQ(max_cost_along_line(padded, 0.245, 0.245), std::nullopt);
  const Scenario unpadded = LoadScenario(DataScenario("cube_wall_thesis.cfg"), {"pliant.grid:padding=0"});
  EXPECT_EQ(max_cost_along_line(unpadded, 0.165, 0.245), std::optional<double>(32.0));
  EXPECT_EQ(max_cost_along_line(unpadded, 0.325, 0.245), std::optional<double>(32.0));
}

// The simulator scenes of research/algorithms.md §3.8, cell for cell: `filled(centre)` is the
// original builder's predicate on a cell centre (free regions are half-open intervals (a, b]).
void ExpectCells(const std::string& file, const Eigen::Vector3i& dims,
                 const std::function<bool(const Eigen::Vector3d&)>& filled) {
  const Scenario scenario = LoadScenario(DataScenario(file));
  const auto environment = BuildEnvironment(scenario);
  const grid::GridGeometry& g = environment->geometry();
  ASSERT_EQ(g.dims(), dims) << file;
  ASSERT_EQ(g.resolution(), 0.125) << file;
  int differing = 0;
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    const Eigen::Vector3d c = g.CellCenter(g.IndexOf(i));
    const bool material = (*environment)[i].is_material();
    if (material == filled(c)) continue;
    if (++differing <= 5) ADD_FAILURE() << file << ": cell " << g.IndexOf(i).transpose() << " at " << c.transpose();
  }
  EXPECT_EQ(differing, 0) << file;
}

bool In(double v, double a, double b) { return v > a && v <= b; }

TEST(ScenarioFiles, SimulatorScenesAreTheOriginalBuildersCellForCell) {
  const auto maze_free = [](const Eigen::Vector3d& c) {
    return (In(c.x(), 0.5, 3) && In(c.y(), 0.5, 9.5)) || (In(c.x(), 3.5, 6.5) && In(c.y(), 0.5, 9.5)) ||
           (In(c.x(), 7, 9.5) && In(c.y(), 0.5, 9.5)) || (In(c.x(), 0.5, 9.5) && In(c.y(), 7, 9)) ||
           (In(c.x(), 0.5, 9.5) && In(c.y(), 1, 3));
  };
  ExpectCells("se2_maze.cfg", {80, 80, 8}, [&](const Eigen::Vector3d& c) { return !maze_free(c); });
  ExpectCells("se2_maze_blocked.cfg", {80, 80, 8}, [&](const Eigen::Vector3d& c) {
    return !maze_free(c) || (In(c.x(), 7, 9.5) && In(c.y(), 4.75, 5.25));
  });
  ExpectCells("peg_in_hole.cfg", {112, 112, 112}, [](const Eigen::Vector3d& c) {
    const bool interior = In(c.x(), 0, 10) && In(c.y(), 0, 10) && In(c.z(), 0, 10);
    const bool hole = In(c.x(), 2, 2.5) && In(c.y(), 2, 2.5) && In(c.z(), 0.125, 3);
    return !interior || (c.z() <= 3 && !hole);
  });
  ExpectCells("se2_path_metric_test.cfg", {112, 80, 8}, [](const Eigen::Vector3d& c) {
    const bool rooms = (In(c.x(), 0.5, 6.5) || In(c.x(), 7.5, 13.5)) && In(c.y(), 0.5, 9.5);
    return !(rooms || (In(c.x(), 0.5, 13.5) && In(c.y(), 4.5, 5.5)));
  });
  ExpectCells("se3_path_metric_test.cfg", {80, 80, 80}, [](const Eigen::Vector3d& c) {
    const bool xy = In(c.x(), 0.5, 9.5) && In(c.y(), 0.5, 9.5);
    const bool slabs = xy && ((c.z() > 0.5 && c.z() < 4.5) || (c.z() > 5.5 && c.z() < 9.5));
    const bool shaft = In(c.x(), 4.75, 5.25) && In(c.y(), 4.75, 5.25) && c.z() > 0.5 && c.z() < 9.5;
    return !(slabs || shaft);
  });
  // The robots: the maze's L (2 arms of 4 x 14 points, 8 layers, sharing a 4 x 4 corner) and the
  // peg (4 x 4 x 8), both rigid; at the goals the peg's footprint is the hole's 4 x 4 cells.
  EXPECT_EQ(BuildBody(LoadScenario(DataScenario("se2_maze.cfg")))->size(), (2 * 4 * 14 - 16) * 8);
  const Scenario peg = LoadScenario(DataScenario("peg_in_hole.cfg"));
  const auto body = BuildBody(peg);
  ASSERT_EQ(body->size(), 4 * 4 * 8);
  const deform::DeformationCostModel model(BuildEnvironment(peg), body);
  const Eigen::Isometry3d goal = peg.problem.goal.ToIsometry();
  EXPECT_TRUE(model.IsFeasible(goal));
  EXPECT_EQ(model.EvaluateState(goal).cost, 0.0);
  for (const Eigen::Vector3d& shift : {Eigen::Vector3d(0.125, 0, 0), Eigen::Vector3d(0, -0.125, 0)})
    EXPECT_FALSE(model.IsFeasible(Eigen::Isometry3d(Eigen::Translation3d(shift)) * goal))
        << "one cell sideways in the hole collides";
  for (int i = 0; i < body->size(); ++i) {
    const Eigen::Vector3d p = goal * body->point(i);
    EXPECT_TRUE(In(p.x(), 2, 2.5) && In(p.y(), 2, 2.5) && p.z() > 0.125) << p.transpose();
  }
}

// The convex regions of the simulator scenes (§3.8), cell for cell: region k of `expected` (a
// predicate on the cell centre, the builder's half-open intervals) labels exactly the free cells
// it holds, with bit k of the file's k-th [pliant.region.*].
void ExpectRegions(const std::string& file, const std::vector<std::string>& names,
                   const std::vector<std::function<bool(const Eigen::Vector3d&)>>& expected) {
  const Scenario scenario = LoadScenario(DataScenario(file));
  ASSERT_TRUE(scenario.simulation.has_value()) << file;
  EXPECT_EQ(scenario.simulation->regions, ScenarioRegionSource::kGiven) << file;
  ASSERT_EQ(scenario.regions.size(), names.size()) << file;
  std::vector<sim::ConvexRegionBox> boxes;
  for (std::size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(scenario.regions[k].name, names[k]) << file;
    boxes.push_back({scenario.regions[k].name, scenario.regions[k].min, scenario.regions[k].max});
  }
  const auto environment = BuildEnvironment(scenario);
  const auto sdf = std::make_shared<const grid::SignedDistanceField>(
      grid::BuildSignedDistanceField(*environment, [](const DeformationVoxel& v) { return v.is_material(); }));
  const sim::ConvexRegionGrid regions = sim::ConvexRegionGrid::FromBoxes(sdf, boxes);
  const grid::GridGeometry& g = environment->geometry();
  int differing = 0;
  std::vector<int> labelled(names.size(), 0);
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    const Eigen::Vector3d c = g.CellCenter(g.IndexOf(i));
    std::uint64_t mask = 0;
    if (!(*environment)[i].is_material())
      for (std::size_t k = 0; k < expected.size(); ++k) mask |= expected[k](c) ? std::uint64_t{1} << k : 0;
    for (std::size_t k = 0; k < expected.size(); ++k) labelled[k] += (mask >> k) & 1;
    if (regions.masks()[i] == mask) continue;
    if (++differing <= 5)
      ADD_FAILURE() << file << ": cell " << g.IndexOf(i).transpose() << " has mask " << regions.masks()[i]
                    << ", expected " << mask;
  }
  EXPECT_EQ(differing, 0) << file;
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_GT(labelled[k], 0) << file << " " << names[k];
}

TEST(ScenarioFiles, SimulatorScenesCarryTheBuildersConvexRegions) {
  const std::vector<std::string> maze = {"room_left", "room_middle", "room_right", "corridor_top", "corridor_bottom"};
  const std::vector<std::function<bool(const Eigen::Vector3d&)>> maze_regions = {
      [](const Eigen::Vector3d& c) { return In(c.x(), 0.5, 3) && In(c.y(), 0.5, 9.5); },
      [](const Eigen::Vector3d& c) { return In(c.x(), 3.5, 6.5) && In(c.y(), 0.5, 9.5); },
      [](const Eigen::Vector3d& c) { return In(c.x(), 7, 9.5) && In(c.y(), 0.5, 9.5); },
      [](const Eigen::Vector3d& c) { return In(c.x(), 0.5, 9.5) && In(c.y(), 7, 9); },
      [](const Eigen::Vector3d& c) { return In(c.x(), 0.5, 9.5) && In(c.y(), 1, 3); },
  };
  ExpectRegions("se2_maze.cfg", maze, maze_regions);
  ExpectRegions("se2_maze_blocked.cfg", maze, maze_regions);  // the new obstacle's cells: none
  ExpectRegions(
      "peg_in_hole.cfg", {"above_block", "hole"},
      {[](const Eigen::Vector3d& c) { return In(c.x(), 0, 10) && In(c.y(), 0, 10) && In(c.z(), 3, 10); },
       [](const Eigen::Vector3d& c) { return In(c.x(), 2, 2.5) && In(c.y(), 2, 2.5) && In(c.z(), 0.125, 3); }});
}

TEST(ScenarioFiles, MultiCostHasTheStoredLayout) {
  const Scenario scenario = LoadScenario(DataScenario("multi_cost.cfg"));
  const auto environment = BuildEnvironment(scenario);
  ASSERT_EQ(environment->geometry().dims(), Eigen::Vector3i(30, 66, 12));
  const DeformationVoxel cheap{0.25f, 0.25f, 1}, dear{0.5f, 0.5f, 2};
  int cheap_cells = 0, dear_cells = 0, empty_in_walls = 0;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 66; ++j)
      for (int i = 0; i < 30; ++i) {
        const DeformationVoxel v = environment->at({i, j, k});
        const bool wall1 = j >= 18 && j < 24, wall2 = j >= 42 && j < 48;
        const bool hole = i >= 10 && i < 20 && k >= 5 && k < 10;
        if (!wall1 && !wall2) {
          EXPECT_EQ(v, DeformationVoxel::Empty());
        } else if (hole) {
          EXPECT_EQ(v, DeformationVoxel::Empty());
          ++empty_in_walls;
        } else {
          const bool cheap_half = wall1 ? i < 15 : i >= 15;
          EXPECT_EQ(v, cheap_half ? cheap : dear) << i << " " << j << " " << k;
        }
        cheap_cells += v == cheap ? 1 : 0;
        dear_cells += v == dear ? 1 : 0;
      }
  EXPECT_EQ(empty_in_walls, 2 * 10 * 5 * 6);
  EXPECT_EQ(cheap_cells, dear_cells);
  EXPECT_EQ(cheap_cells + dear_cells, 2 * (30 * 12 - 50) * 6);

  // L-shape: 243 lattice points, 135 rigid (i < 3 or j < 3 in the 9×9×3 robot grid).
  const auto body = BuildBody(scenario);
  ASSERT_EQ(body->size(), 243);
  const double r = 0.008;
  int rigid = 0;
  for (int p = 0; p < body->size(); ++p) {
    const Eigen::Vector3d q = body->point(p) / r;
    const int i = static_cast<int>(std::lround(q.x())) + 5, j = static_cast<int>(std::lround(q.y())) + 5;
    const bool arm = i < 3 || j < 3;
    EXPECT_EQ(body->material(p), arm ? DeformationVoxel::Rigid(1.0f, 0) : DeformationVoxel::Empty());
    rigid += body->material(p).is_rigid() ? 1 : 0;
  }
  EXPECT_EQ(rigid, 135);
  EXPECT_LT((scenario.problem.start.position - Eigen::Vector3d(21.5, 6.5, 6.5) * r).norm(), 1e-12);
  EXPECT_LT((scenario.problem.goal.position - Eigen::Vector3d(6.5, 57.5, 6.5) * r).norm(), 1e-12);
}

TEST(ScenarioFiles, EveryShippedScenarioLoadsAndBuilds) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(PLIANT_TEST_DATA_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".cfg") continue;
    if (IsRobotScenario(entry.path().string())) continue;  // [pliant.robot]: robot_problem_test
    SCOPED_TRACE(entry.path().string());
    ++files;
    const Scenario scenario = LoadScenario(entry.path().string());
    EXPECT_EQ(scenario.problem.name, entry.path().stem().string());
    EXPECT_NO_THROW(BuildEnvironment(scenario));
    EXPECT_NO_THROW(BuildBody(scenario));
    ASSERT_TRUE(scenario.problem.volume.has_value());
    EXPECT_TRUE(scenario.problem.volume->contains(scenario.problem.start.position));
  }
  EXPECT_GE(files, 3);
}

TEST(ScenarioFiles, MutatedFilesThrowOnlyConfigErrors) {
  const std::string original = test::ReadText(DataScenario("triple_wall.cfg"));
  std::string alphabet = "[]=#;:.,-+e0123456789 \n\tinfa";
  alphabet.push_back('\0');
  std::mt19937 rng(20170);
  int accepted = 0, rejected = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % text.size();
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0: text[at] = c; break;
        case 1: text.insert(at, 1, c); break;
        default: text.erase(at, 1); break;
      }
    }
    try {
      (void)ParseScenario(text, "mutated.cfg");
      ++accepted;
    } catch (const ConfigError& error) {
      ++rejected;
      EXPECT_EQ(std::string(error.what()).rfind("mutated.cfg", 0), 0u) << error.what();
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_EQ(accepted + rejected, 1000);
}

}  // namespace
}  // namespace pliant::io
