// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the scenario reader: every section and key, state-space inference, overrides, the
/// builders, and one test per class of bad input (the message names file, line, key, value).
#include <pliant/io/scenario.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <utility>

#include "support/config_error_message.h"
#include "support/data_files.h"
#include "support/minimal_scenario.h"

#include <pliant_test/test_data.h>

namespace pliant::io {
namespace {

using deform::DeformationVoxel;

// The message of the ConfigError thrown by f (fails the test if none is thrown).
using test::ConfigErrorOf;

// A small valid R^3 scenario; line numbers are referred to by the tests.
const char* const kBase = test::kMinimalScenario;

// kBase with the first occurrence of `from` replaced by `to`.
std::string With(const std::string& from, const std::string& to) {
  std::string text = kBase;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string ParseError(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return ConfigErrorOf([&] { ParseScenario(text, "s.cfg", overrides); });
}

using test::FixtureScenario;

TEST(Scenario, ReadsTheBaseScenario) {
  const Scenario s = ParseScenario(kBase, "dir/base.cfg");
  EXPECT_EQ(s.source, "dir/base.cfg");
  EXPECT_EQ(s.problem.name, "base");  // file stem by default
  EXPECT_EQ(s.problem.state_space, RigidBodySpace::kTranslation3);
  EXPECT_EQ(s.problem.start.position, Eigen::Vector3d(0.05, 0.05, 0.05));
  EXPECT_EQ(s.problem.threshold, 1e-6);
  EXPECT_FALSE(s.problem.volume.has_value());
  ASSERT_TRUE(s.grid.has_value());
  EXPECT_EQ(s.grid->dims, Eigen::Vector3i(20, 20, 10));
  EXPECT_EQ(s.grid->out_of_bounds, deform::OutOfBoundsPolicy::kInfeasible);
  EXPECT_EQ(s.grid->padding, 0.0);
  EXPECT_EQ(s.grid->max_memory_bytes, std::size_t{4096} << 20);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].voxel, (DeformationVoxel{0.5f, 2.0f, 1}));  // auto id 1
  ASSERT_EQ(s.environment_shapes.size(), 1u);
  EXPECT_EQ(s.environment_shapes[0].name, "wall");
  ASSERT_TRUE(s.body.has_value());
  EXPECT_EQ(BuildBody(s)->size(), 1);
  const auto env = BuildEnvironment(s);
  EXPECT_EQ(env->at({10, 5, 5}), (DeformationVoxel{0.5f, 2.0f, 1}));
  EXPECT_EQ(env->at({12, 5, 5}), DeformationVoxel::Empty());
  // Without a volume, the planning volume is the grid box.
  const Eigen::AlignedBox3d v = PlanningVolume(s);
  EXPECT_TRUE(v.min().isZero(0.0));
  EXPECT_TRUE(v.max().isApprox(Eigen::Vector3d(0.2, 0.2, 0.1)));
}

TEST(Scenario, InfersSe2AndSe3AsOmplAppDoes) {
  const std::string tail = std::string(kBase).substr(std::string(kBase).find("[pliant.grid]"));
  const Scenario se2 = ParseScenario(
      "[problem]\nstart.x = 0.05\nstart.y = 0.05\nstart.theta = 1.5\ngoal.x = 0.1\ngoal.y = 0.1\ngoal.theta = 0\n" +
          tail,
      "se2.cfg");
  EXPECT_EQ(se2.problem.state_space, RigidBodySpace::kSE2);
  EXPECT_EQ(se2.problem.start.theta, 1.5);
  EXPECT_TRUE(se2.problem.start.ToIsometry().isApprox(Eigen::Translation3d(0.05, 0.05, 0) *
                                                      Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ())));
  const Scenario se3 = ParseScenario(
      "[problem]\nstart.x = 0.05\nstart.y = 0.05\nstart.z = 0.05\nstart.axis.x = 2\nstart.axis.y = 0\n"
      "start.axis.z = 0\nstart.theta = 0.5\ngoal.x = 0.1\ngoal.y = 0.1\ngoal.z = 0.05\ngoal.axis.x = 0\n"
      "goal.axis.y = 0\ngoal.axis.z = 1\ngoal.theta = 0\n" +
          tail,
      "se3.cfg");
  EXPECT_EQ(se3.problem.state_space, RigidBodySpace::kSE3);
  EXPECT_EQ(se3.problem.start.axis, Eigen::Vector3d::UnitX());  // normalised
  // z without axis keys cannot be inferred (R^3 must be explicit).
  EXPECT_EQ(ParseError(With("statespace = r3\n", "")),
            "s.cfg:1: [problem] cannot infer the state space: start.z/goal.z without axis keys; set statespace = "
            "r3, or give start.axis.* and start.theta for SE(3)");
}

