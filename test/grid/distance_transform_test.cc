// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of SquaredDistanceToSeeds against a brute-force reference.
#include <pliant/grid/distance_transform.h>

#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/random.h>

#include "support/expect_throws_message.h"
#include "support/non_finite.h"

namespace pliant::grid {
namespace {

using test::kInfFloat;

// min over seeds of the integer squared distance, by exhaustive search.
std::vector<float> BruteForce(const GridIndex& dims, const std::vector<std::uint8_t>& seeds) {
  const GridGeometry g(Eigen::Isometry3d::Identity(), 1.0, dims);
  std::vector<GridIndex> seed_cells;
  for (std::int64_t i = 0; i < g.num_cells(); ++i)
    if (seeds[static_cast<std::size_t>(i)]) seed_cells.push_back(g.IndexOf(i));
  std::vector<float> out(seeds.size(), kInfFloat);
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    const GridIndex c = g.IndexOf(i);
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    for (const GridIndex& s : seed_cells) best = std::min<std::int64_t>(best, (c - s).squaredNorm());
    if (!seed_cells.empty()) out[static_cast<std::size_t>(i)] = static_cast<float>(best);
  }
  return out;
}

std::vector<std::uint8_t> RandomMask(const GridIndex& dims, double density, core::Rng* rng) {
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(dims.prod()));
  for (auto& m : mask) m = rng->Uniform(0.0, 1.0) < density ? 1 : 0;
  return mask;
}

TEST(SquaredDistanceToSeeds, MatchesBruteForceExactlyOnRandomGrids) {
  const GridIndex sizes[] = {{1, 7, 5}, {9, 1, 1}, {1, 1, 1}, {1, 1, 13}, {1, 12, 1}, {6, 5, 4},
                             {13, 1, 8}, {3, 17, 2}, {10, 10, 10}, {2, 2, 2}, {16, 9, 1}};
  const double densities[] = {0.0, 0.003, 0.02, 0.1, 0.5, 0.9, 1.0};
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    core::Rng rng(seed);
    for (const GridIndex& dims : sizes) {
      for (const double density : densities) {
        const std::vector<std::uint8_t> mask = RandomMask(dims, density, &rng);
        const std::vector<float> expected = BruteForce(dims, mask);
        const std::vector<float> serial = SquaredDistanceToSeeds(dims, mask, 1);
        ASSERT_EQ(serial, expected) << "dims " << dims.transpose() << " density " << density << " seed " << seed;
        ASSERT_EQ(SquaredDistanceToSeeds(dims, mask, 2), serial) << "2 threads differ, dims " << dims.transpose();
        ASSERT_EQ(SquaredDistanceToSeeds(dims, mask, 3), serial) << "3 threads differ, dims " << dims.transpose();
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 4 * 11 * 7);
}

TEST(SquaredDistanceToSeeds, NoSeedsIsInfiniteEverywhere) {
  for (const GridIndex& dims : {GridIndex(4, 3, 2), GridIndex(1, 1, 1), GridIndex(1, 6, 1)}) {
    const std::vector<float> d =
        SquaredDistanceToSeeds(dims, std::vector<std::uint8_t>(static_cast<std::size_t>(dims.prod()), 0), 2);
    for (float v : d) EXPECT_EQ(v, kInfFloat);
  }
}

TEST(SquaredDistanceToSeeds, AllSeedsIsZeroEverywhere) {
  for (const GridIndex& dims : {GridIndex(4, 3, 2), GridIndex(1, 1, 1), GridIndex(7, 1, 3)}) {
    const std::vector<float> d =
        SquaredDistanceToSeeds(dims, std::vector<std::uint8_t>(static_cast<std::size_t>(dims.prod()), 1));
    for (float v : d) EXPECT_EQ(v, 0.0f);
  }
}

TEST(SquaredDistanceToSeeds, OneSeedGivesSquaredDistancesToIt) {
  const GridIndex dims(41, 30, 20);
  const GridGeometry g(Eigen::Isometry3d::Identity(), 1.0, dims);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(g.num_cells()), 0);
  const GridIndex seed(3, 29, 7);
  mask[static_cast<std::size_t>(g.LinearIndex(seed))] = 1;
  const std::vector<float> d = SquaredDistanceToSeeds(dims, mask, 2);
  for (std::int64_t i = 0; i < g.num_cells(); ++i)
    ASSERT_EQ(d[static_cast<std::size_t>(i)], static_cast<float>((g.IndexOf(i) - seed).squaredNorm()));
  EXPECT_EQ(d[static_cast<std::size_t>(g.LinearIndex(GridIndex(40, 0, 19)))], 37 * 37 + 29 * 29 + 12 * 12);
}

TEST(SquaredDistanceToSeeds, LineWithTwoSeeds) {
  // 1-D along x: seeds at 1 and 7 of 10.
  std::vector<std::uint8_t> mask(10, 0);
  mask[1] = mask[7] = 1;
  const std::vector<float> d = SquaredDistanceToSeeds(GridIndex(10, 1, 1), mask);
  const std::vector<float> expected = {1, 0, 1, 4, 9, 4, 1, 0, 1, 4};
  EXPECT_EQ(d, expected);
}

TEST(SquaredDistanceToSeeds, RejectsMismatchedMaskAndBadDims) {
  PLIANT_EXPECT_INVALID_ARGUMENT(SquaredDistanceToSeeds(GridIndex(2, 2, 2), std::vector<std::uint8_t>(7, 0)),
                                 "mask has 7 entries for 8 cells");
  PLIANT_EXPECT_INVALID_ARGUMENT(SquaredDistanceToSeeds(GridIndex(0, 2, 2), std::vector<std::uint8_t>()),
                                 "every dimension must be >= 1");
  PLIANT_EXPECT_INVALID_ARGUMENT(SquaredDistanceToSeeds(GridIndex(2, 2, 2), std::vector<std::uint8_t>(8, 0), -1),
                                 "num_threads must be >= 0");
}

}  // namespace
}  // namespace pliant::grid
