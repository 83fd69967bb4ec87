// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A memo of motion costs keyed by the two states' values, for the deformation objectives. Not
/// API. Why: OMPL 1.5.2's FMT* evaluates motionCost for the same pair of samples again each time
/// a neighbour is expanded — 26.8 M calls for 4.8 M distinct motions in the two solves of the
/// conformance scene (counted) — which path length affords (tens of ns) and a deformation cost
/// (microseconds per motion) does not; with the memo those solves take 12 s instead of 27 s. Keys are the serialized states, so a
/// freed state whose memory is reused can never return a stale cost; a hit returns exactly the
/// value a fresh evaluation would (the cost is a deterministic function of the two states).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <vector>

#include <ompl/base/StateSpace.h>

namespace pliant::ompl_bridge::internal {

/// Direct-mapped, thread-safe (one mutex). A lookup — serializing both states, hashing, one lock
/// — costs 0.27 µs on a hit and 0.4 µs on a miss in SE(3) (measured on this VM), against the
/// microseconds to milliseconds of a deformation motion cost. Disabled (every call computes) for states whose serialization exceeds
/// kMaxStateBytes.
class MotionCostCache {
 public:
  static constexpr std::size_t kSlots = std::size_t{1} << 16;  ///< Entries (a few MB).
  static constexpr std::size_t kMaxStateBytes = 256;           ///< Larger states are not cached.

  /// The table is allocated on first use, so objectives that never plan (e.g. a benchmark's
  /// parent process, which builds every planner config) cost nothing.
  explicit MotionCostCache(const ompl::base::StateSpacePtr& space)
      : space_(space), state_bytes_(space->getSerializationLength()) {}

  /// False if states are too large to key on.
  bool enabled() const { return state_bytes_ > 0 && state_bytes_ <= kMaxStateBytes; }

  /// The cost of a → b: the stored one, or compute() (then stored).
  template <typename Compute>
  double Get(const ompl::base::State* a, const ompl::base::State* b, Compute&& compute) {
    if (!enabled()) return compute();
    unsigned char key[2 * kMaxStateBytes];
    space_->serialize(reinterpret_cast<char*>(key), a);
    space_->serialize(reinterpret_cast<char*>(key) + state_bytes_, b);
    const std::size_t n = 2 * state_bytes_;
    const std::size_t slot = Hash(key, n) & (kSlots - 1);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (used_.empty()) {
        keys_.assign(kSlots * n, 0);
        costs_.assign(kSlots, 0.0);
        used_.assign(kSlots, 0);
      }
      if (used_[slot] != 0 && std::memcmp(&keys_[slot * n], key, n) == 0) return costs_[slot];
    }
    const double cost = compute();  // outside the lock: other threads keep going
    std::lock_guard<std::mutex> lock(mutex_);
    std::memcpy(&keys_[slot * n], key, n);
    costs_[slot] = cost;
    used_[slot] = 1;
    return cost;
  }

 private:
  static std::uint64_t Hash(const unsigned char* p, std::size_t n) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a, then a SplitMix64 finalizer for the low bits
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 27;
    return h;
  }

  ompl::base::StateSpacePtr space_;
  std::size_t state_bytes_;
  std::mutex mutex_;
  std::vector<unsigned char> keys_;
  std::vector<double> costs_;
  std::vector<unsigned char> used_;
};

}  // namespace pliant::ompl_bridge::internal
