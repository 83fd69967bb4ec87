// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/deform/voxel_topology.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdlib>

#include <pliant/core/error.h>

namespace pliant::deform {
namespace {

// The set copied into a box with two background layers on every side: object cells and the inner
// background layer then have all 26 neighbours inside the box, so no loop needs a bounds check.
constexpr int kPad = 2;

struct PaddedVolume {
  int nx = 0, ny = 0, nz = 0;
  std::vector<std::uint8_t> cells;  // 0 or 1

  std::ptrdiff_t Linear(int x, int y, int z) const {
    return x + static_cast<std::ptrdiff_t>(nx) * (y + static_cast<std::ptrdiff_t>(ny) * z);
  }
  std::ptrdiff_t size() const { return static_cast<std::ptrdiff_t>(cells.size()); }
};

void CheckInput(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occupied, const char* caller) {
  PLIANT_THROW_UNLESS((dims.array() >= 1).all(), caller << ": dimensions must be >= 1, got (" << dims.x() << ", "
                                                        << dims.y() << ", " << dims.z() << ")");
  const long long cells = static_cast<long long>(dims.x()) * dims.y() * dims.z();
  PLIANT_THROW_UNLESS(static_cast<long long>(occupied.size()) == cells,
                      caller << ": occupancy has " << occupied.size() << " values, the box has " << cells << " cells");
}

PaddedVolume Pad(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occupied) {
  PaddedVolume v;
  v.nx = dims.x() + 2 * kPad;
  v.ny = dims.y() + 2 * kPad;
  v.nz = dims.z() + 2 * kPad;
  v.cells.assign(static_cast<std::size_t>(v.nx) * v.ny * v.nz, 0);
  std::size_t in = 0;
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y)
      for (int x = 0; x < dims.x(); ++x) v.cells[v.Linear(x + kPad, y + kPad, z + kPad)] = occupied[in++] != 0;
  return v;
}

// Linear offsets of the 6 or 26 neighbours.
std::vector<std::ptrdiff_t> NeighbourOffsets(const PaddedVolume& v, bool faces_only) {
  std::vector<std::ptrdiff_t> offsets;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int order = (dx != 0) + (dy != 0) + (dz != 0);
        if (order == 0 || (faces_only && order > 1)) continue;
        offsets.push_back(dx + static_cast<std::ptrdiff_t>(v.nx) * (dy + static_cast<std::ptrdiff_t>(v.ny) * dz));
      }
  return offsets;
}

// Connected pieces of the cells equal to `value`, ignoring cells already marked in `seen`.
int CountComponents(const PaddedVolume& v, std::uint8_t value, const std::vector<std::ptrdiff_t>& offsets,
                    std::vector<std::uint8_t>& seen) {
  int count = 0;
  std::vector<std::ptrdiff_t> queue;
  for (std::ptrdiff_t seed = 0; seed < v.size(); ++seed) {
    if (seen[seed] || v.cells[seed] != value) continue;
    ++count;
    seen[seed] = 1;
    queue.assign(1, seed);
    for (std::size_t head = 0; head < queue.size(); ++head)
      for (const std::ptrdiff_t offset : offsets) {
        const std::ptrdiff_t next = queue[head] + offset;
        if (seen[next] || v.cells[next] != value) continue;
        seen[next] = 1;
        queue.push_back(next);
      }
  }
  return count;
}

int CountObjectPieces(const PaddedVolume& v, bool faces_only) {
  std::vector<std::uint8_t> seen(v.cells.size(), 0);
  return CountComponents(v, 1, NeighbourOffsets(v, faces_only), seen);
}

