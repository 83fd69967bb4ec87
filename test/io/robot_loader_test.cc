// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of LoadRobot and ResolveResourcePath: a small arm with every supported joint and
/// geometry, `package://`/`file://`/relative resolution, a corpus of broken URDFs (each a clear
/// error, no crash), concurrent loads, and the Franka Panda (shared data; skipped if absent)
/// whose forward kinematics must match the URDF's joint origins composed by hand.
#include <pliant/io/robot_loader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/model/articulated_point_body.h>
#include <pliant/model/forward_kinematics.h>
#include <pliant_test/test_data.h>

#include "support/eigen_test_helpers.h"
#include "support/expect_throws_message.h"
#include "support/test_robots.h"

namespace pliant::io {
namespace {

using model::GeometryType;
using model::JointType;
using test::MatrixNear;
using test::XyzRpy;

constexpr double kPi = 3.14159265358979323846;
const std::string kUrdfDir = std::string(PLIANT_TEST_FIXTURE_DIR) + "/urdf";

RobotLoaderOptions FixtureOptions() {
  RobotLoaderOptions options;
  options.package_paths = {kUrdfDir};
  options.use_ros_package_path = false;
  return options;
}

TEST(LoadRobot, ReadsEveryJointTypeAndCollisionGeometryOfTheTestArm) {
  const model::KinematicTree tree = LoadRobot(kUrdfDir + "/arm.urdf", FixtureOptions());
  EXPECT_EQ(tree.name(), "test_arm");
  // Depth-first with the file's joint order (urdfdom alone would order children alphabetically).
  const std::vector<std::string> links = {"base", "upper_arm", "forearm", "tool", "sensor"};
  ASSERT_EQ(tree.num_links(), 5);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(tree.link(i).name, links[i]);
  ASSERT_EQ(tree.num_positions(), 3);
  EXPECT_EQ(tree.joint(tree.position_joint(0)).name, "shoulder");
  EXPECT_EQ(tree.joint(tree.position_joint(1)).name, "elbow_slide");
  EXPECT_EQ(tree.joint(tree.position_joint(2)).name, "wrist");

  const model::Joint& shoulder = tree.joint(tree.FindJoint("shoulder"));
  EXPECT_EQ(shoulder.type, JointType::kRevolute);
  EXPECT_EQ(shoulder.limits.lower, -1.5);
  EXPECT_EQ(shoulder.limits.upper, 2.0);
  EXPECT_EQ(shoulder.limits.velocity, 1.5);
  EXPECT_EQ(shoulder.limits.effort, 40.0);
  EXPECT_TRUE(MatrixNear(shoulder.axis, Eigen::Vector3d::UnitY(), 0.0));
  EXPECT_TRUE(MatrixNear(shoulder.X_PJ.matrix(), XyzRpy({0, 0, 0.1}, {0, 0, 0.3}).matrix(), 1e-15));
  const model::Joint& slide = tree.joint(tree.FindJoint("elbow_slide"));
  EXPECT_EQ(slide.type, JointType::kPrismatic);
  EXPECT_TRUE(MatrixNear(slide.X_PJ.matrix(), XyzRpy({0, 0, 0.3}, {0.1, 0.2, 0.3}).matrix(), 1e-15));
  const model::Joint& wrist = tree.joint(tree.FindJoint("wrist"));
  EXPECT_EQ(wrist.type, JointType::kContinuous);
  EXPECT_EQ(wrist.limits.lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(tree.joint(tree.FindJoint("a_sensor_mount")).type, JointType::kFixed);

  const std::string tetra = kUrdfDir + "/fixture_pkg/meshes/tetra.stl";
  const model::Link& upper = tree.link(tree.LinkIndex("upper_arm"));  // its visual mesh does not resolve
  ASSERT_EQ(upper.collisions.size(), 2u);
  EXPECT_EQ(upper.collisions[0].type, GeometryType::kBox);
  EXPECT_TRUE(MatrixNear(upper.collisions[0].size, Eigen::Vector3d(0.04, 0.04, 0.3), 0.0));
  EXPECT_TRUE(MatrixNear(upper.collisions[0].X_LG.translation(), Eigen::Vector3d(0, 0, 0.15), 0.0));
  EXPECT_EQ(upper.collisions[1].type, GeometryType::kMesh);
  EXPECT_EQ(upper.collisions[1].name, "rel_mesh");
  EXPECT_EQ(upper.collisions[1].mesh_path, tetra);  // relative to the URDF
  const model::Link& forearm = tree.link(tree.LinkIndex("forearm"));
  ASSERT_EQ(forearm.collisions.size(), 2u);
  EXPECT_EQ(forearm.collisions[0].type, GeometryType::kCylinder);
  EXPECT_EQ(forearm.collisions[0].radius, 0.02);
  EXPECT_EQ(forearm.collisions[0].length, 0.2);
  EXPECT_TRUE(
      MatrixNear(forearm.collisions[0].X_LG.linear(), test::AxisRotation(kPi / 2, Eigen::Vector3d::UnitY()), 1e-15));
  EXPECT_EQ(forearm.collisions[1].mesh_path, tetra);  // package://fixture_pkg/...
  EXPECT_TRUE(MatrixNear(forearm.collisions[1].mesh_scale, Eigen::Vector3d(2, 2, 2), 0.0));
  const model::Link& tool = tree.link(tree.LinkIndex("tool"));
  ASSERT_EQ(tool.collisions.size(), 1u);
  EXPECT_EQ(tool.collisions[0].type, GeometryType::kSphere);
  EXPECT_EQ(tool.collisions[0].name, "tip");
  EXPECT_EQ(tool.collisions[0].radius, 0.02);
}

TEST(ResolveResourcePath, ResolvesPackageFileAndRelativeReferences) {
  const RobotLoaderOptions options = FixtureOptions();
  const std::string tetra = kUrdfDir + "/fixture_pkg/meshes/tetra.stl";
  EXPECT_EQ(ResolveResourcePath("package://fixture_pkg/meshes/tetra.stl", "/elsewhere", options), tetra);
  RobotLoaderOptions self = options;  // a root that is the package itself, with a trailing slash
  self.package_paths = {"/nonexistent/root", kUrdfDir + "/fixture_pkg/"};
  EXPECT_EQ(ResolveResourcePath("package://fixture_pkg/meshes/tetra.stl", "/elsewhere", self), tetra);
  EXPECT_EQ(ResolveResourcePath("file://" + tetra, "/elsewhere", options), tetra);
  EXPECT_EQ(ResolveResourcePath("file://meshes/../meshes/a.stl", "/robots/r", options), "/robots/r/meshes/a.stl");
  EXPECT_EQ(ResolveResourcePath("meshes/a.stl", "/robots/r", options), "/robots/r/meshes/a.stl");
  EXPECT_EQ(ResolveResourcePath("/abs/a.stl", "/robots/r", options), "/abs/a.stl");
  PLIANT_EXPECT_THROWS_MESSAGE(ResolveResourcePath("http://example.com/a.stl", "/r", options), std::runtime_error,
                               "URI scheme 'http' is not supported");
  PLIANT_EXPECT_THROWS_MESSAGE(ResolveResourcePath("package://fixture_pkg", "/r", options), std::runtime_error,
                               "is not of the form package://<package>/<path>");
  PLIANT_EXPECT_THROWS_MESSAGE(ResolveResourcePath("package://nope/a.stl", "/r", options), std::runtime_error,
                               "package 'nope' not found in the package paths (searched " + kUrdfDir + ")");
  PLIANT_EXPECT_THROWS_MESSAGE(ResolveResourcePath("", "/r", options), std::runtime_error, "empty resource reference");
}

TEST(ResolveResourcePath, FallsBackToRosPackagePath) {
  ASSERT_EQ(setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + kUrdfDir).c_str(), 1), 0);
  RobotLoaderOptions options;
  EXPECT_EQ(ResolveResourcePath("package://fixture_pkg/meshes/tetra.stl", "/r", options),
            kUrdfDir + "/fixture_pkg/meshes/tetra.stl");
  options.use_ros_package_path = false;
  PLIANT_EXPECT_THROWS_MESSAGE(ResolveResourcePath("package://fixture_pkg/meshes/tetra.stl", "/r", options),
                               std::runtime_error,
                               "none given; set RobotLoaderOptions::package_paths or ROS_PACKAGE_PATH");
  unsetenv("ROS_PACKAGE_PATH");
}

struct BrokenCase {
  const char* file;
  std::vector<std::string> message_parts;
};

const std::vector<BrokenCase>& BrokenCorpus() {
  static const std::vector<BrokenCase> cases = {
      {"unknown_parent.urdf", {"parent link [no_such_link] of joint [j1] not found"}},
      {"two_roots.urdf", {"Two root links found: [base] and [floating_part]"}},
      {"duplicate_link.urdf", {"link 'arm' is not unique"}},
      {"duplicate_joint.urdf", {"joint 'j1' is not unique"}},
      {"cycle.urdf", {"link 'a' is the child of two joints, 'j1' and 'j3'"}},
      {"missing_mesh.urdf",
       {"link 'base': collision mesh 'meshes/does_not_exist.stl' resolves to '",
        "broken/meshes/does_not_exist.stl', which does not exist"}},
      {"unknown_package.urdf", {"link 'base'", "package 'no_such_package' not found"}},
      {"negative_cylinder_length.urdf", {"link 'base': cylinder collision: length must be finite and > 0, got -0.5"}},
      {"nan_origin.urdf", {"Unable to parse component [nan]", "joint [j1]"}},
      {"nan_collision_origin.urdf", {"link 'arm': 1 of its 1 <collision> elements could not be read"}},
      {"abc_collision_origin.urdf", {"link 'arm': 1 of its 1 <collision> elements could not be read"}},
      {"abc_visual_origin.urdf", {"link 'arm': 1 of its 1 <visual> elements could not be read"}},
      {"inf_limit.urdf", {"upper value (1e999) is not a valid float", "joint [j1]"}},
      {"reversed_limits.urdf", {"joint 'j1': lower limit 0.5 is greater than upper limit -0.5"}},
      {"zero_axis.urdf", {"joint 'j1': axis must be a unit vector, got (0 0 0)"}},
      {"floating_joint.urdf", {"joint 'free_flyer' has type 'floating', which pliant does not support"}},
      {"ball_joint.urdf", {"Joint [shoulder_ball] has no known type [ball]"}},
      {"malformed.urdf", {"urdfdom could not parse the URDF", "Error reading end tag"}},
      {"not_a_robot.urdf", {"Could not find the 'robot' element"}},
      {"empty.urdf", {"file is empty"}},
      {"nul_byte.urdf", {"file contains a NUL byte at offset 42"}},
      {"does_not_exist.urdf", {"file does not exist"}},
  };
  return cases;
}

TEST(LoadRobot, EveryBrokenFileGivesAClearErrorNamingTheFile) {
  for (const BrokenCase& c : BrokenCorpus()) {
    const std::string path = kUrdfDir + "/broken/" + c.file;
    SCOPED_TRACE(path);
    for (const std::string& part : c.message_parts)
      PLIANT_EXPECT_THROWS_MESSAGE(LoadRobot(path, FixtureOptions()), FileError, part);
    try {
      LoadRobot(path, FixtureOptions());
    } catch (const FileError& e) {
      EXPECT_EQ(e.path(), path);
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
  }
  PLIANT_EXPECT_THROWS_MESSAGE(LoadRobot(kUrdfDir), FileError, "is a directory");
}

// Hostile nesting is refused before TinyXML, whose recursion 50 000 levels overflow (issue 11);
// comments, CDATA and quoted attribute values that look like tags do not count, and the limit
// (1000 levels, docs/limits.md) is exact.
TEST(LoadRobot, DeeplyNestedXmlIsRefusedBeforeParsing) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  };
  const std::string link = "<link name=\"base\"/>";
  const auto nested = [](int levels) {
    std::string open, close;
    for (int i = 0; i < levels; ++i) open += "<x>", close += "</x>";
    return open + close;
  };
  const std::string deep = write("pliant_deep.urdf", "<robot name=\"r\">" + link + nested(50000) + "</robot>");
  PLIANT_EXPECT_THROWS_MESSAGE(LoadRobot(deep), FileError, "XML elements nested deeper than 1000 levels");
  // <robot> is level 1: 999 more levels load (urdfdom ignores unknown elements), 1000 do not.
  EXPECT_NO_THROW(LoadRobot(write("pliant_999.urdf", "<robot name=\"r\">" + link + nested(999) + "</robot>")));
  EXPECT_THROW(LoadRobot(write("pliant_1000.urdf", "<robot name=\"r\">" + link + nested(1000) + "</robot>")),
               FileError);
  std::string lookalikes = "<?xml version=\"1.0\"?><!DOCTYPE robot><robot name=\"r\">";
  lookalikes += "<!-- " + nested(2000).substr(0, 6000) + " -->";
  lookalikes += "<link name=\"base\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual></link>";
  lookalikes += "<x a=\"<y> /> <z>\" b='>'/>";
  for (int i = 0; i < 2000; ++i) lookalikes += "<x/>";
  lookalikes += "</robot>";
  EXPECT_NO_THROW(LoadRobot(write("pliant_lookalikes.urdf", lookalikes)));
}

