// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of puncture_validity_checker.h and probe_model.h on the synthetic probe scene: the cost
/// model's feasibility, the task constraints (bounds, mount sphere, planes) and single-state
/// puncture, each with its reason.
#include <pliant/ompl_bridge/puncture_validity_checker.h>

#include <gtest/gtest.h>

#include "ompl_bridge/probe_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
using testing::ProbeScene;
using V3 = Eigen::Vector3d;

const PunctureValidityChecker& Checker(const ProbeScene& scene) {
  return *dynamic_cast<const PunctureValidityChecker*>(scene.si->getStateValidityChecker().get());
}

TEST(PunctureValidityChecker, SoftMaterialIsValidRigidIsNot) {
  const ProbeScene scene;
  const PunctureValidityChecker& checker = Checker(scene);
  const auto air = scene.At(V3(0.105, 0.105, 0.1005)), block = scene.At(V3(0.105, 0.105, 0.0705));
  const auto wall = scene.At(V3(0.105, 0.185, 0.1005));
  EXPECT_TRUE(checker.isValid(air.get()));
  EXPECT_EQ(checker.InvalidReason(air.get()), std::nullopt);
  EXPECT_TRUE(checker.isValid(block.get()));  // pushing into soft material is allowed
  EXPECT_FALSE(checker.isValid(wall.get()));
  EXPECT_EQ(checker.Violation(wall.get()), ProbeViolation::kInfeasible);
  EXPECT_NE(checker.InvalidReason(wall.get())->find("infeasible"), std::string::npos);
}

TEST(PunctureValidityChecker, TaskConstraintsAreChecked) {
  const ProbeScene scene;
  const PunctureValidityChecker& checker = Checker(scene);
  // The tail (1.5 cm below the centre) behind the table plane z = 0.005.
  const auto low = scene.At(V3(0.025, 0.105, 0.0185));
  EXPECT_EQ(checker.Violation(low.get()), ProbeViolation::kConstraint);
  const std::optional<std::string> why = checker.InvalidReason(low.get());
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("violates the probe task"), std::string::npos) << *why;
  EXPECT_NE(why->find("plane"), std::string::npos) << *why;
  // Turned upside down at the same height the tip (now below) is behind the plane as well.
  const auto flipped = scene.At(V3(0.025, 0.105, 0.0185), Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, V3::UnitX())));
  EXPECT_EQ(checker.Violation(flipped.get()), ProbeViolation::kConstraint);
  // 3 mm higher both ends are above it.
  EXPECT_TRUE(checker.isValid(scene.At(V3(0.025, 0.105, 0.0215)).get()));
}

TEST(PunctureValidityChecker, MountSphereIsAConstraint) {
  ProbeScene scene;
  learning::ProbeTaskParams params = scene.task->params();
  params.mount_radius = 0.05;
  scene.task = std::make_shared<const learning::ProbeTask>(params);
  const PunctureValidityChecker checker(scene.si, scene.Probe());
  EXPECT_TRUE(checker.isValid(scene.At(V3(0.105, 0.105, 0.1005)).get()));
  const auto far = scene.At(V3(0.025, 0.025, 0.1755));  // 0.13 m from the mount centre
  EXPECT_EQ(checker.Violation(far.get()), ProbeViolation::kConstraint);
  EXPECT_NE(checker.InvalidReason(far.get())->find("mount"), std::string::npos) << *checker.InvalidReason(far.get());
}

TEST(PunctureValidityChecker, OutsideTheSpaceBoundsIsInvalid) {
  const ProbeScene scene;
  const auto outside = scene.At(V3(0.25, 0.105, 0.1005));
  EXPECT_EQ(Checker(scene).Violation(outside.get()), ProbeViolation::kBounds);
}

TEST(PunctureValidityChecker, AStateAloneCanPuncture) {
  // The stick standing through the two-cell slab tunnels it; standing in its top layer, or deep
  // in the block with its upper end outside, does not.
  const ProbeScene scene;
  const PunctureValidityChecker& checker = Checker(scene);
  const auto through = scene.At(V3(0.105, 0.105, 0.1305)), dimple = scene.At(V3(0.105, 0.105, 0.1495));
  EXPECT_EQ(checker.Violation(through.get()), ProbeViolation::kPuncture);
  EXPECT_EQ(checker.InvalidReason(through.get()), std::optional<std::string>("punctures object 1"));
  EXPECT_TRUE(checker.isValid(dimple.get()));
  EXPECT_TRUE(checker.isValid(scene.At(V3(0.105, 0.105, 0.0705)).get()));
  // Wholly inside the block (lying flat at mid-height) it would leave a closed cavity: a puncture.
  const auto buried = scene.At(V3(0.105, 0.105, 0.0505), Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, V3::UnitX())));
  EXPECT_EQ(checker.Violation(buried.get()), ProbeViolation::kPuncture);
}

TEST(PunctureValidityChecker, RejectsNullInputs) {
  const ProbeScene scene;
  EXPECT_THROW(PunctureValidityChecker(nullptr, scene.Probe()), std::invalid_argument);
  EXPECT_THROW(ProbeModel(nullptr, scene.map, scene.task), std::invalid_argument);
  EXPECT_THROW(ProbeModel(scene.model, scene.map, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace pliant::ompl_bridge