// Background pieces that do not reach the outside of the box. The outermost layer is marked seen
// (its neighbours leave the box), the next one is the seed of the outside piece.
int CountVoids(const PaddedVolume& v, bool faces_only) {
  std::vector<std::uint8_t> seen(v.cells.size(), 0);
  std::vector<std::ptrdiff_t> outside;
  for (int z = 0; z < v.nz; ++z)
    for (int y = 0; y < v.ny; ++y)
      for (int x = 0; x < v.nx; ++x) {
        const int layer = std::min({x, y, z, v.nx - 1 - x, v.ny - 1 - y, v.nz - 1 - z});
        if (layer == 0) seen[v.Linear(x, y, z)] = 1;
        if (layer == 1) outside.push_back(v.Linear(x, y, z));
      }
  const std::vector<std::ptrdiff_t> offsets = NeighbourOffsets(v, faces_only);
  for (const std::ptrdiff_t cell : outside) seen[cell] = 1;
  for (std::size_t head = 0; head < outside.size(); ++head)
    for (const std::ptrdiff_t offset : offsets) {
      const std::ptrdiff_t next = outside[head] + offset;
      if (seen[next] || v.cells[next] != 0) continue;
      seen[next] = 1;
      outside.push_back(next);
    }
  return CountComponents(v, 0, offsets, seen);
}

// χ of the complex of a 6-connected object: voxels, face-adjacent pairs, 2×2 squares, 2×2×2 blocks.
long long EulerFaceAdjacency(const PaddedVolume& v) {
  const std::ptrdiff_t dx = 1, dy = v.nx, dz = static_cast<std::ptrdiff_t>(v.nx) * v.ny;
  const std::uint8_t* c = v.cells.data();
  long long vertices = 0, edges = 0, squares = 0, cubes = 0;
  // Pairs, squares and blocks are counted at their lowest cell; the last layers are background.
  for (int z = 0; z + 1 < v.nz; ++z)
    for (int y = 0; y + 1 < v.ny; ++y)
      for (int x = 0; x + 1 < v.nx; ++x) {
        const std::ptrdiff_t p = v.Linear(x, y, z);
        if (!c[p]) continue;
        ++vertices;
        const bool ox = c[p + dx], oy = c[p + dy], oz = c[p + dz];
        edges += ox + oy + oz;
        const bool sxy = ox && oy && c[p + dx + dy];
        const bool sxz = ox && oz && c[p + dx + dz];
        const bool syz = oy && oz && c[p + dy + dz];
        squares += sxy + sxz + syz;
        cubes += sxy && sxz && syz && c[p + dx + dy + dz];
      }
  return vertices - edges + squares - cubes;
}

// χ of the union of closed unit cubes: lattice vertices, edges and faces touched by an object cube.
// A lattice point (x, y, z) is the lowest corner of cell (x, y, z).
long long EulerVertexAdjacency(const PaddedVolume& v) {
  const std::ptrdiff_t dx = 1, dy = v.nx, dz = static_cast<std::ptrdiff_t>(v.nx) * v.ny;
  const std::uint8_t* c = v.cells.data();
  long long vertices = 0, edges = 0, faces = 0, cubes = 0;
  for (int z = 1; z < v.nz; ++z)
    for (int y = 1; y < v.ny; ++y)
      for (int x = 1; x < v.nx; ++x) {
        const std::ptrdiff_t p = v.Linear(x, y, z);
        cubes += c[p];
        // The cells with lower corners p, p−x, p−y, ... touch the lattice point p.
        const bool a = c[p], bx = c[p - dx], by = c[p - dy], bz = c[p - dz];
        const bool bxy = c[p - dx - dy], bxz = c[p - dx - dz], byz = c[p - dy - dz], bxyz = c[p - dx - dy - dz];
        vertices += a || bx || by || bz || bxy || bxz || byz || bxyz;
        // Edges from p towards +x, +y, +z, each touched by the four cells around it.
        edges += a || by || bz || byz;
        edges += a || bx || bz || bxz;
        edges += a || bx || by || bxy;
        // Faces at p normal to x, y, z, each shared by two cells.
        faces += a || bx;
        faces += a || by;
        faces += a || bz;
      }
  return vertices - edges + faces - cubes;
}

}  // namespace

VoxelTopology ComputeVoxelTopology(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occupied,
                                   VoxelAdjacency adjacency) {
  CheckInput(dims, occupied, "ComputeVoxelTopology");
  const PaddedVolume v = Pad(dims, occupied);
  const bool object_faces = adjacency == VoxelAdjacency::kFace;
  VoxelTopology t;
  t.components = CountObjectPieces(v, object_faces);
  t.voids = CountVoids(v, !object_faces);
  const long long chi = object_faces ? EulerFaceAdjacency(v) : EulerVertexAdjacency(v);
  t.holes = static_cast<int>(t.components + t.voids - chi);
  return t;
}

