// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A small INI reader for OMPL.app-style `.cfg` files: sections, `key = value` lines, comments,
/// line numbers in every error, typed getters, and a check for keys nobody read.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <pliant/core/error.h>
#include <pliant/core/number_parser.h>

namespace pliant::io {

/// The configuration error of the family in core/error.h (file, line, section, key, value).
using ConfigError = ::pliant::ConfigError;

/// Whether a number may be infinite; NaN is always rejected (core/number_parser.h).
using InfPolicy = core::InfPolicy;

/// One `key = value` line. Converters check the whole value and throw ConfigError with
/// file, line, section, key and value. Reading an entry through IniSection::Find or Get
/// marks it consumed; IniSection::CheckAllConsumed reports the rest.
struct IniEntry {
  std::string file;      ///< File name (for messages).
  std::string section;   ///< Name of the enclosing section.
  std::string key;       ///< Key as written (case-sensitive).
  std::string value;     ///< Value, trimmed, comment removed; may be empty.
  int line = 0;          ///< 1-based line in the file; 0 for a value set by an override.
  std::string override_text;  ///< The `SECTION:KEY=VALUE` text if an override set this value.
  mutable bool consumed = false;  ///< Set when a reader looked the key up.

  /// "file:line" or "file: override 'SECTION:KEY=VALUE'".
  std::string Where() const;
  /// Throws ConfigError "<where>: [section] key = 'value': <problem>".
  [[noreturn]] void Fail(const std::string& problem) const;
  /// Marks the entry as read (for readers that walk entries() themselves).
  void MarkConsumed() const { consumed = true; }

  /// The value; @throws if it is empty.
  std::string AsString() const;
  /// The whole value as a double; NaN rejected, infinities only under InfPolicy::kAllow.
  double AsDouble(InfPolicy inf = InfPolicy::kReject) const;
  /// Exactly `n` finite doubles separated by spaces and/or commas ("0.1 0.2 0.3").
  std::vector<double> AsDoubles(std::size_t n) const;
  /// The whole value as an int.
  int AsInt() const;
  /// Exactly `n` ints separated by spaces and/or commas.
  std::vector<int> AsInts(std::size_t n) const;
  /// true/false, 1/0, yes/no, on/off (lower case).
  bool AsBool() const;
  /// Index of the value in `choices` (exact match); @throws listing the choices otherwise.
  std::size_t AsChoice(const std::vector<std::string>& choices) const;
};

/// One `[name]` section: its entries in file order.
class IniSection final {
 public:
  /// An empty section named `name`, declared at `line` of `file`.
  IniSection(std::string file, std::string name, int line, bool allow_repeated_keys)
      : file_(std::move(file)), name_(std::move(name)), line_(line), allow_repeated_keys_(allow_repeated_keys) {}

  /// Section name without brackets (may contain dots).
  const std::string& name() const { return name_; }
  /// File name.
  const std::string& file() const { return file_; }
  /// Line of the `[name]` header.
  int line() const { return line_; }
  /// True if this section keeps repeated keys (see IniParseOptions).
  bool allows_repeated_keys() const { return allow_repeated_keys_; }
  /// Entries in file order (repeated keys appear once per line).
  const std::vector<IniEntry>& entries() const { return entries_; }

  /// True if the key is present. Does not mark it consumed.
  bool Has(const std::string& key) const;
  /// The first entry with this key (marked consumed), or nullptr.
  const IniEntry* Find(const std::string& key) const;
  /// The first entry with this key (marked consumed). @throws ConfigError naming the section
  /// and key if it is missing.
  const IniEntry& Get(const std::string& key) const;
  /// "file:line: [name]" — where the section starts, for messages.
  std::string Where() const;
  /// Throws ConfigError "<file>:<line>: [name] <problem>".
  [[noreturn]] void Fail(const std::string& problem) const;
  /// Marks this section as visited (IniFile::CheckAllConsumed reports unvisited sections).
  void MarkConsumed() const { consumed_ = true; }
  /// True once a reader visited the section.
  bool consumed() const { return consumed_; }
  /// @throws ConfigError "file:line: unknown key 'k' in [name]" for the first entry nobody read.
  void CheckAllConsumed() const;

