// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of `pliant voxelize`: the executable is run as a user would run it.
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <pliant/io/grid_file.h>

#include "pliant_test/test_data.h"
#include "support/cli_run.h"

namespace {

using pliant::test::CliRun;
using pliant::test::RunPliant;

std::string Mesh(const std::string& name) { return std::string(PLIANT_TEST_FIXTURE_DIR) + "/meshes/" + name; }

class VoxelizeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("pliant_voxelize_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Out(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(VoxelizeCli, BoxToGridFileWithJsonSummary) {
  // Box [0,1]x[0,2]x[0,3] at 0.25 m: faces on grid planes touch two layers, so the occupied
  // cells are (4+2) x (8+2) x (12+2), and the grid has one more empty cell on each side.
  const CliRun run = RunPliant("voxelize " + Mesh("box_1x2x3.stl") + " --resolution 0.25 --material 0,1,7 --out " +
                               Out("box.pgrid") + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["triangles"], 12);
  EXPECT_EQ(j["parts"].size(), 1u);
  EXPECT_EQ(j["grid"]["dims"], nlohmann::json({8, 12, 16}));
  EXPECT_EQ(j["occupied_cells"], 6 * 10 * 14);
  ASSERT_EQ(j["materials"].size(), 1u);
  EXPECT_EQ(j["materials"][0]["object_id"], 7);
  const auto grid = pliant::io::ReadGridFile(Out("box.pgrid"));
  EXPECT_EQ(grid.geometry().dims(), pliant::grid::GridIndex(8, 12, 16));
  EXPECT_EQ(grid.at({3, 3, 3}), (pliant::deform::DeformationVoxel{0.0f, 1.0f, 7u}));
  EXPECT_EQ(grid.at({0, 0, 0}), pliant::deform::DeformationVoxel::Empty());
  EXPECT_EQ(j["bytes"], std::filesystem::file_size(Out("box.pgrid")));
}

TEST_F(VoxelizeCli, PerNodeMaterialsAndTextSummary) {
  const CliRun run = RunPliant("voxelize " + Mesh("two_parts.dae") + " -r 0.25 --material right=0.5,0.5,2 --out " +
                               Out("parts.pgrid"));
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("24 triangles"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("2 parts"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("D 0, S 1, id 1"), std::string::npos) << run.out;  // the default material for "left"
  EXPECT_NE(run.out.find("D 0.5, S 0.5, id 2"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("wrote"), std::string::npos) << run.out;
}

TEST_F(VoxelizeCli, ShellOnlyPaddingAndUnits) {
  // Box 1 x 2 x 3 m at 0.25 m: occupied 6 x 10 x 14 cells, interior 2 x 6 x 10.
  const std::string base = "voxelize " + Mesh("box_1x2x3.stl") + " -r 0.25 --json --out " + Out("b.pgrid");
  const CliRun solid = RunPliant(base);
  const CliRun shell = RunPliant(base + " --shell-only");
  const CliRun padded = RunPliant(base + " --padding 0.25");
  ASSERT_EQ(solid.exit_code, 0) << solid.out;
  ASSERT_EQ(shell.exit_code, 0) << shell.out;
  ASSERT_EQ(padded.exit_code, 0) << padded.out;
  EXPECT_EQ(nlohmann::json::parse(solid.out)["occupied_cells"], 6 * 10 * 14);
  EXPECT_EQ(nlohmann::json::parse(shell.out)["occupied_cells"], 6 * 10 * 14 - 2 * 6 * 10);
  // One cell of padding adds the face neighbours of the block.
  EXPECT_EQ(nlohmann::json::parse(padded.out)["occupied_cells"], 6 * 10 * 14 + 2 * (6 * 10 + 6 * 14 + 10 * 14));
  // The same box written in centimetres (Collada <unit>) gives the same grid. (At 0.35 m no
  // face but x = y = z = 0 lies on a cell face: assimp's float transform puts 300 cm at
  // 2.9999999 m, which would leave a face on a cell face of the 0.25 m grid.)
  const std::string args = " -r 0.35 --json --out " + Out("c.pgrid");
  const CliRun m = RunPliant("voxelize " + Mesh("box_1x2x3.stl") + args);
  const CliRun cm = RunPliant("voxelize " + Mesh("box_cm_zup.dae") + args);
  ASSERT_EQ(m.exit_code, 0) << m.out;
  ASSERT_EQ(cm.exit_code, 0) << cm.out;
  const nlohmann::json a = nlohmann::json::parse(m.out), b = nlohmann::json::parse(cm.out);
  EXPECT_GT(a["occupied_cells"].get<int>(), 0);
  EXPECT_EQ(a["grid"], b["grid"]);
  EXPECT_EQ(a["occupied_cells"], b["occupied_cells"]);
}

TEST_F(VoxelizeCli, ErrorsAreClearAndWriteNothing) {
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"voxelize " + Mesh("box_1x2x3.stl") + " -r 0 --out X", "--resolution must be finite and > 0"},
      {"voxelize " + Mesh("box_1x2x3.stl") + " -r 0.1 --material 2,1,1 --out X", "deformability must be in [0, 1]"},
      {"voxelize " + Mesh("box_1x2x3.stl") + " -r 0.1 --material 0,1 --out X", "expected D,S,ID"},
      {"voxelize " + Mesh("box_1x2x3.stl") + " -r 0.1 --material 1,0,0 --out X", "occupies nothing"},
      {"voxelize " + Mesh("two_parts.dae") + " -r 0.1 --material middle=0,1,1 --out X",
       "no part of " + Mesh("two_parts.dae") + " is named 'middle' (parts: left, right)"},
      {"voxelize " + std::string(PLIANT_TEST_FIXTURE_DIR) + "/broken/corrupt.dae -r 0.1 --out X", "corrupt.dae: cannot import"},
      {"voxelize " + Mesh("box_1x2x3.stl") + " -r 1e-5 --out X", "exceeds the limit"},
      {"voxelize " + Mesh("box_1x2x3.stl") + " -r 0.1 --padding 1e30 --out X",
       "--padding 1e+30 and --margin 1 put 1e+31 cells of 0.1 m around the mesh, more than a grid can hold"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    const CliRun run = RunPliant(c.args.substr(0, c.args.size() - 1) + Out("x.pgrid"), true);
    EXPECT_EQ(run.exit_code, 1) << run.out;
    EXPECT_NE(run.out.find(c.message), std::string::npos) << run.out;
    EXPECT_FALSE(std::filesystem::exists(Out("x.pgrid")));
  }
}

// `--out` into folders that do not exist yet creates them, as every other command's --out does.
TEST_F(VoxelizeCli, OutputFoldersAreCreated) {
  const std::string out = Out("new/nested/x.pgrid");
  const CliRun run = RunPliant("voxelize " + Mesh("box_1x2x3.stl") + " -r 0.25 --out " + out, true);
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_TRUE(std::filesystem::is_regular_file(out));
}

// `--out` onto a device is refused (it used to replace the device node with a regular file).
TEST_F(VoxelizeCli, OutputOntoADeviceIsRefused) {
  const CliRun run = RunPliant("voxelize " + Mesh("box_1x2x3.stl") + " -r 0.25 --out /dev/full", true);
  EXPECT_EQ(run.exit_code, 1) << run.out;
  EXPECT_NE(run.out.find("/dev/full: is a character device; pliant writes only regular files"), std::string::npos)
      << run.out;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
}

}  // namespace
