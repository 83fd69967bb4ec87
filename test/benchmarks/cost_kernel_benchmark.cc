// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// DeformationCostModel::EvaluateState (Phillips-Grafflin 2017, Eq. 3.1 summed over the body)
/// versus the bare minimum any voxel cost lookup must do: transform, index, bounds test, one
/// gather, sum. Prints ours/bare ratios at the end of the run.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "benchmark_scenes.h"
#include "paired_timer.h"
#include "ratio_reporter.h"

namespace pliant::bench {
namespace {

/// Everything a benchmark needs, built once.
struct Fixture {
  std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> environment = MakeEnvironment();
  std::shared_ptr<deform::PointBody> body = MakeBody();
  deform::DeformationCostModel model{environment, body};
  std::vector<Eigen::Isometry3d> walk = RandomWalkPoses();
  std::vector<Eigen::Isometry3d> uniform = UniformPoses();
  // The feasible poses of each set: EvaluateState stops early on infeasible states, so these
  // sets measure the full per-point loop against the bare loop.
  std::vector<Eigen::Isometry3d> walk_feasible = Feasible(walk);
  std::vector<Eigen::Isometry3d> uniform_feasible = Feasible(uniform);
  const std::vector<Eigen::Isometry3d>& poses(const std::string& set) const {
    if (set == "walk") return walk;
    if (set == "uniform") return uniform;
    return set == "walk_feasible" ? walk_feasible : uniform_feasible;
  }
  std::vector<Eigen::Isometry3d> Feasible(const std::vector<Eigen::Isometry3d>& all) const {
    std::vector<Eigen::Isometry3d> out;
    for (const auto& X : all)
      if (model.IsFeasible(X)) out.push_back(X);
    return out;
  }
};

const Fixture& GetFixture() {
  static const Fixture fixture;
  return fixture;
}

/// Pose in grid cell units, in floats: u = A·p + b (the grid is at the world origin).
struct BarePose {
  float a[9], b[3];
  explicit BarePose(const Eigen::Isometry3d& X) {
    const float inv = static_cast<float>(1.0 / kResolution);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) a[3 * r + c] = static_cast<float>(X.linear()(r, c)) * inv;
      b[r] = static_cast<float>(X.translation()[r]) * inv;
    }
  }
};

/// The idiomatic loop: skip points outside the grid with an if.
float BareGatherBranchy(const Eigen::Isometry3d& X, const deform::PointBody& body,
                        const grid::VoxelGrid<deform::DeformationVoxel>& env) {
  const BarePose p(X);
  const grid::GridIndex& dims = env.geometry().dims();
  const int nx = dims.x(), ny = dims.y();
  const float fx = static_cast<float>(dims.x()), fy = static_cast<float>(dims.y()), fz = static_cast<float>(dims.z());
  const float* __restrict x = body.x();
  const float* __restrict y = body.y();
  const float* __restrict z = body.z();
  const deform::DeformationVoxel* __restrict voxels = env.data();
  float sum = 0.0f;
  for (int i = 0, n = body.size(); i < n; ++i) {
    const float ux = p.a[0] * x[i] + p.a[1] * y[i] + p.a[2] * z[i] + p.b[0];
    const float uy = p.a[3] * x[i] + p.a[4] * y[i] + p.a[5] * z[i] + p.b[1];
    const float uz = p.a[6] * x[i] + p.a[7] * y[i] + p.a[8] * z[i] + p.b[2];
    if (ux >= 0.0f && uy >= 0.0f && uz >= 0.0f && ux < fx && uy < fy && uz < fz)
      sum += voxels[static_cast<int>(ux) + nx * (static_cast<int>(uy) + ny * static_cast<int>(uz))].sensitivity;
  }
  return sum;
}

/// The same without a data-dependent branch: index 0 for outside points, select afterwards.
float BareGatherBranchless(const Eigen::Isometry3d& X, const deform::PointBody& body,
                           const grid::VoxelGrid<deform::DeformationVoxel>& env) {
  const BarePose p(X);
  const grid::GridIndex& dims = env.geometry().dims();
  const int nx = dims.x(), ny = dims.y();
  const float fx = static_cast<float>(dims.x()), fy = static_cast<float>(dims.y()), fz = static_cast<float>(dims.z());
  const float* __restrict x = body.x();
  const float* __restrict y = body.y();
  const float* __restrict z = body.z();
  const deform::DeformationVoxel* __restrict voxels = env.data();
  float sum = 0.0f;
  for (int i = 0, n = body.size(); i < n; ++i) {
    const float ux = p.a[0] * x[i] + p.a[1] * y[i] + p.a[2] * z[i] + p.b[0];
    const float uy = p.a[3] * x[i] + p.a[4] * y[i] + p.a[5] * z[i] + p.b[1];
    const float uz = p.a[6] * x[i] + p.a[7] * y[i] + p.a[8] * z[i] + p.b[2];
    const bool in = (ux >= 0.0f) & (uy >= 0.0f) & (uz >= 0.0f) & (ux < fx) & (uy < fy) & (uz < fz);
    const int cell = in ? static_cast<int>(ux) + nx * (static_cast<int>(uy) + ny * static_cast<int>(uz)) : 0;
    const float s = voxels[cell].sensitivity;
    sum += in ? s : 0.0f;
  }
  return sum;
}

