#pragma once
// The planner for any STRIPS task: PA-BT first (planner/pabt.hpp), then, when it gives up, the
// complete search (planner/search.hpp) whose plan becomes a reactive tree by regression
// (planner/plan_tree.hpp). Result::method names which produced the tree.
//
// Quality rule: when PA-BT solves the task and its executed actions are more than quality_ratio
// times an admissible bound of init (h_max, then LM-cut; otherwise no plan could replace its
// tree and nothing more runs), the greedy search (quality_greedy) and then
// weighted A* on FF with falling weights (quality_weights), each bounded by the shortest plan so
// far, look for shorter plans. They share one budget: states quality_work / usable actions per
// search, clamped to [quality_min_states, quality_max_states], and CPU time
// max(quality_min_seconds, quality_time_factor x PA-BT's) for all; ten times both when PA-BT's
// plan is over suspicious_ratio x the FF estimate of init and the greedy pass shows it can use
// them (boost_margin). With PA-BT's own executed actions they are
// candidates, each after removing redundant actions; the shortest is then shortened window by
// window (planner/plan_improve.hpp) when PA-BT's plan was over suspicious_ratio x FF(init) or
// PA-BT gave up. If the shortest candidate times
// quality_ratio is shorter than PA-BT's executed actions, its regression tree is used
// (method "search-gbfs-ff", "search-wastar-ff" or "pabt-plan"). PA-BT's trees cover more
// states (each condition has its own fallback of achievers), so they are kept unless the plan
// is clearly shorter. When PA-BT gives up, the greedy search runs with the full limits and the
// weighted A* passes may still shorten its plan.
//
// Outcomes when there is no tree:
// - Status::Unreachable, reason "unsolvable (proved: WHY)": PA-BT's analysis proved a goal
//   unreachable, or the search exhausted every reachable state;
// - Status::GaveUp, reason "gave up (limit WHICH): ..." with what PA-BT and the search hit.
#include <vector>

#include "planner/analysis.hpp"
#include "planner/limits.hpp"
#include "planner/plan_improve.hpp"
#include "planner/problem.hpp"
#include "planner/result.hpp"
#include "planner/search.hpp"

namespace btforge::planner {

struct SolveOptions {
  Limits limits;           // PA-BT's bounds; max_seconds bounds the whole solve
  SearchLimits search;     // the fallback search's (its time is also capped by what remains)
  bool use_pabt = true;    // false: search only (tests, the benchmark's quality reference)
  bool use_search = true;  // false: PA-BT only (its result as planner::plan gives it, reasons reworded)
  GreedyOptions greedy;    // the complete search's configuration when PA-BT gave up
  // The greedy quality pass: on a small budget the focused search (FF and its helpful actions
  // only) reaches a goal with fewer states; the landmark and exploration queues pay off on
  // the plateaus where PA-BT gave up.
  GreedyOptions quality_greedy = [] {
    GreedyOptions o;
    o.type_based = false;
    o.novelty = false;
    o.landmarks = false;
    return o;
  }();
  // Window shortening (planner/plan_improve.hpp) of the chosen plan; when PA-BT solved the
  // task its time is also capped by the passes' budget.
  ShortenLimits shorten;
  bool quality_check = true;
  double quality_ratio = 1.15;
  // State budget of each quality pass: quality_work / usable actions, clamped to the bounds.
  std::uint64_t quality_work = 4'000'000;
  std::uint64_t quality_min_states = 200;
  std::uint64_t quality_max_states = 20'000;
  // And all passes together at most max(quality_min_seconds, quality_time_factor x PA-BT's time), in CPU
  // seconds of the thread: on big tasks where PA-BT is fast the passes must not dominate (this
  // makes the choice depend on the machine's speed there; the tree is correct either way).
  double quality_min_seconds = 0.03;
  double quality_time_factor = 1.0;
  // PA-BT's executed actions above suspicious_ratio x FF(init): both budgets x suspicious_boost.
  double suspicious_ratio = 1.75;
  double suspicious_boost = 10.0;
  // ... but only when the greedy pass found a plan within the normal budget, or its progress
  // there (1 - best FF / FF(init)) times suspicious_boost reaches boost_margin; then it runs
  // again with the boosted budget.
  double boost_margin = 1.5;
  // Before the passes: no plan is shorter than LM-cut of init, so when quality_ratio x LM-cut
  // reaches PA-BT's executed actions they are skipped. LM-cut's work (action visits) is capped
  // at 200000 + lmcut_work_factor x PA-BT's CPU nanoseconds, small next to PA-BT itself.
  double lmcut_work_factor = 0.05;
  // After the greedy search's plan: weighted A* on FF with these weights in turn, each pass
  // bounded by the best plan so far (and each with the quality budget).
  std::vector<int> quality_weights = {2, 1};
};

Result solve(const Problem& problem, const SolveOptions& options = {});
Result solve(const Analysis& analysis, const SolveOptions& options = {});

}  // namespace btforge::planner
