// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Many particles toward one target: the belief-space planner's forward propagation and the
/// path metric's ground truth (Phillips-Grafflin 2017 ch. 5 and App. B; research notes §3.3
/// "ForwardSimulateStates").
///
/// Particle i draws its noise from its own generator, seeded with core::DeriveSeed(seed, i),
/// and the threads take particles one at a time from a shared counter (simulations through
/// contact take far longer than free ones, so fixed chunks would leave a thread idle): the
/// results are the same, bit for bit, for 1, 2 or N threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <pliant/core/error.h>
#include <pliant/core/parallel_for.h>
#include <pliant/core/random.h>
#include <pliant/sim/contact_simulator.h>

namespace pliant::sim {

/// Simulates `num_particles` commands toward `target`. `starts` holds one configuration per
/// particle, or a single one that every particle starts from. Result i is particle i's.
/// @throws std::invalid_argument for num_particles < 1, a starts count that is neither 1 nor
///         num_particles, num_threads < 0, or what ContactSimulator::Simulate rejects (a failing
///         particle's error, rethrown after every thread has finished).
inline std::vector<SimulationResult> SimulateParticles(const ContactSimulator& simulator,
                                                       const std::vector<Eigen::VectorXd>& starts,
                                                       const Eigen::VectorXd& target, int num_particles,
                                                       const AxisNoise& noise, std::uint64_t seed, int num_threads) {
  PLIANT_THROW_UNLESS(num_particles >= 1, "SimulateParticles: num_particles must be >= 1, got " << num_particles);
  PLIANT_THROW_UNLESS(starts.size() == 1 || static_cast<int>(starts.size()) == num_particles,
                      "SimulateParticles: " << starts.size() << " starts for " << num_particles
                                            << " particles (give 1 or one per particle)");
  PLIANT_THROW_UNLESS(num_threads >= 0, "SimulateParticles: num_threads must be >= 0, got " << num_threads);
  std::vector<SimulationResult> results(static_cast<std::size_t>(num_particles));
  std::atomic<int> next{0};
  const int threads = std::min(std::max(num_threads, 1), num_particles);
  core::ParallelForChunks(0, threads, threads, [&](std::int64_t, std::int64_t) {
    for (int i = next++; i < num_particles; i = next++) {
      core::Rng rng(core::DeriveSeed(seed, static_cast<std::uint64_t>(i)));
      const Eigen::VectorXd& start = starts.size() == 1 ? starts[0] : starts[static_cast<std::size_t>(i)];
      results[static_cast<std::size_t>(i)] = simulator.Simulate(start, target, noise, &rng);
    }
  });
  return results;
}

}  // namespace pliant::sim
