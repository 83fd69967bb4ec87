// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// grid::BuildSignedDistanceField (two exact Felzenszwalb–Huttenlocher EDTs, Theory of
/// Computing 8(19), 2012) on 100³ and 256³ grids of random boxes, with 1 and 2 threads.
/// Also the three EDT passes alone on a preallocated buffer. Prints the 2-thread speed-ups
/// at the end of the run (wall time).
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <pliant/core/random.h>
#include <pliant/grid.h>

#include "ratio_reporter.h"

namespace pliant::bench {
namespace {

/// An n³ occupancy grid (1 = occupied) with 40 random axis-aligned boxes, edges 4–25 % of n.
std::shared_ptr<const grid::VoxelGrid<std::uint8_t>> RandomBoxes(int n, std::uint64_t seed = 3) {
  auto g = std::make_shared<grid::VoxelGrid<std::uint8_t>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), 0.01, grid::GridIndex::Constant(n)), std::uint8_t{0});
  core::Rng rng(seed);
  for (int b = 0; b < 40; ++b) {
    grid::GridIndex lo, hi;
    for (int a = 0; a < 3; ++a) {
      const int size = static_cast<int>(rng.UniformInt(n / 25 + 1, n / 4));
      lo[a] = static_cast<int>(rng.UniformInt(0, n - size));
      hi[a] = lo[a] + size;
    }
    for (int z = lo.z(); z < hi.z(); ++z)
      for (int y = lo.y(); y < hi.y(); ++y)
        for (int x = lo.x(); x < hi.x(); ++x) g->mutable_at({x, y, z}) = 1;
  }
  return g;
}

const grid::VoxelGrid<std::uint8_t>& Scene(int n) {
  static std::map<int, std::shared_ptr<const grid::VoxelGrid<std::uint8_t>>> scenes;
  auto& s = scenes[n];
  if (!s) s = RandomBoxes(n);
  return *s;
}

void BM_BuildSdf(benchmark::State& state, int n, int threads) {
  const grid::VoxelGrid<std::uint8_t>& scene = Scene(n);
  grid::SdfParams params;
  params.num_threads = threads;
  for (auto _ : state) {
    grid::SignedDistanceField sdf = grid::BuildSignedDistanceField(scene, [](std::uint8_t v) { return v != 0; }, params);
    benchmark::DoNotOptimize(sdf.distances().data());
  }
  state.counters["ns_per_voxel"] = benchmark::Counter(static_cast<double>(scene.num_cells()),
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
}

/// The three EDT passes alone (grid::internal::DistanceTransformAxis) on a preallocated,
/// refilled buffer: the algorithm without the first-touch page faults of fresh allocations.
void BM_EdtPasses(benchmark::State& state, int n, int threads) {
  const grid::VoxelGrid<std::uint8_t>& scene = Scene(n);
  std::vector<float> values(static_cast<std::size_t>(scene.num_cells()));
  for (auto _ : state) {
    state.PauseTiming();
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = scene.values()[i] ? 0.0f : std::numeric_limits<float>::infinity();
    state.ResumeTiming();
    for (int axis = 0; axis < 3; ++axis)
      grid::internal::DistanceTransformAxis(scene.geometry().dims(), axis, threads, &values);
    benchmark::DoNotOptimize(values.data());
  }
  state.counters["ns_per_voxel"] = benchmark::Counter(static_cast<double>(scene.num_cells()),
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
}

}  // namespace
}  // namespace pliant::bench

int main(int argc, char** argv) {
  using namespace pliant::bench;
  std::vector<RatioSpec> ratios;
  for (const int n : {100, 256}) {
    for (const int threads : {1, 2}) {
      const std::string name = "BuildSdf/" + std::to_string(n) + "/threads:" + std::to_string(threads);
      benchmark::RegisterBenchmark(name.c_str(), BM_BuildSdf, n, threads)->Unit(benchmark::kMillisecond)->UseRealTime();
    }
    for (const int threads : {1, 2}) {
      const std::string name = "EdtPasses/" + std::to_string(n) + "/threads:" + std::to_string(threads);
      benchmark::RegisterBenchmark(name.c_str(), BM_EdtPasses, n, threads)->Unit(benchmark::kMillisecond)->UseRealTime();
    }
    for (const std::string kind : {"BuildSdf", "EdtPasses"}) {
      const std::string prefix = kind + "/" + std::to_string(n) + "/threads:";
      ratios.push_back({kind + " 2-thread speed-up (" + std::to_string(n) + "^3)", prefix + "1", prefix + "2"});
    }
  }
  return RunWithRatios(argc, argv, std::move(ratios));
}
