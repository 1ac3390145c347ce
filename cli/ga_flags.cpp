#include "cli/ga_flags.hpp"

#include <algorithm>
#include <iostream>

#include "btforge/sim/symbolic_world.hpp"

namespace btforge::cli {

std::optional<ga::GaConfig> ga_config_with_flags(const model::Domain& domain, const GaFlags& flags,
                                                 const std::string& command, bool section_diagnostics) {
  ga::ConfigParse parsed = ga::read_ga_config(domain);
  if (section_diagnostics)
    for (const auto& d : parsed.diagnostics) std::cerr << d.str() << '\n';
  if (!parsed.ok()) return std::nullopt;
  ga::GaConfig config = parsed.config;
  if (flags.population > 0) config.set_population(flags.population);
  if (flags.generations > 0) config.generations = flags.generations;
  if (flags.threads > 0) config.threads = flags.threads;
  if (flags.episodes > 0) config.episodes = flags.episodes;
  if (flags.seed) config.seed = *flags.seed;
  if (flags.keep_baseline) config.keep_baseline = *flags.keep_baseline;
  if (flags.max_ticks > 0) config.max_ticks = flags.max_ticks;
  if (!flags.from.empty() && !ga::parse_seeding(flags.from, config.from)) {
    std::cerr << command << ": error: --from wants planner, random or mixed, not '" << flags.from << "'\n";
    return std::nullopt;
  }
  // A random start needs the grammar operators (btforge/ga/config.hpp, scratch_operators): with
  // the thesis's one-gene steps alone tower3 reaches its goal in 0 of 10 seeds. A ga: section
  // that gives any of their keys, even at 0, is the user's choice and is kept.
  config = ga::with_start_operators(parsed, config);
  if (!flags.objective.empty() && !ga::parse_objective(flags.objective, config.objective)) {
    std::cerr << command << ": error: --objective wants cost or robust, not '" << flags.objective << "'\n";
    return std::nullopt;
  }
  if (!flags.selection.empty() && !ga::parse_selection(flags.selection, config.selection)) {
    std::cerr << command << ": error: --selection wants tournament or elitist, not '" << flags.selection << "'\n";
    return std::nullopt;
  }
  if (const auto problems = ga::validate(config); !problems.empty()) {
    for (const auto& p : problems) std::cerr << command << ": error: " << p << '\n';
    return std::nullopt;
  }
  return config;
}

bool max_ticks_from_planner(const LoadedDomain& loaded, const GaFlags& flags) {
  return flags.max_ticks == 0 && ga::read_ga_config(loaded.domain()).given.count("max_ticks") == 0;
}

std::uint64_t ga_max_ticks(const LoadedDomain& loaded, const GaFlags& flags, std::uint64_t configured,
                           const bt::Tree* planner_tree) {
  if (!max_ticks_from_planner(loaded, flags) || !planner_tree) return configured;
  // Capped at the GA's bound: a domain of long durations gives a derived limit past it, which the
  // GA's validation would then refuse in words about a max_ticks the user never set.
  return std::min(std::max(configured, sim::task_max_ticks(*planner_tree, loaded.grounded)), ga::kMaxTicks);
}

bool tree_fits_ga_ticks(const LoadedDomain& loaded, const bt::Tree& planner_tree, std::uint64_t max_ticks) {
  const std::optional<std::uint64_t> ticks = sim::ticks_to_goal(planner_tree, loaded.grounded);
  if (!ticks || *ticks <= max_ticks) return true;
  const model::Diagnostic warning{
      model::Severity::Warning, model::SourceLoc{loaded.domain().file},
      "the planner's tree takes " + std::to_string(*ticks) + " ticks to the goal undisturbed, more than the GA's " +
          "max_ticks " + std::to_string(max_ticks) + ": every episode of a tree like it ends at the tick limit; " +
          "give --max-ticks or set max_ticks: in the ga: section (" + std::to_string(sim::kBudgetMargin * *ticks) +
          " leaves room for " + "disturbances)"};
  std::cerr << warning.str() << '\n';
  return false;
}

}  // namespace btforge::cli
