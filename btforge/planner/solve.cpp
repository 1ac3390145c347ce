#include "btforge/planner/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "btforge/bt/executor.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/search/agenda.hpp"
#include "btforge/planner/analysis/goal_order.hpp"
#include "btforge/planner/search/plan_improve.hpp"
#include "btforge/planner/search/plan_tree.hpp"
#include "btforge/planner/heuristics/relaxed.hpp"
#include "btforge/model/axioms.hpp"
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
  for (model::ActionId a : plan)
    budget += static_cast<std::uint64_t>(std::max(1, g.actions[static_cast<std::size_t>(a)].duration_ticks)) + 1;
  const auto check = [&] {
    model::StripsWorld world(g);
    world.reset();
    world.set_state(p.init);
    bt::Executor ex(base.tree);
    bt::Status st = bt::Status::Running;
    std::uint64_t ticks = 0;
    for (; ticks < budget && st == bt::Status::Running; ++ticks) st = ex.tick(world);
    base.stats.ticks += ticks;
    base.stats.executed_actions = world.executed().size();
    base.stats.nodes = base.tree.size();
    base.stats.depth = base.tree.depth();
    return st;
  };
  bt::Status st = check();
  if (st != bt::Status::Success && model::has_derived(g) && !plan.empty()) {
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

// Appends `fallback` as the last branch of r's tree (a Fallback at the root, as the plan's
// regression tree is), and updates the tree statistics. A fallback too deep to read back (PA-BT's
// tree on visitall is 1,631 levels deep) is left out: the plan's tree alone is the one shipped.
void with_fallback(Result& r, const bt::Tree& fallback) {
  if (fallback.empty() || r.tree.empty() || !fits_as_last_branch(fallback)) return;
  if (r.tree[0].kind == bt::NodeKind::Fallback)
    r.tree.insert_child(0, r.tree.child_count(0), fallback);
  else
    r.tree = bt::Tree::make_control(bt::NodeKind::Fallback, {r.tree, fallback});
  r.stats.nodes = r.tree.size();
  r.stats.depth = r.tree.depth();
}

}  // namespace

// The actions `tree` executes ticked from init in the symbolic world.
std::vector<model::ActionId> executed_plan(const Problem& p, const bt::Tree& tree) {
  model::StripsWorld world(*p.grounded);
  world.reset();
  world.set_state(p.init);
  bt::Executor ex(tree);
  bt::Status st = bt::Status::Running;
  for (std::uint64_t t = 0; t < 1'000'000 && st == bt::Status::Running; ++t) st = ex.tick(world);
  return world.executed();
}

