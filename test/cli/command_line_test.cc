// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the command-line value parsing of the `pliant` tool (src/cli/command_line.h):
/// numeric options through core::ParseDouble / ParseInteger, and the Pareto weight lists.
#include "command_line.h"

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/error.h>

#include "support/expect_throws_message.h"

namespace pliant::cli {
namespace {

struct Options {
  double time = 5.0;
  double scale = 1.0;
  std::uint64_t seed = 1;
  int runs = 0;
};

// Parses `args` (without the program name) into Options with the tool's option helpers.
// Returns "" on success, else the CLI11 error message.
std::string Parse(const std::vector<std::string>& args, Options* options) {
  CLI::App app("test");
  AddNumberOption(&app, "--time", options->time, "seconds")->check(CLI::PositiveNumber)->capture_default_str();
  AddNumberOption(&app, "--scale", options->scale, "factor");  // no range check before ours
  AddNumberOption(&app, "--seed", options->seed, "seed");
  AddNumberOption(&app, "--runs", options->runs, "runs");
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them in reverse
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandLineTest, NumberOptionsUseTheStrictParser) {
  Options o;
  EXPECT_EQ(Parse({"--time", "2.5", "--seed", "010", "--runs", "+3"}, &o), "");
  EXPECT_EQ(o.time, 2.5);
  EXPECT_EQ(o.seed, 10u);  // decimal, not octal 8 as with strtoull(..., 0)
  EXPECT_EQ(o.runs, 3);
  EXPECT_EQ(Parse({"--time=1e-3"}, &o), "");
  EXPECT_EQ(o.time, 1e-3);
}

TEST(CommandLineTest, NumberOptionsRejectWhatTheParserRejects) {
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"--time", "0x10"}, "--time: expected a number, got '0x10'"},  // passes CLI::PositiveNumber
      {{"--time", "1,5"}, "1,5"},
      {{"--scale", "1,5"}, "--scale: expected a number, got '1,5'"},
      {{"--scale", "2s"}, "--scale: expected a number, got '2s'"},
      {{"--scale", "inf"}, "--scale: must be finite, got 'inf'"},
      {{"--scale", "nan"}, "--scale: NaN is not allowed, got 'nan'"},
      {{"--seed", "-1"}, "--seed: expected an integer, got '-1'"},  // strtoull would give 2^64-1
      {{"--seed", "0x10"}, "--seed: expected an integer, got '0x10'"},
      {{"--seed", "18446744073709551616"}, "--seed: integer out of range"},
      {{"--runs", "1.0"}, "--runs: expected an integer, got '1.0'"},
      {{"--runs", "99999999999"}, "--runs: integer out of range, got '99999999999'"},
  };
  for (const auto& c : cases) {
    Options o;
    const std::string message = Parse(c.args, &o);
    EXPECT_NE(message.find(c.message), std::string::npos) << c.args[1] << ": " << message;
    EXPECT_EQ(o.time, 5.0);
    EXPECT_EQ(o.scale, 1.0);
    EXPECT_EQ(o.seed, 1u);
  }
}

TEST(CommandLineTest, NumberOptionsShowTheirDefault) {
  Options o;
  CLI::App app("test");
  CLI::Option* time = AddNumberOption(&app, "--time", o.time, "seconds")->capture_default_str();
  EXPECT_EQ(time->get_default_str(), "5");
  EXPECT_EQ(time->get_type_name(), "FLOAT");
}

TEST(CommandLineTest, ParsesWeightRangesExactly) {
  const std::vector<double> w = ParseParetoWeights("0:0.01:1");
  ASSERT_EQ(w.size(), 101u);
  EXPECT_EQ(w.front(), 0.0);
  EXPECT_EQ(w.back(), 1.0);
  for (std::size_t i = 0; i < w.size(); ++i) {
    char literal[16];
    std::snprintf(literal, sizeof literal, i == 100 ? "1" : "0.%02zu", i);
    EXPECT_EQ(w[i], std::stod(literal)) << literal;  // the double nearest the decimal literal
  }
  EXPECT_EQ(ParseParetoWeights("0:0.1:0.3"), (std::vector<double>{0.0, 0.1, 0.2, 0.3}));  // 3·0.1 > 0.3 in doubles
  EXPECT_EQ(ParseParetoWeights("0.2:0.3:1"), (std::vector<double>{0.2, 0.5, 0.8}));
  EXPECT_EQ(ParseParetoWeights("0.5:0.1:0.5"), (std::vector<double>{0.5}));
  EXPECT_EQ(ParseParetoWeights(" 0.25 "), (std::vector<double>{0.25}));
  EXPECT_EQ(ParseParetoWeights("0,0.5, 1"), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(ParseParetoWeights("1:0.5:1"), (std::vector<double>{1.0}));
}

TEST(CommandLineTest, RejectsBadWeightRanges) {
  for (const char* bad : {"", ":", "a:0.1:1", "0:0:1", "0:-0.1:1", "0.5:0.1:0.2", "0:0.1:1.5", "-0.1:0.1:1", "0:0.1",
                          "0:0.1:1:2", "nan:0.1:1", "0:nan:1", "0:inf:1", "0:1e-9:1", "0,1.5", "0,,1", "0:0.1,1", "inf",
                          "0.5x", "0:0.1:1e", "0x0.8", "0;5"}) {
    EXPECT_THROW(ParseParetoWeights(bad), ArgumentError) << "'" << bad << "'";
  }
  PLIANT_EXPECT_THROWS_MESSAGE(ParseParetoWeights("0:0:1"), std::invalid_argument, "STEP must be > 0");
}

// The range checks give short messages and read numbers with the strict parser.
TEST(CommandLineTest, RangeChecksGiveShortMessages) {
  const auto message = [](const CLI::Validator& v, std::string text) { return v(text); };
  EXPECT_EQ(message(Positive(), "0.5"), "");
  EXPECT_EQ(message(Positive(), "0"), "must be > 0, got 0");
  EXPECT_EQ(message(NonNegative(), "0"), "");
  EXPECT_EQ(message(NonNegative(), "-1e-9"), "must be >= 0, got -1e-9");
  EXPECT_EQ(message(InRange(0.0, 1.0), "1"), "");
  EXPECT_EQ(message(InRange(0.0, 1.0), "1.5"), "must be in [0, 1], got 1.5");
  EXPECT_NE(message(Positive(), "abc").find("got 'abc'"), std::string::npos);
  EXPECT_NE(message(Positive(), "0x10").find("got '0x10'"), std::string::npos);
  EXPECT_NE(message(Positive(), "nan").find("got 'nan'"), std::string::npos);
}

}  // namespace
}  // namespace pliant::cli
