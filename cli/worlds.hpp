#pragma once
// The worlds a tree can run in, by name, for run / evolve / compare.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli/common.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/episode_batch.hpp"
#include "btforge/sim/episode_pool.hpp"

namespace btforge::cli {

// Disturbance flags as the user gave them; a negative value means "not given".
struct DisturbanceFlags {
  double drop = -1.0, knock = -1.0, action_failure = -1.0;
};

// Adds --drop, --knock and --action-failure as `run` has them; `show --episode` takes the same, so
// that it replays an episode `run` lists by its seed. A non-empty `prefix` ("With --episode: ")
// begins each help text.
void add_disturbance_flags(CLI::App& sub, DisturbanceFlags& flags, const std::string& prefix = "");
// Adds --max-ticks as `run` has it: 0 (not given) is max_ticks_of's default.
void add_max_ticks_flag(CLI::App& sub, std::uint64_t& max_ticks, const std::string& prefix = "");
// --max-ticks as given, else sim::task_max_ticks of the tree.
std::uint64_t max_ticks_of(std::uint64_t flag, const bt::Tree& tree, const model::Grounded& grounded);

// The domain's disturbances: section with the flags over it. The symbolic world has no bricks, so
// the section's drops and knocks are left out there unless a flag asks for them (then
// world_factory says why it cannot).
model::Disturbances effective_disturbances(const model::Domain& domain, const std::string& world,
                                           const DisturbanceFlags& flags);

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

// A factory for the named world with these disturbances, or nullptr after printing why (an
// unknown name, a disturbance the world cannot apply, a physics: section error or an init
// literal that does not hold in the scene). Each call of the factory builds an independent world.
WorldFactory world_factory(const LoadedDomain& loaded, const std::string& name,
                           const model::Disturbances& disturbances);

}  // namespace btforge::cli
