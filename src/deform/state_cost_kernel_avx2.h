// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The AVX2 state-cost loop, compiled on its own in state_cost_kernel_avx2.cc. Private to the
/// library.
#pragma once

#include <pliant/deform/internal/state_cost_kernel.h>

namespace pliant::deform::internal {

/// True if the AVX2 loop was built (x86-64 GCC/Clang without PLIANT_DISABLE_AVX2) and this CPU
/// runs it (checked once).
bool Avx2StateKernelAvailable();

/// The 8-lane loop over whole blocks of `in` (as VectorStateKernel). @pre Avx2StateKernelAvailable().
void Avx2StateKernel(const StateKernelInput& in, StateKernelSums* sums);

}  // namespace pliant::deform::internal
