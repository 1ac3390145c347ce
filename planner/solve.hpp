#pragma once
// The planner for any STRIPS task: PA-BT first (planner/pabt.hpp), then, when it gives up, the
// complete search (planner/search.hpp) whose plan becomes a reactive tree by regression
// (planner/plan_tree.hpp). Result::method names which produced the tree.
//
// Quality rule: when PA-BT solves the task, a bounded greedy search (quality_max_states) looks
// for a plan too; if that plan, after redundant actions are removed, is shorter than
// PA-BT's executed actions divided by quality_ratio, the search-derived tree is used instead.
// PA-BT's trees cover more states (each condition has its own fallback of achievers), so they
// are kept unless the search plan is clearly shorter.
//
// Outcomes when there is no tree:
// - Status::Unreachable, reason "unsolvable (proved: WHY)": PA-BT's analysis proved a goal
//   unreachable, or the search exhausted every reachable state;
// - Status::GaveUp, reason "gave up (limit WHICH): ..." with what PA-BT and the search hit.
#include "planner/analysis.hpp"
#include "planner/limits.hpp"
#include "planner/problem.hpp"
#include "planner/result.hpp"
#include "planner/search.hpp"

namespace btforge::planner {

struct SolveOptions {
  Limits limits;          // PA-BT's bounds; max_seconds bounds the whole solve
  SearchLimits search;    // the fallback search's (its time is also capped by what remains)
  bool use_pabt = true;   // false: search only (tests, the benchmark's quality reference)
  bool use_search = true; // false: PA-BT only (its result as planner::plan gives it, reasons reworded)
  bool quality_check = true;
  double quality_ratio = 1.25;
  std::uint64_t quality_max_states = 20'000;
};

Result solve(const Problem& problem, const SolveOptions& options = {});
Result solve(const Analysis& analysis, const SolveOptions& options = {});

}  // namespace btforge::planner
