// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Whole-arm deformation cost of the Franka Panda (forward kinematics + model::ArticulatedCostModel
/// ::EvaluateState over every link's points, Phillips-Grafflin 2017 Eq. 3.1 summed, §3.2.2) versus
/// FCL 0.7's binary collision test (forward kinematics + fcl::collide of the seven moving link
/// meshes panda_link1..7, BVHModel<OBBRSS>, against one BVHModel<OBBRSS> of the environment: the
/// soft block and the table of data/scenarios/panda_soft_reach.cfg as 24 triangles), over the same
/// N uniform random configurations within the joint limits. One run, side by side: the two
/// alternate in blocks of 50 configurations timed on the thread CPU clock; the ratio is the median
/// over blocks of time(fcl) / time(ours). Figures: docs/benchmarks.md. Needs the shared
/// example-robot-data (PLIANT_SHARED_DATA_DIR); exits with a message when absent.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fcl/fcl.h>

#include <paired_timer.h>
#include <pliant/io/mesh_loader.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/model/articulated_cost_model.h>
#include <pliant/model/shape_mesh.h>

namespace pliant::bench {
namespace {

using Mesh = fcl::BVHModel<fcl::OBBRSSd>;
constexpr int kConfigurations = 1000;
constexpr int kBlock = 50;

std::shared_ptr<Mesh> ToFcl(const model::TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  for (const Eigen::Vector3i& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  auto bvh = std::make_shared<Mesh>();
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();
  return bvh;
}

struct Fixture {
  explicit Fixture(const std::string& data_dir) {
    const io::RobotScenario scenario = io::LoadRobotScenario(
        std::string(PLIANT_SOURCE_DATA_DIR) + "/scenarios/panda_soft_reach.cfg", {"pliant.robot:data_dir=" + data_dir});
    tree = std::make_shared<const model::KinematicTree>(io::LoadScenarioRobot(scenario));
    const model::ArticulatedPointBody bodies = io::BuildRobotBodies(scenario, *tree);
    num_points = bodies.num_points();
    model = std::make_unique<model::ArticulatedCostModel>(tree, bodies, io::BuildEnvironment(scenario.environment));
    model::TriangleMesh env;
    for (const deform::MaterialShape& box : scenario.environment.environment_shapes)
      model::AppendMesh(model::MakeShapeMesh(box), &env);
    environment = std::make_unique<fcl::CollisionObjectd>(ToFcl(env));
    for (int i = 1; i <= 7; ++i) {
      const int l = tree->LinkIndex("panda_link" + std::to_string(i));
      const model::CollisionGeometry& g = tree->link(l).collisions.at(0);
      links.push_back(l);
      link_meshes.push_back(std::make_unique<fcl::CollisionObjectd>(ToFcl(io::LoadTriangleMesh(g.mesh_path))));
      X_LG.push_back(g.X_LG);
    }
    std::mt19937_64 rng(20171);
    for (int k = 0; k < kConfigurations; ++k) {
      Eigen::VectorXd q(tree->num_positions());
      for (int i = 0; i < q.size(); ++i)
        q[i] = std::uniform_real_distribution<double>(tree->lower_limits()[i], tree->upper_limits()[i])(rng);
      configurations.push_back(q);
    }
  }

  double Ours(const Eigen::VectorXd& q, model::KinematicData* data) const {
    model::ForwardKinematics(*tree, q, data);
    const deform::StateCost c = model->EvaluateState(*data);
    return c.feasible ? c.cost : -1.0;
  }
  double Fcl(const Eigen::VectorXd& q, model::KinematicData* data) const {
    model::ForwardKinematics(*tree, q, data);
    int hits = 0;
    for (std::size_t i = 0; i < links.size(); ++i) {
      link_meshes[i]->setTransform(data->X_WL[static_cast<std::size_t>(links[i])] * X_LG[i]);
      fcl::CollisionRequestd request(1, false);
      fcl::CollisionResultd result;
      fcl::collide(link_meshes[i].get(), environment.get(), request, result);
      hits += result.isCollision() ? 1 : 0;
    }
    return hits;
  }

  std::shared_ptr<const model::KinematicTree> tree;
  std::unique_ptr<model::ArticulatedCostModel> model;
  int num_points = 0;
  std::unique_ptr<fcl::CollisionObjectd> environment;
  std::vector<int> links;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> link_meshes;
  std::vector<Eigen::Isometry3d> X_LG;
  std::vector<Eigen::VectorXd> configurations;
};

void BM_PandaCostVsFcl(benchmark::State& state, const Fixture* f) {
  model::KinematicData data(*f->tree);
  double ours_total = 0.0, fcl_total = 0.0;
  std::int64_t queries = 0;
  std::vector<double> ratios;
  std::size_t start = 0;
  int fcl_hits = 0, ours_contacts = 0;
  for (auto _ : state) {
    double t0 = ThreadCpuNanoseconds();
    for (int k = 0; k < kBlock; ++k) {
      const double c = f->Ours(f->configurations[(start + k) % f->configurations.size()], &data);
      ours_contacts += c != 0.0;
      benchmark::DoNotOptimize(c);
    }
    const double ours = ThreadCpuNanoseconds() - t0;
    t0 = ThreadCpuNanoseconds();
    for (int k = 0; k < kBlock; ++k) {
      const double h = f->Fcl(f->configurations[(start + k) % f->configurations.size()], &data);
      fcl_hits += h > 0.0;
      benchmark::DoNotOptimize(h);
    }
    const double fcl = ThreadCpuNanoseconds() - t0;
    ours_total += ours;
    fcl_total += fcl;
    ratios.push_back(fcl / ours);
    start = (start + kBlock) % f->configurations.size();
    queries += kBlock;
  }
  std::nth_element(ratios.begin(), ratios.begin() + static_cast<std::ptrdiff_t>(ratios.size() / 2), ratios.end());
  state.counters["ours_ns"] = ours_total / static_cast<double>(queries);
  state.counters["fcl_ns"] = fcl_total / static_cast<double>(queries);
  state.counters["fcl/ours"] = ratios[ratios.size() / 2];
  state.counters["points"] = f->num_points;
  state.counters["ours_touching"] = static_cast<double>(ours_contacts) / static_cast<double>(queries);
  state.counters["fcl_colliding"] = static_cast<double>(fcl_hits) / static_cast<double>(queries);
}

}  // namespace
}  // namespace pliant::bench

int main(int argc, char** argv) {
  const std::string data_dir = PLIANT_SHARED_DATA_DIR;
  if (!std::ifstream(data_dir + "/example-robot-data/robots/panda_description/urdf/panda.urdf").good()) {
    std::cerr << "panda_cost_benchmark: Panda URDF not found under " << data_dir << " (set PLIANT_SHARED_DATA_DIR)\n";
    return 0;
  }
  const pliant::bench::Fixture fixture(data_dir);
  benchmark::RegisterBenchmark("PandaWholeArm/ours_vs_fcl", pliant::bench::BM_PandaCostVsFcl, &fixture)
      ->Unit(benchmark::kMicrosecond)
      ->MinTime(3.0);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::cout << "ratio fcl/ours (median over blocks) is the 'fcl/ours' counter; target >= 5\n";
  return 0;
}
