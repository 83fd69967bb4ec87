// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Reader of `[pliant.probe]` (probe_task_section.h).
#include <pliant/io/probe_task_section.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "scenario_internal.h"

namespace pliant::io {
namespace {

constexpr const char* kPlanePrefix = "plane.";

}  // namespace

learning::ProbeTaskParams ReadProbeTaskSection(const IniSection& s) {
  s.MarkConsumed();
  learning::ProbeTaskParams p;
  p.probe_length = internal::PositiveOr(s, "length", p.probe_length);
  p.probe_radius = internal::PositiveOr(s, "radius", p.probe_radius);
  p.point_spacing = internal::PositiveOr(s, "spacing", p.point_spacing);
  if (const IniEntry* e = s.Find("mount_center")) p.mount_center = internal::AsVector3d(*e);
  p.mount_radius = internal::PositiveOr(s, "mount_radius", p.mount_radius);
  if (const IniEntry* e = s.Find("bounds_min")) p.position_bounds.min() = internal::AsVector3d(*e);
  if (const IniEntry* e = s.Find("bounds_max")) p.position_bounds.max() = internal::AsVector3d(*e);
  if (const IniEntry* e = s.Find("target")) p.target = internal::AsVector3d(*e);
  p.target_tolerance = internal::PositiveOr(s, "tolerance", p.target_tolerance);
  if (const IniEntry* e = s.Find("max_goal_attempts")) {
    p.max_goal_attempts = e->AsInt();
    if (p.max_goal_attempts < 1) e->Fail("must be >= 1");
  }
  // plane.NAME = px py pz nx ny nz, in file order.
  for (const IniEntry& e : s.entries()) {
    if (e.key.rfind(kPlanePrefix, 0) != 0) continue;
    e.MarkConsumed();
    if (e.key.size() == std::string(kPlanePrefix).size()) e.Fail("needs a name: plane.NAME");
    const std::vector<double> v = e.AsDoubles(6);
    learning::CollisionPlane plane;
    plane.point = Eigen::Vector3d(v[0], v[1], v[2]);
    plane.normal = Eigen::Vector3d(v[3], v[4], v[5]);
    if (!(plane.normal.norm() > 1e-12)) e.Fail("normal (the last three numbers) must be non-zero");
    p.collision_planes.push_back(plane);
  }
  s.CheckAllConsumed();
  try {
    p.Validate();
  } catch (const std::invalid_argument& error) {
    s.Fail(error.what());
  }
  return p;
}

}  // namespace pliant::io
