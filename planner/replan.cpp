#include "planner/replan.hpp"

#include <chrono>

#include "bt/executor.hpp"
#include "planner/expansion.hpp"

namespace btforge::planner {

sim::EpisodeResult run_episode_with_replanning(const Problem& problem, bt::Tree& tree, sim::EpisodeWorld& world,
                                               const ReplanOptions& options, const model::CostWeights& weights,
                                               ReplanStats* stats) {
  const Analysis analysis(problem);
  return run_episode_with_replanning(analysis, tree, world, options, weights, stats);
}

sim::EpisodeResult run_episode_with_replanning(const Analysis& analysis, bt::Tree& tree, sim::EpisodeWorld& world,
                                               const ReplanOptions& options, const model::CostWeights& weights,
                                               ReplanStats* stats) {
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
  sim::EpisodeResult result;
  std::uint64_t visits = 0;
  bt::Status status = bt::Status::Running;
  while (result.ticks < options.episode.max_ticks) {
    if (options.before_tick) options.before_tick(result.ticks, world);
    status = executor.tick(world);
    ++result.ticks;
    if (std::string fault = world.fault(); !fault.empty()) {
      result.outcome = sim::Outcome::Error;
      result.reason = std::move(fault);
      break;
    }
    if (status != bt::Status::Failure) {
      if (status == bt::Status::Success) break;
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
    std::string stop;
    if (node < 0) {
      stop = "the tree returned failure and every failing condition is already expanded";
      for (std::size_t i = 0; i < last.size(); ++i)
        if (last[i] == bt::Status::Failure && t.tree[i].kind == bt::NodeKind::Condition) {
          const std::string dead = expander.dead_reason(t.tree[i].leaf);
          if (!dead.empty()) {
            stop += " (" + g.literal_names[static_cast<std::size_t>(t.tree[i].leaf)] + ": " + dead + ")";
            break;
          }
        }
    } else if (planning.expansions + planning.conflicts_resolved >= options.limits.max_expansions) {
      stop = "replanning expansion limit " + std::to_string(options.limits.max_expansions) + " reached";
    } else if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > options.limits.max_seconds) {
      stop = "replanning time limit reached";
    }
    if (stop.empty()) {
      const std::int32_t at = node;
      // Expand until the tree changes (a dead condition only changes a flag: look for the next).
      const ExpandOutcome out = expander.expand(t, at, holds, options.limits.max_nodes);
      if (out == ExpandOutcome::TooBig) stop = "replanning node limit " + std::to_string(options.limits.max_nodes) + " reached";
      else {
        if (out != ExpandOutcome::Dead) {
          ++st.failures_recovered;
          visits += executor.visits();
          executor.reset();
        }
        status = bt::Status::Running;
        continue;
      }
    }
    result.outcome = sim::Outcome::Failure;
    result.reason = std::move(stop);
    break;
  }
  if (result.reason.empty()) {
    if (status == bt::Status::Success) {
      result.outcome = sim::Outcome::Success;
    } else if (status == bt::Status::Failure) {
      result.outcome = sim::Outcome::Failure;
      result.reason = "the tree returned failure";
    } else {
      result.outcome = sim::Outcome::Timeout;
      result.reason = "tick limit " + std::to_string(options.episode.max_ticks) + " reached";
    }
  }
  if (result.outcome != sim::Outcome::Error) executor.halt_all(world);
  st.expansions = planning.expansions;
  st.conflicts_resolved = planning.conflicts_resolved;
  result.node_visits = visits + executor.visits();
  result.sim_seconds = static_cast<double>(result.ticks) * bt::kTickSeconds;
  world.report(result);
  tree = std::move(t.tree);
  result.cost = sim::episode_cost(result, tree.size(), weights);
  return result;
}

}  // namespace btforge::planner
