#include "cli/planning.hpp"

#include <algorithm>
#include <iostream>

#include "cli/text_escape.hpp"
#include "btforge/model/goal_checks.hpp"
#include "btforge/model/state.hpp"
#include "btforge/planner/analysis/reachability.hpp"
#include "btforge/planner/solve.hpp"
#include "btforge/planner/problem.hpp"

namespace btforge::cli {

// "valid" alone would hide that the task has no plan: one warning per literal, at its place in
// the goal.
std::vector<model::Diagnostic> unreachable_goal_literals(const model::Domain& d, const model::Grounded& g) {
  std::vector<model::Diagnostic> out;
  const planner::Reachability reach(g, model::initial_state(g));
  for (const model::Atom& atom : d.goal) {
    if (atom.negated) continue;  // (init holds no negated literal to test)
    const model::LiteralId l = g.find_literal(atom);
    if (l >= 0 && reach.reachable(l)) continue;
    if (model::is_compiled_goal_predicate(d, atom.predicate)) {
      // Without a disjunct (a rule of the goal's derived atom) left the reader said why at the goal.
      const auto rule_of_goal = [&](const model::GroundAxiom& ax) { return ax.head == l; };
      if (l < 0 || std::none_of(g.axioms.begin(), g.axioms.end(), rule_of_goal)) continue;
      out.push_back({model::Severity::Warning, atom.loc, "the goal can never hold: " + reach.explain_goal(l)});
      continue;
    }
    const bool derived = d.predicate(atom.predicate).derived;
    const std::string why = derived  ? (l >= 0 ? "its rules need what never holds" : "no rule derives it")
                            : l >= 0 ? reach.explain(l)
                                     : "no action adds it";
    std::string name = d.predicate(atom.predicate).name + "(";
    for (std::size_t i = 0; i < atom.args.size(); ++i) name += (i ? "," : "") + d.object(atom.args[i]).name;
    out.push_back({model::Severity::Warning, atom.loc,
                   "goal literal " + name + ") can never hold (" + why + "): the goal is unreachable"});
  }
  return out;
}

planner::Result plan_domain(const LoadedDomain& loaded, const planner::Limits& limits) {
  planner::SolveOptions options;
  options.limits = limits;
  options.search.max_seconds = limits.max_seconds;
  return solve_domain(loaded, options);
}

planner::Result solve_domain(const LoadedDomain& loaded, const planner::SolveOptions& options) {
  planner::Result result = planner::solve(planner::Problem::from_grounded(loaded.grounded), options);
  if (result.status != planner::Status::Solved) {
    // At the goal literal that can never hold when there is one, else at the file the goal is
    // written in (a PDDL task's problem file).
    const model::Domain& d = loaded.domain();
    model::SourceLoc where{d.problem_file.empty() ? d.file : d.problem_file};
    if (result.status == planner::Status::Unreachable)
      if (const auto unreachable = unreachable_goal_literals(d, loaded.grounded); !unreachable.empty())
        where = unreachable.front().loc;
    const model::Diagnostic error{model::Severity::Error, where,
                                  "no plan (" + std::string(planner::to_string(result.status)) +
                                      "): " + cut_text(result.reason, 400, "plan --json gives the whole reason")};
    std::cerr << error.str() << '\n';
  }
  return result;
}

std::string ipc_plan_text(const model::Grounded& g, const std::vector<model::ActionId>& plan) {
  std::string out;
  for (model::ActionId a : plan) {
    const model::GroundAction& ga = g.action(a);
    // Hidden parameters (an exists of the precondition) are not the action's.
    const model::ActionTemplate& t = g.domain->action(ga.template_index);
    out += '(' + t.name;
    for (std::size_t i = 0; i < t.shown_count(); ++i) out += ' ' + g.domain->object(ga.args[i]).name;
    out += ")\n";
  }
  const std::uint64_t cost = planner::plan_cost(g, plan);
  out += "; cost = " + std::to_string(cost) + (planner::has_action_costs(g) ? " (general cost)\n" : " (unit cost)\n");
  return out;
}

}  // namespace btforge::cli
