#pragma once
// Every hyper-parameter of the GA, with the thesis's defaults, read from a domain's `ga:` section
// (command-line flags override it in cli/). Population P = elites + crossovers + mutations.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "btforge/model/diagnostic.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/sim/episode.hpp"

namespace btforge::ga {

// The bounds of every number the GA takes, whoever gives it: the flags (cli/), a domain's ga:
// section and a checkpoint's config are held to the same ones (docs/commands.md "Files and safety").
inline constexpr int kMaxPopulation = 100'000;
inline constexpr int kMaxGenerations = 10'000'000;
inline constexpr int kMaxEpisodes = 1'000'000;  // per evaluation
inline constexpr int kMaxThreads = 1024;
inline constexpr std::uint64_t kMaxTicks = 1'000'000'000;
inline constexpr int kMaxGenomeLength = 100'000;  // start_length, min_length (nodes)
inline constexpr int kMaxAttempts = 1'000'000;

enum class SelectionMethod { Tournament, Elitist };
enum class Seeding { Planner, Random, Mixed };
// What selection minimises: the mean cost (the thesis), or robustness: the goal rate first (the
// tree that reaches the goal in most episodes), then the mean cost (fewest nodes among equals).
enum class Objective { Cost, Robust };

const char* to_string(SelectionMethod m);
const char* to_string(Seeding s);
const char* to_string(Objective o);
bool parse_objective(const std::string& text, Objective& out);
bool parse_selection(const std::string& text, SelectionMethod& out);
bool parse_seeding(const std::string& text, Seeding& out);

struct GaConfig {
  // Population P = elites + crossovers + mutations (16 = 2 + 6 + 8 as in the ICRA 2022 runs).
  int elites = 2;
  int crossovers = 6;
  int mutations = 8;
  int generations = 200;  // generation 0 (the initial population) counts as one
  // Genes (nodes, up-nodes not counted) of a random initial genome. The thesis used 5; from
  // scratch on tower3 (P100 x 500) 10 reaches the goal in 8 of 10 seeds, 5 in 1 (bench/ga).
  int start_length = 10;
  int min_length = 2;      // offspring with fewer nodes are rejected (the thesis's min_length)
  double p_add = 0.4;      // mutation adds a gene
  double p_delete = 0.3;   // mutation deletes a gene; switch is the rest
  double p_control = 0.5;  // a new gene is a control node rather than a leaf ("about 50-50")
  double p_up_node = 0.1;  // an added or deleted gene is an up-node `)`
  // Mutations one step up in the grammar (btforge/ga/mutation.hpp), drawn before add / delete / switch:
  // a guarded action control(c a) inserted anywhere, a subtree replaced by a random one. 0: the
  // thesis's operators alone.
  double p_guarded = 0.0;
  double p_subtree = 0.0;
  // A subtree deleted or hoisted into its parent's place, drawn after those two and taking at most
  // what they leave. The planner's tree gets smaller by whole branches (tower3 P16 x 200, 10
  // seeds: median best cost 2.90 with 0, 2.60 with 0.3, 2.55 with 0.5 and prune_flattens;
  // bench/RESULTS.md).
  double p_prune = 0.5;
  // A third of those draws merge a Sequence under a Sequence (a Fallback under a Fallback) into
  // its parent instead: the same episodes with a node less (bench/RESULTS.md, "A tree that fails
  // at the goal").
  bool prune_flattens = true;
  double p_front = 0.0;           // a guarded action becomes the root's first child
  double p_observed = 0.0;        // its guard is a condition the parent's episode made true
  bool switch_same_kind = false;  // a switched leaf keeps its kind
  // Selection only (RunState::fitness_of): this much per node of a tree that misses the goal.
  double parsimony = 0.0;
  std::vector<std::string> control_nodes = {"s", "f"};  // tokens without '(': s f p pM sm fm
  SelectionMethod selection = SelectionMethod::Tournament;
  Seeding from = Seeding::Planner;
  Objective objective = Objective::Cost;
  bool keep_baseline = false;  // the planner's tree stays in every generation
  // The fitness episodes replan (`evolve --replan`): kept with the run, so a resume evaluates as
  // the run did.
  bool replan = false;
  bool allow_identical = false;  // offspring may equal a member of the population
  int attempts = 100;            // tries for an operator to produce a new, valid tree
  // K episodes per evaluation in a disturbed world (a deterministic one runs 1): with one, a tree
  // that failed its one draw and a tree that was lucky once rank as if that were their rate.
  int episodes = 10;
  int max_episodes = 0;  // re-evaluations accumulate up to this many; 0 = 4 * K
  std::uint64_t max_ticks = 1000;
  // When an evaluation episode ends (`until:`, `--until`). The thesis's rule, Status, stays the
  // GA's default: a tree that ever fails pays for it, which selects trees that cover the
  // states a disturbance leaves, and a run resumes as it began (older checkpoints lack the key).
  sim::Until until = sim::Until::Status;
  // Cost per action of a relaxed plan from an episode's final state to the goal (btforge/ga/distance.hpp):
  // the gradient a random population needs. 0 whenever the goal holds, so it never changes the
  // cost of a tree that reaches the goal.
  double distance_weight = 10.0;
  // Below the goal, the bricks' pose error (physics) counts at this share of the cost's
  // per-millimetre weight: a step of the plan may move a brick away from its goal pose (a pick
  // lifts it to the carry height, +21 mm on tower3), and at the full weight that outweighs the
  // relaxed-plan action the step gains, so selection discards it (docs/ARCHITECTURE.md, "GA: a
  // cost with a gradient"). 1: the pose error as the episode's cost has it. A tree that reaches
  // the goal pays the full weight.
  double pose_weight = 0.05;
  // The evaluation cache keeps what the last cache_generations generations evaluated, besides
  // the population, the best and the planner's tree (btforge/ga/evaluation.hpp, prune); 0: everything.
  // An evicted genome met again is evaluated again: in a deterministic world to the same cost.
  int cache_generations = 50;
  int threads = 0;  // 0 = every hardware thread; never changes the result
  std::uint64_t seed = 1;

