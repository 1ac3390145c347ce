#include "btforge/replan/replan.hpp"

#include <chrono>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "btforge/sim/symbolic_world.hpp"

#include "btforge/bt/executor.hpp"
#include "btforge/model/axioms.hpp"
#include "btforge/model/effects.hpp"
#include "btforge/model/strips_world.hpp"
#include "btforge/planner/pabt/expansion.hpp"
#include "btforge/planner/pabt/livelock.hpp"
#include "btforge/planner/search/plan_tree.hpp"
#include "btforge/planner/solve.hpp"

namespace btforge::replan {

using planner::Expander;
using planner::ExpandOutcome;
using planner::PlanTree;
using planner::Statistics;

namespace {

bool is_sequence(bt::NodeKind k) { return k == bt::NodeKind::Sequence || k == bt::NodeKind::SequenceMemory; }

// A condition expanded by a plan: Fallback(c, Sequence(T, c)) whose fallback carries this flag
// in PlanTree::expanded, so that when it fails (the world left the plan) it is planned again.
constexpr std::uint8_t kPlanned = 2;

// What the tree wants where condition `node` sits: the literals its ancestor Sequences test
// before it (they hold there and must keep holding), the condition itself, and those they test
// after it, in tree order. A plan for all of them from the current state is the cost-aware
// choice `btforge plan` makes for a goals-only tree; the protected ones alone are the fallback.
struct PathGoal {
  std::vector<model::LiteralId> before, after;
};

// `required`: every ancestor is a Sequence, so the tree needs the condition (a goal-like test,
// not the precondition of one alternative among others).
PathGoal path_goal(const bt::Tree& tree, const model::Grounded& g, std::int32_t node, bool& required) {
  PathGoal out;
  required = true;
  std::int32_t p = 0;
  while (p != node) {
    const bool seq = is_sequence(tree.node(p).kind);
    required = required && seq;
    std::int32_t next = -1;
    for (const std::int32_t c : tree.children(p)) {
      if (c <= node && node < c + tree.node(c).size) {
        next = c;
        continue;
      }
      if (!seq) continue;
      const model::LiteralId l = planner::guarded_literal(tree, g, c);
      if (l >= 0) (next < 0 ? out.before : out.after).push_back(l);
    }
    p = next;
  }
  return out;
}

// The last plan replanning found, with the states along it, so that the expansions that follow
// on its way continue it instead of planning again: in an undisturbed world a tree of goal
// conditions then executes exactly that plan.
struct PlanCache {
  std::vector<model::ActionId> plan;
  std::vector<model::State> states;  // states[i] before plan[i]; states.back() at its end
  // regressed[i]: what must hold before plan[i] for the rest of the plan to reach its goal.
  std::vector<std::vector<model::LiteralId>> regressed;
};

// Whether a condition of `tree` failed in the tick `last` holds the statuses of.
bool failing_condition(const bt::Tree& tree, const std::vector<bt::Status>& last) {
  for (std::size_t i = 0; i < last.size(); ++i)
    if (last[i] == bt::Status::Failure && tree[i].kind == bt::NodeKind::Condition) return true;
  return false;
}

bool holds_all(const model::State& s, const std::vector<model::LiteralId>& ls) {
  for (const model::LiteralId l : ls)
    if (!s.test(bt::to_index(l))) return false;
  return true;
}

// A plan from `now` for `goal` (the planner's own solve(), on a budget for run time), with the
// states along it, or nothing when none was found or it does not reach the goal.
bool plan_for(const model::Grounded& g, const model::State& now, const std::vector<model::LiteralId>& goal,
              double seconds, PlanCache& out) {
  planner::Problem sub;
  sub.grounded = &g;
  sub.init = now;
  sub.goal = goal;
  planner::SolveOptions o;
  o.limits.max_work = 40'000'000;
  o.limits.max_seconds = std::max(0.05, seconds);
  o.search.max_seconds = o.limits.max_seconds;
  o.search_work = 80'000'000;
  o.exhaustive_work = 20'000'000;
  // Only the plan is kept: the closing pass over the tree would be run-time work for nothing.
  o.failure_closure.enabled = false;
  const planner::Result r = planner::solve(sub, o);
  if (r.status != planner::Status::Solved) return false;
  PlanCache c;
  c.plan = planner::executed_plan(sub, r.tree);
  c.states.push_back(now);
  for (const model::ActionId a : c.plan) {
    if (!model::applicable(g, a, c.states.back())) return false;
    model::State next = c.states.back();
    model::apply(g, a, next);
    c.states.push_back(std::move(next));
  }
  if (!holds_all(c.states.back(), goal)) return false;
  c.regressed = !model::has_derived(g) && !model::has_conditional(g)
                    ? planner::regress_plan(g, goal, c.plan)
                    : planner::regress_plan_derived(g, now, goal, c.plan);
  if (c.regressed.size() != c.states.size()) return false;
  out = std::move(c);
  return true;
}

// The tree that makes c hold by plan[k..m) from states[k]: the plan's regression tree, checked
// in the symbolic world; where regression is not sufficient off the plan (conditional
// effects), the steps themselves in a Sequence with memory.
bt::Tree segment_tree(const model::Grounded& g, const PlanCache& cache, std::size_t k, std::size_t m,
                      model::LiteralId c) {
  const std::vector<model::ActionId> steps(cache.plan.begin() + static_cast<std::ptrdiff_t>(k),
                                           cache.plan.begin() + static_cast<std::ptrdiff_t>(m));
  // The rest of the plan's needs at m with c: every step of the segment serves them, so the
  // tree executes the segment itself and not only the steps c needs (which would leave the
  // plan's states, and the next expansion would plan anew).
  std::vector<model::LiteralId> want = cache.regressed[m];
  if (std::find(want.begin(), want.end(), c) == want.end()) want.push_back(c);
  std::sort(want.begin(), want.end());
  bt::Tree tree = planner::tree_from_plan(g, want, steps, &cache.states[k]);
  std::uint64_t budget = 16;
  for (const model::ActionId a : steps)
    budget += static_cast<std::uint64_t>(std::max(1, g.action(a).duration_ticks)) + 1;
  model::StripsWorld world(g);
  world.reset();
  world.set_state(cache.states[k]);
  bt::Executor ex(tree);
  if (model::tick_until_done(ex, world, budget).status == bt::Status::Success && world.holds(c)) return tree;
  std::vector<bt::Tree> actions;
  for (const model::ActionId a : steps) actions.push_back(bt::Tree::make_leaf(bt::Node::action(a)));
  return actions.size() == 1 ? actions.front() : bt::Tree::make_control(bt::NodeKind::SequenceMemory, actions);
}

// Expands condition `node` of `t` by a plan from `now` for what the tree wants there
// (path_goal): Fallback(c, Sequence(T, c)), T the part of the plan up to where c first holds.
// The plan is kept: the next condition that fails on its way continues it. False when no plan
// was found (the caller falls back to one PA-BT expansion).
planner::ExpandOutcome expand_by_plan(PlanTree& t, std::int32_t node, const model::Grounded& g, const model::State& now,
                                      PlanCache& cache, double seconds, std::size_t max_nodes, bool& planned) {
  planned = false;
  const model::LiteralId c = t.tree.node(node).leaf;
  bool required = false;
  const PathGoal pg = path_goal(t.tree, g, node, required);
  // Inside a Fallback the condition is one alternative's precondition: a plan for it would
  // fight the alternatives around it (a livelock on sussman's planned tree under disturbances),
  // so PA-BT's one-level expansion keeps those.
  if (!required) return planner::ExpandOutcome::Dead;
  std::vector<model::LiteralId> goal;
  const auto add = [&](model::LiteralId l) {
    if (std::find(goal.begin(), goal.end(), l) == goal.end()) goal.push_back(l);
  };
  for (const model::LiteralId l : pg.before) add(l);
  add(c);
  std::vector<std::vector<model::LiteralId>> goals{goal};
  for (const model::LiteralId l : pg.after) add(l);
  if (goal.size() > goals.front().size()) goals.insert(goals.begin(), goal);
  for (const auto& want : goals) {
    std::size_t k = cache.states.size();
    if (!cache.plan.empty() && holds_all(cache.states.back(), want))
      for (std::size_t i = 0; i < cache.plan.size(); ++i)
        if (cache.states[i] == now) {
          k = i;
          break;
        }
    if (k >= cache.plan.size()) {
      PlanCache fresh;
      if (!plan_for(g, now, want, seconds, fresh)) continue;
      cache = std::move(fresh);
      k = 0;
    }
    // Up to where c holds for good: a plan that undoes c and makes it again later would
    // otherwise have c's branch redo it by itself when the plan undoes it.
    if (!cache.states.back().test(bt::to_index(c))) continue;
    std::size_t m = cache.states.size() - 1;
    while (m > k + 1 && cache.states[m - 1].test(bt::to_index(c))) --m;
    const bt::Tree steps = segment_tree(g, cache, k, m, c);
    const bt::Tree sub = bt::Tree::make_control(
        bt::NodeKind::Fallback,
        {bt::Tree::make_leaf(bt::Node::condition(c)),
         bt::Tree::make_control(bt::NodeKind::Sequence, {steps, bt::Tree::make_leaf(bt::Node::condition(c))})});
    if (t.tree.size() + sub.size() - 1 > max_nodes) return planner::ExpandOutcome::TooBig;
    std::vector<std::uint8_t> flags(sub.size(), 1);
    flags[0] = kPlanned;
    t.replace(node, sub, flags);
    planned = true;
    return planner::ExpandOutcome::Expanded;
  }
  return planner::ExpandOutcome::Dead;
}

}  // namespace

sim::EpisodeRunner episode_runner(const model::Grounded& grounded) {
  struct Analyses {
    const model::Grounded* grounded;
    std::mutex mutex;
    std::vector<std::unique_ptr<planner::Analysis>> free;
  };
  auto pool = std::make_shared<Analyses>();
  pool->grounded = &grounded;
  return [pool](const bt::Tree& tree, sim::EpisodeWorld& world, const sim::EpisodeOptions& options,
                const model::CostWeights& weights) {
    std::unique_ptr<planner::Analysis> analysis;
    {
      const std::lock_guard<std::mutex> lock(pool->mutex);
      if (!pool->free.empty()) {
        analysis = std::move(pool->free.back());
        pool->free.pop_back();
      }
    }
    if (!analysis) analysis = std::make_unique<planner::Analysis>(planner::Problem::from_grounded(*pool->grounded));
    bt::Tree episode_tree = tree;
    ReplanOptions replan;
    replan.episode = options;
    sim::EpisodeResult r = run_episode_with_replanning(*analysis, episode_tree, world, replan, weights);
    const std::lock_guard<std::mutex> lock(pool->mutex);
    pool->free.push_back(std::move(analysis));
    return r;
  };
}

sim::EpisodeResult run_episode_with_replanning(const planner::Problem& problem, bt::Tree& tree,
                                               sim::EpisodeWorld& world, const ReplanOptions& options,
                                               const model::CostWeights& weights, ReplanStats* stats) {
  const planner::Analysis analysis(problem);
  return run_episode_with_replanning(analysis, tree, world, options, weights, stats);
}

sim::EpisodeResult run_episode_with_replanning(const planner::Analysis& analysis, bt::Tree& tree,
                                               sim::EpisodeWorld& world, const ReplanOptions& options,
                                               const model::CostWeights& weights, ReplanStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  const model::Grounded& g = analysis.grounded();
  PlanTree t = PlanTree::adopt(tree);
  Statistics planning;
  Expander expander(analysis, planning);
  ReplanStats local;
  ReplanStats& st = stats ? *stats : local;
  st = ReplanStats{};
  const auto holds = [&](model::LiteralId l) { return world.evaluate(l); };

  world.reset(options.episode.seed);
  bt::Executor executor(t.tree);
  // Through world.symbolic(), not a cast: the viewer's recorder passes the world through.
  const sim::SymbolicWorld* symbolic = world.symbolic();
  std::uint64_t executed = 0;
  planner::LivelockWatch livelock;
  model::State before;
  sim::EpisodeResult result;
  std::uint64_t visits = 0;
  bt::Status status = bt::Status::Running;
  bt::Status root = bt::Status::Idle, previous_root = bt::Status::Idle;  // after the last two ticks
  sim::SettlePause settle(options.episode.settle_ticks);
  const auto applies = [&](model::ActionId a) {
    if (symbolic != nullptr) return model::applicable(g, a, symbolic->state());
    for (model::LiteralId p : g.action(a).pre)
      if (!world.evaluate(p)) return false;
    return true;
  };
  std::vector<std::size_t> running_applicable;  // tree nodes, see the loop
  PlanCache cache;
  model::State now;
  // As sim::run_episode reports them (traces, the viewer); indices are t.tree's at that tick.
  if (options.episode.on_status_change)
    executor.on_status_change = [&](std::int32_t node, bt::Status from, bt::Status to) {
      options.episode.on_status_change(result.ticks, node, from, to);
    };
  // The tree changed (or its conflict was resolved): tick it afresh and forget the states seen.
  const auto restart_tree = [&] {
    visits += executor.visits();
    executor.reset();
    livelock.clear();
    root = bt::Status::Idle;
  };
  while (result.ticks < options.episode.max_ticks) {
    if (options.episode.stop && options.episode.stop()) {
      result.interrupted = true;
      result.reason = "interrupted";
      break;
    }
    if (options.episode.on_tree) options.episode.on_tree(result.ticks, t.tree);
    if (options.before_tick) {
      if (symbolic != nullptr) before = symbolic->state();
      options.before_tick(result.ticks, world);
      // A disturbance is not the tree looping: forget the states seen so far.
      if (symbolic != nullptr && symbolic->state() != before) {
        livelock.clear();
      }
    }
    const bool paused = settle.pauses(world);
    // The running actions whose preconditions hold now, before the tick: one that fails in this
    // tick failed at random, even when a later node of the same tick (the Fallback moving on)
    // changes the state so that its preconditions no longer hold at the tick's end.
    running_applicable.clear();
    if (!paused) {
      const auto& was = executor.last_status();
      for (std::size_t i = 0; i < was.size(); ++i)
        if (was[i] == bt::Status::Running && t.tree[i].kind == bt::NodeKind::Action && applies(t.tree[i].leaf))
          running_applicable.push_back(i);
    }
    if (paused) {
      world.advance();
    } else {
      previous_root = std::exchange(root, executor.tick(world));
      status = root;
    }
    ++result.ticks;
    if (std::string fault = world.fault(); !fault.empty()) {
      result.outcome = sim::Outcome::Error;
      result.reason = std::move(fault);
      break;
    }
    if (paused) continue;
    // An action that failed although its preconditions hold failed at random: like a
    // disturbance, it is not the tree looping, and retrying it is the recovery. Every world
    // answers it (the physics world fails place and press so), the symbolic one from its state.
    bool failed_at_random = false;
    if (symbolic != nullptr || status == bt::Status::Failure) {
      const auto& now = executor.last_status();
      for (const std::size_t i : running_applicable)
        failed_at_random = failed_at_random || now[i] == bt::Status::Failure;
      for (std::size_t i = 0; i < now.size() && !failed_at_random; ++i)
        failed_at_random =
            now[i] == bt::Status::Failure && t.tree[i].kind == bt::NodeKind::Action && applies(t.tree[i].leaf);
      if (failed_at_random) {
        livelock.clear();
      }
    }
    if (status != bt::Status::Failure) {
      if (status == bt::Status::Success) break;
      // In the symbolic world a state that repeats after the same action with the same tree
      // repeats forever: resolve the conflict as the planner does (pabt.cpp), or stop.
      if (symbolic != nullptr && symbolic->executed_count() != executed) {
        executed = symbolic->executed_count();
        const model::ActionId done = symbolic->last_executed();
        std::int32_t at = -1;
        const auto& now = executor.last_status();
        for (std::size_t i = 0; i < now.size(); ++i)
          if (now[i] == bt::Status::Running && t.tree[i].kind == bt::NodeKind::Action && t.tree[i].leaf == done)
            at = static_cast<std::int32_t>(i);
        if (livelock.repeats(at, done, symbolic->state())) {
          const bool resolved = livelock.resolve(expander, t, g);
          if (!resolved) {
            result.outcome = sim::Outcome::Failure;
            result.reason = "livelock: the world state repeats after " + g.action(done).name +
                            " and no priority increase resolves it";
            break;
          }
          executor.halt_all(world);
          restart_tree();
        }
      }
      continue;
    }
    ++result.tree_failures;
    if (failed_at_random) {
      ++st.failures_recovered;  // the world is where the tree expects it: tick it again
      status = bt::Status::Running;
      continue;
    }
    // The tree failed: expand the first failing condition it does not cover, then go on.
    const auto& last = executor.last_status();
    // A condition expanded by a plan that failed (the world left the plan) counts as
    // unexpanded: it is planned again from here.
    std::int32_t node = -1;
    bool replanned = false;
    for (std::size_t i = 0; i < last.size(); ++i) {
      if (last[i] != bt::Status::Failure) continue;
      if (t.tree[i].kind == bt::NodeKind::Condition && !t.expanded[i]) {
        node = static_cast<std::int32_t>(i);
        break;
      }
      if (t.tree[i].kind == bt::NodeKind::Fallback && t.expanded[i] == kPlanned) {
        node = static_cast<std::int32_t>(i);
        replanned = true;
        break;
      }
    }
    // A condition the tree did expand, but not with every achiever that applies there (a tree
    // built elsewhere): extend that fallback instead.
    std::int32_t extend = -1;
    if (node < 0)
      for (std::size_t i = 0; i + 1 < last.size() && extend < 0; ++i)
        if (last[i] == bt::Status::Failure && (t.tree[i].kind == bt::NodeKind::Fallback) &&
            t.tree[i + 1].kind == bt::NodeKind::Condition && t.expanded[i + 1] == 1)
          extend = static_cast<std::int32_t>(i);
    std::string stop;
    if (extend >= 0) {
      const ExpandOutcome out = expander.extend(t, extend, holds, options.limits.max_nodes);
      if (out == ExpandOutcome::TooBig) {
        stop = "replanning node limit " + std::to_string(options.limits.max_nodes) + " reached";
      } else {
        // Counted whether or not the tree changed: the episode goes on past a failure either way
        // (an unchanged tree is re-ticked from the root, which retries the failed action).
        ++st.failures_recovered;
        if (out == ExpandOutcome::Expanded) restart_tree();
        status = bt::Status::Running;
        continue;
      }
    } else if (node < 0 && !failing_condition(t.tree, last)) {
      // Replanning expands conditions: a tree whose failure no condition saw (an action
      // ticked before its precondition holds, with no condition in front of it) gives it none.
      stop =
          "the tree returned failure with no failing condition to expand (replanning expands conditions, not "
          "actions)";
      for (std::size_t i = 0; i < last.size(); ++i)
        if (last[i] == bt::Status::Failure && t.tree[i].kind == bt::NodeKind::Action) {
          stop += ": " + g.action(t.tree[i].leaf).name + " failed";
          for (model::LiteralId p : g.action(t.tree[i].leaf).pre)
            if (!world.evaluate(p)) {
              stop += ", its precondition " + g.literal_name(p) + " does not hold";
              break;
            }
          break;
        }
    } else if (node < 0) {
      stop = "the tree returned failure and every failing condition is already expanded";
      for (std::size_t i = 0; i < last.size(); ++i)
        if (last[i] == bt::Status::Failure && t.tree[i].kind == bt::NodeKind::Condition) {
          const std::string dead = expander.dead_reason(t.tree[i].leaf);
          if (!dead.empty()) {
            stop += " (" + g.literal_name(t.tree[i].leaf) + ": " + dead + ")";
            break;
          }
        }
    } else if (planning.expansions + planning.conflicts_resolved >= options.limits.max_expansions) {
      stop = "replanning expansion limit " + std::to_string(options.limits.max_expansions) + " reached";
    } else if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
               options.limits.max_seconds) {
      stop = "replanning time limit reached";
    }
    if (stop.empty()) {
      const std::int32_t at = node;
      if (replanned) {
        const bt::Tree leaf = bt::Tree::make_leaf(t.tree.node(at + 1));
        t.replace(at, leaf, {0});
      }
      // The planner's own choice from the state the world is in (cost-aware, whole plans);
      // one PA-BT expansion where it finds no plan.
      if (symbolic != nullptr) {
        now = symbolic->state();
      } else {
        now.resize(g.literal_count());
        for (std::size_t l = 0; l < g.literal_count(); ++l) now[l] = world.evaluate(static_cast<model::LiteralId>(l));
      }
      const double left =
          options.limits.max_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      bool planned = false;
      ExpandOutcome out = expand_by_plan(t, at, g, now, cache, std::min(left, 2.0), options.limits.max_nodes, planned);
      if (planned) ++planning.expansions;
      // Expand until the tree changes (a dead condition only changes a flag: look for the next).
      if (!planned && out != ExpandOutcome::TooBig) out = expander.expand(t, at, holds, options.limits.max_nodes);
      if (out == ExpandOutcome::TooBig)
        stop = "replanning node limit " + std::to_string(options.limits.max_nodes) + " reached";
      else {
        ++st.failures_recovered;
        if (out != ExpandOutcome::Dead) restart_tree();
        status = bt::Status::Running;
        continue;
      }
    }
    // Nothing to expand. Under Until::Goal the tree is ticked again unless that cannot change
    // anything (sim::stuck); a limit of replanning ends the episode either way.
    const bool at_limit = stop.rfind("replanning ", 0) == 0;
    if (!at_limit && options.episode.until == sim::Until::Goal && !sim::stuck(previous_root, root, world)) continue;
    result.outcome = sim::Outcome::Failure;
    result.reason = std::move(stop);
    if (!at_limit && options.episode.until == sim::Until::Goal) result.reason += "; " + sim::stuck_reason();
    break;
  }
  if (result.reason.empty()) {
    if (status == bt::Status::Success) {
      result.outcome = sim::Outcome::Success;
    } else if (status == bt::Status::Failure && options.episode.until == sim::Until::Status) {
      result.outcome = sim::Outcome::Failure;
      result.reason = "the tree returned failure";
    } else {
      result.outcome = sim::Outcome::Timeout;
      result.reason =
          "tick limit " + std::to_string(options.episode.max_ticks) + " reached (raise it with --max-ticks)";
      if (result.tree_failures > 0)
        result.reason += " (the tree failed in " + std::to_string(result.tree_failures) + " tick(s))";
    }
  }
  if (result.outcome != sim::Outcome::Error) executor.halt_all(world);
  result.failures_recovered = st.failures_recovered;
  st.expansions = planning.expansions;
  st.conflicts_resolved = planning.conflicts_resolved;  // (run-time ones are counted there too)
  result.node_visits = visits + executor.visits();
  result.sim_seconds = static_cast<double>(result.ticks) * bt::kTickSeconds;
  world.report(result);
  tree = std::move(t.tree);
  result.tree_nodes = tree.size();
  result.cost = sim::episode_cost(result, tree.size(), weights);
  return result;
}

}  // namespace btforge::replan
