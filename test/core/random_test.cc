// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the seeded Rng.
#include <pliant/core/random.h>

#include <cstdint>
#include <set>
#include <vector>

#include <gtest/gtest.h>

namespace pliant::core {
namespace {

std::vector<double> Draws(std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> out;
  for (int i = 0; i < 50; ++i) {
    out.push_back(rng.Uniform(-2.0, 3.0));
    out.push_back(static_cast<double>(rng.UniformInt(-5, 5)));
    out.push_back(rng.Normal(1.0, 0.5));
    out.push_back(static_cast<double>(rng.NextSeed()));
  }
  return out;
}

TEST(Rng, SameSeedGivesSameSequence) {
  EXPECT_EQ(Draws(42), Draws(42));
  EXPECT_EQ(Draws(0), Draws(0));
}

TEST(Rng, DifferentSeedsGiveDifferentSequences) { EXPECT_NE(Draws(1), Draws(2)); }

// The engine is the standard mt19937_64, whose 10000th output from the default seed is fixed by
// the C++ standard ([rand.predef]): the same on every platform.
TEST(Rng, EngineIsStandardMt19937_64) {
  Rng rng(5489u);
  rng.engine().discard(9999);
  EXPECT_EQ(rng.engine()(), 9981545732273789042ull);
}

TEST(Rng, DrawsStayInTheirRanges) {
  Rng rng(7);
  bool saw_lo = false, saw_hi = false;
  double sum = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform(0.25, 0.5);
    EXPECT_GE(u, 0.25);
    EXPECT_LT(u, 0.5);
    const std::int64_t k = rng.UniformInt(-2, 2);
    EXPECT_GE(k, -2);
    EXPECT_LE(k, 2);
    saw_lo |= k == -2;
    saw_hi |= k == 2;
    sum += rng.Normal(3.0, 0.1);
  }
  EXPECT_TRUE(saw_lo && saw_hi) << "UniformInt is inclusive at both ends";
  EXPECT_NEAR(sum / n, 3.0, 0.01);  // 10 standard errors
}

TEST(Rng, DerivedSeedsDependOnSeedAndIndexOnly) {
  EXPECT_EQ(DeriveSeed(7, 3), DeriveSeed(7, 3));
  std::set<std::uint64_t> seen;
  for (std::uint64_t seed : {0ULL, 1ULL, 7ULL})
    for (std::uint64_t i = 0; i < 100; ++i) seen.insert(DeriveSeed(seed, i));
  EXPECT_EQ(seen.size(), 300u) << "children of nearby seeds and indices collide";
}

TEST(Rng, ChildSeedsAreReproducible) {
  Rng a(99), b(99);
  Rng child_a(a.NextSeed()), child_b(b.NextSeed());
  for (int i = 0; i < 10; ++i) EXPECT_EQ(child_a.Uniform(0, 1), child_b.Uniform(0, 1));
}

}  // namespace
}  // namespace pliant::core
