// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of PLIANT_THROW_UNLESS.
#include <pliant/core/error.h>

#include <stdexcept>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace {

TEST(PliantThrowUnless, ThrowsInvalidArgumentWithStreamedMessage) {
  const double value = -2.5;
  PLIANT_EXPECT_INVALID_ARGUMENT(PLIANT_THROW_UNLESS(value > 0, "width must be > 0, got " << value << " m"),
                                 "width must be > 0, got -2.5 m");
}

TEST(PliantThrowUnless, DoesNotEvaluateTheMessageWhenTheConditionHolds) {
  int evaluated = 0;
  auto side_effect = [&] {
    ++evaluated;
    return "x";
  };
  EXPECT_NO_THROW(PLIANT_THROW_UNLESS(1 + 1 == 2, side_effect()));
  EXPECT_EQ(evaluated, 0);
}

TEST(PliantThrowUnless, IsOneStatement) {
  // Usable as the body of an unbraced if/else.
  bool reached_else = false;
  if (false)
    PLIANT_THROW_UNLESS(false, "never");
  else
    reached_else = true;
  EXPECT_TRUE(reached_else);
}

}  // namespace
