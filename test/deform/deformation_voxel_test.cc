// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of DeformationVoxel and ValidateDeformationVoxel.
#include <pliant/deform/deformation_voxel.h>

#include <limits>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"
#include "support/non_finite.h"

namespace pliant::deform {
namespace {

using test::kInfFloat;
using test::kNaNFloat;

TEST(DeformationVoxel, EmptyAndRigid) {
  const DeformationVoxel empty = DeformationVoxel::Empty();
  EXPECT_EQ(empty.deformability, 1.0f);
  EXPECT_EQ(empty.sensitivity, 0.0f);
  EXPECT_EQ(empty.object_id, 0u);
  EXPECT_EQ(DeformationVoxel(), empty);
  EXPECT_FALSE(empty.is_rigid());
  EXPECT_FALSE(empty.is_material());
  const DeformationVoxel rigid = DeformationVoxel::Rigid(2.0f, 7);
  EXPECT_EQ(rigid.deformability, 0.0f);
  EXPECT_EQ(rigid.sensitivity, 2.0f);
  EXPECT_EQ(rigid.object_id, 7u);
  EXPECT_TRUE(rigid.is_rigid());
  EXPECT_TRUE(rigid.is_material());
  EXPECT_NE(rigid, empty);
  EXPECT_EQ(sizeof(DeformationVoxel), 12u);
}

TEST(DeformationVoxel, MaterialMeansAnythingButEmptySpace) {
  EXPECT_TRUE((DeformationVoxel{0.0f, 0.0f, 0}).is_material());  // rigid with S 0 still occupies
  EXPECT_TRUE((DeformationVoxel{0.5f, 0.5f, 1}).is_material());
  EXPECT_TRUE((DeformationVoxel{1.0f, kInfFloat, 1}).is_material());
  EXPECT_TRUE((DeformationVoxel{0.5f, 0.0f, 3}).is_material());  // charges a soft body (Eq. 3.1)
  EXPECT_FALSE((DeformationVoxel{1.0f, 0.0f, 0}).is_material());
  EXPECT_FALSE((DeformationVoxel{1.0f, -0.0f, 0}).is_material());
}

TEST(ValidateDeformationVoxel, AcceptsTheDocumentedRanges) {
  for (float d : {0.0f, 1e-30f, 0.5f, 1.0f})
    for (float s : {0.0f, 1e-30f, 1.0f, 1e30f, kInfFloat}) EXPECT_NO_THROW(ValidateDeformationVoxel({d, s, 0}, "x"));
}

TEST(ValidateDeformationVoxel, RejectsBadDeformability) {
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateDeformationVoxel({kNaNFloat, 1.0f, 0}, "box 'wall'"),
                                 "box 'wall': deformability must be in [0, 1], got nan");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateDeformationVoxel({-0.1f, 1.0f, 0}, "c"), "deformability must be in [0, 1], got -0.1");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateDeformationVoxel({1.5f, 1.0f, 0}, "c"), "got 1.5");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateDeformationVoxel({kInfFloat, 1.0f, 0}, "c"), "got inf");
}

TEST(ValidateDeformationVoxel, RejectsBadSensitivity) {
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateDeformationVoxel({0.5f, kNaNFloat, 0}, "cell (1, 2, 3)"),
                                 "cell (1, 2, 3): sensitivity must be >= 0 (or inf), got nan");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateDeformationVoxel({0.5f, -1.0f, 0}, "c"), "got -1");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateDeformationVoxel({0.5f, -kInfFloat, 0}, "c"), "got -inf");
}

}  // namespace
}  // namespace pliant::deform
