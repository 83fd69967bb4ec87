// SPDX-License-Identifier: BSD-3-Clause
// The `pliant` command-line tool: plan deformation-aware motions with stock OMPL planners.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include <pliant/ompl_bridge/planner_registry.h>

#include "commands.h"

int main(int argc, char** argv) {
  using namespace pliant::cli;
  CLI::App app{"pliant — motion planning with the cost of deformation (Phillips-Grafflin 2017)"};
  app.require_subcommand(1);

  PlanOptions plan;
  CLI::App* plan_cmd = app.add_subcommand("plan", "Plan a scenario with an OMPL planner and report the path");
  plan_cmd->add_option("scenario", plan.scenario, "Scenario file (.cfg); default: the bundled triple wall");
  plan_cmd->add_option("--planner", plan.planner, "Planner name (see `pliant planners`)")->capture_default_str();
  plan_cmd->add_option("--param", plan.params, "Planner parameter KEY=VALUE (repeatable)");
  plan_cmd->add_option("--define,-D", plan.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  plan_cmd->add_option("--objective", plan.objective, "auto | weighted | work | integral")->capture_default_str();
  plan_cmd->add_option("--variant", plan.variant, "deformation term of the weighted objective: swept | per_state")
      ->capture_default_str();
  plan_cmd->add_option("--p", plan.p, "Pareto weight p of (1-p)*length + p*deformation")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  plan_cmd->add_option("--seed", plan.seed, "OMPL random seed")->capture_default_str();
  plan_cmd->add_option("--time", plan.time, "Planning time limit, seconds")->check(CLI::PositiveNumber)->capture_default_str();
  plan_cmd->add_option("--out", plan.out_dir, "Write path.csv, scene.svg and scene.ply into this folder");
  plan_cmd->add_flag("--json", plan.json, "Print exactly one JSON object on stdout");
  plan_cmd->add_flag("--verbose,-v", plan.verbose, "Show OMPL's log on stderr");

  InfoOptions info;
  CLI::App* info_cmd = app.add_subcommand("info", "Print a scenario's grid, materials, body and memory");
  info_cmd->add_option("scenario", info.scenario, "Scenario file (.cfg)")->required();
  info_cmd->add_option("--define,-D", info.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  info_cmd->add_flag("--json", info.json, "Print exactly one JSON object on stdout");

  CLI::App* planners_cmd = app.add_subcommand("planners", "List the planner names");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*plan_cmd) return RunPlan(plan, argv[0]);
    if (*info_cmd) return RunInfo(info, argv[0]);
    if (*planners_cmd) {
      for (const std::string& name : pliant::ompl_bridge::PlannerRegistry::Default().Names()) std::cout << name << "\n";
      return 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "pliant: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
