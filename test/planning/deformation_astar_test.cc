// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the Pareto-weighted lattice A*: the triple-wall sweep of research notes §7.1 ("ours"
/// column), exactness against brute-force Dijkstra on the weighted objective, and edge cases.
#include <pliant/planning.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/random.h>
#include <support/test_scenes.h>

namespace pliant::planning {
namespace {

using Status = DeformationAStarStatus;

std::shared_ptr<const deform::DeformationCostModel> Model(const test::TestScene& scene) {
  return std::make_shared<deform::DeformationCostModel>(scene.environment, scene.body);
}

const LatticeState kStart{grid::GridIndex(24, 6, 24), 0};
const LatticeState kGoal{grid::GridIndex(6, 60, 24), 0};

DeformationAStarResult PlanTripleWall(const std::shared_ptr<const deform::DeformationCostModel>& model, double p,
                                      int neighbourhood = 0) {
  DeformationAStarParams params;
  params.pareto_weight = p;
  params.neighbourhood = neighbourhood;
  return DeformationAStar(model, params).Plan(kStart, kGoal);
}

struct SweepRow {
  double p;
  std::size_t states;
  double cost;
  double length_voxels;
};

// Research notes §7.1, "ours" column (exact weighted-sum optimum, binary heap, doubles).
const SweepRow kTripleWallSweep[] = {
    {0.0, 55, 1062.0, 61.46}, {0.01, 55, 651.0, 64.00}, {0.02, 57, 414.5, 68.64}, {0.05, 61, 247.5, 73.02},
    {0.1, 70, 16.0, 88.62},   {0.2, 72, 7.0, 89.79},    {0.5, 75, 2.5, 91.45},    {0.9, 80, 0.0, 94.38},
};

TEST(DeformationAStarTest, TripleWallParetoSweepMatchesResearchNotes) {
  const auto model = Model(test::TripleWall(1));
  for (const SweepRow& row : kTripleWallSweep) {
    const DeformationAStarResult r = PlanTripleWall(model, row.p);
    ASSERT_EQ(r.status, Status::kSolved) << "p " << row.p;
    std::printf("[astar] p %.2f  states %zu  cost %.1f  length %.4f voxels  expansions %lld\n", row.p, r.path.size(),
                r.deformation_cost, r.length / 0.008, static_cast<long long>(r.expansions));
    EXPECT_EQ(r.path.size(), row.states) << "p " << row.p;
    EXPECT_EQ(r.deformation_cost, row.cost) << "p " << row.p;
    EXPECT_NEAR(r.length / 0.008, row.length_voxels, 0.01) << "p " << row.p;
    EXPECT_NEAR(r.length_cells, r.length / 0.008, 1e-9);
    EXPECT_EQ(r.path.front(), kStart);
    EXPECT_EQ(r.path.back(), kGoal);
    ASSERT_EQ(r.poses.size(), r.path.size());
    // The reported cost and length are those of the returned path.
    double cost = 0.0, length = 0.0;
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      const deform::StateCost c = model->EvaluateState(r.poses[i]);
      ASSERT_TRUE(c.feasible) << "state " << i;
      cost += c.cost;
      if (i > 0) {
        const Eigen::Vector3i d = r.path[i].cell - r.path[i - 1].cell;
        ASSERT_EQ(d.cwiseAbs().maxCoeff(), 1);
        length += d.cast<double>().norm();
      }
    }
    EXPECT_EQ(cost, r.deformation_cost);
    EXPECT_NEAR(length, r.length_cells, 1e-9);
    EXPECT_DOUBLE_EQ(r.objective, (1.0 - row.p) * r.length_cells + row.p * r.deformation_cost);
  }
}

TEST(DeformationAStarTest, OptionsOneTwoThreeGiveIdenticalResults) {
  const auto m1 = Model(test::TripleWall(1)), m2 = Model(test::TripleWall(2)), m3 = Model(test::TripleWall(3));
  for (double p : {0.0, 0.05, 0.2}) {
    const DeformationAStarResult r1 = PlanTripleWall(m1, p), r2 = PlanTripleWall(m2, p), r3 = PlanTripleWall(m3, p);
    ASSERT_TRUE(r1.solved() && r2.solved() && r3.solved()) << p;
    EXPECT_EQ(r1.deformation_cost, r2.deformation_cost) << p;
    EXPECT_EQ(r1.deformation_cost, r3.deformation_cost) << p;
    EXPECT_EQ(r1.length_cells, r2.length_cells) << p;
    EXPECT_EQ(r1.length_cells, r3.length_cells) << p;
    EXPECT_EQ(r1.path.size(), r2.path.size()) << p;
    EXPECT_EQ(r1.path.size(), r3.path.size()) << p;
  }
}

// Plain Dijkstra on length over the feasible 26-neighbour lattice (no deformation at all).
double ShortestFeasibleLengthCells(const deform::DeformationCostModel& model, const LatticeState& start,
                                   const LatticeState& goal) {
  const grid::GridGeometry& g = model.environment().geometry();
  std::vector<double> dist(static_cast<std::size_t>(g.num_cells()), std::numeric_limits<double>::infinity());
  std::vector<signed char> feasible(dist.size(), -1);
  const auto is_feasible = [&](const grid::GridIndex& c) {
    signed char& f = feasible[static_cast<std::size_t>(g.LinearIndex(c))];
    if (f < 0) f = model.IsFeasible(Eigen::Isometry3d(Eigen::Translation3d(g.CellCenter(c)))) ? 1 : 0;
    return f == 1;
  };
  using Item = std::pair<double, std::int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[static_cast<std::size_t>(g.LinearIndex(start.cell))] = 0.0;
  open.push({0.0, g.LinearIndex(start.cell)});
  while (!open.empty()) {
    const auto [d, id] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(id)]) continue;
    const grid::GridIndex c = g.IndexOf(id);
    if (c == goal.cell) return d;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const grid::GridIndex n = c + grid::GridIndex(dx, dy, dz);
          if ((dx == 0 && dy == 0 && dz == 0) || !g.Contains(n) || !is_feasible(n)) continue;
          const double nd = d + std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz));
          const std::int64_t nid = g.LinearIndex(n);
          if (nd < dist[static_cast<std::size_t>(nid)]) {
            dist[static_cast<std::size_t>(nid)] = nd;
            open.push({nd, nid});
          }
        }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(DeformationAStarTest, ZeroWeightIsTheShortestFeasiblePath) {
  for (int option : {0, 1}) {
    const auto model = Model(test::TripleWall(option));
    const DeformationAStarResult r = PlanTripleWall(model, 0.0);
    ASSERT_TRUE(r.solved()) << option;
    EXPECT_NEAR(r.length_cells, ShortestFeasibleLengthCells(*model, kStart, kGoal), 1e-9) << option;
  }
}

