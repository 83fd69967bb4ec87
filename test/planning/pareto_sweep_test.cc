// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the Pareto sweep: the triple-wall sweep of research notes §7.1 run through
/// RunParetoSweep (weighted optimality across runs, monotonicity, front, path classes), the
/// multi-cost scene's halves and the passage map on a toy wall. (The weight parser of `pliant
/// pareto` is tested in test/cli/command_line_test.cc.)
#include <pliant/planning/pareto_sweep.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/io/scenario.h>
#include <support/test_scenes.h>

#include "pliant_test/test_data.h"

namespace pliant::planning {
namespace {

using deform::DeformationCostModel;

std::shared_ptr<const DeformationCostModel> ScenarioModel(const std::vector<std::string>& overrides = {}) {
  const io::Scenario s = io::LoadScenario(std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/multi_cost.cfg", overrides);
  deform::DeformationCostModelParams params;
  params.out_of_bounds = s.grid->out_of_bounds;
  return std::make_shared<DeformationCostModel>(io::BuildEnvironment(s), io::BuildBody(s), params);
}

ParetoSweepResult Sweep(const std::shared_ptr<const DeformationCostModel>& model, const LatticeState& start,
                        const LatticeState& goal, const std::vector<double>& weights) {
  ParetoSweepParams params;
  params.pareto_weights = weights;
  return RunParetoSweep(model, start, goal, params);
}

// The n + 1 weights 0, 1/n, ..., 1 (each the double nearest to the exact fraction).
std::vector<double> EvenWeights(int n) {
  std::vector<double> w;
  for (int i = 0; i <= n; ++i) w.push_back(static_cast<double>(i) / n);
  return w;
}

const LatticeState kTripleStart{grid::GridIndex(24, 6, 24), 0}, kTripleGoal{grid::GridIndex(6, 60, 24), 0};
const LatticeState kMultiStart{grid::GridIndex(21, 6, 6), 0}, kMultiGoal{grid::GridIndex(6, 57, 6), 0};

// Facts that follow from exact weighted-sum optimality of every run (see pareto_sweep.h).
void ExpectWeightedOptimalAndMonotone(const ParetoSweepResult& r) {
  for (const ParetoSweepRun& a : r.runs) {
    ASSERT_TRUE(a.result.solved()) << "p " << a.p;
    for (const ParetoSweepRun& b : r.runs) {
      const double other = (1.0 - a.p) * b.result.length_cells + a.p * b.result.deformation_cost;
      EXPECT_LE(a.result.objective, other + 1e-9) << "run p " << a.p << " beaten by the path of p " << b.p;
      if (a.p < b.p) {
        EXPECT_LE(a.result.length_cells, b.result.length_cells + 1e-9) << a.p << " vs " << b.p;
        EXPECT_GE(a.result.deformation_cost, b.result.deformation_cost - 1e-9) << a.p << " vs " << b.p;
      }
    }
  }
  // The front: non-dominated, and it dominates every run off it; all runs with 0 < p < 1 on it.
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const ParetoSweepRun& a = r.runs[i];
    bool dominated = false;
    for (const ParetoSweepRun& b : r.runs)
      dominated = dominated || ParetoDominates(b.result.length_cells, b.result.deformation_cost, a.result.length_cells,
                                               a.result.deformation_cost);
    EXPECT_EQ(a.on_front, !dominated) << "p " << a.p;
    if (a.p > 0.0 && a.p < 1.0) {
      EXPECT_TRUE(a.on_front) << "p " << a.p;
    }
  }
  for (std::size_t k = 1; k < r.front.size(); ++k)
    EXPECT_LE(r.runs[r.front[k - 1]].result.length_cells, r.runs[r.front[k]].result.length_cells);
}

TEST(ParetoSweepTest, TripleWallSweepReproducesTheNotesAndItsClasses) {
  const auto scene = test::TripleWall(1);
  const auto model = std::make_shared<DeformationCostModel>(scene.environment, scene.body);
  const std::vector<double> weights = {0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 0.9};
  const ParetoSweepResult r = Sweep(model, kTripleStart, kTripleGoal, weights);
  ASSERT_EQ(r.runs.size(), weights.size());
  // Research notes §7.1, "ours" column (deformation_astar_test checks each p alone; here the
  // sweep must hand each p to its own run and keep the results in order).
  const std::size_t states[] = {55, 55, 57, 61, 70, 72, 75, 80};
  const double cost[] = {1062.0, 651.0, 414.5, 247.5, 16.0, 7.0, 2.5, 0.0};
  const double length[] = {61.46, 64.00, 68.64, 73.02, 88.62, 89.79, 91.45, 94.38};
  std::int64_t expansions = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const ParetoSweepRun& run = r.runs[i];
    EXPECT_EQ(run.p, weights[i]);
    EXPECT_EQ(run.result.path.size(), states[i]) << "p " << run.p;
    EXPECT_EQ(run.result.deformation_cost, cost[i]) << "p " << run.p;
    EXPECT_NEAR(run.result.length_cells, length[i], 0.01) << "p " << run.p;
    EXPECT_GE(run.time_s, 0.0);
    expansions += run.result.expansions;
  }
  EXPECT_EQ(r.total_expansions, expansions);
  ExpectWeightedOptimalAndMonotone(r);
  EXPECT_EQ(r.front.size(), weights.size());  // here even p = 0 is the unique shortest path

