#include "cli/planning.hpp"

#include <iostream>

#include "planner/solve.hpp"
#include "planner/problem.hpp"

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
              << "): " << result.reason << '\n';
  return result;
}

}  // namespace btforge::cli
