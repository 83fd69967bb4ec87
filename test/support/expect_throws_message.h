// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// gtest helpers that check a statement throws a given exception type with a given message.
#pragma once

#include <exception>
#include <string>

#include <gtest/gtest.h>

/// Expects `statement` to throw an exception of type `exception_type` (or derived) whose what()
/// contains `substring`. Any other outcome (no throw, another type, another message) is a
/// non-fatal failure that prints what was thrown.
#define PLIANT_EXPECT_THROWS_MESSAGE(statement, exception_type, substring)                          \
  do {                                                                                              \
    const std::string pliant_expected_substring_ = (substring);                                     \
    try {                                                                                           \
      statement;                                                                                    \
      ADD_FAILURE() << "Expected `" #statement "` to throw " #exception_type " containing \""       \
                    << pliant_expected_substring_ << "\", but it did not throw.";                   \
    } catch (const exception_type& pliant_error_) {                                                 \
      const std::string pliant_what_ = pliant_error_.what();                                        \
      EXPECT_NE(pliant_what_.find(pliant_expected_substring_), std::string::npos)                   \
          << "`" #statement "` threw " #exception_type " with what() = \"" << pliant_what_           \
          << "\", which does not contain \"" << pliant_expected_substring_ << "\".";                \
    } catch (const std::exception& pliant_error_) {                                                \
      ADD_FAILURE() << "`" #statement "` threw a std::exception other than " #exception_type         \
                    << ": \"" << pliant_error_.what() << "\".";                                     \
    } catch (...) {                                                                                 \
      ADD_FAILURE() << "`" #statement "` threw a non-std::exception.";                              \
    }                                                                                               \
  } while (false)

/// PLIANT_EXPECT_THROWS_MESSAGE with std::invalid_argument, the type PLIANT_THROW_UNLESS throws.
#define PLIANT_EXPECT_INVALID_ARGUMENT(statement, substring) \
  PLIANT_EXPECT_THROWS_MESSAGE(statement, std::invalid_argument, substring)