TEST(DeformationAStarTest, SixNeighbourhoodUsesFaceStepsOnly) {
  const auto model = Model(test::TripleWall(1));
  const DeformationAStarResult r = PlanTripleWall(model, 0.0, 6);
  ASSERT_TRUE(r.solved());
  EXPECT_DOUBLE_EQ(r.length_cells, 18.0 + 54.0);  // Manhattan distance, walls are soft
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_EQ((r.path[i].cell - r.path[i - 1].cell).cwiseAbs().sum(), 1);
}

// A small random scene: empty, soft (random S, D) and rigid cells; a 3-point rigid body.
std::shared_ptr<const deform::DeformationCostModel> RandomModel(std::uint64_t seed, const grid::GridIndex& dims) {
  core::Rng rng(seed);
  auto env = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), 0.1, dims), deform::DeformationVoxel::Empty());
  for (std::int64_t i = 0; i < env->geometry().num_cells(); ++i) {
    const double u = rng.Uniform(0.0, 1.0);
    if (u < 0.1) env->mutable_data()[i] = test::Rigid(1);
    else if (u < 0.5)
      env->mutable_data()[i] = deform::DeformationVoxel{static_cast<float>(rng.Uniform(0.2, 1.0)),
                                static_cast<float>(0.25 * static_cast<double>(rng.UniformInt(1, 8))), 2};
  }
  auto body = std::make_shared<deform::PointBody>(
      std::vector<Eigen::Vector3d>{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0, 0.1, 0)},
      std::vector<deform::DeformationVoxel>(3, test::Rigid(0)));
  return std::make_shared<deform::DeformationCostModel>(env, body);
}

