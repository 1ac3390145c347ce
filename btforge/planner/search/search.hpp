#pragma once
// Complete state-space search over a grounded task, the planner's fallback when PA-BT gives up
// (btforge/planner/solve.hpp) and its quality reference:
// - greedy_search: lazy greedy best-first search as LAMA-first runs it, FF and the landmark
//   count (btforge/planner/heuristics/landmarks.hpp) alternating, each with a preferred-operator queue boosted
//   after progress, and a type-based queue for plateaus (btforge/planner/search/open_list.hpp). Complete: every
//   successor is queued, duplicates are dropped, and only relaxed dead ends (h = infinite, a proof) are pruned, so an
//   exhausted open list proves the task unsolvable.
// - astar_search: A* on h_max (admissible and consistent), so its plan is optimal; exhausting
//   it also proves unsolvability. Used for lower bounds in the benchmark and as the second
//   complete search.
// - weighted_astar_search: the same with f = g + w * h_FF, for shorter plans than greedy's.
// - exhaustive_search: blind breadth-first search, the last resort of btforge/planner/solve: a proof of
//   unsolvability where the relaxation sees no dead end, or a shortest plan, where every reachable
//   state fits the budget.
// States are stored over the literals usable actions change (the rest keep init's value), so a
// task that grounds many literals no action touches (mystery: 4,500, some 100 change) stores
// each state in a few words.
// - eliminate_redundant_actions: greedy action elimination (Nakhost and Müller 2010): drop an
//   action and every later one that no longer applies whenever the goal still holds at the end.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "btforge/planner/problem.hpp"

