// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// data/scenarios/probe_insertion.cfg, the reconstructed six-object probe-insertion scene
/// (research/algorithms.md §2.6), and its [pliant.probe] section.
#include <pliant/io/scenario.h>
#include <pliant/learning/probe_task.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <pliant_test/test_data.h>

#include "support/read_text.h"

namespace pliant::io {
namespace {

using deform::DeformationVoxel;
using learning::ProbeTask;

const std::string kFile = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/probe_insertion.cfg";

std::string FileText() { return test::ReadText(kFile); }

// Line (1-based) of the first occurrence of `needle` in the file.
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

std::string ParseError(const std::string& text) {
  try {
    (void)ParseScenario(text, "p.cfg");
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

const deform::MaterialShape& Box(const Scenario& s, const std::string& name) {
  for (const auto& shape : s.environment_shapes)
    if (shape.name == name) return shape;
  ADD_FAILURE() << "no box " << name;
  return s.environment_shapes.front();
}

TEST(ScenarioFiles, ProbeInsertionHasSixDeformableObjectsOfThreeClasses) {
  const Scenario s = LoadScenario(kFile);
  EXPECT_EQ(s.problem.name, "probe_insertion");
  EXPECT_EQ(s.problem.state_space, RigidBodySpace::kSE3);
  // name → (object id, sensitivity): two each of low 1, medium 3, high 9.
  const std::map<std::string, std::pair<std::uint32_t, float>> expected = {
      {"L1", {1, 1.0f}}, {"L2", {2, 1.0f}}, {"M1", {3, 3.0f}}, {"M2", {4, 3.0f}}, {"H1", {5, 9.0f}}, {"H2", {6, 9.0f}}};
  int objects = 0;
  for (const ScenarioMaterial& m : s.materials) {
    if (m.voxel.object_id == 0) continue;  // the probe's material
    ++objects;
    ASSERT_EQ(expected.count(m.name), 1u) << m.name;
    EXPECT_EQ(m.voxel.object_id, expected.at(m.name).first) << m.name;
    EXPECT_EQ(m.voxel.sensitivity, expected.at(m.name).second) << m.name;
    EXPECT_GT(m.voxel.deformability, 0.0f) << m.name;
  }
  EXPECT_EQ(objects, 6);
  // Every object is in the grid, with its own id.
  const auto env = BuildEnvironment(s);
  std::map<std::uint32_t, int> cells;
  for (const DeformationVoxel& v : env->values()) cells[v.object_id] += 1;
  for (std::uint32_t id = 1; id <= 6; ++id) EXPECT_EQ(cells[id], 24 * 24 * 24) << id;  // 6 cm at 2.5 mm
}

TEST(ScenarioFiles, ProbeInsertionProbeSectionMatchesTheBodyAndTheComments) {
  const Scenario s = LoadScenario(kFile);
  ASSERT_TRUE(s.probe.has_value());
  const learning::ProbeTaskParams& p = *s.probe;
  EXPECT_DOUBLE_EQ(p.probe_length, 0.10);
  EXPECT_DOUBLE_EQ(p.probe_radius, 0.0075);  // wider than the 1 cm gaps
  EXPECT_DOUBLE_EQ(p.point_spacing, 0.0025);
  EXPECT_DOUBLE_EQ(p.mount_radius, 0.12);
  EXPECT_TRUE(p.mount_center.isApprox(Eigen::Vector3d(0, 0, 0.07)));
  EXPECT_TRUE(p.position_bounds.min().isApprox(Eigen::Vector3d(-0.12, -0.12, -0.05)));
  EXPECT_TRUE(p.position_bounds.max().isApprox(Eigen::Vector3d(0.12, 0.12, 0.19)));
  ASSERT_EQ(p.collision_planes.size(), 1u);
  EXPECT_TRUE(p.collision_planes[0].normal.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(p.target.isApprox(Eigen::Vector3d(-0.035, 0.035, 0.03)));
  EXPECT_DOUBLE_EQ(p.target_tolerance, 0.005);
  // The body of the file is MakeProbeBody of the section, point for point.
  const auto body = BuildBody(s);
  const deform::PointBody probe = learning::MakeProbeBody(p);
  ASSERT_EQ(body->size(), probe.size());
  for (int i = 0; i < probe.size(); ++i) {
    EXPECT_EQ(body->point(i), probe.point(i)) << i;
    EXPECT_EQ(body->material(i), probe.material(i)) << i;
  }
}

TEST(ScenarioFiles, ProbeInsertionStartIsFreeAndGoalTipIsBetweenL1AndM1) {
  const Scenario s = LoadScenario(kFile);
  const ProbeTask task(*s.probe);
  const auto env = BuildEnvironment(s);
  const auto body = BuildBody(s);
  const Eigen::Isometry3d start = s.problem.start.ToIsometry(), goal = s.problem.goal.ToIsometry();
  EXPECT_TRUE(task.SatisfiesConstraints(start)) << *task.ConstraintViolation(start);
  EXPECT_TRUE(task.SatisfiesConstraints(goal)) << *task.ConstraintViolation(goal);
  for (int i = 0; i < body->size(); ++i) {
    const auto cell = env->geometry().WorldToIndex(start * body->point(i));
    if (!cell) continue;  // outside the grid: empty space (out_of_bounds = free)
    EXPECT_FALSE(env->at(*cell).is_material()) << "start point " << i;
  }
  EXPECT_TRUE(task.InGoal(goal));
  const Eigen::Vector3d tip = task.Tip(goal);
  EXPECT_LT((tip - s.probe->target).norm(), 1e-12);
  const Eigen::AlignedBox3d l1 = deform::ShapeBounds(Box(s, "L1"), 0.0), m1 = deform::ShapeBounds(Box(s, "M1"), 0.0);
  EXPECT_GT(tip.x(), l1.max().x());  // in the x gap between L1 and M1 ...
  EXPECT_LT(tip.x(), m1.min().x());
  for (int k = 1; k < 3; ++k) {  // ... and within both boxes' y and z extents
    EXPECT_GT(tip[k], std::max(l1.min()[k], m1.min()[k]));
    EXPECT_LT(tip[k], std::min(l1.max()[k], m1.max()[k]));
  }
  EXPECT_FALSE(env->at(*env->geometry().WorldToIndex(tip)).is_material());
  // Goal samples of the file's task stay in the goal region and above the table.
  core::Rng rng(2015);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Isometry3d X = task.SampleGoal(rng);
    EXPECT_TRUE(task.InGoal(X));
    EXPECT_GE(task.Tail(X).z(), 0.0);
  }
}

TEST(ScenarioFiles, ProbeSectionBadValuesAreConfigErrorsWithFileAndLine) {
  const std::string text = FileText();
  const int tolerance_line = LineOf(text, "tolerance = 0.005");
  EXPECT_EQ(ParseError(Replace(text, "tolerance = 0.005", "tolerance = -1"))
                .rfind("p.cfg:" + std::to_string(tolerance_line) + ":", 0),
            0u);
  const std::string unknown = ParseError(Replace(text, "tolerance = 0.005", "tolerance = 0.005\ncolour = red"));
  EXPECT_EQ(unknown.rfind("p.cfg:" + std::to_string(tolerance_line + 1) + ":", 0), 0u) << unknown;
  EXPECT_NE(unknown.find("unknown key 'colour' in [pliant.probe]"), std::string::npos) << unknown;
  const std::string plane = ParseError(Replace(text, "plane.table = 0 0 0  0 0 1", "plane.table = 0 0 0  0 0 0"));
  EXPECT_NE(plane.find("non-zero"), std::string::npos) << plane;
  EXPECT_NE(ParseError(Replace(text, "plane.table = 0 0 0  0 0 1", "plane.table = 0 0 1")).find("expected 6 numbers"),
            std::string::npos);
  // Values fine one by one but not together: the section's line and Validate's field name.
  const int section_line = LineOf(text, "\n[pliant.probe]") + 1;  // the header, not a comment
  const std::string bounds = ParseError(Replace(text, "bounds_max = 0.12 0.12 0.19", "bounds_max = 0.12 0.12 -0.5"));
  EXPECT_EQ(bounds.rfind("p.cfg:" + std::to_string(section_line) + ":", 0), 0u) << bounds;
  EXPECT_NE(bounds.find("position_bounds"), std::string::npos) << bounds;
}

}  // namespace
}  // namespace pliant::io
