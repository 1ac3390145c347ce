#pragma once
// Everything a GA run is at the end of a generation: what a checkpoint holds, so that a resumed
// run continues exactly as an uninterrupted one (RNG state, population, cache, counters).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "btforge/ga/config.hpp"
#include "btforge/ga/evaluation.hpp"
#include "btforge/ga/rng.hpp"
#include "btforge/model/domain.hpp"

namespace btforge::ga {

// One row of generations.csv. Counters and wall time are cumulative since the start of the run.
struct GenerationStats {
  int generation = 0;
  double best = 0.0;
  double median = 0.0;
  double mean = 0.0;
  std::uint64_t evaluations = 0;
  std::uint64_t cache_hits = 0;
  std::uint64_t episodes = 0;
  double wall_seconds = 0.0;
  std::string best_genome;  // best of this generation's population
};

struct RunCounters {
  std::uint64_t evaluations = 0;  // genome evaluations run (a batch of 1..K episodes each)
  std::uint64_t cache_hits = 0;   // offspring whose cost came from the cache without an episode
  std::uint64_t episodes = 0;     // episodes run
  double wall_seconds = 0.0;
};

// The world the episodes run in, by name ("symbolic", "physics"), and its disturbances: what a
// resumed run must rebuild to continue as the interrupted one would have.
struct WorldChoice {
  std::string name = "symbolic";
  model::Disturbances disturbances;
  bool operator==(const WorldChoice& o) const {
    return name == o.name && disturbances.drop_probability == o.disturbances.drop_probability &&
           disturbances.knock_probability == o.disturbances.knock_probability &&
           disturbances.action_failure_probability == o.disturbances.action_failure_probability;
  }
  bool operator!=(const WorldChoice& o) const { return !(*this == o); }
};
// "the symbolic world, drop 0, knock 0, action failure 0.1" (numbers as they read back exactly).
std::string to_string(const WorldChoice& world);

inline constexpr std::uint64_t kJournalHashStart = 0xcbf29ce484222325ULL;

struct RunState {
  GaConfig config;
  bool deterministic = true;
  std::uint64_t vocabulary_hash = 0;  // the domain's leaves; a resume on another domain is refused
  std::uint64_t task_hash = 0;        // ga::task_hash; 0 in checkpoints older than the field
  std::optional<WorldChoice> world;   // Problem::world; nullopt in checkpoints older than the field
  // RunOptions::held_out_episodes of the run's start: the final check a resumed run ends with is
  // the one it began with. nullopt in checkpoints older than the field.
  std::optional<std::uint32_t> held_out_episodes;
  int generation = -1;  // last completed generation
  Rng rng;
  std::vector<std::string> population;  // canonical genome texts
  EvaluationCache cache;
  RunCounters counters;
  std::vector<GenerationStats> history;
  std::optional<std::string> baseline;  // the planner's tree, when seeded
  std::string best;                     // best genome found so far
  // The checkpoint journal (btforge/ga/checkpoint.hpp): its committed length, and how many history rows
  // it holds. Not part of the run's result.
  std::uint64_t journal_bytes = 0;
  std::size_t journaled_rows = 0;
  std::uint64_t journal_hash = kJournalHashStart;  // over the committed lines (checkpoint.json holds it)
  // Cache lines in the committed journal (counted on loading; what compaction is decided by), and
  // whether loading found the commit in run.journal.compact (the next save renames it into place).
  std::size_t journal_cache_lines = 0;
  bool journal_in_compact = false;

  double cost_of(const std::string& genome) const;
  // What selection and the best minimise (config.objective): the mean cost, or with Robust the
  // goal rate first (each missed share of episodes outweighs any cost), then the mean cost.
  double fitness_of(const std::string& genome) const;
  // Applies config.cache_generations after `generation` completed (no-op when 0).
  void prune_cache();
};

}  // namespace btforge::ga