TEST(LoadRobot, MissingMeshFilesMayBeAllowed) {
  RobotLoaderOptions options = FixtureOptions();
  options.require_mesh_files = false;
  const model::KinematicTree tree = LoadRobot(kUrdfDir + "/broken/missing_mesh.urdf", options);
  EXPECT_EQ(tree.link(0).collisions.at(0).mesh_path, kUrdfDir + "/broken/meshes/does_not_exist.stl");
}

TEST(LoadRobot, ConcurrentLoadsKeepTheirOwnErrors) {
  // urdfdom reports through console_bridge's process-global handler; loads are serialised.
  std::vector<std::thread> threads;
  std::vector<int> failures(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([t, &failures] {
      for (int i = 0; i < 10; ++i) {
        try {
          LoadRobot(kUrdfDir + (t % 2 ? "/broken/two_roots.urdf" : "/broken/duplicate_link.urdf"), FixtureOptions());
          ++failures[t];
        } catch (const FileError& e) {
          const std::string expected = t % 2 ? "Two root links" : "link 'arm' is not unique";
          const std::string what = e.what();
          if (what.find(expected) == std::string::npos ||
              what.find(t % 2 ? "not unique" : "Two root") != std::string::npos)
            ++failures[t];
        }
        if (LoadRobot(kUrdfDir + "/arm.urdf", FixtureOptions()).num_links() != 5) ++failures[t];
      }
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(failures[t], 0) << "thread " << t;
}

// ---- Franka Panda (shared data) ---------------------------------------------------------

std::string PandaUrdf() {
  return std::string(PLIANT_SHARED_DATA_DIR) + "/example-robot-data/robots/panda_description/urdf/panda.urdf";
}

class PandaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::ifstream(PandaUrdf()).good())
      GTEST_SKIP() << "Panda URDF not found at " << PandaUrdf() << " (set PLIANT_SHARED_DATA_DIR)";
    RobotLoaderOptions options;
    options.package_paths = {PLIANT_SHARED_DATA_DIR};  // package://example-robot-data/...
    options.use_ros_package_path = false;
    tree_ = std::make_unique<model::KinematicTree>(LoadRobot(PandaUrdf(), options));
  }
  std::unique_ptr<model::KinematicTree> tree_;
};