  int population() const { return elites + crossovers + mutations; }
  int episode_cap() const { return max_episodes > 0 ? max_episodes : 4 * episodes; }
  // Splits P the thesis's way: 10 % elites (at least 1), half of the rest (even) crossovers,
  // the remainder mutations.
  void set_population(int p);
};

// The operators a random start needs under the action contract (bench/RESULTS.md, "GA from
// scratch"): nearly every mutation inserts a guarded action control(c a), mostly as the root's
// first child, and selection prefers the smaller of two trees that miss the goal alike. The
// thesis's one-gene steps reach a guarded action only through two or three neutral steps in a
// row, which a population of 100 rarely takes within 200 generations (tower3: 0 of 10). The
// seeded defaults stay the thesis's: a planner's tree gets cheaper by deletions.
GaConfig scratch_operators(GaConfig base);

struct ConfigParse {
  GaConfig config;
  std::vector<model::Diagnostic> diagnostics;  // errors name file:line:col
  // The keys the section gave, whatever their values: a value equal to the default is still the
  // user's choice (a section that turns an operator off on purpose).
  std::set<std::string> given;
  bool ok() const { return !model::has_errors(diagnostics); }
};

// True when the section gave any key of the grammar operators or of parsimony (the keys
// scratch_operators sets and their kin), at any value.
bool chose_operators(const ConfigParse& parsed);
// `config` (the section's, with the flags over it) for a run that starts as `config.from` says:
// a random start gets scratch_operators unless the section chose its operators itself.
GaConfig with_start_operators(const ConfigParse& parsed, GaConfig config);

// Reads a `ga:` section over `base`. Unknown keys are errors (a typo must not silently become a
// default), and so are numbers outside the bounds above, at the value's file:line:col. An undefined/null node returns
// `base` unchanged.
ConfigParse read_ga_config(const YAML::Node& ga, const std::string& file, GaConfig base = {});
// The domain's `ga:` section over the defaults.
ConfigParse read_ga_config(const model::Domain& domain);
// Range checks; messages without a location (for values that came from flags).
std::vector<std::string> validate(const GaConfig& config);

nlohmann::json to_json(const GaConfig& config);
// Throws nlohmann::json::exception on a malformed object.
GaConfig config_from_json(const nlohmann::json& j);

}  // namespace btforge::ga
