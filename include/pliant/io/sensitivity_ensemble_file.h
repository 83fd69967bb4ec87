// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Sensitivity-ensemble files (`.ens`): B replicas × K object sensitivities that a planner can
/// use (ompl_bridge::LearnedDeformationObjective; thesis ch. 4, research notes §2.2), in a
/// versioned text format (docs/file_formats.md, "Sensitivity-ensemble files"). `pliant learn`
/// writes one from its final estimate's bootstrap replicas; `pliant plan --sensitivities` reads it.
///
/// ```
/// pliant-sensitivities 1             <- magic and version, the first line
/// # comment lines start with '#'
/// scenario = probe_insertion         <- header: key = value, each key at most once
/// source = pliant learn, rule active, seed 1, 10 demonstrations
/// reference = 1                      <- an object id (values relative to it) or 'none'
/// objects = 1 3 5                    <- K distinct object ids: the columns
/// name.1 = L1                        <- optional, per object
/// replicas = 2                       <- B: the number of rows that follow
/// 1 2.5 9.1                          <- then one replica per line: K values, finite, >= 0
/// 1 3.5 8.0
/// ```
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <pliant/learning/sensitivity_learner.h>

namespace pliant::io {

/// Version written by WriteSensitivityEnsemble, and the only one read.
inline constexpr int kSensitivityEnsembleFormatVersion = 1;

/// The content of a sensitivity-ensemble file.
struct SensitivityEnsembleFile {
  /// The K objects (the columns), distinct environment object ids.
  std::vector<std::uint32_t> object_ids;
  /// Optional names of objects (keys among object_ids), e.g. the scenario's material names.
  std::map<std::uint32_t, std::string> names;
  /// B × K, B >= 1 and K >= 1: row b is replica b; every entry finite and >= 0.
  Eigen::MatrixXd replicas;
  /// The object the values are relative to: a planner multiplies every value by the scenario's
  /// sensitivity of this object, and its column is 1 in every replica. nullopt ("none"): the
  /// values are absolute sensitivities.
  std::optional<std::uint32_t> reference;
  /// Where the ensemble came from: the scenario's `[problem] name` (one line, may be empty).
  std::string scenario;
  /// How it was made, free text on one line (may be empty).
  std::string source;
  /// Anything else, free text on one line (may be empty).
  std::string notes;
};

/// @throws std::invalid_argument naming the field and value for an empty ensemble (no objects
///         or no replicas), object ids that repeat or do not match the columns, a value that is
///         negative, NaN or infinite, a reference outside object_ids or whose column is not 1,
///         a name of an object outside object_ids, or text fields with a line break, or with
///         leading or trailing blanks (the reader would drop them).
void Validate(const SensitivityEnsembleFile& file);

/// Parses the text of a sensitivity-ensemble file; `name` stands in for the file in messages.
/// @throws ConfigError "name:line: problem" naming the offending key or value for a wrong magic
///         line or version, a malformed, unknown or duplicate header key, a missing required key
///         (objects, reference, replicas), repeated object ids, a name of an unknown object, a
///         row whose count of values differs from the objects', a value that is not a number, is
///         NaN, infinite or negative, a reference column that is not 1, a header line after the
///         rows, or a number of rows other than `replicas`.
SensitivityEnsembleFile ParseSensitivityEnsemble(const std::string& text, const std::string& name);

/// Reads a sensitivity-ensemble file. @throws FileError for a missing or unreadable file;
/// ConfigError as ParseSensitivityEnsemble.
SensitivityEnsembleFile ReadSensitivityEnsemble(const std::string& path);

/// Writes `file` (Validate first) through AtomicFile, numbers with 17 significant digits so a
/// file reads back to the same values.
/// @throws std::invalid_argument if `file` is invalid; FileError if it cannot be written.
void WriteSensitivityEnsemble(const std::string& path, const SensitivityEnsembleFile& file);

/// What EnsembleOfEstimate made of an estimate.
struct EnsembleOfEstimateResult {
  /// The ensemble relative to `reference`; nullopt if the estimate has no objects or no
  /// replica (nor the point estimate) has a positive, finite reference value.
  std::optional<SensitivityEnsembleFile> file;
  /// Bootstrap replicas left out: their reference value is 0 (the ratios are undefined) or a
  /// ratio is not finite and >= 0.
  int dropped_replicas = 0;
  /// True if no replica was usable and the row is the point estimate (B = 1).
  bool point_estimate = false;
};

/// The file of a learned estimate (learning::SensitivityEstimate): its objects, and its bootstrap
/// replicas each divided by its own value of the reference object (the replicas are on their
/// own scales; only ratios are learned). The reference is the object of smallest positive point
/// estimate (the first object if none is positive), as `pliant learn` reports its ratios.
/// Scenario, source and notes are left for the caller.
EnsembleOfEstimateResult EnsembleOfEstimate(const learning::SensitivityEstimate& estimate);

}  // namespace pliant::io