// Brute-force Dijkstra on the weighted objective over every lattice state (independent
// neighbour enumeration; the planner is used only for Pose()).
double BruteForceObjective(const DeformationAStar& astar, const LatticeState& start, const LatticeState& goal) {
  const double p = astar.params().pareto_weight;
  const bool se2 = astar.params().lattice == LatticeKind::kSE2;
  const int k_max = astar.max_yaw_index();
  const grid::GridGeometry& g = astar.model().environment().geometry();
  const auto key = [](const LatticeState& s) {
    return std::make_tuple(s.cell.x(), s.cell.y(), s.cell.z(), s.yaw_index);
  };
  std::map<std::tuple<int, int, int, int>, std::optional<double>> state_costs;  // each state evaluated once
  const auto cost = [&](const LatticeState& s) -> std::optional<double> {
    const auto it = state_costs.find(key(s));
    if (it != state_costs.end()) return it->second;
    const deform::StateCost c = astar.model().EvaluateState(astar.Pose(s));
    return state_costs[key(s)] = c.feasible ? std::optional<double>(c.cost) : std::nullopt;
  };
  std::map<std::tuple<int, int, int, int>, double> dist;
  using Item = std::pair<double, std::tuple<int, int, int, int>>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const std::optional<double> c0 = cost(start);
  if (!c0) return -1.0;
  dist[key(start)] = p * *c0;
  open.push({p * *c0, key(start)});
  while (!open.empty()) {
    const auto [d, k] = open.top();
    open.pop();
    if (d > dist[k]) continue;
    const LatticeState s{grid::GridIndex(std::get<0>(k), std::get<1>(k), std::get<2>(k)), std::get<3>(k)};
    if (s == goal) return d;
    for (int dz = se2 ? 0 : -1; dz <= (se2 ? 0 : 1); ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          for (int dk = se2 ? -1 : 0; dk <= (se2 ? 1 : 0); ++dk) {
            const LatticeState t{s.cell + grid::GridIndex(dx, dy, dz), s.yaw_index + dk};
            if ((dx == 0 && dy == 0 && dz == 0 && dk == 0) || !g.Contains(t.cell) || std::abs(t.yaw_index) > k_max)
              continue;
            const std::optional<double> c = cost(t);
            if (!c) continue;
            const double step = std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz)) +
                                astar.params().yaw_step_length * std::abs(dk);
            const double nd = d + (1.0 - p) * step + p * *c;
            auto it = dist.find(key(t));
            if (it == dist.end() || nd < it->second) {
              dist[key(t)] = nd;
              open.push({nd, key(t)});
            }
          }
  }
  return -1.0;
}

TEST(DeformationAStarTest, ExactOptimumOfTheWeightedObjectiveOnRandomGrids) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto model = RandomModel(seed, {7, 7, 4});
    for (LatticeKind kind : {LatticeKind::kTranslation3, LatticeKind::kSE2}) {
      for (double p : {0.0, 0.1, 0.3, 0.7, 1.0}) {
        DeformationAStarParams params;
        params.pareto_weight = p;
        params.lattice = kind;
        params.yaw_step = 3.14159265358979323846 / 4.0;
        params.yaw_step_length = 0.7;
        const DeformationAStar astar(model, params);
        const LatticeState start{grid::GridIndex(1, 1, 1), 0}, goal{grid::GridIndex(5, 5, 1), kind == LatticeKind::kSE2 ? 1 : 0};
        const DeformationAStarResult r = astar.Plan(start, goal);
        const double expected = BruteForceObjective(astar, start, goal);
        if (expected < 0.0) {
          EXPECT_FALSE(r.solved()) << "seed " << seed << " p " << p;
          continue;
        }
        ASSERT_TRUE(r.solved()) << "seed " << seed << " p " << p;
        ++solved;
        EXPECT_NEAR(r.objective, expected, 1e-9) << "seed " << seed << " p " << p;
      }
    }
  }
  EXPECT_GE(solved, 20);
}

// The thesis' triple wall in full (30 × 66 × 30 lattice, 26 neighbours): the A* reaches the
// optimum an independent Dijkstra over every lattice state finds, across the Pareto sweep.
TEST(DeformationAStarTest, TripleWallOptimumMatchesAnIndependentDijkstra) {
  const auto model = Model(test::TripleWall(1));
  for (double p : {0.0, 0.05, 0.5, 0.9}) {
    DeformationAStarParams params;
    params.pareto_weight = p;
    const DeformationAStar astar(model, params);
    const DeformationAStarResult r = astar.Plan(kStart, kGoal);
    ASSERT_TRUE(r.solved()) << "p " << p;
    const double expected = BruteForceObjective(astar, kStart, kGoal);
    ASSERT_GE(expected, 0.0) << "p " << p;
    EXPECT_NEAR(r.objective, expected, 1e-9 * (1.0 + expected)) << "p " << p;
  }
}

