// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The scene, body and pose sets shared by the cost-kernel and FCL benchmarks.
///
/// A 30×60×30 grid of 1 cm cells (54 000 voxels) with three triple-wall-like walls across y
/// (soft, rigid, and half soft / half rigid, each with holes), and the thesis' 1000-point cube
/// (Phillips-Grafflin 2017, §3.3: 10×10×10 points at 1 cm) with a soft shell and a rigid core,
/// so that every branch of Eq. 3.1 (free, cost, rigid–rigid) and the out-of-bounds test occur.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/core/random.h>
#include <pliant/deform.h>

namespace pliant::bench {

/// Cell size of the benchmark scene, metres.
inline constexpr double kResolution = 0.01;
/// Number of poses in each pose set.
inline constexpr int kNumPoses = 4096;
/// Body points along each axis.
inline constexpr int kBodyPointsPerAxis = 10;

/// Rigid and soft materials of the scene (thesis §3.3.1 values plus a stiffer soft one).
inline deform::DeformationVoxel RigidMaterial(std::uint32_t id) { return {0.0f, 1.0f, id}; }
inline deform::DeformationVoxel SoftMaterial(std::uint32_t id) { return {0.5f, 0.5f, id}; }

/// An axis-aligned box covering cells [lo, hi) of a grid at the origin.
inline deform::MaterialShape CellBox(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
                                     const deform::DeformationVoxel& material) {
  deform::MaterialShape s;
  s.name = "box";
  s.size = (hi - lo).cast<double>() * kResolution;
  s.pose.translation() = 0.5 * (hi + lo).cast<double>() * kResolution;
  s.material = material;
  return s;
}

/// The 30×60×30 environment: walls at y ∈ [10,16), [27,33), [44,50) cells; wall 0 soft with a
/// big hole at the bottom, wall 1 rigid with a big hole at the top, wall 2 soft (x < 15) and
/// rigid (x >= 15); each wall has a 6×6-cell hole in its middle.
inline std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> MakeEnvironment() {
  const deform::DeformationVoxel empty = deform::DeformationVoxel::Empty();
  std::vector<deform::MaterialShape> shapes;
  const int wall_y[3] = {10, 27, 44};
  for (int w = 0; w < 3; ++w) {
    const int y0 = wall_y[w], y1 = y0 + 6;
    if (w == 0) {
      shapes.push_back(CellBox({0, y0, 0}, {30, y1, 30}, SoftMaterial(1)));
      shapes.push_back(CellBox({0, y0, 0}, {30, y1, 8}, empty));
    } else if (w == 1) {
      shapes.push_back(CellBox({0, y0, 0}, {30, y1, 30}, RigidMaterial(2)));
      shapes.push_back(CellBox({0, y0, 22}, {30, y1, 30}, empty));
    } else {
      shapes.push_back(CellBox({0, y0, 0}, {15, y1, 30}, {0.8f, 2.0f, 3}));
      shapes.push_back(CellBox({15, y0, 0}, {30, y1, 30}, RigidMaterial(4)));
    }
    shapes.push_back(CellBox({12, y0, 12}, {18, y1, 18}, empty));
  }
  auto env = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), kResolution, {30, 60, 30}), empty);
  deform::RasterizeShapes(shapes, 0.0, env.get());
  return env;
}

/// Half the body's edge length, metres (the cube spans ±kBodyHalfSize around its origin).
inline constexpr double kBodyHalfSize = 0.5 * kBodyPointsPerAxis * kResolution;

/// The 10×10×10-point cube centred on its origin: points at (i − 4.5) cm; shell D 0.5 S 1,
/// the central 4×4×4 points rigid (D 0, S 2).
inline std::shared_ptr<deform::PointBody> MakeBody() {
  std::vector<Eigen::Vector3d> points;
  std::vector<deform::DeformationVoxel> materials;
  const double c = 0.5 * (kBodyPointsPerAxis - 1);
  for (int k = 0; k < kBodyPointsPerAxis; ++k)
    for (int j = 0; j < kBodyPointsPerAxis; ++j)
      for (int i = 0; i < kBodyPointsPerAxis; ++i) {
        points.emplace_back((i - c) * kResolution, (j - c) * kResolution, (k - c) * kResolution);
        const bool core = i >= 3 && i <= 6 && j >= 3 && j <= 6 && k >= 3 && k <= 6;
        materials.push_back(core ? deform::DeformationVoxel{0.0f, 2.0f, 0} : deform::DeformationVoxel{0.5f, 1.0f, 0});
      }
  return std::make_shared<deform::PointBody>(points, std::move(materials));
}

/// Three draws in a fixed order (function arguments are evaluated in an unspecified order).
template <typename Draw>
Eigen::Vector3d Draw3(Draw&& draw) {
  Eigen::Vector3d v;
  for (int a = 0; a < 3; ++a) v[a] = draw(a);
  return v;
}

/// A uniformly random rotation (normalised 4-D Gaussian quaternion).
inline Eigen::Quaterniond RandomRotation(core::Rng* rng) {
  Eigen::Vector4d q;
  for (int a = 0; a < 4; ++a) q[a] = rng->Normal(0, 1);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

/// Extent of the benchmark grid, metres.
inline Eigen::Vector3d SceneExtent() { return Eigen::Vector3d(30, 60, 30) * kResolution; }

/// A planner-like random walk: translation steps N(0, 5 mm) per axis, rotation steps N(0,
/// 0.03 rad) per axis, the body origin reflected into [5 cm, extent − 5 cm].
inline std::vector<Eigen::Isometry3d> RandomWalkPoses(std::uint64_t seed = 1) {
  core::Rng rng(seed);
  const Eigen::Vector3d lo = Eigen::Vector3d::Constant(kBodyHalfSize);
  const Eigen::Vector3d hi = SceneExtent() - lo;
  Eigen::Vector3d t = 0.5 * SceneExtent();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  std::vector<Eigen::Isometry3d> poses;
  for (int n = 0; n < kNumPoses; ++n) {
    for (int a = 0; a < 3; ++a) {
      t[a] += rng.Normal(0.0, 0.005);
      if (t[a] < lo[a]) t[a] = 2 * lo[a] - t[a];
      if (t[a] > hi[a]) t[a] = 2 * hi[a] - t[a];
    }
    const Eigen::Vector3d w = Draw3([&](int) { return rng.Normal(0.0, 0.03); });
    if (w.norm() > 0.0) q = (Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized())) * q).normalized();
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = q.toRotationMatrix();
    X.translation() = t;
    poses.push_back(X);
  }
  return poses;
}

/// Uniform poses: origin uniform over the grid box, rotation uniform.
inline std::vector<Eigen::Isometry3d> UniformPoses(std::uint64_t seed = 2) {
  core::Rng rng(seed);
  const Eigen::Vector3d ext = SceneExtent();
  std::vector<Eigen::Isometry3d> poses;
  for (int n = 0; n < kNumPoses; ++n) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = RandomRotation(&rng).toRotationMatrix();
    X.translation() = Draw3([&](int a) { return rng.Uniform(0.0, ext[a]); });
    poses.push_back(X);
  }
  return poses;
}

}  // namespace pliant::bench
