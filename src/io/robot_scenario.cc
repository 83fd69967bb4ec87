// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of robot_scenario.h.
#include <pliant/io/robot_scenario.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <pliant/deform/point_body.h>
#include <pliant/io/ini_file.h>
#include <pliant/io/mesh_loader.h>
#include <pliant/io/robot_loader.h>
#include <pliant/model/shape_mesh.h>
#include <pliant/model/triangle_mesh.h>
#include <pliant/model/voxelize.h>

#include "robot_scenario_internal.h"
#include "scenario_internal.h"

namespace pliant::io {
namespace fs = std::filesystem;

namespace {

constexpr const char* kRobotSection = "pliant.robot";

// All whitespace-separated numbers of an entry.
Eigen::VectorXd AsVector(const IniEntry& e) {
  std::istringstream in(e.value);
  std::size_t n = 0;
  for (std::string token; in >> token;) ++n;
  if (n == 0) e.Fail("expected at least one number");
  const std::vector<double> v = e.AsDoubles(n);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(n));
}

// "D S": deformability in [0, 1] and sensitivity >= 0.
deform::DeformationVoxel AsMaterial(const IniEntry& e) {
  const std::vector<double> v = e.AsDoubles(2);
  if (!(v[0] >= 0.0 && v[0] <= 1.0)) e.Fail("deformability must be in [0, 1]");
  if (!(v[1] >= 0.0)) e.Fail("sensitivity must be >= 0");
  deform::DeformationVoxel voxel;
  voxel.deformability = static_cast<float>(v[0]);
  voxel.sensitivity = static_cast<float>(v[1]);
  voxel.object_id = 0;  // the robot's own id, as a scenario body
  return voxel;
}

// "A B, C D": comma-separated pairs of two distinct link names.
void ReadIgnoredPairs(const IniEntry& e, RobotSection* robot) {
  robot->self_collision_ignore_entry = e;
  std::istringstream items(e.value);
  int n = 0;
  for (std::string item; std::getline(items, item, ',');) {
    ++n;
    std::istringstream in(item);
    std::vector<std::string> names;
    for (std::string name; in >> name;) names.push_back(name);
    if (names.size() != 2)
      e.Fail("pair " + std::to_string(n) + " '" + item + "' must be two link names (pairs separated by commas)");
    if (names[0] == names[1]) e.Fail("pair " + std::to_string(n) + " names link '" + names[0] + "' twice");
    robot->self_collision_ignore.emplace_back(names[0], names[1]);
  }
  if (n == 0 || e.value.back() == ',') e.Fail("expected link pairs 'A B, C D'");
}

std::string Resolve(const std::string& path, const fs::path& root) {
  const fs::path p(path);
  return (p.is_absolute() ? p : root / p).lexically_normal().string();
}

void ReadRobotSection(const IniSection& s, const fs::path& file_dir, RobotSection* robot) {
  s.MarkConsumed();
  fs::path root = file_dir;
  if (const IniEntry* e = s.Find("data_dir")) root = Resolve(e->AsString(), file_dir);
  robot->urdf = Resolve(s.Get("urdf").AsString(), root);
  if (const IniEntry* e = s.Find("package_paths")) {
    std::istringstream in(e->value);
    for (std::string token; in >> token;) robot->package_paths.push_back(Resolve(token, root));
  }
  const IniEntry& resolution = s.Get("resolution");
  robot->resolution = resolution.AsDouble();
  if (!(robot->resolution > 0.0)) resolution.Fail("resolution must be > 0");
  if (const IniEntry* e = s.Find("material")) robot->material = AsMaterial(*e);
  for (const IniEntry& e : s.entries()) {
    if (e.key.rfind("material.", 0) != 0) continue;
    e.MarkConsumed();
    robot->link_materials.push_back(RobotLinkMaterial{e.key.substr(9), AsMaterial(e), e});
  }
  if (const IniEntry* e = s.Find("self_collision")) robot->self_collision = e->AsBool();
  if (const IniEntry* e = s.Find("self_collision.ignore")) ReadIgnoredPairs(*e, robot);
  if (const IniEntry* e = s.Find("rigid_environment"))
    robot->rigid_environment =
        e->AsChoice({"exact", "voxel"}) == 0 ? RigidEnvironment::kExact : RigidEnvironment::kVoxel;
  if (const IniEntry* e = s.Find("joint_weight"))
    robot->joint_weight = e->AsChoice({"none", "auto"}) == 0 ? JointWeight::kNone : JointWeight::kReach;
  s.CheckAllConsumed();
}

bool IsRigidShape(const deform::MaterialShape& shape) { return shape.material.deformability == 0.0f; }

// Under rigid_environment = exact: rigid shapes become meshes, so a later `empty` shape cannot
// carve them, and deformable links (which get no mesh) would pass through them unjudged.
void CheckExactEnvironment(const IniFile& ini, const RobotScenario& scenario,
                           const std::vector<const IniSection*>& sections) {
  const std::vector<deform::MaterialShape>& shapes = scenario.environment.environment_shapes;
  bool any_rigid = false;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (!IsRigidShape(shapes[i])) continue;
    any_rigid = true;
    const Eigen::AlignedBox3d rigid = deform::ShapeBounds(shapes[i], 0.0);
    for (std::size_t j = i + 1; j < shapes.size() && j < sections.size(); ++j) {
      if (!(shapes[j].material == deform::DeformationVoxel::Empty())) continue;
      const Eigen::AlignedBox3d overlap = rigid.intersection(deform::ShapeBounds(shapes[j], 0.0));
      if (!overlap.isEmpty() && (overlap.sizes().array() > 0.0).all())
        sections[j]->Fail("carves rigid shape '" + shapes[i].name +
                          "', which [pliant.robot] rigid_environment = exact "
                          "checks as a solid mesh (set rigid_environment = voxel to carve it in the grid)");
    }
  }
  if (!any_rigid) return;
  const IniSection& robot = ini.GetSection(kRobotSection);
  for (const IniEntry& e : robot.entries())
    if ((e.key == "material" || e.key.rfind("material.", 0) == 0) && AsMaterial(e).deformability > 0.0f)
      e.Fail(
          "a deformable link is judged by the voxel grid only, but rigid_environment = exact takes the rigid "
          "shapes out of the grid (set rigid_environment = voxel)");
}

