#include "cli/planning.hpp"

#include <iostream>

#include "cli/text_escape.hpp"
#include "btforge/planner/solve.hpp"
#include "btforge/planner/problem.hpp"

namespace btforge::cli {

planner::Result plan_domain(const LoadedDomain& loaded, const planner::Limits& limits) {
  planner::SolveOptions options;
  options.limits = limits;
  options.search.max_seconds = limits.max_seconds;
  return solve_domain(loaded, options);
}

planner::Result solve_domain(const LoadedDomain& loaded, const planner::SolveOptions& options) {
  planner::Result result = planner::solve(planner::Problem::from_grounded(loaded.grounded), options);
  if (result.status != planner::Status::Solved)
    std::cerr << loaded.domain().file << ": error: no plan (" << planner::to_string(result.status)
              << "): " << cut_text(result.reason, 400, "plan --json gives the whole reason") << '\n';
  return result;
}

std::vector<model::ActionId> user_steps(const model::Grounded& g, const std::vector<model::ActionId>& plan) {
  std::vector<model::ActionId> out;
  for (model::ActionId a : plan)
    if (!g.domain->actions[static_cast<std::size_t>(g.action(a).template_index)].auxiliary) out.push_back(a);
  return out;
}

std::string ipc_plan_text(const model::Grounded& g, const std::vector<model::ActionId>& plan) {
  std::string out;
  const std::vector<model::ActionId> steps = user_steps(g, plan);
  for (model::ActionId a : steps) {
    const model::GroundAction& ga = g.action(a);
    // Hidden parameters (an exists of the precondition) are not the action's.
    const model::ActionTemplate& t = g.domain->actions[static_cast<std::size_t>(ga.template_index)];
    out += '(' + t.name;
    for (std::size_t i = 0; i < t.shown_count(); ++i)
      out += ' ' + g.domain->objects[static_cast<std::size_t>(ga.args[i])].name;
    out += ")\n";
  }
  const std::uint64_t cost = planner::plan_cost(g, steps);
  out += "; cost = " + std::to_string(cost) + (planner::has_action_costs(g) ? " (general cost)\n" : " (unit cost)\n");
  return out;
}

}  // namespace btforge::cli
