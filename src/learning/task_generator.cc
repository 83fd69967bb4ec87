// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of task_generator.h.
#include <pliant/learning/task_generator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>

#include <pliant/core/error.h>
#include <pliant/grid/distance_transform.h>

namespace pliant::learning {
namespace {

using Environment = grid::VoxelGrid<deform::DeformationVoxel>;  // this file's grids

constexpr std::int32_t kLeavesGrid = -1;
constexpr double kFullTurn = 2.0 * 3.14159265358979323846;  // radians

const Environment& CheckedEnvironment(const std::shared_ptr<const Environment>& environment) {
  PLIANT_THROW_UNLESS(environment != nullptr, "TaskGenerator: environment must not be null");
  return *environment;
}

grid::SignedDistanceField MaterialSdf(const Environment& environment, int num_threads) {
  grid::SdfParams sdf_params;
  sdf_params.num_threads = num_threads;
  return grid::BuildSignedDistanceField(
      environment, [](const deform::DeformationVoxel& v) { return v.is_material(); }, sdf_params);
}

// Distance (metres, between cell centres) from every cell to the nearest cell of each object.
std::map<std::uint32_t, std::vector<float>> ObjectDistances(const Environment& environment, int num_threads) {
  std::set<std::uint32_t> ids;
  for (const deform::DeformationVoxel& v : environment.values())
    if (v.is_material() && v.object_id != 0) ids.insert(v.object_id);
  const grid::GridGeometry& g = environment.geometry();
  std::map<std::uint32_t, std::vector<float>> out;
  for (std::uint32_t id : ids) {
    std::vector<std::uint8_t> seeds(environment.values().size());
    for (std::size_t c = 0; c < seeds.size(); ++c) {
      const deform::DeformationVoxel& v = environment.values()[c];
      seeds[c] = (v.is_material() && v.object_id == id) ? 1 : 0;
    }
    std::vector<float> d = grid::SquaredDistanceToSeeds(g.dims(), seeds, num_threads);
    for (float& x : d) x = static_cast<float>(std::sqrt(static_cast<double>(x)) * g.resolution());
    out.emplace(id, std::move(d));
  }
  return out;
}

// One step of discrete steepest ascent from each cell: the neighbour (of 26) with the largest
// rise per unit length, strictly rising; the cell itself at a local maximum; kLeavesGrid when a
// face neighbour outside the grid — the field extrapolated linearly past the border — rises
// most. Ties go to the first candidate in a fixed order, so the map is deterministic.
std::vector<std::int32_t> AscentSteps(const grid::VoxelGrid<float>& field) {
  const grid::GridGeometry& g = field.geometry();
  const grid::GridIndex dims = g.dims();
  std::vector<std::array<int, 3>> offsets;
  std::vector<double> inverse_length;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        offsets.push_back({dx, dy, dz});
        inverse_length.push_back(1.0 / std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz)));
      }
  std::vector<std::int32_t> next(static_cast<std::size_t>(g.num_cells()));
  for (std::int64_t c = 0; c < g.num_cells(); ++c) {
    const grid::GridIndex i = g.IndexOf(c);
    const double v = field[c];
    double best_rise = 0.0;
    std::int32_t best = static_cast<std::int32_t>(c);
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      const grid::GridIndex n = i + grid::GridIndex(offsets[k][0], offsets[k][1], offsets[k][2]);
      if (!g.Contains(n)) continue;
      const double rise = (field[g.LinearIndex(n)] - v) * inverse_length[k];
      if (rise > best_rise) {
        best_rise = rise;
        best = static_cast<std::int32_t>(g.LinearIndex(n));
      }
    }
    for (int axis = 0; axis < 3; ++axis) {
      if (dims[axis] < 2) continue;  // no inner neighbour to extrapolate from
      for (int side : {-1, 1}) {
        if (i[axis] != (side < 0 ? 0 : dims[axis] - 1)) continue;
        grid::GridIndex inner = i;
        inner[axis] -= side;
        const double rise = v - field[g.LinearIndex(inner)];  // the value one cell outside minus v
        if (rise > best_rise) {
          best_rise = rise;
          best = kLeavesGrid;
        }
      }
    }
    next[static_cast<std::size_t>(c)] = best;
  }
  return next;
}

