// SPDX-License-Identifier: BSD-3-Clause
#include "cli_support.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <ompl/util/Console.h>

#include <pliant/core/error.h>

namespace fs = std::filesystem;

namespace pliant::cli {

std::string FindBundledScenario(const std::string& file, const std::string& argv0) {
  std::vector<fs::path> places;
  if (const char* env = std::getenv("PLIANT_DATA_DIR")) places.push_back(fs::path(env) / "scenarios");
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  const fs::path exe_dir = ec ? fs::path(argv0).parent_path() : exe.parent_path();
  places.push_back(exe_dir / ".." / "share" / "pliant" / "scenarios");
  places.push_back(fs::path(PLIANT_SOURCE_DATA_DIR) / "scenarios");
  std::string searched;
  for (const fs::path& dir : places) {
    const fs::path candidate = dir / file;
    if (fs::is_regular_file(candidate, ec)) return candidate.lexically_normal().string();
    searched += "\n  " + candidate.lexically_normal().string();
  }
  throw FileError(file, "bundled scenario not found; searched:" + searched +
                            "\n(set PLIANT_DATA_DIR to the folder that holds scenarios/)");
}

std::map<std::string, std::string> ParseKeyValues(const std::vector<std::string>& items, const std::string& option) {
  std::map<std::string, std::string> result;
  for (const std::string& item : items) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ArgumentError(option + " expects KEY=VALUE, got '" + item + "'");
    const std::string key = item.substr(0, eq);
    if (!result.emplace(key, item.substr(eq + 1)).second)
      throw ArgumentError(option + ": key '" + key + "' given twice");
  }
  return result;
}

void CreateOutputFolder(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw FileError(dir, "cannot create the output folder: " + ec.message());
  if (!fs::is_directory(dir, ec)) throw FileError(dir, "cannot create the output folder: a file of that name exists");
}

namespace {

class StderrOutputHandler final : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* filename, int line) override {
    static const char* const kNames[] = {"Debug", "Debug", "Debug", "Info", "Warning", "Error"};
    const int index = std::clamp(static_cast<int>(level), 0, 5);
    std::cerr << kNames[index] << ": " << text;
    if (level >= ompl::msg::LOG_WARN) std::cerr << "  (" << filename << ":" << line << ")";
    std::cerr << '\n';
  }
};

}  // namespace

void RouteOmplLogToStderr(bool verbose) {
  static StderrOutputHandler handler;
  ompl::msg::useOutputHandler(&handler);
  ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
}

std::string FormatNumber(double value) {
  std::ostringstream os;
  os.precision(6);
  os << value;
  return os.str();
}

}  // namespace pliant::cli
