// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Our full state cost (DeformationCostModel::EvaluateState, Phillips-Grafflin 2017 Eq. 3.1
/// over 1000 points) versus FCL 0.7's binary collision test (fcl::collide, one contact) of the
/// same body and scene: body as fcl::Box or as a 12-triangle BVHModel<OBBRSS>, environment as
/// fcl::OcTree (octomap, same resolution, pruned) or as a BVHModel<OBBRSS> of the occupied
/// voxel boxes. All contenders run interleaved over the same poses; ratios are ours / FCL.
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fcl/fcl.h>
#include <octomap/OcTree.h>

#include "benchmark_scenes.h"
#include "paired_timer.h"

namespace pliant::bench {
namespace {

using Mesh = fcl::BVHModel<fcl::OBBRSSd>;

/// Appends the 8 corners and 12 triangles of an axis-aligned box to a triangle soup.
void AppendBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half, std::vector<fcl::Vector3d>* vertices,
               std::vector<fcl::Triangle>* triangles) {
  const int base = static_cast<int>(vertices->size());
  for (int c = 0; c < 8; ++c)
    vertices->push_back(center + Eigen::Vector3d((c & 1) ? half.x() : -half.x(), (c & 2) ? half.y() : -half.y(),
                                                 (c & 4) ? half.z() : -half.z()));
  // Two triangles per face; corner index bits are (x, y, z).
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    triangles->emplace_back(base + f[0], base + f[1], base + f[2]);
    triangles->emplace_back(base + f[0], base + f[2], base + f[3]);
  }
}

std::shared_ptr<Mesh> MakeMesh(const std::vector<fcl::Vector3d>& vertices, const std::vector<fcl::Triangle>& triangles) {
  auto mesh = std::make_shared<Mesh>();
  mesh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  mesh->addSubModel(vertices, triangles);
  mesh->endModel();
  return mesh;
}

/// Our model and the four FCL object pairs, built once.
struct Fixture {
  std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> environment = MakeEnvironment();
  std::shared_ptr<deform::PointBody> body = MakeBody();
  deform::DeformationCostModel model{environment, body};
  std::vector<Eigen::Isometry3d> walk = RandomWalkPoses();
  std::vector<Eigen::Isometry3d> uniform = UniformPoses();
  std::unique_ptr<fcl::CollisionObjectd> env_octree, env_mesh, body_box, body_mesh;
  int num_occupied = 0;

  Fixture() {
    const grid::GridGeometry& g = environment->geometry();
    auto octree = std::make_shared<octomap::OcTree>(kResolution);
    std::vector<fcl::Vector3d> vertices;
    std::vector<fcl::Triangle> triangles;
    for (std::int64_t i = 0; i < g.num_cells(); ++i) {
      if (!(*environment)[i].is_material()) continue;
      const Eigen::Vector3d c = g.CellCenter(g.IndexOf(i));
      octree->updateNode(octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())),
                         true);
      AppendBox(c, Eigen::Vector3d::Constant(0.5 * kResolution), &vertices, &triangles);
      ++num_occupied;
    }
    octree->updateInnerOccupancy();
    octree->prune();
    env_octree = std::make_unique<fcl::CollisionObjectd>(
        std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(octree)));
    env_mesh = std::make_unique<fcl::CollisionObjectd>(MakeMesh(vertices, triangles));
    const double h = kBodyHalfSize;
    body_box = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(2 * h, 2 * h, 2 * h));
    vertices.clear();
    triangles.clear();
    AppendBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(h), &vertices, &triangles);
    body_mesh = std::make_unique<fcl::CollisionObjectd>(MakeMesh(vertices, triangles));
  }
  const std::vector<Eigen::Isometry3d>& poses(const std::string& set) const { return set == "walk" ? walk : uniform; }
};

Fixture& GetFixture() {
  static Fixture fixture;
  return fixture;
}