void SetPointCounters(benchmark::State& state, int points) {
  state.counters["per_point"] =
      benchmark::Counter(points, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Ours(benchmark::State& state, const std::string& set) {
  const Fixture& f = GetFixture();
  const std::vector<Eigen::Isometry3d>& poses = f.poses(set);
  std::size_t k = 0;
  int feasible = 0;
  for (auto _ : state) {
    const deform::StateCost c = f.model.EvaluateState(poses[k]);
    benchmark::DoNotOptimize(c);
    feasible += c.feasible ? 1 : 0;
    k = (k + 1) % poses.size();
  }
  SetPointCounters(state, f.body->size());
  state.counters["feasible_frac"] = static_cast<double>(feasible) / static_cast<double>(state.iterations());
}

template <float (*Gather)(const Eigen::Isometry3d&, const deform::PointBody&,
                          const grid::VoxelGrid<deform::DeformationVoxel>&)>
void BM_Bare(benchmark::State& state, const std::string& set) {
  const Fixture& f = GetFixture();
  const std::vector<Eigen::Isometry3d>& poses = f.poses(set);
  std::size_t k = 0;
  for (auto _ : state) {
    const float s = Gather(poses[k], *f.body, *f.environment);
    benchmark::DoNotOptimize(s);
    k = (k + 1) % poses.size();
  }
  SetPointCounters(state, f.body->size());
}

/// Ours and both bare loops interleaved in blocks of 256 poses; the headline ratios.
void BM_Paired(benchmark::State& state, const std::string& set) {
  const Fixture& f = GetFixture();
  const std::vector<Contender> contenders = {
      {"Ours",
       [&f](const Eigen::Isometry3d& X) {
         const deform::StateCost c = f.model.EvaluateState(X);
         return c.cost + c.num_infeasible_points + c.num_out_of_bounds_points;
       }},
      {"OursSse2",
       [&f](const Eigen::Isometry3d& X) {
         const deform::StateCost c =
             deform::internal::EvaluateStateKernel(f.model, X, deform::internal::StateKernelPath::kLanes4);
         return c.cost + c.num_infeasible_points + c.num_out_of_bounds_points;
       }},
      {"BareBranchless", [&f](const Eigen::Isometry3d& X) { return BareGatherBranchless(X, *f.body, *f.environment); }},
      {"BareBranchy", [&f](const Eigen::Isometry3d& X) { return BareGatherBranchy(X, *f.body, *f.environment); }},
  };
  RunPaired(state, f.poses(set), contenders, {{0, 2}, {0, 3}, {1, 2}, {1, 3}}, 256);
  state.counters["Ours_ns_per_point"] = state.counters["Ours_ns"].value / f.body->size();
  state.counters["OursSse2_ns_per_point"] = state.counters["OursSse2_ns"].value / f.body->size();
}

}  // namespace
}  // namespace pliant::bench

int main(int argc, char** argv) {
  using namespace pliant::bench;
  std::vector<RatioSpec> ratios;
  for (const std::string set : {"walk", "uniform", "walk_feasible", "uniform_feasible"})
    benchmark::RegisterBenchmark(("Paired/" + set).c_str(), BM_Paired, set)->Unit(benchmark::kMillisecond)->MinTime(1.0);
  for (const std::string set : {"walk", "uniform", "walk_feasible", "uniform_feasible"}) {
    benchmark::RegisterBenchmark(("Ours/" + set).c_str(), BM_Ours, set)->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark(("BareBranchy/" + set).c_str(), BM_Bare<BareGatherBranchy>, set)
        ->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark(("BareBranchless/" + set).c_str(), BM_Bare<BareGatherBranchless>, set)
        ->Unit(benchmark::kNanosecond);
    ratios.push_back({"ours / bare branchy    (" + set + ")", "Ours/" + set, "BareBranchy/" + set});
    ratios.push_back({"ours / bare branchless (" + set + ")", "Ours/" + set, "BareBranchless/" + set});
  }
  return RunWithRatios(argc, argv, std::move(ratios));
}
