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

#include "headed_text_reader.h"
#include "input_file.h"

namespace pliant::io {
namespace {

constexpr const char* kDemonstrationMagic = "pliant-demonstration";

// The line ParseDemonstration is on, with the number readers its keys and poses share.
struct Where : internal::TextLine {
  // A finite number; `what` names it ("key 'tolerance'", "pose field 3 (qx)").
  double Number(const std::string& text, const std::string& what, const std::string& key = "") const {
    double v = 0.0;
    const core::NumberStatus status = core::ParseDouble(text, &v);
    if (status == core::NumberStatus::kOk) return v;
    Fail(what + " value '" + text + "': " + core::Describe(status), key, text);
  }
  // `count` finite numbers separated by blanks.
  std::vector<double> Numbers(const std::string& text, std::size_t count, const std::string& key) const {
    const std::vector<std::string> f = internal::SplitFields(text);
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
  internal::HeadedTextReader reader(text, name,
                                    {kDemonstrationMagic, kDemonstrationFormatVersion, "demonstration", "poses"});
  while (reader.Next()) {
    const Where at{reader.at()};
    if (reader.is_header()) {
      const std::string &key = reader.key(), &value = reader.value();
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
    const std::vector<std::string> f = internal::SplitFields(reader.row());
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
  const int line = reader.lines_read();
  const std::map<std::string, int>& key_line = reader.key_lines();
  if (line == 0)
    internal::TextLine{name, 1}.Fail("empty file, expected '" + std::string(kDemonstrationMagic) +
                                     " 1' on the first line");
  const int header_end = reader.first_row_line() != 0 ? reader.first_row_line() : line;
  for (const char* key : {"task_id", "target", "tolerance", "source"})
    if (key_line.count(key) == 0)
      internal::TextLine{name, header_end}.Fail(std::string("missing header key '") + key + "'", key);
  if (demo.source == learning::DemonstrationSource::kPlanner && demo.planner.empty())
    internal::TextLine{name, key_line.at("source")}.Fail("source = planner needs a 'planner = NAME' line", "source",
                                                         "planner");
  if (demo.source == learning::DemonstrationSource::kPerson) {
    for (const auto& [key, at_line] : key_line)
      if (key == "planner" || key.rfind("true_sensitivity.", 0) == 0)
        internal::TextLine{name, at_line}.Fail(
            "key '" + key + "' is only for source = planner (this file says source = person)", key);
  }
  if (demo.poses.size() < 2)
    internal::TextLine{name, line}.Fail("a demonstration needs at least 2 poses, got " +
                                        std::to_string(demo.poses.size()));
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
  out << kDemonstrationMagic << ' ' << kDemonstrationFormatVersion << '\n';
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
