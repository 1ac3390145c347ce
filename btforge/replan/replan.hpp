#pragma once
// Run-time re-expansion (`btforge run --replan`): an episode like sim::run_episode, except that
// when the tree fails because a condition fails that the tree does not cover (a disturbance put
// the world somewhere the plan never saw), the planner expands that condition in place, using
// what holds in the world now, and the episode goes on. The tree passed in is changed.
#include <cstdint>
#include <functional>

#include "btforge/bt/tree.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/planner/analysis/analysis.hpp"
#include "btforge/planner/limits.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/episode_batch.hpp"

namespace btforge::replan {

struct ReplanOptions {
  // max_ticks, seed (the world is reset with it); on_tree sees the working copy, which expansion
  // changes, before every tick.
  sim::EpisodeOptions episode;
  // Bounds on re-expansion during the episode (expansions, nodes, seconds; ticks come from
  // episode.max_ticks).
  planner::Limits limits;
  // Called before every tick with the tick index (0-based); may change the world. Tests and
  // scripted disturbances use it; may be empty.
  std::function<void(std::uint64_t tick, sim::EpisodeWorld& world)> before_tick;
};

struct ReplanStats {
  std::uint64_t expansions = 0;
  std::uint64_t conflicts_resolved = 0;
  std::uint64_t failures_recovered = 0;  // times the tree failed and the episode went on (expanded, or re-ticked)
};

// Runs one episode of `tree` in `world` (reset with options.episode.seed), re-expanding on
// failure. The result is filled as sim::run_episode fills it (cost from `weights`, with the
// final tree's size); on a failure that cannot be expanded, reason names the condition.
sim::EpisodeResult run_episode_with_replanning(const planner::Analysis& analysis, bt::Tree& tree,
                                               sim::EpisodeWorld& world, const ReplanOptions& options,
                                               const model::CostWeights& weights, ReplanStats* stats = nullptr);
// Episodes with replanning for a batch (sim::BatchSettings, the GA's evaluator): each runs
// run_episode_with_replanning on a copy of the tree (every episode starts from the same tree)
// with a planner::Analysis of its own, kept for later episodes (its caches are not thread-safe),
// so it may be called from several threads at once. `grounded` must outlive it.
sim::EpisodeRunner episode_runner(const model::Grounded& grounded);
// Same, analysing `problem` first.
sim::EpisodeResult run_episode_with_replanning(const planner::Problem& problem, bt::Tree& tree,
                                               sim::EpisodeWorld& world, const ReplanOptions& options,
                                               const model::CostWeights& weights, ReplanStats* stats = nullptr);

}  // namespace btforge::replan
