// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// An unordered pair of environment objects: what one active-learning demonstration is about
/// (Phillips-Grafflin 2017, §4.4; research notes §2.4 — a task between objects i and j informs
/// their relative sensitivity).
#pragma once

#include <cstdint>
#include <ostream>

#include <pliant/core/error.h>

namespace pliant::learning {

/// Two distinct object ids (DeformationVoxel::object_id > 0), stored smaller first, so (i, j) and
/// (j, i) are the same pair. Cheap value type; ordered for use as a map key.
class ObjectPair final {
 public:
  /// @throws std::invalid_argument if an id is 0 (empty space) or the ids are equal.
  ObjectPair(std::uint32_t i, std::uint32_t j) : first_(i < j ? i : j), second_(i < j ? j : i) {
    PLIANT_THROW_UNLESS(i != 0 && j != 0, "ObjectPair: object ids must be > 0, got (" << i << ", " << j << ")");
    PLIANT_THROW_UNLESS(i != j, "ObjectPair: the two objects must differ, got (" << i << ", " << j << ")");
  }

  /// The smaller id.
  std::uint32_t first() const { return first_; }
  /// The larger id.
  std::uint32_t second() const { return second_; }

  /// Same two objects.
  friend bool operator==(const ObjectPair& a, const ObjectPair& b) {
    return a.first_ == b.first_ && a.second_ == b.second_;
  }
  /// Not the same two objects.
  friend bool operator!=(const ObjectPair& a, const ObjectPair& b) { return !(a == b); }
  /// Lexicographic on (first, second).
  friend bool operator<(const ObjectPair& a, const ObjectPair& b) {
    return a.first_ != b.first_ ? a.first_ < b.first_ : a.second_ < b.second_;
  }
  /// "(first, second)".
  friend std::ostream& operator<<(std::ostream& os, const ObjectPair& p) {
    return os << "(" << p.first_ << ", " << p.second_ << ")";
  }

 private:
  std::uint32_t first_;
  std::uint32_t second_;
};

}  // namespace pliant::learning
