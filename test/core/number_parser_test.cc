// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the number parser: accepted and rejected forms, ranges, and locale independence.
#include <pliant/core/number_parser.h>

#include <clocale>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "support/non_finite.h"

namespace pliant::core {
namespace {

using test::kInf;

TEST(ParseDouble, AcceptsDecimalForms) {
  const struct {
    const char* text;
    double value;
  } cases[] = {
      {"0", 0.0},       {"1", 1.0},          {"-2.5", -2.5},    {"+2.5", 2.5},    {".5", 0.5},
      {"5.", 5.0},      {"1e-3", 1e-3},      {"-2.5E+2", -250}, {"007", 7.0},     {"0.1", 0.1},
      {"1e308", 1e308}, {"-0", -0.0},        {"123456789012345678", 123456789012345678.0},
  };
  for (const auto& c : cases) {
    const std::optional<double> v = ParseDouble(c.text);
    ASSERT_TRUE(v.has_value()) << c.text;
    EXPECT_EQ(*v, c.value) << c.text;
  }
}

TEST(ParseDouble, RejectsEverythingElse) {
  for (const char* text : {"", " ", " 1", "1 ", "+", "-", "+-1", "-+1", "++1", "0,5", "1,000", "0x10", "0x1p3", "1e",
                           "1e+", "1.5m", "abc", "1..2", "--1", "1e400", "-1e400", "nan", "NaN", "-nan", "nan(1)",
                           "inf", "-inf", "infinity", "\xEF\xBC\x91"}) {
    EXPECT_FALSE(ParseDouble(text).has_value()) << "'" << text << "'";
  }
}

TEST(ParseDouble, ReportsWhy) {
  double v = 42.0;
  EXPECT_EQ(ParseDouble("x", &v), NumberStatus::kSyntax);
  EXPECT_EQ(ParseDouble("1e400", &v), NumberStatus::kOutOfRange);
  EXPECT_EQ(ParseDouble("nan", &v), NumberStatus::kNaN);
  EXPECT_EQ(ParseDouble("inf", &v), NumberStatus::kInfinite);
  EXPECT_EQ(v, 42.0);  // untouched on failure
  EXPECT_EQ(ParseDouble("nan", &v, InfPolicy::kAllow), NumberStatus::kNaN);  // NaN never
  EXPECT_STREQ(Describe(NumberStatus::kSyntax), "expected a number");
  EXPECT_STREQ(Describe(NumberStatus::kSyntax, /*integer=*/true), "expected an integer");
  EXPECT_STREQ(Describe(NumberStatus::kOutOfRange), "number out of range");
  EXPECT_STREQ(Describe(NumberStatus::kNaN), "NaN is not allowed");
  EXPECT_STREQ(Describe(NumberStatus::kInfinite), "must be finite");
}

TEST(ParseDouble, InfinitiesOnlyWhenAllowed) {
  EXPECT_EQ(ParseDouble("inf", InfPolicy::kAllow), kInf);
  EXPECT_EQ(ParseDouble("+inf", InfPolicy::kAllow), kInf);
  EXPECT_EQ(ParseDouble("-inf", InfPolicy::kAllow), -kInf);
  EXPECT_EQ(ParseDouble("Infinity", InfPolicy::kAllow), kInf);
  EXPECT_FALSE(ParseDouble("1e400", InfPolicy::kAllow).has_value());  // overflow is not infinity
}

TEST(ParseDouble, IgnoresTheLocale) {
  // Under a decimal-comma locale strtod would read "0,5" as 0.5 and stop at '.' in "0.5".
  const std::string saved = std::setlocale(LC_NUMERIC, nullptr);
  bool switched = false;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"})
    if (std::setlocale(LC_NUMERIC, name) != nullptr) {
      switched = true;
      break;
    }
  EXPECT_EQ(ParseDouble("0.5"), 0.5);
  EXPECT_FALSE(ParseDouble("0,5").has_value());
  std::setlocale(LC_NUMERIC, saved.c_str());
  if (!switched) GTEST_SKIP() << "no decimal-comma locale installed; checked under " << saved << " only";
}

TEST(ParseInteger, AcceptsDecimalIntegersInRange) {
  EXPECT_EQ(ParseInteger<int>("0"), 0);
  EXPECT_EQ(ParseInteger<int>("-17"), -17);
  EXPECT_EQ(ParseInteger<int>("+17"), 17);
  EXPECT_EQ(ParseInteger<int>("010"), 10);  // decimal, never octal
  EXPECT_EQ(ParseInteger<int>("2147483647"), 2147483647);
  EXPECT_EQ(ParseInteger<int>("-2147483648"), std::numeric_limits<int>::min());
  EXPECT_EQ(ParseInteger<std::uint32_t>("4294967295"), 4294967295u);
  EXPECT_EQ(ParseInteger<std::uint64_t>("18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(ParseInteger<std::int64_t>("-9223372036854775808"), std::numeric_limits<std::int64_t>::min());
}

TEST(ParseInteger, RejectsEverythingElse) {
  for (const char* text : {"", " 1", "1 ", "+", "-", "+-1", "1.0", "1e3", "0x10", "1,000", "12a", "inf", "nan"})
    EXPECT_FALSE(ParseInteger<int>(text).has_value()) << "'" << text << "'";
  int v = 5;
  EXPECT_EQ(ParseInteger("2147483648", &v), NumberStatus::kOutOfRange);
  EXPECT_EQ(ParseInteger("-2147483649", &v), NumberStatus::kOutOfRange);
  EXPECT_EQ(ParseInteger("99999999999x", &v), NumberStatus::kSyntax);
  EXPECT_EQ(v, 5);
  std::uint32_t u = 5;
  EXPECT_EQ(ParseInteger("-1", &u), NumberStatus::kSyntax);  // no wrap-around to 2^32-1
  EXPECT_EQ(ParseInteger("-0", &u), NumberStatus::kSyntax);
  EXPECT_EQ(ParseInteger("4294967296", &u), NumberStatus::kOutOfRange);
  EXPECT_EQ(u, 5u);
}

}  // namespace
}  // namespace pliant::core
