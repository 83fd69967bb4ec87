// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of convex_region_grid.h.
#include <pliant/sim/convex_region_grid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <pliant/core/error.h>

namespace pliant::sim {

namespace {

constexpr double kSlack = 1e-9;  // metres, as deform::ShapeContains

// "(x, y, z)" for messages.
std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return out.str();
}

void CheckNames(const std::vector<std::string>& names, const char* who) {
  PLIANT_THROW_UNLESS(
      names.size() <= static_cast<std::size_t>(kMaxConvexRegions),
      who << ": " << names.size() << " regions, at most " << kMaxConvexRegions << " fit in a 64-bit mask");
  std::set<std::string> seen;
  for (std::size_t k = 0; k < names.size(); ++k) {
    PLIANT_THROW_UNLESS(!names[k].empty(), who << ": region " << k << " has an empty name");
    PLIANT_THROW_UNLESS(seen.insert(names[k]).second, who << ": region name '" << names[k] << "' is repeated");
  }
}

// The 26-neighbourhood of a cell: calls visit(linear index of the neighbour) for each one
// inside the grid; `forward_only` visits the 13 with a larger linear index (each pair once).
class Neighbours {
 public:
  explicit Neighbours(const grid::GridGeometry& g) : dims_(g.dims()) {}

  template <typename Visit>
  void ForEach(const grid::GridIndex& c, bool forward_only, Visit&& visit) const {
    const std::int64_t nx = dims_.x(), nxy = nx * dims_.y();
    for (int dk = -1; dk <= 1; ++dk) {
      const int k = c.z() + dk;
      if (k < 0 || k >= dims_.z()) continue;
      for (int dj = -1; dj <= 1; ++dj) {
        const int j = c.y() + dj;
        if (j < 0 || j >= dims_.y()) continue;
        for (int di = -1; di <= 1; ++di) {
          const int i = c.x() + di;
          if (i < 0 || i >= dims_.x()) continue;
          const int order = di + 3 * dj + 9 * dk;  // sign of the linear offset
          if (order == 0 || (forward_only && order < 0)) continue;
          visit(i + nx * j + nxy * k);
        }
      }
    }
  }

 private:
  grid::GridIndex dims_;
};

// Union-find with path halving; the root of a set is its smallest element.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::int32_t Find(std::int32_t x) {
    while (parent_[static_cast<std::size_t>(x)] != x) {
      std::int32_t& p = parent_[static_cast<std::size_t>(x)];
      p = parent_[static_cast<std::size_t>(p)];
      x = p;
    }
    return x;
  }
  void Unite(std::int32_t a, std::int32_t b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }

 private:
  std::vector<std::int32_t> parent_;
};

