// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of calibration_samples.h.
#include <pliant/io/calibration_samples.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include <pliant/core/error.h>
#include <pliant/core/number_parser.h>

#include "input_file.h"

namespace pliant::io {
namespace {

struct Field {
  std::string text;
  int column = 1;  // 1-based character column of the field's first character
};

// Throws ConfigError "name:line:column: problem"; `key` is the CSV column, `value` its field.
[[noreturn]] void Fail(const std::string& name, int line, int column, const std::string& problem,
                       const std::string& key = "", const std::string& value = "") {
  std::ostringstream out;
  out << name << ':' << line << ':' << column << ": " << problem;
  throw ConfigError(out.str(), ConfigLocation{name, line, "", key, value});
}

std::vector<Field> Split(const std::string& line) {
  std::vector<Field> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', begin), line.size());
    std::size_t a = begin, b = end;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t')) --b;
    fields.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
    if (end == line.size()) break;
    begin = end + 1;
  }
  return fields;
}

}  // namespace

std::vector<deform::CalibrationSample> ParseCalibrationSamples(const std::string& text, const std::string& name) {
  static const char* const kColumns[] = {"path", "run", "state", "computed", "measured"};
  std::map<std::string, std::size_t> column_of;  // column name -> field index
  std::size_t num_fields = 0;
  std::vector<deform::CalibrationSample> samples;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 BOM, as the INI reader
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::size_t quote = line.find('"');
    if (quote != std::string::npos)
      Fail(name, line_number, static_cast<int>(quote) + 1, "quoted fields are not supported");
    const std::vector<Field> fields = Split(line);
    if (!have_header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const Field& f = fields[i];
        bool known = false;
        for (const char* c : kColumns) known = known || f.text == c;
        if (!known)
          Fail(name, line_number, f.column,
               "unknown column '" + f.text + "' in the header (known: path, run, state, computed, measured)");
        if (!column_of.emplace(f.text, i).second)
          Fail(name, line_number, f.column, "column '" + f.text + "' appears twice in the header");
      }
      for (const char* required : {"path", "run", "computed", "measured"})
        if (column_of.count(required) == 0)
          Fail(name, line_number, 1, std::string("the header has no '") + required + "' column");
      num_fields = fields.size();
      have_header = true;
      continue;
    }
    if (fields.size() != num_fields)
      Fail(name, line_number, fields.back().column,
           "expected " + std::to_string(num_fields) + " fields as in the header, got " + std::to_string(fields.size()));
    const auto field = [&](const char* column) -> const Field& { return fields[column_of.at(column)]; };
    const auto bad = [&](const char* column, const std::string& problem) {
      const Field& f = field(column);
      Fail(name, line_number, f.column, std::string("column '") + column + "' value '" + f.text + "': " + problem, column,
           f.text);
    };
    const auto number = [&](const char* column) {
      double v = 0.0;
      const core::NumberStatus status = core::ParseDouble(field(column).text, &v);
      if (status == core::NumberStatus::kSyntax) bad(column, "not a number");
      if (status != core::NumberStatus::kOk) bad(column, "must be finite");
      return v;
    };
    deform::CalibrationSample s;
    s.path = field("path").text;
    if (s.path.empty()) bad("path", "empty path id");
    s.run = field("run").text;
    if (s.run.empty()) bad("run", "empty run id");
    if (column_of.count("state") > 0) {
      std::int64_t v = 0;
      if (core::ParseInteger(field("state").text, &v) != core::NumberStatus::kOk || v < 0)
        bad("state", "expected an integer >= 0");
      s.state = v;
    }
    s.computed = number("computed");
    if (s.computed < 0.0) bad("computed", "must be >= 0");
    s.measured = number("measured");
    samples.push_back(s);
  }
  if (!have_header) Fail(name, line_number, 1, "no header line (expected e.g. 'path,run,state,computed,measured')");
  if (samples.empty()) Fail(name, line_number, 1, "no samples after the header");
  return samples;
}

std::vector<deform::CalibrationSample> ReadCalibrationSamples(const std::string& path) {
  if (const std::optional<std::string> why = internal::NotARegularFile(path)) {
    if (*why == "a directory") throw FileError(path, "cannot read the calibration samples file: it is a directory");
    throw FileError(path, "cannot open the calibration samples file: " + *why);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open the calibration samples file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError(path, "error while reading the calibration samples file");
  return ParseCalibrationSamples(text.str(), path);
}

}  // namespace pliant::io
