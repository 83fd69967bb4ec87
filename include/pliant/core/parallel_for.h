// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A minimal static-partition parallel-for over an index range, on std::thread.
#pragma once

#include <algorithm>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

#include <pliant/core/error.h>

namespace pliant::core {

/// Calls `body(begin_i, end_i)` on `num_threads` contiguous chunks of [begin, end).
/// With num_threads <= 1 (or a range smaller than the thread count) it runs inline.
/// The first exception thrown by any chunk is rethrown after all threads have joined.
/// Parallelise across many independent items (rows, particles, states), never inside one
/// cost evaluation: a thread hand-off costs more than a 1000-point state cost.
template <typename Body>
void ParallelForChunks(std::int64_t begin, std::int64_t end, int num_threads, Body&& body) {
  PLIANT_THROW_UNLESS(num_threads >= 0, "ParallelForChunks: num_threads must be >= 0, got " << num_threads);
  const std::int64_t n = end - begin;
  if (n <= 0) return;
  const std::int64_t threads = std::min<std::int64_t>(std::max(num_threads, 1), n);
  if (threads == 1) {
    body(begin, end);
    return;
  }
  std::vector<std::thread> workers;
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  workers.reserve(static_cast<std::size_t>(threads));
  for (std::int64_t t = 0; t < threads; ++t) {
    const std::int64_t lo = begin + n * t / threads;
    const std::int64_t hi = begin + n * (t + 1) / threads;
    workers.emplace_back([&, lo, hi, t] {
      try {
        body(lo, hi);
      } catch (...) {
        errors[static_cast<std::size_t>(t)] = std::current_exception();
      }
    });
  }
  for (auto& w : workers) w.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

/// Number of hardware threads, at least 1.
inline int HardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace pliant::core