// Merges segments beyond `max_segments` (the rule of the header) and returns, per segment, the
// segment it ends in. `segment` holds each free cell's segment (−1: occupied).
std::vector<std::int32_t> MergeExcessSegments(const grid::GridGeometry& g, const std::vector<std::int32_t>& segment,
                                              const std::vector<std::int32_t>& end, int count, int max_segments) {
  std::vector<std::int32_t> into(static_cast<std::size_t>(count));
  std::iota(into.begin(), into.end(), 0);
  if (count <= max_segments) return into;
  const std::size_t s_count = static_cast<std::size_t>(count);
  std::vector<std::int64_t> size(s_count, 0);
  std::vector<Eigen::Vector3d> maximum(s_count);  // the ascent end of the segment's first cell
  std::vector<bool> seen(s_count, false);
  std::vector<std::map<std::int32_t, std::int64_t>> shared(s_count);  // adjacent cell pairs
  const Neighbours neighbours(g);
  for (std::int64_t a = 0; a < g.num_cells(); ++a) {
    const std::int32_t sa = segment[static_cast<std::size_t>(a)];
    if (sa < 0) continue;
    ++size[static_cast<std::size_t>(sa)];
    if (!seen[static_cast<std::size_t>(sa)]) {
      seen[static_cast<std::size_t>(sa)] = true;
      maximum[static_cast<std::size_t>(sa)] = g.CellCenterInGrid(g.IndexOf(end[static_cast<std::size_t>(a)]));
    }
    neighbours.ForEach(g.IndexOf(a), true, [&](std::int64_t b) {
      const std::int32_t sb = segment[static_cast<std::size_t>(b)];
      if (sb < 0 || sb == sa) return;
      ++shared[static_cast<std::size_t>(sa)][sb];
      ++shared[static_cast<std::size_t>(sb)][sa];
    });
  }
  std::set<std::pair<std::int64_t, std::int32_t>> by_size;
  for (std::int32_t s = 0; s < count; ++s) by_size.emplace(size[static_cast<std::size_t>(s)], s);
  while (static_cast<int>(by_size.size()) > max_segments) {
    const std::int32_t a = by_size.begin()->second;
    by_size.erase(by_size.begin());
    std::map<std::int32_t, std::int64_t>& from = shared[static_cast<std::size_t>(a)];
    std::int32_t b = -1;
    if (!from.empty()) {  // the neighbour sharing the most cell pairs (ties: the lower index)
      std::int64_t best = -1;
      for (const auto& [s, pairs] : from)
        if (pairs > best) best = pairs, b = s;
    } else {  // isolated: the nearest maximum (ties: the lower index)
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [s_size, s] : by_size) {
        const double d = (maximum[static_cast<std::size_t>(s)] - maximum[static_cast<std::size_t>(a)]).squaredNorm();
        if (d < best || (d == best && s < b)) best = d, b = s;
      }
    }
    std::map<std::int32_t, std::int64_t>& to = shared[static_cast<std::size_t>(b)];
    to.erase(a);
    for (const auto& [s, pairs] : from) {
      if (s == b) continue;
      to[s] += pairs;
      std::map<std::int32_t, std::int64_t>& other = shared[static_cast<std::size_t>(s)];
      other.erase(a);
      other[b] += pairs;
    }
    from.clear();
    by_size.erase({size[static_cast<std::size_t>(b)], b});
    size[static_cast<std::size_t>(b)] += size[static_cast<std::size_t>(a)];
    by_size.emplace(size[static_cast<std::size_t>(b)], b);
    into[static_cast<std::size_t>(a)] = b;
  }
  for (std::int32_t s = 0; s < count; ++s) {  // follow merge chains to the surviving segment
    std::int32_t t = s;
    while (into[static_cast<std::size_t>(t)] != t) t = into[static_cast<std::size_t>(t)];
    into[static_cast<std::size_t>(s)] = t;
  }
  return into;
}

}  // namespace

void Validate(const SpatialSegmentParams& params) {
  PLIANT_THROW_UNLESS(std::isfinite(params.threshold) && params.threshold >= 0.0,
                      "SpatialSegmentParams: threshold must be finite and >= 0 (metres), got " << params.threshold);
  PLIANT_THROW_UNLESS(
      params.max_segments >= 1 && params.max_segments <= kMaxConvexRegions,
      "SpatialSegmentParams: max_segments must be in [1, " << kMaxConvexRegions << "], got " << params.max_segments);
}

ConvexRegionGrid::ConvexRegionGrid(grid::VoxelGrid<std::uint64_t> masks, std::vector<std::string> names)
    : masks_(std::move(masks)), names_(std::move(names)) {
  CheckNames(names_, "ConvexRegionGrid");
  const std::uint64_t allowed = names_.size() >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << names_.size()) - 1;
  for (std::int64_t i = 0; i < masks_.num_cells(); ++i)
    PLIANT_THROW_UNLESS((masks_[i] & ~allowed) == 0, "ConvexRegionGrid: cell "
                                                         << Vec(masks_.geometry().IndexOf(i).cast<double>())
                                                         << " has mask 0x" << std::hex << masks_[i] << std::dec
                                                         << ", but only " << names_.size() << " regions are named");
}

