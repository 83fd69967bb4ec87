// SPDX-License-Identifier: BSD-3-Clause
// `pliant pareto`: the A* Pareto sweep of a scenario (planning::RunParetoSweep), its path classes
// and front, as a table, CSV files, a scatter plot and one scene picture per class.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <pliant/io/scenario.h>
#include <pliant/io/scenario_assets.h>
#include <pliant/planning/pareto_sweep.h>

#include "cli_support.h"
#include "command_line.h"
#include "commands.h"
#include "scene_drawing.h"

namespace pliant::cli {
namespace {

const char* const kClassColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                     "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};

std::string StatusName(planning::DeformationAStarStatus s) {
  using S = planning::DeformationAStarStatus;
  switch (s) {
    case S::kSolved: return "solved";
    case S::kNoPath: return "no_path";
    case S::kStartInfeasible: return "start_infeasible";
    case S::kGoalInfeasible: return "goal_infeasible";
    case S::kTerminated: return "terminated";
  }
  return "unknown";
}

// The lattice state of a scenario pose: its cell, and for SE(2) the nearest yaw index, whose
// plane must be at a cell-centre height (the lattice has no other heights).
planning::LatticeState Snap(const planning::DeformationAStar& astar, const io::ScenarioPose& pose,
                            const std::string& what, const std::string& file) {
  const grid::GridGeometry& g = astar.model().environment().geometry();
  const std::optional<grid::GridIndex> cell = g.WorldToIndex(pose.position);
  if (!cell) {
    std::ostringstream out;
    out << file << ": the " << what << " (" << pose.position.transpose() << ") lies outside the grid";
    throw ArgumentError(out.str());
  }
  planning::LatticeState s{*cell, 0};
  if (astar.params().lattice == planning::LatticeKind::kSE2) {
    s.yaw_index = static_cast<int>(std::lround(pose.theta / astar.params().yaw_step));
    const double dz = std::abs(g.CellCenter(*cell).z() - pose.position.z());
    if (dz > 1e-9 * g.resolution())
      throw ArgumentError(file + ": the se2 plane z = " + FormatNumber(pose.position.z()) +
                                  " is not at a cell-centre height (the lattice needs z = " +
                                  FormatNumber(g.CellCenter(*cell).z()) + ")");
    if (!astar.IsLatticeState(s))
      throw ArgumentError(file + ": the " + what + " yaw " + FormatNumber(pose.theta) +
                                  " is beyond the lattice's yaw limit");
  }
  return s;
}

// "Nice" axis ticks (1, 2, 5 × 10^k) covering [lo, hi].
std::vector<double> Ticks(double lo, double hi) {
  const double raw = (hi - lo) / 6.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) ticks.push_back(t == 0.0 ? 0.0 : t);
  return ticks;
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// Deformation cost against length, one dot per run coloured by class, the front as a line
// through ringed dots, and a legend of the classes.
void WriteParetoSvg(const planning::ParetoSweepResult& r, const std::string& title, std::ostream& out) {
  const double width = 860, height = 560, left = 80, right = 300, top = 50, bottom = 70;
  const double pw = width - left - right, ph = height - top - bottom;
  double lmin = INFINITY, lmax = -INFINITY, dmin = 0.0, dmax = -INFINITY;
  for (const auto& run : r.runs) {
    if (!run.result.solved()) continue;
    lmin = std::min(lmin, run.result.length_cells);
    lmax = std::max(lmax, run.result.length_cells);
    dmax = std::max(dmax, run.result.deformation_cost);
  }
  if (!std::isfinite(lmin)) {  // nothing solved: an empty frame
    lmin = 0.0;
    lmax = 1.0;
    dmax = 1.0;
  }
  const double lpad = std::max(0.05 * (lmax - lmin), 0.5);
  lmin -= lpad;
  lmax += lpad;
  dmax = dmax > 0.0 ? 1.08 * dmax : 1.0;
  const auto X = [&](double l) { return left + (l - lmin) / (lmax - lmin) * pw; };
  const auto Y = [&](double d) { return top + ph - (d - dmin) / (dmax - dmin) * ph; };
  out << std::fixed << std::setprecision(2);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<text x=\"" << left << "\" y=\"28\" font-size=\"15\">" << Escape(title) << "</text>\n";
  out << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"#333\"/>\n";
  for (double t : Ticks(lmin, lmax)) {
    out << "<line x1=\"" << X(t) << "\" y1=\"" << top + ph << "\" x2=\"" << X(t) << "\" y2=\"" << top + ph + 5
        << "\" stroke=\"#333\"/><line x1=\"" << X(t) << "\" y1=\"" << top << "\" x2=\"" << X(t) << "\" y2=\""
        << top + ph << "\" stroke=\"#eee\"/><text x=\"" << X(t) << "\" y=\"" << top + ph + 20
        << "\" text-anchor=\"middle\">" << FormatNumber(t) << "</text>\n";
  }
  for (double t : Ticks(dmin, dmax)) {
    out << "<line x1=\"" << left - 5 << "\" y1=\"" << Y(t) << "\" x2=\"" << left << "\" y2=\"" << Y(t)
        << "\" stroke=\"#333\"/><line x1=\"" << left << "\" y1=\"" << Y(t) << "\" x2=\"" << left + pw << "\" y2=\""
        << Y(t) << "\" stroke=\"#eee\"/><text x=\"" << left - 8 << "\" y=\"" << Y(t) + 4
        << "\" text-anchor=\"end\">" << FormatNumber(t) << "</text>\n";
  }
  out << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 25
      << "\" text-anchor=\"middle\">path length (cells)</text>\n<text transform=\"translate(22," << top + ph / 2
      << ") rotate(-90)\" text-anchor=\"middle\">deformation cost (sum of state costs)</text>\n";
  // The front, by length.
  out << "<polyline fill=\"none\" stroke=\"#444\" stroke-dasharray=\"5,3\" points=\"";
  for (std::size_t i : r.front) out << X(r.runs[i].result.length_cells) << ',' << Y(r.runs[i].result.deformation_cost) << ' ';
  out << "\"/>\n";
  for (const auto& run : r.runs) {
    if (!run.result.solved()) continue;
    const char* colour = kClassColours[static_cast<std::size_t>(run.path_class) % 10];
    out << "<circle cx=\"" << X(run.result.length_cells) << "\" cy=\"" << Y(run.result.deformation_cost) << "\" r=\""
        << (run.on_front ? 6 : 4) << "\" fill=\"" << colour << "\" fill-opacity=\"0.8\""
        << (run.on_front ? " stroke=\"black\" stroke-width=\"1.5\"" : "") << "><title>p " << run.p << ", class "
        << run.path_class << "</title></circle>\n";
  }
  // Legend.
  const double lx = left + pw + 20;
  double ly = top + 10;
  out << "<text x=\"" << lx << "\" y=\"" << ly << "\" font-weight=\"bold\">path classes</text>\n";
  for (std::size_t c = 0; c < r.classes.size(); ++c) {
    ly += 22;
    const auto& k = r.classes[c];
    out << "<circle cx=\"" << lx + 6 << "\" cy=\"" << ly - 4 << "\" r=\"5\" fill=\"" << kClassColours[c % 10]
        << "\"/><text x=\"" << lx + 18 << "\" y=\"" << ly << "\">" << c << ": p " << FormatNumber(k.min_p) << "–"
        << FormatNumber(k.max_p) << " (" << k.runs.size() << " runs)</text>\n";
    out << "<text x=\"" << lx + 18 << "\" y=\"" << ly + 13 << "\" font-size=\"10\" fill=\"#555\">"
        << Escape(k.signature) << "</text>\n";
    ly += 12;
  }
  ly += 26;
  out << "<circle cx=\"" << lx + 6 << "\" cy=\"" << ly - 4 << "\" r=\"6\" fill=\"white\" stroke=\"black\" "
      << "stroke-width=\"1.5\"/><text x=\"" << lx + 18 << "\" y=\"" << ly << "\">on the Pareto front (dashed)</text>\n";
  out << "</svg>\n";
}

void WriteParetoCsv(const planning::ParetoSweepResult& r, std::ostream& out) {
  out << "p,status,states,length_cells,length_m,deformation_cost,objective,expansions,evaluated_states,time_s,"
         "class,on_front\n"
      << std::setprecision(12);
  for (const auto& run : r.runs) {
    const auto& a = run.result;
    out << run.p << ',' << StatusName(a.status) << ',' << a.path.size() << ',' << a.length_cells << ',' << a.length
        << ',' << a.deformation_cost << ',' << a.objective << ',' << a.expansions << ',' << a.evaluated_states << ','
        << run.time_s << ',' << run.path_class << ',' << (run.on_front ? 1 : 0) << '\n';
  }
}

nlohmann::json ClassJson(const planning::ParetoSweepResult& r, std::size_t c) {
  const planning::ParetoPathClass& k = r.classes[c];
  double lmin = INFINITY, lmax = -INFINITY, dmin = INFINITY, dmax = -INFINITY;
  int on_front = 0;
  nlohmann::json ps = nlohmann::json::array();
  for (std::size_t i : k.runs) {
    const auto& a = r.runs[i].result;
    lmin = std::min(lmin, a.length_cells);
    lmax = std::max(lmax, a.length_cells);
    dmin = std::min(dmin, a.deformation_cost);
    dmax = std::max(dmax, a.deformation_cost);
    on_front += r.runs[i].on_front ? 1 : 0;
    ps.push_back(r.runs[i].p);
  }
  return {{"class", c},          {"signature", k.signature}, {"description", r.passages->DescribeKey(k.key)},
          {"runs", k.runs.size()}, {"p", ps},                {"min_p", k.min_p},
          {"max_p", k.max_p},    {"min_length_cells", lmin}, {"max_length_cells", lmax},
          {"min_deformation", dmin}, {"max_deformation", dmax}, {"on_front_runs", on_front}};
}

void WriteClassesCsv(const planning::ParetoSweepResult& r, std::ostream& out) {
  out << "class,signature,runs,min_p,max_p,min_length_cells,max_length_cells,min_deformation,max_deformation,"
         "on_front_runs,description\n"
      << std::setprecision(12);
  for (std::size_t c = 0; c < r.classes.size(); ++c) {
    const nlohmann::json j = ClassJson(r, c);
    out << c << ",\"" << r.classes[c].signature << "\"," << j["runs"] << ',' << j["min_p"] << ',' << j["max_p"] << ','
        << j["min_length_cells"] << ',' << j["max_length_cells"] << ',' << j["min_deformation"] << ','
        << j["max_deformation"] << ',' << j["on_front_runs"] << ",\"" << r.passages->DescribeKey(r.classes[c].key)
        << "\"\n";
  }
}

// The scenario's cost model, its files read once, with the grid's out-of-bounds policy.
std::shared_ptr<const deform::DeformationCostModel> BuildModel(const io::Scenario& scenario,
                                                               io::ScenarioAssets* assets) {
  *assets = io::LoadScenarioAssets(scenario);
  deform::DeformationCostModelParams params;
  params.out_of_bounds = io::ScenarioOutOfBounds(scenario);
  return std::make_shared<const deform::DeformationCostModel>(assets->environment, assets->body, params);
}

// Poses inside the planning volume (its z unbounded for se2, whose plane is a parameter).
std::function<bool(const Eigen::Isometry3d&)> InsideVolume(const io::Scenario& scenario, Eigen::AlignedBox3d volume,
                                                           double resolution) {
  const double slack = 1e-9 * resolution;
  volume.min().array() -= slack;
  volume.max().array() += slack;
  if (scenario.problem.state_space == model::RigidBodySpace::kSE2) {
    volume.min().z() = -INFINITY;
    volume.max().z() = INFINITY;
  }
  return [volume](const Eigen::Isometry3d& X) { return volume.contains(X.translation()); };
}

nlohmann::json RunsJson(const planning::ParetoSweepResult& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& run : r.runs) {
    const auto& a = run.result;
    runs.push_back({{"p", run.p},
                    {"status", StatusName(a.status)},
                    {"states", a.path.size()},
                    {"length_cells", a.length_cells},
                    {"length", a.length},
                    {"deformation_cost", a.deformation_cost},
                    {"objective", a.objective},
                    {"expansions", a.expansions},
                    {"evaluated_states", a.evaluated_states},
                    {"time_s", run.time_s},
                    {"class", run.path_class},
                    {"on_front", run.on_front}});
  }
  return runs;
}

// pareto.csv, classes.csv, pareto.svg and class_<k>.svg (each class's middle run by p order)
// into `out_dir`; returns the file names written.
std::vector<std::string> WriteParetoFiles(const planning::ParetoSweepResult& r, const deform::DeformationCostModel& model,
                                          const std::string& name, const std::string& out_dir) {
  CreateOutputFolder(out_dir);
  const std::filesystem::path dir(out_dir);
  WriteFileAtomically((dir / "pareto.csv").string(), [&](std::ostream& out) { WriteParetoCsv(r, out); });
  WriteFileAtomically((dir / "classes.csv").string(), [&](std::ostream& out) { WriteClassesCsv(r, out); });
  WriteFileAtomically((dir / "pareto.svg").string(), [&](std::ostream& out) {
    WriteParetoSvg(r, name + ": A* Pareto sweep, " + std::to_string(r.runs.size()) + " weights", out);
  });
  std::vector<std::string> written = {"pareto.csv", "classes.csv", "pareto.svg"};
  for (std::size_t c = 0; c < r.classes.size(); ++c) {
    const std::vector<std::size_t>& members = r.classes[c].runs;
    const auto& run = r.runs[members[members.size() / 2]];
    const std::string file = "class_" + std::to_string(c) + ".svg";
    WriteFileAtomically((dir / file).string(), [&](std::ostream& out) {
      WriteSceneSvg(model, run.result.poses,
                    name + " — class " + std::to_string(c) + " (" + r.classes[c].signature + "), p " +
                        FormatNumber(run.p),
                    out);
    });
    written.push_back(file);
  }
  return written;
}

// The run table, the classes, the front and the totals.
void PrintSweep(const planning::ParetoSweepResult& r, double resolution, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "%8s %-16s %6s %12s %14s %12s %10s %9s %5s %5s\n", "p", "status", "states",
                "length", "deformation", "objective", "expanded", "time_ms", "class", "front");
  out << line;
  for (const auto& run : r.runs) {
    const auto& a = run.result;
    std::snprintf(line, sizeof line, "%8.4g %-16s %6zu %12.4f %14.4f %12.4f %10lld %9.2f %5d %5s\n", run.p,
                  StatusName(a.status).c_str(), a.path.size(), a.length_cells, a.deformation_cost, a.objective,
                  static_cast<long long>(a.expansions), 1e3 * run.time_s, run.path_class, run.on_front ? "*" : "");
    out << line;
  }
  out << "\nlength in cells of " << FormatNumber(resolution)
      << " m; deformation = sum of state costs over the path\n\nclasses\n";
  for (std::size_t c = 0; c < r.classes.size(); ++c)
    out << "  " << c << "  p " << FormatNumber(r.classes[c].min_p) << "–" << FormatNumber(r.classes[c].max_p) << "  ("
        << r.classes[c].runs.size() << " runs)  " << r.classes[c].signature << "\n     "
        << r.passages->DescribeKey(r.classes[c].key) << "\n";
  const double rate = r.total_time_s > 0.0 ? static_cast<double>(r.total_expansions) / r.total_time_s : 0.0;
  out << "\nfront      " << r.front.size() << " of " << r.runs.size() << " runs\n"
      << "total      " << FormatNumber(r.total_time_s) << " s, " << r.total_expansions << " expansions ("
      << FormatNumber(rate) << " per s)\n";
}

}  // namespace

