// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The line reader behind pliant's versioned text formats (internal to pliant_io): demonstration
/// files and sensitivity-ensemble files (docs/file_formats.md). Both are a first line
/// "MAGIC VERSION", then `key = value` header lines, then data rows of blank-separated fields,
/// with blank lines and `#` comments anywhere; this reader owns that shape and its errors, the
/// format readers own their keys and rows.
#pragma once

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <pliant/io/file_error.h>

namespace pliant::io::internal {

/// Blank-separated fields of `s`.
std::vector<std::string> SplitFields(const std::string& s);

/// A line of a file being parsed, for messages "name:line: problem".
struct TextLine {
  const std::string& name;  ///< The file (or the name given for a string being parsed).
  int line;                 ///< 1-based.
  /// @throws ConfigError "name:line: problem", located at key and value.
  [[noreturn]] void Fail(const std::string& problem, const std::string& key = "", const std::string& value = "") const;
};

/// What a format calls itself in the reader's messages.
struct HeadedTextFormat {
  const char* magic;      ///< First word of the first line ("pliant-demonstration").
  int version;            ///< The one version this reader reads.
  const char* noun;       ///< "demonstration": "not a demonstration file", "unsupported demonstration format".
  const char* rows_noun;  ///< "poses": "header line 'k = ...' after the poses".
};

/// Reads `text` line by line. Next() checks the format line itself (a UTF-8 BOM and CR line ends
/// are accepted), skips blank and comment lines, and splits header lines, refusing one after the
/// first data row, an empty key and a key given twice.
class HeadedTextReader {
 public:
  /// `name` must outlive the reader.
  HeadedTextReader(const std::string& text, const std::string& name, HeadedTextFormat format);

  /// Moves to the next header line or data row; false at the end of the text.
  /// @throws ConfigError for a bad format line or header line.
  bool Next();

  /// The current line, for errors.
  TextLine at() const { return TextLine{name_, line_}; }
  /// True for a `key = value` line; key() and value() are trimmed.
  bool is_header() const { return is_header_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  /// The trimmed line (a data row's fields: SplitFields(row())).
  const std::string& row() const { return trimmed_; }
  /// True on the first data row (the header is complete).
  bool first_row() const { return !is_header_ && first_row_line_ == line_; }
  /// Line of the first data row, 0 before it.
  int first_row_line() const { return first_row_line_; }
  /// Lines read so far (the last line at the end of the text; 0 for an empty text).
  int lines_read() const { return line_; }
  /// Header key -> the line that set it.
  const std::map<std::string, int>& key_lines() const { return key_line_; }

 private:
  const std::string& name_;
  HeadedTextFormat format_;
  std::istringstream in_;
  int line_ = 0, first_row_line_ = 0;
  bool is_header_ = false;
  std::string trimmed_, key_, value_;
  std::map<std::string, int> key_line_;
};

}  // namespace pliant::io::internal
