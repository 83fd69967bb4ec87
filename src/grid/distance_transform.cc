// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The EDT driver of distance_transform.h (Felzenszwalb & Huttenlocher 2012).

#include <pliant/grid/distance_transform.h>

#include <algorithm>
#include <cmath>

#include <pliant/core/parallel_for.h>

namespace pliant::grid {
namespace internal {
namespace {

/// One 1-D pass: d[q] = min_p (q − p)² + f[p] over a line of n samples (Felzenszwalb &
/// Huttenlocher, Algorithm "DT(f)"). Infinite samples are not parabolas and are skipped, so a
/// line without finite input stays infinite. Scratch v (n ints) and z (n+1 doubles) is caller's.
void DistanceTransform1d(const float* f, int n, float* d, int* v, double* z) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    const double fq = static_cast<double>(f[q]) + static_cast<double>(q) * q;
    while (k >= 0) {
      const int p = v[k];
      const double s = (fq - (static_cast<double>(f[p]) + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) {
        ++k;
        v[k] = q;
        z[k] = s;
        break;
      }
      --k;
    }
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -std::numeric_limits<double>::infinity();
    }
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) {
    std::fill(d, d + n, kInf);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = static_cast<double>(q - v[j]);
    d[q] = static_cast<float>(dq * dq + f[v[j]]);
  }
}

}  // namespace

/// Runs the 1-D pass along `axis` for every line of the grid, in place.
void DistanceTransformAxis(const GridIndex& dims, int axis, int num_threads, std::vector<float>* values) {
  const std::int64_t nx = dims.x(), ny = dims.y();
  const int n = dims[axis];
  if (n == 1) return;  // a 1-cell axis leaves the squared distances unchanged
  const std::int64_t stride = axis == 0 ? 1 : (axis == 1 ? nx : nx * ny);
  const int a = axis == 0 ? 1 : 0;                 // first other axis
  const int b = axis == 2 ? 1 : 2;                 // second other axis
  const std::int64_t stride_a = a == 0 ? 1 : nx;   // a is x or y
  const std::int64_t stride_b = b == 1 ? nx : nx * ny;
  // Lines along y or z are strided (for z by nx·ny floats, which maps every sample of a line
  // to the same cache set), so they are processed in blocks of kBlock lines adjacent in x:
  // one pass gathers a block into a line-contiguous buffer reading whole cache lines, the
  // 1-D transforms run there, and one pass scatters the results back. Same arithmetic per
  // line, so the values are identical to line-by-line processing.
  constexpr std::int64_t kBlock = 16;
  const std::int64_t width = axis == 0 ? 1 : std::min<std::int64_t>(kBlock, dims[a]);  // lines per block
  const std::int64_t blocks_a = (dims[a] + width - 1) / width;
  const std::int64_t blocks = blocks_a * dims[b];
  float* data = values->data();
  core::ParallelForChunks(0, blocks, num_threads, [&](std::int64_t lo, std::int64_t hi) {
    const std::size_t len = static_cast<std::size_t>(n);
    std::vector<float> in(axis == 0 ? 0 : len * static_cast<std::size_t>(width)), out(len);
    std::vector<int> v(len);
    std::vector<double> z(len + 1);
    for (std::int64_t block = lo; block < hi; ++block) {
      const std::int64_t ia0 = (block % blocks_a) * width, ib = block / blocks_a;
      const std::int64_t w = std::min(width, dims[a] - ia0);  // lines in this block
      float* base = data + ia0 * stride_a + ib * stride_b;
      if (axis == 0) {  // contiguous line: transform in place via `out`
        DistanceTransform1d(base, n, out.data(), v.data(), z.data());
        std::copy(out.begin(), out.end(), base);
        continue;
      }
      for (int q = 0; q < n; ++q)
        for (std::int64_t j = 0; j < w; ++j)
          in[static_cast<std::size_t>(j) * len + static_cast<std::size_t>(q)] = base[q * stride + j * stride_a];
      for (std::int64_t j = 0; j < w; ++j) {
        float* line = in.data() + static_cast<std::size_t>(j) * len;
        DistanceTransform1d(line, n, out.data(), v.data(), z.data());
        std::copy(out.begin(), out.end(), line);
      }
      for (int q = 0; q < n; ++q)
        for (std::int64_t j = 0; j < w; ++j)
          base[q * stride + j * stride_a] = in[static_cast<std::size_t>(j) * len + static_cast<std::size_t>(q)];
    }
  });
}

}  // namespace internal

std::vector<float> SquaredDistanceToSeeds(const GridIndex& dims, const std::vector<std::uint8_t>& is_seed,
                                          int num_threads) {
  const GridGeometry checked(Eigen::Isometry3d::Identity(), 1.0, dims);  // validates dims and size
  PLIANT_THROW_UNLESS(static_cast<std::int64_t>(is_seed.size()) == checked.num_cells(),
                      "SquaredDistanceToSeeds: mask has " << is_seed.size() << " entries for "
                                                          << checked.num_cells() << " cells");
  std::vector<float> values(is_seed.size());
  for (std::size_t i = 0; i < is_seed.size(); ++i)
    values[i] = is_seed[i] ? 0.0f : std::numeric_limits<float>::infinity();
  for (int axis = 0; axis < 3; ++axis) internal::DistanceTransformAxis(dims, axis, num_threads, &values);
  return values;
}

}  // namespace pliant::grid
