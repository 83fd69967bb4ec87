// SPDX-License-Identifier: BSD-3-Clause
// A synthetic probe scene for the learning tests: a row of three soft boxes (S 1, 3, 9) with 4 cm
// gaps, task-generator params at its scale, and a vertical-descent demonstrator.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/learning/active_learning.h>
#include <pliant/learning/probe_task.h>

namespace pliant::learning::three_boxes {

using deform::DeformationVoxel;
using Environment = grid::VoxelGrid<DeformationVoxel>;

inline constexpr double kRes = 0.01;

// 36 × 16 × 16 cells of 1 cm: objects 1, 2, 3 in cells x [4, 10), [14, 20), [24, 30), y and z
// [4, 12): two 4-cell gaps, (1, 2) and (2, 3); (1, 3) never face each other.
inline std::shared_ptr<Environment> ThreeBoxes(int objects = 3) {
  auto env = std::make_shared<Environment>(grid::GridGeometry(Eigen::Isometry3d::Identity(), kRes, {36, 16, 16}),
                                           DeformationVoxel::Empty());
  const float s[3] = {1.0f, 3.0f, 9.0f};
  for (int o = 0; o < objects; ++o)
    for (int i = 4 + 10 * o; i < 10 + 10 * o; ++i)
      for (int j = 4; j < 12; ++j)
        for (int k = 4; k < 12; ++k)
          env->mutable_at({i, j, k}) = DeformationVoxel{0.5f, s[o], static_cast<std::uint32_t>(o + 1)};
  return env;
}

inline TaskGeneratorParams Tasks() {
  TaskGeneratorParams p;
  p.min_target_distance = 0.005;
  p.max_target_distance = 0.03;
  p.min_clearance = 0.015;
  p.max_edge_distance = 0.05;
  p.tie_tolerance = 1e-6;
  return p;
}

// The probe of the tests: 10 cm long, of the given radius, points every 5 mm.
inline ProbeTaskParams Probe(double radius = 0.004) {
  ProbeTaskParams probe;
  probe.probe_length = 0.10;
  probe.probe_radius = radius;
  probe.point_spacing = 0.005;
  probe.position_bounds = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.1), Eigen::Vector3d::Constant(0.5));
  probe.mount_radius = 1.0;
  return probe;
}

inline std::shared_ptr<const deform::DeformationCostModel> Model(std::shared_ptr<Environment> env,
                                                                 double radius = 0.004) {
  const ProbeTaskParams probe = Probe(radius);
  return std::make_shared<deform::DeformationCostModel>(std::move(env),
                                                        std::make_shared<deform::PointBody>(MakeProbeBody(probe)));
}

inline SensitivityLearnerParams Learner() {
  SensitivityLearnerParams p;
  p.time_step = 0.01;
  p.sampler.num_samples = 6;
  p.sampler.position_stddev = 0.004;
  p.bootstrap_replicas = 4;
  return p;
}

// A probe held tip-down (π about x: body +z points down), its tip at `tip`.
inline Eigen::Isometry3d TipDown(const Eigen::Vector3d& tip) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = tip + Eigen::Vector3d(0, 0, 0.05);
  return X;
}

// A vertical insertion from 6 cm above the target down to it.
inline Demonstration Descend(const DemonstrationRequest& request) {
  Demonstration d;
  d.task_id = request.task_id;
  d.target = request.task.target;
  d.tolerance = 0.005;
  d.planner = "descend";
  for (int i = 0; i <= 12; ++i)
    d.poses.push_back(TipDown(request.task.target + Eigen::Vector3d(0, 0, 0.005 * (12 - i))));
  return d;
}

inline bool AcceptAll(const std::vector<Eigen::Isometry3d>&) { return true; }

}  // namespace pliant::learning::three_boxes
