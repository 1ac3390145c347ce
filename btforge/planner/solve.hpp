#pragma once
// The planner for any STRIPS task: PA-BT first (btforge/planner/pabt/pabt.hpp), then, when it gives up, the
// complete search (btforge/planner/search/search.hpp) whose plan becomes a reactive tree by regression
// (btforge/planner/search/plan_tree.hpp). Result::method names which produced the tree.
//
// Quality rule: when PA-BT solves the task and its executed actions are more than quality_ratio
// times an admissible bound of init (h_max, then LM-cut; otherwise no plan could replace its
// tree and nothing more runs), the greedy search (quality_greedy) and then weighted A* on FF
// with falling weights (quality_weights), each bounded by the shortest plan so far, look for
// shorter plans. They share one budget of counted work (quality_pass_work, or more when PA-BT
// itself worked harder), never time, so a task gets the same tree on an idle or a loaded
// machine; ten times it when PA-BT's plan is over suspicious_ratio x the FF estimate of init and
// the greedy pass shows it can use it (boost_margin); when it does not, the complete search's
// greedy configuration runs on the boosted budget until explore_work passes without progress
// (method "search-gbfs-ff-explore", visitall). A CPU-time limit far above
// (quality_safety_seconds) is only a safety net, counted in Statistics::time_limits. With
// PA-BT's own executed actions they are candidates, each after removing redundant actions; the
// shortest is then shortened window by window (btforge/planner/search/plan_improve.hpp) when PA-BT's plan was
// over suspicious_ratio x FF(init) or PA-BT gave up, and then, suspicious or not, improved by plan
// neighbourhood graph search (btforge/planner/search/neighbourhood.hpp, on a work budget of its
// own). If the shortest candidate times
// quality_ratio is shorter than PA-BT's executed actions, its regression tree is used (method
// "search-gbfs-ff", "search-wastar-ff" or "pabt-plan"). PA-BT's trees cover more states (each
// condition has its own fallback of achievers), so they are kept unless the plan is clearly
// shorter. When PA-BT kept an opportunistic tree shorter than its plain one (pabt.hpp), the
// budgets and the rule read the plain tree's figures (Statistics::plain_*) and a candidate must
// also be shorter than the kept tree's plan. When PA-BT gives up, the greedy search runs with the
// full limits but for time, of
// which agenda_share is kept (of its CPU net too); when the greedy search stops at a limit,
// LAMA-first's configuration below with disjunctive landmarks gets disjunctive_share (method
// "search-gbfs-ff-disjunctive"), then the same search with only
// FF's helpful actions preferred, successors in id order and no exploration queue (LAMA-first's
// own configuration) gets helpful_share of it (method
// "search-gbfs-ff-helpful"), the same search without
// preferred operators unpreferred_share (method "search-gbfs-ff-unpreferred"), the
// goal agenda (btforge/planner/search/agenda.hpp, method "search-agenda-ff") the rest, and when both stop
// too, a blind breadth-first search on exhaustive_work of its own (method "search-bfs") finds a
// shortest plan or proves the task unsolvable where every reachable state fits its budget; the
// weighted A* passes may still shorten the plan found (on the boosted work budget, their own).
//
// solve.cpp runs this in named stages, each a function of what it needs: try_pabt, then
// search_budgets and (with PA-BT's tree) passes_can_help, first_search (greedy, then the same
// without preferred operators, the goal agenda and breadth first), boost_if_promising, improve
// (cost-aware greedy, weighted A*), shorten, improve_in_neighbourhood, and choose_tree (PA-BT
// solved) or report_search.
//
// Outcomes when there is no tree:
// - Status::Unreachable, reason "unsolvable (proved: WHY)": PA-BT's analysis proved a goal
//   unreachable, or the search exhausted every reachable state;
// - Status::GaveUp, reason "gave up (limit WHICH): ..." with what PA-BT and the search hit.
#include <cstdint>
#include <functional>
#include <vector>

#include "btforge/planner/analysis/analysis.hpp"
#include "btforge/planner/failure_closure.hpp"
#include "btforge/planner/limits.hpp"
#include "btforge/planner/search/neighbourhood.hpp"
#include "btforge/planner/search/plan_improve.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/planner/result.hpp"
#include "btforge/planner/search/search.hpp"

