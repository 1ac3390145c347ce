#include "btforge/replan/replan.hpp"

#include <chrono>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "btforge/sim/symbolic_world.hpp"

#include "btforge/bt/executor.hpp"
#include "btforge/planner/pabt/expansion.hpp"
#include "btforge/planner/pabt/livelock.hpp"

namespace btforge::replan {

using planner::Expander;
using planner::ExpandOutcome;
using planner::PlanTree;
using planner::Statistics;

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
  std::size_t executed = 0;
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
      if (symbolic != nullptr && symbolic->executed().size() != executed) {
        executed = symbolic->executed().size();
        const model::ActionId done = symbolic->executed().back();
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
    std::int32_t node = -1;
    for (std::size_t i = 0; i < last.size(); ++i)
      if (last[i] == bt::Status::Failure && t.tree[i].kind == bt::NodeKind::Condition && !t.expanded[i]) {
        node = static_cast<std::int32_t>(i);
        break;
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
      // Expand until the tree changes (a dead condition only changes a flag: look for the next).
      const ExpandOutcome out = expander.expand(t, at, holds, options.limits.max_nodes);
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
  result.cost = sim::episode_cost(result, tree.size(), weights);
  return result;
}

}  // namespace btforge::replan
