// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Robot scenario keys for exact rigid checks: `self_collision`, `self_collision.ignore`,
/// `rigid_environment`, with their defaults, the grid/mesh split of the environment, the link
/// collision meshes, and bad inputs reported as ConfigError with file:line, key and value.
#include <pliant/io/robot_scenario.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <pliant/deform/point_body.h>

#include "pliant_test/test_data.h"
#include "support/config_error_message.h"

namespace pliant::io {
namespace {

using test::ConfigErrorOf;

const std::string kUrdf = std::string(PLIANT_TEST_FIXTURE_DIR) + "/urdf/folding_arm.urdf";

// A folding-arm scenario; `robot` is appended to [pliant.robot] (line 7 on), `shapes` to the end.
std::string Write(const std::string& name, const std::string& robot, const std::string& shapes = "") {
  const std::string path = ::testing::TempDir() + "/" + name + ".cfg";
  std::ofstream(path) << "[problem]\n"
                         "start.q = 0 0 0 0\n"
                         "goal.q = 0 1 0 0\n"
                         "[pliant.robot]\n"
                         "urdf = "
                      << kUrdf
                      << "\n"
                         "resolution = 0.02\n"
                      << robot
                      << "[pliant.grid]\n"
                         "resolution = 0.02\n"
                         "origin = -1 -1 -0.04\n"
                         "dims = 100 100 10\n"
                         "[pliant.material.wall]\n"
                         "deformability = 0\n"
                         "sensitivity = 1\n"
                         "[pliant.material.foam]\n"
                         "deformability = 0.5\n"
                         "sensitivity = 1\n"
                         "[pliant.box.wall]\n"
                         "center = 0 0.5 0.08\n"
                         "size = 0.1 0.1 0.1\n"
                         "material = wall\n"
                         "[pliant.box.foam]\n"
                         "center = 0 -0.5 0.08\n"
                         "size = 0.1 0.1 0.1\n"
                         "material = foam\n"
                      << shapes;
  return path;
}

int CountCells(const grid::VoxelGrid<deform::DeformationVoxel>& grid, bool rigid) {
  int n = 0;
  for (std::int64_t i = 0; i < grid.num_cells(); ++i)
    n += grid[i] != deform::DeformationVoxel::Empty() && (grid[i].deformability == 0.0f) == rigid;
  return n;
}

TEST(RobotScenario, MissingFilesAreFileErrors) {
  const std::string missing = "/nonexistent/robot.cfg";
  EXPECT_EQ(test::FileErrorOf([&] { LoadRobotScenario(missing); }), missing + ": cannot open file: no such file");
  EXPECT_EQ(test::FileErrorOf([&] { IsRobotScenario(missing); }), missing + ": cannot open file: no such file");
}

TEST(RobotScenario, ExactRigidChecksAreTheDefault) {
  const RobotScenario s = LoadRobotScenario(Write("defaults", ""));
  EXPECT_TRUE(s.robot.self_collision);
  EXPECT_TRUE(s.robot.self_collision_ignore.empty());
  EXPECT_EQ(s.robot.rigid_environment, RigidEnvironment::kExact);
  EXPECT_EQ(s.robot.joint_weight, JointWeight::kNone);  // OMPL's Euclidean joint distance
  // The rigid wall is a mesh (12 triangles), not grid cells; the foam stays in the grid.
  EXPECT_EQ(BuildRigidEnvironmentMesh(s).num_triangles(), 12u);
  const auto grid = BuildRobotEnvironment(s);
  EXPECT_EQ(CountCells(*grid, true), 0);
  EXPECT_GT(CountCells(*grid, false), 0);
  // Under voxel mode the same foam cells, plus the wall's.
  const auto all =
      BuildRobotEnvironment(LoadRobotScenario(Write("defaults", ""), {"pliant.robot:rigid_environment=voxel"}));
  EXPECT_GT(CountCells(*all, true), 0);
  EXPECT_EQ(CountCells(*all, false), CountCells(*grid, false));
}

TEST(RobotScenario, ReadsThePairListAndVoxelMode) {
  const RobotScenario s = LoadRobotScenario(
      Write("keys", "self_collision = off\nself_collision.ignore = l1 l3,base  tool\nrigid_environment = voxel\n"));
  EXPECT_FALSE(s.robot.self_collision);
  using Pair = std::pair<std::string, std::string>;
  EXPECT_EQ(s.robot.self_collision_ignore, (std::vector<Pair>{{"l1", "l3"}, {"base", "tool"}}));
  EXPECT_EQ(s.robot.rigid_environment, RigidEnvironment::kVoxel);
  EXPECT_EQ(BuildRigidEnvironmentMesh(s).num_triangles(), 0u);
  EXPECT_NO_THROW(LoadScenarioRobot(s));
  EXPECT_EQ(LoadRobotScenario(Write("reach", "joint_weight = auto\n")).robot.joint_weight, JointWeight::kReach);
  EXPECT_EQ(LoadRobotScenario(Write("defaults", ""), {"pliant.robot:joint_weight=none"}).robot.joint_weight,
            JointWeight::kNone);
}

TEST(RobotScenario, LinkCollisionMeshesSkipDeformableLinks) {
  const RobotScenario s = LoadRobotScenario(Write("soft_link", "rigid_environment = voxel\nmaterial.l2 = 0.5 1\n"));
  const model::KinematicTree tree = LoadScenarioRobot(s);
  const std::vector<model::TriangleMesh> meshes = LoadLinkCollisionMeshes(s, tree);
  ASSERT_EQ(meshes.size(), 7u);
  std::vector<std::size_t> triangles;
  for (const model::TriangleMesh& m : meshes) triangles.push_back(m.num_triangles());
  // base, l1, (l2 soft), (wrist), l3, (flange), tool: one box each.
  EXPECT_EQ(triangles, (std::vector<std::size_t>{12, 12, 0, 0, 12, 0, 12}));
}

TEST(RobotScenario, RejectsBadSelfCollisionKeys) {
  const std::string bad = Write("bad_bool", "self_collision = maybe\n");
  EXPECT_NE(ConfigErrorOf([&] { LoadRobotScenario(bad); }).find(bad + ":7: [pliant.robot] self_collision = 'maybe'"),
            std::string::npos);
  const std::string one = Write("one_name", "self_collision.ignore = l1 l3, tool\n");
  EXPECT_EQ(ConfigErrorOf([&] { LoadRobotScenario(one); }),
            one +
                ":7: [pliant.robot] self_collision.ignore = 'l1 l3, tool': pair 2 ' tool' must be two link names "
                "(pairs separated by commas)");
  const std::string three = Write("three_names", "self_collision.ignore = l1 l2 l3\n");
  EXPECT_NE(ConfigErrorOf([&] { LoadRobotScenario(three); }).find("pair 1 'l1 l2 l3' must be two link names"),
            std::string::npos);
  const std::string twice = Write("twice", "self_collision.ignore = base tool, l2 l2\n");
  EXPECT_EQ(ConfigErrorOf([&] { LoadRobotScenario(twice); }),
            twice + ":7: [pliant.robot] self_collision.ignore = 'base tool, l2 l2': pair 2 names link 'l2' twice");
  const std::string trailing = Write("trailing", "self_collision.ignore = base tool,\n");
  EXPECT_NE(ConfigErrorOf([&] { LoadRobotScenario(trailing); }).find("expected link pairs 'A B, C D'"),
            std::string::npos);
  const std::string empty = Write("empty_item", "self_collision.ignore = base tool,, l1 l3\n");
  EXPECT_NE(ConfigErrorOf([&] { LoadRobotScenario(empty); }).find("pair 2 '' must be two link names"),
            std::string::npos);
  const std::string mode = Write("mode", "rigid_environment = fast\n");
  EXPECT_NE(
      ConfigErrorOf([&] { LoadRobotScenario(mode); }).find(mode + ":7: [pliant.robot] rigid_environment = 'fast'"),
      std::string::npos);
  for (const char* value : {"1", "reach", "AUTO"}) {
    const std::string weight = Write("weight", std::string("joint_weight = ") + value + "\n");
    EXPECT_NE(ConfigErrorOf([&] {
                LoadRobotScenario(weight);
              }).find(weight + ":7: [pliant.robot] joint_weight = '" + value + "': expected one of: none, auto"),
              std::string::npos)
        << value;
  }
}

TEST(RobotScenario, UnknownLinkInThePairListNamesFileLineKeyAndValue) {
  const std::string path = Write("unknown_link", "self_collision.ignore = l1 l3, base gripper\n");
  const RobotScenario s = LoadRobotScenario(path);  // names are checked against the URDF's links
  EXPECT_EQ(ConfigErrorOf([&] { LoadScenarioRobot(s); }),
            path +
                ":7: [pliant.robot] self_collision.ignore = 'l1 l3, base gripper': robot 'folding_arm' has no "
                "link 'gripper' (links: base, l1, l2, wrist, l3, flange, tool)");
}

TEST(RobotScenario, UnknownLinkOfAMaterialOverrideNamesFileLineKeyAndValue) {
  const std::string path = Write("unknown_material_link", "material.gripper = 0 2\n");
  const RobotScenario s = LoadRobotScenario(path);
  EXPECT_EQ(ConfigErrorOf([&] { LoadScenarioRobot(s); }),
            path +
                ":7: [pliant.robot] material.gripper = '0 2': robot 'folding_arm' has no link 'gripper' "
                "(links: base, l1, l2, wrist, l3, flange, tool)");
}

TEST(RobotScenario, ExactModeRejectsCarvedRigidShapesAndDeformableLinks) {
  const std::string carve =
      Write("carve", "", "[pliant.box.hole]\ncenter = 0 0.5 0.08\nsize = 0.02 0.02 0.2\nmaterial = empty\n");
  EXPECT_NE(ConfigErrorOf([&] { LoadRobotScenario(carve); })
                .find(carve + ":25: [pliant.box.hole] carves rigid shape 'wall', which [pliant.robot] "
                              "rigid_environment = exact checks as a solid mesh"),
            std::string::npos);
  EXPECT_NO_THROW(LoadRobotScenario(carve, {"pliant.robot:rigid_environment=voxel"}));
  const std::string soft = Write("soft_exact", "material.l2 = 0.5 1\n");
  EXPECT_NE(ConfigErrorOf([&] {
              LoadRobotScenario(soft);
            }).find(soft + ":7: [pliant.robot] material.l2 = '0.5 1': a deformable link is judged by the voxel grid"),
            std::string::npos);
}

// A peg well clear of the tool link's own box.
constexpr const char* kTool =
    "[pliant.tool.box.peg]\nlink = tool\ncenter = 0 0 0.5\nsize = 0.04 0.04 0.1\nmaterial = wall\n";

TEST(RobotScenario, ToolsJoinTheirLinksPointsAndCollisionMesh) {
  const RobotScenario plain = LoadRobotScenario(Write("no_tool", ""));
  const RobotScenario s = LoadRobotScenario(Write("tool", "", kTool));
  ASSERT_EQ(s.tools.size(), 1u);
  EXPECT_EQ(s.tools[0].link, "tool");
  EXPECT_EQ(s.tools[0].shape.material.object_id, 0u) << "a tool is the robot's";
  const model::KinematicTree tree = LoadScenarioRobot(s);
  const int tool = tree.LinkIndex("tool");
  const model::ArticulatedPointBody with = BuildRobotBodies(s, tree), without = BuildRobotBodies(plain, tree);
  // The box's points on the link's 2 cm lattice, added to the link's.
  const int added = with.link_body(tool)->size() - without.link_body(tool)->size();
  EXPECT_EQ(added, deform::PointBody::FromShapes({s.tools[0].shape}, 0.02).size());
  EXPECT_GT(added, 5);
  EXPECT_EQ(with.link_body(tree.LinkIndex("l1"))->size(), without.link_body(tree.LinkIndex("l1"))->size());
  EXPECT_EQ(LoadLinkCollisionMeshes(s, tree)[static_cast<std::size_t>(tool)].num_triangles(),
            LoadLinkCollisionMeshes(plain, tree)[static_cast<std::size_t>(tool)].num_triangles() + 12);
}

TEST(RobotScenario, RejectsBadTools) {
  const std::string unknown = Write("tool_link", "",
                                    "[pliant.tool.box.peg]\nlink = gripper\nsize = 0.02 0.02 0.1\n"
                                    "material = wall\n");
  const RobotScenario s = LoadRobotScenario(unknown);
  EXPECT_EQ(ConfigErrorOf([&] { LoadScenarioRobot(s); }),
            unknown +
                ":26: [pliant.tool.box.peg] link = 'gripper': robot 'folding_arm' has no link 'gripper' "
                "(links: base, l1, l2, wrist, l3, flange, tool)");
  const std::string no_link =
      Write("tool_no_link", "", "[pliant.tool.box.peg]\nsize = 0.02 0.02 0.1\nmaterial = wall\n");
  EXPECT_NE(
      ConfigErrorOf([&] { LoadRobotScenario(no_link); }).find("[pliant.tool.box.peg] is missing required key 'link'"),
      std::string::npos);
  const std::string empty = Write("tool_empty", "",
                                  "[pliant.tool.box.peg]\nlink = tool\nsize = 0.02 0.02 0.1\n"
                                  "material = empty\n");
  EXPECT_NE(ConfigErrorOf([&] { LoadRobotScenario(empty); }).find("a tool must be material"), std::string::npos);
  const std::string kind = Write("tool_kind", "", "[pliant.tool.sphere.ball]\nlink = tool\n");
  EXPECT_NE(ConfigErrorOf([&] { LoadRobotScenario(kind); }).find("is not a tool shape"), std::string::npos);
  const std::string key = Write("tool_key", "",
                                "[pliant.tool.box.peg]\nlink = tool\nsize = 0.02 0.02 0.1\n"
                                "material = wall\ncolour = red\n");
  EXPECT_NE(ConfigErrorOf([&] { LoadRobotScenario(key); }).find("colour"), std::string::npos);
}

TEST(RobotScenario, ReadsTheSimulatorSectionPerJoint) {
  const std::string path = Write("sim", "", "[pliant.sim]\nkp = 1\nvelocity_limit = 0.5 0.5 0.5 0.1\n");
  const RobotScenario s = LoadRobotScenario(path);
  ASSERT_TRUE(s.simulation.has_value());
  EXPECT_EQ(s.simulation->params.controller.velocity_limit, Eigen::Vector4d(0.5, 0.5, 0.5, 0.1));
  EXPECT_EQ(s.simulation->params.reached_distance, s.threshold) << "the joint-space goal threshold";
  const std::string wrong = Write("sim_axes", "", "[pliant.sim]\nkp = 1\nvelocity_limit = 0.5 0.5\n");
  EXPECT_NE(ConfigErrorOf([&] {
              LoadRobotScenario(wrong);
            }).find(wrong + ":27: [pliant.sim] velocity_limit = '0.5 0.5': needs 1 value or 4 (one per tangent axis)"),
            std::string::npos);
}

TEST(RobotScenario, RejectsRegionSections) {
  const std::string path = Write("regions", "", "[pliant.region.top]\nmin = -1 -1 0\nmax = 1 1 0.1\n");
  EXPECT_NE(ConfigErrorOf([&] { LoadRobotScenario(path); }).find(path + ":25: [pliant.region.top]"), std::string::npos);
}

}  // namespace
}  // namespace pliant::io