namespace btforge::planner {

// Where a solve is, for a progress line: the stage that runs ("analysis", "pabt", "search", "improve",
// "shorten", "neighbourhood", "failure closure") and the counted work of the whole solve so far
// (PA-BT's work units and the searches' SearchResult::work added up), never less than at the
// call before.
struct SolveProgress {
  const char* stage = "";
  std::uint64_t work = 0;
};

struct SolveOptions {
  // Called when a stage starts and, inside PA-BT and the searches, every so often as their work
  // is counted (Limits::on_work, SearchLimits::on_work). Only told: the result is the same with
  // or without it. On the solving thread; empty: nothing is called.
  std::function<void(const SolveProgress&)> progress;
  // PA-BT's bounds (its budget is max_work); max_seconds is the whole solve's safety net in CPU
  // seconds of the thread, except that the complete search always keeps search_time_share of it.
  Limits limits;
  SearchLimits search;  // the fallback search's: max_states, and max_seconds as its safety net
  // The complete search's budget of counted work (SearchResult::work) when PA-BT gave up, all of
  // it, whatever PA-BT spent: some 3-9 s on the bench machine. Counted, so the same task gives
  // the same tree on an idle or a loaded machine.
  std::uint64_t search_work = 2'500'000'000;
  // The complete search's time safety net is what remains of limits.max_seconds, but never less
  // than this share of it: a PA-BT that ran into its own net does not starve the search.
  double search_time_share = 0.5;
  bool use_pabt = true;    // false: search only (tests, the benchmark's quality reference)
  bool use_search = true;  // false: PA-BT only (its result as planner::plan gives it, reasons reworded)
  GreedyOptions greedy;    // the complete search's configuration when PA-BT gave up
  // When PA-BT gave up: the share of the complete search's work kept for the stages after the
  // first greedy search (the disjunctive, helpful, unpreferred and goal agenda ones below, in that
  // order), tried when it stops at a limit; the first search's CPU net is split as its work is. 0.6: the helpful stage
  // needs a third of the work (hiking ptesting-2-4-8: 829 M of 2.5 G) where the first search does not stall.
  double agenda_share = 0.6;
  // Of that share, at most this much of the complete search's work goes first to the same greedy
  // search without preferred operators (method "search-gbfs-ff-unpreferred"), which escapes the
  // low-FF regions preferred operators lead into (mystery).
  double unpreferred_share = 0.1;
  // Before the helpful stage below, at most this much goes to its configuration (LAMA-first's) with disjunctive
  // landmarks in the count (GreedyOptions::disjunctive_landmarks, method "search-gbfs-ff-disjunctive"): where serving a
  // child needs some tray at its table, only they tell the search a tray's move from another; childsnack pfile11-2
  // needs 18 M work with them and is not solved in 15 s without. A small share: in every greedy search they lengthen
  // visitall's plans, in the helpful stage's place they lose hiking ptesting-2-2-8 (bench/RESULTS.md, "Childsnack:
  // disjunctive landmarks" and "IPC: the last FD-under-1-s misses").
  double disjunctive_share = 0.02;
  // Before that, at most this much goes to Fast Downward's LAMA-first itself: the same greedy
  // search with only FF's helpful actions preferred, successors in action-id order and no
  // type-based or novelty queue (method "search-gbfs-ff-helpful"). It solves pipesworld-tankage
  // p19 and p34 and hiking's ptesting tasks, the default p17 and p25 (bench/RESULTS.md,
  // "Hiking: the helpful stage's share").
  double helpful_share = 0.35;
  // ... but only this much when the first search stalled (stall_share without a new best
  // value): it has then spent more, and the later stages need the rest (thoughtful-sat14
  // target-typed-22: the goal agenda solves it with the some 1 G left, hiking's ptesting-2-2-8
  // needs 330 M here).
  double helpful_stalled_share = 0.15;
  // ... and the first greedy search stops when this share of the complete search's work passes
  // without a new best heuristic value (GreedyOptions::stall_work), leaving the rest to them:
  // mystery prob10 finds its last new FF value after 4 M work and would spend 1.75 G more.
  double stall_share = 0.35;
  // When the greedy searches and the agenda all stop at a limit: a blind breadth-first search
  // (exhaustive_search, method "search-bfs") on this much work of its own, which proves a task
  // unsolvable whose reachable states it can all visit; 0: none.
  std::uint64_t exhaustive_work = 2'000'000'000;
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
  // Window shortening (btforge/planner/search/plan_improve.hpp) of the chosen plan; when PA-BT solved the
  // task its time is also capped by the passes' budget.
  ShortenLimits shorten;
  // Then plan neighbourhood graph search (btforge/planner/search/neighbourhood.hpp) of the chosen plan,
  // on its own work budget, wherever window shortening may run (PA-BT's plan too, suspicious or
  // not: its Blocksworld detours are what the graph removes).
  NeighbourhoodLimits neighbourhood;
  bool quality_check = true;
  double quality_ratio = 1.15;
  // Each quality pass stores at most quality_max_states states (memory).
  std::uint64_t quality_max_states = 20'000;
  // All passes together: at most max(quality_pass_work, quality_work_per_pabt x PA-BT's ticks x
  // its tree's nodes) of work (SearchResult::work: relaxed-heuristic and successor-generation
  // steps, 1.3-3.6 ns each on the bench machine, so 12 M is some 15-45 ms). Counted work, not
  // time: the same task gives the same tree whatever the machine's load. Where PA-BT works hard
  // the passes may take about as long as it did.
  std::uint64_t quality_pass_work = 12'000'000;
  double quality_work_per_pabt = 0.25;
  // A safety net only, far above what the work budget takes (at most a few tenths of a second
  // in the suite): CPU seconds of the thread for all passes together. When it stops a pass,
  // Statistics::time_limits says so (then the tree may depend on the machine's load).
  double quality_safety_seconds = 3.0;
  // PA-BT's executed actions above suspicious_ratio x FF(init): both budgets x suspicious_boost.
  double suspicious_ratio = 1.75;
  double suspicious_boost = 10.0;
  // ... but only when the greedy pass found a plan within the normal budget, or its progress
  // there (1 - best FF / FF(init)) times suspicious_boost reaches boost_margin; then it runs
  // again with the boosted budget.
  double boost_margin = 1.5;
  // ... and otherwise, the complete search's greedy configuration (greedy) on the boosted
  // budget, stopped once this much work passes without a new best heuristic value (visitall
  // finds one every few cells; on zenotravel p19-p20, where it finds no plan, 12 M doubled the
  // CPU time); 0: never.
  std::uint64_t explore_work = 3'000'000;
  // Before the passes: no plan is shorter than LM-cut of init, so when quality_ratio x LM-cut
  // reaches PA-BT's executed actions they are skipped. LM-cut's work (action visits) is capped
  // at 200000 + lmcut_work_per_pabt x PA-BT's ticks x nodes, small next to PA-BT itself.
  double lmcut_work_per_pabt = 0.05;
  // After the greedy search's plan: weighted A* on FF with these weights in turn, each pass
  // bounded by the best plan so far (and each with the quality budget).
  std::vector<int> quality_weights = {2, 1};
  // Leave PA-BT's last branch out of the search's tree where the plan's regression acts in every
  // state PA-BT's tree can start an action in (solve.cpp, plan_tree_uncovered; Result::fallback_kept says why it
  // stays). Then a random failure of a cheap step is retried on the next tick instead of running a costlier alternative
  // in the same tick: ticked until the goal the cost falls (costtrap: mean action cost 55-62 -> 3), but a tree ticked
  // until its status, as BehaviorTree.CPP's tickWhileRunning does, returns Failure at the first random failure
  // (costtrap's goal rate 1.00 -> 0.29-0.41). Off by default: the tree keeps reaching the goal wherever it is ticked
  // (`plan --retry-failed-steps`).
  bool retry_covered_steps = false;
  // The closing pass over the combined tree (the plan's regression tree with PA-BT's as its
  // last branch) under random action failures (btforge/planner/failure_closure.hpp).
  ClosureOptions failure_closure;
};

Result solve(const Problem& problem, const SolveOptions& options = {});
// The actions `tree` executes ticked from the problem's init in the symbolic world (ticked at most a
// million times, the ticks that only wait for a running action skipped): the plan a tree stands
// for, whose cost planner::plan_cost gives.
std::vector<model::ActionId> executed_plan(const Problem& p, const bt::Tree& tree);
Result solve(const Analysis& analysis, const SolveOptions& options = {});

}  // namespace btforge::planner
