// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of csv_table.h.
#include "csv_table.h"

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include <pliant/core/number_parser.h>
#include <pliant/io/file_error.h>
#include <pliant/io/ini_file.h>

#include "input_file.h"

namespace pliant::io::internal {
namespace {

// Throws ConfigError "name:line:column: problem"; `key` is the CSV column, `value` its field.
[[noreturn]] void FailAt(const std::string& name, int line, int column, const std::string& problem,
                         const std::string& key = "", const std::string& value = "") {
  std::ostringstream out;
  out << name << ':' << line << ':' << column << ": " << problem;
  throw ConfigError(out.str(), ConfigLocation{name, line, "", key, value});
}

std::string Join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

bool CsvRow::Has(const std::string& column) const { return column_of_->count(column) > 0; }

const CsvRow::Field& CsvRow::FieldOf(const std::string& column) const { return fields_[column_of_->at(column)]; }

const std::string& CsvRow::Text(const std::string& column) const { return FieldOf(column).text; }

void CsvRow::Fail(const std::string& column, const std::string& problem) const {
  const Field& f = FieldOf(column);
  FailAt(name_, line_, f.column, "column '" + column + "' value '" + f.text + "': " + problem, column, f.text);
}

double CsvRow::Number(const std::string& column) const {
  double v = 0.0;
  const core::NumberStatus status = core::ParseDouble(Text(column), &v);
  if (status == core::NumberStatus::kSyntax) Fail(column, "not a number");
  if (status != core::NumberStatus::kOk) Fail(column, "must be finite");
  return v;
}

std::int64_t CsvRow::Integer(const std::string& column, std::int64_t min, const std::string& problem) const {
  std::int64_t v = 0;
  if (core::ParseInteger(Text(column), &v) != core::NumberStatus::kOk || v < min) Fail(column, problem);
  return v;
}

void ReadCsvTable(const std::string& text, const std::string& name, const std::vector<std::string>& known,
                  const std::vector<std::string>& required, const std::string& example,
                  const std::function<void(const CsvRow&)>& row) {
  std::map<std::string, std::size_t> column_of;  // column name -> field index
  std::size_t num_fields = 0, rows = 0;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool have_header = false;
  CsvRow r;
  r.name_ = name;
  r.column_of_ = &column_of;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 BOM, as the INI reader
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::size_t quote = line.find('"');
    if (quote != std::string::npos)
      FailAt(name, line_number, static_cast<int>(quote) + 1, "quoted fields are not supported");
    r.fields_.clear();
    for (std::size_t begin = 0;;) {
      const std::size_t end = std::min(line.find(',', begin), line.size());
      std::size_t a = begin, b = end;
      while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
      while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t')) --b;
      r.fields_.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
      if (end == line.size()) break;
      begin = end + 1;
    }
    if (!have_header) {
      for (std::size_t i = 0; i < r.fields_.size(); ++i) {
        const CsvRow::Field& f = r.fields_[i];
        if (std::find(known.begin(), known.end(), f.text) == known.end())
          FailAt(name, line_number, f.column,
                 "unknown column '" + f.text + "' in the header (known: " + Join(known) + ")");
        if (!column_of.emplace(f.text, i).second)
          FailAt(name, line_number, f.column, "column '" + f.text + "' appears twice in the header");
      }
      for (const std::string& c : required)
        if (column_of.count(c) == 0) FailAt(name, line_number, 1, "the header has no '" + c + "' column");
      num_fields = r.fields_.size();
      have_header = true;
      continue;
    }
    if (r.fields_.size() != num_fields)
      FailAt(name, line_number, r.fields_.back().column,
             "expected " + std::to_string(num_fields) + " fields as in the header, got " +
                 std::to_string(r.fields_.size()));
    r.line_ = line_number;
    row(r);
    ++rows;
  }
  if (!have_header) FailAt(name, line_number, 1, "no header line (expected e.g. '" + example + "')");
  if (rows == 0) FailAt(name, line_number, 1, "no samples after the header");
}

}  // namespace pliant::io::internal
