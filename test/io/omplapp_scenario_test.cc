// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL.app problem files read unmodified (robot/world meshes, all rigid), pliant mesh keys
/// ([pliant.mesh], [pliant.mesh.NODE]) and their bad inputs.
#include <pliant/io/mesh_loader.h>
#include <pliant/io/scenario.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "support/config_error_message.h"

#include <pliant_test/test_data.h>

namespace pliant::io {
namespace {

const std::filesystem::path kOmplApp = std::filesystem::path(PLIANT_SHARED_DATA_DIR) / "omplapp";

// The message of whatever error f throws (fails the test if none is thrown).
template <typename F>
std::string ExceptionMessageOf(F&& f) {
  return test::ErrorOf<std::exception>(std::forward<F>(f));
}

// Easy's [problem] with the meshes in `dir`, plus `extra` sections.
std::string EasyText(const std::string& dir, const std::string& extra, const std::string& world = "Easy_env.dae") {
  return "[problem]\nrobot = Easy_robot.dae\nworld = " + world +
         "\nstart.x = 270\nstart.y = 160\nstart.z = -200\nstart.theta = 0\nstart.axis.x = 1\nstart.axis.y = 0\n"
         "start.axis.z = 0\ngoal.x = 270\ngoal.y = 160\ngoal.z = -400\ngoal.theta = 0\ngoal.axis.x = 1\n"
         "goal.axis.y = 0\ngoal.axis.z = 0\nvolume.min.x = 14.46\nvolume.min.y = -24.25\nvolume.min.z = -504.85\n"
         "volume.max.x = 457.96\nvolume.max.y = 321.25\nvolume.max.z = -72.86\n[pliant.mesh]\ndata_dir = " +
         dir + "\nresolution = 8\n" + extra;
}

class OmplAppScenarioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kOmplApp / "3D" / "Easy_env.dae"))
      GTEST_SKIP() << "OMPL.app data not found at " << kOmplApp << " (set PLIANT_SHARED_DATA_DIR)";
  }
  const std::string dir_ = (kOmplApp / "3D").string();
};

TEST_F(OmplAppScenarioTest, UnmodifiedProblemsLoadAllRigid) {
  for (const char* name : {"3D/Easy.cfg", "3D/cubicles.cfg", "3D/Twistycool.cfg", "2D/BugTrap_planar.cfg"}) {
    SCOPED_TRACE(name);
    const Scenario s = LoadOmplAppProblem((kOmplApp / name).string());
    ASSERT_TRUE(s.meshes.has_value());
    EXPECT_TRUE(s.meshes->nodes.empty());
    const ScenarioMeshData meshes = LoadScenarioMeshes(s);
    std::size_t world_triangles = 0;
    for (const auto& [material, mesh] : meshes.world_groups) world_triangles += mesh.num_triangles();
    EXPECT_GT(meshes.robot_B.num_triangles(), 0u);
    EXPECT_EQ(meshes.rigid_world_W.num_triangles(), world_triangles);  // no pliant keys: all rigid
    // The robot is recentred on OMPL.app's centre, the vertex mean after its assimp steps (for
    // SE(2) in x and y only); the mean of our welded vertices differs, so compare to the loader's.
    const OmplAppRobotMesh robot = LoadOmplAppRobotMesh(s.meshes->robot);
    Eigen::Vector3d shift = robot.center;
    if (s.problem.state_space == model::RigidBodySpace::kSE2) shift.z() = 0.0;
    ASSERT_EQ(meshes.robot_B.vertices.size(), robot.mesh.vertices.size());
    for (std::size_t v = 0; v < robot.mesh.vertices.size(); ++v)
      EXPECT_LT((meshes.robot_B.vertices[v] - (robot.mesh.vertices[v] - shift)).norm(), 1e-9);
    EXPECT_EQ(ScenarioOutOfBounds(s), deform::OutOfBoundsPolicy::kFree);
    EXPECT_GT(BuildBody(s)->size(), 0);
  }
  // Strict loading still rejects OMPL.app's [benchmark] section.
  EXPECT_NE(
      ExceptionMessageOf([] { LoadScenario((kOmplApp / "3D/Easy.cfg").string()); }).find("unknown section [benchmark]"),
      std::string::npos);
}