/// fcl::collide with one contact and no contact details: the binary test.
double Collide(fcl::CollisionObjectd* body, const fcl::CollisionObjectd* env, const Eigen::Isometry3d& X) {
  body->setTransform(X);
  fcl::CollisionRequestd request(1, false);
  fcl::CollisionResultd result;
  fcl::collide(body, env, request, result);
  return result.isCollision() ? 1.0 : 0.0;
}

/// 1 if any in-bounds body point lies in a material cell (what "in collision" means for us).
double Touches(const deform::DeformationCostModel& model, const Eigen::Isometry3d& X) {
  bool touches = false;
  model.VisitPointCells(X, [&](int, bool in, std::int64_t cell) {
    touches = touches || (in && model.environment()[cell].is_material());
  });
  return touches ? 1.0 : 0.0;
}

void BM_Paired(benchmark::State& state, const std::string& set) {
  Fixture& f = GetFixture();
  const std::vector<Contender> contenders = {
      {"Ours",
       [&f](const Eigen::Isometry3d& X) {
         const deform::StateCost c = f.model.EvaluateState(X);
         return c.cost + c.num_infeasible_points;
       }},
      {"FclBoxOcTree", [&f](const Eigen::Isometry3d& X) { return Collide(f.body_box.get(), f.env_octree.get(), X); }},
      {"FclBoxBvh", [&f](const Eigen::Isometry3d& X) { return Collide(f.body_box.get(), f.env_mesh.get(), X); }},
      {"FclMeshOcTree", [&f](const Eigen::Isometry3d& X) { return Collide(f.body_mesh.get(), f.env_octree.get(), X); }},
      {"FclMeshBvh", [&f](const Eigen::Isometry3d& X) { return Collide(f.body_mesh.get(), f.env_mesh.get(), X); }},
      {"OursSse2",  // the 4-lane kernel every x86-64 CPU runs (no AVX2)
       [&f](const Eigen::Isometry3d& X) {
         const deform::StateCost c =
             deform::internal::EvaluateStateKernel(f.model, X, deform::internal::StateKernelPath::kLanes4);
         return c.cost + c.num_infeasible_points;
       }},
  };
  const std::size_t num_fcl = 4;  // contenders 1..4 are FCL
  // Sanity, once per pose set (not timed): both sides see the same geometry. Fraction of
  // poses in collision per FCL variant, and how often it agrees with "a body point is in a
  // material cell" (they differ only within half a cell of the surface: the box reaches
  // ±5 cm, the outermost points ±4.5 cm).
  const std::vector<Eigen::Isometry3d>& poses = f.poses(set);
  static std::map<std::string, std::vector<std::pair<double, double>>> sanity;
  if (sanity.count(set) == 0) {
    for (std::size_t c = 1; c <= num_fcl; ++c) {
      int hits = 0, agree = 0;
      for (const Eigen::Isometry3d& X : poses) {
        const double hit = contenders[c].query(X);
        hits += hit > 0.0 ? 1 : 0;
        agree += (hit > 0.0) == (Touches(f.model, X) > 0.0) ? 1 : 0;
      }
      const double m = static_cast<double>(poses.size());
      sanity[set].emplace_back(hits / m, agree / m);
    }
  }
  for (std::size_t c = 1; c <= num_fcl; ++c) {
    state.counters[contenders[c].name + "_hit"] = sanity[set][c - 1].first;
    state.counters[contenders[c].name + "_agree"] = sanity[set][c - 1].second;
  }
  RunPaired(state, poses, contenders, {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {5, 1}, {5, 2}, {5, 3}, {5, 4}}, 256);
}

}  // namespace
}  // namespace pliant::bench

int main(int argc, char** argv) {
  using namespace pliant::bench;
  for (const std::string set : {"walk", "uniform"})
    benchmark::RegisterBenchmark(("Paired/" + set).c_str(), BM_Paired, set)->Unit(benchmark::kMillisecond)->MinTime(3.0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::printf("environment: %d occupied voxels of %lld\n", GetFixture().num_occupied,
              static_cast<long long>(GetFixture().environment->num_cells()));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
