// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of surface_store.h.
#include <pliant/ompl_bridge/surface_store.h>

#include <cstring>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge {

StateKey MakeStateKey(const ompl::base::StateSpace& space, const ompl::base::State* state) {
  std::vector<double> reals;
  space.copyToReals(reals, state);
  StateKey key(reals.size());
  static_assert(sizeof(double) == sizeof(std::uint64_t), "StateKey holds the bits of doubles");
  std::memcpy(key.data(), reals.data(), reals.size() * sizeof(double));
  return key;
}

std::size_t StateKeyHash::operator()(const StateKey& key) const {
  std::uint64_t h = 14695981039346656037ULL;
  for (const std::uint64_t word : key) {
    for (int byte = 0; byte < 8; ++byte) {
      h ^= (word >> (8 * byte)) & 0xffu;
      h *= 1099511628211ULL;
    }
  }
  return static_cast<std::size_t>(h);
}

SurfaceStore::SurfaceStore(std::size_t capacity) : capacity_(capacity) {
  PLIANT_THROW_UNLESS(capacity_ > 0, "SurfaceStore: capacity must be > 0, got " << capacity);
}

SurfaceStore::Surfaces SurfaceStore::Find(const StateKey& key) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = index_.find(key);
  if (it == index_.end()) return nullptr;
  order_.splice(order_.begin(), order_, it->second);  // most recently used; iterators stay valid
  return it->second->second;
}

void SurfaceStore::Insert(StateKey key, Surfaces surfaces) {
  PLIANT_THROW_UNLESS(surfaces != nullptr, "SurfaceStore::Insert: surfaces are null");
  const std::lock_guard<std::mutex> lock(mutex_);
  if (const auto it = index_.find(key); it != index_.end()) {
    it->second->second = std::move(surfaces);
    order_.splice(order_.begin(), order_, it->second);
    return;
  }
  order_.emplace_front(key, std::move(surfaces));
  index_.emplace(std::move(key), order_.begin());
  if (order_.size() > capacity_) {
    index_.erase(order_.back().first);
    order_.pop_back();
    ++evictions_;
  }
}

void SurfaceStore::Clear() {
  const std::lock_guard<std::mutex> lock(mutex_);
  index_.clear();
  order_.clear();
}

std::size_t SurfaceStore::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return order_.size();
}

std::size_t SurfaceStore::evictions() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return evictions_;
}

}  // namespace pliant::ompl_bridge
