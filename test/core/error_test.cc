// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the error family (Error, ArgumentError, ConfigError, FileError) and PLIANT_THROW_UNLESS.
#include <pliant/core/error.h>

#include <exception>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace {

using pliant::ArgumentError;
using pliant::ConfigError;
using pliant::ConfigLocation;
using pliant::Error;
using pliant::FileError;

static_assert(std::is_base_of_v<std::invalid_argument, ArgumentError> && std::is_base_of_v<Error, ArgumentError>);
static_assert(std::is_base_of_v<std::invalid_argument, ConfigError> && std::is_base_of_v<Error, ConfigError>);
static_assert(std::is_base_of_v<std::runtime_error, FileError> && std::is_base_of_v<Error, FileError>);
static_assert(!std::is_base_of_v<std::exception, Error>, "Error is a mixin: one std::exception base per error");
static_assert(!std::is_base_of_v<ArgumentError, ConfigError>, "bad file content is not a bad argument");

// What `catch` clause of a handler chain catches `e`, most specific std type first.
template <typename E>
std::string CaughtAs(const E& e) {
  try {
    throw e;
  } catch (const std::invalid_argument&) {
    return "invalid_argument";
  } catch (const std::runtime_error&) {
    return "runtime_error";
  } catch (const std::exception&) {
    return "exception";
  }
}

// The what() seen through each of the bases (all must agree).
template <typename E>
void ExpectSameMessageThroughEveryBase(const E& e, const std::string& message) {
  EXPECT_EQ(std::string(e.what()), message);
  EXPECT_EQ(std::string(static_cast<const Error&>(e).what()), message);
  EXPECT_EQ(std::string(static_cast<const std::exception&>(e).what()), message);
  try {
    throw e;
  } catch (const Error& caught) {
    EXPECT_EQ(std::string(caught.what()), message);
  }
  try {
    throw e;
  } catch (const std::exception& caught) {  // one unambiguous std::exception base
    EXPECT_EQ(std::string(caught.what()), message);
  }
}

TEST(ErrorFamily, ArgumentErrorIsAnInvalidArgument) {
  const ArgumentError e("width must be > 0, got -1");
  EXPECT_EQ(CaughtAs(e), "invalid_argument");
  ExpectSameMessageThroughEveryBase(e, "width must be > 0, got -1");
}

TEST(ErrorFamily, ConfigErrorCarriesItsLocation) {
  const ConfigError e("s.cfg:3: [pliant.grid] resolution = 'x': expected a number",
                      ConfigLocation{"s.cfg", 3, "pliant.grid", "resolution", "x"});
  EXPECT_EQ(CaughtAs(e), "invalid_argument");
  ExpectSameMessageThroughEveryBase(e, "s.cfg:3: [pliant.grid] resolution = 'x': expected a number");
  EXPECT_EQ(e.file(), "s.cfg");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.section(), "pliant.grid");
  EXPECT_EQ(e.key(), "resolution");
  EXPECT_EQ(e.value(), "x");
  const ConfigError whole_file("s.cfg: file is empty", "s.cfg", 0);
  EXPECT_EQ(whole_file.file(), "s.cfg");
  EXPECT_EQ(whole_file.line(), 0);
  EXPECT_EQ(whole_file.key(), "");
  EXPECT_EQ(whole_file.value(), "");
}

TEST(ErrorFamily, FileErrorCarriesItsPath) {
  const FileError e("/no/such.pgrid", "cannot open grid file (no such file)");
  EXPECT_EQ(CaughtAs(e), "runtime_error");
  ExpectSameMessageThroughEveryBase(e, "/no/such.pgrid: cannot open grid file (no such file)");
  EXPECT_EQ(e.path(), "/no/such.pgrid");
  EXPECT_EQ(e.problem(), "cannot open grid file (no such file)");
}

TEST(PliantThrowUnless, ThrowsArgumentError) {
  PLIANT_EXPECT_THROWS_MESSAGE(PLIANT_THROW_UNLESS(false, "n = " << 3), ArgumentError, "n = 3");
  PLIANT_EXPECT_THROWS_MESSAGE(PLIANT_THROW_UNLESS(false, "n = " << 3), Error, "n = 3");
}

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
