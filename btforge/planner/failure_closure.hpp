#pragma once
// The closing pass over the tree planner::solve ships (docs/ARCHITECTURE.md, "Closing the
// shipped tree under random failures"). Under the action contract's random failures (rule 5:
// a run fails without effect, the tick goes on as the tree says) a root Fallback moves to its
// next alternative within the tick, so the search's regression branches and PA-BT's last branch
// can take turns and leave the world in a state neither covers. The pass explores, breadth
// first and on counted work, every configuration the tree reaches from init when any start
// may fail or succeed; a reached state where the tree returns Failure while the goal does not
// hold is a hole. Each hole is closed by a plan from it (planner::solve), whose regression
// tree becomes an alternative of the root Fallback before PA-BT's branch, and the tree is
// explored again, until no hole is left or the budget is spent. The alternatives come after
// the plan's own branches, so an undisturbed run executes the same actions as before.
#include <cstdint>
#include <vector>

#include "btforge/bt/tree.hpp"
#include "btforge/model/state.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/planner/result.hpp"

namespace btforge::planner {

struct SolveOptions;

struct ClosureOptions {
  bool enabled = true;
  // Counted work of the whole pass: node visits of the exploration's ticks plus the counted
  // work (Statistics::work + search_work) of the plans from holes. Never time: the same task
  // gives the same tree on an idle or a loaded machine. 20 M: the 4-part paint shop closes its
  // holes in 12 M; on the IPC STRIPS set, where the pass rarely completes, 60 M cost a quarter
  // of the median planning time and changed no executed plan (bench/RESULTS.md, "The failure
  // closure's budget").
  std::uint64_t work = 20'000'000;
  std::size_t max_plans = 32;  // plans from holes, all rounds
  // Failures enumerated in one tick (a tick that starts several actions; the rest succeed).
  int max_failures_per_tick = 2;
};

struct Exploration {
  std::vector<model::State> holes;  // in the order breadth-first search met them, distinct
  bool complete = false;            // every reachable configuration was visited within the work
  std::uint64_t configurations = 0;
  std::uint64_t work = 0;
};

// Breadth-first over the configurations (state, running nodes, their age and fate) `tree`
// reaches from `init`, every start of a robot action either succeeding or failing at random.
// Trees with memory nodes or Parallel (the planner ships none but the derived fallback) are
// not explored: complete stays false.
Exploration explore_failures(const Problem& p, const bt::Tree& tree, std::uint64_t work, int max_failures_per_tick = 2);

struct ClosureReport {
  bool ran = false;
  std::uint32_t holes_found = 0;   // distinct hole states met, all rounds
  std::uint32_t holes_closed = 0;  // alternatives inserted
  std::uint32_t holes_left = 0;    // holes of the last exploration not closed
  bool complete = false;           // the last exploration was exhaustive and found no hole
  std::uint64_t work = 0;
};

// Closes `tree`'s holes in place. `fallback_last`: the root Fallback's last child is PA-BT's
// branch, and the alternatives go before it. `planning` plans from the holes (its closure is
// off there).
ClosureReport close_failure_holes(const Problem& p, bt::Tree& tree, bool fallback_last, const ClosureOptions& options,
                                  const SolveOptions& planning);
// planner::solve's call: closes r's tree with options.failure_closure and fills its statistics.
void close_failures(const Problem& p, const SolveOptions& options, Result& r, bool fallback_last);

}  // namespace btforge::planner
