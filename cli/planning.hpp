#pragma once
// Planning as the CLI needs it: plan a loaded domain and print why when there is no plan.
#include <optional>

#include "cli/common.hpp"
#include "planner/limits.hpp"
#include "planner/result.hpp"
#include "planner/solve.hpp"

namespace btforge::cli {

// Plans the domain's goal from its init. Prints "FILE: error: no plan: REASON" on stderr when
// the planner finds none; the caller exits with kExitNoPlan then.
// PA-BT first, the complete search when it gives up (planner/solve.hpp).
planner::Result plan_domain(const LoadedDomain& loaded, const planner::Limits& limits);
planner::Result solve_domain(const LoadedDomain& loaded, const planner::SolveOptions& options);

}  // namespace btforge::cli
