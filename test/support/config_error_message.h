// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The message of the io::ConfigError a statement throws, for exact message checks.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include <pliant/io/ini_file.h>

namespace pliant::test {

/// Runs f and returns the what() of the io::ConfigError it throws; fails the test (and returns
/// "") if it throws nothing.
template <typename F>
std::string ConfigErrorOf(F&& f) {
  try {
    f();
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an io::ConfigError";
  return "";
}

}  // namespace pliant::test