// `[pliant.tool.box.NAME]` / `[pliant.tool.cylinder.NAME]`: a shape section plus `link`.
void ReadTools(const IniFile& ini, RobotScenario* scenario) {
  constexpr const char* kBox = "pliant.tool.box.";
  constexpr const char* kCylinder = "pliant.tool.cylinder.";
  for (const IniSection* s : ini.SectionsWithPrefix("pliant.tool.")) {
    const bool box = s->name().rfind(kBox, 0) == 0;
    if (!box && s->name().rfind(kCylinder, 0) != 0)
      s->Fail("is not a tool shape (known: pliant.tool.box.NAME, pliant.tool.cylinder.NAME)");
    RobotTool tool;
    const IniEntry& link = s->Get("link");
    link.MarkConsumed();
    tool.link = link.AsString();
    tool.entry = link;
    tool.shape = internal::ReadScenarioShape(*s, box ? kBox : kCylinder,
                                             box ? deform::ShapeKind::kBox : deform::ShapeKind::kCylinder,
                                             scenario->environment);
    if (tool.shape.material == deform::DeformationVoxel::Empty())
      s->Get("material").Fail("a tool must be material (it is part of the robot)");
    tool.shape.material.object_id = 0;  // the robot's own id
    scenario->tools.push_back(std::move(tool));
  }
}

}  // namespace

bool IsRobotScenario(const std::string& path) {
  return IniFile::Load(path, internal::ScenarioIniOptions()).FindSection(kRobotSection) != nullptr;
}

RobotScenario LoadRobotScenario(const std::string& path, const std::vector<std::string>& overrides) {
  IniFile ini = IniFile::Load(path, internal::ScenarioIniOptions());
  ini.ApplyOverrides(overrides);
  RobotScenario scenario;
  scenario.source = path;
  const fs::path file_dir = fs::absolute(fs::path(path)).parent_path();

  const IniSection& problem = ini.GetSection("problem");
  problem.MarkConsumed();
  scenario.name = fs::path(path).stem().string();
  if (const IniEntry* e = problem.Find("name")) scenario.name = e->AsString();
  scenario.start_q = AsVector(problem.Get("start.q"));
  scenario.goal_q = AsVector(problem.Get("goal.q"));
  if (scenario.goal_q.size() != scenario.start_q.size())
    problem.Get("goal.q").Fail("goal.q has " + std::to_string(scenario.goal_q.size()) + " values, start.q has " +
                               std::to_string(scenario.start_q.size()));
  if (const IniEntry* e = problem.Find("threshold")) {
    scenario.threshold = e->AsDouble();
    if (!(scenario.threshold > 0.0)) e->Fail("threshold must be > 0");
  }
  problem.CheckAllConsumed();

  ReadRobotSection(ini.GetSection(kRobotSection), file_dir, &scenario.robot);
  scenario.environment.source = path;
  scenario.environment.problem.name = scenario.name;
  std::vector<const IniSection*> shape_sections;
  internal::ReadPliantSections(ini, internal::ScenarioKind::kRobot, &scenario.environment, &shape_sections);
  if (scenario.robot.rigid_environment == RigidEnvironment::kExact)
    CheckExactEnvironment(ini, scenario, shape_sections);
  ReadTools(ini, &scenario);
  if (const IniSection* sim = ini.FindSection("pliant.sim"))
    scenario.simulation =
        ReadScenarioSimulation(*sim, static_cast<int>(scenario.start_q.size()), scenario.threshold, file_dir.string());
  ini.CheckAllConsumed();
  return scenario;
}