ConvexRegionGrid ConvexRegionGrid::FromBoxes(const std::shared_ptr<const grid::SignedDistanceField>& sdf,
                                             const std::vector<ConvexRegionBox>& regions) {
  PLIANT_THROW_UNLESS(sdf != nullptr, "ConvexRegionGrid::FromBoxes: the SDF is null");
  std::vector<std::string> names;
  for (const ConvexRegionBox& r : regions) names.push_back(r.name);
  CheckNames(names, "ConvexRegionGrid::FromBoxes");
  for (const ConvexRegionBox& r : regions) {
    PLIANT_THROW_UNLESS(r.min_W.allFinite() && r.max_W.allFinite(), "ConvexRegionGrid::FromBoxes: region '"
                                                                        << r.name << "' has a non-finite corner: min "
                                                                        << Vec(r.min_W) << ", max " << Vec(r.max_W));
    PLIANT_THROW_UNLESS((r.max_W.array() > r.min_W.array()).all(),
                        "ConvexRegionGrid::FromBoxes: region '" << r.name << "' needs max > min on every axis, got min "
                                                                << Vec(r.min_W) << ", max " << Vec(r.max_W));
  }
  const grid::GridGeometry& g = sdf->geometry();
  const grid::VoxelGrid<float>& d = sdf->distances();
  grid::VoxelGrid<std::uint64_t> masks(g, 0);
  for (std::size_t k = 0; k < regions.size(); ++k) {
    const ConvexRegionBox& r = regions[k];
    // Cells whose centres can lie in the box: its bounds in G, in cell units.
    Eigen::AlignedBox3d box_G;
    const Eigen::AlignedBox3d box_W(r.min_W, r.max_W);
    for (int c = 0; c < 8; ++c)
      box_G.extend(g.X_GW() * box_W.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)) / g.resolution());
    grid::GridIndex lo, hi;
    for (int a = 0; a < 3; ++a) {
      const double n = g.dims()[a];
      lo[a] = static_cast<int>(std::clamp(std::floor(box_G.min()[a] - 0.5), 0.0, n));
      hi[a] = static_cast<int>(std::clamp(std::ceil(box_G.max()[a]), -1.0, n - 1.0));
    }
    std::int64_t labelled = 0;
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const grid::GridIndex cell(x, y, z);
          const Eigen::Vector3d c = g.CellCenter(cell);
          if ((c.array() < r.min_W.array() - kSlack).any() || (c.array() > r.max_W.array() + kSlack).any()) continue;
          const std::int64_t i = g.LinearIndex(cell);
          if (!(d[i] >= 0.0f)) continue;  // occupied: no region
          masks[i] |= std::uint64_t{1} << k;
          ++labelled;
        }
    PLIANT_THROW_UNLESS(labelled > 0, "ConvexRegionGrid::FromBoxes: region '"
                                          << r.name << "' (min " << Vec(r.min_W) << ", max " << Vec(r.max_W)
                                          << ") contains no free cell centre of the grid");
  }
  return ConvexRegionGrid(std::move(masks), std::move(names));
}

