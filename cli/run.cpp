// btforge run DOMAIN --tree FILE|--genome TEXT: execute a tree for N episodes and report success
// rate, ticks and cost.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"
#include "sim/episode.hpp"
#include "sim/seed.hpp"
#include "sim/symbolic_world.hpp"

namespace btforge::cli {
namespace {

struct RunOptions {
  std::string domain, tree_file, genome, world = "symbolic";
  std::size_t episodes = 1;
  std::uint64_t seed = 1;
  double drop = -1.0, action_failure = -1.0;
  std::uint64_t max_ticks = 1000;
  std::size_t max_ground = 10'000'000;
  bool json = false;
};

nlohmann::json episode_json(const sim::EpisodeResult& r, std::uint64_t seed) {
  return {{"seed", seed},
          {"outcome", sim::to_string(r.outcome)},
          {"ticks", r.ticks},
          {"sim_seconds", r.sim_seconds},
          {"cost", r.cost},
          {"goal_error_mm", r.goal_error_mm},
          {"unmet_goals", r.unmet_goals},
          {"executed_actions", r.executed_actions},
          {"reason", r.reason}};
}

int run(const RunOptions& opt) {
  if (opt.tree_file.empty() == opt.genome.empty()) {
    std::cerr << "btforge run: error: give exactly one of --tree FILE or --genome TEXT\n";
    return kExitInvalid;
  }
  auto loaded = load_domain(opt.domain, opt.max_ground);
  if (!loaded) return kExitInvalid;
  auto tree = read_tree(*loaded, opt.tree_file, opt.genome);
  if (!tree) return kExitInvalid;

  model::Disturbances disturbances = loaded->domain.disturbances;
  if (opt.drop >= 0.0) disturbances.drop_probability = opt.drop;
  if (opt.action_failure >= 0.0) disturbances.action_failure_probability = opt.action_failure;

  std::unique_ptr<sim::EpisodeWorld> world;
  if (opt.world == "symbolic") {
    if (opt.drop > 0.0) {
      std::cerr << "btforge run: error: --drop needs --world physics (the symbolic world has no bricks to drop)\n";
      return kExitInvalid;
    }
    auto symbolic = std::make_unique<sim::SymbolicWorld>(loaded->grounded);
    symbolic->set_action_failure_probability(disturbances.action_failure_probability);
    world = std::move(symbolic);
  } else {
    std::cerr << "btforge run: error: unknown world '" << opt.world << "' (symbolic)\n";
    return kExitInvalid;
  }

  const auto wall_start = std::chrono::steady_clock::now();
  sim::EpisodeOptions episode;
  episode.max_ticks = opt.max_ticks;
  nlohmann::json results = nlohmann::json::array();
  std::size_t successes = 0;
  double ticks = 0, cost = 0, sim_seconds = 0;
  const bool progress = !opt.json && stderr_is_terminal() && opt.episodes > 1;
  for (std::size_t i = 0; i < opt.episodes; ++i) {
    episode.seed = sim::episode_seed(opt.seed, i);
    const sim::EpisodeResult r = sim::run_episode(*tree, *world, episode, loaded->domain.cost);
    successes += r.outcome == sim::Outcome::Success;
    ticks += static_cast<double>(r.ticks);
    cost += r.cost;
    sim_seconds += r.sim_seconds;
    results.push_back(episode_json(r, episode.seed));
    if (progress) std::cerr << "\repisode " << i + 1 << '/' << opt.episodes << std::flush;
  }
  if (progress) std::cerr << '\n';
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double n = static_cast<double>(opt.episodes);

  if (opt.json) {
    nlohmann::json out = {{"domain", loaded->domain.name},
                          {"world", opt.world},
                          {"seed", opt.seed},
                          {"nodes", tree->size()},
                          {"episodes", opt.episodes},
                          {"successes", successes},
                          {"success_rate", static_cast<double>(successes) / n},
                          {"mean_ticks", ticks / n},
                          {"mean_cost", cost / n},
                          {"sim_seconds", sim_seconds},
                          {"wall_seconds", wall},
                          {"results", results}};
    std::cout << out.dump(2) << '\n';
  } else {
    std::cout << loaded->domain.name << ": " << opt.episodes << " episode(s) in the " << opt.world
              << " world, seed " << opt.seed << ", tree of " << tree->size() << " nodes\n"
              << std::fixed << std::setprecision(1) << "  success rate " << 100.0 * static_cast<double>(successes) / n
              << "% (" << successes << '/' << opt.episodes << "), mean ticks " << ticks / n << ", mean cost "
              << std::setprecision(2) << cost / n << '\n'
              << "  simulated " << std::setprecision(1) << sim_seconds << " s in " << std::setprecision(3) << wall
              << " s wall\n";
    for (const auto& r : results) {
      if (r["outcome"] == "success") continue;
      std::cout << "  episode seed " << r["seed"].get<std::uint64_t>() << ": " << r["outcome"].get<std::string>()
                << " after " << r["ticks"].get<std::uint64_t>() << " ticks: " << r["reason"].get<std::string>();
      if (!r["unmet_goals"].empty()) std::cout << "; unmet goals " << r["unmet_goals"].dump();
      std::cout << '\n';
    }
  }
  return kExitOk;
}

}  // namespace

CommandRun add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "Execute a tree in a world for N episodes");
  sub->add_option("domain", opt->domain, "Domain YAML file")->required();
  sub->add_option("--tree", opt->tree_file, "Tree file: genome text, BT.CPP XML or JSON");
  sub->add_option("--genome", opt->genome, "Tree as genome text");
  sub->add_option("--world", opt->world, "symbolic or physics")->capture_default_str();
  sub->add_option("--episodes", opt->episodes, "Number of episodes")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--seed", opt->seed, "Run seed; episode i uses a seed derived from it")->capture_default_str();
  sub->add_option("--drop", opt->drop, "Probability that a carried brick is dropped, per carry")->check(CLI::Range(0.0, 1.0));
  sub->add_option("--action-failure", opt->action_failure, "Probability that an action fails at random")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--max-ticks", opt->max_ticks, "Tick limit per episode")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")->capture_default_str();
  sub->add_flag("--json", opt->json, "Print the results as JSON on stdout");
  return [opt]() { return run(*opt); };
}

}  // namespace btforge::cli
