// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The sample-file CSV dialect shared by pliant's CSV readers (internal to pliant_io;
/// docs/file_formats.md, "Calibration samples" and "Velocity samples").
///
/// One header line naming the columns (any order, each once, from a known set, the required
/// ones present); then rows with as many fields. Blank lines and lines starting with `#` are
/// skipped, a UTF-8 BOM and a trailing `\r` are ignored, fields are trimmed and not quoted.
/// Every error is a ConfigError "NAME:LINE:COLUMN: ..." naming the CSV column and the value.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pliant::io::internal {

/// One data row, with the means to read its fields by column name and to fail on them.
class CsvRow {
 public:
  /// True if the header has this column.
  bool Has(const std::string& column) const;
  /// The field's trimmed text. @throws std::out_of_range if the header lacks the column.
  const std::string& Text(const std::string& column) const;
  /// A finite number. @throws ConfigError ("not a number", "must be finite").
  double Number(const std::string& column) const;
  /// An integer >= `min`. @throws ConfigError with `problem` for anything else.
  std::int64_t Integer(const std::string& column, std::int64_t min, const std::string& problem) const;
  /// @throws ConfigError "NAME:LINE:COLUMN: column 'C' value 'V': problem".
  [[noreturn]] void Fail(const std::string& column, const std::string& problem) const;

  int line() const { return line_; }

 private:
  friend void ReadCsvTable(const std::string&, const std::string&, const std::vector<std::string>&,
                           const std::vector<std::string>&, const std::string&,
                           const std::function<void(const CsvRow&)>&);
  struct Field {
    std::string text;
    int column = 1;  // 1-based character column of the field's first character
  };
  const Field& FieldOf(const std::string& column) const;
  std::string name_;
  int line_ = 0;
  std::vector<Field> fields_;
  const std::map<std::string, std::size_t>* column_of_ = nullptr;
};

/// Reads `text` (`name` stands in for the file in messages): checks the header against `known`
/// and `required` columns, then calls `row` for every data row.
/// @throws ConfigError for a missing or bad header, a row with the wrong number of fields,
///         a quote, anything `row` throws, or no data rows ("no samples after the header";
///         `example` is the header suggested when there is none).
void ReadCsvTable(const std::string& text, const std::string& name, const std::vector<std::string>& known,
                  const std::vector<std::string>& required, const std::string& example,
                  const std::function<void(const CsvRow&)>& row);

}  // namespace pliant::io::internal
