// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Scenario reader (the `[pliant.*]` sections; `[problem]` is in scenario_problem.cc) and the
/// environment and body builders.
#include <pliant/io/scenario.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <pliant/io/probe_task_section.h>
#include <pliant/model/rigid_body_pose_map.h>
#include <pliant/sim/convex_region_grid.h>

#include "scenario_internal.h"

namespace pliant::io {
namespace {

constexpr const char* kMaterialPrefix = "pliant.material.";
constexpr const char* kBoxPrefix = "pliant.box.";
constexpr const char* kCylinderPrefix = "pliant.cylinder.";
constexpr const char* kBodyBoxPrefix = "pliant.body.box.";
constexpr const char* kToolPrefix = "pliant.tool.";
constexpr const char* kBodyCylinderPrefix = "pliant.body.cylinder.";
constexpr const char* kRegionPrefix = "pliant.region.";

bool StartsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// Name after a prefix; it must be non-empty.
std::string NameAfter(const IniSection& section, const std::string& prefix) {
  const std::string name = section.name().substr(prefix.size());
  if (name.empty()) section.Fail("needs a name after '" + prefix + "'");
  return name;
}

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return out.str();
}

// Cells × bytes per cell against the cap, in 64-bit with overflow checks.
void CheckCells(const IniEntry& blame, const Eigen::Vector3i& dims, std::size_t max_bytes, const char* what) {
  std::uint64_t cells = 1;
  bool overflow = false;
  for (int a = 0; a < 3; ++a) overflow = overflow || __builtin_mul_overflow(cells, std::uint64_t(dims[a]), &cells);
  std::uint64_t bytes = 0;
  overflow = overflow || __builtin_mul_overflow(cells, std::uint64_t(sizeof(deform::DeformationVoxel)), &bytes);
  if (overflow || bytes > max_bytes) {
    std::ostringstream out;
    out << what << " of " << dims.x() << " x " << dims.y() << " x " << dims.z() << " cells needs "
        << (overflow ? std::string("more than 2^64") : std::to_string(bytes)) << " bytes, above the cap of "
        << (max_bytes >> 20) << " MiB ([pliant.grid] max_memory_mb)";
    blame.Fail(out.str());
  }
}

// ------------------------------------------------------------------------------- materials

using MaterialMap = std::map<std::string, deform::DeformationVoxel>;

MaterialMap MaterialsByName(const Scenario& scenario) {
  MaterialMap by_name{{kEmptyMaterialName, deform::DeformationVoxel::Empty()}};
  for (const ScenarioMaterial& m : scenario.materials) by_name.emplace(m.name, m.voxel);
  return by_name;
}

void ReadMaterials(const IniFile& ini, Scenario* scenario, MaterialMap* by_name) {
  std::vector<const IniSection*> sections = ini.SectionsWithPrefix(kMaterialPrefix);
  std::vector<bool> explicit_id(sections.size(), false);
  std::set<std::uint32_t> used_ids;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const IniSection& s = *sections[i];
    s.MarkConsumed();
    ScenarioMaterial m;
    m.name = NameAfter(s, kMaterialPrefix);
    if (m.name == kEmptyMaterialName) s.Fail("'empty' is predefined (D 1, S 0, object 0) and cannot be redefined");
    const IniEntry& d = s.Get("deformability");
    const double dv = d.AsDouble();
    if (dv < 0.0 || dv > 1.0) d.Fail("deformability must be in [0, 1]");
    const IniEntry& e = s.Get("sensitivity");
    const double sv = e.AsDouble(InfPolicy::kAllow);
    if (sv < 0.0) e.Fail("sensitivity must be >= 0 (or inf)");
    if (std::isfinite(sv) && sv > std::numeric_limits<float>::max()) e.Fail("sensitivity exceeds the float range");
    m.voxel.deformability = static_cast<float>(dv);
    m.voxel.sensitivity = static_cast<float>(sv);
    if (const IniEntry* id = s.Find("object_id")) {
      const int v = id->AsInt();
      if (v < 0) id->Fail("object_id must be >= 0");
      m.voxel.object_id = static_cast<std::uint32_t>(v);
      explicit_id[i] = true;
      used_ids.insert(m.voxel.object_id);
    }
    s.CheckAllConsumed();
    scenario->materials.push_back(m);
  }
  // Auto-assigned ids: 1, 2, ... in file order, skipping ids given explicitly.
  std::uint32_t next = 1;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    if (explicit_id[i]) continue;
    while (used_ids.count(next) > 0) ++next;
    scenario->materials[i].voxel.object_id = next++;
  }
  *by_name = MaterialsByName(*scenario);
}

