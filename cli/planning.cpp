#include "cli/planning.hpp"

#include <iostream>

#include "planner/pabt.hpp"
#include "planner/problem.hpp"

namespace btforge::cli {

planner::Result plan_domain(const LoadedDomain& loaded, const planner::Limits& limits) {
  planner::Result result = planner::plan(planner::Problem::from_grounded(loaded.grounded), limits);
  if (result.status != planner::Status::Solved)
    std::cerr << loaded.domain.file << ": error: no plan (" << planner::to_string(result.status)
              << "): " << result.reason << '\n';
  return result;
}

}  // namespace btforge::cli
