// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The error family of pliant — `Error` and its three kinds `ArgumentError`, `ConfigError` and
/// `FileError` — plus the always-on input check `PLIANT_THROW_UNLESS` and the debug-only
/// `PLIANT_ASSERT` for hot loops.
///
/// Shape of the family. `pliant::Error` is a mixin, not a `std::exception`: every concrete error
/// derives from exactly one standard exception *and* from `Error`, so
/// - `catch (const pliant::Error&)` catches everything pliant throws on purpose;
/// - `catch (const std::invalid_argument&)` still catches bad arguments and bad configuration
///   (as it did before the family existed), `catch (const std::runtime_error&)` file errors;
/// - `catch (const std::exception&)` sees one unambiguous `std::exception` base (deriving
///   `Error` from `std::exception` too would give two bases and make that catch miss).
///
/// | type            | also a                  | thrown for                                      |
/// |-----------------|-------------------------|-------------------------------------------------|
/// | `ArgumentError` | `std::invalid_argument` | a bad value passed by the caller (`PLIANT_THROW_UNLESS`) |
/// | `ConfigError`   | `std::invalid_argument` | bad content of a configuration or data text: file, line, key, value |
/// | `FileError`     | `std::runtime_error`    | a file that is missing, unreadable, unwritable, or whose binary content is corrupt |
///
/// A missing or unreadable file is always a `FileError`, also when a configuration named it.
#pragma once

#include <cassert>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace pliant {

/// Mixin base of every exception pliant throws on purpose (see the file comment). Catch it by
/// const reference; what() is the same text as the standard base's what().
class Error {
 public:
  virtual ~Error() = default;
  /// The full message.
  virtual const char* what() const noexcept = 0;

 protected:
  Error() = default;
  Error(const Error&) = default;
  Error& operator=(const Error&) = default;
};

/// A bad value passed by the caller (a size, a range, a name); the message names the argument
/// and its value. Thrown by PLIANT_THROW_UNLESS. Also a std::invalid_argument.
class ArgumentError final : public std::invalid_argument, public Error {
 public:
  /// @param message names the argument, the value and what was expected.
  explicit ArgumentError(const std::string& message) : std::invalid_argument(message) {}
  /// The message.
  const char* what() const noexcept override { return std::invalid_argument::what(); }
};

/// Where in a configuration (or other text) file a ConfigError is. Unknown parts stay empty / 0.
struct ConfigLocation {
  std::string file;     ///< File name as given to the reader (or a stand-in such as "<text>").
  int line = 0;         ///< 1-based line, 0 if none applies (e.g. a command-line override).
  std::string section;  ///< Section without brackets, if any.
  std::string key;      ///< Key, if the error is about one entry.
  std::string value;    ///< The offending value as written, if any.
};

/// Bad content of a configuration or data text file: malformed lines, unknown or missing keys,
/// values that do not parse or are out of range. The message starts with "file:line:" (or
/// "file:" when no line applies) and names the section, key and value involved; the same parts
/// are available as fields. Also a std::invalid_argument.
class ConfigError final : public std::invalid_argument, public Error {
 public:
  /// @param message the full message; @param where the file, line, section, key and value.
  ConfigError(const std::string& message, ConfigLocation where)
      : std::invalid_argument(message), where_(std::move(where)) {}
  /// Shorthand for an error about a whole file or line: @param line 1-based, 0 if none.
  ConfigError(const std::string& message, std::string file, int line)
      : ConfigError(message, ConfigLocation{std::move(file), line, {}, {}, {}}) {}
  /// The message.
  const char* what() const noexcept override { return std::invalid_argument::what(); }

  /// File the error is about.
  const std::string& file() const { return where_.file; }
  /// 1-based line of the offending entry, or 0.
  int line() const { return where_.line; }
  /// Section of the offending entry, or "".
  const std::string& section() const { return where_.section; }
  /// Key of the offending entry, or "".
  const std::string& key() const { return where_.key; }
  /// Offending value as written, or "".
  const std::string& value() const { return where_.value; }
  /// All of the above.
  const ConfigLocation& where() const { return where_; }

 private:
  ConfigLocation where_;
};

/// A file could not be found, opened, read or written, or its (binary) content is malformed
/// (bad magic, truncated, corrupt). what() is "<path>: <problem>". Also a std::runtime_error.
class FileError final : public std::runtime_error, public Error {
 public:
  /// @param path the file as the caller named it; @param problem what is wrong with it.
  FileError(std::string path, std::string problem)
      : std::runtime_error(path + ": " + problem), path_(std::move(path)), problem_(std::move(problem)) {}
  /// The message.
  const char* what() const noexcept override { return std::runtime_error::what(); }
  /// The file the error is about.
  const std::string& path() const { return path_; }
  /// What is wrong with it (what() without the leading "<path>: ").
  const std::string& problem() const { return problem_; }

 private:
  std::string path_;
  std::string problem_;
};

}  // namespace pliant

/// Throws pliant::ArgumentError (a std::invalid_argument) with a streamed message unless
/// `condition` holds. Use for caller input (values, sizes, ranges): the message names the
/// argument and its value. The message is not evaluated when the condition holds.
/// Example: `PLIANT_THROW_UNLESS(r > 0, "GridGeometry: resolution must be > 0, got " << r);`
#define PLIANT_THROW_UNLESS(condition, message)                     \
  do {                                                              \
    if (!(condition)) {                                             \
      std::ostringstream pliant_error_stream_;                      \
      pliant_error_stream_ << message;                              \
      throw ::pliant::ArgumentError(pliant_error_stream_.str());    \
    }                                                               \
  } while (false)

/// Internal invariant; compiled out with NDEBUG. Never used to check user input.
#define PLIANT_ASSERT(condition) assert(condition)
