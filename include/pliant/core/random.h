// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A seeded random number generator: every randomized routine in pliant takes one explicitly.
#pragma once

#include <cstdint>
#include <random>

namespace pliant::core {

/// Thin wrapper over std::mt19937_64 with the draws pliant needs. Not thread safe: use one per
/// thread (seed them from one master Rng with NextSeed()).
class Rng final {
 public:
  /// @param seed any value; the same seed gives the same sequence on every platform.
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform real in [lo, hi).
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  /// Uniform integer in [lo, hi] (inclusive).
  std::int64_t UniformInt(std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(engine_);
  }
  /// Normal with the given mean and standard deviation.
  double Normal(double mean, double stddev) { return std::normal_distribution<double>(mean, stddev)(engine_); }
  /// A fresh 64-bit seed for a child generator.
  std::uint64_t NextSeed() { return engine_(); }
  /// The underlying engine, for std distributions.
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

/// Seed of the `index`-th child of `seed` (SplitMix64 of the pair): children of one seed are
/// independent of how the work is split, so per-item generators (one per particle) give the
/// same draws for any thread count.
inline std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace pliant::core