TEST(Scenario, KeysTheStateSpaceDoesNotUseAreErrors) {
  EXPECT_EQ(ParseError(With("goal.z = 0.05\n", "goal.z = 0.05\ngoal.theta = 0\n")),
            "s.cfg:9: [problem] goal.theta = '0': not used with statespace r3");
  EXPECT_EQ(ParseError(With("statespace = r3", "statespace = se2")),
            "s.cfg:5: [problem] start.z = '0.05': not used with statespace se2");
  EXPECT_EQ(ParseError(With("statespace = r3", "statespace = dubins")),
            "s.cfg:2: [problem] statespace = 'dubins': expected one of: r3, se2, se3");
}

TEST(Scenario, KeepsOmplAppKeysForLaterLayers) {
  const Scenario s = ParseScenario(With("[problem]\n",
                                        "[problem]\nname = demo\nrobot = r.dae\nworld = w.dae\nobjective = "
                                        "length\nobjective.threshold = 0.5\ncontrol = blimp\nthreshold = 0.01\n"
                                        "longest_valid_segment_fraction = 0.005\nsampler = gaussian\n"),
                                   "k.cfg");
  EXPECT_EQ(s.problem.name, "demo");
  EXPECT_EQ(s.problem.robot, "r.dae");
  EXPECT_EQ(s.problem.world, "w.dae");
  EXPECT_EQ(s.problem.objective, "length");
  EXPECT_EQ(s.problem.objective_threshold, 0.5);
  EXPECT_EQ(s.problem.control, "blimp");
  EXPECT_EQ(s.problem.threshold, 0.01);
  ASSERT_EQ(s.problem.ompl_context.size(), 2u);
  EXPECT_EQ(s.problem.ompl_context[0],
            std::make_pair(std::string("longest_valid_segment_fraction"), std::string("0.005")));
  // Meshes are loaded when building, not when reading.
  // A missing mesh is the mesh file's FileError (naming the scenario), not a ConfigError.
  const std::string missing = "r.dae: cannot open mesh file (no such file) (a mesh of scenario k.cfg)";
  EXPECT_EQ(test::FileErrorOf([&] { BuildEnvironment(s); }), missing);
  EXPECT_EQ(test::FileErrorOf([&] { BuildBody(s); }), missing);
}

TEST(Scenario, ReadsTheRotationWeight) {
  const std::string file = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/halfsoft.cfg";
  EXPECT_EQ(ScenarioRotationWeight(LoadScenario(file), 0.5), 1.0) << "OMPL's without the key";
  EXPECT_EQ(ScenarioRotationWeight(LoadScenario(file, {"pliant.body:rotation_weight=auto"}), 0.5), 0.5);
  EXPECT_EQ(ScenarioRotationWeight(LoadScenario(file, {"pliant.body:rotation_weight=0.25"}), 0.5), 0.25);
  for (const char* bad : {"0", "-1", "nan", "fast"})
    EXPECT_NE(test::ConfigErrorOf([&] {
                LoadScenario(file, {std::string("pliant.body:rotation_weight=") + bad});
              }).find("[pliant.body] rotation_weight = '" + std::string(bad) + "'"),
              std::string::npos)
        << bad;
}