TEST(DeformationAStarTest, SE2LatticeTurnsWithinTheYawLimit) {
  const auto model = RandomModel(3, {9, 9, 3});
  DeformationAStarParams params;
  params.lattice = LatticeKind::kSE2;
  params.pareto_weight = 0.0;
  const DeformationAStar astar(std::make_shared<deform::DeformationCostModel>(
                                   std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
                                       model->environment().geometry(), deform::DeformationVoxel::Empty()),
                                   std::make_shared<deform::PointBody>(model->body())),
                               params);
  EXPECT_EQ(astar.max_yaw_index(), 4);
  // Empty grid: the optimum is the straight line plus one unit per yaw step (in parallel).
  const DeformationAStarResult r = astar.Plan({grid::GridIndex(1, 1, 1), -4}, {grid::GridIndex(7, 1, 1), 4});
  ASSERT_TRUE(r.solved());
  EXPECT_NEAR(r.length_cells, 6.0 + 8.0, 1e-9);
  for (const LatticeState& s : r.path) EXPECT_LE(std::abs(s.yaw_index), 4);
  EXPECT_NEAR(Eigen::AngleAxisd(r.poses.back().linear()).angle(), 3.14159265358979323846 / 2.0, 1e-12);
  EXPECT_THROW(astar.Plan({grid::GridIndex(1, 1, 1), 5}, {grid::GridIndex(7, 1, 1), 0}), std::invalid_argument);
  EXPECT_THROW(astar.Plan({grid::GridIndex(1, 1, 1), 0}, {grid::GridIndex(7, 1, 2), 0}), std::invalid_argument);
}

TEST(DeformationAStarTest, WeightOneIsUniformCostOnDeformation) {
  const auto model = Model(test::TripleWall(1));
  const DeformationAStarResult r = PlanTripleWall(model, 1.0);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.deformation_cost, 0.0);  // a deformation-free route exists (p = 0.9 finds one)
  EXPECT_EQ(r.objective, 0.0);
}

TEST(DeformationAStarTest, InfeasibleEndsAndBadInputs) {
  const auto model = Model(test::TripleWall(0));
  DeformationAStarParams params;
  const DeformationAStar astar(model, params);
  // Inside rigid wall 1 (y 12–17, z 24): infeasible start; at the grid edge: body out of bounds.
  EXPECT_EQ(astar.Plan({grid::GridIndex(24, 14, 24), 0}, kGoal).status, Status::kStartInfeasible);
  EXPECT_EQ(astar.Plan(kStart, {grid::GridIndex(6, 65, 24), 0}).status, Status::kGoalInfeasible);
  EXPECT_THROW(astar.Plan({grid::GridIndex(30, 6, 24), 0}, kGoal), std::invalid_argument);
  EXPECT_THROW(astar.Plan(kStart, {grid::GridIndex(6, 60, 24), 1}), std::invalid_argument);
  params.pareto_weight = 1.5;
  EXPECT_THROW(DeformationAStar(model, params), std::invalid_argument);
  params.pareto_weight = 0.5;
  params.neighbourhood = 8;
  EXPECT_THROW(DeformationAStar(model, params), std::invalid_argument);
  EXPECT_THROW(DeformationAStar(nullptr), std::invalid_argument);
  // Same start and goal: a one-state path paying that state once.
  const DeformationAStarResult same = astar.Plan(kStart, kStart);
  ASSERT_TRUE(same.solved());
  EXPECT_EQ(same.path.size(), 1u);
  EXPECT_EQ(same.length_cells, 0.0);
}

TEST(DeformationAStarTest, TerminationCallbackStopsTheSearch) {
  const auto model = Model(test::TripleWall(1));
  DeformationAStarParams params;
  params.pareto_weight = 0.5;
  params.termination_check_interval = 10;
  std::atomic<int> polls{0};
  DeformationAStarCallbacks callbacks;
  callbacks.should_stop = [&] { return ++polls >= 3; };
  const DeformationAStarResult r = DeformationAStar(model, params).Plan(kStart, kGoal, callbacks);
  EXPECT_EQ(r.status, Status::kTerminated);
  EXPECT_EQ(polls.load(), 3);
  EXPECT_EQ(r.expansions, 30);
  EXPECT_TRUE(r.path.empty());
}

TEST(DeformationAStarTest, PoseFilterRemovesStates) {
  const auto model = Model(test::TripleWall(1));
  DeformationAStarCallbacks callbacks;
  callbacks.accept_pose = [](const Eigen::Isometry3d& X) { return X.translation().z() < 25 * 0.008; };
  DeformationAStarParams params;
  params.pareto_weight = 0.9;
  const DeformationAStarResult r = DeformationAStar(model, params).Plan(kStart, kGoal, callbacks);
  ASSERT_TRUE(r.solved());
  for (const LatticeState& s : r.path) EXPECT_LE(s.cell.z(), 24);
}

}  // namespace
}  // namespace pliant::planning