// The URDF's joint origins (xyz, roll) typed from panda.urdf; every arm joint has rpy (r, 0, 0)
// and axis z.
Eigen::Isometry3d Rev(double x, double y, double z, double roll, double q) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
                           Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ()));
}

TEST_F(PandaTest, ForwardKinematicsMatchesTheJointOriginsComposedByHand) {
  const model::KinematicTree& tree = *tree_;
  ASSERT_EQ(tree.num_links(), 13);
  ASSERT_EQ(tree.num_positions(), 8);  // 7 arm joints + finger 1 (finger 2 mimics it)
  EXPECT_EQ(tree.joint(tree.FindJoint("panda_finger_joint2")).q_index, 7);
  EXPECT_EQ(tree.upper_limits()[3], -0.0698);
  EXPECT_EQ(tree.lower_limits()[5], -0.0175);
  const double h = kPi / 2;
  model::KinematicData data(tree);
  const std::vector<Eigen::VectorXd> configurations = {
      Eigen::VectorXd::Zero(8), (Eigen::VectorXd(8) << 0.3, -0.5, 0.8, -2.0, 0.4, 1.9, -0.7, 0.02).finished(),
      (Eigen::VectorXd(8) << -2.8, 1.7, -2.8, -0.07, 2.8, 3.75, 2.8, 0.04).finished(),
      (Eigen::VectorXd(8) << 1.0, 0.2, -0.4, -1.1, -1.5, 0.6, 0.9, 0.0).finished()};
  for (const Eigen::VectorXd& q : configurations) {
    SCOPED_TRACE(q.transpose());
    model::ForwardKinematics(tree, q, &data);
    std::vector<Eigen::Isometry3d> X(8);
    X[1] = Rev(0, 0, 0.333, 0, q[0]);
    X[2] = X[1] * Rev(0, 0, 0, -h, q[1]);
    X[3] = X[2] * Rev(0, -0.316, 0, h, q[2]);
    X[4] = X[3] * Rev(0.0825, 0, 0, h, q[3]);
    X[5] = X[4] * Rev(-0.0825, 0.384, 0, -h, q[4]);
    X[6] = X[5] * Rev(0, 0, 0, h, q[5]);
    X[7] = X[6] * Rev(0.088, 0, 0, h, q[6]);
    for (int i = 1; i <= 7; ++i)
      EXPECT_TRUE(
          MatrixNear(data.X_WL[tree.LinkIndex("panda_link" + std::to_string(i))].matrix(), X[i].matrix(), 1e-12))
          << "panda_link" << i;
    const Eigen::Isometry3d link8 = X[7] * Eigen::Translation3d(0, 0, 0.107);
    const Eigen::Isometry3d hand = link8 * Eigen::AngleAxisd(-kPi / 4, Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d tcp = hand * Eigen::Translation3d(0, 0, 0.1034);
    const Eigen::Isometry3d left = hand * Eigen::Translation3d(0, q[7], 0.0584);
    const Eigen::Isometry3d right = hand * Eigen::Translation3d(0, -q[7], 0.0584);  // axis −y, mimic ×1
    EXPECT_TRUE(MatrixNear(data.X_WL[tree.LinkIndex("panda_link8")].matrix(), link8.matrix(), 1e-12));
    EXPECT_TRUE(MatrixNear(data.X_WL[tree.LinkIndex("panda_hand")].matrix(), hand.matrix(), 1e-12));
    EXPECT_TRUE(MatrixNear(data.X_WL[tree.LinkIndex("panda_hand_tcp")].matrix(), tcp.matrix(), 1e-12));
    EXPECT_TRUE(MatrixNear(data.X_WL[tree.LinkIndex("panda_leftfinger")].matrix(), left.matrix(), 1e-12));
    EXPECT_TRUE(MatrixNear(data.X_WL[tree.LinkIndex("panda_rightfinger")].matrix(), right.matrix(), 1e-12));
  }
  // The well-known zero pose: flange at (0.088, 0, 0.926), pointing down.
  model::ForwardKinematics(tree, Eigen::VectorXd::Zero(8), &data);
  EXPECT_TRUE(
      MatrixNear(data.X_WL[tree.LinkIndex("panda_link8")].translation(), Eigen::Vector3d(0.088, 0, 0.926), 1e-12));
  EXPECT_TRUE(MatrixNear(data.X_WL[tree.LinkIndex("panda_link8")].linear().col(2), -Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST_F(PandaTest, KeepsCollisionMeshesAsResolvedFilesAndFingerBoxesAsPrimitives) {
  const model::KinematicTree& tree = *tree_;
  const model::Link& link3 = tree.link(tree.LinkIndex("panda_link3"));
  ASSERT_EQ(link3.collisions.size(), 1u);
  EXPECT_EQ(link3.collisions[0].type, GeometryType::kMesh);
  const std::filesystem::path expected = std::filesystem::path(PLIANT_SHARED_DATA_DIR) /
                                         "example-robot-data/robots/panda_description/meshes/collision/link3.stl";
  EXPECT_EQ(link3.collisions[0].mesh_path, std::filesystem::absolute(expected).lexically_normal().string());
  const model::Link& finger = tree.link(tree.LinkIndex("panda_leftfinger"));
  ASSERT_EQ(finger.collisions.size(), 4u);
  EXPECT_TRUE(MatrixNear(finger.collisions[2].size, Eigen::Vector3d(17.5e-3, 7e-3, 23.5e-3), 0.0));
  EXPECT_TRUE(
      MatrixNear(finger.collisions[2].X_LG.matrix(), XyzRpy({0, 15.9e-3, 28.35e-3}, {kPi / 6, 0, 0}).matrix(), 1e-12));

  model::PrimitivePointBodyParams params;
  params.resolution = 0.004;
  PLIANT_EXPECT_INVALID_ARGUMENT(model::MakePrimitivePointBodies(tree, params),
                                 "link 'panda_link0' has mesh collision geometry");
  params.skip_meshes = true;
  const model::ArticulatedPointBody body = model::MakePrimitivePointBodies(tree, params);
  for (int l = 0; l < tree.num_links(); ++l) {
    const bool finger_link = tree.link(l).name == "panda_leftfinger" || tree.link(l).name == "panda_rightfinger";
    EXPECT_EQ(body.link_body(l) != nullptr, finger_link) << tree.link(l).name;
  }
}

}  // namespace
}  // namespace pliant::io
