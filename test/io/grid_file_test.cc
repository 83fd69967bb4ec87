// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/io/grid_file.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "pliant_test/test_data.h"
#include "support/data_files.h"
#include "support/expect_throws_message.h"

namespace pliant::io {
namespace {

using deform::DeformationVoxel;

using test::BrokenFixture;

class GridFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("pliant_grid_file_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  static grid::VoxelGrid<DeformationVoxel> SampleGrid() {
    Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
    X_WG.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    X_WG.translation() = Eigen::Vector3d(-1.5, 0.25, 7.0);
    grid::VoxelGrid<DeformationVoxel> g(grid::GridGeometry(X_WG, 0.05, grid::GridIndex(7, 5, 3)),
                                        DeformationVoxel::Empty());
    for (std::int64_t i = 0; i < g.num_cells(); ++i)
      if (i % 3 == 0) g[i] = DeformationVoxel{static_cast<float>(i % 5) / 4.0f, 0.125f * static_cast<float>(i), 1u + static_cast<std::uint32_t>(i % 4)};
    g[4] = DeformationVoxel{0.0f, std::numeric_limits<float>::infinity(), 9u};  // "never deform" is valid
    return g;
  }

  std::filesystem::path dir_;
};

TEST_F(GridFileTest, RoundTripIsExact) {
  const auto g = SampleGrid();
  WriteGridFile(Path("a.pgrid"), g);
  EXPECT_EQ(std::filesystem::file_size(Path("a.pgrid")), kGridFileHeaderBytes + 105 * kGridFileCellBytes);
  const auto r = ReadGridFile(Path("a.pgrid"));
  EXPECT_EQ(r.geometry().dims(), g.geometry().dims());
  EXPECT_EQ(r.geometry().resolution(), g.geometry().resolution());
  EXPECT_EQ(r.geometry().X_WG().matrix(), g.geometry().X_WG().matrix());  // bit-exact doubles
  EXPECT_EQ(r.values(), g.values());
  // Only the final file remains: the temporary one was renamed.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST_F(GridFileTest, OverwriteReplacesTheWholeFile) {
  WriteGridFile(Path("a.pgrid"), SampleGrid());
  grid::VoxelGrid<DeformationVoxel> one(grid::GridGeometry(Eigen::Isometry3d::Identity(), 1.0, grid::GridIndex(1, 1, 1)),
                                        DeformationVoxel::Rigid(2.0f, 5u));
  WriteGridFile(Path("a.pgrid"), one);
  const auto r = ReadGridFile(Path("a.pgrid"));
  EXPECT_EQ(r.num_cells(), 1);
  EXPECT_EQ(r[0], DeformationVoxel::Rigid(2.0f, 5u));
}

TEST_F(GridFileTest, UnwritableDirectoryIsAClearError) {
  PLIANT_EXPECT_THROWS_MESSAGE(WriteGridFile(Path("no/such/dir/a.pgrid"), SampleGrid()), FileError,
                               "a.pgrid: cannot create the temporary file");
}

TEST_F(GridFileTest, MemoryCapIsCheckedBeforeAllocating) {
  WriteGridFile(Path("a.pgrid"), SampleGrid());
  PLIANT_EXPECT_THROWS_MESSAGE(ReadGridFile(Path("a.pgrid"), 1000), FileError,
                               "the grid needs 1260 bytes, above the memory cap of 1000 bytes");
}

TEST_F(GridFileTest, CorruptPayloadFailsTheChecksum) {
  WriteGridFile(Path("a.pgrid"), SampleGrid());
  {
    std::fstream f(Path("a.pgrid"), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(kGridFileHeaderBytes + 20));
    f.put('\x7f');
  }
  PLIANT_EXPECT_THROWS_MESSAGE(ReadGridFile(Path("a.pgrid")), FileError, "payload checksum mismatch");
}

TEST_F(GridFileTest, TrailingBytesAreAnError) {
  WriteGridFile(Path("a.pgrid"), SampleGrid());
  {
    std::ofstream f(Path("a.pgrid"), std::ios::app | std::ios::binary);
    f << "x";
  }
  PLIANT_EXPECT_THROWS_MESSAGE(ReadGridFile(Path("a.pgrid")), FileError, "trailing bytes: 1445 bytes, expected 1444");
}

TEST_F(GridFileTest, EmptyAndMissingFiles) {
  { std::ofstream f(Path("empty.pgrid")); }
  PLIANT_EXPECT_THROWS_MESSAGE(ReadGridFile(Path("empty.pgrid")), FileError, "empty.pgrid: not a pliant grid file (0 bytes)");
  PLIANT_EXPECT_THROWS_MESSAGE(ReadGridFile(Path("missing.pgrid")), FileError, "missing.pgrid: cannot open grid file");
  PLIANT_EXPECT_THROWS_MESSAGE(ReadGridFile(dir_.string()), FileError, "cannot open grid file");
}

TEST(GridFileFixtures, BrokenFilesGiveClearErrors) {
  const struct {
    std::string file;
    std::string message;
  } cases[] = {
      {"grid_bad_magic.pgrid", "grid_bad_magic.pgrid: not a pliant grid file (bad magic; expected 'PLIANTGR')"},
      {"grid_truncated.pgrid", "grid_truncated.pgrid: truncated grid file: 234 bytes, expected 280"},
      {"grid_huge_dims.pgrid", "grid of 100000 x 100000 x 100000 cells exceeds the limit of 2147483647 cells"},
      {"grid_over_memory_cap.pgrid", "the grid needs 12000000000 bytes, above the memory cap of 4294967296 bytes"},
      {"grid_nonfinite.pgrid", "grid_nonfinite.pgrid: cell 1 (1, 0, 0): deformability must be in [0, 1], got nan"},
      {"grid_count_mismatch.pgrid", "header cell count 3 does not match the dims (2 cells)"},
      {"empty.stl", "not a pliant grid file (0 bytes)"},
      {"corrupt.dae", "not a pliant grid file (bad magic"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    PLIANT_EXPECT_THROWS_MESSAGE(ReadGridFile(BrokenFixture(c.file)), FileError, c.message);
  }
}

}  // namespace
}  // namespace pliant::io
