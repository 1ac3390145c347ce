#pragma once
// The worlds a tree can run in, by name, for run / evolve / compare.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/common.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/episode_batch.hpp"
#include "btforge/sim/episode_pool.hpp"

namespace btforge::cli {

// Disturbance flags as the user gave them; a negative value means "not given".
struct DisturbanceFlags {
  double drop = -1.0, knock = -1.0, action_failure = -1.0;
  bool any_given() const { return drop >= 0.0 || knock >= 0.0 || action_failure >= 0.0; }
};

// Adds --drop, --knock and --action-failure, the one definition run, show --episode, evolve and
// compare share, so that their names, checks, help and errors cannot drift apart (and `show
// --episode` replays an episode `run` lists by its seed). A non-empty `prefix` ("With --episode: ")
// begins each help text; a non-empty `action_failure_default` replaces the default --action-failure
// names (compare's own: 0.1 when nothing else disturbs the world).
void add_disturbance_flags(CLI::App& sub, DisturbanceFlags& flags, const std::string& prefix = "",
                           const std::string& action_failure_default = "");
// Adds --world (symbolic or physics, default symbolic) with the same `prefix`.
CLI::Option* add_world_flag(CLI::App& sub, std::string& world, const std::string& prefix = "");
// Adds --max-ticks as `run` has it: 0 (not given) is max_ticks_of's default. `ga_section` (evolve,
// compare): the help says that the ga: section's max_ticks comes before that default.
void add_max_ticks_flag(CLI::App& sub, std::uint64_t& max_ticks, const std::string& prefix = "",
                        bool ga_section = false);
// --max-ticks as given, else sim::task_max_ticks of the tree.
std::uint64_t max_ticks_of(std::uint64_t flag, const bt::Tree& tree, const model::Grounded& grounded);

// The domain's disturbances: section with the flags over it. The symbolic world has no bricks, so
// the section's drops and knocks are left out there unless a flag asks for them (then
// world_factory says why it cannot).
model::Disturbances effective_disturbances(const model::Domain& domain, const std::string& world,
                                           const DisturbanceFlags& flags);

// The disturbances in force as every JSON output names them (run --json, evolve's summary.json,
// comparison.json): {drop_probability, knock_probability, action_failure_probability}.
nlohmann::json disturbances_json(const model::Disturbances& disturbances);

// "symbolic" always; "physics" when built with Simbody.
std::vector<std::string> world_names();

using WorldFactory = sim::WorldFactory;  // btforge/sim/episode_pool.hpp

// The episode policy (docs/ARCHITECTURE.md "The action contract", rule 7) as run, evolve and compare take it: --until
// and
// --replan, defined once so the three commands say the same.
struct PolicyFlags {
  std::string until;  // "goal" or "status"; empty: the command's default
  bool replan = false;
};
// Adds --until and --replan; `default_note` ends the --until help ("default: goal").
void add_policy_flags(CLI::App& sub, PolicyFlags& flags, const std::string& default_note);
// Adds --until alone (`show --episode` ticks the tree it draws, which replanning would change).
void add_until_flag(CLI::App& sub, std::string& until, const std::string& default_note);
// --until as given, else `fallback`.
sim::Until until_of(const PolicyFlags& flags, sim::Until fallback);
// With `replan`, replan::episode_runner; else empty (sim::run_episode). `loaded` must outlive it.
sim::EpisodeRunner episode_runner(const LoadedDomain& loaded, bool replan);
// What reports print beside a figure: "until goal" or "until status, replanning".
std::string policy_name(sim::Until until, bool replan);

// Why world_factory would refuse this name and these disturbances before building anything (an
// unknown name; drops or knocks in the symbolic world), "" when it would not: a command that
// creates a run directory asks first, so that a refused world leaves none behind.
std::string world_problem(const std::string& name, const model::Disturbances& disturbances);

// A factory for the named world with these disturbances, or nullptr after printing why (an
// unknown name, a disturbance the world cannot apply, a physics: section error or an init
// literal that does not hold in the scene). Each call of the factory builds an independent world.
WorldFactory world_factory(const LoadedDomain& loaded, const std::string& name,
                           const model::Disturbances& disturbances);

}  // namespace btforge::cli
