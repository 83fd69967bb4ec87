// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The carved object surfaces of tree states, keyed by a proper state id, so that a motion of the
/// probe-insertion planner starts from what its parent carved (Phillips-Grafflin 2017, ch. 4;
/// research/algorithms.md §2.5 "cached per tree state").
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

#include <ompl/base/StateSpace.h>

#include <pliant/deform/object_surfaces.h>

namespace pliant::ompl_bridge {

/// A state's id: the exact bit patterns of its real coordinates (StateSpace::copyToReals).
/// OMPL copies states bitwise into its trees, so a candidate state and its tree copy have equal
/// keys, and any two states that differ in any bit have different keys. (The original code keyed
/// by 6-digit decimal strings of the pose, which collide for states closer than 1e-6.)
using StateKey = std::vector<std::uint64_t>;

/// The key of `state` of `space`.
StateKey MakeStateKey(const ompl::base::StateSpace& space, const ompl::base::State* state);

/// Hash of a StateKey (FNV-1a over the words).
struct StateKeyHash {
  /// The hash.
  std::size_t operator()(const StateKey& key) const;
};

/// A bounded, thread-safe map StateKey → carved surfaces with least-recently-used eviction.
///
/// Policy: at most `capacity` entries; Find and Insert mark an entry most recently used; an
/// Insert beyond the capacity evicts the least recently used entry. A state whose entry was
/// evicted reads as unknown, which a motion validator treats as intact surfaces: its children
/// are then checked optimistically, and the planner's final re-check of the whole path from
/// scratch is what stays exact (as it must anyway, since rewiring breaks path dependence).
/// Insert of a present key replaces its surfaces (the latest motion into a state wins).
class SurfaceStore final {
 public:
  /// Surfaces shared between the store and its readers (immutable once stored).
  using Surfaces = std::shared_ptr<const deform::ObjectSurfaces>;

  /// @throws std::invalid_argument for capacity 0.
  explicit SurfaceStore(std::size_t capacity);

  /// The surfaces stored for `key`, or null.
  Surfaces Find(const StateKey& key) const;
  /// Stores `surfaces` (not null) for `key`. @throws std::invalid_argument for null surfaces.
  void Insert(StateKey key, Surfaces surfaces);
  /// Removes every entry.
  void Clear();

  /// Entries stored.
  std::size_t size() const;
  /// Largest number of entries.
  std::size_t capacity() const { return capacity_; }
  /// Entries evicted so far (not reset by Clear).
  std::size_t evictions() const;

 private:
  using Entry = std::pair<StateKey, Surfaces>;
  using Order = std::list<Entry>;  // front = most recently used

  std::size_t capacity_;
  mutable std::mutex mutex_;
  mutable Order order_;
  std::unordered_map<StateKey, Order::iterator, StateKeyHash> index_;
  std::size_t evictions_ = 0;
};

}  // namespace pliant::ompl_bridge
