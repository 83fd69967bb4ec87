// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/deform/object_surfaces.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <map>
#include <utility>

#include <pliant/core/error.h>

namespace pliant::deform {
namespace {

using grid::GridIndex;

const std::array<GridIndex, 6>& FaceOffsets() {
  static const std::array<GridIndex, 6> offsets = {GridIndex(1, 0, 0),  GridIndex(-1, 0, 0), GridIndex(0, 1, 0),
                                                   GridIndex(0, -1, 0), GridIndex(0, 0, 1),  GridIndex(0, 0, -1)};
  return offsets;
}

bool InObject(const DeformationVoxel& v, std::uint32_t id) { return v.object_id == id && v.is_material(); }
bool Carvable(const DeformationVoxel& v) { return v.object_id != 0 && v.is_material() && !v.is_rigid(); }

// a ∪ b and a \ b of sorted vectors.
std::vector<std::int64_t> Union(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b) {
  std::vector<std::int64_t> out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}
std::vector<std::int64_t> Difference(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b) {
  std::vector<std::int64_t> out;
  out.reserve(a.size());
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

class ObjectSurfaces::Shared {
 public:
  struct Object {
    std::uint32_t id = 0;
    GridIndex lo, dims;                 // bounding box of its voxels
    std::vector<std::uint8_t> mask;     // its voxels in the box, x fastest
    std::vector<std::int64_t> surface;  // sorted linear indices
    VoxelTopology intact;
  };

  explicit Shared(std::shared_ptr<const grid::VoxelGrid<DeformationVoxel>> env) : env_(std::move(env)) {
    const grid::GridGeometry& g = env_->geometry();
    struct Box {
      GridIndex lo, hi;
      bool soft = false;
    };
    std::map<std::uint32_t, Box> boxes;
    for (std::int64_t i = 0; i < g.num_cells(); ++i) {
      const DeformationVoxel& v = (*env_)[i];
      if (v.object_id == 0 || !v.is_material()) continue;
      const GridIndex c = g.IndexOf(i);
      auto [it, inserted] = boxes.try_emplace(v.object_id, Box{c, c, false});
      it->second.lo = it->second.lo.cwiseMin(c);
      it->second.hi = it->second.hi.cwiseMax(c);
      it->second.soft = it->second.soft || !v.is_rigid();
    }
    for (const auto& [id, box] : boxes) {
      if (!box.soft) continue;
      Object o;
      o.id = id;
      o.lo = box.lo;
      o.dims = box.hi - box.lo + GridIndex::Ones();
      o.mask.assign(static_cast<std::size_t>(o.dims.prod()), 0);
      std::size_t k = 0;
      for (int z = 0; z < o.dims.z(); ++z)
        for (int y = 0; y < o.dims.y(); ++y)
          for (int x = 0; x < o.dims.x(); ++x, ++k) {
            const GridIndex c = o.lo + GridIndex(x, y, z);
            if (!InObject((*env_)[g.LinearIndex(c)], id)) continue;
            o.mask[k] = 1;
            for (const GridIndex& d : FaceOffsets()) {
              const GridIndex n = c + d;
              if (!g.Contains(n) || !InObject((*env_)[g.LinearIndex(n)], id)) {
                o.surface.push_back(g.LinearIndex(c));
                break;
              }
            }
          }
      std::sort(o.surface.begin(), o.surface.end());
      o.intact = ComputeVoxelTopology(o.dims, o.mask, VoxelAdjacency::kFace);
      objects_.push_back(std::move(o));
    }
  }

  const grid::VoxelGrid<DeformationVoxel>& environment() const { return *env_; }
  const std::vector<Object>& objects() const { return objects_; }

 private:
  std::shared_ptr<const grid::VoxelGrid<DeformationVoxel>> env_;
  std::vector<Object> objects_;  // ascending id
};

ObjectSurfaces::ObjectSurfaces(std::shared_ptr<const grid::VoxelGrid<DeformationVoxel>> environment, bool incremental)
    : incremental_(incremental) {
  PLIANT_THROW_UNLESS(environment != nullptr, "ObjectSurfaces: the environment grid is null");
  shared_ = std::make_shared<const Shared>(std::move(environment));
}

const grid::VoxelGrid<DeformationVoxel>& ObjectSurfaces::environment() const { return shared_->environment(); }

int ObjectSurfaces::ObjectIndex(std::uint32_t object_id) const {
  const auto& objects = shared_->objects();
  const auto it = std::lower_bound(objects.begin(), objects.end(), object_id,
                                   [](const Shared::Object& o, std::uint32_t id) { return o.id < id; });
  PLIANT_THROW_UNLESS(
      it != objects.end() && it->id == object_id,
      "ObjectSurfaces: object id " << object_id << " is not a trackable object (none of its voxels is soft)");
  return static_cast<int>(it - objects.begin());
}

const ObjectSurfaces::Carving* ObjectSurfaces::FindCarving(int object) const {
  const auto it = std::lower_bound(carvings_.begin(), carvings_.end(), object,
                                   [](const Carving& c, int o) { return c.object < o; });
  return it != carvings_.end() && it->object == object ? &*it : nullptr;
}

void ObjectSurfaces::Carve(const std::vector<Eigen::Vector3d>& points_W) {
  for (std::size_t i = 0; i < points_W.size(); ++i)
    PLIANT_THROW_UNLESS(points_W[i].allFinite(), "ObjectSurfaces::Carve: point "
                                                     << i << " is not finite: (" << points_W[i].x() << ", "
                                                     << points_W[i].y() << ", " << points_W[i].z() << ")");
  const grid::VoxelGrid<DeformationVoxel>& env = shared_->environment();
  const grid::GridGeometry& g = env.geometry();
  std::vector<std::pair<int, std::int64_t>> hits;  // (object, cell)
  for (const Eigen::Vector3d& p : points_W) {
    const std::optional<GridIndex> cell = g.WorldToIndex(p);
    if (!cell) continue;
    const std::int64_t linear = g.LinearIndex(*cell);
    if (!Carvable(env[linear])) continue;
    hits.emplace_back(ObjectIndex(env[linear].object_id), linear);
  }
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());

  for (std::size_t begin = 0; begin < hits.size();) {
    const int object = hits[begin].first;
    std::size_t end = begin;
    std::vector<std::int64_t> cells;
    for (; end < hits.size() && hits[end].first == object; ++end) cells.push_back(hits[end].second);
    begin = end;

    auto it = std::lower_bound(carvings_.begin(), carvings_.end(), object,
                               [](const Carving& c, int o) { return c.object < o; });
    if (it == carvings_.end() || it->object != object) {
      Carving fresh;
      fresh.object = object;
      fresh.topology = shared_->objects()[static_cast<std::size_t>(object)].intact;
      it = carvings_.insert(it, std::move(fresh));
    }
    Carving& carving = *it;
    const std::vector<std::int64_t> fresh_cells = Difference(cells, carving.removed);
    if (fresh_cells.empty()) continue;
    carving.removed = Union(carving.removed, fresh_cells);
    if (carving.topology) {  // its surface changed: what was known becomes the base of the fast path
      carving.base = *carving.topology;
      carving.pending.clear();
      carving.topology.reset();
    }
    carving.pending = Union(carving.pending, fresh_cells);

    // Newly removed cells stop being surface; their remaining neighbours in the object become surface.
    const std::uint32_t id = shared_->objects()[static_cast<std::size_t>(object)].id;
    std::vector<std::int64_t> exposed;
    for (const std::int64_t linear : fresh_cells) {
      const GridIndex c = g.IndexOf(linear);
      for (const GridIndex& d : FaceOffsets()) {
        const GridIndex n = c + d;
        if (!g.Contains(n)) continue;
        const std::int64_t nl = g.LinearIndex(n);
        if (InObject(env[nl], id) && !std::binary_search(carving.removed.begin(), carving.removed.end(), nl))
          exposed.push_back(nl);
      }
    }
    std::sort(exposed.begin(), exposed.end());
    exposed.erase(std::unique(exposed.begin(), exposed.end()), exposed.end());
    carving.exposed = Union(Difference(carving.exposed, fresh_cells), exposed);
  }
}

void ObjectSurfaces::Carve(const PointBody& probe, const Eigen::Isometry3d& X_WB) {
  PLIANT_THROW_UNLESS(X_WB.matrix().allFinite(), "ObjectSurfaces::Carve: the probe pose X_WB is not finite");
  std::vector<Eigen::Vector3d> points_W(static_cast<std::size_t>(probe.size()));
  for (int i = 0; i < probe.size(); ++i) points_W[static_cast<std::size_t>(i)] = X_WB * probe.point(i);
  Carve(points_W);
}

bool ObjectSurfaces::PendingAreSimple(const Carving& carving) const {
  const Shared::Object& o = shared_->objects()[static_cast<std::size_t>(carving.object)];
  const grid::VoxelGrid<DeformationVoxel>& env = shared_->environment();
  const grid::GridGeometry& g = env.geometry();
  std::vector<std::int64_t> left = carving.pending;  // pending cells not yet removed, sorted
  auto present = [&](const GridIndex& c) {
    if (!g.Contains(c)) return false;
    const std::int64_t linear = g.LinearIndex(c);
    if (!InObject(env[linear], o.id)) return false;
    return !std::binary_search(carving.removed.begin(), carving.removed.end(), linear) ||
           std::binary_search(left.begin(), left.end(), linear);
  };
  // Greedy: remove any pending cell that is simple now, until none is left or none can go.
  for (bool progress = true; progress && !left.empty();) {
    progress = false;
    for (std::size_t k = 0; k < left.size();) {
      const GridIndex c = g.IndexOf(left[k]);
      std::uint32_t neighbourhood = 0;
      for (int i = 0; i < 27; ++i)
        if (i != 13 && present(c + GridIndex(i % 3 - 1, i / 3 % 3 - 1, i / 9 - 1))) neighbourhood |= 1u << i;
      if (IsSimpleVoxel(neighbourhood)) {
        left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
        progress = true;
      } else {
        ++k;
      }
    }
  }
  return left.empty();
}

VoxelTopology ObjectSurfaces::CarvedTopology(const Carving& carving) const {
  if (carving.topology) return *carving.topology;
  if (incremental_ && carving.pending.size() <= kMaxIncrementalCells && PendingAreSimple(carving)) return carving.base;
  const Shared::Object& o = shared_->objects()[static_cast<std::size_t>(carving.object)];
  const grid::GridGeometry& g = shared_->environment().geometry();
  std::vector<std::uint8_t> mask = o.mask;
  for (const std::int64_t linear : carving.removed) {
    const GridIndex local = g.IndexOf(linear) - o.lo;
    mask[static_cast<std::size_t>(local.x() +
                                  o.dims.x() * (local.y() + static_cast<std::int64_t>(o.dims.y()) * local.z()))] = 0;
  }
  return ComputeVoxelTopology(o.dims, mask, VoxelAdjacency::kFace);
}

void ObjectSurfaces::UpdateTopology() {
  for (Carving& carving : carvings_)
    if (!carving.topology) carving.topology = CarvedTopology(carving);
}

bool ObjectSurfaces::Punctured() const {
  for (const Carving& carving : carvings_)
    if (CarvedTopology(carving) != shared_->objects()[static_cast<std::size_t>(carving.object)].intact) return true;
  return false;
}

ObjectPuncture ObjectSurfaces::Report(int object, const Carving* carving) const {
  const Shared::Object& o = shared_->objects()[static_cast<std::size_t>(object)];
  ObjectPuncture r;
  r.object_id = o.id;
  r.intact = o.intact;
  r.carved = carving ? CarvedTopology(*carving) : o.intact;
  r.removed_voxels = carving ? static_cast<int>(carving->removed.size()) : 0;
  return r;
}

std::vector<ObjectPuncture> ObjectSurfaces::CarvedObjects() const {
  std::vector<ObjectPuncture> out;
  for (const Carving& carving : carvings_) out.push_back(Report(carving.object, &carving));
  return out;
}

ObjectPuncture ObjectSurfaces::Object(std::uint32_t object_id) const {
  const int object = ObjectIndex(object_id);
  return Report(object, FindCarving(object));
}

std::vector<std::uint32_t> ObjectSurfaces::object_ids() const {
  std::vector<std::uint32_t> ids;
  for (const Shared::Object& o : shared_->objects()) ids.push_back(o.id);
  return ids;
}

std::vector<std::int64_t> ObjectSurfaces::SurfaceVoxels(std::uint32_t object_id) const {
  const int object = ObjectIndex(object_id);
  const std::vector<std::int64_t>& intact = shared_->objects()[static_cast<std::size_t>(object)].surface;
  const Carving* carving = FindCarving(object);
  if (!carving) return intact;
  return Difference(Union(intact, carving->exposed), carving->removed);
}

std::vector<std::int64_t> ObjectSurfaces::RemovedVoxels(std::uint32_t object_id) const {
  const Carving* carving = FindCarving(ObjectIndex(object_id));
  return carving ? carving->removed : std::vector<std::int64_t>{};
}

}  // namespace pliant::deform
