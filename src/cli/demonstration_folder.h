// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Where `pliant learn` gets each demonstration the loop asks for (Phillips-Grafflin 2017, §4.4:
/// an expert demonstrates each generated task): a `.demo` file in the demonstrations folder if
/// one is there (a person's recording, or an earlier run's), else the planner under the
/// scenario's hidden sensitivities (written to the folder), else a `.task` file describing what
/// to record and a stop (docs/file_formats.md, "Task files").
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <pliant/app/probe_learning.h>
#include <pliant/learning/active_learning.h>

namespace pliant::cli {

/// Thrown out of the learning loop when a task has no `.demo` file and no planner may make one:
/// the `.task` file was written and the run must stop (exit code 3) until a person records it.
/// Not an input error: a run waiting for a demonstration is the expected state of a files run.
class AwaitingDemonstration final : public std::runtime_error {
 public:
  /// @param demo_path the file to record; @param task_path the `.task` file describing it.
  AwaitingDemonstration(std::string demo_path, std::string task_path)
      : std::runtime_error("waiting for " + demo_path),
        demo_path_(std::move(demo_path)),
        task_path_(std::move(task_path)) {}
  /// The `.demo` file a person must record.
  const std::string& demo_path() const { return demo_path_; }
  /// The `.task` file written for it.
  const std::string& task_path() const { return task_path_; }

 private:
  std::string demo_path_;
  std::string task_path_;
};

/// Where a demonstration came from.
enum class DemonstrationOrigin {
  kFile,     ///< Read from `DIR/<task id>.demo`.
  kPlanner,  ///< Made in this run by the demonstrator (the insertion expert or a planner).
};

/// "file" or "planner".
const char* ToString(DemonstrationOrigin origin);

/// A target in a `.demo` file matches the task's if it is within this distance (m): the `.task`
/// file prints 17 digits, so a file made from it matches exactly; a person typing fewer digits
/// gets a micrometre.
inline constexpr double kDemonstrationTargetMatch = 1e-6;

/// Why a `.task` file was written (its `status` line).
enum class TaskFileStatus {
  kAwaiting,         ///< `awaiting`: a person is to record the `.demo` (`--demonstrator files`).
  kNoDemonstration,  ///< `no-demonstration`: the planner found no path; a rerun does not plan it again.
};

/// "awaiting" or "no-demonstration".
const char* ToString(TaskFileStatus status);

/// The demonstrator of `pliant learn`, a learning::Demonstrator. Copies share nothing; not
/// thread safe (one loop owns it).
class DemonstrationFolder final {
 public:
  /// @param folder demonstrations folder ("" = none: planned demonstrations stay in memory);
  ///        created if missing.
  /// @param planner plans tasks without a file; empty = a person must record every one
  ///        (`--demonstrator files`, which needs a folder).
  /// @param tolerance the task's goal tolerance (written into `.task` files).
  /// @param object_names material names by object id (for `.task` files; may be empty).
  /// @throws ArgumentError for no folder and no planner; FileError if the folder cannot be made.
  DemonstrationFolder(std::string folder, learning::Demonstrator planner, double tolerance,
                      std::map<std::uint32_t, std::string> object_names);

  /// The demonstration of `request`: the folder's file, else the planner's (written to the
  /// folder, then read back so a rerun sees the very same numbers), else nullopt if the planner
  /// found none (then a `no-demonstration` `.task` file is written, and a rerun with the planner
  /// returns nullopt for that task without planning: a time-limited planner is not
  /// reproducible, the folder is — delete the `.task` file to plan the task again).
  /// @throws ConfigError naming the file for a `.demo` of another task id or target; whatever
  ///         io::ReadDemonstration throws for a broken one; AwaitingDemonstration when there is
  ///         no file and no planner (after writing the `.task` file).
  std::optional<learning::Demonstration> operator()(const learning::DemonstrationRequest& request);

  /// Where each task's demonstration came from, by task id (tasks that got one).
  const std::map<std::string, DemonstrationOrigin>& origins() const { return origins_; }

 private:
  std::string DemoPath(const std::string& task_id) const;
  std::string TaskPath(const std::string& task_id) const;
  void WriteTaskFile(const learning::DemonstrationRequest& request, TaskFileStatus status) const;

  std::string folder_;
  learning::Demonstrator planner_;  // empty: a person records every demonstration
  double tolerance_;
  std::map<std::uint32_t, std::string> object_names_;
  std::map<std::string, DemonstrationOrigin> origins_;
};

}  // namespace pliant::cli