ConvexRegionGrid ConvexRegionGrid::FromSpatialSegments(const std::shared_ptr<const grid::SignedDistanceField>& sdf,
                                                       const SpatialSegmentParams& params) {
  PLIANT_THROW_UNLESS(sdf != nullptr, "ConvexRegionGrid::FromSpatialSegments: the SDF is null");
  Validate(params);
  const grid::GridGeometry& g = sdf->geometry();
  const grid::VoxelGrid<float>& d = sdf->distances();
  const std::int64_t n = g.num_cells();
  const std::size_t un = static_cast<std::size_t>(n);
  const auto is_free = [&](std::int64_t i) { return d[i] >= 0.0f; };
  const Neighbours neighbours(g);

  // 1. The steepest strictly-uphill neighbour of every free cell (ties: the lower index), −1 if none.
  std::vector<std::int32_t> up(un, -1);
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_free(i)) continue;
    float best = d[i];
    neighbours.ForEach(g.IndexOf(i), false, [&](std::int64_t j) {
      if (d[j] > best) {  // neighbours come in increasing index: the first of equal ones wins
        best = d[j];
        up[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(j);
      }
    });
  }

  // 2. Plateaus: the equal-valued component of every cell without an uphill neighbour. With an
  //    exit (a cell that has one), every cell of it drains along a shortest path in the plateau
  //    to the nearest exit; without, the plateau is one maximum.
  std::vector<std::int32_t> maximum(un, -1);  // maximum id of the cells of a maximum plateau
  std::vector<std::uint8_t> visited(un, 0);
  std::int32_t num_maxima = 0;
  std::vector<std::int64_t> plateau;
  std::deque<std::int64_t> queue;
  for (std::int64_t t = 0; t < n; ++t) {
    if (!is_free(t) || up[static_cast<std::size_t>(t)] >= 0 || visited[static_cast<std::size_t>(t)]) continue;
    plateau.assign(1, t);
    visited[static_cast<std::size_t>(t)] = 1;
    for (std::size_t q = 0; q < plateau.size(); ++q)
      neighbours.ForEach(g.IndexOf(plateau[q]), false, [&](std::int64_t j) {
        if (visited[static_cast<std::size_t>(j)] || d[j] != d[t]) return;
        visited[static_cast<std::size_t>(j)] = 1;
        plateau.push_back(j);
      });
    queue.clear();
    for (const std::int64_t c : plateau)
      if (up[static_cast<std::size_t>(c)] >= 0) queue.push_back(c);
    if (queue.empty()) {
      for (const std::int64_t c : plateau) maximum[static_cast<std::size_t>(c)] = num_maxima;
      ++num_maxima;
      continue;
    }
    // Breadth-first from the exits; `visited` = 2 marks a cell that already drains.
    for (const std::int64_t c : queue) visited[static_cast<std::size_t>(c)] = 2;
    while (!queue.empty()) {
      const std::int64_t c = queue.front();
      queue.pop_front();
      neighbours.ForEach(g.IndexOf(c), false, [&](std::int64_t j) {
        if (visited[static_cast<std::size_t>(j)] != 1 || d[j] != d[t]) return;
        visited[static_cast<std::size_t>(j)] = 2;
        up[static_cast<std::size_t>(j)] = static_cast<std::int32_t>(c);
        queue.push_back(j);
      });
    }
  }

  // 3. Where each ascent ends (a cell of a maximum plateau), with path compression.
  std::vector<std::int32_t> end(un, -1);
  std::vector<std::int64_t> path;
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_free(i) || end[static_cast<std::size_t>(i)] >= 0) continue;
    path.clear();
    std::int64_t c = i;
    while (end[static_cast<std::size_t>(c)] < 0 && up[static_cast<std::size_t>(c)] >= 0) {
      path.push_back(c);
      c = up[static_cast<std::size_t>(c)];
    }
    PLIANT_ASSERT(end[static_cast<std::size_t>(c)] >= 0 || maximum[static_cast<std::size_t>(c)] >= 0);
    const std::int32_t e =
        end[static_cast<std::size_t>(c)] >= 0 ? end[static_cast<std::size_t>(c)] : static_cast<std::int32_t>(c);
    end[static_cast<std::size_t>(c)] = e;
    for (const std::int64_t p : path) end[static_cast<std::size_t>(p)] = e;
  }

  // 4. Adjacent cells whose ascents end within the threshold join their maxima.
  DisjointSets groups(static_cast<std::size_t>(num_maxima));
  const double threshold_cells_sq = std::pow(params.threshold / g.resolution() + 1e-9, 2);
  for (std::int64_t a = 0; a < n; ++a) {
    if (!is_free(a)) continue;
    const std::int32_t ea = end[static_cast<std::size_t>(a)];
    const std::int32_t ma = maximum[static_cast<std::size_t>(ea)];
    neighbours.ForEach(g.IndexOf(a), true, [&](std::int64_t b) {
      if (!is_free(b)) return;
      const std::int32_t eb = end[static_cast<std::size_t>(b)];
      const std::int32_t mb = maximum[static_cast<std::size_t>(eb)];
      if (ma == mb || groups.Find(ma) == groups.Find(mb)) return;
      if ((g.IndexOf(ea) - g.IndexOf(eb)).cast<double>().squaredNorm() <= threshold_cells_sq) groups.Unite(ma, mb);
    });
  }

  // 5. Segments numbered by their first cell, merged down to max_segments, numbered again.
  std::vector<std::int32_t> segment(un, -1);
  std::vector<std::int32_t> number(static_cast<std::size_t>(num_maxima), -1);
  std::int32_t count = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_free(i)) continue;
    std::int32_t& s = number[static_cast<std::size_t>(
        groups.Find(maximum[static_cast<std::size_t>(end[static_cast<std::size_t>(i)])]))];
    if (s < 0) s = count++;
    segment[static_cast<std::size_t>(i)] = s;
  }
  const std::vector<std::int32_t> into = MergeExcessSegments(g, segment, end, count, params.max_segments);
  std::vector<std::int32_t> final_number(static_cast<std::size_t>(count), -1);
  std::int32_t kept = 0;
  grid::VoxelGrid<std::uint64_t> masks(g, 0);
  for (std::int64_t i = 0; i < n; ++i) {
    if (segment[static_cast<std::size_t>(i)] < 0) continue;
    std::int32_t& s =
        final_number[static_cast<std::size_t>(into[static_cast<std::size_t>(segment[static_cast<std::size_t>(i)])])];
    if (s < 0) s = kept++;
    masks[i] = std::uint64_t{1} << s;
  }
  std::vector<std::string> names;
  for (std::int32_t s = 0; s < kept; ++s) names.push_back("segment_" + std::to_string(s));
  return ConvexRegionGrid(std::move(masks), std::move(names));
}

}  // namespace pliant::sim
