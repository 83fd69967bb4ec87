// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of command_line.h.
#include "command_line.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include <pliant/core/error.h>

namespace pliant::cli {
namespace {

// A check that the value parses as a number (core::ParseDouble) and satisfies `ok`; `name` is
// what --help shows, `rule` completes "must be …".
CLI::Validator NumberCheck(const std::string& name, const std::string& rule, std::function<bool(double)> ok) {
  return CLI::Validator(
      [rule, ok](std::string& text) -> std::string {
        double v = 0.0;
        const core::NumberStatus status = core::ParseDouble(text, &v);
        if (status != core::NumberStatus::kOk) return std::string(core::Describe(status, false)) + ", got '" + text + "'";
        return ok(v) ? std::string() : "must be " + rule + ", got " + text;
      },
      name);
}

std::string Short(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

CLI::Validator Positive() {
  return NumberCheck("> 0", "> 0", [](double v) { return v > 0.0; });
}

CLI::Validator NonNegative() {
  return NumberCheck(">= 0", ">= 0", [](double v) { return v >= 0.0; });
}

CLI::Validator InRange(double lo, double hi) {
  const std::string range = "in [" + Short(lo) + ", " + Short(hi) + "]";
  return NumberCheck(range, range, [lo, hi](double v) { return v >= lo && v <= hi; });
}

std::vector<double> ParseParetoWeights(const std::string& text) {
  const auto number = [&](const std::string& part, const char* what) {
    const std::optional<double> v = core::ParseDouble(part);
    PLIANT_THROW_UNLESS(v.has_value(),
                        "Pareto weights '" << text << "': " << what << " '" << part << "' is not a finite number");
    return *v;
  };
  const auto in_unit = [&](double v, const char* what) {
    PLIANT_THROW_UNLESS(v >= 0.0 && v <= 1.0, "Pareto weights '" << text << "': " << what << " " << v
                                                                 << " is outside [0, 1]");
    return v;
  };
  const auto split = [](const std::string& s, char sep) {
    std::vector<std::string> parts(1);
    for (char c : s) {
      if (c == sep) parts.emplace_back();
      else if (c != ' ' && c != '\t') parts.back() += c;
    }
    return parts;
  };
  PLIANT_THROW_UNLESS(text.find(':') == std::string::npos || text.find(',') == std::string::npos,
                      "Pareto weights '" << text << "': use FROM:STEP:TO or a comma list, not both");
  if (text.find(':') == std::string::npos) {
    std::vector<double> values;
    for (const std::string& part : split(text, ',')) values.push_back(in_unit(number(part, "value"), "value"));
    PLIANT_THROW_UNLESS(values.size() <= kMaxParetoWeights, "Pareto weights '" << text << "': too many values");
    return values;
  }
  const std::vector<std::string> parts = split(text, ':');
  PLIANT_THROW_UNLESS(parts.size() == 3, "Pareto weights '" << text << "': expected FROM:STEP:TO, got "
                                                            << parts.size() << " fields");
  const double from = in_unit(number(parts[0], "FROM"), "FROM");
  const double step = number(parts[1], "STEP");
  const double to = in_unit(number(parts[2], "TO"), "TO");
  PLIANT_THROW_UNLESS(step > 0.0, "Pareto weights '" << text << "': STEP must be > 0, got " << step);
  PLIANT_THROW_UNLESS(from <= to, "Pareto weights '" << text << "': FROM " << from << " is greater than TO " << to);
  const double span = (to - from) / step + 1e-9;
  PLIANT_THROW_UNLESS(span < static_cast<double>(kMaxParetoWeights),
                      "Pareto weights '" << text << "': more than " << kMaxParetoWeights << " values");
  const auto n = static_cast<std::size_t>(std::floor(span)) + 1;
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = from + static_cast<double>(i) * step;
    values[i] = std::clamp(std::round(v * 1e12) / 1e12, 0.0, 1.0);
  }
  if (std::abs(values.back() - to) <= 1e-9 * step) values.back() = to;
  return values;
}

std::vector<double> ParseNumberList(const std::string& option, const std::string& text) {
  std::string spaced = text;
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::istringstream in(spaced);
  std::vector<double> values;
  for (std::string field; in >> field;) {
    double v = 0.0;
    const core::NumberStatus status = core::ParseDouble(field, &v);
    if (status != core::NumberStatus::kOk)
      throw ArgumentError(option + " '" + text + "': " + core::Describe(status, false) + ", got '" + field + "'");
    values.push_back(v);
  }
  if (values.empty()) throw ArgumentError(option + ": expected a list of numbers, got '" + text + "'");
  return values;
}

}  // namespace pliant::cli
