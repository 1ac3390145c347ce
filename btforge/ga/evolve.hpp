#pragma once
// The generation loop (docs/ARCHITECTURE.md, "Data flow": GA), shaped like the planner: a Problem (what to evolve
// trees for), options (where to checkpoint, when to stop, whom to tell), and a Result. It never
// prints; progress goes to a callback.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btforge/bt/tree.hpp"
#include "btforge/bt/vocabulary.hpp"
#include "btforge/ga/config.hpp"
#include "btforge/ga/evaluation.hpp"
#include "btforge/ga/state.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::ga {

struct Problem {
  const bt::Vocabulary* vocabulary = nullptr;  // leaves of the genomes (grounded.vocabulary)
  // The grounded task (task_hash below); 0 when unknown, and then a resume does not check it.
  std::uint64_t task_hash = 0;
  WorldFactory make_world;  // for the local evaluator
  model::CostWeights weights;
  // No disturbances: one episode per genome and never re-run (K and max_episodes are ignored).
  bool deterministic = true;
  // The planner's tree: the seed for --from planner|mixed and the baseline of --keep-baseline.
  std::optional<bt::Tree> planner_tree;
  // How far an episode ended from the goal (btforge/ga/distance.hpp), weighted by
  // GaConfig::distance_weight; empty: no distance term.
  DistanceFactory distance;
  // Optional: evaluate through this instead of a LocalEvaluator over make_world (e.g. MPI).
  Evaluator* evaluator = nullptr;
  // What make_world builds, when the caller says: recorded in checkpoints so that a resume can
  // build the same world (the GA itself never reads it); resume refuses a different one.
  std::optional<WorldChoice> world;
  // Optional: how the local evaluator runs an episode (replanning); empty: sim::run_episode.
  EpisodeRunner run_episode;
  // The clean symbolic world of the domain, for GaConfig::p_observed (which conditions a parent's
  // episode made true; by the action contract the same as in physics). Empty: p_observed draws
  // random conditions.
  WorldFactory make_observer;
};

// The one way a command builds the GA's problem for a grounded domain, so that evolve and compare
// run the same GA: the world factory and what it builds, the domain's cost weights, the
// goal-distance term (relaxed_plan_distance, weighted by GaConfig::distance_weight), whether the
// world is deterministic (symbolic and undisturbed), and how an episode runs (empty:
// sim::run_episode). `grounded` must outlive the problem. The caller adds the planner's tree and
// an evaluator of its own (MPI).
Problem make_problem(const model::Grounded& grounded, const model::Domain& domain, WorldFactory make_world,
                     const WorldChoice& world, EpisodeRunner run_episode = {});

// The symbolic world of a grounded domain with its disturbances (action failures), and whether
// they make it non-deterministic. `grounded` must outlive the problem.
Problem symbolic_problem(const model::Grounded& grounded, const model::Domain& domain);
bool is_deterministic(const model::Disturbances& disturbances);

// Episodes on which a disturbed run's final best tree and the planner's tree are evaluated again
// at the end, with seeds the run never used (EvolveResult::held_out_best); a deterministic run
// evaluates them once. The default of RunOptions::held_out_episodes (`evolve --held-out`).
inline constexpr std::uint32_t kHeldOutEpisodes = 200;

struct RunOptions {
  // When set: DIR/checkpoint.json after every generation, and at the end (also when interrupted)
  // generations.csv, best.genome, best.xml, planner.genome, planner.xml and summary.json
  // (btforge/ga/output.hpp).
  std::string out_dir;
  // Polled between generations and before every episode, from the evaluation threads too, so
  // it must be thread-safe (ga::stop_requested is). true: the run ends Interrupted at the last
  // complete generation.
  std::function<bool()> stop;
  // Called after every completed generation, generation 0 included.
  std::function<void(const GenerationStats&)> progress;
  // Checkpoints are fsync'ed at most this often (and always at the end): a fsync costs about
  // 10 ms here, more than a symbolic generation. A killed process loses nothing either way; a
  // crashed machine loses at most this many seconds.
  double sync_seconds = 5.0;
  // Episodes of the final held-out check of the best and the planner's tree in a disturbed world
  // (EvolveResult::held_out_best; a deterministic world runs one, all being alike); 0 skips it.
  // The checkpoint keeps it: resume() runs the number the run began with (RunState::held_out_episodes).
  std::uint32_t held_out_episodes = kHeldOutEpisodes;
  // Called with (0, total) before the held-out episodes and with (done, total) as they complete
  // (`total` counts episodes per tree), so that a caller can show their progress: in physics they
  // take longer than a short run's generations.
  std::function<void(std::uint64_t done, std::uint64_t total)> held_out_progress;
  // What was run, as the caller names it (an object: the domain and its files, the world and its
  // disturbances, the episode policy): EvolveResult::task, and so summary.json, hold it, so that
  // the held-out figures can be reproduced from that file alone. The GA never reads it.
  nlohmann::json task = nlohmann::json::object();
};

