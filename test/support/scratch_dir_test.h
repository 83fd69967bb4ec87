// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A gtest fixture with a fresh folder per test, for tests that write and read files.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace pliant::test {

/// dir_ = <temp>/<prefix>_<pid>_<test name>, created empty before each test and removed after
/// (the pid and the name keep parallel ctest processes apart).
class ScratchDirTest : public ::testing::Test {
 protected:
  explicit ScratchDirTest(std::string prefix) : prefix_(std::move(prefix)) {}

  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / (prefix_ + "_" + std::to_string(::getpid()) + "_" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// `name` inside the folder.
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  /// Writes `text` to Path(name).
  void Write(const std::string& name, const std::string& text) const { std::ofstream(Path(name)) << text; }

  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

}  // namespace pliant::test