// ---------------------------------------------------------------------------------- shapes

deform::MaterialShape ReadShape(const IniSection& s, const std::string& prefix, deform::ShapeKind kind,
                                const MaterialMap& materials) {
  s.MarkConsumed();
  deform::MaterialShape shape;
  shape.name = NameAfter(s, prefix);
  shape.kind = kind;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  const IniEntry* min = kind == deform::ShapeKind::kBox ? s.Find("min") : nullptr;
  const IniEntry* max = kind == deform::ShapeKind::kBox ? s.Find("max") : nullptr;
  const IniEntry* center_entry = s.Find("center");
  if (center_entry != nullptr) center = internal::AsVector3d(*center_entry);
  if (kind == deform::ShapeKind::kBox) {
    const IniEntry* size = s.Find("size");
    if ((min != nullptr || max != nullptr) && (size != nullptr || center_entry != nullptr))
      (size != nullptr ? size : center_entry)->Fail("give either center and size, or min and max, not both");
    if (min != nullptr || max != nullptr) {
      const Eigen::Vector3d lo = internal::AsVector3d(s.Get("min"));
      const Eigen::Vector3d hi = internal::AsVector3d(s.Get("max"));
      if (!(hi.array() > lo.array()).all()) max->Fail("max must exceed min " + Vec(lo) + " on every axis");
      if (const IniEntry* rpy = s.Find("rpy")) rpy->Fail("rpy cannot be combined with min and max (use center/size)");
      center = 0.5 * (lo + hi);
      shape.size = hi - lo;
    } else {
      if (size == nullptr) s.Fail("is missing required key 'size' (or 'min' and 'max')");
      shape.size = internal::AsVector3d(*size);
      if (!(shape.size.array() > 0.0).all()) size->Fail("every size must be > 0");
    }
  } else {
    const IniEntry& radius = s.Get("radius");
    shape.radius = radius.AsDouble();
    if (shape.radius <= 0.0) radius.Fail("radius must be > 0");
    const IniEntry& length = s.Get("length");
    shape.length = length.AsDouble();
    if (shape.length <= 0.0) length.Fail("length must be > 0");
  }
  shape.pose = Eigen::Isometry3d::Identity();
  if (const IniEntry* rpy = s.Find("rpy")) shape.pose.linear() = internal::RollPitchYaw(internal::AsVector3d(*rpy));
  shape.pose.translation() = center;
  const IniEntry& material = s.Get("material");
  const auto it = materials.find(material.value);
  if (it == materials.end()) {
    std::string known;
    for (const auto& [name, voxel] : materials) known += (known.empty() ? "" : ", ") + name;
    material.Fail("unknown material (defined: " + known + ")");
  }
  shape.material = it->second;
  s.CheckAllConsumed();
  return shape;
}

// --------------------------------------------------------------------------------- regions

// World-frame bounds of a grid.
Eigen::AlignedBox3d GridBounds(const grid::GridGeometry& g) {
  Eigen::AlignedBox3d box;
  const Eigen::Vector3d extent = g.extent();
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? extent.x() : 0.0, (c & 2) ? extent.y() : 0.0, (c & 4) ? extent.z() : 0.0);
    box.extend(g.X_WG() * corner);
  }
  return box;
}