// Follows the ascent steps to their ends (strictly rising, so no cycles), memoised.
std::vector<std::int32_t> WatershedMap(const grid::VoxelGrid<float>& field) {
  const std::vector<std::int32_t> next = AscentSteps(field);
  constexpr std::int32_t kUnknown = std::numeric_limits<std::int32_t>::min();
  std::vector<std::int32_t> end(next.size(), kUnknown);
  std::vector<std::int32_t> path;
  for (std::size_t start = 0; start < next.size(); ++start) {
    path.clear();
    auto c = static_cast<std::int32_t>(start);
    std::int32_t result = kUnknown;
    while (true) {
      if (end[static_cast<std::size_t>(c)] != kUnknown) {
        result = end[static_cast<std::size_t>(c)];
        break;
      }
      path.push_back(c);
      const std::int32_t n = next[static_cast<std::size_t>(c)];
      if (n == kLeavesGrid || n == c) {
        result = n;
        break;
      }
      c = n;
    }
    for (std::int32_t p : path) end[static_cast<std::size_t>(p)] = result;
  }
  return end;
}

}  // namespace

const char* ToString(TaskGenerationStatus status) {
  switch (status) {
    case TaskGenerationStatus::kOk:
      return "ok";
    case TaskGenerationStatus::kNoEdgePoints:
      return "no-edge-points";
    case TaskGenerationStatus::kNoTargetPoints:
      return "no-target-points";
    case TaskGenerationStatus::kUnknownObject:
      return "unknown-object";
  }
  return "?";
}

void TaskGeneratorParams::Validate() const {
  PLIANT_THROW_UNLESS(std::isfinite(min_target_distance) && min_target_distance >= 0.0,
                      "TaskGeneratorParams: min_target_distance must be finite and >= 0, got " << min_target_distance);
  PLIANT_THROW_UNLESS(
      std::isfinite(max_target_distance) && max_target_distance > 0.0 && max_target_distance >= min_target_distance,
      "TaskGeneratorParams: max_target_distance must be finite, > 0 and >= min_target_distance ("
          << min_target_distance << "), got " << max_target_distance);
  PLIANT_THROW_UNLESS(std::isfinite(min_clearance) && min_clearance >= 0.0,
                      "TaskGeneratorParams: min_clearance must be finite and >= 0, got " << min_clearance);
  PLIANT_THROW_UNLESS(!std::isnan(max_edge_distance) && max_edge_distance > 0.0,
                      "TaskGeneratorParams: max_edge_distance must be > 0 (or inf), got " << max_edge_distance);
  PLIANT_THROW_UNLESS(std::isfinite(tie_tolerance) && tie_tolerance >= 0.0,
                      "TaskGeneratorParams: tie_tolerance must be finite and >= 0, got " << tie_tolerance);
  PLIANT_THROW_UNLESS(max_target_checks >= 1,
                      "TaskGeneratorParams: max_target_checks must be >= 1, got " << max_target_checks);
}

TaskGenerator::TaskGenerator(std::shared_ptr<const Environment> environment, TaskGeneratorParams params)
    : environment_(std::move(environment)),
      params_((params.Validate(), params)),
      object_distances_(ObjectDistances(CheckedEnvironment(environment_), params_.num_threads)),
      sdf_(MaterialSdf(*environment_, params_.num_threads)),
      watershed_(WatershedMap(sdf_.distances())) {}

std::vector<std::int64_t> TaskGenerator::EdgeCells(std::uint32_t i, std::uint32_t j) const {
  const std::vector<float>& di = object_distances_.at(i);
  const std::vector<float>& dj = object_distances_.at(j);
  const double bisector = environment_->geometry().resolution() * (1.0 + 1e-6);
  const auto n = static_cast<std::int64_t>(di.size());
  const auto on_bisector = [&](std::int64_t c) {
    const auto k = static_cast<std::size_t>(c);
    return !(*environment_)[c].is_material() && std::abs(double{di[k]} - double{dj[k]}) <= bisector;
  };
  double closest = std::numeric_limits<double>::infinity();
  for (std::int64_t c = 0; c < n; ++c)
    if (on_bisector(c))
      closest = std::min(closest, double{std::min(di[static_cast<std::size_t>(c)], dj[static_cast<std::size_t>(c)])});
  std::vector<std::int64_t> cells;
  if (!(closest <= params_.max_edge_distance)) return cells;
  for (std::int64_t c = 0; c < n; ++c) {
    const auto k = static_cast<std::size_t>(c);
    if (on_bisector(c) && double{std::min(di[k], dj[k])} <= closest + params_.tie_tolerance) cells.push_back(c);
  }
  return cells;
}

std::vector<Eigen::Vector3d> TaskGenerator::EdgePoints(const ObjectPair& pair) const {
  std::vector<Eigen::Vector3d> points;
  if (!HasObject(pair.first()) || !HasObject(pair.second())) return points;
  const grid::GridGeometry& g = environment_->geometry();
  for (std::int64_t c : EdgeCells(pair.first(), pair.second())) points.push_back(g.CellCenter(g.IndexOf(c)));
  return points;
}

