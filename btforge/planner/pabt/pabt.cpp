#include "btforge/planner/pabt/pabt.hpp"

#include "btforge/planner/search/search.hpp"

#include <algorithm>
#include <chrono>
#include <random>

#include "btforge/bt/executor.hpp"
#include "btforge/planner/pabt/expansion.hpp"
#include "btforge/planner/pabt/livelock.hpp"
#include "btforge/planner/pabt/ticker.hpp"
#include "btforge/model/strips_world.hpp"

namespace btforge::planner {

const char* to_string(Status status) {
  switch (status) {
    case Status::Solved: return "solved";
    case Status::Unreachable: return "unreachable";
    case Status::GaveUp: return "gave_up";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

// Opportunistic planning from this many further goal orders (plan(), below); their tie draws
// are seeded apart from the restarts'.
constexpr std::uint32_t kOrderVariants = 4;
constexpr std::uint32_t kVariantSeed = 1000;
// After a solved first run, each further one (plain PA-BT, then the order variants) works at most
// this many times as much as it did, and never beyond what is left of Limits::max_work. On the
// Blocksworld bench (random 10-50 blocks, tall 40-50) a further run needs 1.0x the first's work
// at the median, 2.6x at the 97th percentile, 4.1x at most; 4 keeps every figure of that bench
// (bench/RESULTS.md, "PA-BT's further runs on counted work").
constexpr std::uint64_t kVariantWorkFactor = 4;

// What the safety net reads (Limits::cpu_clock), PA-BT's counted work so far being `work`.
double cpu_seconds(const Limits& limits, std::uint64_t work) {
  return limits.cpu_clock ? limits.cpu_clock(work) : thread_cpu_seconds();
}

// The goal literal planning is stuck on: the first one in tree order that does not hold.
model::LiteralId first_unmet_goal(const Problem& p, const model::State& s, const bt::Tree& tree,
                                  const model::Grounded& g) {
  // Top-level order of the tree (goals may have been reordered by priority increases).
  std::vector<std::int32_t> kids;
  if (!tree.empty() && bt::is_control(tree[0].kind))
    kids = tree.children(0);
  else if (!tree.empty())
    kids.push_back(0);
  for (std::int32_t k : kids) {
    const model::LiteralId l = guarded_literal(tree, g, k);
    if (l >= 0 && !s.test(bt::to_index(l)) && std::find(p.goal.begin(), p.goal.end(), l) != p.goal.end()) return l;
  }
  for (model::LiteralId l : p.goal)
    if (!s.test(bt::to_index(l))) return l;
  return p.goal.empty() ? -1 : p.goal.front();
}

// One planning attempt from a given top-level goal order. `retryable` is set when it stopped on
// a dead end or a livelock (not on a bound): another goal order may get through.
// With `opportunities` (the goal order's edges) the expander places achievers opportunistically
// (Expander::set_opportunities); `run` receives the executed actions of a solved attempt and
// how many opportunistic alternatives and promoted goals it took.
using Edges = std::vector<std::pair<model::LiteralId, model::LiteralId>>;
struct AttemptRun {
  std::vector<model::ActionId> executed;
  std::size_t opportunities = 0;
  model::State reached;  // the state a solved attempt's last run ended in (the goal holds)
};

Result attempt(const Analysis& analysis, const Limits& limits, const std::vector<model::LiteralId>& goal_order,
               Clock::time_point start, double cpu_start, double stats_start, std::uint64_t work_before,
               const Statistics& carried, bool& retryable, const Edges* opportunities, AttemptRun& run) {
  const Problem& problem = analysis.problem();
  const model::Grounded& g = analysis.grounded();
  Result result;
  result.stats = carried;
  retryable = false;
  PlanTree t;
  const Expander* taken_by = nullptr;
  const auto expander_taken = [&]() -> std::size_t { return taken_by ? taken_by->opportunities_taken() : 0; };
  auto finish = [&](Status status, std::string reason, model::LiteralId literal) {
    result.status = status;
    result.reason = std::move(reason);
    result.literal = literal;
    if (status != Status::Solved) {
      result.partial_tree = t.tree;
      result.tree = bt::Tree();
    }
    result.stats.nodes = result.tree.size();
    result.stats.depth = result.tree.depth();
    result.stats.planning_seconds = thread_cpu_seconds() - stats_start;
    result.stats.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    run.opportunities += expander_taken();
    return result;
  };
  const auto name = [&](model::LiteralId l) { return l < 0 ? std::string("the goal") : g.literal_name(l); };

  {
    std::vector<bt::Tree> goals;
    for (model::LiteralId l : goal_order) goals.push_back(bt::Tree::make_leaf(bt::Node::condition(l)));
    t.tree = goals.size() == 1 ? goals.front() : bt::Tree::make_control(bt::NodeKind::Sequence, goals);
    t.expanded.assign(t.tree.size(), 0);
  }

  Expander expander(analysis, result.stats);
  taken_by = &expander;
  if (opportunities) expander.set_opportunities(problem.goal, *opportunities);
  model::StripsWorld world(g);
  Ticker executor(t.tree);
  LivelockWatch livelock;  // the actions completed since the tree last changed
  const auto holds = [&](model::LiteralId l) { return world.holds(l); };
  std::uint64_t next_poll = result.stats.work;  // the net's next reading, in counted work

  for (std::uint32_t round = 0; round < limits.max_rounds; ++round) {
    ++result.stats.rounds;
    world.reset();
    world.set_state(problem.init);
    executor.reset();
    livelock.clear();
    std::uint64_t changes = 0;
    std::size_t executed = 0;
    bool succeeded = false;
    while (result.stats.ticks < limits.max_ticks) {
      if (result.stats.work >= limits.max_work) {
        const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
        return finish(Status::GaveUp,
                      "work limit " + std::to_string(limits.max_work) + " reached while achieving " + name(l), l);
      }
      // The safety net counts the thread's CPU time: other processes on the machine do not eat it.
      if (result.stats.work >= next_poll) {
        next_poll = result.stats.work + std::max<std::uint64_t>(limits.net_poll_work, 1);
        if (cpu_seconds(limits, work_before + result.stats.work) - cpu_start > limits.max_seconds) {
          ++result.stats.time_limits;
          const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
          return finish(Status::GaveUp,
                        "time limit " + std::to_string(limits.max_seconds) + " s reached while achieving " + name(l),
                        l);
        }
      }
      const bt::Status st = executor.tick(world);
      ++result.stats.ticks;
      result.stats.work += executor.visited().size() + 1;
      // Ticks that repeat this one exactly (an action's duration) change nothing PA-BT looks at:
      // the limits count the ticks evaluated, so a task of slow actions plans as one of fast ones.
      if (st == bt::Status::Running) world.skip_quiet(UINT64_MAX);
      if (st == bt::Status::Success) {
        succeeded = true;
        break;
      }
      if (st == bt::Status::Running) {
        if (world.executed().size() != executed) {
          executed = world.executed().size();
          const model::ActionId done = world.executed().back();
          std::int32_t at = -1;
          for (std::int32_t r : executor.running())
            if (t.tree.node(r).leaf == done) at = r;
          if (livelock.repeats(at, done, world.state())) {
            // The same state after the same action with the same tree: it would repeat forever.
            // The paper's run-time conflict: an action in the loop undid a literal that a
            // higher-priority part of the tree had achieved; increase that action's priority.
            bool resolved = false;
            if (result.stats.expansions + result.stats.conflicts_resolved < limits.max_expansions) {
              executor.reset();
              result.stats.work += t.tree.size();
              resolved = livelock.resolve(expander, t, g);
            }
            if (!resolved) {
              retryable = true;
              const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
              return finish(Status::GaveUp,
                            name(l) + ": the tree keeps undoing and redoing it (a state repeats after " +
                                g.action(done).name + "); the conflict could not be resolved by a priority increase",
                            l);
            }
            ++changes;
            executor.reset();
            livelock.clear();
          }
        }
        continue;
      }
      // Failure: the first failing condition that has not been expanded.
      std::int32_t node = -1;
      for (std::int32_t i : executor.visited())
        if (executor.status(i) == bt::Status::Failure && t.tree.node(i).kind == bt::NodeKind::Condition &&
            !t.expanded[bt::to_index(i)]) {
          node = i;
          break;
        }
      if (node < 0) {
        // Every failing condition was expanded: name the goal and the dead end below it.
        retryable = true;
        const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
        std::string why = name(l) + ": no way found";
        for (std::int32_t i : executor.visited()) {
          const auto& n = t.tree.node(i);
          if (executor.status(i) != bt::Status::Failure || n.kind != bt::NodeKind::Condition) continue;
          const std::string dead = expander.dead_reason(n.leaf);
          if (dead.empty()) continue;
          why += " (" + g.literal_name(n.leaf) + ": " + dead + ")";
          break;
        }
        return finish(Status::GaveUp, why, l);
      }
      if (result.stats.expansions + result.stats.conflicts_resolved >= limits.max_expansions) {
        const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
        return finish(
            Status::GaveUp,
            "expansion limit " + std::to_string(limits.max_expansions) + " reached while achieving " + name(l), l);
      }
      executor.reset();  // before the tree changes: it clears the statuses it set
      result.stats.work += t.tree.size();
      if (opportunities && expander.promote_ready_goal(t, node, holds)) {
        ++changes;
        livelock.clear();
        continue;
      }
      const ExpandOutcome outcome = expander.expand(t, node, holds, limits.max_nodes);
      if (outcome == ExpandOutcome::TooBig) {
        const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
        return finish(Status::GaveUp,
                      "node limit " + std::to_string(limits.max_nodes) + " reached while achieving " + name(l), l);
      }
      if (outcome == ExpandOutcome::Dead) continue;  // only a flag changed: the tree acts the same
      ++changes;
      executor.reset();
      livelock.clear();
    }
    if (!succeeded) {
      const model::LiteralId l = first_unmet_goal(problem, world.state(), t.tree, g);
      return finish(Status::GaveUp,
                    "tick limit " + std::to_string(limits.max_ticks) + " reached while achieving " + name(l), l);
    }
    if (changes == 0) {
      result.stats.executed_actions = world.executed().size();
      run.executed = world.executed();
      run.reached = world.state();
      result.tree = std::move(t.tree);
      return finish(Status::Solved, {}, -1);
    }
  }
  const model::LiteralId l = first_unmet_goal(problem, problem.init, t.tree, g);
  return finish(
      Status::GaveUp,
      "round limit " + std::to_string(limits.max_rounds) + " reached: every run from init still changed the tree", l);
}

// The top-level goal order of a (partial) tree, goals it lacks appended in `fallback` order.
std::vector<model::LiteralId> top_level_goals(const bt::Tree& tree, const model::Grounded& g, const Problem& p,
                                              const std::vector<model::LiteralId>& fallback) {
  std::vector<model::LiteralId> out;
  const auto add = [&](model::LiteralId l) {
    if (l >= 0 && std::find(p.goal.begin(), p.goal.end(), l) != p.goal.end() &&
        std::find(out.begin(), out.end(), l) == out.end())
      out.push_back(l);
  };
  if (!tree.empty() && tree[0].kind == bt::NodeKind::Sequence)
    for (std::int32_t k : tree.children(0)) add(guarded_literal(tree, g, k));
  for (model::LiteralId l : fallback) add(l);
  return out;
}

// A goal literal that holds wherever the solved tree tests it (true from init, never undone on
// the way) stays a bare condition: no failure ever asked for its expansion, so after a
// disturbance that falsifies it (a sensor reading through StripsWorld::set_state) nothing in the
// tree could achieve it again. Each such top-level goal that an action adds becomes its PPA,
// Fallback(g, achievers...), expanded as it would be right after the disturbance: in the state
// the tree reached with g false, under the goals before it, never by a priority increase. The
// run from init is unchanged, since g held each time it was ticked there and the fallback then
// succeeds at its first child as the condition did; the expansion's work is counted.
void expand_bare_goals(const Analysis& analysis, const Limits& limits, const model::State& reached, Result& r) {
  const Problem& problem = analysis.problem();
  const model::Grounded& g = analysis.grounded();
  if (!limits.expand_bare_goals || r.status != Status::Solved || r.tree.empty()) return;
  const auto bare_goal = [&](std::int32_t node) {
    const bt::Node& n = r.tree.node(node);
    return n.kind == bt::NodeKind::Condition &&
           std::find(problem.goal.begin(), problem.goal.end(), n.leaf) != problem.goal.end() &&
           !g.achievers_of(n.leaf).empty();
  };
  std::vector<std::int32_t> bare;
  if (r.tree[0].kind == bt::NodeKind::Sequence) {
    for (std::int32_t k : r.tree.children(0))
      if (bare_goal(k)) bare.push_back(k);
  } else if (bare_goal(0)) {
    bare.push_back(0);
  }
  if (bare.empty()) return;
  PlanTree t = PlanTree::adopt(std::move(r.tree));
  Expander expander(analysis, r.stats);
  // From the last goal back, so that the earlier goals' node indices stay valid.
  for (auto it = bare.rbegin(); it != bare.rend(); ++it) {
    const model::LiteralId c = t.tree.node(*it).leaf;
    const model::LiteralId not_c = g.complement_of(c);
    const auto holds = [&](model::LiteralId l) {
      return l == c ? false : l == not_c ? true : reached.test(bt::to_index(l));
    };
    if (expander.expand_without_moves(t, *it, holds, limits.max_nodes) == ExpandOutcome::TooBig) break;
  }
  r.tree = std::move(t.tree);
  r.stats.nodes = r.tree.size();
  r.stats.depth = r.tree.depth();
}

}  // namespace

Result plan(const Problem& problem, const Limits& limits) {
  const auto start = Clock::now();
  // Statistics read the thread's CPU clock itself, never Limits::cpu_clock: that seam is the net's
  // clock, whose readings tests/planner/pabt_budget_test.cpp counts.
  const double stats_start = thread_cpu_seconds();
  Analysis analysis(problem);
  Result r = plan(analysis, limits);
  r.stats.planning_seconds = thread_cpu_seconds() - stats_start;
  r.stats.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

Result plan(const Analysis& analysis, const Limits& limits) {
  const auto start = Clock::now();
  const double cpu_start = cpu_seconds(limits, 0);
  const double stats_start = thread_cpu_seconds();  // as in plan(Problem) above
  const Problem& problem = analysis.problem();
  const model::Grounded& g = analysis.grounded();
  Result result;
  const auto stop = [&](Status status, std::string reason, model::LiteralId literal) {
    result.status = status;
    result.reason = std::move(reason);
    result.literal = literal;
    result.stats.planning_seconds = thread_cpu_seconds() - stats_start;
    result.stats.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  };
  if (problem.goal.empty()) return stop(Status::GaveUp, "the goal is empty: there is nothing to plan", -1);
  model::LiteralId bad = -1;
  if (std::string why = analysis.unreachable_goal(&bad); !why.empty()) return stop(Status::Unreachable, why, bad);

  // The goals, ordered so that achieving one does not break an earlier one.
  const GoalOrder graph = order_literals(analysis.threats(), problem.goal, &problem.init);
  const std::vector<model::LiteralId>& first = graph.order;
  // Another topological order of the threat graph, ties broken by a generator seeded with the
  // restart number (deterministic).
  const auto shuffled = [&](std::uint32_t seed) {
    std::mt19937_64 rng(0x5eedULL + seed);
    std::vector<model::LiteralId> rest = first, out;
    for (std::size_t guard = 0; !rest.empty() && guard < first.size(); ++guard) {
      std::vector<std::size_t> ready;
      for (std::size_t i = 0; i < rest.size(); ++i) {
        bool free = true;
        for (const auto& e : graph.edges)
          if (e.second == rest[i] && std::find(rest.begin(), rest.end(), e.first) != rest.end() && e.first != rest[i])
            free = false;
        if (free) ready.push_back(i);
      }
      if (ready.empty()) ready.push_back(0);                 // a cycle: take the earliest
      const std::size_t pick = ready[rng() % ready.size()];  // a 64-bit draw: no conversion
      out.push_back(rest[pick]);
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(pick));
    }
    out.insert(out.end(), rest.begin(), rest.end());
    return out;
  };
  // PA-BT's priority increases are local and the orders they decide may form a cycle (three
  // goals each of which has to undo the next one in some state); then the attempt ends in a dead
  // end or a livelock. A new attempt starts from the order the last one had reached, with the
  // goal it was stuck on moved first (goal agenda learning, bounded by max_restarts).
  const auto attempts = [&](const Limits& within, std::uint64_t work_before, const Edges* opportunities,
                            AttemptRun& run, const std::vector<model::LiteralId>& start_order) {
    Result out;
    std::vector<std::vector<model::LiteralId>> tried{start_order};
    std::vector<model::LiteralId> order = start_order;
    Statistics stats;
    for (std::uint32_t restart = 0; restart <= within.max_restarts; ++restart) {
      bool retryable = false;
      out = attempt(analysis, within, order, start, cpu_start, stats_start, work_before, stats, retryable,
                    opportunities, run);
      out.stats.restarts = restart;
      if (out.status == Status::Solved || !retryable) return out;
      stats = out.stats;
      std::vector<model::LiteralId> next = top_level_goals(out.partial_tree, g, problem, order);
      const auto move_first = [&](std::vector<model::LiteralId> v) {
        auto it = std::find(v.begin(), v.end(), out.literal);
        if (it != v.end()) std::rotate(v.begin(), it, it + 1);
        return v;
      };
      next = move_first(next);
      if (std::find(tried.begin(), tried.end(), next) != tried.end()) next = move_first(order);
      for (std::uint32_t k = 0; k < 8 && std::find(tried.begin(), tried.end(), next) != tried.end(); ++k)
        next = shuffled(restart * 8 + k);
      if (std::find(tried.begin(), tried.end(), next) != tried.end()) break;
      tried.push_back(next);
      order = std::move(next);
    }
    out.reason += " (after " + std::to_string(out.stats.restarts) + " restarts with other goal orders)";
    return out;
  };
  // First with opportunistic achievers and promoted goals (Expander::set_opportunities,
  // promote_ready_goal). Where none was ever taken every expansion was the plain one, so that is
  // PA-BT's tree. Otherwise which goal a digging step serves decides which blocks can go
  // straight to their final place, and the threat graph leaves many orders open: PA-BT without
  // opportunities, then the same opportunistic planning from kOrderVariants other topological
  // orders of it (ties drawn as the restarts draw them). The tree whose executed plan is shortest
  // (cheapest, with action costs) is kept, the plain one on a tie with the first, the earliest on
  // a tie among the others. All are PA-BT trees, equally reactive.
  //
  // The choice reads counted figures only, and so does every further run's budget: what is left
  // of limits.max_work, at most kVariantWorkFactor times the first run's work. All of PA-BT thus
  // stays within max_work, far below its CPU safety net, so the net never decides which tree is
  // kept on a task PA-BT solves within its budget. Where it fires anyway (a machine far slower
  // than the budget assumes) the run it cut is dropped, nothing more runs, and
  // Statistics::time_limits says so.
  const Edges& edges = graph.edges;
  AttemptRun best_run;
  Result best = attempts(limits, 0, &edges, best_run, first);
  if (best_run.opportunities == 0 || best.stats.time_limits > 0) {
    expand_bare_goals(analysis, limits, best_run.reached, best);
    return best;
  }
  const bool costs = has_action_costs(g);
  const auto measure = [&](const AttemptRun& r) { return costs ? plan_cost(g, r.executed) : r.executed.size(); };
  // A first run that gave up is no measure of what the others need: they may use all that is left.
  const std::uint64_t cap = best.status == Status::Solved ? kVariantWorkFactor * best.stats.work : limits.max_work;
  std::uint64_t work = best.stats.work;
  std::uint32_t time_limits = 0;
  // One further run on its budget; false when it cannot run or the net cut it.
  const auto run_on_budget = [&](const Edges* opportunities, const std::vector<model::LiteralId>& order, Result& out,
                                 AttemptRun& run) {
    Limits within = limits;
    within.max_work = std::min(limits.max_work > work ? limits.max_work - work : 0, cap);
    if (within.max_work == 0) return false;
    out = attempts(within, work, opportunities, run, order);
    work += out.stats.work;
    time_limits += out.stats.time_limits;
    return out.stats.time_limits == 0;
  };
  const auto offer = [&](Result r, AttemptRun run, bool on_tie) {
    const bool better =
        r.status == Status::Solved && (best.status != Status::Solved || measure(run) < measure(best_run) ||
                                       (on_tie && measure(run) == measure(best_run)));
    if (!better) return;
    best = std::move(r);
    best_run = std::move(run);
  };
  Result plain;
  AttemptRun plain_run;
  bool go_on = run_on_budget(nullptr, first, plain, plain_run);
  const bool plain_solved = go_on && plain.status == Status::Solved;
  const std::uint64_t plain_actions = plain_run.executed.size(), plain_cost = plan_cost(g, plain_run.executed);
  const double plain_units = static_cast<double>(plain.stats.ticks) * static_cast<double>(plain.stats.nodes);
  if (go_on) offer(std::move(plain), std::move(plain_run), true);
  for (std::uint32_t k = 0; go_on && k < kOrderVariants; ++k) {
    Result r;
    AttemptRun run;
    go_on = run_on_budget(&edges, shuffled(kVariantSeed + k), r, run);
    if (go_on) offer(std::move(r), std::move(run), false);
  }
  if (plain_solved) {
    best.stats.plain_executed_actions = plain_actions;
    best.stats.plain_executed_cost = plain_cost;
    best.stats.plain_work_units = plain_units;
  }
  best.stats.work = work;
  best.stats.time_limits = time_limits;
  expand_bare_goals(analysis, limits, best_run.reached, best);
  best.stats.planning_seconds = thread_cpu_seconds() - stats_start;
  best.stats.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return best;
}

}  // namespace btforge::planner