  // Obstacles: the three walls in y order, slabs across the grid; wall 1 (like 3) has one
  // empty region for the big opening with its 6×6 notch on top, one for the 3×3 top hole.
  const PassageMap& map = *r.passages;
  ASSERT_EQ(map.obstacles().size(), 3u);
  const int wall_y[3] = {12, 30, 48};
  for (int w = 0; w < 3; ++w) {
    const PassageObstacle& o = map.obstacles()[static_cast<std::size_t>(w)];
    EXPECT_EQ(o.axis, 1);
    EXPECT_EQ(o.slab_min, grid::GridIndex(0, wall_y[w], 0));
    EXPECT_EQ(o.slab_max, grid::GridIndex(29, wall_y[w] + 5, 29));
    EXPECT_EQ(o.regions.size(), w == 1 ? 2u : 3u) << "wall " << w;
  }
  const int opening1 = map.RegionAt(0, {2, 14, 2}), notch1 = map.RegionAt(0, {14, 14, 15});
  EXPECT_EQ(opening1, notch1);
  EXPECT_NE(map.RegionAt(0, {16, 14, 28}), opening1);  // the 3×3 top hole
  EXPECT_EQ(map.RegionAt(0, {2, 20, 2}), -1);          // outside the slab

  // Classes: through walls 1 and 3 (p 0); wall 1, then squeezing the top hole of wall 3
  // (0.01); squeezing all three notches (0.02); notches of walls 1 and 3, wall 2's opening
  // freely (0.05); all three openings freely (0.1 and up).
  const int expected_class[] = {0, 1, 2, 3, 4, 4, 4, 4};
  ASSERT_EQ(r.classes.size(), 5u);
  for (std::size_t i = 0; i < weights.size(); ++i) EXPECT_EQ(r.runs[i].path_class, expected_class[i]) << weights[i];
  for (const ParetoPathClass& c : r.classes) {
    ASSERT_EQ(c.key.size(), 3u) << c.signature;  // each wall passed once
    for (int w = 0; w < 3; ++w) EXPECT_EQ(std::get<0>(c.key[static_cast<std::size_t>(w)]), w) << c.signature;
  }
  const auto region = [&](int c, int w) { return map.regions()[static_cast<std::size_t>(std::get<1>(r.classes[c].key[w]))]; };
  const auto squeezing = [&](int c, int w) { return std::get<2>(r.classes[c].key[w]); };
  EXPECT_FALSE(region(0, 0).empty);
  EXPECT_TRUE(region(0, 1).empty);
  EXPECT_FALSE(region(0, 2).empty);
  EXPECT_TRUE(region(1, 2).empty && squeezing(1, 2));
  EXPECT_EQ(region(1, 2).num_cells, 3 * 6 * 3);  // the top hole of wall 3
  for (int w = 0; w < 3; ++w) {
    EXPECT_TRUE(region(2, w).empty && squeezing(2, w)) << w;
    EXPECT_TRUE(region(4, w).empty && !squeezing(4, w)) << w;
    EXPECT_EQ(std::get<1>(r.classes[3].key[w]), std::get<1>(r.classes[4].key[w]));
  }
  EXPECT_TRUE(squeezing(3, 0) && !squeezing(3, 1) && squeezing(3, 2));
  EXPECT_EQ(r.classes[4].signature, PassageMap::Signature(r.classes[4].key));
  EXPECT_EQ(r.classes[4].runs, (std::vector<std::size_t>{4, 5, 6, 7}));
  EXPECT_EQ(r.classes[4].min_p, 0.1);
  EXPECT_EQ(r.classes[4].max_p, 0.9);
}

// Σ pair costs of the path's contacts in object `id` (1 = cheap half, 2 = dear half).
double CostInObject(const DeformationCostModel& model, const DeformationAStarResult& r, std::uint32_t id) {
  double cost = 0.0;
  for (const Eigen::Isometry3d& X : r.poses)
    for (const deform::PointContact& c : model.ComputeContacts(X))
      if (c.object_id == id && c.cost) cost += *c.cost;
  return cost;
}

TEST(ParetoSweepTest, MultiCostShippedLayoutTakesTheHolesNotTheHalves) {
  // The stored layout (notes §1.10): central 10×5 holes the 9×9×3 L passes with little or no
  // deformation, so beyond p = 0 the holes win and neither half is needed.
  const auto model = ScenarioModel();
  const ParetoSweepResult r = Sweep(model, kMultiStart, kMultiGoal, {0.0, 0.01, 0.05, 0.1, 0.2, 0.5, 0.9});
  ExpectWeightedOptimalAndMonotone(r);
  const PassageMap& map = *r.passages;
  ASSERT_EQ(map.obstacles().size(), 2u);
  // p = 0: straight through the dear half of wall 1 (S 0.5, id 2) — 651 dear point-states.
  const ParetoPathClass& straight = r.classes[static_cast<std::size_t>(r.runs[0].path_class)];
  ASSERT_EQ(straight.key.size(), 2u);
  EXPECT_EQ(map.regions()[static_cast<std::size_t>(std::get<1>(straight.key[0]))].material.object_id, 2u);
  EXPECT_EQ(CostInObject(*model, r.runs[0].result, 2), 325.5);
  double last_dear = INFINITY;
  for (const ParetoSweepRun& run : r.runs) {
    const double dear = CostInObject(*model, run.result, 2);
    EXPECT_EQ(CostInObject(*model, run.result, 1), 0.0) << "p " << run.p;
    EXPECT_EQ(dear, run.result.deformation_cost) << "p " << run.p;
    EXPECT_LE(dear, last_dear) << "p " << run.p;
    last_dear = dear;
    if (run.p > 0.0) {
      for (const auto& visit : r.classes[static_cast<std::size_t>(run.path_class)].key)
        EXPECT_TRUE(map.regions()[static_cast<std::size_t>(std::get<1>(visit))].empty) << "p " << run.p;
    }
  }
  EXPECT_EQ(r.runs.back().result.deformation_cost, 0.0);
}

TEST(ParetoSweepTest, MultiCostWithClosedHolesPrefersTheCheapHalvesAsPGrows) {
  // The holes filled with the dear material: every path deforms both walls, and the larger p,
  // the more of that deformation moves into the cheap halves (x < 15 in wall 1, x >= 15 in
  // wall 2), which lie off the straight line.
  const auto model = ScenarioModel({"pliant.box.wall1_hole:material=dear", "pliant.box.wall2_hole:material=dear"});
  const ParetoSweepResult r =
      Sweep(model, kMultiStart, kMultiGoal, EvenWeights(20));
  ExpectWeightedOptimalAndMonotone(r);
  double last_fraction = -1.0;
  for (const ParetoSweepRun& run : r.runs) {
    const double cheap = CostInObject(*model, run.result, 1), dear = CostInObject(*model, run.result, 2);
    EXPECT_EQ(cheap + dear, run.result.deformation_cost) << "p " << run.p;
    const double cheap_states = cheap / 0.25, dear_states = dear / 0.5;  // point-states in each half
    const double fraction = cheap_states / (cheap_states + dear_states);
    std::printf("[multi_cost closed] p %.2f  deformation %.2f  length %.3f  cheap fraction %.4f\n", run.p,
                run.result.deformation_cost, run.result.length_cells, fraction);
    EXPECT_GE(fraction, last_fraction) << "p " << run.p;
    last_fraction = fraction;
    if (run.p == 0.0) {
      EXPECT_EQ(fraction, 0.0);
    }
    if (run.p >= 0.5) {
      EXPECT_EQ(fraction, 1.0) << "p " << run.p;
    }
  }
  // At large p both walls are crossed with the centre in cheap material.
  const ParetoPathClass& c = r.classes[static_cast<std::size_t>(r.runs.back().path_class)];
  ASSERT_EQ(c.key.size(), 2u);
  for (const auto& visit : c.key)
    EXPECT_EQ(r.passages->regions()[static_cast<std::size_t>(std::get<1>(visit))].material.object_id, 1u);
}

TEST(ParetoSweepTest, FrontOfHandMadeRuns) {
  ParetoSweepResult r;
  const auto add = [&](double p, double length, double deformation, bool solved = true) {
    ParetoSweepRun run;
    run.p = p;
    run.result.status = solved ? DeformationAStarStatus::kSolved : DeformationAStarStatus::kNoPath;
    run.result.length_cells = length;
    run.result.deformation_cost = deformation;
    r.runs.push_back(run);
  };
  add(0.0, 10.0, 7.0);             // weakly dominated by the next (same length, less deformation)
  add(0.1, 10.0, 5.0);             // front
  add(0.2, 12.0, 5.0);             // dominated
  add(0.3, 12.0, 1.0);             // front
  add(0.4, 12.0 + 1e-12, 1.0);     // equal within tolerance: front too
  add(0.5, 20.0, 0.0);             // front
  add(0.6, 1.0, 0.0, false);       // unsolved: never on the front, dominates nothing
  ComputeParetoFront(&r);
  EXPECT_EQ(r.front, (std::vector<std::size_t>{1, 3, 4, 5}));
  EXPECT_FALSE(r.runs[6].on_front);
  EXPECT_TRUE(ParetoDominates(1.0, 1.0, 1.0, 2.0));
  EXPECT_FALSE(ParetoDominates(1.0, 1.0, 1.0, 1.0));
  EXPECT_FALSE(ParetoDominates(1.0, 2.0, 2.0, 1.0));
  EXPECT_THROW(ComputeParetoFront(nullptr), std::invalid_argument);
}

TEST(ParetoSweepTest, PassageMapSeparatesHolesAndIgnoresShifts) {
  // A 12×9×12 grid with a soft wall at y ∈ [4, 6) and two 3×3 holes (x 2–4 and 7–9, z 4–6).
  const double res = 0.1;
  auto env = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), res, {12, 9, 12}), deform::DeformationVoxel::Empty());
  for (int z = 0; z < 12; ++z)
    for (int y = 4; y < 6; ++y)
      for (int x = 0; x < 12; ++x) {
        const bool hole = z >= 4 && z <= 6 && ((x >= 2 && x <= 4) || (x >= 7 && x <= 9));
        if (!hole) (*env)[env->geometry().LinearIndex({x, y, z})] = test::Soft(1);
      }
  const PassageMap map(*env);
  ASSERT_EQ(map.obstacles().size(), 1u);
  EXPECT_EQ(map.obstacles()[0].regions.size(), 3u);  // material, hole A, hole B
  const auto straight = [](int x, int z) {
    std::vector<LatticeState> path;
    for (int y = 0; y < 9; ++y) path.push_back({grid::GridIndex(x, y, z), 0});
    return path;
  };
  const std::vector<double> free(9, 0.0);
  const PathClassKey a = PassageMap::Key(map.Classify(straight(3, 5), free));
  EXPECT_EQ(a, PassageMap::Key(map.Classify(straight(2, 4), free)));   // shifted inside hole A
  EXPECT_NE(a, PassageMap::Key(map.Classify(straight(8, 5), free)));   // hole B
  EXPECT_NE(a, PassageMap::Key(map.Classify(straight(0, 0), free)));   // through the material
  std::vector<double> squeeze(9, 0.0);
  squeeze[4] = squeeze[5] = 1.0;
  const std::vector<Passage> s = map.Classify(straight(3, 5), squeeze);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].squeezing);
  EXPECT_EQ(s[0].first_state, 4u);
  EXPECT_EQ(s[0].last_state, 5u);
  EXPECT_EQ(PassageMap::Signature(PassageMap::Key(s)).back(), '~');
  EXPECT_EQ(PassageMap::Signature({}), "-");
  EXPECT_TRUE(map.Classify(std::vector<LatticeState>{{grid::GridIndex(0, 0, 0), 0}}, {0.0}).empty());
  EXPECT_THROW(map.Classify(straight(3, 5), {0.0}), std::invalid_argument);
  EXPECT_NE(map.DescribeKey(a).find("empty region"), std::string::npos);
}