namespace btforge::planner {

struct SearchLimits {
  std::uint64_t max_states = 4'000'000;  // distinct states stored
  // Work (SearchResult::work): a budget that gives the same result on a busy or idle machine.
  std::uint64_t max_work = std::numeric_limits<std::uint64_t>::max();
  double max_seconds = 10.0;  // wall-clock time, or CPU time of the thread if cpu_time
  bool cpu_time = false;      // a budget other processes do not eat (still load-dependent)
  // Told the search's work so far every 256 limit checks (SolveOptions::progress); it
  // changes nothing the search does. Empty: not called.
  std::function<void(std::uint64_t work)> on_work;
};

enum class SearchOutcome {
  Found,       // `plan` reaches the goal from init
  Unsolvable,  // the whole reachable state space (relaxed dead ends pruned) was searched
  GaveUp,      // a limit was hit; `reason` names it
};

struct SearchResult {
  SearchOutcome outcome = SearchOutcome::GaveUp;
  std::vector<model::ActionId> plan;
  std::string reason;           // "state limit 4000000" / "time limit 10 s" / proof text
  std::uint64_t expanded = 0;   // states whose successors were generated
  std::uint64_t evaluated = 0;  // heuristic evaluations
  std::uint64_t stored = 0;     // distinct states seen
  // The heuristic's work (RelaxedHeuristic::work) plus the actions looked at for successors:
  // deterministic, about proportional to the search's time.
  std::uint64_t work = 0;
  bool time_limit = false;  // stopped by max_seconds (the only load-dependent outcome)
  bool stalled = false;     // greedy search: stopped by GreedyOptions::stall_work
  int initial_h = 0;        // the heuristic of init (h_max for A*: a lower bound)
  int best_h = 0;           // greedy search: the least FF value of an expanded state
  double seconds = 0.0;
};

// The greedy search's configuration (btforge/planner/search/search.cpp). Defaults: LAMA-first's lazy greedy
// search, the FF and landmark-count heuristics alternating with a preferred-operator queue each,
// boosted by 1000 on progress, plus a type-based exploration queue.
struct GreedyOptions {
  bool landmarks = true;  // the landmark-count heuristic's two queues (btforge/planner/heuristics/landmarks.hpp)
  // Disjunctive landmarks in the count too (LandmarkGraph's, as Fast Downward's lm_rhw finds
  // them). Off by default, nowhere on yet: in every greedy search they lengthen the 230 set's
  // visitall plans by a fifth (the quality passes); in LAMA-first's configuration (the helpful
  // stage of btforge/planner/solve) they solve childsnack pfile11-2 in 618 states but lose hiking
  // ptesting-2-2-8 (bench/RESULTS.md, "Childsnack: disjunctive landmarks").
  bool disjunctive_landmarks = false;
  // Landmarks found one step behind the possible first achievers too (LandmarkGraph's
  // one_step_back): with them the count matches Fast Downward's lm_rhw on freecell (p20: 96 at
  // init, not 52), so LAMA-first's stages (btforge/planner/solve) take them. Off by default: in
  // the default configuration they cost freecell p15 and p18 their first search
  // (bench/RESULTS.md, "Freecell p20: LAMA-first's difference").
  bool one_step_landmarks = false;
  bool preferred = true;  // preferred-operator queues: FF's helpful actions, landmark achievers
  // Whether the landmark achievers (LandmarkGraph::preferred) count as preferred too. Fast
  // Downward's LAMA-first says no (landmark_sum with pref=false); here they help or hurt by the
  // instance: with successors in random order pipesworld-tankage p19 takes about 230 states
  // without them and is not solved in 4,500 with them, p17 the other way round
  // (bench/RESULTS.md, "Pipesworld-tankage p19 and p34").
  bool landmark_preferred = true;
  // Successors queued in action-id order (the domain's actions in file order, as Fast Downward)
  // instead of the successor index's: the lazy search queues them all under the parent's
  // values, so this order breaks every tie (bench/RESULTS.md, "Pipesworld-tankage p19 and p34").
  bool id_order = false;
  bool type_based = true;  // a type-based queue on (h_FF, depth) (btforge/planner/search/open_list.hpp)
  bool novelty = true;     // a queue of successors that make a literal true first at their FF value
  int boost = 1000;        // preferred queues' head start after a heuristic improves
  // Where the task has action costs (has_action_costs): FF and the landmark count weigh each
  // action by its cost + 1 (LAMA's plusone), so the plan found is cheap, not just short. Off by
  // default, as in LAMA-first: cost-aware greedy search solves fewer tasks in a budget
  // (transport, elevators), so btforge/planner/solve runs it as a quality pass after the unit one.
  // The type-based and novelty queues keep the relaxed plan's length as their key.
  bool costs = false;
  std::uint64_t seed = 0;  // the type-based queue's random choices
  // When more than this much work (SearchResult::work) passes without a new best FF or landmark
  // value, the search gives up ("no progress"), so that another search can have the budget; 0:
  // never.
  std::uint64_t stall_work = 0;
};

// `usable` (optional, per action): actions the search may apply; the others are provably
// useless (btforge/planner/analysis/analysis: unreachable from init), which keeps the branching factor low.
SearchResult greedy_search(const Problem& problem, const SearchLimits& limits, const std::vector<char>& usable = {});
SearchResult greedy_search(const Problem& problem, const SearchLimits& limits, const GreedyOptions& options,
                           const std::vector<char>& usable = {});
SearchResult astar_search(const Problem& problem, const SearchLimits& limits, const std::vector<char>& usable = {});
// Blind breadth-first search with duplicate detection: no heuristic, so a state costs only its
// successors, and exhausting the reachable states proves unsolvability where the relaxation sees
// no dead end (mystery prob12: a goal every relaxed plan reaches). Its plan is shortest.
SearchResult exhaustive_search(const Problem& problem, const SearchLimits& limits,
                               const std::vector<char>& usable = {});
// Eager weighted A* on FF, f = g + weight * h_FF: not optimal, but its plans are usually shorter
// than greedy search's (the quality pass of btforge/planner/solve). `below`: only plans shorter than it
// are looked for (paths that cannot beat it are pruned; exhausting them gives GaveUp).
// With `costs` (and a task with action costs, has_action_costs) g is the plan's cost and `below`
// a cost: the search minimises cost, FF counting cost + 1 per action.
SearchResult weighted_astar_search(const Problem& problem, const SearchLimits& limits, int weight,
                                   const std::vector<char>& usable = {},
                                   std::size_t below = std::numeric_limits<std::size_t>::max(), bool costs = false);

// Whether plans are to minimise action costs (model::Domain::action_costs).
bool has_action_costs(const model::Grounded& g);
// The sum of the plan's action costs (each 1 without action costs).
std::uint64_t plan_cost(const model::Grounded& g, const std::vector<model::ActionId>& plan);

// CPU seconds of the calling thread (SearchLimits::cpu_time).
double thread_cpu_seconds();

// Whether `plan` applies in order from `init` and ends in a state where every `goal` holds.
bool plan_reaches_goal(const model::Grounded& g, const model::State& init, const std::vector<model::LiteralId>& goal,
                       const std::vector<model::ActionId>& plan);
std::vector<model::ActionId> eliminate_redundant_actions(const model::Grounded& g, const model::State& init,
                                                         const std::vector<model::LiteralId>& goal,
                                                         std::vector<model::ActionId> plan);

}  // namespace btforge::planner
