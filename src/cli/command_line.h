// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Command-line value parsing of the `pliant` tool: numeric options through the library's one
/// number parser (core/number_parser.h) instead of CLI11's strtod/strtoll (which read "0x10" as
/// 16, "010" as octal 8 and "-1" as 2^64-1 for unsigned options), and the Pareto weight lists of
/// `pliant pareto`. Built as its own small library so tests can link it.
#pragma once

#include <cstddef>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>

#include <pliant/core/number_parser.h>

namespace pliant::cli {

/// Parses an option's value with core::ParseDouble (finite only) or core::ParseInteger<T>.
/// @throws CLI::ValidationError "NAME: expected a number, got 'TEXT'" (or "integer out of range"
///         etc.), which CLI11_PARSE reports like any other bad option.
template <typename T>
T ParseNumberOption(const std::string& name, const std::string& text) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "ParseNumberOption: T must be a number type");
  T value{};
  core::NumberStatus status;
  if constexpr (std::is_floating_point_v<T>) {
    double v = 0.0;
    status = core::ParseDouble(text, &v);
    value = static_cast<T>(v);
  } else {
    status = core::ParseInteger(text, &value);
  }
  if (status != core::NumberStatus::kOk)
    throw CLI::ValidationError(name, std::string(core::Describe(status, std::is_integral_v<T>)) + ", got '" + text + "'");
  return value;
}

/// CLI11 checks with short messages for numeric options ("must be > 0, got -1"; CLI11's own
/// PositiveNumber prints the whole double range): a value must parse as ParseNumberOption
/// reads it ("expected a number, got 'abc'") and be > 0, >= 0, or in [lo, hi].
CLI::Validator Positive();
CLI::Validator NonNegative();
CLI::Validator InRange(double lo, double hi);

/// Adds a numeric option `name` (CLI11 syntax, e.g. "--time,-t") to `app` that stores into
/// `target` the value ParseNumberOption<T> reads. Chain ->check(...) for ranges and
/// ->capture_default_str() to show target's current value in --help, as with add_option.
template <typename T>
CLI::Option* AddNumberOption(CLI::App* app, const std::string& name, T& target, const std::string& description) {
  CLI::Option* option = app->add_option_function<std::string>(
      name, [&target, name](const std::string& text) { target = ParseNumberOption<T>(name, text); }, description);
  option->type_name(std::is_integral_v<T> ? "INT" : "FLOAT");
  option->default_function([&target] {
    std::ostringstream text;
    text << target;
    return text.str();
  });
  return option;
}

/// Parses a list of finite numbers separated by commas and/or blanks (a configuration given on
/// the command line, e.g. `--from "1,2,0.5"`), each through core::ParseDouble.
/// @throws ArgumentError naming `option`, the text and the bad field; an empty list is an error.
std::vector<double> ParseNumberList(const std::string& option, const std::string& text);

/// Largest number of weights ParseParetoWeights accepts.
inline constexpr std::size_t kMaxParetoWeights = 100001;

/// Parses a list of Pareto weights (`pliant pareto --p`): "FROM:STEP:TO" (inclusive;
/// 0 <= FROM <= TO <= 1, STEP > 0), or one value "P", or a comma list "P1,P2,..."; blanks are
/// ignored and every number goes through core::ParseDouble. Range values are FROM + i·STEP for
/// i = 0 .. floor((TO − FROM)/STEP + 1e-9), each rounded to 12 decimals (so 0:0.01:1 gives the
/// 101 values 0, 0.01, ..., 1 and 0.07 equals the literal 0.07); a last value within 1e-9·STEP
/// of TO is TO.
/// @throws ArgumentError (a std::invalid_argument) naming the text and the bad part (not a
///         number, NaN, outside [0, 1], STEP <= 0, FROM > TO, more than kMaxParetoWeights values).
std::vector<double> ParseParetoWeights(const std::string& text);

}  // namespace pliant::cli