// A region box; it must lie inside the grid's bounds when the scenario has a grid (a mesh world
// without [pliant.grid] gets its grid later; ConvexRegionGrid::FromBoxes then rejects a region
// without free cells).
ScenarioRegion ReadRegion(const IniSection& s, const std::optional<ScenarioGrid>& grid) {
  s.MarkConsumed();
  ScenarioRegion r;
  r.name = NameAfter(s, kRegionPrefix);
  r.line = s.line();
  const IniEntry& min = s.Get("min");
  const IniEntry& max = s.Get("max");
  r.min = internal::AsVector3d(min);
  r.max = internal::AsVector3d(max);
  if (!(r.max.array() > r.min.array()).all()) max.Fail("max must exceed min " + Vec(r.min) + " on every axis");
  if (grid) {
    const Eigen::AlignedBox3d bounds = GridBounds(grid->geometry());
    const double slack = 1e-9;
    if ((r.min.array() < bounds.min().array() - slack).any())
      min.Fail("lies outside the grid bounds " + Vec(bounds.min()) + " .. " + Vec(bounds.max()));
    if ((r.max.array() > bounds.max().array() + slack).any())
      max.Fail("lies outside the grid bounds " + Vec(bounds.min()) + " .. " + Vec(bounds.max()));
  }
  s.CheckAllConsumed();
  return r;
}

// ------------------------------------------------------------------------------------ grid

// A cell edge or point spacing: finite, > 0 and at least 1 nm (the grid's own limit).
double ReadResolution(const IniEntry& resolution) {
  const double r = resolution.AsDouble();
  if (r <= 0.0) resolution.Fail("resolution must be > 0");
  if (r < 1e-9) resolution.Fail("resolution must be >= 1e-9 m");
  return r;
}

ScenarioGrid ReadGrid(const IniSection& s) {
  ScenarioGrid g;
  const IniEntry& resolution = s.Get("resolution");
  g.resolution = ReadResolution(resolution);
  if (const IniEntry* mb = s.Find("max_memory_mb")) {
    const int v = mb->AsInt();
    if (v <= 0) mb->Fail("max_memory_mb must be > 0");
    g.max_memory_bytes = static_cast<std::size_t>(v) << 20;
  }
  const IniEntry* dims = s.Find("dims");
  const IniEntry* min = s.Find("min");
  const IniEntry* max = s.Find("max");
  const IniEntry* blame = dims;
  if (dims != nullptr && (min != nullptr || max != nullptr)) dims->Fail("give either dims or min and max, not both");
  if (dims != nullptr) {
    const std::vector<int> d = dims->AsInts(3);
    g.dims = Eigen::Vector3i(d[0], d[1], d[2]);
    if (g.dims.minCoeff() < 1) dims->Fail("every dimension must be >= 1");
    if (const IniEntry* origin = s.Find("origin")) g.X_WG.translation() = internal::AsVector3d(*origin);
    if (const IniEntry* rpy = s.Find("rpy")) g.X_WG.linear() = internal::RollPitchYaw(internal::AsVector3d(*rpy));
  } else if (min != nullptr || max != nullptr) {
    const Eigen::Vector3d lo = internal::AsVector3d(s.Get("min"));
    const Eigen::Vector3d hi = internal::AsVector3d(s.Get("max"));
    if (!(hi.array() > lo.array()).all()) max->Fail("max must exceed min " + Vec(lo) + " on every axis");
    if (const IniEntry* origin = s.Find("origin"))
      origin->Fail("origin cannot be combined with min/max (origin = min)");
    if (const IniEntry* rpy = s.Find("rpy")) rpy->Fail("rpy cannot be combined with min/max (use origin and dims)");
    g.X_WG.translation() = lo;
    for (int a = 0; a < 3; ++a) {
      const double cells = std::ceil((hi[a] - lo[a]) / g.resolution - 1e-9);
      if (!(cells <= static_cast<double>(std::numeric_limits<int>::max())))
        resolution.Fail("min/max at this resolution give more than 2^31 cells along an axis");
      g.dims[a] = std::max(1, static_cast<int>(cells));
    }
    blame = &resolution;
  } else {
    s.Fail("is missing required key 'dims' (or 'min' and 'max')");
  }
  CheckCells(*blame, g.dims, g.max_memory_bytes, "the grid");
  try {
    (void)g.geometry();
  } catch (const std::invalid_argument& e) {
    blame->Fail(e.what());
  }
  if (const IniEntry* oob = s.Find("out_of_bounds")) {
    static const std::vector<std::string> kChoices = {"free", "rigid", "infeasible"};
    g.out_of_bounds = deform::ParseOutOfBoundsPolicy(kChoices[oob->AsChoice(kChoices)]);
  }
  if (const IniEntry* padding = s.Find("padding")) {
    g.padding = padding->AsDouble();
    if (g.padding < 0.0) padding->Fail("padding must be >= 0");
  }
  s.CheckAllConsumed();
  return g;
}