model::KinematicTree LoadScenarioRobot(const RobotScenario& scenario) {
  RobotLoaderOptions options;
  options.package_paths = scenario.robot.package_paths;
  model::KinematicTree tree = LoadRobot(scenario.robot.urdf, options);
  const auto n = static_cast<Eigen::Index>(tree.num_positions());
  if (scenario.start_q.size() != n)
    throw ConfigError(scenario.source + ": start.q has " + std::to_string(scenario.start_q.size()) +
                          " values, robot '" + tree.name() + "' has " + std::to_string(n) + " coordinates",
                      scenario.source, 0);
  const auto no_link = [&](const std::string& name) {
    std::string known;
    for (const model::Link& link : tree.links()) known += (known.empty() ? "" : ", ") + link.name;
    return "robot '" + tree.name() + "' has no link '" + name + "' (links: " + known + ")";
  };
  for (const auto& [first, second] : scenario.robot.self_collision_ignore)
    for (const std::string& name : {first, second})
      if (tree.FindLink(name) < 0) {
        if (scenario.robot.self_collision_ignore_entry) scenario.robot.self_collision_ignore_entry->Fail(no_link(name));
        throw ConfigError(scenario.source + ": self_collision.ignore: " + no_link(name), scenario.source, 0);
      }
  for (const RobotLinkMaterial& m : scenario.robot.link_materials)
    if (tree.FindLink(m.link) < 0) {
      if (m.entry) m.entry->Fail(no_link(m.link));
      throw ConfigError(scenario.source + ": material." + m.link + ": " + no_link(m.link), scenario.source, 0);
    }
  for (const RobotTool& tool : scenario.tools)
    if (tree.FindLink(tool.link) < 0) {
      if (tool.entry) tool.entry->Fail(no_link(tool.link));
      throw ConfigError(scenario.source + ": tool " + tool.shape.name + ": " + no_link(tool.link), scenario.source, 0);
    }
  return tree;
}

namespace {

// Material of every link: `material.LINK` or the default.
std::vector<deform::DeformationVoxel> LinkMaterials(const RobotScenario& scenario, const model::KinematicTree& tree,
                                                    const char* who) {
  std::vector<deform::DeformationVoxel> materials(static_cast<std::size_t>(tree.num_links()), scenario.robot.material);
  for (const RobotLinkMaterial& m : scenario.robot.link_materials) {
    const int l = tree.FindLink(m.link);
    PLIANT_THROW_UNLESS(l >= 0, who << ": material." << m.link << ": robot '" << tree.name() << "' has no such link");
    materials[static_cast<std::size_t>(l)] = m.voxel;
  }
  return materials;
}

}  // namespace