Result solve(const Problem& problem, const SolveOptions& options) {
  const auto start = Clock::now();
  const Analysis analysis(problem);
  Result r = solve(analysis, options);
  r.stats.planning_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

Result solve(const Analysis& analysis, const SolveOptions& options) {
  const auto start = Clock::now();
  const double cpu_start = thread_cpu_seconds();
  const auto cpu_spent = [&] { return thread_cpu_seconds() - cpu_start; };
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const Problem& p = analysis.problem();
  const model::Grounded& g = analysis.grounded();
  const auto done = [&](Result r) {
    r.stats.planning_seconds = elapsed();
    return r;
  };

  Result pabt;
  // PA-BT expands a condition into the actions that add it; no action adds a derived atom (its
  // rules do), so a task with derived predicates goes to the complete search.
  const bool derived = model::has_derived(g);
  if (derived && options.use_pabt) {
    pabt.status = Status::GaveUp;
    pabt.reason = "PA-BT does not expand derived predicates; the complete search plans this task";
    if (!options.use_search) return done(std::move(pabt));
  }
  if (options.use_pabt && !derived) {
    pabt = plan(analysis, options.limits);
    if (pabt.status == Status::Unreachable) {
      pabt.reason = "unsolvable (proved: " + pabt.reason + ")";
      return done(std::move(pabt));
    }
    if (p.goal.empty()) return done(std::move(pabt));
    if (pabt.status == Status::Solved && !options.quality_check) return done(std::move(pabt));
    if (!options.use_search) {
      if (pabt.status != Status::Solved) pabt.reason = "gave up (limit or dead end of PA-BT): " + pabt.reason;
      return done(std::move(pabt));
    }
  } else if (p.goal.empty()) {
    pabt.status = Status::GaveUp;
    pabt.reason = "the goal is empty: there is nothing to plan";
    return done(std::move(pabt));
  }
  const bool pabt_solved = options.use_pabt && pabt.status == Status::Solved;
  // With action costs the candidates compete on cost, weighted A* minimises it, and the bounds
  // on length (h_max, LM-cut, FF) say nothing about it.
  const bool costs = has_action_costs(g);
  const auto measure = [&](const std::vector<model::ActionId>& plan) -> std::uint64_t {
    return costs ? plan_cost(g, plan) : plan.size();
  };
  const std::vector<model::ActionId> pabt_plan =
      pabt_solved ? executed_plan(p, pabt.tree) : std::vector<model::ActionId>{};
  const auto pabt_measure = static_cast<double>(measure(pabt_plan));
  std::size_t lower_bound = 0;  // no plan is shorter (h_max or LM-cut of init, when computed)
  bool suspicious = false;      // PA-BT's plan is much longer than FF(init)
  SearchLimits boosted;         // the passes' budget when suspicious and the greedy pass makes headway

  std::vector<char> usable(g.action_count(), 0);
  for (std::size_t a = 0; a < usable.size(); ++a) usable[a] = analysis.usable(static_cast<model::ActionId>(a)) ? 1 : 0;
  // Time is only the safety net: what remains of the solve's, but never less than the search's
  // share of it, so that a PA-BT stopped by its own net leaves the search its time.
  const double remaining = std::max(
      {0.05, options.limits.max_seconds - cpu_spent(), options.search_time_share * options.limits.max_seconds});
  SearchLimits quality;
  quality.max_seconds = std::min(remaining, options.search.max_seconds);
  quality.max_states = options.quality_max_states;
  SearchLimits complete = options.search;
  complete.max_seconds = std::min(options.search.max_seconds, remaining);
  complete.cpu_time = true;
  complete.max_work = std::min(complete.max_work, options.search_work);
  // PA-BT's own work, deterministic: ticks times tree size bounds the conditions it ticked.
  const double pabt_units = static_cast<double>(pabt.stats.ticks) * static_cast<double>(pabt.stats.nodes);
  if (pabt_solved) {
    // PA-BT has a tree: the quality passes share a budget of work (SearchResult::work), never
    // time, so that a task gives the same tree on an idle or a loaded machine. The CPU time
    // limit is a safety net far above what the work takes; Statistics::time_limits counts it.
    quality.max_work = std::max<std::uint64_t>(options.quality_pass_work,
                                               static_cast<std::uint64_t>(options.quality_work_per_pabt * pabt_units));
    quality.max_seconds = std::min(quality.max_seconds, options.quality_safety_seconds);
    quality.cpu_time = true;
    RelaxedHeuristic ff(g, p.goal, usable);
    std::vector<std::uint64_t> words((g.literal_count() + 63) / 64, 0);
    for (std::size_t l = 0; l < p.init.size(); ++l)
      if (p.init.test(l)) words[l >> 6] |= std::uint64_t{1} << (l & 63);
    // A candidate replaces PA-BT's tree only when quality_ratio times its length is below
    // PA-BT's, and no plan is shorter than an admissible bound: when the bound rules that out,
    // the passes cannot help (on small tasks PA-BT's plans are often optimal).
    const double executed = static_cast<double>(pabt.stats.executed_actions);
    if (!costs) {
      const int hmax0 = ff.hmax(words.data());
      if (hmax0 != RelaxedHeuristic::kInfinite && static_cast<double>(hmax0) * options.quality_ratio >= executed)
        return done(std::move(pabt));
      lower_bound = static_cast<std::size_t>(hmax0);
      const auto lmcut_work = static_cast<std::uint64_t>(options.lmcut_work_per_pabt * pabt_units) + 200'000;
      const int lmcut0 = ff.lmcut(words.data(), lmcut_work);
      if (lmcut0 >= 0 && lmcut0 != RelaxedHeuristic::kInfinite &&
          static_cast<double>(lmcut0) * options.quality_ratio >= executed)
        return done(std::move(pabt));
      if (lmcut0 >= 0 && lmcut0 != RelaxedHeuristic::kInfinite)
        lower_bound = std::max(lower_bound, static_cast<std::size_t>(lmcut0));
    }
    // A PA-BT plan much longer than the FF estimate of init (a relaxed plan's length) is
    // likely poor: the passes get `suspicious_boost` times the budget.
    const int h0 = ff.ff(words.data());
    if (h0 != RelaxedHeuristic::kInfinite && executed > options.suspicious_ratio * static_cast<double>(h0)) {
      suspicious = true;
      boosted = quality;
      boosted.max_work = static_cast<std::uint64_t>(static_cast<double>(quality.max_work) * options.suspicious_boost);
      boosted.max_states = std::min<std::uint64_t>(
          options.search.max_states, quality.max_states * static_cast<std::uint64_t>(options.suspicious_boost));
    }
    complete = quality;
  }

  // Candidate plans, shortest wins: the greedy search's, weighted A*'s, and PA-BT's own
  // executed actions; each after removing redundant actions.
  std::vector<model::ActionId> best;
  std::string best_method;
  const auto offer = [&](const std::vector<model::ActionId>& plan, const char* method) {
    std::vector<model::ActionId> shorter = eliminate_redundant_actions(g, p.init, p.goal, plan);
    if (best_method.empty() || measure(shorter) < measure(best)) {
      best = std::move(shorter);
      best_method = method;
    }
  };
  // With PA-BT's tree in hand the passes share one budget: quality.max_work in all (and the
  // safety net, quality.max_seconds of CPU time in all).
  const double passes_start = thread_cpu_seconds();
  std::uint64_t work_spent = 0;
  std::uint32_t time_limits = 0;
  std::uint64_t search_work = 0;  // every search's, for Statistics::search_work
  const auto account = [&](const SearchResult& r) {
    work_spent += r.work;
    search_work += r.work;
    if (r.time_limit) ++time_limits;
  };
  const auto budget_left = [&] {
    SearchLimits l = quality;
    if (pabt_solved) l.max_seconds -= thread_cpu_seconds() - passes_start;
    l.max_work = l.max_work > work_spent ? l.max_work - work_spent : 0;
    return l;
  };
  const GreedyOptions& greedy = pabt_solved ? options.quality_greedy : options.greedy;
  const double search_start = cpu_spent();
  SearchLimits whole = complete;
  if (!pabt_solved) {
    // The agenda's share is kept in work; time stays the safety net of both.
    whole.max_work = static_cast<std::uint64_t>(static_cast<double>(complete.max_work) * (1.0 - options.agenda_share));
  }
  SearchResult s = greedy_search(p, whole, greedy, usable);
  account(s);
  const char* search_method = "search-gbfs-ff";
  if (!pabt_solved && s.outcome == SearchOutcome::GaveUp && options.agenda_share > 0.0) {
    // The whole task's search stopped at a limit: one search per goal, in PA-BT's goal order.
    SearchLimits rest = complete;
    rest.max_seconds = complete.max_seconds - (cpu_spent() - search_start);
    rest.max_work = complete.max_work > s.work ? complete.max_work - s.work : 0;
    const std::vector<model::LiteralId> order = order_literals(analysis.threats(), p.goal, &p.init).order;
    SearchResult a = agenda_search(p, order, rest, greedy, usable);
    account(a);
    if (a.outcome == SearchOutcome::Found) {
      s = std::move(a);
      search_method = "search-agenda-ff";
    } else {
      s.reason += "; by goal agenda: " + a.reason;
    }
  }
  if (!pabt_solved) {
    // The complete search's plan: the passes after it get the boosted budget of work, their own.
    quality.max_work =
        static_cast<std::uint64_t>(static_cast<double>(options.quality_pass_work) * options.suspicious_boost);
    work_spent = 0;
  }
  std::uint32_t searches = 1;
  if (suspicious) {
    // The boosted budget only where it can pay: the greedy pass found a plan in the normal one,
    // or its FF progress there, scaled by the boost, projects a plan with room to spare (on tall
    // Blocksworld it moves FF by 2-13% in 30 ms and never gets there; logistics 23-40%).
    const bool found = s.outcome == SearchOutcome::Found;
    const double progress = s.initial_h > 0 && s.initial_h != RelaxedHeuristic::kInfinite
                                ? 1.0 - static_cast<double>(s.best_h) / static_cast<double>(s.initial_h)
                                : 0.0;
    suspicious = found || progress * options.suspicious_boost >= options.boost_margin;
    if (suspicious) {
      quality = boosted;
      if (!found) {
        s = greedy_search(p, budget_left(), greedy, usable);
        account(s);
        ++searches;
      }
    }
  }
  if (s.outcome == SearchOutcome::Found) {
    offer(s.plan, search_method);
    if (costs && !greedy.costs) {
      // The unit search's plan is short; the cost-aware one, on what budget is left, is
      // often cheaper (woodworking, parcprinter, barman) and gives weighted A* a lower bound.
      GreedyOptions costed = greedy;
      costed.costs = true;
      SearchLimits half = budget_left();  // the other half is weighted A*'s
      half.max_work /= 2;
      const SearchResult c = greedy_search(p, half, costed, usable);
      account(c);
      ++searches;
      if (c.outcome == SearchOutcome::Found) offer(c.plan, "search-gbfs-ff-costs");
    }
    // Anytime improvement (LAMA's restarts): weighted A* with falling weights, each looking
    // only for plans shorter than the best so far and, when PA-BT has a tree, short enough to
    // replace it.
    for (int weight : options.quality_weights) {
      auto below = static_cast<std::size_t>(measure(best));
      if (pabt_solved)
        below = std::min(below, static_cast<std::size_t>(std::ceil(pabt_measure / options.quality_ratio)));
      if (below <= lower_bound) break;  // nothing shorter exists
      const SearchLimits left = budget_left();
      if (left.max_seconds <= 0.0 || left.max_work == 0) break;
      const SearchResult w = weighted_astar_search(p, left, weight, usable, below, costs);
      account(w);
      ++searches;
      if (w.outcome == SearchOutcome::Found) offer(w.plan, "search-wastar-ff");
    }
  }
  Result base = pabt;
  base.partial_tree = bt::Tree();
  base.stats.searches = searches;
  // Window shortening of the best plan, on a work budget of its own (at most the passes').
  const auto shorten = [&](std::uint64_t cap) {
    ShortenLimits sl = options.shorten;
    sl.max_work = std::min(sl.max_work, cap);
    ShortenStats ss;
    // Windows end at a regressed condition, which says nothing sound about a derived atom.
    if (best.size() > lower_bound && sl.max_work > 0 && !derived) {
      // Windows get shorter, not always cheaper: with costs the cheaper plan is kept.
      std::vector<model::ActionId> shorter = shorten_windows(g, p.init, p.goal, best, sl, usable, &ss);
      if (measure(shorter) <= measure(best)) best = std::move(shorter);
    }
    time_limits += ss.time_limit ? 1 : 0;
  };
  const std::uint32_t pabt_time_limits = pabt.stats.time_limits;
  const auto stamp = [&](Result& r) {
    r.stats.searches = searches;
    r.stats.time_limits = pabt_time_limits + time_limits;
    r.stats.search_work = search_work;
  };
  if (pabt_solved) {
    offer(pabt_plan, "pabt-plan");
    // Where PA-BT's plan looks fine (Blocksworld) shortening never found anything in the suite.
    if (suspicious) shorten(quality.max_work);
    stamp(pabt);
    stamp(base);
    if (static_cast<double>(measure(best)) * options.quality_ratio >= pabt_measure) return done(std::move(pabt));
    Result r = from_plan(p, best, std::move(base), best_method);
    if (r.status != Status::Solved) return done(std::move(pabt));
    // The plan's regression tree covers the states along the shorter plan only; a disturbance
    // that leaves them (a dropped brick on the table) would fail it. PA-BT's tree, as its last
    // branch, covers the rest, so the tree is as reactive as PA-BT's and as short from init as
    // the plan (its branches come first).
    with_fallback(r, pabt.tree);
    return done(std::move(r));
  }
  const std::string before = options.use_pabt ? "; PA-BT had stopped: " + pabt.reason : std::string();
  switch (s.outcome) {
    case SearchOutcome::Found: {
      shorten(options.shorten.max_work);
      stamp(base);
      Result r = from_plan(p, best, std::move(base), best_method);
      if (derived && r.status == Status::Solved) r.reason = pabt.reason;
      return done(std::move(r));
    }
    case SearchOutcome::Unsolvable:
      stamp(base);
      base.status = Status::Unreachable;
      base.reason = "unsolvable (proved: " + s.reason + ")";
      return done(std::move(base));
    case SearchOutcome::GaveUp: break;
  }
  stamp(base);
  base.status = Status::GaveUp;
  base.reason = "gave up (limit: search " + s.reason + ", " + std::to_string(s.stored) + " states)" + before;
  base.partial_tree = pabt.partial_tree;
  return done(std::move(base));
}

}  // namespace btforge::planner
