#pragma once
// Planning as the CLI needs it: plan a loaded domain and print why when there is no plan.
#include <optional>

#include "cli/common.hpp"
#include "btforge/planner/limits.hpp"
#include "btforge/planner/result.hpp"
#include "btforge/planner/solve.hpp"

namespace btforge::cli {

// Warnings at the goal literals that can never hold, even ignoring delete effects (no action adds
// it, or what adds it, or the rules that derive it, need what never holds): `check` prints them,
// and a plan refused as unreachable is reported at the first.
std::vector<model::Diagnostic> unreachable_goal_literals(const model::Domain& d, const model::Grounded& g);

// Plans the domain's goal from its init. Prints "FILE[:LINE:COL]: error: no plan: REASON" on
// stderr when the planner finds none; the caller exits with kExitNoPlan then.
// PA-BT first, the complete search when it gives up (btforge/planner/solve.hpp).
planner::Result plan_domain(const LoadedDomain& loaded, const planner::Limits& limits);
planner::Result solve_domain(const LoadedDomain& loaded, const planner::SolveOptions& options);

// A plan as IPC planners write one (Fast Downward's sas_plan): "(pick a b)" per action, then
// "; cost = N (unit cost)" or "(general cost)" when the task has action costs.

std::string ipc_plan_text(const model::Grounded& g, const std::vector<model::ActionId>& plan);

}  // namespace btforge::cli
