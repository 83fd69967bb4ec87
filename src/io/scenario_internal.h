// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Helpers shared by the scenario reader's translation units (not installed, not API).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/io/ini_file.h>
#include <pliant/io/scenario.h>

namespace pliant::io::internal {

/// Parser options for scenario files: OMPL.app's [planner] keeps repeated keys.
inline IniParseOptions ScenarioIniOptions() {
  IniParseOptions options;
  options.repeated_key_sections = {"planner"};
  return options;
}

/// Three finite doubles as a vector.
inline Eigen::Vector3d AsVector3d(const IniEntry& entry) {
  const std::vector<double> v = entry.AsDoubles(3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

/// The value of an optional key that must be > 0, or `fallback` without it. @throws ConfigError.
inline double PositiveOr(const IniSection& section, const char* key, double fallback) {
  const IniEntry* e = section.Find(key);
  if (e == nullptr) return fallback;
  const double v = e->AsDouble();
  if (!(v > 0.0)) e->Fail("must be > 0");
  return v;
}

/// R = Rz(yaw) · Ry(pitch) · Rx(roll) for rpy = (roll, pitch, yaw), radians.
inline Eigen::Matrix3d RollPitchYaw(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Which scenario a file describes: a rigid body (io/scenario.h) or a robot (io/robot_scenario.h).
enum class ScenarioKind { kRigidBody, kRobot };

/// The one reader of the `[pliant.*]` sections (scenario.cc), in a single walk in file order:
/// materials, `[pliant.grid]`, environment shapes and, for kRigidBody, the body, its shapes and
/// the meshes (scenario->problem must be read first). kRobot leaves `[pliant.robot]` to the
/// caller and rejects body and mesh sections. `shape_sections`, if given, receives the section
/// of every environment shape, in the order of scenario->environment_shapes. @throws ConfigError.
void ReadPliantSections(const IniFile& ini, ScenarioKind kind, Scenario* scenario,
                        std::vector<const IniSection*>* shape_sections = nullptr);

/// Reads one shape section named `prefix` + NAME (center/size or min/max, radius/length, rpy,
/// material: one of scenario.materials or `empty`), as the environment's shapes are read.
/// Keys the caller reads itself must be marked consumed first. @throws ConfigError.
deform::MaterialShape ReadScenarioShape(const IniSection& section, const std::string& prefix, deform::ShapeKind kind,
                                        const Scenario& scenario);

/// Reads the [problem] section (scenario_problem.cc). @throws ConfigError.
ScenarioProblem ReadProblem(const IniSection& section);

/// Reads `[pliant.mesh]` and `[pliant.mesh.NODE]` (scenario_meshes.cc): nullopt without a
/// `robot` or `world` (then any such section is an error). @throws ConfigError.
std::optional<ScenarioMeshes> ReadMeshes(const IniFile& ini, const ScenarioProblem& problem,
                                         const std::map<std::string, deform::DeformationVoxel>& materials);

/// `[pliant.mesh] resolution`, else the grid's, else the longest world (or robot) side divided
/// by kDefaultMeshGridCells.
double EffectiveMeshResolution(const Scenario& scenario, const ScenarioMeshData& meshes);

/// The robot mesh sampled at the mesh resolution, rigid (scenario_meshes.cc).
std::shared_ptr<deform::PointBody> BuildMeshBody(const Scenario& scenario, const ScenarioMeshData& meshes);

}  // namespace pliant::io::internal
