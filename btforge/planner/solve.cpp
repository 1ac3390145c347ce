#include "btforge/planner/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>

#include "btforge/bt/executor.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/search/agenda.hpp"
#include "btforge/planner/analysis/goal_order.hpp"
#include "btforge/planner/search/plan_improve.hpp"
#include "btforge/planner/search/plan_tree.hpp"
#include "btforge/planner/heuristics/relaxed.hpp"
#include "btforge/model/axioms.hpp"
#include "btforge/model/effects.hpp"
#include "btforge/model/goal_checks.hpp"
#include "btforge/model/strips_world.hpp"

namespace btforge::planner {

namespace {

using Clock = std::chrono::steady_clock;

// The regression tree of `plan`, checked as PA-BT's trees are: ticked in the symbolic world
// from init it must reach Success. Fills the tree statistics.
Result from_plan(const Problem& p, const std::vector<model::ActionId>& plan, Result base, const std::string& method) {
  const model::Grounded& g = *p.grounded;
  base.tree = tree_from_plan(g, p.goal, plan, &p.init);
  base.partial_tree = bt::Tree();
  base.method = method;
  base.plan_length = plan.size();
  base.literal = -1;
  base.reason.clear();
  std::uint64_t budget = 16;
  for (model::ActionId a : plan) budget += static_cast<std::uint64_t>(std::max(1, g.action(a).duration_ticks)) + 1;
  const auto check = [&] {
    model::StripsWorld world(g);
    world.reset();
    world.set_state(p.init);
    bt::Executor ex(base.tree);
    const model::TickRun run = model::tick_until_done(ex, world, budget);
    base.stats.ticks += run.evaluated;
    base.stats.executed_actions = world.executed().size();
    base.stats.nodes = base.tree.size();
    base.stats.depth = base.tree.depth();
    return run.status;
  };
  bt::Status st = check();
  if (st != bt::Status::Success && (model::has_derived(g) || model::has_conditional(g)) && !plan.empty()) {
    // The derived regression holds along the plan's states but need not be sufficient off them
    // (derived_regression.cpp): then the plan itself, as a Sequence with memory before the goal
    // test, which executes it step by step and succeeds only at the goal.
    std::vector<bt::Tree> steps, root;
    for (model::ActionId a : plan) steps.push_back(bt::Tree::make_leaf(bt::Node::action(a)));
    root.push_back(bt::Tree::make_control(bt::NodeKind::SequenceMemory, steps));
    for (model::LiteralId l : p.goal) root.push_back(bt::Tree::make_leaf(bt::Node::condition(l)));
    base.tree = bt::Tree::make_control(bt::NodeKind::Sequence, root);
    base.method = method + "-sequence";
    st = check();
  }
  if (st != bt::Status::Success) {
    // A bug, not a property of the task: say so rather than hand out a tree that fails.
    base.status = Status::GaveUp;
    base.reason = "internal error: the tree built from the " + std::to_string(plan.size()) +
                  "-step search plan does not reach the goal from init";
    base.partial_tree = std::move(base.tree);
    base.tree = bt::Tree();
    return base;
  }
  base.status = Status::Solved;
  return base;
}

// Whether the plan's regression tree acts wherever `fallback` can start an action, so that
// `fallback` as its last branch runs only after one of the plan tree's actions failed. The plan
// tree runs the latest step whose R_i holds (its action's preconditions are in R_i); an action of
// `fallback` starts only where its preconditions hold (the action contract, rule 1), and where
// they include some R_i the plan tree acts there too. Its goal test is R_n. Then the last branch
// adds no state the tree recovers from and turns a random failure of a cheap step (rule 5), which
// would be retried on the next tick, into a run of the costlier alternative in the same tick.
// Derived and conditional regressions hold along the plan's states only: kept.
// Returns "" when it does, else why not (Result::fallback_kept).
std::string plan_tree_uncovered(const Problem& p, const std::vector<model::ActionId>& plan, const bt::Tree& fallback) {
  const model::Grounded& g = *p.grounded;
  if (model::has_derived(g)) return "the regression of a plan with derived predicates holds along its states only";
  if (model::has_conditional(g)) return "the regression of a plan with conditional effects holds along its states only";
  const auto regions = regress_plan(g, p.goal, plan);
  for (const bt::Node& n : fallback.nodes()) {
    if (n.kind != bt::NodeKind::Action) continue;
    std::vector<model::LiteralId> pre = g.action(n.leaf).pre;
    std::sort(pre.begin(), pre.end());
    const auto inside = [&](const std::vector<model::LiteralId>& r) {
      return std::includes(pre.begin(), pre.end(), r.begin(), r.end());
    };
    if (std::none_of(regions.begin(), regions.end(), inside))
      return g.action(n.leaf).name + " is outside the plan's regression";
  }
  return "";
}

// Appends `fallback` as the last branch of r's tree (a Fallback at the root, as the plan's
// regression tree is), and updates the tree statistics. A fallback too deep to read back (PA-BT's
// tree on visitall is 1,631 levels deep) is left out: the plan's tree alone is the one shipped.
// So is one the plan's tree covers (plan_tree_uncovered) when `retry_covered` (SolveOptions::
// retry_covered_steps); otherwise r.fallback_kept says why it stays.
void with_fallback(Result& r, const bt::Tree& fallback, const Problem& p, const std::vector<model::ActionId>& plan,
                   bool retry_covered) {
  if (fallback.empty() || r.tree.empty() || !fits_as_last_branch(fallback)) return;
  if (retry_covered) {
    r.fallback_kept = plan_tree_uncovered(p, plan, fallback);
    if (r.fallback_kept.empty()) return;
  }
  if (r.tree[0].kind == bt::NodeKind::Fallback)
    r.tree.insert_child(0, r.tree.child_count(0), fallback);
  else
    r.tree = bt::Tree::make_control(bt::NodeKind::Fallback, {r.tree, fallback});
  r.stats.nodes = r.tree.size();
  r.stats.depth = r.tree.depth();
}

// The solve's clocks: Statistics::planning_seconds in CPU seconds of the planning thread, as the
// safety nets are (wall_seconds on the wall clock). `wall` (Limits::max_seconds) is a hard one: every stage's net
// is at most what is left of it, so a solve stops near it whatever the work budgets allow.
struct Clocks {
  explicit Clocks(double wall_seconds) : wall(wall_seconds) {}
  Clock::time_point start = Clock::now();
  double cpu_start = thread_cpu_seconds();
  double wall;
  double cpu_spent() const { return thread_cpu_seconds() - cpu_start; }
  double left() const { return wall - cpu_spent(); }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
};

// SolveOptions::progress: the stage that runs and the work of the whole solve so far, added up
// from what PA-BT and each search count of themselves (a count below the one before is a new
// search's: the old one's is kept). Empty without a progress callback.
class ProgressSink {
 public:
  explicit ProgressSink(std::function<void(const SolveProgress&)> report) : report_(std::move(report)) {}
  void stage(const char* name) {
    if (!report_) return;
    base_ += last_;
    last_ = 0;
    stage_ = name;
    report_(SolveProgress{stage_, base_});
  }
  std::function<void(std::uint64_t)> counter() {
    if (!report_) return {};
    return [this](std::uint64_t work) {
      if (work < last_) base_ += last_;
      last_ = work;
      report_(SolveProgress{stage_, base_ + last_});
    };
  }