TEST_F(OmplAppScenarioTest, DefaultResolutionAndGridFromWorldAndVolume) {
  const Scenario s = LoadOmplAppProblem((kOmplApp / "3D/Easy.cfg").string());
  const auto grid = BuildEnvironment(s);
  // Easy's world is 443.5 x 345.5 x 432 (OMPL.app frame): 443.5 / 200 cells.
  EXPECT_NEAR(grid->geometry().resolution(), 443.5 / kDefaultMeshGridCells, 1e-3);
  int rigid = 0;
  for (std::int64_t i = 0; i < grid->num_cells(); ++i) rigid += grid->data()[i].deformability == 0.0f ? 1 : 0;
  EXPECT_GT(rigid, 0);
}

TEST_F(OmplAppScenarioTest, NamedNodesBecomeSoft) {
  const Scenario s = ParseScenario(
      EasyText(dir_,
               "[pliant.material.foam]\ndeformability = 0.8\nsensitivity = 0.5\n[pliant.mesh.ID2]\nmaterial = foam\n"),
      "easy.cfg");
  ASSERT_EQ(s.meshes->nodes.size(), 1u);
  EXPECT_EQ(s.meshes->rigid.object_id, 2u);  // above foam's auto id 1
  const ScenarioMeshData meshes = LoadScenarioMeshes(s);
  EXPECT_EQ(meshes.rigid_world_W.num_triangles(), 112u);  // the outer box; ID2 (64 triangles) is soft
  ASSERT_EQ(meshes.world_groups.size(), 2u);
  EXPECT_EQ(meshes.world_groups[1].second.num_triangles(), 64u);
  const auto soft_only = BuildMeshEnvironment(s, meshes, false);
  int soft = 0, rigid = 0;
  for (std::int64_t i = 0; i < soft_only->num_cells(); ++i) {
    const deform::DeformationVoxel& v = soft_only->data()[i];
    soft += v.deformability == 0.8f ? 1 : 0;
    rigid += v.deformability == 0.0f ? 1 : 0;
  }
  EXPECT_GT(soft, 0);
  EXPECT_EQ(rigid, 0);
  EXPECT_DOUBLE_EQ(soft_only->geometry().resolution(), 8.0);
}

TEST_F(OmplAppScenarioTest, BadInputs) {
  // Missing mesh file.
  const Scenario missing = ParseScenario(EasyText(dir_, "", "no_such_env.dae"), "easy.cfg");
  const std::string e1 = test::FileErrorOf([&] { LoadScenarioMeshes(missing); });
  EXPECT_NE(e1.find("cannot open mesh file"), std::string::npos) << e1;
  EXPECT_NE(e1.find("a mesh of scenario easy.cfg"), std::string::npos) << e1;
  EXPECT_NE(e1.find("no_such_env.dae"), std::string::npos) << e1;
  // Unknown node name: the message lists the nodes.
  const Scenario unknown = ParseScenario(EasyText(dir_, "[pliant.mesh.wall]\nmaterial = rigid\n"), "easy.cfg");
  const std::string e2 = ExceptionMessageOf([&] { LoadScenarioMeshes(unknown); });
  EXPECT_NE(e2.find("has no node named 'wall'"), std::string::npos) << e2;
  EXPECT_NE(e2.find("ID2"), std::string::npos) << e2;
  // Unknown material, bad resolution, unknown key, [pliant.mesh] without meshes.
  EXPECT_NE(ExceptionMessageOf([&] {
              ParseScenario(EasyText(dir_, "[pliant.mesh.ID2]\nmaterial = jelly\n"), "easy.cfg");
            }).find("unknown material"),
            std::string::npos);
  EXPECT_NE(
      ExceptionMessageOf([&] { ParseScenario(EasyText(dir_, "", "Easy_env.dae\n[pliant.mesh.ID2]\n"), "easy.cfg"); }),
      "(no error)");
  EXPECT_NE(ExceptionMessageOf([&] { ParseScenario(EasyText(dir_, "colour = red\n"), "easy.cfg"); }).find("colour"),
            std::string::npos);
  const std::string no_meshes =
      "[problem]\nstart.x = 0\nstart.y = 0\nstart.theta = 0\ngoal.x = 1\ngoal.y = 0\ngoal.theta = 0\n"
      "[pliant.grid]\nresolution = 1\ndims = 2 2 2\n[pliant.body]\nresolution = 1\n[pliant.body.box.b]\n"
      "size = 1 1 1\nmaterial = empty\n[pliant.mesh]\nresolution = 1\n";
  EXPECT_NE(ExceptionMessageOf([&] { ParseScenario(no_meshes, "s.cfg"); }).find("needs a mesh 'robot' or 'world'"),
            std::string::npos);
}

}  // namespace
}  // namespace pliant::io