namespace internal {

std::vector<model::TriangleMesh> LoadLinkMeshFiles(const model::KinematicTree& tree) {
  std::vector<model::TriangleMesh> meshes_L(static_cast<std::size_t>(tree.num_links()));
  for (int l = 0; l < tree.num_links(); ++l)
    for (const model::CollisionGeometry& g : tree.link(l).collisions) {
      if (g.type != model::GeometryType::kMesh) continue;
      Eigen::Affine3d X = Eigen::Affine3d(g.X_LG.matrix());
      X = X * Eigen::Scaling(g.mesh_scale);
      model::AppendMesh(model::TransformMesh(LoadTriangleMesh(g.mesh_path), X), &meshes_L[static_cast<std::size_t>(l)]);
    }
  return meshes_L;
}

std::vector<model::TriangleMesh> LinkCollisionMeshes(const RobotScenario& scenario, const model::KinematicTree& tree,
                                                     const std::vector<model::TriangleMesh>& mesh_files_L) {
  const std::vector<deform::DeformationVoxel> materials = LinkMaterials(scenario, tree, "LoadLinkCollisionMeshes");
  std::vector<model::TriangleMesh> meshes(static_cast<std::size_t>(tree.num_links()));
  for (int l = 0; l < tree.num_links(); ++l) {
    const auto i = static_cast<std::size_t>(l);
    if (materials[i].deformability > 0.0f) continue;
    meshes[i] = mesh_files_L[i];
    for (const model::CollisionGeometry& g : tree.link(l).collisions)
      if (g.type != model::GeometryType::kMesh) model::AppendMesh(model::MakeGeometryMesh(g), &meshes[i]);
  }
  // Rigid tools join their link's exact checks (a soft tool, like a soft link, is the grid's).
  for (const RobotTool& tool : scenario.tools) {
    const int l = tree.FindLink(tool.link);
    PLIANT_THROW_UNLESS(l >= 0, "LoadLinkCollisionMeshes: tool " << tool.shape.name << ": robot '" << tree.name()
                                                                 << "' has no link '" << tool.link << "'");
    if (tool.shape.material.deformability == 0.0f)
      model::AppendMesh(model::MakeShapeMesh(tool.shape), &meshes[static_cast<std::size_t>(l)]);
  }
  return meshes;
}

model::ArticulatedPointBody BuildRobotBodies(const RobotScenario& scenario, const model::KinematicTree& tree,
                                             const std::vector<model::TriangleMesh>& mesh_files_L) {
  const std::vector<deform::DeformationVoxel> materials = LinkMaterials(scenario, tree, "BuildRobotBodies");
  const double resolution = scenario.robot.resolution;
  std::vector<std::shared_ptr<const deform::PointBody>> bodies;
  for (const model::Link& link : tree.links()) {
    const std::size_t l = bodies.size();
    const deform::DeformationVoxel material = materials[l];
    // The link's mesh files are one merged link-frame mesh (one lattice, no double points);
    // primitives are sampled on the same lattice and appended.
    std::vector<deform::MaterialShape> shapes;
    for (const model::CollisionGeometry& g : link.collisions) {
      if (g.type == model::GeometryType::kMesh) continue;
      deform::MaterialShape s;
      s.name = link.name + "/" + g.name;
      s.kind = g.type == model::GeometryType::kBox        ? deform::ShapeKind::kBox
               : g.type == model::GeometryType::kCylinder ? deform::ShapeKind::kCylinder
                                                          : deform::ShapeKind::kSphere;
      s.pose = g.X_LG;
      s.size = g.size;
      s.radius = g.radius;
      s.length = g.length;
      s.material = material;
      shapes.push_back(s);
    }
    for (const RobotTool& tool : scenario.tools)
      if (tool.link == link.name) shapes.push_back(tool.shape);
    std::vector<Eigen::Vector3d> points;
    std::vector<deform::DeformationVoxel> voxels;
    auto append = [&](const deform::PointBody& b) {
      for (int i = 0; i < b.size(); ++i) {
        points.push_back(b.point(i));
        voxels.push_back(b.material(i));
      }
    };
    if (mesh_files_L[l].num_triangles() > 0) append(model::SampleMeshBody(mesh_files_L[l], resolution, material));
    if (!shapes.empty()) append(deform::PointBody::FromShapes(shapes, resolution));
    bodies.push_back(points.empty() ? nullptr : std::make_shared<const deform::PointBody>(points, voxels));
  }
  return model::ArticulatedPointBody(tree, std::move(bodies));
}

}  // namespace internal

std::vector<model::TriangleMesh> LoadLinkCollisionMeshes(const RobotScenario& scenario,
                                                         const model::KinematicTree& tree) {
  return internal::LinkCollisionMeshes(scenario, tree, internal::LoadLinkMeshFiles(tree));
}

model::ArticulatedPointBody BuildRobotBodies(const RobotScenario& scenario, const model::KinematicTree& tree) {
  return internal::BuildRobotBodies(scenario, tree, internal::LoadLinkMeshFiles(tree));
}

std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> BuildRobotEnvironment(const RobotScenario& scenario) {
  if (scenario.robot.rigid_environment == RigidEnvironment::kVoxel) return BuildEnvironment(scenario.environment);
  Scenario soft = scenario.environment;
  soft.environment_shapes.clear();
  for (const deform::MaterialShape& shape : scenario.environment.environment_shapes)
    if (!IsRigidShape(shape)) soft.environment_shapes.push_back(shape);
  return BuildEnvironment(soft);
}

model::TriangleMesh BuildRigidEnvironmentMesh(const RobotScenario& scenario) {
  model::TriangleMesh mesh_W;
  if (scenario.robot.rigid_environment == RigidEnvironment::kVoxel) return mesh_W;
  const double padding = scenario.environment.grid ? scenario.environment.grid->padding : 0.0;
  for (deform::MaterialShape shape : scenario.environment.environment_shapes) {
    if (!IsRigidShape(shape)) continue;
    shape.size.array() += 2.0 * padding;  // as RasterizeShapes grows a material shape
    shape.radius += padding;
    shape.length += 2.0 * padding;
    model::AppendMesh(model::MakeShapeMesh(shape), &mesh_W);
  }
  return mesh_W;
}

}  // namespace pliant::io
