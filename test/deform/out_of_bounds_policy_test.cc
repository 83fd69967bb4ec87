// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of OutOfBoundsPolicy names.
#include <pliant/deform/out_of_bounds_policy.h>

#include <string>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace pliant::deform {
namespace {

TEST(OutOfBoundsPolicy, NamesRoundTrip) {
  for (OutOfBoundsPolicy p : {OutOfBoundsPolicy::kFree, OutOfBoundsPolicy::kRigid, OutOfBoundsPolicy::kInfeasible})
    EXPECT_EQ(ParseOutOfBoundsPolicy(ToString(p)), p);
  EXPECT_EQ(std::string(ToString(OutOfBoundsPolicy::kFree)), "free");
  EXPECT_EQ(std::string(ToString(OutOfBoundsPolicy::kRigid)), "rigid");
  EXPECT_EQ(std::string(ToString(OutOfBoundsPolicy::kInfeasible)), "infeasible");
}

TEST(OutOfBoundsPolicy, RejectsUnknownNames) {
  PLIANT_EXPECT_INVALID_ARGUMENT(ParseOutOfBoundsPolicy("Free"), "must be free, rigid or infeasible, got 'Free'");
  PLIANT_EXPECT_INVALID_ARGUMENT(ParseOutOfBoundsPolicy(""), "got ''");
}

}  // namespace
}  // namespace pliant::deform
