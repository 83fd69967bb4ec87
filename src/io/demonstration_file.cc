// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of demonstration_file.h.
#include <pliant/io/demonstration_file.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <locale>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>

#include <pliant/core/number_parser.h>
#include <pliant/io/atomic_file.h>
#include <pliant/io/file_error.h>

#include "input_file.h"

namespace pliant::io {
namespace {

constexpr const char* kMagic = "pliant-demonstration";

[[noreturn]] void Fail(const std::string& name, int line, const std::string& problem, const std::string& key = "",
                       const std::string& value = "") {
  std::ostringstream out;
  out << name << ':' << line << ": " << problem;
  throw ConfigError(out.str(), ConfigLocation{name, line, "", key, value});
}

std::vector<std::string> Fields(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

// What ParseDemonstration is working on: the file name and the line, for messages.
struct Where {
  const std::string& name;
  int line;
  [[noreturn]] void Fail(const std::string& problem, const std::string& key = "", const std::string& value = "") const {
    io::Fail(name, line, problem, key, value);
  }
  // A finite number; `what` names it ("key 'tolerance'", "pose field 3 (qx)").
  double Number(const std::string& text, const std::string& what, const std::string& key = "") const {
    double v = 0.0;
    const core::NumberStatus status = core::ParseDouble(text, &v);
    if (status == core::NumberStatus::kOk) return v;
    Fail(what + " value '" + text + "': " + core::Describe(status), key, text);
  }
  // `count` finite numbers separated by blanks.
  std::vector<double> Numbers(const std::string& text, std::size_t count, const std::string& key) const {
    const std::vector<std::string> f = Fields(text);
    if (f.size() != count)
      Fail("key '" + key + "' value '" + text + "': expected " + std::to_string(count) + " numbers, got " +
               std::to_string(f.size()),
           key, text);
    std::vector<double> v;
    for (const std::string& s : f) v.push_back(Number(s, "key '" + key + "'", key));
    return v;
  }
};

const char* const kPoseFieldNames[7] = {"x", "y", "z", "qx", "qy", "qz", "qw"};

}  // namespace

learning::Demonstration ParseDemonstration(const std::string& text, const std::string& name) {
  learning::Demonstration demo;
  std::map<std::string, int> key_line;  // key -> line it was set on
  std::istringstream in(text);
  std::string raw;
  int line = 0, first_pose_line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const Where at{name, line};
    if (line == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);  // a UTF-8 BOM
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (line == 1) {
      const std::vector<std::string> f = Fields(raw);
      if (f.empty() || f[0] != kMagic)
        at.Fail("not a demonstration file: the first line must be '" + std::string(kMagic) + " " +
                std::to_string(kDemonstrationFormatVersion) + "'");
      std::int64_t version = 0;
      if (f.size() != 2 || core::ParseInteger(f[1], &version) != core::NumberStatus::kOk)
        at.Fail("expected '" + std::string(kMagic) + " VERSION' with an integer version");
      if (version != kDemonstrationFormatVersion)
        at.Fail("unsupported demonstration format version " + f[1] + " (this reader reads version " +
                std::to_string(kDemonstrationFormatVersion) + ")");
      continue;
    }
    const std::string trimmed = internal::Trim(raw);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const std::size_t eq = trimmed.find('=');
    if (eq != std::string::npos) {  // header line
      const std::string key = internal::Trim(trimmed.substr(0, eq)), value = internal::Trim(trimmed.substr(eq + 1));
      if (first_pose_line != 0)
        at.Fail("header line '" + key + " = ...' after the poses (they start on line " +
                    std::to_string(first_pose_line) + ")",
                key, value);
      if (key.empty()) at.Fail("a header line needs a key before '='");
      const auto [it, inserted] = key_line.emplace(key, line);
      if (!inserted)
        at.Fail("duplicate key '" + key + "' (first on line " + std::to_string(it->second) + ")", key, value);
      const std::string prefix = "true_sensitivity.";
      if (key == "task_id") {
        if (value.empty() || value.find_first_of(" \t") != std::string::npos)
          at.Fail("key 'task_id' value '" + value + "': expected one word", key, value);
        demo.task_id = value;
      } else if (key == "task_name") {
        demo.task_name = value;
      } else if (key == "notes") {
        demo.notes = value;
      } else if (key == "target") {
        const std::vector<double> v = at.Numbers(value, 3, key);
        demo.target = Eigen::Vector3d(v[0], v[1], v[2]);
      } else if (key == "tolerance") {
        demo.tolerance = at.Numbers(value, 1, key)[0];
        if (demo.tolerance < 0.0) at.Fail("key 'tolerance' value '" + value + "': must be >= 0", key, value);
      } else if (key == "source") {
        if (value == "planner")
          demo.source = learning::DemonstrationSource::kPlanner;
        else if (value == "person")
          demo.source = learning::DemonstrationSource::kPerson;
        else
          at.Fail("key 'source' value '" + value + "': expected 'planner' or 'person'", key, value);
      } else if (key == "planner") {
        if (value.empty() || value.find_first_of(" \t") != std::string::npos)
          at.Fail("key 'planner' value '" + value + "': expected one word", key, value);
        demo.planner = value;
      } else if (key.rfind(prefix, 0) == 0) {
        std::uint32_t id = 0;
        if (core::ParseInteger(key.substr(prefix.size()), &id) != core::NumberStatus::kOk)
          at.Fail("key '" + key + "': expected 'true_sensitivity.ID' with an object id in [0, 2^32)", key, value);
        // "true_sensitivity.01" and ".1" are one object: a duplicate, not two entries.
        if (demo.true_sensitivities.count(id) != 0)
          at.Fail("duplicate key '" + key + "' (object " + std::to_string(id) + " is already given)", key, value);
        const double s = at.Numbers(value, 1, key)[0];
        if (s < 0.0) at.Fail("key '" + key + "' value '" + value + "': must be >= 0", key, value);
        demo.true_sensitivities[id] = s;
      } else {
        at.Fail("unknown key '" + key +
                    "' (known: task_id, task_name, target, tolerance, source, planner, true_sensitivity.ID, notes)",
                key, value);
      }
      continue;
    }
    // Pose line.
    if (first_pose_line == 0) first_pose_line = line;
    const std::vector<std::string> f = Fields(trimmed);
    if (f.size() != 7)
      at.Fail("expected a pose 'x y z qx qy qz qw' (7 numbers) or a 'key = value' header line, got " +
              std::to_string(f.size()) + " field" + (f.size() == 1 ? "" : "s"));
    double v[7];
    for (int i = 0; i < 7; ++i)
      v[i] = at.Number(f[static_cast<std::size_t>(i)],
                       "pose field " + std::to_string(i + 1) + " (" + kPoseFieldNames[i] + ")");
    Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);  // Eigen's constructor takes w first
    const double norm = q.norm();
    if (!(std::abs(norm - 1.0) <= kDemonstrationQuaternionTolerance)) {
      std::ostringstream problem;
      problem << "the quaternion (qx qy qz qw) has norm " << norm << ", not 1 (tolerance "
              << kDemonstrationQuaternionTolerance << ")";
      at.Fail(problem.str());
    }
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = q.normalized().toRotationMatrix();
    X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    demo.poses.push_back(X);
  }
  if (line == 0) Fail(name, 1, "empty file, expected '" + std::string(kMagic) + " 1' on the first line");
  const int header_end = first_pose_line != 0 ? first_pose_line : line;
  for (const char* key : {"task_id", "target", "tolerance", "source"})
    if (key_line.count(key) == 0) Fail(name, header_end, std::string("missing header key '") + key + "'", key);
  if (demo.source == learning::DemonstrationSource::kPlanner && demo.planner.empty())
    Fail(name, key_line.at("source"), "source = planner needs a 'planner = NAME' line", "source", "planner");
  if (demo.source == learning::DemonstrationSource::kPerson) {
    for (const auto& [key, at_line] : key_line)
      if (key == "planner" || key.rfind("true_sensitivity.", 0) == 0)
        Fail(name, at_line, "key '" + key + "' is only for source = planner (this file says source = person)", key);
  }
  if (demo.poses.size() < 2)
    Fail(name, line, "a demonstration needs at least 2 poses, got " + std::to_string(demo.poses.size()));
  try {
    learning::Validate(demo);  // everything above should have caught it; keep the two in step
  } catch (const std::invalid_argument& e) {
    throw ConfigError(name + ": " + e.what(), name, 0);
  }
  return demo;
}

