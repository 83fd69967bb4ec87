// SPDX-License-Identifier: BSD-3-Clause
// learning/task_generator.h on data/scenarios/probe_insertion.cfg, the six-object scene, with
// the default params: edge points lie in the gaps between neighbouring boxes, only pairs that
// face each other have them, and every target is in the shell, clear, between its pair and a
// valid probe target.
#include <pliant/learning/task_generator.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/io/scenario.h>

#include <pliant_test/test_data.h>

namespace pliant::learning {
namespace {

const std::string kFile = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/probe_insertion.cfg";

// Object ids of the file: L1 1, L2 2, M1 3, M2 4, H1 5, H2 6.
constexpr std::uint32_t kL1 = 1, kL2 = 2, kM1 = 3, kM2 = 4, kH1 = 5, kH2 = 6;

struct Scene {
  io::Scenario scenario;
  std::shared_ptr<const grid::VoxelGrid<deform::DeformationVoxel>> environment;
  std::map<std::uint32_t, Eigen::AlignedBox3d> boxes;  // by object id
};

const Scene& LoadScene() {
  static const Scene scene = [] {
    Scene s;
    s.scenario = io::LoadScenario(kFile);
    s.environment = io::BuildEnvironment(s.scenario);
    for (const auto& shape : s.scenario.environment_shapes)
      s.boxes[shape.material.object_id] = deform::ShapeBounds(shape, 0.0);
    return s;
  }();
  return scene;
}

const TaskGenerator& Generator() {
  static const TaskGenerator generator(LoadScene().environment);
  return generator;
}

GTEST_TEST(TaskGeneratorScenario, EdgePointsOfL1AndM1LieInTheGapBetweenThem) {
  const Scene& s = LoadScene();
  const auto edges = Generator().EdgePoints(ObjectPair(kL1, kM1));
  ASSERT_FALSE(edges.empty());
  const Eigen::AlignedBox3d& l1 = s.boxes.at(kL1);
  const Eigen::AlignedBox3d& m1 = s.boxes.at(kM1);
  for (const auto& p : edges) {
    EXPECT_GT(p.x(), l1.max().x()) << p.transpose();  // in the x gap ...
    EXPECT_LT(p.x(), m1.min().x()) << p.transpose();
    for (int k : {1, 2}) {  // ... facing both boxes
      EXPECT_GE(p[k], std::max(l1.min()[k], m1.min()[k])) << p.transpose();
      EXPECT_LE(p[k], std::min(l1.max()[k], m1.max()[k])) << p.transpose();
    }
  }
  // Across y: L1 over M2.
  const Eigen::AlignedBox3d& m2 = s.boxes.at(kM2);
  for (const auto& p : Generator().EdgePoints(ObjectPair(kL1, kM2))) {
    EXPECT_LT(p.y(), l1.min().y()) << p.transpose();
    EXPECT_GT(p.y(), m2.max().y()) << p.transpose();
  }
}

GTEST_TEST(TaskGeneratorScenario, ServedPairsAreTheNeighboursAcrossAGapOrACorner) {
  // Across a 1 cm face gap (the two middle cells of the 4-cell gap over the 24 × 24-cell face):
  // L1|M1, M1|H1, M2|H2, H2|L2 along x, L1/M2, M1/H2, H1/L2 along y.
  const std::vector<ObjectPair> faces{ObjectPair(kL1, kM1), ObjectPair(kM1, kH1), ObjectPair(kM2, kH2),
                                      ObjectPair(kH2, kL2), ObjectPair(kL1, kM2), ObjectPair(kM1, kH2),
                                      ObjectPair(kH1, kL2)};
  // Across a corner, at a crossing of the gaps (2 cells by 24 rows): L1–H2, M1–M2, M1–L2, H1–H2.
  const std::vector<ObjectPair> corners{ObjectPair(kL1, kH2), ObjectPair(kM1, kM2), ObjectPair(kM1, kL2),
                                        ObjectPair(kH1, kH2)};
  for (const ObjectPair& p : faces) EXPECT_EQ(Generator().EdgePoints(p).size(), 2u * 24u * 24u) << p;
  for (const ObjectPair& p : corners) EXPECT_EQ(Generator().EdgePoints(p).size(), 2u * 24u) << p;
  std::vector<ObjectPair> expected = faces;
  expected.insert(expected.end(), corners.begin(), corners.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(Generator().PairsWithEdgePoints(), expected);
  // Boxes 4 cm apart (L1 and H1, across M1) do not face each other.
  core::Rng rng(3);
  EXPECT_EQ(Generator().Generate(ObjectPair(kL1, kH1), rng).status, TaskGenerationStatus::kNoEdgePoints);
}

GTEST_TEST(TaskGeneratorScenario, TargetsAreInTheShellAndClear) {
  const Scene& s = LoadScene();
  const TaskGenerator& gen = Generator();
  const TaskGeneratorParams& p = gen.params();
  core::Rng rng(2015);
  // The corner pairs have edge points, but at a crossing of gaps every clear cell is nearer to a
  // third box than to one of them: under nearest_pair_only they get no target.
  for (const ObjectPair& pair : {ObjectPair(kL1, kH2), ObjectPair(kM1, kM2)})
    EXPECT_EQ(gen.Generate(pair, rng).status, TaskGenerationStatus::kNoTargetPoints) << pair;
  const std::vector<ObjectPair> faces{ObjectPair(kL1, kM1), ObjectPair(kM1, kH1), ObjectPair(kM2, kH2),
                                      ObjectPair(kH2, kL2), ObjectPair(kL1, kM2), ObjectPair(kM1, kH2),
                                      ObjectPair(kH1, kL2)};
  for (const ObjectPair& pair : faces) {
    for (int trial = 0; trial < 20; ++trial) {
      const TaskGenerationResult r = gen.Generate(pair, rng);
      ASSERT_EQ(r.status, TaskGenerationStatus::kOk) << pair;
      const double d = (r.task.target - r.task.edge_point).norm();
      EXPECT_GE(d, p.min_target_distance - 1e-12);
      EXPECT_LE(d, p.max_target_distance + 1e-12);
      const auto cell = s.environment->geometry().WorldToIndex(r.task.target);
      ASSERT_TRUE(cell.has_value());
      EXPECT_GE(gen.sdf().CellValue(*cell), p.min_clearance - 1e-8);
      EXPECT_FALSE(s.environment->at(*cell).is_material());
      EXPECT_TRUE(gen.IsTargetCandidate(pair, r.task.target));
      const ProbeTask task(WithTarget(*s.scenario.probe, r.task.target));
      EXPECT_EQ(task.params().target, r.task.target);
    }
  }
}

GTEST_TEST(TaskGeneratorScenario, TargetsOfL1AndM1StayBetweenThemUnlessAllowedToWander) {
  const Scene& s = LoadScene();
  const Eigen::AlignedBox3d& l1 = s.boxes.at(kL1);
  const Eigen::AlignedBox3d& m1 = s.boxes.at(kM1);
  const auto between = [&](const Eigen::Vector3d& t) {  // the x gap, down to the crossing of the gaps
    return t.x() > l1.max().x() && t.x() < m1.min().x() && t.y() > -l1.min().y();
  };
  core::Rng rng(12);
  for (int trial = 0; trial < 60; ++trial) {
    const TaskGenerationResult r = Generator().Generate(ObjectPair(kL1, kM1), rng);
    ASSERT_EQ(r.status, TaskGenerationStatus::kOk);
    EXPECT_TRUE(between(r.task.target)) << r.task.target.transpose();
  }
  // Without the nearest-pair rule (the original's), an edge point near the crossing can send the
  // target into the y gap, between L1 and M2 or M1 and H2.
  TaskGeneratorParams wander;
  wander.nearest_pair_only = false;
  const TaskGenerator loose(s.environment, wander);
  int outside = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const TaskGenerationResult r = loose.Generate(ObjectPair(kL1, kM1), rng);
    ASSERT_EQ(r.status, TaskGenerationStatus::kOk);
    outside += between(r.task.target) ? 0 : 1;
  }
  EXPECT_GT(outside, 0);
}

}  // namespace
}  // namespace pliant::learning