std::vector<ObjectPair> TaskGenerator::PairsWithEdgePoints() const {
  std::vector<ObjectPair> pairs;
  for (auto i = object_distances_.begin(); i != object_distances_.end(); ++i)
    for (auto j = std::next(i); j != object_distances_.end(); ++j)
      if (!EdgeCells(i->first, j->first).empty()) pairs.emplace_back(i->first, j->first);
  return pairs;
}

std::optional<Eigen::Vector3d> TaskGenerator::WatershedMaximum(const grid::GridIndex& cell) const {
  const grid::GridGeometry& g = environment_->geometry();
  PLIANT_THROW_UNLESS(g.Contains(cell),
                      "TaskGenerator::WatershedMaximum: cell (" << cell.transpose() << ") is outside the grid");
  const std::int32_t end = watershed_[static_cast<std::size_t>(g.LinearIndex(cell))];
  if (end == kLeavesGrid) return std::nullopt;
  return g.CellCenter(g.IndexOf(end));
}

bool TaskGenerator::IsTargetCandidate(const ObjectPair& pair, const Eigen::Vector3d& p_W) const {
  if (!HasObject(pair.first()) || !HasObject(pair.second())) return false;
  const grid::GridGeometry& g = environment_->geometry();
  const std::optional<grid::GridIndex> cell = g.WorldToIndex(p_W);
  if (!cell) return false;
  const std::int64_t c = g.LinearIndex(*cell);
  const auto k = static_cast<std::size_t>(c);
  // The field is stored in floats: allow their rounding (far below a cell) in the comparison.
  const double slack = 1e-6 * g.resolution();
  if (sdf_.distances()[c] < params_.min_clearance - slack || watershed_[k] == kLeavesGrid) return false;
  if (!params_.nearest_pair_only) return true;
  // Equal distances are exact (both are √n · resolution), so ties at a crossing of gaps pass.
  const float farther = std::max(object_distances_.at(pair.first())[k], object_distances_.at(pair.second())[k]);
  for (const auto& [id, distance] : object_distances_)
    if (id != pair.first() && id != pair.second() && distance[k] < farther) return false;
  return true;
}

std::vector<std::uint32_t> TaskGenerator::object_ids() const {
  std::vector<std::uint32_t> ids;
  for (const auto& entry : object_distances_) ids.push_back(entry.first);
  return ids;
}

TaskGenerationResult TaskGenerator::Generate(const ObjectPair& pair, core::Rng& rng) const {
  TaskGenerationResult result{TaskGenerationStatus::kUnknownObject,
                              DemonstrationTask{pair, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}, 0, 0};
  if (!HasObject(pair.first()) || !HasObject(pair.second())) return result;
  const std::vector<std::int64_t> edges = EdgeCells(pair.first(), pair.second());
  result.num_edge_points = static_cast<int>(edges.size());
  if (edges.empty()) {
    result.status = TaskGenerationStatus::kNoEdgePoints;
    return result;
  }
  const grid::GridGeometry& g = environment_->geometry();
  const std::int64_t pick = rng.UniformInt(0, static_cast<std::int64_t>(edges.size()) - 1);
  result.task.edge_point = g.CellCenter(g.IndexOf(edges[static_cast<std::size_t>(pick)]));
  // Uniform in the shell: uniform direction (cos θ and φ uniform) and r³ uniform in [d_min³, d_max³].
  const double r0 = std::pow(params_.min_target_distance, 3.0), r1 = std::pow(params_.max_target_distance, 3.0);
  result.status = TaskGenerationStatus::kNoTargetPoints;
  while (result.target_checks < params_.max_target_checks) {
    ++result.target_checks;
    const double cos_theta = rng.Uniform(-1.0, 1.0), phi = rng.Uniform(0.0, kFullTurn);
    const double r = std::cbrt(r0 + rng.Uniform(0.0, 1.0) * (r1 - r0));
    const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
    const Eigen::Vector3d candidate =
        result.task.edge_point + r * Eigen::Vector3d(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
    if (IsTargetCandidate(pair, candidate)) {
      result.task.target = candidate;
      result.status = TaskGenerationStatus::kOk;
      break;
    }
  }
  return result;
}

ProbeTaskParams WithTarget(const ProbeTaskParams& params, const Eigen::Vector3d& target) {
  ProbeTaskParams out = params;
  out.target = target;
  out.Validate();
  return out;
}

}  // namespace pliant::learning