TEST(Scenario, MissingFilesAreFileErrors) {
  const std::string missing = "/nonexistent/s.cfg";
  EXPECT_EQ(test::FileErrorOf([&] { LoadScenario(missing); }), missing + ": cannot open file: no such file");
  EXPECT_EQ(test::FileErrorOf([&] { LoadOmplAppProblem(missing); }), missing + ": cannot open file: no such file");
  EXPECT_THROW(LoadScenario(missing), std::runtime_error);  // FileError's standard base
}

TEST(Scenario, ReadsOmplAppProblemsWithMeshes) {
  const std::filesystem::path root = std::filesystem::path(PLIANT_SHARED_DATA_DIR) / "omplapp";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "OMPL.app data not found at " << root;
  IniParseOptions options;
  options.repeated_key_sections = {"planner"};
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".cfg") continue;
    SCOPED_TRACE(entry.path().string());
    ++files;
    const IniFile ini = IniFile::Load(entry.path().string(), options);
    const Scenario s = ReadScenario(ini);  // leaves [benchmark] and [planner] to the caller
    EXPECT_FALSE(s.problem.world.empty());
    EXPECT_FALSE(s.grid.has_value());
    EXPECT_TRUE(s.problem.volume.has_value());
    ASSERT_TRUE(s.meshes.has_value());  // meshes are loaded by BuildEnvironment (omplapp_scenario_test)
    EXPECT_FALSE(s.meshes->world.empty());
    // Strict loading rejects the benchmark sections.
    EXPECT_NE(ConfigErrorOf([&] { LoadScenario(entry.path().string()); }).find("unknown section [benchmark]"),
              std::string::npos);
  }
  EXPECT_GT(files, 0);
}

