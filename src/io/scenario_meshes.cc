// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL.app mesh robots and worlds in scenarios: `[pliant.mesh]`, `[pliant.mesh.NODE]`, the mesh
/// environment grid and the sampled robot body (docs/file_formats.md, "Mesh robots and worlds").
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include <pliant/deform/material_shape.h>
#include <pliant/io/mesh_loader.h>
#include <pliant/io/scenario.h>
#include <pliant/model/voxelize.h>

#include "scenario_internal.h"

namespace pliant::io {
namespace internal {
namespace {

constexpr const char* kMeshNodePrefix = "pliant.mesh.";

// A mesh path as OMPL.app resolves it: absolute as is, else against data_dir (itself relative to
// the cfg's directory) or the cfg's directory.
std::string ResolvePath(const std::string& path, const std::filesystem::path& base) {
  if (path.empty()) return path;
  const std::filesystem::path p(path);
  return p.is_absolute() ? path : (base / p).lexically_normal().string();
}

}  // namespace

std::optional<ScenarioMeshes> ReadMeshes(const IniFile& ini, const ScenarioProblem& problem,
                                         const std::map<std::string, deform::DeformationVoxel>& materials) {
  const IniSection* mesh = ini.FindSection("pliant.mesh");
  const std::vector<const IniSection*> nodes = ini.SectionsWithPrefix(kMeshNodePrefix);
  if (problem.robot.empty() && problem.world.empty()) {
    if (mesh != nullptr) mesh->Fail("needs a mesh 'robot' or 'world' in [problem]");
    if (!nodes.empty()) nodes.front()->Fail("needs a mesh 'world' in [problem]");
    return std::nullopt;
  }
  ScenarioMeshes m;
  std::filesystem::path base = std::filesystem::path(ini.name()).parent_path();
  std::uint32_t max_id = 0;
  for (const auto& [name, voxel] : materials) max_id = std::max(max_id, voxel.object_id);
  m.rigid = deform::DeformationVoxel::Rigid(1.0f, max_id + 1);
  if (mesh != nullptr) {
    mesh->MarkConsumed();
    if (const IniEntry* dir = mesh->Find("data_dir")) base = ResolvePath(dir->AsString(), base);
    if (const IniEntry* r = mesh->Find("resolution")) {
      m.resolution = r->AsDouble();
      if (!(m.resolution >= 1e-9)) r->Fail("resolution must be >= 1e-9 (file units)");
    }
    mesh->CheckAllConsumed();
  }
  m.robot = ResolvePath(problem.robot, base);
  m.world = ResolvePath(problem.world, base);
  std::set<std::string> seen;
  for (const IniSection* s : nodes) {
    s->MarkConsumed();
    if (m.world.empty()) s->Fail("names a world node, but [problem] has no 'world' mesh");
    ScenarioMeshNode node;
    node.node = s->name().substr(std::string(kMeshNodePrefix).size());
    node.line = s->line();
    if (!seen.insert(node.node).second) s->Fail("names node '" + node.node + "' a second time");
    const IniEntry& material = s->Get("material");
    node.material_name = material.AsString();
    if (node.material_name == "rigid") {
      node.material = m.rigid;
    } else {
      const auto it = materials.find(node.material_name);
      if (it == materials.end() || node.material_name == kEmptyMaterialName) {
        std::string known = "rigid";
        for (const auto& [name, voxel] : materials)
          if (name != kEmptyMaterialName) known += ", " + name;
        material.Fail("unknown material (defined: " + known + ")");
      }
      node.material = it->second;
    }
    s->CheckAllConsumed();
    m.nodes.push_back(node);
  }
  return m;
}

std::shared_ptr<deform::PointBody> BuildMeshBody(const Scenario& scenario, const ScenarioMeshData& meshes) {
  const double resolution = EffectiveMeshResolution(scenario, meshes);
  return std::make_shared<deform::PointBody>(model::SampleMeshBody(meshes.robot_B, resolution, scenario.meshes->rigid));
}

double EffectiveMeshResolution(const Scenario& scenario, const ScenarioMeshData& meshes) {
  if (scenario.meshes->resolution > 0.0) return scenario.meshes->resolution;
  if (scenario.grid) return scenario.grid->resolution;
  Eigen::AlignedBox3d box = meshes.world_bounds;
  if (box.isEmpty()) box = model::ComputeBounds(meshes.robot_B);
  return box.sizes().maxCoeff() / kDefaultMeshGridCells;
}

}  // namespace internal

ScenarioMeshData LoadScenarioMeshes(const Scenario& scenario) {
  if (!scenario.meshes)
    throw ConfigError(scenario.source + ": the scenario has no robot or world mesh", scenario.source, 0);
  const ScenarioMeshes& m = *scenario.meshes;
  MeshLoadOptions options;
  options.frame = MeshFrame::kAsImported;  // OMPL.app's frame: the cfg's coordinates refer to it
  ScenarioMeshData data;
  try {
    if (!m.robot.empty()) {
      // OMPL.app recentres the robot on its vertex mean, in the plane only for SE(2).
      OmplAppRobotMesh robot = LoadOmplAppRobotMesh(m.robot);
      if (scenario.problem.state_space == model::RigidBodySpace::kSE2) robot.center.z() = 0.0;
      data.robot_B = std::move(robot.mesh);
      for (Eigen::Vector3d& v : data.robot_B.vertices) v -= robot.center;
    }
    if (!m.world.empty()) {
      const std::vector<MeshPart> parts = LoadMeshParts(m.world, options);
      data.world_groups.assign(1 + m.nodes.size(), {m.rigid, {}});
      std::vector<bool> used(m.nodes.size(), false);
      for (std::size_t n = 0; n < m.nodes.size(); ++n) data.world_groups[n + 1].first = m.nodes[n].material;
      for (const MeshPart& part : parts) {
        std::size_t group = 0;
        for (std::size_t n = 0; n < m.nodes.size(); ++n)
          if (m.nodes[n].node == part.name) group = n + 1, used[n] = true;
        model::AppendMesh(part.mesh, &data.world_groups[group].second);
        if (data.world_groups[group].first.deformability == 0.0f) model::AppendMesh(part.mesh, &data.rigid_world_W);
        data.world_bounds.extend(model::ComputeBounds(part.mesh));
      }
      for (std::size_t n = 0; n < m.nodes.size(); ++n)
        if (!used[n]) {
          std::string known;
          for (const MeshPart& part : parts) known += (known.empty() ? "" : ", ") + part.name;
          throw ConfigError(scenario.source + ":" + std::to_string(m.nodes[n].line) + ": [pliant.mesh." +
                                m.nodes[n].node + "]: " + m.world + " has no node named '" + m.nodes[n].node +
                                "' (nodes: " + known + ")",
                            scenario.source, m.nodes[n].line);
        }
    }
  } catch (const FileError& e) {  // still the mesh file's error; say which scenario named it
    throw FileError(e.path(), e.problem() + " (a mesh of scenario " + scenario.source + ")");
  }
  return data;
}

std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> BuildMeshEnvironment(const Scenario& scenario,
                                                                                const ScenarioMeshData& meshes,
                                                                                bool include_rigid) {
  const double resolution = internal::EffectiveMeshResolution(scenario, meshes);
  std::optional<grid::GridGeometry> geometry;
  std::size_t max_bytes = static_cast<std::size_t>(kDefaultMaxMemoryMb) << 20;
  double padding = 0.0;
  if (scenario.grid) {
    geometry = scenario.grid->geometry();
    max_bytes = scenario.grid->max_memory_bytes;
    padding = scenario.grid->padding;
  } else {
    Eigen::AlignedBox3d bounds = meshes.world_bounds;
    for (const deform::MaterialShape& shape : scenario.environment_shapes)
      bounds.extend(deform::ShapeBounds(shape, 0.0));
    if (scenario.problem.volume && !meshes.robot_B.vertices.empty()) {
      double radius = 0.0;
      for (const Eigen::Vector3d& v : meshes.robot_B.vertices) radius = std::max(radius, v.norm());
      Eigen::AlignedBox3d reach = *scenario.problem.volume;
      if (scenario.problem.state_space == RigidBodySpace::kSE2) {
        reach.min().z() = scenario.problem.start.position.z();
        reach.max().z() = scenario.problem.start.position.z();
      }
      reach.min().array() -= radius;
      reach.max().array() += radius;
      bounds = bounds.intersection(reach);
    }
    if (bounds.isEmpty())
      throw ConfigError(scenario.source + ": the world mesh lies outside the reach of the robot in the volume",
                        scenario.source, 0);
    try {
      geometry = model::BoundingGridGeometry(bounds, resolution, 1);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(scenario.source + ": mesh grid at resolution " + std::to_string(resolution) + ": " + e.what(),
                        scenario.source, 0);
    }
  }
  const Eigen::Vector3i dims = geometry->dims();
  const double bytes = double(dims.x()) * dims.y() * dims.z() * sizeof(deform::DeformationVoxel);
  if (bytes > double(max_bytes))
    throw ConfigError(scenario.source + ": the mesh grid of " + std::to_string(dims.x()) + " x " +
                          std::to_string(dims.y()) + " x " + std::to_string(dims.z()) + " cells exceeds " +
                          std::to_string(max_bytes >> 20) + " MiB (raise [pliant.mesh] resolution)",
                      scenario.source, 0);
  auto environment = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      *geometry, deform::DeformationVoxel::Empty(), max_bytes);
  model::MeshRasterizeParams params;
  params.padding = padding;
  for (const auto& [material, mesh] : meshes.world_groups)
    if (!mesh.triangles.empty() && (include_rigid || material.deformability > 0.0f))
      model::RasterizeMesh(mesh, material, params, environment.get());
  deform::RasterizeShapes(scenario.environment_shapes, padding, environment.get());
  return environment;
}

deform::OutOfBoundsPolicy ScenarioOutOfBounds(const Scenario& scenario) {
  if (scenario.grid) return scenario.grid->out_of_bounds;
  return scenario.meshes && !scenario.meshes->world.empty() ? deform::OutOfBoundsPolicy::kFree
                                                            : deform::OutOfBoundsPolicy::kInfeasible;
}

}  // namespace pliant::io
