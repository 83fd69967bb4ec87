// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The state-cost loop of DeformationCostModel::EvaluateState (Eq. 3.1 summed over the body),
/// written once for any lane width: a scalar reference, 4 lanes on every GCC/Clang target (SSE2,
/// NEON) and 8 lanes with AVX2 hardware gathers, chosen at run time on x86-64. The loops are
/// instantiated in the compiled library (src/deform/state_cost_kernel.cc and, for AVX2 only,
/// state_cost_kernel_avx2.cc), so no build flag changes an inline definition. Self-contained;
/// not API.
/// @cond internal
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/core/internal/always_inline.h>
#include <pliant/deform/deformation_voxel.h>
#include <pliant/deform/internal/cell_transform.h>
#include <pliant/deform/pair_cost.h>

namespace pliant::deform {

class DeformationCostModel;
struct StateCost;

namespace internal {

/// Which narrow-phase loop evaluates a state. kBest is what EvaluateState runs (AVX2 where the
/// library was built with it and the CPU has it, else 4 lanes, else scalar); the others force
/// one path (tests compare them, benchmarks time them).
enum class StateKernelPath {
  kBest,    ///< Runtime choice.
  kScalar,  ///< One point at a time, the reference.
  kLanes4,  ///< 4 float lanes (GCC/Clang vector extensions: SSE2 on x86-64, NEON on AArch64).
  kAvx2,    ///< 8 lanes with AVX2 gathers (x86-64 CPUs with AVX2).
};

/// True if `path` can run here (kAvx2: built with it and the CPU has AVX2; kLanes4: built with
/// GCC/Clang; kBest and kScalar: always).
bool StateKernelPathAvailable(StateKernelPath path);

/// What one state-cost evaluation reads.
/// Largest grid the AVX2 path indexes (its gather offsets 3·linear 32-bit words in an int32);
/// RunStateKernel sends larger grids to the 4-lane path.
inline constexpr std::int64_t kMaxAvx2Cells = std::int64_t{0x7FFFFFFF} / 3;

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

/// Runs `path` (SIMD blocks, then the scalar tail) over all points of `in`, adding to `sums`
/// (which starts with next = 0). Stops early once the state is known to be infeasible.
/// @throws std::invalid_argument if !StateKernelPathAvailable(path).
void RunStateKernel(StateKernelPath path, const StateKernelInput& in, StateKernelSums* sums);

/// EvaluateState's body (broad phase, then RunStateKernel on the remaining runs of points) with
/// a forced path. @throws std::invalid_argument if !StateKernelPathAvailable(path).
StateCost EvaluateStateKernel(const DeformationCostModel& model, const Eigen::Isometry3d& X_WB, StateKernelPath path);

/// The cells a swept-once path has deformed so far: one bit per grid cell in a per-thread
/// bitmap that is reused across calls (an instance clears the bits it set when it is
/// destroyed), so that the per-point lookup of SweptStateKernel is one bit test and costs no
/// allocation. One instance per thread at a time.
class RemovedCells {
 public:
  /// A set over a grid of `num_cells` cells (compiled, src/deform/state_cost_kernel.cc).
  explicit RemovedCells(std::int64_t num_cells);
  ~RemovedCells();
  RemovedCells(const RemovedCells&) = delete;
  RemovedCells& operator=(const RemovedCells&) = delete;

  /// True if cell `linear` (in [0, num_cells)) is in the set.
  bool contains(std::int64_t linear) const {
    return (bits_[static_cast<std::uint64_t>(linear) >> 6] >> (static_cast<std::uint64_t>(linear) & 63u)) & 1u;
  }
  /// Adds cell `linear`.
  void insert(std::int64_t linear) {
    std::uint64_t& word = bits_[static_cast<std::uint64_t>(linear) >> 6];
    const std::uint64_t bit = std::uint64_t{1} << (static_cast<std::uint64_t>(linear) & 63u);
    if (word & bit) return;
    word |= bit;
    cells_.push_back(linear);
  }
  /// Number of cells in the set.
  std::size_t size() const { return cells_.size(); }

 private:
  std::uint64_t* bits_;              // the thread's bitmap, all zero outside cells_
  std::vector<std::int64_t> cells_;  // the bits set, to clear them again
};

/// One state of the swept-once path cost (path_cost.h) with EvaluateState's broad phase (points
/// it skips lie in non-material cells inside the grid: they cost 0 and deform nothing). Adds the
/// state's pair costs to *cost, treating the cells in `removed` (deformed earlier on the path) as
/// removed, and appends the material cells this state deforms to *touched. Returns false if the
/// state is infeasible (*cost is then meaningless).
bool SweptStateKernel(const DeformationCostModel& model, const Eigen::Isometry3d& X_WB,
                      const RemovedCells& removed, double* cost,
                      std::vector<std::int64_t>* touched);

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
/// Always inlined, so that in the AVX2 kernel it is compiled for AVX2.
template <typename F, typename I, typename Gather>
PLIANT_ALWAYS_INLINE void VectorStateKernel(const StateKernelInput& in, const Gather& gather, StateKernelSums* sums) {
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

}  // namespace internal
}  // namespace pliant::deform

/// @endcond