namespace {

// Neighbour bit masks inside the 3×3×3 cube, for 6- and 26-adjacency.
struct CubeAdjacency {
  std::array<std::uint32_t, 27> face{}, any{};
  CubeAdjacency() {
    for (int i = 0; i < 27; ++i)
      for (int j = 0; j < 27; ++j) {
        const int dx = std::abs(i % 3 - j % 3), dy = std::abs(i / 3 % 3 - j / 3 % 3), dz = std::abs(i / 9 - j / 9);
        if (i == j || dx > 1 || dy > 1 || dz > 1) continue;
        any[i] |= 1u << j;
        if (dx + dy + dz == 1) face[i] |= 1u << j;
      }
  }
};

// Connected pieces of `set` (a subset of the cube), each counted only if it meets `seeds`.
int CubeComponents(std::uint32_t set, const std::array<std::uint32_t, 27>& adjacency, std::uint32_t seeds) {
  int count = 0;
  while (set & seeds) {
    std::uint32_t piece = 1u << __builtin_ctz(set & seeds), frontier = piece;
    while (frontier) {
      const int i = __builtin_ctz(frontier);
      frontier &= frontier - 1;
      const std::uint32_t grow = adjacency[i] & set & ~piece;
      piece |= grow;
      frontier |= grow;
    }
    set &= ~piece;
    ++count;
  }
  return count;
}

}  // namespace

bool IsSimpleVoxel(std::uint32_t neighbourhood) {
  static const CubeAdjacency adjacency;
  constexpr std::uint32_t kCube = (1u << 27) - 1, kCentre = 1u << 13;
  constexpr std::uint32_t kFaces = 1u << 4 | 1u << 10 | 1u << 12 | 1u << 14 | 1u << 16 | 1u << 22;
  constexpr std::uint32_t kCorners = 1u << 0 | 1u << 2 | 1u << 6 | 1u << 8 | 1u << 18 | 1u << 20 | 1u << 24 | 1u << 26;
  const std::uint32_t object = neighbourhood & kCube & ~kCentre;
  const std::uint32_t background = ~neighbourhood & kCube & ~kCentre;
  // T6(x, X): 6-pieces of the object in the 18-neighbourhood that touch a face neighbour.
  if (CubeComponents(object & ~kCorners, adjacency.face, kFaces) != 1) return false;
  // T26(x, X̄): 26-pieces of the background in the 26-neighbourhood.
  return CubeComponents(background, adjacency.any, background) == 1;
}

bool IsWellComposed(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occupied) {
  CheckInput(dims, occupied, "IsWellComposed");
  const PaddedVolume v = Pad(dims, occupied);
  const std::ptrdiff_t dx = 1, dy = v.nx, dz = static_cast<std::ptrdiff_t>(v.nx) * v.ny;
  const std::array<std::ptrdiff_t, 8> corner = {0, dx, dy, dx + dy, dz, dx + dz, dy + dz, dx + dy + dz};
  const std::uint8_t* c = v.cells.data();
  for (int z = 0; z + 1 < v.nz; ++z)
    for (int y = 0; y + 1 < v.ny; ++y)
      for (int x = 0; x + 1 < v.nx; ++x) {
        const std::ptrdiff_t p = v.Linear(x, y, z);
        unsigned mask = 0;
        for (int i = 0; i < 8; ++i) mask |= static_cast<unsigned>(c[p + corner[i]]) << i;
        if (mask == 0 || mask == 0xFF) continue;
        // Diagonal squares on the block's three lower faces (corners 0,1,2,3 / 0,1,4,5 / 0,2,4,6).
        for (const std::array<int, 4>& s :
             {std::array<int, 4>{0, 1, 2, 3}, std::array<int, 4>{0, 1, 4, 5}, std::array<int, 4>{0, 2, 4, 6}}) {
          const bool a = mask >> s[0] & 1u, b = mask >> s[1] & 1u, cc = mask >> s[2] & 1u, d = mask >> s[3] & 1u;
          if (a == d && b == cc && a != b) return false;
        }
        // Two opposite corners alone of their kind (i and i^7 differ in all three bits).
        for (int i = 0; i < 4; ++i) {
          const unsigned pair = (1u << i) | (1u << (i ^ 7));
          if (mask == pair || mask == (0xFFu & ~pair)) return false;
        }
      }
  return true;
}

