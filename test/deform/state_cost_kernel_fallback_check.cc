// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Compile-only check (an object library, never linked): internal/state_cost_kernel.h as a
/// compiler without GCC/Clang vector extensions sees it (PLIANT_DEFORM_VECTOR_KERNEL=0 is
/// predefined by test/deform/CMakeLists.txt). Includes nothing else first, so it also checks
/// that the header is self-contained.
#include <pliant/deform/internal/state_cost_kernel.h>

#if PLIANT_DEFORM_VECTOR_KERNEL
#error "this check must see the scalar-only configuration"
#endif

namespace pliant::deform::internal {

/// The scalar loop and the cell arithmetic, instantiated as the fallback build uses them.
void FallbackCheck(const StateKernelInput& in, StateKernelSums* sums) {
  ScalarStateKernel(in, sums);
  std::int32_t linear = 0, inside = 0;
  in.cells.CellOf(in.x[0], in.y[0], in.z[0], &linear, &inside);
  sums->outside += inside ? 0 : 1;
}

}  // namespace pliant::deform::internal