  /// Appends an entry. @throws ConfigError for a duplicate key unless repeats are allowed.
  void Add(IniEntry entry);
  /// Replaces the value of `key` (or appends it) on behalf of an override.
  /// @throws ConfigError if the key is repeated in this section (ambiguous).
  void Override(const std::string& key, const std::string& value, const std::string& override_text);

 private:
  std::string file_;
  std::string name_;
  int line_;
  bool allow_repeated_keys_;
  std::vector<IniEntry> entries_;
  mutable bool consumed_ = false;
};

/// Options of the parser.
struct IniParseOptions {
  /// Sections whose keys may repeat (kept in file order), e.g. OMPL.app's "planner". Such
  /// sections may also appear more than once; their entries are appended. Any other repeated
  /// key or section is an error.
  std::vector<std::string> repeated_key_sections;
};

/// A parsed INI file.
///
/// Syntax: `[name]` headers (letters, digits, `_ . -`); `key = value` lines (key: letters,
/// digits, `_ . -`); whitespace around names and values trimmed; blank lines; full-line
/// comments starting with `#` or `;`; a `#` anywhere else starts a trailing comment (as in
/// OMPL.app's boost reader). Keys before the first section, malformed lines, NUL bytes,
/// duplicate keys and duplicate sections are errors naming file:line. CRLF line ends and a
/// UTF-8 byte-order mark are accepted.
///
/// Consumption flags are mutable: parse and read a file on one thread.
class IniFile final {
 public:
  /// Largest file accepted, bytes (configuration files are small; anything larger is a mistake).
  static constexpr std::size_t kMaxFileBytes = std::size_t{16} << 20;

  /// Reads and parses a file. @throws FileError for a missing, unreadable or oversized file;
  /// ConfigError for an empty (no sections) or malformed one.
  static IniFile Load(const std::string& path, const IniParseOptions& options = {});
  /// Parses text; `name` stands in for the file name in messages.
  static IniFile Parse(const std::string& text, const std::string& name, const IniParseOptions& options = {});

  /// File name as given.
  const std::string& name() const { return name_; }
  /// Sections in file order.
  const std::vector<IniSection>& sections() const { return sections_; }
  /// The section (marked consumed), or nullptr.
  const IniSection* FindSection(const std::string& name) const;
  /// The section (marked consumed). @throws ConfigError "file: missing section [name]".
  const IniSection& GetSection(const std::string& name) const;
  /// Sections whose names start with `prefix`, in file order (not marked consumed).
  std::vector<const IniSection*> SectionsWithPrefix(const std::string& prefix) const;
  /// @throws ConfigError for the first section nobody visited ("unknown section") or the first
  ///         unread key of a visited section ("unknown key"), in file order.
  void CheckAllConsumed() const;

  /// Applies command-line overrides `SECTION:KEY=VALUE` in order. The section is split at the
  /// first ':' and the key at the first '=' after it (section names and keys contain neither;
  /// values may), so dotted names stay whole: `problem:start.x=0.1`,
  /// `pliant.material.wall:deformability=0`. An existing key gets the new value; a new key is
  /// appended and is checked by the consumer like any other (an unknown key then fails as
  /// "override '...': unknown key"). @throws ConfigError for a malformed override, an unknown
  /// section, or a repeated key.
  void ApplyOverrides(const std::vector<std::string>& overrides);

 private:
  explicit IniFile(std::string name) : name_(std::move(name)) {}
  IniSection* MutableSection(const std::string& name);

  std::string name_;
  std::vector<IniSection> sections_;
};

}  // namespace pliant::io
