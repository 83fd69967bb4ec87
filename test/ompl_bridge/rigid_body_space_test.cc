// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of rigid_body_space.h.
#include <pliant/ompl_bridge/rigid_body_space.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <support/expect_throws_message.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;

const Eigen::AlignedBox3d kBox(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 2, 3));

TEST(RigidBodySpace, NamesRoundTrip) {
  for (RigidBodySpace s : {RigidBodySpace::kTranslation3, RigidBodySpace::kSE2, RigidBodySpace::kSE3}) {
    EXPECT_EQ(ParseRigidBodySpace(ToString(s)), s);
  }
  EXPECT_EQ(ToString(RigidBodySpace::kTranslation3), "r3");
  EXPECT_EQ(ParseRigidBodySpace(" SE3 "), RigidBodySpace::kSE3);
  try {
    ParseRigidBodySpace("se4");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'se4'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("r3, se2, se3"), std::string::npos) << e.what();
  }
}

TEST(RigidBodySpace, MakeSpacesWithBounds) {
  const auto r3 = MakeRigidBodyStateSpace(RigidBodySpace::kTranslation3, kBox);
  EXPECT_EQ(r3->getDimension(), 3u);
  EXPECT_DOUBLE_EQ(r3->as<ob::RealVectorStateSpace>()->getBounds().high[2], 3.0);
  const auto se2 = MakeRigidBodyStateSpace(RigidBodySpace::kSE2, kBox);
  EXPECT_NE(dynamic_cast<ob::SE2StateSpace*>(se2.get()), nullptr);
  EXPECT_DOUBLE_EQ(se2->as<ob::SE2StateSpace>()->getBounds().high[1], 2.0);
  const auto se3 = MakeRigidBodyStateSpace(RigidBodySpace::kSE3, kBox);
  EXPECT_EQ(se3->as<ob::SE3StateSpace>()->getBounds().low.size(), 3u);
}

TEST(RigidBodySpace, TheRotationWeightScalesRotationDistancesOnly) {
  for (const RigidBodySpace kind : {RigidBodySpace::kSE2, RigidBodySpace::kSE3}) {
    SCOPED_TRACE(ToString(kind));
    const RigidBodyStateMap map(kind);
    const auto one = MakeRigidBodyStateSpace(kind, kBox), tenth = MakeRigidBodyStateSpace(kind, kBox, 0.1);
    Eigen::VectorXd qa = map.pose_map().FromPose(Eigen::Isometry3d::Identity());
    Eigen::VectorXd turned =
        map.pose_map().FromPose(Eigen::Isometry3d(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ())));
    Eigen::VectorXd moved = map.pose_map().FromPose(Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.5, 0.0)));
    const auto distance = [&](const ob::StateSpacePtr& space, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
      ob::ScopedState<> sa(space), sb(space);
      map.FromConfiguration(a, sa.get());
      map.FromConfiguration(b, sb.get());
      return space->distance(sa.get(), sb.get());
    };
    EXPECT_NEAR(distance(tenth, qa, turned), 0.1 * distance(one, qa, turned), 1e-12);
    EXPECT_NEAR(distance(tenth, qa, moved), distance(one, qa, moved), 1e-12);
  }
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeRigidBodyStateSpace(RigidBodySpace::kSE3, kBox, 0.0), "rotation_weight");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeRigidBodyStateSpace(RigidBodySpace::kSE3, kBox, std::nan("")), "rotation_weight");
}

TEST(RigidBodySpace, RejectsBadBounds) {
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(MakeRigidBodyStateSpace(RigidBodySpace::kSE3,
                                       Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 0))),
               std::invalid_argument);
  EXPECT_THROW(MakeRigidBodyStateSpace(RigidBodySpace::kTranslation3,
                                       Eigen::AlignedBox3d(Eigen::Vector3d(0, nan, 0), Eigen::Vector3d(1, 1, 1))),
               std::invalid_argument);
  EXPECT_THROW(MakeRigidBodyStateSpace(RigidBodySpace::kTranslation3,
                                       Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(inf, 1, 1))),
               std::invalid_argument);
  // SE(2) ignores z: a flat box is fine, a flat x range is not.
  EXPECT_NO_THROW(MakeRigidBodyStateSpace(RigidBodySpace::kSE2,
                                          Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 0))));
  try {
    MakeRigidBodyStateSpace(RigidBodySpace::kSE2,
                            Eigen::AlignedBox3d(Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(1, 1, 1)));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("axis x"), std::string::npos) << e.what();
  }
}