// ------------------------------------------------------------------------------------ body

ScenarioBody ReadBodySection(const IniSection& s) {
  ScenarioBody b;
  b.resolution = ReadResolution(s.Get("resolution"));
  if (const IniEntry* e = s.Find("include_empty")) b.sampling.include_empty = e->AsBool();
  const IniEntry* lo = s.Find("lattice_min");
  const IniEntry* hi = s.Find("lattice_max");
  if ((lo == nullptr) != (hi == nullptr)) s.Fail("needs both lattice_min and lattice_max, or neither");
  if (lo != nullptr) {
    const std::vector<int> a = lo->AsInts(3), c = hi->AsInts(3);
    b.sampling.use_lattice_range = true;
    b.sampling.lattice_min = Eigen::Vector3i(a[0], a[1], a[2]);
    b.sampling.lattice_max = Eigen::Vector3i(c[0], c[1], c[2]);
    if (!(b.sampling.lattice_max.array() >= b.sampling.lattice_min.array()).all())
      hi->Fail("lattice_max must be >= lattice_min on every axis");
  }
  if (const IniEntry* e = s.Find("rotation_weight")) {
    if (e->value == "auto") {
      e->MarkConsumed();
      b.rotation_weight = 0.0;
    } else {
      b.rotation_weight = e->AsDouble();
      if (!(*b.rotation_weight > 0.0)) e->Fail("must be 'auto' or a weight > 0 (metres per radian)");
    }
  }
  s.CheckAllConsumed();
  return b;
}

// The lattice PointBody::FromShapes will allocate, checked against the cap before it does.
void CheckBodyLattice(const IniSection& body_section, const ScenarioBody& b, std::size_t max_bytes) {
  // The entry that sets the lattice's size: lattice_max when a range is given, else resolution.
  const IniEntry& blame = *body_section.Find(b.sampling.use_lattice_range ? "lattice_max" : "resolution");
  Eigen::Vector3i count;
  if (b.sampling.use_lattice_range) {
    const Eigen::Vector3i lo = b.sampling.lattice_min, hi = b.sampling.lattice_max;
    for (int a = 0; a < 3; ++a) {
      const std::int64_t n = std::int64_t(hi[a]) - lo[a] + 1;
      if (n > std::numeric_limits<int>::max()) blame.Fail("the body lattice is too large");
      count[a] = static_cast<int>(n);
    }
  } else {
    Eigen::AlignedBox3d bounds;
    for (const deform::MaterialShape& shape : b.shapes) bounds.extend(deform::ShapeBounds(shape, 0.0));
    for (int a = 0; a < 3; ++a) {
      const double n = std::ceil(bounds.max()[a] / b.resolution) - std::floor(bounds.min()[a] / b.resolution) + 3.0;
      if (!(n <= static_cast<double>(std::numeric_limits<int>::max())))
        blame.Fail("the body shapes at this resolution give more than 2^31 points along an axis");
      count[a] = static_cast<int>(n);
    }
  }
  CheckCells(blame, count, max_bytes, "the body lattice");
}

}  // namespace

double ScenarioRotationWeight(const Scenario& scenario, double body_radius) {
  if (!scenario.body || !scenario.body->rotation_weight) return 1.0;
  return *scenario.body->rotation_weight > 0.0 ? *scenario.body->rotation_weight : body_radius;
}

