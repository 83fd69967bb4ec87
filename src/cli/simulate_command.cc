// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// `pliant simulate`: particles of the compliant controller toward one target through contact
/// (sim::SimulateParticles over app::MakeSimulationProblem), their outcome distribution, and
/// the particles' final configurations (CSV) and trajectories (SVG).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <pliant/app/simulation_problem.h>
#include <pliant/core/parallel_for.h>
#include <pliant/sim/simulate_particles.h>

#include "cli_support.h"
#include "command_line.h"
#include "commands.h"
#include "scene_drawing.h"

namespace pliant::cli {
namespace {

// --from / --to: one number per coordinate of the problem (an SE(3) quaternion is normalised).
Eigen::VectorXd ParseConfiguration(const std::string& option, const std::string& text,
                                   const app::SimulationProblem& problem) {
  const std::vector<double> v = ParseNumberList(option, text);
  const std::vector<std::string>& names = problem.coordinates;
  if (v.size() != names.size()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ",") + n;
    throw ArgumentError(option + " '" + text + "': a configuration of " + problem.name + " has " +
                        std::to_string(names.size()) + " coordinates (" + list + "), got " + std::to_string(v.size()));
  }
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  if (problem.quaternion) {
    const double norm = q.tail<4>().norm();
    if (!(norm > 1e-9)) throw ArgumentError(option + " '" + text + "': the quaternion qx,qy,qz,qw is zero");
    q.tail<4>() /= norm;
  }
  return q;
}

// RMS configuration distance of the finals to their medoid (over the first 1000 particles).
double Spread(const model::CostModel& robot, const std::vector<sim::SimulationResult>& results) {
  const std::size_t n = std::min<std::size_t>(results.size(), 1000);
  std::size_t medoid = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < n; ++j) sum += robot.Distance(results[i].q, results[j].q);
    if (sum < best) best = sum, medoid = i;
  }
  double squares = 0.0;
  for (const sim::SimulationResult& r : results) squares += std::pow(robot.Distance(r.q, results[medoid].q), 2);
  return std::sqrt(squares / static_cast<double>(results.size()));
}

void WriteParticlesCsv(const std::vector<sim::SimulationResult>& results, const std::vector<std::string>& names,
                       const model::CostModel& robot, const Eigen::VectorXd& target, std::ostream& out) {
  out << "particle,reached,stuck,contact,stop,control_steps,resolver_iterations,distance_to_target";
  for (const std::string& n : names) out << ',' << n;
  out << '\n' << std::setprecision(9);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const sim::SimulationResult& r = results[i];
    out << i << ',' << r.reached << ',' << r.stuck << ',' << r.contact << ',' << sim::StopName(r.stop) << ','
        << r.control_steps << ',' << r.resolver_iterations << ',' << robot.Distance(r.q, target);
    for (Eigen::Index k = 0; k < r.q.size(); ++k) out << ',' << r.q[k];
    out << '\n';
  }
}

// Top, front and side views: the traced body origin's trajectory of (at most 100) particles and the
// body's outline at each one's end.
void WriteTrajectoriesSvg(const app::SimulationProblem& problem, const std::vector<sim::SimulationResult>& results,
                          const std::string& title, std::ostream& out) {
  const model::CostModel& robot = *problem.robot;
  const std::size_t stride = std::max<std::size_t>(1, results.size() / 100);
  std::vector<std::vector<Eigen::Vector3d>> traces, outlines;
  for (std::size_t i = 0; i < results.size(); i += stride) {
    traces.emplace_back();
    for (const Eigen::VectorXd& q : results[i].trajectory)
      traces.back().push_back(robot.BodyPoses(q)[static_cast<std::size_t>(problem.trace_body)].translation());
    outlines.emplace_back();
    const std::vector<Eigen::Isometry3d> poses = robot.BodyPoses(results[i].q);
    for (int b = 0; b < robot.num_bodies(); ++b)
      if (const deform::DeformationCostModel* m = robot.body_model(b))
        for (int k = 0; k < m->body().size(); ++k)
          if (m->body().material(k).is_material()) outlines.back().push_back(poses[b] * m->body().point(k));
  }
  WriteSceneSvgTraces(robot.environment(), outlines, traces, title, out);
}

}  // namespace

