// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The 8-lane AVX2 state-cost loop. Only the functions marked `target("avx2")` here are compiled
/// for AVX2 (the kernel templates are always inlined into them, with types private to this
/// file), so no AVX2 code can leak into an inline function another translation unit shares,
/// and the library still runs on x86-64 CPUs without AVX2 (the caller checks the CPU first).
/// The target is AVX2 without FMA: the cell arithmetic must stay bit-identical to the scalar
/// CellTransform::Cell, so that every loop agrees on which cell a point is in.

#include "state_cost_kernel_avx2.h"

#include <stdexcept>

#if defined(__GNUC__) && defined(__x86_64__) && !defined(PLIANT_DISABLE_AVX2)
#include <immintrin.h>
#define PLIANT_DEFORM_AVX2_KERNEL 1
#else
#define PLIANT_DEFORM_AVX2_KERNEL 0
#endif

namespace pliant::deform::internal {

#if PLIANT_DEFORM_AVX2_KERNEL
namespace {

/// Eight floats / int32s (AVX2).
typedef float Float8 __attribute__((vector_size(32)));
typedef std::int32_t Int8 __attribute__((vector_size(32)));

/// Two hardware gathers of D and S (a DeformationVoxel is three 4-byte words).
struct Avx2Gather {
  __attribute__((target("avx2"))) void operator()(const DeformationVoxel* env, const Int8& linear, Float8* d,
                                                  Float8* s) const {
    const __m256i words = _mm256_mullo_epi32(reinterpret_cast<const __m256i&>(linear), _mm256_set1_epi32(3));
    const float* base = &env[0].deformability;
    const __m256 dv = _mm256_i32gather_ps(base, words, 4);
    const __m256 sv = _mm256_i32gather_ps(base + 1, words, 4);
    std::memcpy(d, &dv, sizeof *d);
    std::memcpy(s, &sv, sizeof *s);
  }
};

}  // namespace

bool Avx2StateKernelAvailable() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

__attribute__((target("avx2"))) void Avx2StateKernel(const StateKernelInput& in, StateKernelSums* sums) {
  VectorStateKernel<Float8, Int8>(in, Avx2Gather{}, sums);
}

#else

bool Avx2StateKernelAvailable() { return false; }

void Avx2StateKernel(const StateKernelInput&, StateKernelSums*) {
  throw std::logic_error("Avx2StateKernel: this library was built without the AVX2 kernel");
}

#endif

}  // namespace pliant::deform::internal
