// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A small synthetic probe scene for the puncture seams: 20³ cells of 1 cm; a thin soft slab
/// (object 1, two cells thick, z in [0.12, 0.14]) above a soft block (object 2, z in
/// [0.02, 0.08]), both x, y in [0.04, 0.16]; a rigid wall (object 3) at y in [0.18, 0.19]. The
/// probe is a 3 cm stick along body z (7 points, 5 mm apart; tip and tail ±1.5 cm), one point
/// wide, so a motion carves a sheet of cells and a stick standing on a layer carves only that
/// layer. Coordinates in the tests sit off cell faces (x.xx05) so no point lies on a face.
#pragma once

#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <pliant/deform.h>
#include <pliant/ompl_bridge.h>

namespace pliant::ompl_bridge::testing {

namespace ob = ompl::base;

/// The scene behind the probe seams (SE(3), identity orientation unless set).
struct ProbeScene {
  std::shared_ptr<const deform::DeformationCostModel> model;
  RigidBodyStateMap map{RigidBodySpace::kSE3};
  std::shared_ptr<const learning::ProbeTask> task;
  ob::SpaceInformationPtr si;

  ProbeScene() {
    const grid::GridGeometry g(Eigen::Isometry3d::Identity(), 0.01, {20, 20, 20});
    auto env = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(g, deform::DeformationVoxel::Empty());
    deform::MaterialShape slab;
    slab.name = "slab";
    slab.size = Eigen::Vector3d(0.12, 0.12, 0.02);
    slab.pose.translation() = Eigen::Vector3d(0.10, 0.10, 0.13);
    slab.material = {0.5f, 1.0f, 1};
    deform::MaterialShape block = slab;
    block.name = "block";
    block.size = Eigen::Vector3d(0.12, 0.12, 0.06);
    block.pose.translation() = Eigen::Vector3d(0.10, 0.10, 0.05);
    block.material = {0.5f, 2.0f, 2};
    deform::MaterialShape wall = slab;
    wall.name = "wall";
    wall.size = Eigen::Vector3d(0.20, 0.01, 0.20);
    wall.pose.translation() = Eigen::Vector3d(0.10, 0.185, 0.10);
    wall.material = deform::DeformationVoxel::Rigid(1.0f);
    wall.material.object_id = 3;
    deform::RasterizeShapes({slab, block, wall}, 0.0, env.get());
    std::vector<Eigen::Vector3d> points;
    for (int i = -3; i <= 3; ++i) points.emplace_back(0.0, 0.0, 0.005 * i);
    const deform::PointBody stick(
        points, std::vector<deform::DeformationVoxel>(points.size(), deform::DeformationVoxel::Rigid(1.0f)));
    model = std::make_shared<deform::DeformationCostModel>(env, std::make_shared<deform::PointBody>(stick));

    learning::ProbeTaskParams params;
    params.probe_length = 0.03;
    params.probe_radius = 0.001;
    params.point_spacing = 0.001;
    params.mount_center = Eigen::Vector3d::Constant(0.10);
    params.mount_radius = 0.5;
    params.position_bounds = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.2));
    params.collision_planes.push_back({Eigen::Vector3d(0.0, 0.0, 0.005), Eigen::Vector3d::UnitZ()});  // a table
    params.target = Eigen::Vector3d(0.10, 0.10, 0.10);
    params.target_tolerance = 0.01;
    task = std::make_shared<const learning::ProbeTask>(params);

    si = std::make_shared<ob::SpaceInformation>(MakeRigidBodyStateSpace(
        RigidBodySpace::kSE3, Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.2)), 0.01));
    const ProbeModel probe = Probe();
    si->setStateValidityChecker(std::make_shared<PunctureValidityChecker>(si, probe));
    si->setMotionValidator(std::make_shared<PunctureMotionValidator>(si, probe));
    si->setup();
  }

  /// The probe model of the scene.
  ProbeModel Probe() const { return ProbeModel(model, map, task); }
  /// The motion validator si holds.
  const PunctureMotionValidator& validator() const {
    return *dynamic_cast<const PunctureMotionValidator*>(si->getMotionValidator().get());
  }
  /// A state at centre p with orientation R (identity: tip towards +z).
  ob::ScopedState<> At(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) const {
    ob::ScopedState<> s(si);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R;
    X.translation() = p;
    map.FromPose(X, s.get());
    return s;
  }
};

}  // namespace pliant::ompl_bridge::testing
