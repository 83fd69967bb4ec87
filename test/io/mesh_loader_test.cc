// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/io/mesh_loader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "pliant_test/test_data.h"
#include "support/data_files.h"
#include "support/expect_throws_message.h"

namespace pliant::io {
namespace {

std::string Mesh(const std::string& name) { return std::string(PLIANT_TEST_FIXTURE_DIR) + "/meshes/" + name; }
using test::BrokenFixture;

void ExpectBounds(const model::TriangleMesh& mesh, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                  double tol = 1e-6) {
  const Eigen::AlignedBox3d b = model::ComputeBounds(mesh);
  EXPECT_TRUE(b.min().isApprox(lo, tol) || (b.min() - lo).norm() < tol) << b.min().transpose();
  EXPECT_TRUE(b.max().isApprox(hi, tol) || (b.max() - hi).norm() < tol) << b.max().transpose();
}

TEST(LoadTriangleMesh, AsciiStlBox) {
  const model::TriangleMesh m = LoadTriangleMesh(Mesh("box_1x2x3.stl"));
  EXPECT_EQ(m.num_triangles(), 12u);
  EXPECT_EQ(m.num_vertices(), 8u);  // welded from 36 facet corners
  ExpectBounds(m, {0, 0, 0}, {1, 2, 3});
  EXPECT_NEAR(model::ComputeSignedVolume(m), 6.0, 1e-9);
  EXPECT_NEAR(model::ComputeSurfaceArea(m), 22.0, 1e-9);
}

TEST(LoadTriangleMesh, ObjQuadsAreTriangulated) {
  const model::TriangleMesh m = LoadTriangleMesh(Mesh("box_1x2x3.obj"));
  EXPECT_EQ(m.num_triangles(), 12u);
  EXPECT_EQ(m.num_vertices(), 8u);
  ExpectBounds(m, {0, 0, 0}, {1, 2, 3});
  EXPECT_NEAR(model::ComputeSignedVolume(m), 6.0, 1e-9);
}

TEST(LoadTriangleMesh, PlyTetrahedron) {
  const model::TriangleMesh m = LoadTriangleMesh(Mesh("tetrahedron.ply"));
  EXPECT_EQ(m.num_triangles(), 4u);
  EXPECT_EQ(m.num_vertices(), 4u);
  EXPECT_NEAR(model::ComputeSignedVolume(m), 1.0 / 6.0, 1e-9);
}

// OMPL.app's robot centre is the vertex mean, not the bounding-box centre: the tetrahedron's
// corners each appear once per face (flat normals), so the mean is (1/4, 1/4, 1/4), while the
// box centre is (1/2, 1/2, 1/2).
TEST(LoadOmplAppRobotMesh, CentreIsTheVertexMeanAfterOmplAppsSteps) {
  const OmplAppRobotMesh robot = LoadOmplAppRobotMesh(Mesh("tetrahedron.ply"));
  EXPECT_TRUE(robot.center.isApprox(Eigen::Vector3d::Constant(0.25), 1e-12)) << robot.center.transpose();
  EXPECT_EQ(robot.mesh.num_triangles(), 4u);
  EXPECT_TRUE(model::ComputeBounds(robot.mesh).center().isApprox(Eigen::Vector3d::Constant(0.5), 1e-12));
  EXPECT_THROW(LoadOmplAppRobotMesh(Mesh("missing.ply")), FileError);
}

// A Collada file nesting 20 000 <node> elements overflowed assimp's recursive reader (issue 11);
// it is refused before assimp sees it.
TEST(LoadTriangleMesh, DeeplyNestedColladaIsRefusedBeforeAssimp) {
  std::string text = "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\">";
  for (int i = 0; i < 20000; ++i) text += "<node>";
  for (int i = 0; i < 20000; ++i) text += "</node>";
  text += "</visual_scene></library_visual_scenes></COLLADA>";
  const std::string path = (std::filesystem::temp_directory_path() / "pliant_deep.dae").string();
  std::ofstream(path) << text;
  try {
    LoadTriangleMesh(path);
    ADD_FAILURE() << "no error";
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find("nested deeper than 1000 levels"), std::string::npos) << e.what();
  }
}

TEST(LoadTriangleMesh, ScaleForUnitlessFormats) {
  MeshLoadOptions options;
  options.scale = 0.001;  // as for an STL written in millimetres
  const model::TriangleMesh m = LoadTriangleMesh(Mesh("box_1x2x3.stl"), options);
  ExpectBounds(m, {0, 0, 0}, {0.001, 0.002, 0.003}, 1e-12);
  options.scale = 0.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(LoadTriangleMesh(Mesh("box_1x2x3.stl"), options), "scale");
}

TEST(LoadTriangleMesh, ColladaUnitAndZUpGiveTheFileCoordinatesInMetres) {
  // 100 x 200 x 300 cm, Z_UP: assimp applies the unit and rotates to Y-up; we rotate back.
  const model::TriangleMesh m = LoadTriangleMesh(Mesh("box_cm_zup.dae"));
  EXPECT_EQ(m.num_triangles(), 12u);
  ExpectBounds(m, {0, 0, 0}, {1, 2, 3});
  EXPECT_NEAR(model::ComputeSignedVolume(m), 6.0, 1e-6);
  // As imported (assimp's Y-up, the frame OMPL.app configs use): (x, y, z) -> (x, z, -y).
  MeshLoadOptions as_imported;
  as_imported.frame = MeshFrame::kAsImported;
  ExpectBounds(LoadTriangleMesh(Mesh("box_cm_zup.dae"), as_imported), {0, 0, -2}, {1, 3, 0});
}

TEST(LoadTriangleMesh, ColladaYUpIsTurnedToZUp) {
  // The file's box is 1 (x) by 3 (y, up) by 2 (z); in Z-up, (x, y, z) -> (x, -z, y).
  const model::TriangleMesh m = LoadTriangleMesh(Mesh("box_yup.dae"));
  ExpectBounds(m, {0, -2, 0}, {1, 0, 3});
  EXPECT_NEAR(model::ComputeSignedVolume(m), 6.0, 1e-6);  // a rotation keeps the orientation
  MeshLoadOptions as_imported;
  as_imported.frame = MeshFrame::kAsImported;
  ExpectBounds(LoadTriangleMesh(Mesh("box_yup.dae"), as_imported), {0, 0, 0}, {1, 3, 2});
}

TEST(LoadMeshParts, NodeTransformsAndNames) {
  const std::vector<MeshPart> parts = LoadMeshParts(Mesh("two_parts.dae"));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "left");
  EXPECT_EQ(parts[1].name, "right");
  // left: unit cube moved by (-2, 0, 1).
  ExpectBounds(parts[0].mesh, {-2, 0, 1}, {-1, 1, 2});
  EXPECT_NEAR(model::ComputeSignedVolume(parts[0].mesh), 1.0, 1e-6);
  // right: scaled by 2, turned 90° about z ((x, y) -> (-y, x)), moved by (2, 0, 1).
  ExpectBounds(parts[1].mesh, {0, 0, 1}, {2, 2, 3});
  EXPECT_NEAR(model::ComputeSignedVolume(parts[1].mesh), 8.0, 1e-6);
  const model::TriangleMesh all = LoadTriangleMesh(Mesh("two_parts.dae"));
  EXPECT_EQ(all.num_triangles(), 24u);
  EXPECT_NEAR(model::ComputeSignedVolume(all), 9.0, 1e-6);
}

