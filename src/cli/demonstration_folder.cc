// SPDX-License-Identifier: BSD-3-Clause
#include "demonstration_folder.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <utility>

#include <pliant/core/error.h>
#include <pliant/io/demonstration_file.h>
#include <pliant/io/file_error.h>

#include "cli_support.h"

namespace pliant::cli {
namespace {

/// The shortest of 15 and 17 significant digits that reads back to `value` exactly.
std::string ExactText(double value) {
  std::ostringstream os;
  os << std::setprecision(15) << value;
  if (std::stod(os.str()) == value) return os.str();
  os.str("");
  os << std::setprecision(17) << value;
  return os.str();
}

std::string FormatTaskVector(const Eigen::Vector3d& v) {
  return ExactText(v.x()) + ' ' + ExactText(v.y()) + ' ' + ExactText(v.z());
}

/// True if `path` is a `.task` file whose status line says `no-demonstration`.
bool IsNoDemonstrationTask(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  const std::string wanted = std::string("status = ") + ToString(TaskFileStatus::kNoDemonstration);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == wanted) return true;
  }
  return false;
}

}  // namespace

const char* ToString(TaskFileStatus status) {
  return status == TaskFileStatus::kAwaiting ? "awaiting" : "no-demonstration";
}

const char* ToString(DemonstrationOrigin origin) { return origin == DemonstrationOrigin::kFile ? "file" : "planner"; }

DemonstrationFolder::DemonstrationFolder(std::string folder, learning::Demonstrator planner, double tolerance,
                                         std::map<std::uint32_t, std::string> object_names)
    : folder_(std::move(folder)),
      planner_(std::move(planner)),
      tolerance_(tolerance),
      object_names_(std::move(object_names)) {
  PLIANT_THROW_UNLESS(!folder_.empty() || static_cast<bool>(planner_),
                      "--demonstrator files needs --demos DIR: the folder the recordings are read from");
  if (!folder_.empty()) CreateOutputFolder(folder_);
}

std::string DemonstrationFolder::DemoPath(const std::string& task_id) const {
  return (std::filesystem::path(folder_) / (task_id + ".demo")).string();
}

std::string DemonstrationFolder::TaskPath(const std::string& task_id) const {
  return (std::filesystem::path(folder_) / (task_id + ".task")).string();
}

std::optional<learning::Demonstration> DemonstrationFolder::operator()(const learning::DemonstrationRequest& request) {
  const std::string demo_path = folder_.empty() ? std::string() : DemoPath(request.task_id);
  if (!demo_path.empty() && std::filesystem::exists(demo_path)) {
    learning::Demonstration demo = io::ReadDemonstration(demo_path);
    if (demo.task_id != request.task_id)
      throw ConfigError(demo_path + ": task_id '" + demo.task_id + "' is not the task asked for, '" + request.task_id +
                            "' (a file of another run or seed? move it away to plan anew)",
                        demo_path, 0);
    const double off = (demo.target - request.task.target).norm();
    if (!(off <= kDemonstrationTargetMatch))
      throw ConfigError(demo_path + ": target " + FormatTaskVector(demo.target) + " is " + FormatNumber(off) +
                            " m from the target of " + request.task_id + ", " + FormatTaskVector(request.task.target) +
                            " (a file of another run, seed or scenario? move it away to plan anew)",
                        demo_path, 0);
    origins_[request.task_id] = DemonstrationOrigin::kFile;
    return demo;
  }
  if (!planner_) {
    WriteTaskFile(request, TaskFileStatus::kAwaiting);
    throw AwaitingDemonstration(demo_path, TaskPath(request.task_id));
  }
  if (!folder_.empty() && IsNoDemonstrationTask(TaskPath(request.task_id))) return std::nullopt;
  std::optional<learning::Demonstration> demo = planner_(request);
  if (!demo) {
    if (!folder_.empty()) WriteTaskFile(request, TaskFileStatus::kNoDemonstration);
    return std::nullopt;
  }
  if (!demo_path.empty()) {
    io::WriteDemonstration(demo_path, *demo);
    demo = io::ReadDemonstration(demo_path);  // the numbers a rerun will read
  }
  origins_[request.task_id] = DemonstrationOrigin::kPlanner;
  return demo;
}

void DemonstrationFolder::WriteTaskFile(const learning::DemonstrationRequest& request, TaskFileStatus status) const {
  const learning::ObjectPair& pair = request.task.pair;
  const auto name = [this](std::uint32_t id) {
    const auto it = object_names_.find(id);
    return it == object_names_.end() ? std::to_string(id) : it->second;
  };
  WriteFileAtomically(TaskPath(request.task_id), [&](std::ostream& out) {
    out << "pliant-task 1\n"
        << "# Demonstrate: move the probe's tip to within `tolerance` of `target`, between objects "
        << name(pair.first()) << " and " << name(pair.second()) << ".\n"
        << "# Record it as " << request.task_id << ".demo in this folder (docs/file_formats.md, "
        << "\"Demonstration files\": source = person, this task_id and target), then run the same\n"
        << "# pliant learn command again: it asks for the same tasks and reads the recordings.\n"
        << (status == TaskFileStatus::kNoDemonstration
                ? "# The planner found no path for it: reruns skip it; delete this file to plan it again.\n"
                : "")
        << "task_id = " << request.task_id << "\n"
        << "status = " << ToString(status) << "\n"
        << "index = " << request.index << "\n"
        << "pair = " << pair.first() << ' ' << pair.second() << "\n"
        << "objects = " << name(pair.first()) << ' ' << name(pair.second()) << "\n"
        << "target = " << FormatTaskVector(request.task.target) << "\n"
        << "tolerance = " << ExactText(tolerance_) << "\n"
        << "edge_point = " << FormatTaskVector(request.task.edge_point) << "\n"
        << "demo_file = " << request.task_id << ".demo\n";
  });
}

}  // namespace pliant::cli
