// btforge show DOMAIN [--tree FILE|--genome TEXT] --format FORMAT [-o FILE]: convert or draw a tree
// (the planner's when neither is given).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/tree_input.hpp"
#include "cli/exit_codes.hpp"
#include "cli/flag_checks.hpp"
#include "cli/planning.hpp"
#include "cli/tree_output.hpp"
#include "cli/worlds.hpp"
#include "btforge/sim/episode.hpp"

namespace btforge::cli {

CommandRun add_show_command(CLI::App& app) {
  struct Options {
    std::string domain, problem, tree_file, genome, format = "text", output;
    std::size_t max_ground = model::GroundLimits::kDefaultMaxGroundActions;
    std::size_t max_variants = model::GroundLimits{}.max_effect_variants;
    int depth = 0;
    bool episode = false;
    std::uint64_t seed = 1, max_ticks = 0;  // 0: run's default, sim::task_max_ticks of the tree
    std::string world = "symbolic";
    // As `run` takes them, so that an episode `run` lists by its seed replays identically.
    DisturbanceFlags disturbances;
    PolicyFlags policy;  // --until only
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("show", "Print a tree in another format, or draw it");
  add_domain_arguments(*sub, opt->domain, opt->problem);
  sub->add_option("--tree", opt->tree_file, "Tree file: genome text, BT.CPP XML or JSON (default: the planner's tree)");
  sub->add_option("--genome", opt->genome, "Tree as genome text");
  sub->add_option("--format", opt->format,
                  "text, genome, json, dot, xml, png, svg or html (collapsible, searchable page)")
      ->capture_default_str()
      ->transform(one_of(tree_output_formats()));
  sub->add_option("-o,--output", opt->output, "Write to FILE instead of stdout (required for png)");
  add_depth_option(*sub, opt->depth);
  sub->add_flag("--episode", opt->episode,
                "Run one episode first and mark every node with its status on the last tick (colours in pictures)");
  sub->add_option("--seed", opt->seed, "With --episode: the episode's seed")
      ->capture_default_str()
      ->transform(seed_value());
  add_world_flag(*sub, opt->world, "With --episode: ");
  add_max_ticks_flag(*sub, opt->max_ticks, "With --episode: ");
  add_disturbance_flags(*sub, opt->disturbances, "With --episode: ");
  add_until_flag(*sub, opt->policy.until, "With --episode; default: goal");
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000'000));
  sub->add_option(
         "--max-variants", opt->max_variants,
         "Most variants one ground action's conditional effects compile into; past it they stay native (one leaf)")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000));
  return [opt]() {
    if (!opt->tree_file.empty() && !opt->genome.empty()) {
      std::cerr << "btforge show: error: give at most one of --tree FILE or --genome TEXT\n";
      return kExitInvalid;
    }
    if (opt->episode && opt->format == "html") {
      std::cerr << "btforge show: error: --episode with --format html: record the episode with btforge run DOMAIN "
                   "--record FILE.html\n";
      return kExitInvalid;
    }
    auto loaded = load_domain(opt->domain, opt->max_ground, opt->problem, opt->max_variants);
    if (!loaded || !scene_reads(loaded->domain())) return kExitInvalid;
    // Neither given: the planner's tree, as `run` takes it.
    std::optional<bt::Tree> tree;
    if (opt->tree_file.empty() && opt->genome.empty()) {
      planner::Result planned = plan_domain(*loaded, {});
      if (planned.status != planner::Status::Solved) return kExitNoPlan;
      tree = std::move(planned.tree);
    } else {
      tree = read_tree(*loaded, opt->tree_file, opt->genome);
      if (!tree) return kExitInvalid;
    }
    std::vector<bt::Status> status;
    if (opt->episode) {
      const WorldFactory factory =
          world_factory(*loaded, opt->world, effective_disturbances(loaded->domain(), opt->world, opt->disturbances));
      if (!factory) return kExitInvalid;
      const auto world = factory();
      status.assign(tree->size(), bt::Status::Idle);
      sim::EpisodeOptions episode;
      episode.seed = opt->seed;
      episode.max_ticks = max_ticks_of(opt->max_ticks, *tree, loaded->grounded);
      episode.until = until_of(opt->policy, sim::Until::Goal);
      // Transitions include those back to Idle, so the last one per node is its final status.
      episode.on_status_change = [&status](std::uint64_t, std::int32_t node, bt::Status, bt::Status now) {
        status[bt::to_index(node)] = now;
      };
      const sim::EpisodeResult r = sim::run_episode(*tree, *world, episode, loaded->domain().cost);
      std::cerr << task_label(loaded->domain()) << ": episode seed " << opt->seed << ": " << sim::to_string(r.outcome)
                << " after " << r.ticks << " ticks"
                << (r.reason.empty()                     ? ""
                    : r.outcome == sim::Outcome::Success ? " (" + r.reason + ")"
                                                         : ": " + r.reason)
                << '\n';
    }
    return write_tree_output(*tree, loaded->grounded.vocabulary, opt->format, opt->output, status, opt->depth,
                             task_label(loaded->domain()));
  };
}

}  // namespace btforge::cli
