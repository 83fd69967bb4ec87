// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// `pliant validate`: every state of a path file checked by the scenario's validity checker
/// (exact FCL checks of rigid meshes included), each invalid one printed with what collides or
/// why it is infeasible, each valid one with its state cost. Reads OMPL.app `.path` files (one
/// state a line: SE(3) `x y z qx qy qz qw`, SE(2) `x y yaw`, R^3 `x y z`) and pliant's own
/// `path.csv` (`pliant plan --out`; rigid bodies or robots).
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/app/robot_problem.h>
#include <pliant/app/scenario_problem.h>
#include <pliant/core/number_parser.h>
#include <pliant/io/file_error.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/io/scenario.h>

#include "cli_support.h"
#include "commands.h"

namespace ob = ompl::base;

namespace pliant::cli {
namespace {

// The scenario's problem for checking states: an invalid start or goal is reported, not refused.
app::ProblemOptions CheckingOnly() {
  app::ProblemOptions options;
  options.check_start_and_goal = false;
  return options;
}

/// One path state as read: its line, and the numbers on it.
struct PathLine {
  int line = 0;
  std::vector<double> values;
};

/// The number rows of a path file: whitespace- (.path) or comma-separated (.csv, whose first
/// line is a header and whose first column is the index). Blank lines are skipped.
/// @throws FileError naming the file and line of anything that is not a number.
std::vector<PathLine> ReadPathFile(const std::string& path, std::string* header) {
  std::ifstream in(path);
  if (!in) throw io::FileError(path, "cannot open the path file");
  const bool csv = path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
  std::vector<PathLine> rows;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (csv && line == 1) {
      *header = text;
      continue;
    }
    PathLine row{line, {}};
    std::string field;
    const auto flush = [&]() {
      if (field.empty()) return;
      const std::optional<double> v = core::ParseDouble(field);
      if (!v) throw io::FileError(path, "line " + std::to_string(line) + ": '" + field + "' is not a number");
      row.values.push_back(*v);
      field.clear();
    };
    for (char c : text) {
      if (csv ? c == ',' : (c == ' ' || c == '\t')) {
        if (csv && field.empty())
          throw io::FileError(path, "line " + std::to_string(line) + ": empty field");
        flush();
      } else {
        field += c;
      }
    }
    flush();
    if (!row.values.empty()) rows.push_back(std::move(row));
  }
  if (rows.empty()) throw io::FileError(path, "the path file holds no states");
  return rows;
}

[[noreturn]] void FailAtLine(const std::string& path, int line, const std::string& problem) {
  throw io::FileError(path, "line " + std::to_string(line) + ": " + problem);
}

/// A rigid body's pose from a row: a .path row in the space's OMPL.app layout, or a path.csv
/// row (index, x, y, z, qw, qx, qy, qz, …).
Eigen::Isometry3d RigidPose(const PathLine& row, model::RigidBodySpace space, bool csv, double plane_z,
                            const std::string& path) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const std::vector<double>& v = row.values;
  if (csv) {
    if (v.size() < 8) FailAtLine(path, row.line, "expected index,x,y,z,qw,qx,qy,qz,… (" + std::to_string(v.size()) + " values)");
    X.translation() << v[1], v[2], v[3];
    q = Eigen::Quaterniond(v[4], v[5], v[6], v[7]);
  } else if (space == model::RigidBodySpace::kSE3) {
    if (v.size() != 7) FailAtLine(path, row.line, "an SE(3) state is x y z qx qy qz qw, got " + std::to_string(v.size()) + " values");
    X.translation() << v[0], v[1], v[2];
    q = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
  } else if (space == model::RigidBodySpace::kSE2) {
    if (v.size() != 3) FailAtLine(path, row.line, "an SE(2) state is x y yaw, got " + std::to_string(v.size()) + " values");
    X.translation() << v[0], v[1], plane_z;
    q = Eigen::Quaterniond(Eigen::AngleAxisd(v[2], Eigen::Vector3d::UnitZ()));
  } else {
    if (v.size() != 3) FailAtLine(path, row.line, "an R^3 state is x y z, got " + std::to_string(v.size()) + " values");
    X.translation() << v[0], v[1], v[2];
  }
  // Files print quaternions to a few digits: accept a norm within 1e-3 of 1 and normalise.
  if (!(std::abs(q.norm() - 1.0) < 1e-3)) FailAtLine(path, row.line, "the quaternion's norm is not 1");
  X.linear() = q.normalized().toRotationMatrix();
  return X;
}

/// Which coordinates of `state` leave the bounds of its (SE(2), SE(3) or R^n) space, e.g.
/// "x = 620 outside [0, 610.5]"; the generic reason for other spaces.
std::string DescribeOutOfBounds(const ob::StateSpace& space, const ob::State* state) {
  const ob::RealVectorBounds* bounds = nullptr;
  std::vector<double> values;
  if (const auto* se2 = dynamic_cast<const ob::SE2StateSpace*>(&space)) {
    bounds = &se2->getBounds();
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    values = {s->getX(), s->getY()};
    if (std::abs(s->getYaw()) > M_PI) return "yaw = " + FormatNumber(s->getYaw()) + " outside [-pi, pi]";
  } else if (const auto* se3 = dynamic_cast<const ob::SE3StateSpace*>(&space)) {
    bounds = &se3->getBounds();
    const auto* s = state->as<ob::SE3StateSpace::StateType>();
    values = {s->getX(), s->getY(), s->getZ()};
  } else if (const auto* rn = dynamic_cast<const ob::RealVectorStateSpace*>(&space)) {
    bounds = &rn->getBounds();
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    values.assign(s->values, s->values + rn->getDimension());
  }
  std::string out;
  if (bounds != nullptr)
    for (std::size_t k = 0; k < values.size() && k < bounds->low.size(); ++k)
      if (values[k] < bounds->low[k] || values[k] > bounds->high[k])
        out += std::string(out.empty() ? "" : ", ") + (values.size() <= 3 ? std::string(1, "xyz"[k]) : "q" + std::to_string(k)) +
               " = " + FormatNumber(values[k]) + " outside [" + FormatNumber(bounds->low[k]) + ", " +
               FormatNumber(bounds->high[k]) + "]";
  return out.empty() ? "(its rotation is not normalised)" : out;
}