 private:
  std::function<void(const SolveProgress&)> report_;
  const char* stage_ = "";
  std::uint64_t base_ = 0, last_ = 0;
};

// What every stage after PA-BT reads: the task, the actions the searches may apply, and the
// measure plans compete on (with action costs their cost, since weighted A* minimises it and
// the bounds on length, h_max, LM-cut and FF, say nothing about it; otherwise their length).
struct Task {
  const Analysis& analysis;
  const Problem& p;
  const model::Grounded& g;
  bool costs;
  std::vector<char> usable;

  explicit Task(const Analysis& a)
      : analysis(a), p(a.problem()), g(a.grounded()), costs(has_action_costs(g)), usable(g.action_count(), 0) {
    for (std::size_t i = 0; i < usable.size(); ++i) usable[i] = a.usable(static_cast<model::ActionId>(i)) ? 1 : 0;
  }
  std::uint64_t measure(const std::vector<model::ActionId>& plan) const {
    return costs ? plan_cost(g, plan) : plan.size();
  }
};

// Stage 1, PA-BT: its result, final when it proved the task unsolvable, the goal is empty, or
// nothing may run after it (no quality check, no search).
struct PabtStage {
  Result result;
  bool final = false;
};

// A goal beyond a conjunction is one derived atom (docs/ARCHITECTURE.md, "ADL", Goals). When it is
// the task's only derived predicate, each of its rules' bodies is a conjunction of basic literals,
// a goal PA-BT plans for: the bodies, fewest unmet in init first. Empty for any other task.
std::vector<std::vector<model::LiteralId>> compiled_goal_bodies(const Analysis& analysis) {
  const model::Grounded& g = analysis.grounded();
  const std::vector<model::LiteralId>& goal = analysis.problem().goal;
  if (goal.size() != 1 || !model::is_compiled_goal_predicate(*g.domain, g.literal(goal.front()).predicate)) return {};
  std::vector<std::pair<std::size_t, std::vector<model::LiteralId>>> ranked;
  for (const model::GroundAxiom& ax : g.axioms) {
    if (ax.head != goal.front()) return {};
    std::size_t unmet = 0;
    for (model::LiteralId l : ax.body) unmet += analysis.problem().init.test(bt::to_index(l)) ? 0 : 1;
    ranked.emplace_back(unmet, ax.body);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<model::LiteralId>> out;
  for (auto& r : ranked) out.push_back(std::move(r.second));
  return out;
}

// PA-BT for a compiled goal: the tree of the first body it solves (of the first few), under a
// root that tests the goal atom first, Fallback(goal-reached, tree). The atom is re-evaluated in
// every state, so the root succeeds wherever some disjunct holds, and the body's tree succeeds
// only where its body, hence the atom, holds. Never Unreachable: another body may still be
// reachable, so the complete search decides.
//
// The bodies share the one budget, as PA-BT's further runs share theirs (pabt.cpp): each runs on
// what the earlier ones left of `limits` (counted work, ticks, expansions, CPU net), and the
// result counts them all, so a compiled goal costs at most what a plain one may
// (tests/planner/pabt_compiled_test.cpp).
Result pabt_for_compiled_goal(const Analysis& analysis, const std::vector<std::vector<model::LiteralId>>& bodies,
                              const Limits& limits) {
  constexpr std::size_t kMaxBodies = 4;
  const model::LiteralId atom = analysis.problem().goal.front();
  Result last;
  // A goal no disjunct of which is reachable is proved so here, as plan() proves a plain goal,
  // naming the disjuncts (Reachability::explain_goal) instead of leaving it to the search.
  if (std::string why = analysis.unreachable_goal(&last.literal); !why.empty()) {
    last.status = Status::Unreachable;
    last.reason = std::move(why);
    return last;
  }
  const auto left = [](std::uint64_t budget, std::uint64_t spent) { return budget > spent ? budget - spent : 0; };
  Statistics spent;
  std::size_t tried = 0;
  const auto counted = [&](Result r) {
    r.stats.work = spent.work;
    r.stats.ticks = spent.ticks;
    r.stats.expansions = spent.expansions;
    r.stats.conflicts_resolved = spent.conflicts_resolved;
    r.stats.alternatives_pruned = spent.alternatives_pruned;
    r.stats.time_limits = spent.time_limits;
    r.stats.planning_seconds = spent.planning_seconds;
    r.stats.wall_seconds = spent.wall_seconds;
    return r;
  };
  for (std::size_t k = 0; k < std::min(kMaxBodies, bodies.size()); ++k) {
    Limits within = limits;
    within.max_work = left(limits.max_work, spent.work);
    within.max_ticks = left(limits.max_ticks, spent.ticks);
    within.max_expansions = left(limits.max_expansions, spent.expansions + spent.conflicts_resolved);
    within.max_seconds = limits.max_seconds - spent.planning_seconds;
    if (within.max_work == 0 || within.max_ticks == 0 || within.max_expansions == 0 || within.max_seconds <= 0.0 ||
        spent.time_limits > 0)
      break;
    ++tried;
    Problem sub = analysis.problem();
    sub.goal = bodies[k];
    const Analysis body_analysis(sub);
    Result r = sub.goal.empty() ? Result{} : plan(body_analysis, within);
    if (sub.goal.empty()) r.status = Status::Solved;
    spent.work += r.stats.work;
    spent.ticks += r.stats.ticks;
    spent.expansions += r.stats.expansions;
    spent.conflicts_resolved += r.stats.conflicts_resolved;
    spent.alternatives_pruned += r.stats.alternatives_pruned;
    spent.time_limits += r.stats.time_limits;
    spent.planning_seconds += r.stats.planning_seconds;
    spent.wall_seconds += r.stats.wall_seconds;
    if (r.status != Status::Solved) {
      last = std::move(r);
      continue;
    }
    const bt::Tree test = bt::Tree::make_leaf(bt::Node::condition(atom));
    r.tree = r.tree.empty() ? test : bt::Tree::make_control(bt::NodeKind::Fallback, {test, r.tree});
    r.stats.nodes = r.tree.size();
    r.stats.depth = r.tree.depth();
    return counted(std::move(r));
  }
  last.status = Status::GaveUp;
  last.reason = "PA-BT found no tree for the first " + std::to_string(tried) + " of " + std::to_string(bodies.size()) +
                " disjunct(s) of the goal within its budget: " + last.reason;
  return counted(std::move(last));
}

PabtStage try_pabt(const Analysis& analysis, const SolveOptions& options) {
  PabtStage out;
  Result& pabt = out.result;
  const bool empty_goal = analysis.problem().goal.empty();
  const std::vector<std::vector<model::LiteralId>> goal_bodies =
      options.use_pabt ? compiled_goal_bodies(analysis) : std::vector<std::vector<model::LiteralId>>{};
  // PA-BT expands a condition into the actions that add it; no action adds a derived atom (its
  // rules do), so a task with derived predicates goes to the complete search, unless the only
  // one is a compiled goal's atom (pabt_for_compiled_goal).
  if (options.use_pabt && model::has_derived(analysis.grounded()) && goal_bodies.empty()) {
    // A compiled goal none of whose disjuncts is left (each contradicts itself) is proved here,
    // by what the goal says, as plan() proves a plain goal.
    const std::vector<model::LiteralId>& goal = analysis.problem().goal;
    if (goal.size() == 1 && model::is_compiled_goal_predicate(*analysis.grounded().domain,
                                                              analysis.grounded().literal(goal.front()).predicate))
      if (std::string why = analysis.unreachable_goal(&pabt.literal); !why.empty()) {
        pabt.status = Status::Unreachable;
        pabt.reason = "unsolvable (proved: " + why + ")";
        out.final = true;
        return out;
      }
    pabt.status = Status::GaveUp;
    pabt.reason = "PA-BT does not expand derived predicates; the complete search plans this task";
    out.final = !options.use_search;
    return out;
  }
  if (!options.use_pabt) {
    if (empty_goal) {
      pabt.status = Status::GaveUp;
      pabt.reason = "the goal is empty: there is nothing to plan";
      out.final = true;
    }
    return out;
  }
  // Within the hard wall the complete search keeps its share of the net.
  Limits limits = options.limits;
  if (options.use_search) limits.max_seconds *= 1.0 - options.search_time_share;
  pabt = goal_bodies.empty() ? plan(analysis, limits) : pabt_for_compiled_goal(analysis, goal_bodies, limits);
  if (pabt.status == Status::Unreachable) {
    pabt.reason = "unsolvable (proved: " + pabt.reason + ")";
    out.final = true;
  } else if (empty_goal || (pabt.status == Status::Solved && !options.quality_check)) {
    out.final = true;
  } else if (!options.use_search) {
    if (pabt.status != Status::Solved) pabt.reason = "gave up (limit or dead end of PA-BT): " + pabt.reason;
    out.final = true;
  }
  return out;
}

// The searches' budgets, and what stage 2 learnt of PA-BT's plan.
struct Budgets {
  SearchLimits quality;         // every quality pass together
  SearchLimits complete;        // the first search (and the goal agenda after it)
  SearchLimits boosted;         // the passes' budget when suspicious and the greedy pass makes headway
  bool suspicious = false;      // PA-BT's plan is much longer than FF(init)
  std::size_t lower_bound = 0;  // no plan is shorter (h_max or LM-cut of init, when computed)
};

// Time is only the safety net: what remains of the solve's (PA-BT's own net left the search its
// share of it).
Budgets search_budgets(const SolveOptions& options, double cpu_spent) {
  const double remaining = std::max(0.0, options.limits.max_seconds - cpu_spent);
  Budgets b;
  b.quality.max_seconds = std::min(remaining, options.search.max_seconds);
  b.quality.max_states = options.quality_max_states;
  b.quality.on_work = options.search.on_work;
  b.complete = options.search;
  b.complete.max_seconds = std::min(options.search.max_seconds, remaining);
  b.complete.cpu_time = true;
  b.complete.max_work = std::min(b.complete.max_work, options.search_work);
  return b;
}

// Stage 2, analyse PA-BT's plan: the quality passes share a budget of work
// (SearchResult::work), never time, so that a task gives the same tree on an idle or a loaded
// machine; the CPU time limit is a safety net far above what the work takes
// (Statistics::time_limits counts it). False when the passes cannot help: a candidate
// replaces PA-BT's tree only when quality_ratio times its length is below PA-BT's, and no plan
// is shorter than an admissible bound of init (on small tasks PA-BT's plans are often optimal).
bool passes_can_help(const Task& t, const SolveOptions& options, double pabt_units, double executed, Budgets& b) {
  b.quality.max_work = std::max<std::uint64_t>(options.quality_pass_work,
                                               static_cast<std::uint64_t>(options.quality_work_per_pabt * pabt_units));
  b.quality.max_seconds = std::min(b.quality.max_seconds, options.quality_safety_seconds);
  b.quality.cpu_time = true;
  RelaxedHeuristic ff(t.g, t.p.goal, t.usable);
  std::vector<std::uint64_t> words((t.g.literal_count() + 63) / 64, 0);
  for (std::size_t l = 0; l < t.p.init.size(); ++l)
    if (t.p.init.test(l)) words[l >> 6] |= std::uint64_t{1} << (l & 63);
  if (!t.costs) {
    const int hmax0 = ff.hmax(words.data());
    if (hmax0 != RelaxedHeuristic::kInfinite && static_cast<double>(hmax0) * options.quality_ratio >= executed)
      return false;
    b.lower_bound = static_cast<std::size_t>(hmax0);
    const auto lmcut_work = static_cast<std::uint64_t>(options.lmcut_work_per_pabt * pabt_units) + 200'000;
    const int lmcut0 = ff.lmcut(words.data(), lmcut_work);
    if (lmcut0 >= 0 && lmcut0 != RelaxedHeuristic::kInfinite &&
        static_cast<double>(lmcut0) * options.quality_ratio >= executed)
      return false;
    if (lmcut0 >= 0 && lmcut0 != RelaxedHeuristic::kInfinite)
      b.lower_bound = std::max(b.lower_bound, static_cast<std::size_t>(lmcut0));
  }
  // A PA-BT plan much longer than the FF estimate of init (a relaxed plan's length) is
  // likely poor: the passes get `suspicious_boost` times the budget.
  const int h0 = ff.ff(words.data());
  if (h0 != RelaxedHeuristic::kInfinite && executed > options.suspicious_ratio * static_cast<double>(h0)) {
    b.suspicious = true;
    b.boosted = b.quality;
    b.boosted.max_work = static_cast<std::uint64_t>(static_cast<double>(b.quality.max_work) * options.suspicious_boost);
    b.boosted.max_states = std::min<std::uint64_t>(
        options.search.max_states, b.quality.max_states * static_cast<std::uint64_t>(options.suspicious_boost));
  }
  b.complete = b.quality;
  return true;
}

// Candidate plans, shortest (cheapest) wins: the searches' and PA-BT's own executed actions,
// each after removing redundant actions.
struct Candidates {
  const Task& t;
  std::vector<model::ActionId> best;
  std::string method;

  void offer(const std::vector<model::ActionId>& plan, const char* m) {
    std::vector<model::ActionId> shorter = eliminate_redundant_actions(t.g, t.p.init, t.p.goal, plan);
    if (method.empty() || t.measure(shorter) < t.measure(best)) {
      best = std::move(shorter);
      method = m;
    }
  }
};

// The passes' one budget (quality.max_work in all, and with PA-BT's tree in hand the safety
// net, quality.max_seconds of CPU time in all) and what every search spent.
struct Passes {
  explicit Passes(const Clocks& c) : clocks(c) {}
  const Clocks& clocks;  // every net ends at the solve's hard wall
  SearchLimits quality;
  bool timed = false;  // the safety net counts from `start` (PA-BT has a tree)
  double start = thread_cpu_seconds();
  std::uint64_t work_spent = 0;
  std::uint64_t search_work = 0;  // every search's, for Statistics::search_work
  std::uint32_t time_limits = 0;
  std::uint32_t searches = 0;

  void account(const SearchResult& r) {
    work_spent += r.work;
    search_work += r.work;
    if (r.time_limit) ++time_limits;
  }
  SearchLimits left() const {
    SearchLimits l = quality;
    if (timed) l.max_seconds -= thread_cpu_seconds() - start;
    l.max_seconds = std::min(l.max_seconds, clocks.left());
    l.max_work = l.max_work > work_spent ? l.max_work - work_spent : 0;
    return l;
  }
};

// Stage 3, the search: greedy best-first on the whole task; when PA-BT gave up and that search
// stops at a limit, one search per goal in PA-BT's goal order (the agenda keeps its share of
// the work; time stays the safety net of both).
struct FirstSearch {
  SearchResult s;
  const char* method = "search-gbfs-ff";
};

FirstSearch first_search(const Task& t, const SolveOptions& options, const GreedyOptions& greedy, bool pabt_solved,
                         const SearchLimits& complete, const Clocks& clocks, Passes& passes) {
  const double search_start = clocks.cpu_spent();
  SearchLimits whole = complete;
  if (!pabt_solved) {
    whole.max_work = static_cast<std::uint64_t>(static_cast<double>(complete.max_work) * (1.0 - options.agenda_share));
    // Its safety net keeps the later stages' share of the time as its budget keeps their share of
    // the work: where its work is undercounted (childsnack's 4,500 successors a state, 18,000
    // uncounted queue pushes) the net, not the work, stopped it at 9.6 s of 10 and left them
    // nothing (bench/RESULTS.md, "IPC: the last FD-under-1-s misses").
    whole.max_seconds = complete.max_seconds * (1.0 - options.agenda_share);
  }
  FirstSearch out;
  SearchResult& s = out.s;
  GreedyOptions first = greedy;
  if (!pabt_solved && options.unpreferred_share > 0.0)
    first.stall_work = static_cast<std::uint64_t>(options.stall_share * static_cast<double>(complete.max_work));
  s = greedy_search(t.p, whole, first, t.usable);
  passes.account(s);
  passes.searches = 1;
  if (pabt_solved || s.outcome != SearchOutcome::GaveUp) return out;
  std::uint64_t spent = s.work;
  const auto rest = [&](double share) {
    SearchLimits l = complete;
    l.max_seconds = std::min(complete.max_seconds - (clocks.cpu_spent() - search_start), clocks.left());
    l.max_work = complete.max_work > spent ? complete.max_work - spent : 0;
    if (share < 1.0) l.max_work = std::min(l.max_work, static_cast<std::uint64_t>(share * complete.max_work));
    return l;
  };
  // A later greedy stage on its share of what is left: true when it decided the task (its result
  // is then the search's), else its reason joins the first search's.
  const auto stage = [&](const GreedyOptions& o, double share, const char* method, const char* label) {
    SearchResult u = greedy_search(t.p, rest(share), o, t.usable);
    passes.account(u);
    ++passes.searches;
    spent += u.work;
    if (u.outcome != SearchOutcome::GaveUp) {
      out.method = method;
      s = std::move(u);
      return true;
    }
    s.reason += std::string("; ") + label + ": " + u.reason;
    return false;
  };
  // LAMA-first's configuration (the helpful stage's below), optionally with disjunctive landmarks.
  const auto lama_first = [&](bool disjunctive) {
    GreedyOptions o = greedy;
    o.landmark_preferred = false;
    o.id_order = true;
    o.type_based = false;
    o.novelty = false;
    o.disjunctive_landmarks = disjunctive;
    o.one_step_landmarks = true;
    return o;
  };
  const bool lama_differs = greedy.preferred && greedy.landmarks && greedy.landmark_preferred;
  if (options.disjunctive_share > 0.0 && lama_differs && !greedy.disjunctive_landmarks) {
    // A disjunctive landmark (some tray at the table) tells states apart that its simple ones
    // count alike (btforge/planner/heuristics/landmarks.hpp); a short probe, before the stages
    // that need a third of the work, since in the helpful stage's place they lose other tasks.
    if (stage(lama_first(true), options.disjunctive_share, "search-gbfs-ff-disjunctive",
              "LAMA-first with disjunctive landmarks"))
      return out;
  }
  if (options.helpful_share > 0.0 && lama_differs) {
    // Fast Downward's LAMA-first prefers FF's helpful actions only, breaks ties in operator
    // order and has no exploration queue; neither configuration wins alone (pipesworld-tankage
    // p19 and p34 and hiking need LAMA-first's, p17 and p25 lose with it: bench/RESULTS.md,
    // "Pipesworld-tankage p19 and p34"), so it gets a share after the default one stops. The
    // type-based and novelty queues take pops from its boosted queues: on hiking's ptesting-2-4-8
    // it needs 1.77 G work with them, 0.83 G without.
    const GreedyOptions helpful = lama_first(greedy.disjunctive_landmarks);
    const double share =
        s.stalled ? std::min(options.helpful_share, options.helpful_stalled_share) : options.helpful_share;
    if (stage(helpful, share, "search-gbfs-ff-helpful", "with FF's helpful actions only")) return out;
  }
  if (options.unpreferred_share > 0.0 && greedy.preferred) {
    // Preferred operators can lead the search into a region of low FF values it must exhaust
    // before looking elsewhere (mystery prob10 and prob19: FF 5 after 7 steps, then thousands of
    // states without progress); the same search without them, which takes successors in the
    // heuristic's order only, reaches the goal in a few hundred states there.
    GreedyOptions plain = greedy;
    plain.preferred = false;
    if (stage(plain, options.unpreferred_share, "search-gbfs-ff-unpreferred", "without preferred operators"))
      return out;
  }
  if (options.agenda_share > 0.0) {
    const std::vector<model::LiteralId> order = order_literals(t.analysis.threats(), t.p.goal, &t.p.init).order;
    SearchResult a = agenda_search(t.p, order, rest(1.0), greedy, t.usable);
    passes.account(a);
    if (a.outcome == SearchOutcome::Found) {
      s = std::move(a);
      out.method = "search-agenda-ff";
      return out;
    }
    s.reason += "; by goal agenda: " + a.reason;
  }
  if (options.exhaustive_work > 0) {
    // The heuristic searches spend most of their work per state on the relaxation; a blind one
    // spends it on successors only, so it exhausts a reachable space many times larger (mystery
    // prob12: no relaxed dead end at init, yet no plan). Its own budget: it runs only where
    // everything else gave up.
    SearchLimits blind = rest(1.0);
    blind.max_work = options.exhaustive_work;
    SearchResult e = exhaustive_search(t.p, blind, t.usable);
    passes.account(e);
    ++passes.searches;
    if (e.outcome != SearchOutcome::GaveUp) {
      s = std::move(e);
      out.method = "search-bfs";
      return out;
    }
    s.reason += "; breadth first: " + e.reason;
  }
  return out;
}

// The boosted budget only where it can pay: the greedy pass found a plan in the normal one, or
// its FF progress there, scaled by the boost, projects a plan with room to spare (on tall
// Blocksworld it moves FF by 2-13% in 30 ms and never gets there; logistics 23-40%). Then the
// passes get it, and a greedy pass that found nothing runs again on it.
void boost_if_promising(const Task& t, const SolveOptions& options, const GreedyOptions& greedy, Budgets& b,
                        FirstSearch& search, Passes& passes) {
  const SearchResult& s = search.s;
  const bool found = s.outcome == SearchOutcome::Found;
  const double progress = s.initial_h > 0 && s.initial_h != RelaxedHeuristic::kInfinite
                              ? 1.0 - static_cast<double>(s.best_h) / static_cast<double>(s.initial_h)
                              : 0.0;
  b.suspicious = found || progress * options.suspicious_boost >= options.boost_margin;
  if (!b.suspicious && options.explore_work > 0 && !greedy.landmarks) {
    // The focused pass (FF and its helpful actions) crawls across FF's plateaus: on visitall
    // each cell left far away is one, and PA-BT's plan walks the grid to and fro (1.6-2x LAMA's
    // length). The complete search's configuration, whose landmark and novelty queues leave a
    // plateau, gets the boosted budget but stops once explore_work passes without a new best
    // value, so that where it cannot pay (tall Blocksworld) it costs little.
    GreedyOptions full = options.greedy;
    full.stall_work = options.explore_work;
    SearchResult e = greedy_search(t.p, b.boosted, full, t.usable);
    passes.account(e);
    ++passes.searches;
    if (e.outcome == SearchOutcome::Found) {
      search.s = std::move(e);
      search.method = "search-gbfs-ff-explore";
      b.suspicious = true;
    }
    return;
  }
  if (!b.suspicious) return;
  passes.quality = b.boosted;
  if (found) return;
  search.s = greedy_search(t.p, passes.left(), greedy, t.usable);
  passes.account(search.s);
  ++passes.searches;
}

// Stage 4, improve the search's plan: with action costs the cost-aware greedy search on half
// of what budget is left, then anytime weighted A* (LAMA's restarts) with falling weights, each
// looking only for plans shorter than the best so far and below `replaces` (when PA-BT has a
// tree, what is short enough to replace it).
void improve(const Task& t, const SolveOptions& options, const GreedyOptions& greedy, const FirstSearch& search,
             std::size_t replaces, std::size_t lower_bound, Passes& passes, Candidates& c) {
  c.offer(search.s.plan, search.method);
  if (t.costs && !greedy.costs) {
    // The unit search's plan is short; the cost-aware one is often cheaper (woodworking,
    // parcprinter, barman) and gives weighted A* a lower bound.
    GreedyOptions costed = greedy;
    costed.costs = true;
    SearchLimits half = passes.left();  // the other half is weighted A*'s
    half.max_work /= 2;
    const SearchResult r = greedy_search(t.p, half, costed, t.usable);
    passes.account(r);
    ++passes.searches;
    if (r.outcome == SearchOutcome::Found) c.offer(r.plan, "search-gbfs-ff-costs");
  }
  for (int weight : options.quality_weights) {
    const auto below = std::min(static_cast<std::size_t>(t.measure(c.best)), replaces);
    if (below <= lower_bound) break;  // nothing shorter exists
    const SearchLimits left = passes.left();
    if (left.max_seconds <= 0.0 || left.max_work == 0) break;
    const SearchResult w = weighted_astar_search(t.p, left, weight, t.usable, below, t.costs);
    passes.account(w);
    ++passes.searches;
    if (w.outcome == SearchOutcome::Found) c.offer(w.plan, "search-wastar-ff");
  }
}

// Window shortening of the best plan, on a work budget of its own (at most `cap`). Windows get
// shorter, not always cheaper: with costs the cheaper plan is kept.
void shorten(const Task& t, const ShortenLimits& limits, std::uint64_t cap, std::size_t lower_bound, Candidates& c,
             Passes& passes) {
  ShortenLimits sl = limits;
  sl.max_work = std::min(std::max(sl.max_work, sl.work_per_action * c.best.size()), cap);
  sl.max_seconds = std::min(sl.max_seconds, passes.clocks.left());
  ShortenStats ss;
  // Windows end at a regressed condition, which says nothing sound about a derived atom.
  if (c.best.size() > lower_bound && sl.max_work > 0 && !model::has_derived(t.g) && !model::has_conditional(t.g)) {
    std::vector<model::ActionId> shorter = shorten_windows(t.g, t.p.init, t.p.goal, c.best, sl, t.usable, &ss);
    if (t.measure(shorter) <= t.measure(c.best)) c.best = std::move(shorter);
  }
  passes.time_limits += ss.time_limit ? 1 : 0;
}

// Plan neighbourhood graph search of the best plan, after window shortening and on the same
// terms: not where regression is unsound, never a costlier plan.
void improve_in_neighbourhood(const Task& t, const NeighbourhoodLimits& limits, std::size_t lower_bound, Candidates& c,
                              Passes& passes) {
  if (c.best.size() <= lower_bound || limits.max_work == 0 || model::has_derived(t.g) || model::has_conditional(t.g))
    return;
  NeighbourhoodStats ns;
  NeighbourhoodLimits within = limits;
  within.max_seconds = std::min(within.max_seconds, passes.clocks.left());
  std::vector<model::ActionId> better =
      neighbourhood_search(t.g, t.p.init, t.p.goal, c.best, within, t.costs, t.usable, &ns);
  if (t.measure(better) <= t.measure(c.best)) c.best = std::move(better);
  passes.search_work += ns.work;
  passes.time_limits += ns.time_limit ? 1 : 0;
}

// The statistics every search adds to a result.
void stamp(Result& r, const Passes& passes, std::uint32_t pabt_time_limits) {
  r.stats.searches = passes.searches;
  r.stats.time_limits = pabt_time_limits + passes.time_limits;
  r.stats.search_work = passes.search_work;
}

// Stage 5 with PA-BT's tree: the best candidate's tree when quality_ratio times its measure is
// below PA-BT's plan's, PA-BT's tree otherwise. The plan's regression tree covers the states
// along the shorter plan only; a disturbance that leaves them (a dropped brick on the table)
// would fail it. PA-BT's tree, as its last branch, covers the rest, so the tree is as reactive
// as PA-BT's and as short from init as the plan (its branches come first).
Result choose_tree(const Task& t, const SolveOptions& options, Result pabt, double pabt_measure, double judged,
                   const Candidates& c, const Passes& passes) {
  Result base = pabt;
  base.partial_tree = bt::Tree();
  const std::uint32_t pabt_time_limits = pabt.stats.time_limits;
  stamp(pabt, passes, pabt_time_limits);
  stamp(base, passes, pabt_time_limits);
  const auto best = static_cast<double>(t.measure(c.best));
  if (best * options.quality_ratio >= judged || best >= pabt_measure) return pabt;
  Result r = from_plan(t.p, c.best, std::move(base), c.method);
  if (r.status != Status::Solved) return pabt;
  const std::size_t plan_nodes = r.tree.size();
  with_fallback(r, pabt.tree, t.p, c.best, options.retry_covered_steps);
  close_failures(t.p, options, r, r.tree.size() > plan_nodes);
  return r;
}

// Stage 5 without it: the search's tree, or why there is none (with PA-BT's reason and partial
// tree when it ran).
Result report_search(const Task& t, const SolveOptions& options, const Result& pabt, const SearchResult& s,
                     const char* method, const Candidates& c, const Passes& passes) {
  Result base = pabt;
  base.partial_tree = bt::Tree();
  stamp(base, passes, pabt.stats.time_limits);
  switch (s.outcome) {
    case SearchOutcome::Found: {
      Result r = from_plan(t.p, c.best, std::move(base), c.method);
      if ((model::has_derived(t.g) || model::has_conditional(t.g)) && r.status == Status::Solved)
        r.reason = pabt.reason;
      if (options.use_pabt && r.status == Status::Solved) r.pabt_stopped = pabt.reason;
      return r;
    }
    case SearchOutcome::Unsolvable:
      base.status = Status::Unreachable;
      base.method = method;  // the search proved it, not PA-BT
      base.reason = "unsolvable (proved: " + s.reason + ")";
      return base;
    case SearchOutcome::GaveUp: break;
  }
  const std::string before = options.use_pabt ? "; PA-BT had stopped: " + pabt.reason : std::string();
  base.status = Status::GaveUp;
  base.reason = "gave up (limit: search " + s.reason + ", " + std::to_string(s.stored) + " states)" + before;
  base.partial_tree = pabt.partial_tree;
  return base;
}

}  // namespace

// The actions `tree` executes ticked from init in the symbolic world.
std::vector<model::ActionId> executed_plan(const Problem& p, const bt::Tree& tree) {
  model::StripsWorld world(*p.grounded);
  world.reset();
  world.set_state(p.init);
  bt::Executor ex(tree);
  // PA-BT's tree reached the goal in PA-BT's own run from init, whatever its actions' durations.
  model::tick_until_done(ex, world, UINT64_MAX, 1'000'000);
  return world.executed();
}

Result solve(const Problem& problem, const SolveOptions& options) {
  const auto start = Clock::now();
  const double cpu_start = thread_cpu_seconds();
  // The analysis (reachability, mutexes) takes seconds of a big task before any stage counts.
  if (options.progress) options.progress(SolveProgress{"analysis", 0});
  const Analysis analysis(problem);
  Result r = solve(analysis, options);
  r.stats.planning_seconds = thread_cpu_seconds() - cpu_start;
  r.stats.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

Result solve(const Analysis& analysis, const SolveOptions& given) {
  const Clocks clocks(given.limits.max_seconds);
  ProgressSink progress(given.progress);
  SolveOptions wired;
  if (given.progress) {
    wired = given;
    wired.limits.on_work = progress.counter();
    wired.search.on_work = progress.counter();
  }
  const SolveOptions& options = given.progress ? wired : given;
  const auto done = [&](Result r) {
    // Every tree shipped goes through the failure closure, whichever stage made it: PA-BT's tree
    // alone dead-ends too where a random failure moves a Fallback on to a second achiever that
    // adds less (tests/planner/failure_closure_test.cpp, kits). choose_tree closes the combined
    // tree itself, with PA-BT's branch kept last.
    if (!r.stats.closure_ran) {
      progress.stage("failure closure");
      close_failures(analysis.problem(), options, r, false);
    }
    r.stats.planning_seconds = clocks.cpu_spent();
    r.stats.wall_seconds = clocks.elapsed();
    return r;
  };
  progress.stage(options.use_pabt ? "pabt" : "search");
  PabtStage stage = try_pabt(analysis, options);
  if (stage.final) return done(std::move(stage.result));
  Result& pabt = stage.result;
  const bool pabt_solved = options.use_pabt && pabt.status == Status::Solved;
  const Task t(analysis);
  const std::vector<model::ActionId> pabt_plan =
      pabt_solved ? executed_plan(t.p, pabt.tree) : std::vector<model::ActionId>{};
  const auto pabt_measure = static_cast<double>(t.measure(pabt_plan));
  // PA-BT's opportunistic tree may be shorter than its plain one (btforge/planner/pabt/pabt.hpp):
  // the passes' budgets and the quality rule judge the task by the plain tree, so a search plan
  // replaces PA-BT's tree wherever it replaced the plain one, and only when it is shorter still.
  const double judged = std::max(
      pabt_measure, static_cast<double>(t.costs ? pabt.stats.plain_executed_cost : pabt.stats.plain_executed_actions));
  const double judged_actions =
      static_cast<double>(std::max(pabt.stats.executed_actions, pabt.stats.plain_executed_actions));
  Budgets b = search_budgets(options, clocks.cpu_spent());
  // PA-BT's own work, deterministic: ticks times tree size bounds the conditions it ticked (the
  // plain tree's, when PA-BT also planned one).
  const double pabt_units = std::max(pabt.stats.plain_work_units,
                                     static_cast<double>(pabt.stats.ticks) * static_cast<double>(pabt.stats.nodes));
  if (pabt_solved && !passes_can_help(t, options, pabt_units, judged_actions, b)) return done(std::move(pabt));

  Candidates c{t, {}, {}};
  Passes passes(clocks);
  passes.quality = b.quality;
  passes.timed = pabt_solved;
  const GreedyOptions& greedy = pabt_solved ? options.quality_greedy : options.greedy;
  progress.stage(pabt_solved ? "improve" : "search");
  FirstSearch search = first_search(t, options, greedy, pabt_solved, b.complete, clocks, passes);
  if (!pabt_solved) {
    // The complete search's plan: the passes after it get the boosted budget of work, their own.
    passes.quality.max_work =
        static_cast<std::uint64_t>(static_cast<double>(options.quality_pass_work) * options.suspicious_boost);
    passes.work_spent = 0;
  }
  if (b.suspicious) boost_if_promising(t, options, greedy, b, search, passes);
  if (search.s.outcome == SearchOutcome::Found) {
    const std::size_t replaces = pabt_solved ? static_cast<std::size_t>(std::ceil(judged / options.quality_ratio))
                                             : std::numeric_limits<std::size_t>::max();
    progress.stage("improve");
    improve(t, options, greedy, search, replaces, b.lower_bound, passes, c);
  }
  if (pabt_solved) {
    c.offer(pabt_plan, "pabt-plan");
    // Where PA-BT's plan looks fine (Blocksworld) shortening never found anything in the suite.
    progress.stage("shorten");
    if (b.suspicious) shorten(t, options.shorten, passes.quality.max_work, b.lower_bound, c, passes);
    progress.stage("neighbourhood");
    improve_in_neighbourhood(t, options.neighbourhood, b.lower_bound, c, passes);
    progress.stage("failure closure");
    return done(choose_tree(t, options, std::move(pabt), pabt_measure, judged, c, passes));
  }
  if (search.s.outcome == SearchOutcome::Found) {
    progress.stage("shorten");
    shorten(t, options.shorten, options.shorten.max_work, b.lower_bound, c, passes);
    progress.stage("neighbourhood");
    improve_in_neighbourhood(t, options.neighbourhood, b.lower_bound, c, passes);
  }
  return done(report_search(t, options, pabt, search.s, search.method, c, passes));
}

}  // namespace btforge::planner
