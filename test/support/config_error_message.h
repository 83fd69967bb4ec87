// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The message of the error a statement throws, for exact message checks: ConfigErrorOf for an
/// io::ConfigError, FileErrorOf for an io::FileError, ErrorOf<E> for any other type. (For a
/// substring check use PLIANT_EXPECT_THROWS_MESSAGE of expect_throws_message.h.)
#pragma once

#include <exception>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <pliant/io/file_error.h>
#include <pliant/io/ini_file.h>

namespace pliant::test {

/// Runs f and returns the what() of the E it throws; fails the test (and returns "") if it
/// throws nothing or another std::exception.
template <typename E, typename F>
std::string ErrorOf(F&& f) {
  try {
    try {
      f();
    } catch (const E& e) {
      return e.what();
    }
  } catch (const std::exception& e) {  // a separate try: E may itself be std::exception
    ADD_FAILURE() << "expected another error type than the one thrown: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected an error, none was thrown";
  return "";
}

/// ErrorOf<io::ConfigError>.
template <typename F>
std::string ConfigErrorOf(F&& f) {
  return ErrorOf<io::ConfigError>(std::forward<F>(f));
}

/// ErrorOf<io::FileError>.
template <typename F>
std::string FileErrorOf(F&& f) {
  return ErrorOf<io::FileError>(std::forward<F>(f));
}

}  // namespace pliant::test