int RunPareto(const ParetoOptions& options, const std::string& argv0) {
  const std::string scenario_path =
      options.scenario.empty() ? FindBundledScenario(kDefaultScenario, argv0) : options.scenario;
  const io::Scenario scenario = io::LoadScenario(scenario_path, options.defines);
  if (scenario.problem.state_space == model::RigidBodySpace::kSE3)
    throw ArgumentError(scenario_path + ": pliant pareto runs the A* lattice, which covers r3 and se2; "
                                        "this scenario's state space is se3");
  planning::ParetoSweepParams params;
  params.pareto_weights = ParseParetoWeights(options.p);
  params.astar.lattice = scenario.problem.state_space == model::RigidBodySpace::kSE2 ? planning::LatticeKind::kSE2
                                                                                     : planning::LatticeKind::kTranslation3;
  io::ScenarioAssets assets;
  const auto model = BuildModel(scenario, &assets);
  const double resolution = model->environment().geometry().resolution();
  const planning::DeformationAStar lattice(model, params.astar);
  const planning::LatticeState start = Snap(lattice, scenario.problem.start, "start", scenario_path);
  const planning::LatticeState goal = Snap(lattice, scenario.problem.goal, "goal", scenario_path);
  params.callbacks.accept_pose = InsideVolume(scenario, assets.volume, resolution);
  const planning::ParetoSweepResult r = planning::RunParetoSweep(model, start, goal, params);
  const bool all_solved =
      std::all_of(r.runs.begin(), r.runs.end(), [](const auto& run) { return run.result.solved(); });

  std::vector<std::string> written;
  if (!options.out_dir.empty()) written = WriteParetoFiles(r, *model, scenario.problem.name, options.out_dir);

  if (options.json) {
    nlohmann::json classes = nlohmann::json::array();
    for (std::size_t c = 0; c < r.classes.size(); ++c) classes.push_back(ClassJson(r, c));
    nlohmann::json front = nlohmann::json::array();
    for (std::size_t i : r.front) front.push_back(r.runs[i].p);
    nlohmann::json j;
    j["scenario"] = scenario.problem.name;
    j["scenario_file"] = scenario_path;
    j["state_space"] = model::ToString(scenario.problem.state_space);
    j["start_cell"] = {start.cell.x(), start.cell.y(), start.cell.z()};
    j["goal_cell"] = {goal.cell.x(), goal.cell.y(), goal.cell.z()};
    j["weights"] = r.runs.size();
    j["all_solved"] = all_solved;
    j["total_time_s"] = r.total_time_s;
    j["total_expansions"] = r.total_expansions;
    j["expansions_per_s"] = r.total_time_s > 0.0 ? static_cast<double>(r.total_expansions) / r.total_time_s : 0.0;
    j["runs"] = RunsJson(r);
    j["classes"] = classes;
    j["front_p"] = front;
    if (!options.out_dir.empty()) {
      j["out_dir"] = options.out_dir;
      j["files"] = written;
    }
    std::cout << j.dump() << std::endl;
    return all_solved ? 0 : 2;
  }
  std::cout << "scenario   " << scenario.problem.name << " (" << scenario_path << "), "
            << model::ToString(scenario.problem.state_space) << " lattice, " << r.runs.size() << " weights\n\n";
  PrintSweep(r, resolution, std::cout);
  if (!options.out_dir.empty()) {
    std::cout << "wrote      " << options.out_dir << "/{";
    for (std::size_t i = 0; i < written.size(); ++i) std::cout << (i ? "," : "") << written[i];
    std::cout << "}\n";
  }
  return all_solved ? 0 : 2;
}

}  // namespace pliant::cli