VoxelTopology ComputeVoxelTopologyChenRong(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occupied) {
  PLIANT_THROW_UNLESS(IsWellComposed(dims, occupied),
                      "ComputeVoxelTopologyChenRong: the set is not well-composed (two cells meet only along an "
                      "edge or at a corner), so its surface is not a 2-manifold and the Chen-Rong formula does not "
                      "apply; use ComputeVoxelTopology");
  const PaddedVolume v = Pad(dims, occupied);
  const std::ptrdiff_t dx = 1, dy = v.nx, dz = static_cast<std::ptrdiff_t>(v.nx) * v.ny;
  const std::uint8_t* c = v.cells.data();
  // Lattice point p = lowest corner of cell p; its eight cells are p − {0,1}^3.
  auto mixed8 = [&](std::ptrdiff_t p) {
    const int n = c[p] + c[p - dx] + c[p - dy] + c[p - dz] + c[p - dx - dy] + c[p - dx - dz] + c[p - dy - dz] +
                  c[p - dx - dy - dz];
    return n != 0 && n != 8;
  };
  // The edge from p to p + d (d one of dx, dy, dz) runs along cell p's edge; e1, e2 are the other two axes.
  auto mixed4 = [&](std::ptrdiff_t p, std::ptrdiff_t e1, std::ptrdiff_t e2) {
    const int n = c[p] + c[p - e1] + c[p - e2] + c[p - e1 - e2];
    return n != 0 && n != 4;
  };
  std::vector<std::int32_t> parent(v.cells.size(), -1);  // union-find over surface vertices
  auto find = [&](std::int32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::vector<std::uint8_t> degree(v.cells.size(), 0);
  for (int z = 1; z < v.nz; ++z)
    for (int y = 1; y < v.ny; ++y)
      for (int x = 1; x < v.nx; ++x) {
        const std::ptrdiff_t p = v.Linear(x, y, z);
        if (mixed8(p)) parent[p] = static_cast<std::int32_t>(p);
      }
  for (int z = 1; z < v.nz; ++z)
    for (int y = 1; y < v.ny; ++y)
      for (int x = 1; x < v.nx; ++x) {
        const std::ptrdiff_t p = v.Linear(x, y, z);
        if (parent[p] < 0) continue;
        const std::array<std::array<std::ptrdiff_t, 3>, 3> axes = {
            std::array<std::ptrdiff_t, 3>{dx, dy, dz}, {dy, dx, dz}, {dz, dx, dy}};
        for (const auto& axis : axes) {
          const bool inside = (axis[0] == dx ? x + 1 < v.nx : axis[0] == dy ? y + 1 < v.ny : z + 1 < v.nz);
          if (!inside || !mixed4(p, axis[1], axis[2])) continue;
          const std::ptrdiff_t q = p + axis[0];  // a surface edge's ends are surface vertices
          ++degree[p];
          ++degree[q];
          const std::int32_t rp = find(static_cast<std::int32_t>(p)), rq = find(static_cast<std::int32_t>(q));
          if (rp != rq) parent[rq] = rp;
        }
      }
  // Per surface: S = M5 + 2·M6 − M3, genus = 1 + S/8.
  std::vector<long long> sum(v.cells.size(), 0);
  std::vector<std::uint8_t> is_root(v.cells.size(), 0);
  for (std::ptrdiff_t p = 0; p < v.size(); ++p) {
    if (parent[p] < 0) continue;
    const std::int32_t r = find(static_cast<std::int32_t>(p));
    is_root[r] = 1;
    sum[r] += degree[p] == 5 ? 1 : degree[p] == 6 ? 2 : degree[p] == 3 ? -1 : 0;
  }
  VoxelTopology t;
  int surfaces = 0;
  for (std::ptrdiff_t r = 0; r < v.size(); ++r) {
    if (!is_root[r]) continue;
    ++surfaces;
    PLIANT_ASSERT(sum[r] % 8 == 0);
    t.holes += static_cast<int>(1 + sum[r] / 8);
  }
  t.components = CountObjectPieces(v, true);
  t.voids = surfaces - t.components;  // each piece has one outer surface, each void one more
  return t;
}

}  // namespace pliant::deform
