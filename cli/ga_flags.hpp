#pragma once
// The GA's command-line flags over a domain's `ga:` section, for evolve and compare.
#include <cstdint>
#include <optional>
#include <string>

#include "btforge/ga/config.hpp"
#include "btforge/bt/tree.hpp"
#include "btforge/model/domain.hpp"
#include "cli/common.hpp"

namespace btforge::cli {

// GA flags as the user gave them; 0, an empty string or nullopt means "not given".
struct GaFlags {
  int population = 0, generations = 0, threads = 0, episodes = 0;
  std::optional<std::uint64_t> seed;
  std::optional<bool> keep_baseline;
  std::string from, selection;  // --from planner|random|mixed, --selection tournament|elitist
  std::string objective;        // --objective cost|robust
  std::uint64_t max_ticks = 0;  // --max-ticks (cli/worlds.hpp, add_max_ticks_flag)
};

// The domain's ga: section with the flags over it, range-checked. Prints the section's
// diagnostics and every flag error (as "<command>: error: ...") to stderr; nullopt when any is an
// error (exit code 2). `section_diagnostics` false: the section's are not printed (a second
// call over the same domain, as compare makes for its second arm).
std::optional<ga::GaConfig> ga_config_with_flags(const model::Domain& domain, const GaFlags& flags,
                                                 const std::string& command, bool section_diagnostics = true);

// The GA's tick limit per episode: --max-ticks, else the ga: section's max_ticks, else run's rule
// for the planner's tree (sim::task_max_ticks, at least the GaConfig default), so that evolve and
// compare judge a tree with the budget `run` gives it. `configured` is the config's value (the
// section's or the default); `planner_tree` null: no planner's tree (the default stays).
// True when ga_max_ticks would read the planner's tree (neither --max-ticks nor the section's key).
bool max_ticks_from_planner(const LoadedDomain& loaded, const GaFlags& flags);
std::uint64_t ga_max_ticks(const LoadedDomain& loaded, const GaFlags& flags, std::uint64_t configured,
                           const bt::Tree* planner_tree);

// The GA's episodes stop at max_ticks. A planner's tree that takes longer than
// that to the goal undisturbed (slow actions) would score as a timeout in every episode, and so
// would every tree like it: warns on stderr, naming the setting. False when it warned.
bool tree_fits_ga_ticks(const LoadedDomain& loaded, const bt::Tree& planner_tree, std::uint64_t max_ticks);

}  // namespace btforge::cli
