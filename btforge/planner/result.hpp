#pragma once
// What the planner answers (OMPL's PlannerStatus): a status, the tree, statistics,
// and the reason when there is no tree.
#include <cstdint>
#include <string>

#include "btforge/bt/tree.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::planner {

enum class Status {
  Solved,       // the tree, ticked in the symbolic world from init, reaches Success
  Unreachable,  // proved: before searching a goal literal can never hold (method "pabt"), or a
                // search exhausted the reachable states (`method` names it)
  GaveUp,       // a bound was hit, or the search found no way on; `reason` says which
};
const char* to_string(Status status);

struct Statistics {
  std::uint64_t expansions = 0;           // conditions expanded into a fallback of achievers
  std::uint64_t conflicts_resolved = 0;   // subtrees moved to a higher priority
  std::uint64_t alternatives_pruned = 0;  // achievers left out (unreachable, never applicable here, dominated)
  std::uint64_t ticks = 0;                // symbolic-world ticks evaluated planning, all rounds (quiet ticks skipped)
  std::uint64_t rounds = 0;               // runs from init (the last one verifies the tree)
  std::uint64_t restarts = 0;             // fresh attempts with another goal order
  std::uint64_t executed_actions = 0;     // actions the final tree executes from init
  // When PA-BT planned its plain tree besides an opportunistic one (btforge/planner/pabt/pabt.hpp):
  // what the plain tree executes from init, actions and their cost, and its ticks times its nodes
  // (planner::solve sizes its passes by it); 0 when it was not planned or failed.
  std::uint64_t plain_executed_actions = 0;
  std::uint64_t plain_executed_cost = 0;
  double plain_work_units = 0.0;
  std::uint64_t work = 0;         // PA-BT's counted work (Limits::max_work)
  std::uint64_t search_work = 0;  // the searches' counted work (SearchResult::work), all together
  std::uint32_t searches = 0;     // complete or quality searches planner::solve ran (btforge/planner/solve.hpp)
  // PA-BT, searches, quality passes and window shortening that stopped at their time safety net
  // rather than their work budget: only then can the result depend on the machine's load.
  std::uint32_t time_limits = 0;
  // The closing pass under random failures (btforge/planner/failure_closure.hpp): holes met,
  // closed by an alternative, left; complete when its last exploration was exhaustive and found
  // none; ran false where it did not run (the pass off, derived predicates or conditional
  // effects kept native, no tree).
  bool closure_ran = false;
  bool closure_complete = false;
  std::uint32_t holes_found = 0;
  std::uint32_t holes_closed = 0;
  std::uint32_t holes_left = 0;
  std::uint64_t closure_work = 0;
  // Planning's CPU seconds (the planning thread's), and the same on the wall clock, which a loaded
  // machine stretches.
  double planning_seconds = 0.0;
  double wall_seconds = 0.0;
  std::size_t nodes = 0;   // tree size
  std::int32_t depth = 0;  // tree depth (a single leaf: 1)
};

struct Result {
  Status status = Status::GaveUp;
  bt::Tree tree;  // empty unless Solved
  Statistics stats;
  // Empty when Solved. Else names the goal literal and why, e.g.
  // "on(a,b): no action adds it" or "tick limit 1000 reached while achieving on(a,b)".
  std::string reason;
  model::LiteralId literal = -1;  // the goal literal the reason is about, -1 when none
  bt::Tree partial_tree;          // when not Solved: the tree as it was when planning stopped (diagnosis)
  // What produced the tree (btforge/planner/solve.hpp): "pabt", or "search-gbfs-ff" for a plan found by
  // the complete search and turned into a tree by regression (btforge/planner/search/plan_tree.hpp).
  // also "search-gbfs-ff-disjunctive" (the helpful one with disjunctive landmarks, a short stage
  // before it), "search-gbfs-ff-helpful" (FF's helpful actions only preferred, successors in id order),
  // "search-gbfs-ff-unpreferred" (the greedy search without preferred operators),
  // "search-agenda-ff" (btforge/planner/search/agenda.hpp), "search-bfs" (the blind breadth-first search),
  // "search-wastar-ff", "pabt-plan" (PA-BT's executed actions as a regression tree)
  std::string method = "pabt";
  std::size_t plan_length = 0;  // search methods: the plan's actions (0 for pabt)
  // SolveOptions::retry_covered_steps asked for and PA-BT's branch kept as the tree's last
  // branch: why, e.g. "fix(a) is outside the plan's regression" (empty otherwise; `plan` says it).
  std::string fallback_kept;
  // Solved by the complete search after PA-BT stopped without a tree (it gave up, or does not
  // plan the task): why PA-BT stopped, which `plan` notes in text and --json alike; else empty.
  std::string pabt_stopped;
};

}  // namespace btforge::planner
