// btforge run DOMAIN [--tree FILE|--genome TEXT]: execute a tree (the planner's when none is
// given) for N episodes and report success rate, ticks and cost.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "btforge/bt/trace.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/tree_input.hpp"
#include "cli/exit_codes.hpp"
#include "cli/flag_checks.hpp"
#include "cli/planning.hpp"
#include "cli/text_escape.hpp"
#include "cli/progress.hpp"
#include "cli/worlds.hpp"
#include "btforge/io/interrupt.hpp"
#include "btforge/planner/analysis/analysis.hpp"
#include "btforge/replan/replan.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/seed.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "btforge/viewer/record.hpp"

namespace btforge::cli {
namespace {

struct RunOptions {
  std::string domain, problem, tree_file, genome, world = "symbolic", trace, record;
  PolicyFlags policy;  // --until (default goal), --replan
  std::size_t episodes = 1, list_failures = 20;
  std::uint64_t seed = 1;
  double drop = -1.0, knock = -1.0, action_failure = -1.0;
  std::uint64_t max_ticks = 0;  // 0: sim::task_max_ticks of the tree
  std::size_t max_ground = model::GroundLimits::kDefaultMaxGroundActions;
  std::size_t max_variants = model::GroundLimits{}.max_effect_variants;
  bool json = false, quiet = false;
};

// What a failure line of the text summary shows of an episode.
constexpr std::size_t kShownReasonBytes = 200, kShownUnmetGoals = 4;

nlohmann::json episode_json(const sim::EpisodeResult& r, std::uint64_t seed) {
  nlohmann::json j = {{"seed", seed},
                      {"outcome", sim::to_string(r.outcome)},
                      {"ticks", r.ticks},
                      {"sim_seconds", r.sim_seconds},
                      {"cost", r.cost},
                      {"action_cost", r.action_cost},
                      {"goal_error_mm", r.goal_error_mm},
                      {"unmet_goals", r.unmet_goals},
                      {"executed_actions", r.executed_actions},
                      {"reason", r.reason},
                      {"tree_failures", r.tree_failures}};
  if (!r.final_poses.empty()) {
    nlohmann::json poses = nlohmann::json::object();
    for (const auto& p : r.final_poses)
      poses[p.name] = {{"x_mm", p.position[0] * 1000.0},
                       {"y_mm", p.position[1] * 1000.0},
                       {"z_mm", p.position[2] * 1000.0},
                       {"quaternion_wxyz", {p.orientation[0], p.orientation[1], p.orientation[2], p.orientation[3]}}};
    j["final_poses"] = std::move(poses);
  }
  return j;
}

int run(const RunOptions& opt) {
  if (!opt.tree_file.empty() && !opt.genome.empty()) {
    std::cerr << "btforge run: error: give at most one of --tree FILE or --genome TEXT\n";
    return kExitInvalid;
  }
  if (!opt.trace.empty() && !bt::trace_format_for_path(opt.trace)) {
    std::cerr << "btforge run: error: --trace wants FILE.btlog (Groot2) or FILE.jsonl\n";
    return kExitInvalid;
  }
  const bool replanning = opt.policy.replan;
  const sim::Until until = until_of(opt.policy, sim::Until::Goal);
  if (!opt.trace.empty() && replanning) {
    std::cerr << "btforge run: error: --trace records one fixed tree; it cannot be combined with --replan\n";
    return kExitInvalid;
  }
  if (!opt.record.empty() && !viewer::is_record_path(opt.record)) {
    std::cerr << "btforge run: error: --record wants FILE.html (the episode viewer page)\n";
    return kExitInvalid;
  }
  auto loaded = load_domain(opt.domain, opt.max_ground, opt.problem, opt.max_variants);
  if (!loaded) return kExitInvalid;

  bt::Tree tree;
  std::string tree_source;
  if (opt.tree_file.empty() && opt.genome.empty()) {
    const planner::Result planned = plan_domain(*loaded, {});
    if (planned.status != planner::Status::Solved) return kExitNoPlan;
    tree = planned.tree;
    tree_source = "the planner's tree";
  } else {
    auto read = read_tree(*loaded, opt.tree_file, opt.genome);
    if (!read) return kExitInvalid;
    tree = std::move(*read);
    tree_source = opt.tree_file.empty() ? "the --genome tree" : opt.tree_file;
  }
  if (!opt.trace.empty() && !output_path_ok(opt.trace)) return kExitInvalid;  // after the inputs are known
  if (!opt.record.empty() && !output_path_ok(opt.record)) return kExitInvalid;
  if (!opt.trace.empty())
    if (std::string problem = bt::trace_problem(opt.trace, tree); !problem.empty()) {
      std::cerr << "btforge run: error: " << problem << '\n';
      return kExitInvalid;
    }

  const model::Disturbances disturbances =
      effective_disturbances(loaded->domain(), opt.world, {opt.drop, opt.knock, opt.action_failure});
  const WorldFactory factory = world_factory(*loaded, opt.world, disturbances);
  if (!factory) return kExitInvalid;
  std::unique_ptr<sim::EpisodeWorld> world = factory();

  std::unique_ptr<planner::Analysis> analysis;
  if (replanning) analysis = std::make_unique<planner::Analysis>(planner::Problem::from_grounded(loaded->grounded));

  const auto wall_start = std::chrono::steady_clock::now();
  sim::EpisodeOptions episode;
  episode.max_ticks = opt.max_ticks > 0 ? opt.max_ticks : sim::task_max_ticks(tree, loaded->grounded);
  episode.until = until;
  bt::TraceRecorder recorder;
  nlohmann::json results = nlohmann::json::array();  // per episode: only with --json (memory grows with it)
  std::size_t unshown_failures = 0;
  std::size_t successes = 0, goals_reached = 0, recovered = 0;
  double ticks = 0, cost = 0, sim_seconds = 0;
  ProgressReporter progress(std::cerr, progress_style(opt.quiet), "run: episode", opt.episodes);
  // The first Ctrl-C ends the run after the episode in progress, and the summary covers the
  // episodes done; a second one exits at once (btforge/io/interrupt.hpp).
  io::set_graceful_stop(true);
  std::size_t done = 0;
  for (; done < opt.episodes && !io::stop_requested(); ++done) {
    const std::size_t i = done;
    episode.seed = sim::episode_seed(opt.seed, i);
    const bool tracing = i == 0 && !opt.trace.empty();
    episode.on_status_change = tracing ? recorder.episode_sink() : nullptr;
    // The first episode runs in the viewer's pass-through recording world (btforge/viewer/record.hpp).
    std::unique_ptr<viewer::RecordSession> record;
    if (i == 0 && !opt.record.empty()) {
      record = viewer::RecordSession::open(opt.record, loaded->grounded, *world, opt.world);
      if (!record->error().empty()) {
        std::cerr << "btforge run: error: " << record->error() << '\n';
        return kExitRuntime;
      }
      record->attach(episode, tree);
    }
    sim::EpisodeWorld& episode_world = record ? record->world() : *world;
    sim::EpisodeResult r;
    if (replanning) {
      bt::Tree episode_tree = tree;  // every episode starts from the same tree
      replan::ReplanOptions replan;
      replan.episode = episode;
      if (record) replan.on_tree = record->tree_observer();
      replan::ReplanStats stats;
      r = replan::run_episode_with_replanning(*analysis, episode_tree, episode_world, replan, loaded->domain().cost,
                                              &stats);
      recovered += stats.failures_recovered;
    } else {
      r = sim::run_episode(tree, episode_world, episode, loaded->domain().cost);
    }
    if (record) {
      if (std::string error = record->write(r, episode.seed); !error.empty()) {
        std::cerr << "btforge run: error: " << error << '\n';
        return kExitRuntime;
      }
    }
    if (tracing) {
      if (std::string error = bt::write_trace_file(opt.trace, tree, loaded->grounded.vocabulary, recorder);
          !error.empty()) {
        std::cerr << "btforge run: error: " << error << '\n';
        return kExitRuntime;
      }
    }
    successes += r.outcome == sim::Outcome::Success;
    goals_reached += r.unmet_goals.empty() && r.outcome != sim::Outcome::Error;
    ticks += static_cast<double>(r.ticks);
    cost += r.cost;
    sim_seconds += r.sim_seconds;
    if (opt.json || (r.outcome != sim::Outcome::Success && results.size() < opt.list_failures))
      results.push_back(episode_json(r, episode.seed));
    else if (r.outcome != sim::Outcome::Success)
      ++unshown_failures;
    progress.update(i + 1, [&] { return std::to_string(successes) + " succeeded"; });
  }
  progress.finish();
  // From here on a signal ends the process at once: the summary is all that is left to write.
  io::set_graceful_stop(false);
  const bool interrupted = done < opt.episodes;
  if (interrupted)
    std::cerr << "btforge run: interrupted after " << done << " of " << opt.episodes
              << " episode(s); the summary covers those\n";
  const int exit_code = interrupted ? io::kExitInterrupted : kExitOk;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  // Rates of no episodes are 0, not NaN (which JSON cannot hold).
  const double n = std::max<double>(1.0, static_cast<double>(done));

  if (opt.json) {
    nlohmann::json out = {{"domain", loaded->domain().name},
                          {"world", opt.world},
                          {"seed", opt.seed},
                          {"nodes", tree.size()},
                          {"drop_probability", disturbances.drop_probability},
                          {"knock_probability", disturbances.knock_probability},
                          {"action_failure_probability", disturbances.action_failure_probability},
                          {"replan", replanning},
                          {"until", sim::to_string(until)},
                          {"policy", policy_name(until, replanning)},
                          {"episodes", done},
                          {"episodes_requested", opt.episodes},
                          {"interrupted", interrupted},
                          {"successes", successes},
                          {"success_rate", static_cast<double>(successes) / n},
                          {"goals_reached", goals_reached},
                          {"goal_rate", static_cast<double>(goals_reached) / n},
                          {"mean_ticks", ticks / n},
                          {"mean_cost", cost / n},
                          {"cost_terms", sim::cost_terms(loaded->domain())},
                          {"sim_seconds", sim_seconds},
                          {"wall_seconds", wall},
                          {"results", results}};
    if (replanning) out["failures_recovered"] = recovered;
    if (!loaded->domain().problem_name.empty()) out["problem"] = loaded->domain().problem_name;
    std::cout << out.dump(2) << '\n';
    return exit_code;
  }
  std::cout << task_label(loaded->domain()) << ": " << done << " episode(s)"
            << (interrupted ? " (interrupted; " + std::to_string(opt.episodes) + " asked for)" : "") << " of "
            << tree_source << " (" << tree.size() << " nodes) in the " << opt.world << " world, "
            << policy_name(until, replanning) << ", seed " << opt.seed;
  if (disturbances.drop_probability > 0) std::cout << ", drop " << disturbances.drop_probability;
  if (disturbances.knock_probability > 0) std::cout << ", knock " << disturbances.knock_probability;
  if (disturbances.action_failure_probability > 0)
    std::cout << ", action failure " << disturbances.action_failure_probability;
  std::cout << '\n'
            << std::fixed << std::setprecision(1) << "  success rate " << 100.0 * static_cast<double>(successes) / n
            << "% (" << successes << '/' << done << "), goal reached in " << goals_reached << ", mean ticks "
            << ticks / n << ", mean cost " << std::setprecision(2) << cost / n << '\n';
  // A costed task's cost is mostly its actions' (the plan's metric): say what it adds up.
  if (loaded->domain().action_costs) std::cout << "  cost: " << sim::cost_terms(loaded->domain()) << '\n';
  std::cout << "  simulated " << std::setprecision(1) << sim_seconds << " s in " << std::setprecision(3) << wall
            << " s wall\n";
  if (replanning) std::cout << "  replanning recovered " << recovered << " failure(s)\n";
  // One short line per episode: a reason or a goal list of a big task can run to thousands of
  // characters, which --json keeps whole.
  for (const auto& r : results) {
    if (r["outcome"] == "success") continue;
    std::cout << "  episode seed " << r["seed"].get<std::uint64_t>() << ": " << r["outcome"].get<std::string>()
              << " after " << r["ticks"].get<std::uint64_t>()
              << " ticks: " << cut_text(r["reason"].get<std::string>(), kShownReasonBytes, "--json has all of it");
    if (const auto& unmet = r["unmet_goals"]; !unmet.empty()) {
      nlohmann::json shown = nlohmann::json::array();
      for (std::size_t k = 0; k < unmet.size() && k < kShownUnmetGoals; ++k) shown.push_back(unmet[k]);
      std::cout << "; unmet goals " << shown.dump();
      if (unmet.size() > kShownUnmetGoals)
        std::cout << " and " << unmet.size() - kShownUnmetGoals << " more (--json lists all)";
    }
    std::cout << '\n';
  }
  if (unshown_failures > 0)
    std::cout << "  " << (results.empty() ? "" : "... and ") << unshown_failures << (results.empty() ? "" : " more")
              << " episode(s) that did not succeed (--json lists all)\n";
  return exit_code;
}

}  // namespace

CommandRun add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "Execute a tree (the planner's when none is given) for N episodes");
  add_domain_arguments(*sub, opt->domain, opt->problem);
  sub->add_option("--tree", opt->tree_file, "Tree file: genome text, BT.CPP XML or JSON");
  sub->add_option("--genome", opt->genome, "Tree as genome text");
  sub->add_option("--world", opt->world, "symbolic or physics")->capture_default_str();
  sub->add_option("--episodes", opt->episodes, "Number of episodes")
      ->capture_default_str()
      ->check(count_in(1, 1'000'000'000));
  sub->add_option("--seed", opt->seed, "Run seed; episode i uses a seed derived from it")
      ->capture_default_str()
      ->check(seed_value());
  sub->add_option("--drop", opt->drop, "Probability that a carried brick is dropped, per carry (physics)")
      ->check(probability());
  sub->add_option("--knock", opt->knock, "Probability that a placed brick is knocked back to its start (physics)")
      ->check(probability());
  sub->add_option("--action-failure", opt->action_failure, "Probability that an action fails at random")
      ->check(probability());
  sub->add_option("--max-ticks", opt->max_ticks,
                  "Tick limit per episode (default: " + std::to_string(sim::kBudgetMargin) +
                      "x the ticks the tree takes to the goal in the undisturbed symbolic world, at least " +
                      std::to_string(sim::kMinMaxTicks) + ")")
      ->check(count_in(1, 1'000'000'000));
  add_policy_flags(*sub, opt->policy, "Default: goal");
  sub->add_option("--trace", opt->trace, "Record the first episode: FILE.btlog (Groot2 replay) or FILE.jsonl");
  sub->add_option("--record", opt->record,
                  "Record the first episode as FILE.html: 3D scene (physics), tree and events tick by tick, one "
                  "self-contained page");
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")
      ->capture_default_str()
      ->check(count_in(1, 1'000'000'000));
  sub->add_option("--max-variants", opt->max_variants,
                  "Largest number of variants one ground action's conditional effects may compile into")
      ->capture_default_str()
      ->check(count_in(1, 1'000'000));
  sub->add_option("--list-failures", opt->list_failures,
                  "Without --json: list this many episodes that did not succeed, then count the rest")
      ->capture_default_str()
      ->check(count_in(0, 1'000'000'000));
  sub->add_flag("--json", opt->json, "Print the results as JSON on stdout");
  add_quiet_flag(*sub, opt->quiet);
  return [opt]() { return run(*opt); };
}

}  // namespace btforge::cli