namespace internal {

deform::MaterialShape ReadScenarioShape(const IniSection& section, const std::string& prefix, deform::ShapeKind kind,
                                        const Scenario& scenario) {
  return ReadShape(section, prefix, kind, MaterialsByName(scenario));
}

void ReadPliantSections(const IniFile& ini, ScenarioKind kind, Scenario* scenario,
                        std::vector<const IniSection*>* shape_sections) {
  const bool robot = kind == ScenarioKind::kRobot;
  MaterialMap materials;
  ReadMaterials(ini, scenario, &materials);
  if (!robot) scenario->meshes = ReadMeshes(ini, scenario->problem, materials);

  const IniSection* grid = ini.FindSection("pliant.grid");
  if (grid != nullptr)
    scenario->grid = ReadGrid(*grid);
  else if (robot || scenario->problem.world.empty())
    throw ConfigError(ini.name() + ": missing required section [pliant.grid]" +
                          (robot ? std::string() : std::string(" (or a mesh 'world' in [problem])")),
                      ini.name(), 0);
  const std::size_t max_bytes =
      scenario->grid ? scenario->grid->max_memory_bytes : static_cast<std::size_t>(kDefaultMaxMemoryMb) << 20;

  const IniSection* body = ini.FindSection("pliant.body");
  if (body != nullptr && !robot) scenario->body = ReadBodySection(*body);

  // A robot's [pliant.sim] needs its axis count (start.q): LoadRobotScenario reads it.
  if (const IniSection* sim_section = robot ? nullptr : ini.FindSection("pliant.sim")) {
    scenario->simulation =
        ReadScenarioSimulation(*sim_section, model::RigidBodyPoseMap(scenario->problem.state_space).num_velocities(),
                               scenario->problem.threshold, std::filesystem::path(ini.name()).parent_path().string(),
                               ini.SectionsWithPrefix(kRegionPrefix).size());
  }

  if (const IniSection* probe_section = ini.FindSection("pliant.probe")) {
    if (robot) probe_section->Fail("is not supported in robot scenarios: the probe task is a rigid-body task");
    scenario->probe = ReadProbeTaskSection(*probe_section);
  }

  // Every other [pliant.*] section, in file order: shapes, or an error naming what is known.
  for (const IniSection* s : ini.SectionsWithPrefix("pliant.")) {
    const std::string& name = s->name();
    if (name == "pliant.grid" || name == "pliant.sim" || name == "pliant.probe" || StartsWith(name, kMaterialPrefix))
      continue;
    if (robot && (name == "pliant.robot" || StartsWith(name, kToolPrefix))) continue;  // the caller's
    const bool body_section = name == "pliant.body" || StartsWith(name, "pliant.body.");
    const bool mesh_section = name == "pliant.mesh" || StartsWith(name, "pliant.mesh.");
    if (robot && (body_section || mesh_section))
      s->Fail("is not used by robot scenarios: the arm's links are the body ([pliant.robot])");
    if (name == "pliant.body" || mesh_section) continue;  // ReadBodySection, internal::ReadMeshes
    if (StartsWith(name, kBodyBoxPrefix) || StartsWith(name, kBodyCylinderPrefix)) {
      if (!scenario->body) s->Fail("is a body shape, but the file has no [pliant.body] section");
      const bool box = StartsWith(name, kBodyBoxPrefix);
      scenario->body->shapes.push_back(ReadShape(*s, box ? kBodyBoxPrefix : kBodyCylinderPrefix,
                                                 box ? deform::ShapeKind::kBox : deform::ShapeKind::kCylinder,
                                                 materials));
    } else if (StartsWith(name, kRegionPrefix)) {
      if (robot)
        s->Fail("is not supported in robot scenarios: their [pliant.sim] labels free space by spatial segments");
      if (scenario->regions.size() == static_cast<std::size_t>(sim::kMaxConvexRegions))
        s->Fail("is region " + std::to_string(sim::kMaxConvexRegions + 1) + "; at most " +
                std::to_string(sim::kMaxConvexRegions) + " fit in the 64-bit cell masks");
      scenario->regions.push_back(ReadRegion(*s, scenario->grid));
    } else if (StartsWith(name, kBoxPrefix) || StartsWith(name, kCylinderPrefix)) {
      const bool box = StartsWith(name, kBoxPrefix);
      scenario->environment_shapes.push_back(ReadShape(*s, box ? kBoxPrefix : kCylinderPrefix,
                                                       box ? deform::ShapeKind::kBox : deform::ShapeKind::kCylinder,
                                                       materials));
      if (shape_sections != nullptr) shape_sections->push_back(s);
    } else {
      throw ConfigError(ini.name() + ":" + std::to_string(s->line()) + ": unknown section [" + name + "] (known: " +
                            (robot ? "pliant.robot, pliant.grid, pliant.material.NAME, pliant.box.NAME, "
                                     "pliant.cylinder.NAME, pliant.tool.box.NAME, pliant.tool.cylinder.NAME, "
                                     "pliant.sim)"
                                   : "pliant.grid, pliant.material.NAME, pliant.box.NAME, pliant.cylinder.NAME, "
                                     "pliant.body, pliant.body.box.NAME, pliant.body.cylinder.NAME, pliant.mesh, "
                                     "pliant.mesh.NODE, pliant.sim, pliant.region.NAME, pliant.probe)"),
                        ini.name(), s->line());
    }
  }
  if (robot) return;
  if (body != nullptr) {
    if (scenario->body->shapes.empty())
      body->Fail("needs at least one [pliant.body.box.NAME] or [pliant.body.cylinder.NAME] section");
    CheckBodyLattice(*body, *scenario->body, max_bytes);
  } else if (scenario->problem.robot.empty()) {
    throw ConfigError(ini.name() + ": missing required section [pliant.body] (or a mesh 'robot' in [problem])",
                      ini.name(), 0);
  }
}

}  // namespace internal

