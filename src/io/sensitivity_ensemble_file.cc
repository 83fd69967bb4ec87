// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of sensitivity_ensemble_file.h.
#include <pliant/io/sensitivity_ensemble_file.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <set>
#include <sstream>

#include <pliant/core/error.h>
#include <pliant/core/number_parser.h>
#include <pliant/io/atomic_file.h>
#include <pliant/io/file_error.h>

#include "headed_text_reader.h"
#include "input_file.h"

namespace pliant::io {
namespace {

constexpr const char* kEnsembleMagic = "pliant-sensitivities";

// The line ParseSensitivityEnsemble is on, with the id reader its keys share.
struct EnsembleLine : internal::TextLine {
  // An object id in [0, 2^32); `what` names it ("key 'objects'").
  std::uint32_t Id(const std::string& text, const std::string& what, const std::string& key) const {
    std::uint32_t id = 0;
    if (core::ParseInteger(text, &id) != core::NumberStatus::kOk)
      Fail(what + " value '" + text + "': expected an object id, an integer in [0, 2^32)", key, text);
    return id;
  }
};

// "1 3 5" for messages.
std::string JoinIds(const std::vector<std::uint32_t>& ids) {
  std::ostringstream out;
  for (std::size_t k = 0; k < ids.size(); ++k) out << (k == 0 ? "" : " ") << ids[k];
  return out.str();
}

bool IsOneLineTrimmed(const std::string& s) {
  return s.find_first_of("\r\n") == std::string::npos && internal::Trim(s) == s;
}

}  // namespace

void Validate(const SensitivityEnsembleFile& file) {
  const Eigen::Index b = file.replicas.rows(), k = file.replicas.cols();
  PLIANT_THROW_UNLESS(!file.object_ids.empty() && b > 0 && k > 0, "sensitivity ensemble: empty ("
                                                                      << file.object_ids.size() << " objects, " << b
                                                                      << " replicas × " << k << " values)");
  PLIANT_THROW_UNLESS(static_cast<Eigen::Index>(file.object_ids.size()) == k,
                      "sensitivity ensemble: " << file.object_ids.size() << " object ids for " << k << " columns");
  std::set<std::uint32_t> seen;
  for (const std::uint32_t id : file.object_ids)
    PLIANT_THROW_UNLESS(seen.insert(id).second, "sensitivity ensemble: object id " << id << " is repeated");
  for (Eigen::Index r = 0; r < b; ++r)
    for (Eigen::Index c = 0; c < k; ++c) {
      const double s = file.replicas(r, c);
      PLIANT_THROW_UNLESS(std::isfinite(s) && s >= 0.0, "sensitivity ensemble: replica "
                                                            << r << ", object " << file.object_ids[std::size_t(c)]
                                                            << ": value must be finite and >= 0, got " << s);
    }
  if (file.reference) {
    Eigen::Index column = -1;
    for (Eigen::Index c = 0; c < k; ++c)
      if (file.object_ids[std::size_t(c)] == *file.reference) column = c;
    PLIANT_THROW_UNLESS(column >= 0, "sensitivity ensemble: reference object " << *file.reference
                                                                               << " is not one of the objects ("
                                                                               << JoinIds(file.object_ids) << ")");
    for (Eigen::Index r = 0; r < b; ++r)
      PLIANT_THROW_UNLESS(file.replicas(r, column) == 1.0, "sensitivity ensemble: replica "
                                                               << r << ": the reference object " << *file.reference
                                                               << " must be 1 (values are relative to it), got "
                                                               << file.replicas(r, column));
  }
  for (const auto& [id, name] : file.names) {
    PLIANT_THROW_UNLESS(seen.count(id) == 1, "sensitivity ensemble: a name ('" << name << "') for object " << id
                                                                               << ", which is not one of the objects");
    PLIANT_THROW_UNLESS(!name.empty() && IsOneLineTrimmed(name), "sensitivity ensemble: the name of object "
                                                                     << id << " ('" << name
                                                                     << "') must be one line, non-empty, unpadded");
  }
  for (const std::string* s : {&file.scenario, &file.source, &file.notes})
    PLIANT_THROW_UNLESS(IsOneLineTrimmed(*s), "sensitivity ensemble: '" << *s
                                                                        << "' must be one line without leading or "
                                                                           "trailing blanks (the reader drops them)");
}

SensitivityEnsembleFile ParseSensitivityEnsemble(const std::string& text, const std::string& name) {
  SensitivityEnsembleFile file;
  std::vector<std::vector<double>> rows;
  std::optional<std::int64_t> declared_rows;
  Eigen::Index reference_column = -1;
  internal::HeadedTextReader reader(
      text, name, {kEnsembleMagic, kSensitivityEnsembleFormatVersion, "sensitivity-ensemble", "replicas"});
  const std::map<std::string, int>& key_line = reader.key_lines();
  while (reader.Next()) {
    const EnsembleLine at{reader.at()};
    if (reader.is_header()) {
      const std::string &key = reader.key(), &value = reader.value();
      const std::string prefix = "name.";
      if (key == "scenario") {
        file.scenario = value;
      } else if (key == "source") {
        file.source = value;
      } else if (key == "notes") {
        file.notes = value;
      } else if (key == "reference") {
        if (value != "none") file.reference = at.Id(value, "key 'reference' (an object id or 'none')", key);
      } else if (key == "objects") {
        const std::vector<std::string> f = internal::SplitFields(value);
        if (f.empty()) at.Fail("key 'objects' is empty: expected the object ids of the columns", key, value);
        std::set<std::uint32_t> seen;
        for (const std::string& s : f) {
          const std::uint32_t id = at.Id(s, "key 'objects'", key);
          if (!seen.insert(id).second) at.Fail("key 'objects': object id " + s + " is repeated", key, value);
          file.object_ids.push_back(id);
        }
      } else if (key == "replicas") {
        std::int64_t b = 0;
        if (core::ParseInteger(value, &b) != core::NumberStatus::kOk || b < 1)
          at.Fail("key 'replicas' value '" + value + "': expected the number of replica rows, an integer >= 1", key,
                  value);
        declared_rows = b;
      } else if (key.rfind(prefix, 0) == 0) {
        const std::uint32_t id = at.Id(key.substr(prefix.size()), "key '" + key + "' (name.ID)", key);
        if (file.names.count(id) != 0)
          at.Fail("duplicate key '" + key + "' (object " + std::to_string(id) + " is already named)", key, value);
        if (value.empty()) at.Fail("key '" + key + "' is empty: expected a name", key, value);
        file.names[id] = value;
      } else {
        at.Fail("unknown key '" + key + "' (known: scenario, source, reference, objects, name.ID, replicas, notes)",
                key, value);
      }
      continue;
    }
    // A replica row: the header is complete.
    if (reader.first_row()) {
      for (const char* required : {"objects", "reference", "replicas"})
        if (key_line.count(required) == 0)
          at.Fail(std::string("missing header key '") + required + "' before the replicas", required);
      for (const auto& [id, label] : file.names)
        if (std::find(file.object_ids.begin(), file.object_ids.end(), id) == file.object_ids.end())
          EnsembleLine{{name, key_line.at("name." + std::to_string(id))}}.Fail(
              "key 'name." + std::to_string(id) + "': object " + std::to_string(id) + " is not one of the objects (" +
                  JoinIds(file.object_ids) + ")",
              "name." + std::to_string(id), label);
      if (file.reference) {
        for (std::size_t k = 0; k < file.object_ids.size(); ++k)
          if (file.object_ids[k] == *file.reference) reference_column = static_cast<Eigen::Index>(k);
        if (reference_column < 0)
          EnsembleLine{{name, key_line.at("reference")}}.Fail(
              "key 'reference': object " + std::to_string(*file.reference) + " is not one of the objects (" +
                  JoinIds(file.object_ids) + ")",
              "reference", std::to_string(*file.reference));
      }
    }
    const std::vector<std::string> f = internal::SplitFields(reader.row());
    if (f.size() != file.object_ids.size())
      at.Fail("replica " + std::to_string(rows.size() + 1) + " has " + std::to_string(f.size()) + " value" +
              (f.size() == 1 ? "" : "s") + ", expected " + std::to_string(file.object_ids.size()) + " (objects " +
              JoinIds(file.object_ids) + ")");
    std::vector<double> row;
    for (std::size_t k = 0; k < f.size(); ++k) {
      const std::string what = "replica " + std::to_string(rows.size() + 1) + ", object " +
                               std::to_string(file.object_ids[k]) + ": value '" + f[k] + "'";
      double v = 0.0;
      const core::NumberStatus status = core::ParseDouble(f[k], &v);
      if (status != core::NumberStatus::kOk) at.Fail(what + ": " + core::Describe(status), "", f[k]);
      if (v < 0.0) at.Fail(what + ": a sensitivity must be >= 0", "", f[k]);
      if (static_cast<Eigen::Index>(k) == reference_column && v != 1.0)
        at.Fail(what + ": the reference object's value must be 1 (the values are relative to it)", "", f[k]);
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  const int line = reader.lines_read();
  if (line == 0) throw ConfigError(name + ":1: empty file, expected '" + std::string(kEnsembleMagic) + " 1'", name, 1);
  if (reader.first_row_line() == 0) {
    for (const char* required : {"objects", "reference", "replicas"})
      if (key_line.count(required) == 0)
        EnsembleLine{{name, line}}.Fail(std::string("missing header key '") + required + "'", required);
    EnsembleLine{{name, line}}.Fail("no replicas: expected " + std::to_string(*declared_rows) + " rows of " +
                                    std::to_string(file.object_ids.size()) + " values after the header");
  }
  if (static_cast<std::int64_t>(rows.size()) != *declared_rows)
    EnsembleLine{{name, key_line.at("replicas")}}.Fail(
        "key 'replicas' says " + std::to_string(*declared_rows) + " rows, the file has " + std::to_string(rows.size()),
        "replicas", std::to_string(*declared_rows));
  file.replicas.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(file.object_ids.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t k = 0; k < rows[r].size(); ++k)
      file.replicas(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = rows[r][k];
  try {
    Validate(file);  // everything above should have caught it; keep the two in step
  } catch (const std::invalid_argument& e) {
    throw ConfigError(name + ": " + e.what(), name, 0);
  }
  return file;
}

SensitivityEnsembleFile ReadSensitivityEnsemble(const std::string& path) {
  return ParseSensitivityEnsemble(internal::ReadTextFile(path, "the sensitivity-ensemble file"), path);
}

void WriteSensitivityEnsemble(const std::string& path, const SensitivityEnsembleFile& file) {
  Validate(file);
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::setprecision(17);
  out << kEnsembleMagic << ' ' << kSensitivityEnsembleFormatVersion << '\n';
  out << "# pliant sensitivity ensemble (docs/file_formats.md, \"Sensitivity-ensemble files\")\n";
  if (!file.scenario.empty()) out << "scenario = " << file.scenario << '\n';
  if (!file.source.empty()) out << "source = " << file.source << '\n';
  if (!file.notes.empty()) out << "notes = " << file.notes << '\n';
  out << "reference = " << (file.reference ? std::to_string(*file.reference) : std::string("none")) << '\n';
  out << "objects = " << JoinIds(file.object_ids) << '\n';
  for (const std::uint32_t id : file.object_ids)
    if (const auto it = file.names.find(id); it != file.names.end())
      out << "name." << id << " = " << it->second << '\n';
  out << "replicas = " << file.replicas.rows() << '\n';
  out << "# " << file.replicas.rows() << " replicas × " << file.replicas.cols() << " sensitivities (columns: objects"
      << (file.reference ? ", relative to object " + std::to_string(*file.reference) : std::string(", absolute"))
      << ")\n";
  for (Eigen::Index r = 0; r < file.replicas.rows(); ++r) {
    for (Eigen::Index k = 0; k < file.replicas.cols(); ++k) out << (k == 0 ? "" : " ") << file.replicas(r, k);
    out << '\n';
  }
  const std::string text = out.str();
  WriteFileAtomically(path, [&](std::ostream& stream) { stream << text; });
}

EnsembleOfEstimateResult EnsembleOfEstimate(const learning::SensitivityEstimate& estimate) {
  EnsembleOfEstimateResult result;
  const auto k = static_cast<Eigen::Index>(estimate.object_ids.size());
  if (k == 0 || estimate.sensitivities.size() != k) return result;
  Eigen::Index ref = 0;
  for (Eigen::Index c = 0; c < k; ++c)
    if (estimate.sensitivities[c] > 0.0 &&
        (!(estimate.sensitivities[ref] > 0.0) || estimate.sensitivities[c] < estimate.sensitivities[ref]))
      ref = c;
  // A row divided by its reference value, if every ratio is finite and >= 0.
  const auto relative = [&](const Eigen::RowVectorXd& row, Eigen::RowVectorXd* out) {
    const double s_ref = row[ref];
    if (!(s_ref > 0.0 && std::isfinite(s_ref))) return false;
    *out = row / s_ref;
    (*out)[ref] = 1.0;  // exactly
    for (Eigen::Index c = 0; c < k; ++c)
      if (!(std::isfinite((*out)[c]) && (*out)[c] >= 0.0)) return false;
    return true;
  };
  std::vector<Eigen::RowVectorXd> rows;
  if (estimate.replicas.cols() == k) {
    for (Eigen::Index b = 0; b < estimate.replicas.rows(); ++b) {
      Eigen::RowVectorXd row;
      if (relative(estimate.replicas.row(b), &row))
        rows.push_back(row);
      else
        ++result.dropped_replicas;
    }
  }
  if (rows.empty()) {
    Eigen::RowVectorXd row;
    if (!relative(estimate.sensitivities.transpose(), &row)) return result;
    rows.push_back(row);
    result.point_estimate = true;
  }
  SensitivityEnsembleFile file;
  file.object_ids = estimate.object_ids;
  file.reference = estimate.object_ids[static_cast<std::size_t>(ref)];
  file.replicas.resize(static_cast<Eigen::Index>(rows.size()), k);
  for (std::size_t r = 0; r < rows.size(); ++r) file.replicas.row(static_cast<Eigen::Index>(r)) = rows[r];
  result.file = std::move(file);
  return result;
}

}  // namespace pliant::io