int RunSimulate(const SimulateOptions& options) {
  std::vector<std::string> defines = options.defines;
  if (!options.noise.empty()) defines.push_back("pliant.sim:noise=" + options.noise);
  const app::SimulationProblem problem = app::LoadSimulationProblem(options.scenario, defines);
  const Eigen::VectorXd from =
      options.from.empty() ? problem.start : ParseConfiguration("--from", options.from, problem);
  const Eigen::VectorXd to = options.to.empty() ? problem.goal : ParseConfiguration("--to", options.to, problem);
  const int particles = options.particles > 0 ? options.particles : problem.particles;
  const int threads = options.threads > 0 ? options.threads : core::HardwareThreads();

  sim::ContactSimulatorParams params = problem.simulator->params();
  params.record_trajectory = !options.out_dir.empty();
  const sim::ContactSimulator simulator(problem.robot, problem.simulator->normals_ptr(), params);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<sim::SimulationResult> results =
      sim::SimulateParticles(simulator, {from}, to, particles, problem.noise, options.seed, threads);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  int reached = 0, stuck = 0, contact = 0;
  std::vector<double> distances;
  for (const sim::SimulationResult& r : results) {
    reached += r.reached;
    stuck += r.stuck;
    contact += r.contact;
    distances.push_back(problem.robot->Distance(r.q, to));
  }
  std::sort(distances.begin(), distances.end());
  const double n = static_cast<double>(particles);
  const double spread = Spread(*problem.robot, results);
  const std::string& noise = problem.noise_model;

  nlohmann::json result = {{"scenario", problem.name},
                           {"scenario_file", options.scenario},
                           {"particles", particles},
                           {"noise", noise},
                           {"seed", options.seed},
                           {"threads", threads},
                           {"from", std::vector<double>(from.data(), from.data() + from.size())},
                           {"to", std::vector<double>(to.data(), to.data() + to.size())},
                           {"reached_fraction", reached / n},
                           {"stuck_fraction", stuck / n},
                           {"contact_fraction", contact / n},
                           {"final_spread", spread},
                           {"median_distance_to_target", distances[distances.size() / 2]},
                           {"seconds", seconds},
                           {"simulations_per_second", seconds > 0.0 ? n / seconds : 0.0}};
  if (!options.out_dir.empty()) {
    CreateOutputFolder(options.out_dir);
    WriteFileAtomically(options.out_dir + "/particles.csv", [&](std::ostream& out) {
      WriteParticlesCsv(results, problem.coordinates, *problem.robot, to, out);
    });
    std::ostringstream title;
    title << problem.name << ": " << particles << " particles, noise " << noise << ", reached " << reached << ", stuck "
          << stuck;
    WriteFileAtomically(options.out_dir + "/trajectories.svg",
                        [&](std::ostream& out) { WriteTrajectoriesSvg(problem, results, title.str(), out); });
    result["out_dir"] = options.out_dir;
  }
  if (options.json) {
    std::cout << result.dump() << std::endl;
    return 0;
  }
  std::cout << "scenario   " << problem.name << " (" << options.scenario << ")\n"
            << "particles  " << particles << ", noise " << noise << ", seed " << options.seed << ", " << threads
            << " threads\n"
            << "reached    " << reached << " (" << FormatNumber(100.0 * reached / n) << " %)\n"
            << "stuck      " << stuck << " (" << FormatNumber(100.0 * stuck / n) << " %)\n"
            << "contact    " << contact << " (" << FormatNumber(100.0 * contact / n) << " %)\n"
            << "spread     " << FormatNumber(spread) << " (RMS distance of the final configurations to their medoid)\n"
            << "distance   " << FormatNumber(distances[distances.size() / 2]) << " median to the target\n"
            << "time       " << FormatNumber(seconds) << " s, " << FormatNumber(n / std::max(seconds, 1e-12))
            << " simulations/s\n";
  if (!options.out_dir.empty()) std::cout << "wrote      " << options.out_dir << "/{particles.csv,trajectories.svg}\n";
  return 0;
}

}  // namespace pliant::cli