enum class EvolveStatus { Finished, Interrupted, InvalidInput, IoError };
const char* to_string(EvolveStatus status);

struct EvolveResult {
  EvolveStatus status = EvolveStatus::InvalidInput;
  std::string message;  // the reason when not Finished
  bt::Tree best;
  std::string best_genome;
  CostStats best_stats;
  double best_cost = 0.0;
  std::optional<double> planner_cost;      // when seeded
  std::optional<CostStats> planner_stats;  // when seeded: its goal and success rates beside the cost
  std::optional<std::string> planner_genome;
  std::size_t planner_nodes = 0;  // when seeded
  // The run's best and the planner's tree on the same fresh episodes (RunOptions::held_out_episodes in a
  // disturbed world, 1 in a deterministic one), with their costs as `btforge run --seed
  // held_out_seed --until <config.until> --max-ticks <config.max_ticks>` prints them: without the
  // GA's terms. The run's own means (best_stats) are its fitness, from few episodes, and favour
  // the lucky (selection bias).
  std::optional<CostStats> held_out_best, held_out_planner;
  // When the fitness episodes end at the first status (config.until Status): the same trees on
  // the same episodes under `until goal`, run's default, which a robot that ticks its tree until
  // it succeeds sees. The winner (beats_planner) is the fitness policy's; the two may disagree
  // (ranking_flips).
  std::optional<CostStats> held_out_goal_best, held_out_goal_planner;
  std::uint64_t held_out_seed = 0;
  // Wall seconds of the held-out episodes (also of a part cut short by a stop), which
  // counters.wall_seconds includes (the checkpoint's counters do not: a resumed run runs them
  // again).
  double held_out_seconds = 0.0;
  // Whether the best tree is better than the planner's: held out, it reaches the goal and
  // succeeds at least as often and costs less. nullopt without a planner's tree or held-out
  // figures. Nothing prints "better than the planner" otherwise.
  std::optional<bool> beats_planner() const;
  // The tree that won the held-out episodes: "best" (the GA's, best.genome) when beats_planner(),
  // else "planner" (planner.genome: the GA found nothing better, and its best may be worse there);
  // nullptr without a planner's tree or held-out figures.
  const char* held_out_winner() const;
  // beats_planner under until goal; nullopt without those figures.
  std::optional<bool> beats_planner_until_goal() const;
  // The winner differs between the two policies (false without both).
  bool ranking_flips() const;
  int generations = 0;  // completed, generation 0 included
  RunCounters counters;
  std::vector<GenerationStats> history;
  GaConfig config;
  bool deterministic = true;
  nlohmann::json task = nlohmann::json::object();  // RunOptions::task
};

// A fresh run.
EvolveResult evolve(const Problem& problem, const GaConfig& config, const RunOptions& options = {});

struct ResumeOverrides {
  std::optional<int> threads;      // never changes the result
  std::optional<int> generations;  // run longer (or stop earlier) than first asked
};
// Continues the run checkpointed in `dir` (its configuration, RNG, population and cache); output
// goes to options.out_dir, or to `dir` when that is empty. A run resumed after any interruption
// ends exactly as one that was never interrupted (wall time aside), provided problem.make_world
// builds the checkpoint's world (RunState::world, read it with load_checkpoint first): a
// problem.world other than the checkpoint's is InvalidInput; a checkpoint without one takes
// problem.world from then on.
EvolveResult resume(const Problem& problem, const std::string& dir, const RunOptions& options = {},
                    const ResumeOverrides& overrides = {});

// Hash of the vocabulary's leaf names (a checkpoint records it).
std::uint64_t vocabulary_hash(const bt::Vocabulary& vocabulary);
// The task a run evolves for: init, goal, and every ground action's preconditions, effects and
// cost, by name. Same leaves but another goal (an edited domain) is another task, and a resume on
// it would continue a run whose fitness meant something else.
std::uint64_t task_hash(const model::Grounded& grounded);

}  // namespace btforge::ga