TEST(LoadTriangleMesh, LimitsAreEnforced) {
  MeshLoadOptions options;
  options.max_triangles = 11;
  PLIANT_EXPECT_THROWS_MESSAGE(LoadTriangleMesh(Mesh("box_1x2x3.stl"), options), FileError,
                               "more than 11 triangles (MeshLoadOptions::max_triangles)");
  options = MeshLoadOptions();
  options.max_vertices = 7;
  PLIANT_EXPECT_THROWS_MESSAGE(LoadTriangleMesh(Mesh("box_1x2x3.obj"), options), FileError, "more than 7 vertices");
  options = MeshLoadOptions();
  options.max_file_bytes = 100;
  PLIANT_EXPECT_THROWS_MESSAGE(LoadTriangleMesh(Mesh("box_1x2x3.stl"), options), FileError,
                               "above the limit of 100");
}

TEST(LoadTriangleMesh, BadFilesGiveClearErrors) {
  const struct {
    std::string file;
    std::string message;
  } cases[] = {
      {Mesh("missing.stl"), "missing.stl: cannot open mesh file (no such file)"},
      {std::string(PLIANT_TEST_FIXTURE_DIR) + "/meshes", "unsupported mesh format ''"},
      {Mesh("box.fbx"), "unsupported mesh format '.fbx' (supported: .dae, .stl, .obj, .ply, .off)"},
      {BrokenFixture("empty.stl"), "empty.stl: the mesh file is empty"},
      {BrokenFixture("truncated_ascii.stl"), "truncated ASCII STL"},
      {BrokenFixture("truncated_binary.stl"), "truncated_binary.stl: cannot import the mesh"},
      {BrokenFixture("header_only.stl"), "truncated ASCII STL"},
      {BrokenFixture("corrupt.dae"), "corrupt.dae: cannot import the mesh"},
      {BrokenFixture("no_triangles.obj"), "no_triangles.obj: the mesh file contains no triangles"},
      {BrokenFixture("bad_index.obj"), "bad_index.obj: cannot import the mesh: OBJ: vertex index out of range"},
      {BrokenFixture("truncated_ascii.ply"),
       "truncated_ascii.ply: truncated PLY: the PLY header declares 8 vertices and 12 faces (20 elements in all), "
       "but the file has only 15 data lines"},
      {BrokenFixture("truncated_binary.ply"),
       "truncated_binary.ply: truncated PLY: the PLY header declares 8 vertices and 12 faces, which take at least 252 "
       "bytes of data; the file has 187"},
      {BrokenFixture("huge_vertex_count.ply"),
       "huge_vertex_count.ply: the PLY header declares 2000000000 vertices and 1 faces, more vertices than the limit "
       "of 60000000 (MeshLoadOptions::max_vertices)"},
      {BrokenFixture("zero_area.stl"), "zero_area.stl: every triangle of the mesh has zero area"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    PLIANT_EXPECT_THROWS_MESSAGE(LoadTriangleMesh(c.file), FileError, c.message);
  }
  // A NaN coordinate never reaches the caller: assimp drops the vertex or the loader refuses it.
  PLIANT_EXPECT_THROWS_MESSAGE(LoadTriangleMesh(BrokenFixture("nan_vertex.obj")), FileError, "nan_vertex.obj: ");
}

TEST(LoadTriangleMesh, FileOfAnotherFormatIsRefused) {
  // An OBJ renamed .stl: assimp's STL importer cannot read it and another importer must not.
  const std::string renamed = (std::filesystem::temp_directory_path() / "pliant_obj_named.stl").string();
  std::filesystem::copy_file(Mesh("box_1x2x3.obj"), renamed, std::filesystem::copy_options::overwrite_existing);
  PLIANT_EXPECT_THROWS_MESSAGE(LoadTriangleMesh(renamed), FileError, "pliant_obj_named.stl: ");
  std::filesystem::remove(renamed);
}

// Third-party data (PLIANT_SHARED_DATA_DIR); skipped when absent.
std::string Shared(const std::string& relative) { return std::string(PLIANT_SHARED_DATA_DIR) + "/" + relative; }

TEST(LoadTriangleMeshSharedData, OmplAppEasyEnvironment) {
  const std::string file = Shared("omplapp/3D/Easy_env.dae");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "shared data absent: " << file;
  const model::TriangleMesh m = LoadTriangleMesh(file);
  EXPECT_EQ(m.num_triangles(), 176u);  // SketchUp's 296 faces include edge lines, which are dropped
  EXPECT_EQ(m.num_vertices(), 46u);
  // Z_UP SketchUp file in its own coordinates; OMPL.app's Y-up bounds are (x, z, -y) of these.
  MeshLoadOptions as_imported;
  as_imported.frame = MeshFrame::kAsImported;
  const Eigen::AlignedBox3d z_up = model::ComputeBounds(m);
  const Eigen::AlignedBox3d y_up = model::ComputeBounds(LoadTriangleMesh(file, as_imported));
  EXPECT_NEAR(y_up.min().x(), z_up.min().x(), 1e-9);
  EXPECT_NEAR(y_up.min().y(), z_up.min().z(), 1e-9);
  EXPECT_NEAR(y_up.min().z(), -z_up.max().y(), 1e-9);
  // OMPL.app's Easy.cfg volume is y in [-24.25, 321.25], z in [-504.855, -72.855] (its Y-up frame).
  EXPECT_NEAR(z_up.min().z(), -24.25, 1e-3);
  EXPECT_NEAR(z_up.max().y(), 504.855, 1e-3);
  std::printf("Easy_env: %zu triangles, %zu vertices, bounds (%g %g %g) .. (%g %g %g)\n", m.num_triangles(),
              m.num_vertices(), z_up.min().x(), z_up.min().y(), z_up.min().z(), z_up.max().x(), z_up.max().y(),
              z_up.max().z());
}

TEST(LoadTriangleMeshSharedData, PandaLink0Stl) {
  const std::string file = Shared("example-robot-data/robots/panda_description/meshes/collision/link0.stl");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "shared data absent: " << file;
  const model::TriangleMesh m = LoadTriangleMesh(file);
  EXPECT_EQ(m.num_triangles(), 200u);  // binary STL: (10084 - 84) / 50 facets
  const Eigen::AlignedBox3d b = model::ComputeBounds(m);
  std::printf("panda link0: %zu triangles, %zu vertices, bounds (%g %g %g) .. (%g %g %g), volume %g\n",
              m.num_triangles(), m.num_vertices(), b.min().x(), b.min().y(), b.min().z(), b.max().x(), b.max().y(),
              b.max().z(), model::ComputeSignedVolume(m));
}

}  // namespace
}  // namespace pliant::io
