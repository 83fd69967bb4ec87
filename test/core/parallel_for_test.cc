// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of ParallelForChunks and HardwareThreads.
#include <pliant/core/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace pliant::core {
namespace {

struct Range {
  std::int64_t begin, end;
};

// Every index of [begin, end) is visited exactly once, chunks are contiguous, non-empty and
// there are min(max(threads, 1), n) of them.
TEST(ParallelForChunks, CoversEveryIndexExactlyOnce) {
  const Range ranges[] = {{0, 1}, {0, 2}, {3, 4}, {-10, 37}, {0, 1000}, {5, 12}, {-7, -2}};
  for (const int threads : {0, 1, 2, 3, 4, 7, 16, 100}) {
    for (const Range& r : ranges) {
      const std::int64_t n = r.end - r.begin;
      std::vector<std::atomic<int>> visits(static_cast<std::size_t>(n));
      for (auto& v : visits) v = 0;
      std::mutex mutex;
      std::vector<std::pair<std::int64_t, std::int64_t>> chunks;
      ParallelForChunks(r.begin, r.end, threads, [&](std::int64_t lo, std::int64_t hi) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          chunks.emplace_back(lo, hi);
        }
        for (std::int64_t i = lo; i < hi; ++i) visits[static_cast<std::size_t>(i - r.begin)]++;
      });
      for (std::int64_t i = 0; i < n; ++i)
        EXPECT_EQ(visits[static_cast<std::size_t>(i)].load(), 1)
            << "index " << r.begin + i << " threads " << threads << " range [" << r.begin << ", " << r.end << ")";
      const std::int64_t expected_chunks = std::min<std::int64_t>(std::max(threads, 1), n);
      ASSERT_EQ(static_cast<std::int64_t>(chunks.size()), expected_chunks) << "threads " << threads;
      std::sort(chunks.begin(), chunks.end());
      EXPECT_EQ(chunks.front().first, r.begin);
      EXPECT_EQ(chunks.back().second, r.end);
      for (std::size_t c = 0; c < chunks.size(); ++c) {
        EXPECT_LT(chunks[c].first, chunks[c].second) << "empty chunk";
        if (c > 0) {
          EXPECT_EQ(chunks[c - 1].second, chunks[c].first) << "gap or overlap";
        }
      }
    }
  }
}

TEST(ParallelForChunks, EmptyAndReversedRangesDoNothing) {
  int calls = 0;
  ParallelForChunks(0, 0, 4, [&](std::int64_t, std::int64_t) { ++calls; });
  ParallelForChunks(5, 5, 1, [&](std::int64_t, std::int64_t) { ++calls; });
  ParallelForChunks(10, 3, 2, [&](std::int64_t, std::int64_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelForChunks, SingleThreadRunsInlineAsOneChunk) {
  std::vector<std::pair<std::int64_t, std::int64_t>> chunks;  // no lock needed: inline
  ParallelForChunks(2, 9, 1, [&](std::int64_t lo, std::int64_t hi) { chunks.emplace_back(lo, hi); });
  ASSERT_EQ(chunks.size(), 1u);
  EXPECT_EQ(chunks[0], std::make_pair(std::int64_t{2}, std::int64_t{9}));
}

TEST(ParallelForChunks, RejectsNegativeThreadCount) {
  PLIANT_EXPECT_INVALID_ARGUMENT(ParallelForChunks(0, 10, -1, [](std::int64_t, std::int64_t) {}),
                                 "num_threads must be >= 0, got -1");
}

// An exception in one chunk reaches the caller after every other chunk has finished.
TEST(ParallelForChunks, PropagatesExceptionsAfterJoiningAllThreads) {
  for (const int threads : {1, 2, 3, 8}) {
    std::atomic<std::int64_t> done{0};
    std::atomic<std::int64_t> failed_size{0};
    PLIANT_EXPECT_THROWS_MESSAGE(ParallelForChunks(0, 800, threads,
                                                   [&](std::int64_t lo, std::int64_t hi) {
                                                     if (lo <= 400 && 400 < hi) {
                                                       failed_size = hi - lo;
                                                       throw std::runtime_error("chunk with index 400 failed");
                                                     }
                                                     done += hi - lo;
                                                   }),
                                 std::runtime_error, "chunk with index 400 failed");
    // Every chunk that did not throw ran to completion before the rethrow.
    EXPECT_GT(failed_size.load(), 0);
    EXPECT_EQ(done.load(), 800 - failed_size.load()) << "threads " << threads;
  }
}

TEST(ParallelForChunks, RethrowsOneOfSeveralExceptions) {
  PLIANT_EXPECT_THROWS_MESSAGE(
      ParallelForChunks(0, 4, 4, [](std::int64_t lo, std::int64_t) { throw std::out_of_range("chunk " + std::to_string(lo)); }),
      std::out_of_range, "chunk ");
}

TEST(HardwareThreads, IsAtLeastOne) { EXPECT_GE(HardwareThreads(), 1); }

}  // namespace
}  // namespace pliant::core
