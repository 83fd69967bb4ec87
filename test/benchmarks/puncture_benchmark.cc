// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Puncture checks per second (docs/benchmarks.md): a 1 cm-diameter rigid probe pushed step by step
/// into, then through, a 10 cm soft cube. Each step copies the parent's ObjectSurfaces (as a planner
/// tree does), carves the probe at the new pose and evaluates the topology of the carved object.
/// Usage: puncture_benchmark [repetitions]
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include <pliant/deform.h>

namespace {

using pliant::deform::DeformationVoxel;
using pliant::deform::ObjectSurfaces;
using pliant::deform::PointBody;

void Run(double resolution, int repetitions, bool incremental) {
  const double cube = 0.10, margin = 2 * resolution;
  const int n = static_cast<int>(std::lround((cube + 2 * margin) / resolution));
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.translation() = Eigen::Vector3d::Constant(-margin);
  auto env = std::make_shared<pliant::grid::VoxelGrid<DeformationVoxel>>(
      pliant::grid::GridGeometry(X_WG, resolution, pliant::grid::GridIndex(n, n, n)), DeformationVoxel::Empty());
  for (std::int64_t i = 0; i < env->num_cells(); ++i) {
    const Eigen::Vector3d c = env->geometry().CellCenter(env->geometry().IndexOf(i));
    if ((c.array() > 0).all() && (c.array() < cube).all()) (*env)[i] = DeformationVoxel{0.5f, 1.0f, 1};
  }
  // Probe: a 1 cm-diameter, 15 cm-long rod along −z from its origin, sampled at half the resolution.
  std::vector<Eigen::Vector3d> points_B;
  const double h = resolution / 2;
  for (double z = 0; z >= -0.15; z -= h)
    for (double x = -0.005; x <= 0.005 + 1e-12; x += h)
      for (double y = -0.005; y <= 0.005 + 1e-12; y += h)
        if (x * x + y * y <= 0.005 * 0.005 + 1e-12) points_B.emplace_back(x, y, z);
  const PointBody probe(points_B, std::vector<DeformationVoxel>(points_B.size(), DeformationVoxel::Rigid(0.0f)));

  const auto start_build = std::chrono::steady_clock::now();
  const ObjectSurfaces root(env, incremental);
  const double build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_build).count();

  // Tip from 1 cm above the cube to 1 cm below it, one resolution per step.
  const int steps = static_cast<int>(std::lround((cube + 0.02) / resolution));
  long checks = 0, punctured = 0;
  double carve_s = 0, check_s = 0;
  for (int r = 0; r < repetitions; ++r) {
    ObjectSurfaces state = root;
    for (int s = 0; s <= steps; ++s) {
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.translation() = Eigen::Vector3d(0.05, 0.05, 0.15 + cube + 0.01 - s * resolution);
      const auto t0 = std::chrono::steady_clock::now();
      ObjectSurfaces child = state;
      child.Carve(probe, X_WB);
      const auto t1 = std::chrono::steady_clock::now();
      child.UpdateTopology();
      punctured += child.Punctured();
      const auto t2 = std::chrono::steady_clock::now();
      carve_s += std::chrono::duration<double>(t1 - t0).count();
      check_s += std::chrono::duration<double>(t2 - t1).count();
      ++checks;
      state = std::move(child);
    }
  }
  std::printf("resolution %.4f m: grid %d^3, cube %d^3 cells, probe %d points, build %.2f ms\n", resolution, n,
              static_cast<int>(std::lround(cube / resolution)), probe.size(), build_ms);
  std::printf("  %s: %ld steps (%ld punctured): copy+carve %.1f us, topology %.1f us, %.0f checks/s\n",
              incremental ? "fast path " : "full pass", checks, punctured, 1e6 * carve_s / checks,
              1e6 * check_s / checks, checks / (carve_s + check_s));
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::atoi(argv[1]) : 5;
  for (const double resolution : {0.005, 0.0025})
    for (const bool incremental : {true, false}) Run(resolution, repetitions, incremental);
  return 0;
}
