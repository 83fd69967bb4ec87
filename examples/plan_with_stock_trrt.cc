// SPDX-License-Identifier: BSD-3-Clause
// Stock OMPL T-RRT planning through pliant's seams: load the bundled triple-wall scenario, put
// the deformation cost behind OMPL's validity checker, motion validator and a T-RRT-compatible
// objective, solve, and measure the path with pliant's own kernel.
// Run: build/examples/plan_with_stock_trrt [SCENARIO.cfg]
#include <iostream>

#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/app.h>
#include <pliant/io/scenario.h>

int main(int argc, char** argv) {
  using namespace pliant;
  ompl::RNG::setSeed(7);  // before any OMPL random generator exists (OMPL 1.5.2)
  const std::string file = argc > 1 ? argv[1] : std::string(PLIANT_EXAMPLE_DATA_DIR) + "/scenarios/triple_wall.cfg";
  app::ProblemOptions options;
  // What `auto` gives stock T-RRT: work counted as cost ratios, ln(1 + c/u), so OMPL's
  // scale-free temperature rule means the same in every scene (docs/decisions.md).
  options.objective = ompl_bridge::ObjectiveKind::kRelativeWork;
  const app::DeformationProblem problem = app::MakeDeformationProblem(io::LoadScenario(file), options);
  problem.setup->setPlanner(std::make_shared<ompl::geometric::TRRT>(problem.setup->getSpaceInformation()));
  if (!problem.setup->solve(5.0) || !problem.setup->haveExactSolutionPath()) {
    std::cout << "no exact solution in 5 s\n";
    return 1;
  }
  const ompl_bridge::PathReport report = app::EvaluatePath(problem, problem.setup->getSolutionPath());
  std::cout << "T-RRT: " << report.states << " states, length " << report.length << " m, deformation cost "
            << report.deformation_cost << " (each cell charged once), " << report.deformation_cost_per_state
            << " (charged per state)\n";
  return 0;
}