TEST(ParetoSweepTest, RejectsBadSweepInputs) {
  const auto scene = test::TripleWall(1);
  const auto model = std::make_shared<DeformationCostModel>(scene.environment, scene.body);
  ParetoSweepParams params;
  EXPECT_THROW(RunParetoSweep(model, kTripleStart, kTripleGoal, params), std::invalid_argument);  // no weights
  params.pareto_weights = {0.5, 1.5};
  EXPECT_THROW(RunParetoSweep(model, kTripleStart, kTripleGoal, params), std::invalid_argument);
  params.pareto_weights = {0.5};
  EXPECT_THROW(RunParetoSweep(nullptr, kTripleStart, kTripleGoal, params), std::invalid_argument);
  EXPECT_THROW(RunParetoSweep(model, {grid::GridIndex(40, 0, 0), 0}, kTripleGoal, params), std::invalid_argument);
  // Infeasible goal: the run is kept, unsolved, in no class and off the front.
  const ParetoSweepResult r = RunParetoSweep(model, kTripleStart, {grid::GridIndex(6, 65, 24), 0}, params);
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].result.status, DeformationAStarStatus::kGoalInfeasible);
  EXPECT_EQ(r.runs[0].path_class, -1);
  EXPECT_TRUE(r.classes.empty());
  EXPECT_TRUE(r.front.empty());
}

}  // namespace
}  // namespace pliant::planning