TEST(Scenario, GridFromMinMaxOriginRpyPaddingAndPolicy) {
  const Scenario s = ParseScenario(With("dims = 20 20 10\n",
                                        "min = 0 -0.1 0\nmax = 0.2 0.1 0.095\nout_of_bounds = rigid\n"
                                        "padding = 0.01\nmax_memory_mb = 16\n"),
                                   "g.cfg");
  EXPECT_EQ(s.grid->dims, Eigen::Vector3i(20, 20, 10));  // ceil(0.095 / 0.01) = 10
  EXPECT_EQ(s.grid->X_WG.translation(), Eigen::Vector3d(0, -0.1, 0));
  EXPECT_EQ(s.grid->out_of_bounds, deform::OutOfBoundsPolicy::kRigid);
  EXPECT_EQ(s.grid->max_memory_bytes, std::size_t{16} << 20);
  const auto env = BuildEnvironment(s);
  // The wall x ∈ [0.09, 0.11] grows by the 0.01 m padding to [0.08, 0.12]; cell i has its
  // centre at x = (i + ½)·0.01; cell row j = 15 is at y = 0.055.
  EXPECT_EQ(env->at({7, 15, 5}), DeformationVoxel::Empty());   // x = 0.075
  EXPECT_EQ(env->at({8, 15, 5}).sensitivity, 2.0f);            // x = 0.085, wall only when padded
  EXPECT_EQ(env->at({11, 15, 5}).sensitivity, 2.0f);           // x = 0.115
  EXPECT_EQ(env->at({12, 15, 5}), DeformationVoxel::Empty());  // x = 0.125
  const auto unpadded =
      BuildEnvironment(ParseScenario(With("dims = 20 20 10\n", "min = 0 -0.1 0\nmax = 0.2 0.1 0.1\n"), "u.cfg"));
  EXPECT_EQ(unpadded->at({8, 15, 5}), DeformationVoxel::Empty());
  EXPECT_EQ(unpadded->at({9, 15, 5}).sensitivity, 2.0f);
  const Scenario r =
      ParseScenario(With("dims = 20 20 10\n", "dims = 20 20 10\norigin = 1 2 3\nrpy = 0 0 1.5\n"), "r.cfg");
  EXPECT_EQ(r.grid->X_WG.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(r.grid->X_WG.linear().isApprox(Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
}

TEST(Scenario, ShapesApplyInFileOrderAndEmptyCarvesHoles) {
  const Scenario s = ParseScenario(
      std::string(kBase) +
          "[pliant.cylinder.hole]\ncenter = 0.1 0.1 0.05\nradius = 0.03\nlength = 0.2\nrpy = 1.5707963267948966 0 "
          "0\nmaterial = empty\n"
          "[pliant.material.soft]\ndeformability = 1\nsensitivity = inf\nobject_id = 7\n"
          "[pliant.box.late]\nmin = 0 0 0\nmax = 0.02 0.02 0.02\nmaterial = soft\n",
      "o.cfg");
  ASSERT_EQ(s.environment_shapes.size(), 3u);
  EXPECT_EQ(s.environment_shapes[1].kind, deform::ShapeKind::kCylinder);
  EXPECT_EQ(s.materials[1].voxel.object_id, 7u);
  EXPECT_TRUE(std::isinf(s.materials[1].voxel.sensitivity));
  const auto env = BuildEnvironment(s);
  EXPECT_EQ(env->at({10, 10, 5}), DeformationVoxel::Empty());  // the cylinder (axis along y) carved it
  EXPECT_EQ(env->at({10, 10, 9}).sensitivity, 2.0f);           // outside the radius
  EXPECT_EQ(env->at({1, 1, 1}).object_id, 7u);
}

TEST(Scenario, AutoObjectIdsSkipExplicitOnes) {
  const Scenario s = ParseScenario(With("[pliant.box.wall]",
                                        "[pliant.material.a]\ndeformability = 0\nsensitivity = 1\nobject_id = 1\n"
                                        "[pliant.material.b]\ndeformability = 0\nsensitivity = 1\n[pliant.box.wall]"),
                                   "ids.cfg");
  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[0].voxel.object_id, 2u);  // wall: 1 is taken by a
  EXPECT_EQ(s.materials[1].voxel.object_id, 1u);
  EXPECT_EQ(s.materials[2].voxel.object_id, 3u);
}

TEST(Scenario, BodyLatticeAndIncludeEmpty) {
  const Scenario s = ParseScenario(
      With("resolution = 0.01\n[pliant.body.box",
           "resolution = 0.01\ninclude_empty = yes\nlattice_min = -1 -1 0\nlattice_max = 1 1 0\n[pliant.body.box"),
      "b.cfg");
  EXPECT_TRUE(s.body->sampling.include_empty);
  EXPECT_EQ(s.body->sampling.lattice_max, Eigen::Vector3i(1, 1, 0));
  const auto body = BuildBody(s);
  EXPECT_EQ(body->size(), 9);
}

TEST(Scenario, OverridesChangeValuesAndRejectUnknownNames) {
  const Scenario s = ParseScenario(
      kBase, "o.cfg", {"pliant.material.wall:deformability=0", "pliant.grid:padding=0.01", "problem:start.x=0.06"});
  EXPECT_EQ(s.materials[0].voxel.deformability, 0.0f);
  EXPECT_EQ(s.grid->padding, 0.01);
  EXPECT_EQ(s.problem.start.position.x(), 0.06);
  EXPECT_EQ(ParseError(kBase, {"pliant.material.glass:deformability=0"}),
            "s.cfg: override 'pliant.material.glass:deformability=0': unknown section [pliant.material.glass] (not in "
            "the file)");
  EXPECT_EQ(ParseError(kBase, {"pliant.material.wall:stiffness=3"}),
            "s.cfg: override 'pliant.material.wall:stiffness=3': unknown key 'stiffness' in [pliant.material.wall]");
  EXPECT_EQ(ParseError(kBase, {"pliant.material.wall:deformability=2"}),
            "s.cfg: override 'pliant.material.wall:deformability=2': [pliant.material.wall] deformability = '2': "
            "deformability must be in [0, 1]");
}

// ------------------------------------------------------------------- bad inputs, one class each

TEST(ScenarioBadInput, NaN) {
  EXPECT_EQ(ParseError(With("start.y = 0.05", "start.y = nan")),
            "s.cfg:4: [problem] start.y = 'nan': NaN is not allowed");
}

TEST(ScenarioBadInput, NegativeDeformability) {
  EXPECT_EQ(ParseError(With("deformability = 0.5", "deformability = -0.1")),
            "s.cfg:13: [pliant.material.wall] deformability = '-0.1': deformability must be in [0, 1]");
}

TEST(ScenarioBadInput, DeformabilityAboveOne) {
  const std::string message = ConfigErrorOf([] { LoadScenario(FixtureScenario("bad_deformability.cfg")); });
  EXPECT_EQ(message, FixtureScenario("bad_deformability.cfg") +
                         ":16: [pliant.material.wall] deformability = '1.5': deformability must be in [0, 1]");
}

TEST(ScenarioBadInput, NegativeSensitivity) {
  EXPECT_EQ(ParseError(With("sensitivity = 2", "sensitivity = -inf")),
            "s.cfg:14: [pliant.material.wall] sensitivity = '-inf': sensitivity must be >= 0 (or inf)");
  EXPECT_EQ(ParseError(With("sensitivity = 2", "sensitivity = 1e39")),
            "s.cfg:14: [pliant.material.wall] sensitivity = '1e39': sensitivity exceeds the float range");
}

TEST(ScenarioBadInput, NonPositiveResolution) {
  EXPECT_EQ(ParseError(With("resolution = 0.01", "resolution = 0")),
            "s.cfg:10: [pliant.grid] resolution = '0': resolution must be > 0");
  EXPECT_EQ(ParseError(With("[pliant.body]\nresolution = 0.01", "[pliant.body]\nresolution = -1")),
            "s.cfg:20: [pliant.body] resolution = '-1': resolution must be > 0");
  EXPECT_EQ(ParseError(With("resolution = 0.01", "resolution = 1e-12")),
            "s.cfg:10: [pliant.grid] resolution = '1e-12': resolution must be >= 1e-9 m");
}

TEST(ScenarioBadInput, HugeGridExceedsTheMemoryCapBeforeAllocating) {
  EXPECT_EQ(ConfigErrorOf([] { LoadScenario(FixtureScenario("huge_grid.cfg")); }),
            FixtureScenario("huge_grid.cfg") +
                ":14: [pliant.grid] dims = '100000 100000 100000': the grid of 100000 x 100000 x 100000 cells needs "
                "12000000000000000 bytes, above the cap of 4096 MiB ([pliant.grid] max_memory_mb)");
  // min/max at a tiny resolution blames the resolution.
  EXPECT_NE(ParseError(With("dims = 20 20 10", "min = 0 0 0\nmax = 10 10 10"), {"pliant.grid:resolution=0.001"})
                .find("[pliant.grid] resolution = '0.001': the grid of 10000 x 10000 x 10000 cells"),
            std::string::npos);
  // A smaller cap rejects the base grid (4000 cells, 48000 bytes) only if set below it.
  EXPECT_NO_THROW(ParseScenario(kBase, "s.cfg", {"pliant.grid:max_memory_mb=1"}));
  // The body lattice is capped too.
  EXPECT_NE(ParseError(With("size = 0.01 0.01 0.01", "size = 10 10 10")).find("the body lattice of"),
            std::string::npos);
}

TEST(ScenarioBadInput, StartOutsideTheVolume) {
  EXPECT_EQ(ConfigErrorOf([] { LoadScenario(FixtureScenario("start_outside_volume.cfg")); }),
            FixtureScenario("start_outside_volume.cfg") +
                ":6: [problem] start.y = '0.9': start position (0.1, 0.9) lies outside the volume [(0, 0), (0.6, "
                "0.6)]");
}

TEST(ScenarioBadInput, GoalOutsideTheVolumeAndEmptyVolume) {
  const std::string volume =
      "goal.z = 0.05\nvolume.min.x = 0\nvolume.min.y = 0\nvolume.min.z = 0\nvolume.max.x = 0.1\nvolume.max.y = "
      "0.2\nvolume.max.z = 0.1\n";
  EXPECT_NE(ParseError(With("goal.z = 0.05\n", volume)).find("s.cfg:6: [problem] goal.x = '0.15': goal position"),
            std::string::npos);
  EXPECT_NE(ParseError(With("goal.z = 0.05\n", "goal.z = 0.05\nvolume.min.x = 0\n"))
                .find("[problem] is missing required key 'volume.max.x'"),
            std::string::npos);
  EXPECT_EQ(ParseError(With("goal.z = 0.05\n",
                            "goal.z = 0.05\nvolume.min.x = 0\nvolume.min.y = 0\nvolume.min.z = "
                            "0\nvolume.max.x = 0\nvolume.max.y = 1\nvolume.max.z = 1\n")),
            "s.cfg:12: [problem] volume.max.x = '0': must exceed volume.min.x = 0");
}

TEST(ScenarioBadInput, MissingRequiredKeysAndSections) {
  EXPECT_EQ(ParseError(With("goal.y = 0.15\n", "")), "s.cfg:1: [problem] is missing required key 'goal.y'");
  EXPECT_EQ(ParseError(With("sensitivity = 2\n", "")),
            "s.cfg:12: [pliant.material.wall] is missing required key 'sensitivity'");
  EXPECT_EQ(ParseError(With("material = wall\n", "")),
            "s.cfg:15: [pliant.box.wall] is missing required key 'material'");
  EXPECT_EQ(ParseError(With("dims = 20 20 10\n", "")),
            "s.cfg:9: [pliant.grid] is missing required key 'dims' (or 'min' and 'max')");
  EXPECT_EQ(ParseError(With("size = 0.02 0.2 0.1\n", "")),
            "s.cfg:15: [pliant.box.wall] is missing required key 'size' (or 'min' and 'max')");
  EXPECT_EQ(ParseError(With("[pliant.grid]\nresolution = 0.01\ndims = 20 20 10\n", "")),
            "s.cfg: missing required section [pliant.grid] (or a mesh 'world' in [problem])");
  EXPECT_EQ(ParseError(std::string(kBase).substr(std::string(kBase).find("[pliant.grid]"))),
            "s.cfg: missing required section [problem]");
  const std::string no_body = std::string(kBase).substr(0, std::string(kBase).find("[pliant.body]"));
  EXPECT_EQ(ParseError(no_body), "s.cfg: missing required section [pliant.body] (or a mesh 'robot' in [problem])");
  EXPECT_EQ(ParseError(no_body + "[pliant.body]\nresolution = 0.01\n"),
            "s.cfg:19: [pliant.body] needs at least one [pliant.body.box.NAME] or [pliant.body.cylinder.NAME] "
            "section");
  EXPECT_EQ(ParseError(no_body + "[pliant.body.box.p]\nsize = 1 1 1\nmaterial = wall\n"),
            "s.cfg:19: [pliant.body.box.p] is a body shape, but the file has no [pliant.body] section");
}

TEST(ScenarioBadInput, UnknownSectionsAndKeys) {
  EXPECT_EQ(ParseError(With("[pliant.body]", "[pliant.sphere.ball]\nradius = 1\n[pliant.body]")),
            "s.cfg:19: unknown section [pliant.sphere.ball] (known: pliant.grid, pliant.material.NAME, "
            "pliant.box.NAME, pliant.cylinder.NAME, pliant.body, pliant.body.box.NAME, pliant.body.cylinder.NAME, "
            "pliant.mesh, pliant.mesh.NODE, pliant.sim, pliant.region.NAME, pliant.probe)");
  EXPECT_EQ(ParseError(std::string(kBase) + "[benchmark]\nrun_count = 5\n"), "s.cfg:24: unknown section [benchmark]");
  EXPECT_EQ(ParseError(With("size = 0.02 0.2 0.1", "size = 0.02 0.2 0.1\ncolour = red")),
            "s.cfg:18: unknown key 'colour' in [pliant.box.wall]");
  EXPECT_EQ(ParseError(With("goal.z = 0.05", "goal.z = 0.05\nturning_radius = 1")),
            "s.cfg:9: unknown key 'turning_radius' in [problem]");
  EXPECT_EQ(ParseError(With("dims = 20 20 10", "dims = 20 20 10\nradius = 1")),
            "s.cfg:12: unknown key 'radius' in [pliant.grid]");
}

TEST(ScenarioBadInput, BadShapeAndMaterialReferences) {
  EXPECT_EQ(ParseError(With("material = wall\n[pliant.body]", "material = glass\n[pliant.body]")),
            "s.cfg:18: [pliant.box.wall] material = 'glass': unknown material (defined: empty, wall)");
  EXPECT_EQ(ParseError(With("size = 0.02 0.2 0.1", "size = 0.02 0 0.1")),
            "s.cfg:17: [pliant.box.wall] size = '0.02 0 0.1': every size must be > 0");
  EXPECT_EQ(ParseError(With("size = 0.02 0.2 0.1", "size = 0.02 0.2")),
            "s.cfg:17: [pliant.box.wall] size = '0.02 0.2': expected 3 numbers, got 2");
  EXPECT_EQ(ParseError(With("center = 0.1 0.1 0.05\n", "min = 0 0 0\nmax = 1 1 1\n")),
            "s.cfg:18: [pliant.box.wall] size = '0.02 0.2 0.1': give either center and size, or min and max, not "
            "both");
  EXPECT_EQ(ParseError(With("[pliant.material.wall]", "[pliant.material.empty]")),
            "s.cfg:12: [pliant.material.empty] 'empty' is predefined (D 1, S 0, object 0) and cannot be redefined");
  EXPECT_EQ(ParseError(std::string(kBase) + "[pliant.cylinder.c]\nradius = -1\nlength = 1\nmaterial = wall\n"),
            "s.cfg:25: [pliant.cylinder.c] radius = '-1': radius must be > 0");
}

TEST(ScenarioBadInput, BadGridAndBodyOptions) {
  EXPECT_EQ(ParseError(With("dims = 20 20 10", "dims = 20 0 10")),
            "s.cfg:11: [pliant.grid] dims = '20 0 10': every dimension must be >= 1");
  EXPECT_EQ(ParseError(With("dims = 20 20 10", "dims = 20 20 10\nout_of_bounds = wall")),
            "s.cfg:12: [pliant.grid] out_of_bounds = 'wall': expected one of: free, rigid, infeasible");
  EXPECT_EQ(ParseError(With("dims = 20 20 10", "dims = 20 20 10\npadding = -0.01")),
            "s.cfg:12: [pliant.grid] padding = '-0.01': padding must be >= 0");
  EXPECT_EQ(ParseError(With("dims = 20 20 10", "dims = 20 20 10\nmin = 0 0 0")),
            "s.cfg:11: [pliant.grid] dims = '20 20 10': give either dims or min and max, not both");
  EXPECT_EQ(ParseError(With("[pliant.body]\nresolution = 0.01\n",
                            "[pliant.body]\nresolution = 0.01\nlattice_min = 0 0 0\nlattice_max = 1 -1 1\n")),
            "s.cfg:22: [pliant.body] lattice_max = '1 -1 1': lattice_max must be >= lattice_min on every axis");
  EXPECT_EQ(
      ParseError(With("[pliant.body]\nresolution = 0.01\n", "[pliant.body]\nresolution = 0.01\nlattice_min = 0 0 0\n")),
      "s.cfg:19: [pliant.body] needs both lattice_min and lattice_max, or neither");
  // A lattice range too large for the cap blames the range, not the resolution.
  EXPECT_EQ(ParseError(With("[pliant.body]\nresolution = 0.01\n",
                            "[pliant.body]\nresolution = 0.01\n"
                            "lattice_min = -9999 -9999 -9999\n"
                            "lattice_max = 9999 9999 9999\n"))
                .rfind("s.cfg:22: [pliant.body] lattice_max = '9999 9999 9999': the body lattice of", 0),
            0u);
  EXPECT_EQ(
      ParseError(With("[pliant.body]\nresolution = 0.01\n", "[pliant.body]\nresolution = 0.01\ninclude_empty = 2\n")),
      "s.cfg:21: [pliant.body] include_empty = '2': expected true/false, 1/0, yes/no or on/off");
}

}  // namespace
}  // namespace pliant::io
