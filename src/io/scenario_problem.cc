// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The [problem] section of a scenario: OMPL.app's keys, state-space inference, volume checks.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "scenario_internal.h"

namespace pliant::io::internal {
namespace {

const char* const kAxes[3] = {"x", "y", "z"};

// The first n components: "v" for n = 1, else "(a, b[, c])".
std::string Format(const Eigen::Vector3d& v, int n) {
  std::ostringstream out;
  if (n > 1) out << '(';
  for (int a = 0; a < n; ++a) out << (a > 0 ? ", " : "") << v[a];
  if (n > 1) out << ')';
  return out.str();
}

// Reads start.* or goal.* for the given state space; keys the space does not use are errors.
ScenarioPose ReadPose(const IniSection& s, const std::string& prefix, RigidBodySpace kind) {
  const auto forbid = [&](const std::string& key) {
    if (const IniEntry* e = s.Find(prefix + "." + key))
      e->Fail(std::string("not used with statespace ") + ToString(kind));
  };
  ScenarioPose pose;
  pose.position.x() = s.Get(prefix + ".x").AsDouble();
  pose.position.y() = s.Get(prefix + ".y").AsDouble();
  if (kind == RigidBodySpace::kSE2) {
    forbid("z");
  } else {
    pose.position.z() = s.Get(prefix + ".z").AsDouble();
  }
  if (kind == RigidBodySpace::kSE3) {
    for (int a = 0; a < 3; ++a) pose.axis[a] = s.Get(prefix + ".axis." + kAxes[a]).AsDouble();
    if (!(pose.axis.norm() > 1e-12)) s.Find(prefix + ".axis.x")->Fail("the rotation axis must be non-zero");
    pose.axis.normalize();
  } else {
    for (const char* a : kAxes) forbid(std::string("axis.") + a);
  }
  if (kind == RigidBodySpace::kTranslation3) {
    forbid("theta");
  } else {
    pose.theta = s.Get(prefix + ".theta").AsDouble();
  }
  return pose;
}

RigidBodySpace ReadStateSpace(const IniSection& s) {
  if (const IniEntry* e = s.Find("statespace"))
    return static_cast<RigidBodySpace>(e->AsChoice({"r3", "se2", "se3"}));
  // OMPL.app's rule: SE(3) if the axis keys are present, SE(2) if there is no z either.
  for (const char* pose : {"start", "goal"})
    for (const char* a : kAxes)
      if (s.Has(std::string(pose) + ".axis." + a)) return RigidBodySpace::kSE3;
  if (s.Has("start.z") || s.Has("goal.z"))
    s.Fail("cannot infer the state space: start.z/goal.z without axis keys; set statespace = r3, or give "
           "start.axis.* and start.theta for SE(3)");
  return RigidBodySpace::kSE2;
}

void ReadVolume(const IniSection& s, ScenarioProblem* p) {
  bool any = false;
  for (const char* side : {"min", "max"})
    for (const char* a : kAxes) any = any || s.Has(std::string("volume.") + side + "." + a);
  if (!any) return;
  const int n = p->state_space == RigidBodySpace::kSE2 ? 2 : 3;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  for (int a = 0; a < n; ++a) {
    lo[a] = s.Get(std::string("volume.min.") + kAxes[a]).AsDouble();
    const IniEntry& max = s.Get(std::string("volume.max.") + kAxes[a]);
    hi[a] = max.AsDouble();
    if (!(hi[a] > lo[a])) max.Fail("must exceed volume.min." + std::string(kAxes[a]) + " = " + Format(lo, 1));
  }
  if (n == 2) {
    for (const char* key : {"volume.min.z", "volume.max.z"})
      if (const IniEntry* e = s.Find(key)) e->Fail("not used with statespace se2");
  }
  p->volume = Eigen::AlignedBox3d(lo, hi);
  for (const auto& [name, pose] : {std::make_pair("start", &p->start), std::make_pair("goal", &p->goal)}) {
    for (int a = 0; a < n; ++a) {
      if (pose->position[a] >= lo[a] && pose->position[a] <= hi[a]) continue;
      std::ostringstream out;
      out << name << " position " << Format(pose->position, n) << " lies outside the volume [" << Format(lo, n)
          << ", " << Format(hi, n) << "]";
      s.Find(std::string(name) + "." + kAxes[a])->Fail(out.str());
    }
  }
}

}  // namespace

ScenarioProblem ReadProblem(const IniSection& s) {
  ScenarioProblem p;
  if (const IniEntry* e = s.Find("name")) p.name = e->value;
  if (const IniEntry* e = s.Find("robot")) p.robot = e->AsString();
  if (const IniEntry* e = s.Find("world")) p.world = e->AsString();
  if (const IniEntry* e = s.Find("objective")) p.objective = e->AsString();
  if (const IniEntry* e = s.Find("control")) p.control = e->AsString();
  if (const IniEntry* e = s.Find("objective.threshold")) p.objective_threshold = e->AsDouble();
  if (const IniEntry* e = s.Find("turningradius")) {
    p.turning_radius = e->AsDouble();
    if (*p.turning_radius <= 0.0) e->Fail("turningradius must be > 0");
  }
  if (const IniEntry* e = s.Find("solution_length")) (void)e->AsDouble();  // declared but unused by OMPL.app
  if (const IniEntry* e = s.Find("threshold")) {
    p.threshold = e->AsDouble();
    if (p.threshold < 0.0) e->Fail("threshold must be >= 0");
  }
  // OMPL SpaceInformation parameters that OMPL.app forwards from [problem].
  if (const IniEntry* e = s.Find("longest_valid_segment_fraction")) {
    const double v = e->AsDouble();
    if (!(v > 0.0 && v <= 1.0)) e->Fail("must be in (0, 1]");
    p.ompl_context.emplace_back(e->key, e->value);
  }
  if (const IniEntry* e = s.Find("valid_segment_count_factor")) {
    if (e->AsInt() < 1) e->Fail("must be >= 1");
    p.ompl_context.emplace_back(e->key, e->value);
  }
  if (const IniEntry* e = s.Find("projection.cellsize_factor")) {
    if (!(e->AsDouble() > 0.0)) e->Fail("must be > 0");
    p.ompl_context.emplace_back(e->key, e->value);
  }
  if (const IniEntry* e = s.Find("sampler")) {
    (void)e->AsChoice({"uniform", "gaussian", "obstacle_based", "max_clearance", "bridge_test"});
    p.ompl_context.emplace_back(e->key, e->value);
  }
  p.state_space = ReadStateSpace(s);
  p.start = ReadPose(s, "start", p.state_space);
  p.goal = ReadPose(s, "goal", p.state_space);
  ReadVolume(s, &p);
  s.CheckAllConsumed();
  return p;
}

}  // namespace pliant::io::internal