learning::Demonstration ReadDemonstration(const std::string& path) {
  return ParseDemonstration(internal::ReadTextFile(path, "the demonstration file"), path);
}

void WriteDemonstration(const std::string& path, const learning::Demonstration& demo) {
  learning::Validate(demo);
  for (const std::string* s : {&demo.task_name, &demo.notes})
    PLIANT_THROW_UNLESS(
        internal::Trim(*s) == *s,
        "WriteDemonstration: '" << *s << "' has leading or trailing blanks, which the reader would drop");
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::setprecision(17);
  out << kMagic << ' ' << kDemonstrationFormatVersion << '\n';
  out << "# pliant demonstration file (docs/file_formats.md, \"Demonstration files\")\n";
  out << "task_id = " << demo.task_id << '\n';
  if (!demo.task_name.empty()) out << "task_name = " << demo.task_name << '\n';
  out << "target = " << demo.target.x() << ' ' << demo.target.y() << ' ' << demo.target.z() << '\n';
  out << "tolerance = " << demo.tolerance << '\n';
  out << "source = " << learning::ToString(demo.source) << '\n';
  if (demo.source == learning::DemonstrationSource::kPlanner) {
    out << "planner = " << demo.planner << '\n';
    for (const auto& [id, s] : demo.true_sensitivities) out << "true_sensitivity." << id << " = " << s << '\n';
  }
  if (!demo.notes.empty()) out << "notes = " << demo.notes << '\n';
  out << "# " << demo.poses.size() << " poses X_WB: x y z qx qy qz qw\n";
  for (const Eigen::Isometry3d& X : demo.poses) {
    const Eigen::Quaterniond q(X.linear());
    const Eigen::Vector3d& p = X.translation();
    out << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w()
        << '\n';
  }
  const std::string text = out.str();
  WriteFileAtomically(path, [&](std::ostream& file) { file << text; });
}

std::vector<learning::Demonstration> ReadDemonstrations(const std::string& directory) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(directory, ec))
    throw FileError(directory, fs::exists(directory, ec) ? "not a directory of demonstration files"
                                                         : "no such directory of demonstration files");
  std::vector<std::string> files;
  fs::directory_iterator it(directory, ec), end;
  if (ec) throw FileError(directory, "cannot list the directory: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw FileError(directory, "cannot list the directory: " + ec.message());
    const fs::path& p = it->path();
    if (p.extension() == ".demo" && fs::is_regular_file(p, ec)) files.push_back(p.string());
  }
  std::sort(files.begin(), files.end());
  std::vector<learning::Demonstration> demos;
  demos.reserve(files.size());
  for (const std::string& f : files) demos.push_back(ReadDemonstration(f));
  return demos;
}

}  // namespace pliant::io