TEST(RigidBodyStateMap, Translation3UsesFixedOrientation) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const RigidBodyStateMap map(RigidBodySpace::kTranslation3, 0.0, Eigen::Quaterniond(2.0 * q.coeffs()));
  ob::ScopedState<> s(MakeRigidBodyStateSpace(RigidBodySpace::kTranslation3, kBox));
  s[0] = 0.1;
  s[1] = 0.2;
  s[2] = 0.3;
  const Eigen::Isometry3d X = map.ToPose(s.get());
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(X.linear().isApprox(q.toRotationMatrix(), 1e-12));
  ob::ScopedState<> back(s.getSpace());
  map.FromPose(X, back.get());
  EXPECT_EQ(back, s);
}

// Rotation angle between two states (model::RigidBodyPoseMap::RotationAngle of their configurations).
double Angle(const RigidBodyStateMap& map, const ob::State* a, const ob::State* b) {
  return map.pose_map().RotationAngle(map.ToConfiguration(a), map.ToConfiguration(b));
}

TEST(RigidBodyStateMap, SE2PoseIsPlanarAtPlaneHeight) {
  const RigidBodyStateMap map(RigidBodySpace::kSE2, 0.25);
  ob::ScopedState<ob::SE2StateSpace> s(MakeRigidBodyStateSpace(RigidBodySpace::kSE2, kBox));
  s->setXY(0.5, 1.5);
  s->setYaw(0.7);
  const Eigen::Isometry3d X = map.ToPose(s.get());
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(0.5, 1.5, 0.25)));
  EXPECT_TRUE(X.linear().isApprox(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  ob::ScopedState<ob::SE2StateSpace> t(s.getSpace());
  map.FromPose(X, t.get());
  EXPECT_NEAR(t->getYaw(), 0.7, 1e-12);
  EXPECT_NEAR(t->getX(), 0.5, 1e-15);
  // Shortest yaw difference across ±π.
  s->setYaw(3.0);
  t->setYaw(-3.0);
  EXPECT_NEAR(Angle(map, s.get(), t.get()), 2.0 * 3.14159265358979323846 - 6.0, 1e-12);
}

TEST(RigidBodyStateMap, SE3RoundTripAndRotationAngle) {
  const RigidBodyStateMap map(RigidBodySpace::kSE3);
  const auto space = MakeRigidBodyStateSpace(RigidBodySpace::kSE3, kBox);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.9, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.2, 0.4, 0.6);
  ob::ScopedState<ob::SE3StateSpace> a(space), b(space);
  map.FromPose(X, a.get());
  EXPECT_TRUE(map.ToPose(a.get()).isApprox(X, 1e-12));
  map.FromPose(Eigen::Isometry3d(Eigen::Translation3d(0.2, 0.4, 0.6)), b.get());
  EXPECT_NEAR(Angle(map, a.get(), b.get()), 0.9, 1e-12);
  // q and −q are the same rotation.
  b->rotation().w = -a->rotation().w;
  b->rotation().x = -a->rotation().x;
  b->rotation().y = -a->rotation().y;
  b->rotation().z = -a->rotation().z;
  EXPECT_NEAR(Angle(map, a.get(), b.get()), 0.0, 1e-6);
  // A zero quaternion gives a non-finite pose (reported infeasible by the model).
  b->rotation().w = b->rotation().x = b->rotation().y = b->rotation().z = 0.0;
  EXPECT_FALSE(map.ToPose(b.get()).matrix().allFinite());
}

TEST(RigidBodyStateMap, ValidatesInputsAndSpaces) {
  EXPECT_THROW(RigidBodyStateMap(RigidBodySpace::kSE2, std::nan("")), std::invalid_argument);
  EXPECT_THROW(RigidBodyStateMap(RigidBodySpace::kTranslation3, 0.0, Eigen::Quaterniond(0, 0, 0, 0)),
               std::invalid_argument);
  const RigidBodyStateMap se3(RigidBodySpace::kSE3);
  EXPECT_NO_THROW(se3.CheckCompatible(*MakeRigidBodyStateSpace(RigidBodySpace::kSE3, kBox)));
  EXPECT_THROW(se3.CheckCompatible(*MakeRigidBodyStateSpace(RigidBodySpace::kSE2, kBox)), std::invalid_argument);
  const RigidBodyStateMap r3(RigidBodySpace::kTranslation3);
  EXPECT_THROW(r3.CheckCompatible(ob::RealVectorStateSpace(2)), std::invalid_argument);
}

}  // namespace
}  // namespace pliant::ompl_bridge
