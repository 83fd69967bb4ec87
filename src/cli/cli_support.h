// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Small helpers shared by the `pliant` subcommands.
#pragma once

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <pliant/io/atomic_file.h>

namespace pliant::cli {

/// Where the bundled scenarios are: $PLIANT_DATA_DIR/scenarios, then <exe>/../share/pliant/
/// scenarios (install tree), then the source tree's data/scenarios. @throws FileError listing
/// the places searched if `file` is in none of them.
std::string FindBundledScenario(const std::string& file, const std::string& argv0);

/// Parses "KEY=VALUE" options into a map. @throws ArgumentError naming the option for
/// a missing '=' or empty key, or a key given twice.
std::map<std::string, std::string> ParseKeyValues(const std::vector<std::string>& items, const std::string& option);

/// Every output file of the CLI is written whole or not at all, over regular files only.
using io::WriteFileAtomically;

/// Creates the output folder `dir` and any missing parents (every command's --out does, so that
/// `--out a/b/c` behaves the same everywhere); "" is the current folder.
/// @throws FileError naming `dir` if a path component is a file or the folder cannot be made.
void CreateOutputFolder(const std::string& dir);

/// Routes OMPL's log to stderr (so stdout stays clean for --json) at the given verbosity.
void RouteOmplLogToStderr(bool verbose);

/// JSON-safe string escaping is done by nlohmann::json; this formats a double for humans.
std::string FormatNumber(double value);

}  // namespace pliant::cli
