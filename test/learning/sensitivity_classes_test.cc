// SPDX-License-Identifier: BSD-3-Clause
// Tests of learning/sensitivity_classes.h: objects grouped by equal sensitivity (ascending), a
// path's deformation split by class (on hand-made totals and on the features of a real descent
// through the three-box scene, where the classes must add up to Σ_k S_k·n_k), and bad input.
#include <pliant/learning/sensitivity_classes.h>

#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/deform/object_sensitivities.h>

#include "learning/three_boxes_fixture.h"
#include "support/expect_throws_message.h"

namespace pliant::learning {
namespace {

TrajectoryFeatures Totals(std::vector<std::uint32_t> ids, const Eigen::VectorXd& totals) {
  TrajectoryFeatures f;
  f.object_ids = std::move(ids);
  f.totals = totals;
  return f;
}

GTEST_TEST(GroupBySensitivity, OneClassPerValueAscendingWithIdsAscending) {
  const std::vector<SensitivityClass> c = GroupBySensitivity({{7, 3.0}, {2, 9.0}, {5, 1.0}, {1, 3.0}, {4, 1.0}});
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].sensitivity, 1.0);
  EXPECT_EQ(c[0].object_ids, (std::vector<std::uint32_t>{4, 5}));
  EXPECT_EQ(c[1].sensitivity, 3.0);
  EXPECT_EQ(c[1].object_ids, (std::vector<std::uint32_t>{1, 7}));
  EXPECT_EQ(c[2].sensitivity, 9.0);
  EXPECT_EQ(c[2].object_ids, (std::vector<std::uint32_t>{2}));
  // Zero is a sensitivity like any other (an object that costs nothing to deform).
  EXPECT_EQ(GroupBySensitivity({{1, 0.0}, {2, 0.0}}).size(), 1u);
}

GTEST_TEST(ClassDeformationCosts, ChargesEachClassItsSensitivityTimesItsVoxels) {
  Eigen::VectorXd totals(5);
  totals << 0.25, 10, 20, 30, 40;  // length, then objects 1, 2, 3, 4
  const TrajectoryFeatures f = Totals({1, 2, 3, 4}, totals);
  const std::vector<SensitivityClass> classes = GroupBySensitivity({{1, 1.0}, {2, 3.0}, {3, 1.0}, {4, 9.0}});
  const Eigen::VectorXd c = ClassDeformationCosts(f, classes);
  ASSERT_EQ(c.size(), 3);
  EXPECT_EQ(c(0), 1.0 * (10 + 30));
  EXPECT_EQ(c(1), 3.0 * 20);
  EXPECT_EQ(c(2), 9.0 * 40);
  // The length column is never charged; an object outside every class is not either.
  const Eigen::VectorXd partial = ClassDeformationCosts(f, {SensitivityClass{2.0, {3}}});
  ASSERT_EQ(partial.size(), 1);
  EXPECT_EQ(partial(0), 60.0);
  EXPECT_EQ(ClassDeformationCosts(f, {}).size(), 0);
}

GTEST_TEST(ClassDeformationCosts, ClassesOfARealDescentAddUpToTheLinearCost) {
  using namespace three_boxes;  // NOLINT: the fixture's scene and helpers
  // Objects 1 and 3 made one class (S 2), object 2 another (S 5); a wide probe pushed down
  // between boxes 1 and 2 sweeps both.
  const auto env =
      std::make_shared<Environment>(deform::WithObjectSensitivities(*ThreeBoxes(), {{1, 2.0}, {3, 2.0}, {2, 5.0}}));
  const auto model = Model(env, 0.025);
  std::vector<Eigen::Isometry3d> path;
  for (int i = 0; i <= 10; ++i) path.push_back(TipDown(Eigen::Vector3d(0.12, 0.08, 0.15 - 0.007 * i)));
  const TrajectoryFeatures f = ComputeTrajectoryFeatures(*model, path);
  ASSERT_EQ(f.object_ids, (std::vector<std::uint32_t>{1, 2, 3}));
  ASSERT_GT(f.totals(1), 0.0);
  ASSERT_GT(f.totals(2), 0.0);
  const std::map<std::uint32_t, double> truth = deform::ObjectSensitivities(*env);
  const std::vector<SensitivityClass> classes = GroupBySensitivity(truth);
  ASSERT_EQ(classes.size(), 2u);
  const Eigen::VectorXd c = ClassDeformationCosts(f, classes);
  EXPECT_DOUBLE_EQ(c(0), 2.0 * (f.totals(1) + f.totals(3)));
  EXPECT_DOUBLE_EQ(c(1), 5.0 * f.totals(2));
  double linear = 0.0;
  for (std::size_t k = 0; k < f.object_ids.size(); ++k)
    linear += truth.at(f.object_ids[k]) * f.totals(1 + static_cast<Eigen::Index>(k));
  EXPECT_DOUBLE_EQ(c.sum(), linear);
}

GTEST_TEST(SensitivityClasses, RejectsBadInput) {
  PLIANT_EXPECT_INVALID_ARGUMENT(GroupBySensitivity({}), "must not be empty");
  PLIANT_EXPECT_INVALID_ARGUMENT(GroupBySensitivity({{1, 1.0}, {3, -0.5}}),
                                 "object 3 must be finite and >= 0, got -0.5");
  PLIANT_EXPECT_INVALID_ARGUMENT(GroupBySensitivity({{2, std::numeric_limits<double>::quiet_NaN()}}), "object 2");
  PLIANT_EXPECT_INVALID_ARGUMENT(GroupBySensitivity({{4, std::numeric_limits<double>::infinity()}}), "object 4");

  Eigen::VectorXd totals(3);
  totals << 0.1, 5, 6;
  const TrajectoryFeatures f = Totals({1, 2}, totals);
  PLIANT_EXPECT_INVALID_ARGUMENT(ClassDeformationCosts(f, {SensitivityClass{1.0, {1, 9}}}),
                                 "object 9 of class 0 is not a feature column");
  PLIANT_EXPECT_INVALID_ARGUMENT(ClassDeformationCosts(f, {SensitivityClass{1.0, {1}}, SensitivityClass{3.0, {1}}}),
                                 "object 1 is in more than one class");
  PLIANT_EXPECT_INVALID_ARGUMENT(ClassDeformationCosts(f, {SensitivityClass{-1.0, {2}}}),
                                 "sensitivity of class 0 must be finite and >= 0, got -1");
  PLIANT_EXPECT_INVALID_ARGUMENT(ClassDeformationCosts(Totals({1, 2, 3}, totals), {}),
                                 "features.totals has 3 entries, expected 4");
}

}  // namespace
}  // namespace pliant::learning