// ---------------------------------------------------------------------------------- public

Eigen::Isometry3d ScenarioPose::ToIsometry() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(theta, axis.normalized()).toRotationMatrix();
  X.translation() = position;
  return X;
}

Scenario ReadScenario(const IniFile& ini) {
  Scenario scenario;
  scenario.source = ini.name();
  scenario.problem = internal::ReadProblem(ini.GetSection("problem"));
  if (scenario.problem.name.empty()) scenario.problem.name = std::filesystem::path(ini.name()).stem().string();
  internal::ReadPliantSections(ini, internal::ScenarioKind::kRigidBody, &scenario);
  return scenario;
}

Scenario ParseScenario(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  IniFile ini = IniFile::Parse(text, name, internal::ScenarioIniOptions());
  ini.ApplyOverrides(overrides);
  Scenario scenario = ReadScenario(ini);
  ini.CheckAllConsumed();
  return scenario;
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  IniFile ini = IniFile::Load(path, internal::ScenarioIniOptions());
  ini.ApplyOverrides(overrides);
  Scenario scenario = ReadScenario(ini);
  ini.CheckAllConsumed();
  return scenario;
}

Scenario LoadOmplAppProblem(const std::string& path, const std::vector<std::string>& overrides) {
  IniFile ini = IniFile::Load(path, internal::ScenarioIniOptions());
  ini.ApplyOverrides(overrides);
  Scenario scenario = ReadScenario(ini);
  for (const char* section : {"benchmark", "planner"})
    if (const IniSection* s = ini.FindSection(section)) {
      s->MarkConsumed();
      for (const IniEntry& e : s->entries()) e.MarkConsumed();
    }
  ini.CheckAllConsumed();
  return scenario;
}

std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> BuildEnvironment(const Scenario& scenario) {
  if (!scenario.problem.world.empty()) return BuildMeshEnvironment(scenario, LoadScenarioMeshes(scenario), true);
  if (!scenario.grid) throw ConfigError(scenario.source + ": the scenario has no [pliant.grid]", scenario.source, 0);
  const ScenarioGrid& g = *scenario.grid;
  auto environment = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      g.geometry(), deform::DeformationVoxel::Empty(), g.max_memory_bytes);
  deform::RasterizeShapes(scenario.environment_shapes, g.padding, environment.get());
  return environment;
}

std::shared_ptr<deform::PointBody> BuildBody(const Scenario& scenario) {
  if (!scenario.problem.robot.empty()) return internal::BuildMeshBody(scenario, LoadScenarioMeshes(scenario));
  if (!scenario.body) throw ConfigError(scenario.source + ": the scenario has no [pliant.body]", scenario.source, 0);
  const ScenarioBody& b = *scenario.body;
  return std::make_shared<deform::PointBody>(deform::PointBody::FromShapes(b.shapes, b.resolution, b.sampling));
}

Eigen::AlignedBox3d PlanningVolume(const Scenario& scenario) {
  if (scenario.problem.volume) return *scenario.problem.volume;
  if (!scenario.grid && !scenario.problem.world.empty()) return LoadScenarioMeshes(scenario).world_bounds;
  if (!scenario.grid)
    throw ConfigError(scenario.source + ": no [problem] volume and no [pliant.grid] to bound the body position",
                      scenario.source, 0);
  return GridBounds(scenario.grid->geometry());
}

}  // namespace pliant::io
