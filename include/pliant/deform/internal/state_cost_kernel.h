// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The state-cost loop of DeformationCostModel::EvaluateState (Eq. 3.1 summed over the body),
/// written once for any lane width: 4 lanes on every GCC/Clang target (SSE2, NEON) and 8 lanes
/// with AVX2 hardware gathers, chosen at run time on x86-64. Not API.
/// @cond internal
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__GNUC__) && defined(__x86_64__) && !defined(PLIANT_DISABLE_AVX2)
#include <immintrin.h>
#define PLIANT_DEFORM_AVX2_KERNEL 1
#else
#define PLIANT_DEFORM_AVX2_KERNEL 0
#endif

namespace pliant::deform::internal {

/// What one state-cost evaluation reads.
struct StateKernelInput {
  CellTransform cells;
  const DeformationVoxel* env;
  const float *x, *y, *z, *d, *s;
  int n;
  DeformationVoxel outside;
  bool outside_is_fatal;
};

/// What it accumulates; `next` is the first point not yet examined.
struct StateKernelSums {
  double sum = 0.0;
  int infeasible = 0;
  int outside = 0;
  int next = 0;
};

/// The scalar loop from `sums->next` to the end; stops at the first point that makes the
/// state infeasible (the cost then no longer matters).
inline void ScalarStateKernel(const StateKernelInput& in, StateKernelSums* sums) {
  for (int i = sums->next; i < in.n; ++i) {
    std::int32_t linear;
    const bool inside = in.cells.Cell(in.x[i], in.y[i], in.z[i], &linear);
    const DeformationVoxel& e = in.env[linear];
    float c;
    int bad;
    PairCostKernel(inside ? e.deformability : in.outside.deformability,
                   inside ? e.sensitivity : in.outside.sensitivity, in.d[i], in.s[i], &c, &bad);
    sums->infeasible += bad;
    sums->sum += c;
    sums->outside += inside ? 0 : 1;
    if (bad || (!inside && in.outside_is_fatal)) break;
  }
  sums->next = in.n;
}

#if PLIANT_DEFORM_VECTOR_KERNEL
/// Gathers (D, S) of four cells with one 8-byte load per lane (they are adjacent).
struct ScalarGather {
  void operator()(const DeformationVoxel* env, const Int4& linear, Float4* d, Float4* s) const {
    float ds[4][2];
    for (int k = 0; k < 4; ++k) std::memcpy(ds[k], &env[linear[k]].deformability, sizeof ds[k]);
    *d = Float4{ds[0][0], ds[1][0], ds[2][0], ds[3][0]};
    *s = Float4{ds[0][1], ds[1][1], ds[2][1], ds[3][1]};
  }
};

/// The SIMD loop over whole blocks of L = sizeof(F)/4 points, through the same CellOf and
/// PairCostKernel as the scalar loop. Branch-free per point; one early-exit test per block.
/// Costs accumulate in L float lanes (a fixed order per lane width, so results are
/// deterministic for a given machine); a serial double chain would dominate the loop.
/// Always inlined, so that in StateKernelAvx2 it is compiled for AVX2.
template <typename F, typename I, typename Gather>
__attribute__((always_inline)) inline void VectorStateKernel(const StateKernelInput& in, const Gather& gather,
                                                             StateKernelSums* sums) {
  constexpr int kLanes = static_cast<int>(sizeof(F) / sizeof(float));
  I infeasible = {}, outside = {};
  F sum = {};
  const I fatal_outside = I{} - (in.outside_is_fatal ? 1 : 0);
  const F outside_d = F{} + in.outside.deformability, outside_s = F{} + in.outside.sensitivity;
  int i = 0;
  bool stopped = false;
  for (; i + kLanes <= in.n; i += kLanes) {
    F x, y, z, d, s;
    std::memcpy(&x, in.x + i, sizeof x);
    std::memcpy(&y, in.y + i, sizeof y);
    std::memcpy(&z, in.z + i, sizeof z);
    std::memcpy(&d, in.d + i, sizeof d);
    std::memcpy(&s, in.s + i, sizeof s);
    I linear, inside;
    in.cells.CellOf(x, y, z, &linear, &inside);
    F de, se;
    gather(in.env, linear, &de, &se);
    de = inside ? de : outside_d;
    se = inside ? se : outside_s;
    F c;
    I bad;
    PairCostKernel(de, se, d, s, &c, &bad);  // −1 per infeasible lane
    infeasible -= bad;
    outside -= inside == 0;
    sum += c;
    const I stop = bad | ((inside == 0) & fatal_outside);
    std::uint64_t words[sizeof(I) / 8];
    std::memcpy(words, &stop, sizeof words);
    std::uint64_t any = 0;
    for (std::uint64_t w : words) any |= w;
    if (any != 0) {
      stopped = true;
      break;
    }
  }
  double total = 0.0;
  for (int k = 0; k < kLanes; ++k) {
    total += sum[k];
    sums->infeasible += infeasible[k];
    sums->outside += outside[k];
  }
  sums->sum += total;
  sums->next = stopped ? in.n : i;
}
#endif

#if PLIANT_DEFORM_AVX2_KERNEL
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

/// The 8-lane loop compiled for AVX2 (no FMA: the cell arithmetic stays bit-identical to the
/// scalar CellTransform::Cell, so every loop agrees on which cell a point is in).
__attribute__((target("avx2"), noinline)) inline void StateKernelAvx2(const StateKernelInput& in,
                                                                      StateKernelSums* sums) {
  VectorStateKernel<Float8, Int8>(in, Avx2Gather{}, sums);
}

/// True if this CPU runs AVX2 (checked once).
inline bool CpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif

}  // namespace pliant::deform::internal

/// @endcond