/// What validate reports of one state.
struct StateVerdict {
  int line = 0;
  bool valid = true;
  std::string reason;  // invalid: what collides / why
  double cost = 0.0;   // valid: the state cost
};

/// Checks each state (bounds, then the validity checker) and explains the invalid ones.
template <typename Problem>
std::vector<StateVerdict> CheckStates(const Problem& problem, const std::vector<PathLine>& rows,
                                      const std::function<void(const PathLine&, ob::State*)>& fill) {
  const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
  const ompl_bridge::StateCostModel checked = problem.checked(), cost = problem.cost();
  std::vector<StateVerdict> verdicts;
  ob::ScopedState<> state(si);
  for (const PathLine& row : rows) {
    StateVerdict v;
    v.line = row.line;
    fill(row, state.get());
    // A yaw of exactly pi (OMPL.app prints its goal so) is -pi in OMPL's SO(2), [-pi, pi).
    if (dynamic_cast<const ob::SE2StateSpace*>(si->getStateSpace().get()) != nullptr) {
      auto* se2 = state->as<ob::SE2StateSpace::StateType>();
      if (se2->getYaw() >= M_PI) se2->setYaw(se2->getYaw() - 2.0 * M_PI);
    }
    const Eigen::VectorXd q = checked.Configuration(state.get());
    if (!si->satisfiesBounds(state.get())) {
      v.valid = false;
      v.reason = "is outside the state space bounds: " + DescribeOutOfBounds(*si->getStateSpace(), state.get());
    } else if (!si->isValid(state.get())) {
      v.valid = false;
      v.reason = problem.ExplainInvalid(q);
    } else {
      v.cost = cost.model().EvaluateState(q).cost;
    }
    verdicts.push_back(v);
  }
  return verdicts;
}

}  // namespace

int RunValidate(const ValidateOptions& options, const std::string& argv0) {
  ompl::RNG::setSeed(1);  // nothing random is used; keeps OMPL quiet about seeding
  RouteOmplLogToStderr(false);
  const std::string scenario_path =
      options.scenario.empty() ? FindBundledScenario(kDefaultScenario, argv0) : options.scenario;
  std::string header;
  const std::vector<PathLine> rows = ReadPathFile(options.path, &header);
  const bool csv = !header.empty();
  std::vector<StateVerdict> verdicts;
  std::string name;
  if (io::IsRobotScenario(scenario_path)) {
    const io::RobotScenario scenario = io::LoadRobotScenario(scenario_path, options.defines);
    name = scenario.name;
    const app::RobotProblem problem = app::MakeRobotProblem(scenario, CheckingOnly());
    if (!csv) throw io::FileError(options.path, "a robot path must be a path.csv (index,q0,q1,…)");
    const int n = problem.tree->num_positions();
    verdicts = CheckStates(problem, rows, [&](const PathLine& row, ob::State* state) {
      if (static_cast<int>(row.values.size()) != n + 1)
        FailAtLine(options.path, row.line,
               "expected index and " + std::to_string(n) + " joint positions, got " + std::to_string(row.values.size()) +
                   " values");
      problem.map->FromConfiguration(Eigen::Map<const Eigen::VectorXd>(row.values.data() + 1, n), state);
    });
  } else {
    const io::Scenario scenario = io::LoadOmplAppProblem(scenario_path, options.defines);
    name = scenario.problem.name;
    const app::DeformationProblem problem = app::MakeDeformationProblem(scenario, CheckingOnly());
    verdicts = CheckStates(problem, rows, [&](const PathLine& row, ob::State* state) {
      problem.map.FromPose(
          RigidPose(row, scenario.problem.state_space, csv, problem.map.plane_z(), options.path), state);
    });
  }

  int invalid = 0;
  nlohmann::json states = nlohmann::json::array();
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const StateVerdict& v = verdicts[i];
    invalid += v.valid ? 0 : 1;
    nlohmann::json s = {{"index", i}, {"line", v.line}, {"valid", v.valid}};
    if (v.valid) s["cost"] = v.cost;
    else s["reason"] = v.reason;
    states.push_back(s);
  }
  if (options.json) {
    std::cout << nlohmann::json{{"scenario", name},
                                {"scenario_file", scenario_path},
                                {"path_file", options.path},
                                {"states", verdicts.size()},
                                {"invalid_states", invalid},
                                {"valid", invalid == 0},
                                {"per_state", states}}
                     .dump()
              << std::endl;
  } else {
    std::cout << "scenario   " << name << " (" << scenario_path << ")\npath       " << options.path << ", "
              << verdicts.size() << " states\n";
    for (std::size_t i = 0; i < verdicts.size(); ++i)
      if (!verdicts[i].valid)
        std::cout << "invalid    state " << i << " (line " << verdicts[i].line << ") " << verdicts[i].reason << "\n";
      else if (options.costs)
        std::cout << "valid      state " << i << " (line " << verdicts[i].line << "), cost "
                  << FormatNumber(verdicts[i].cost) << "\n";
    std::cout << "result     " << (invalid == 0 ? "every state is valid" : std::to_string(invalid) + " invalid states")
              << "\n";
  }
  return invalid == 0 ? 0 : 2;
}

}  // namespace pliant::cli
