// btforge compare DOMAIN --out DIR: the planner, the planner-seeded GA and the GA from random
// trees, each final tree evaluated on the same disturbed episodes; a report, CSV, JSON and plots.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "btforge/bt/genome.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/compare_report.hpp"
#include "cli/exit_codes.hpp"
#include "cli/flag_checks.hpp"
#include "cli/external_tools.hpp"
#include "cli/ga_flags.hpp"
#include "cli/planning.hpp"
#include "cli/progress.hpp"
#include "cli/text_escape.hpp"
#include "cli/worlds.hpp"
#include "btforge/ga/checkpoint.hpp"
#include "btforge/ga/config.hpp"
#include "btforge/ga/evolve.hpp"
#include "btforge/io/atomic_file.hpp"
#include "btforge/io/interrupt.hpp"
#include "btforge/io/run_lock.hpp"
#include "btforge/model/yaml_section.hpp"
#include "btforge/planner/result.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/episode_batch.hpp"
#include "btforge/sim/seed.hpp"
#include "btforge/io/text.hpp"

namespace btforge::cli {
namespace {

struct CompareOptions {
  std::string domain, problem, world = "symbolic", out;
  int runs = 5, episodes = 100;
  GaFlags ga;  // --generations, --population, --threads, --ga-episodes
  std::uint64_t seed = 1;
  DisturbanceFlags disturbances;  // --drop, --knock, --action-failure
  std::size_t max_ground = model::GroundLimits::kDefaultMaxGroundActions;
  std::size_t max_variants = model::GroundLimits{}.max_effect_variants;
  bool json = false, quiet = false, force = false;
  PolicyFlags policy;  // of the evaluation episodes: --until (default goal), --replan
};

// When neither the domain nor a flag disturbs the world, every episode would be the same and
// "success under disturbances" would mean nothing: compare then fails actions at this rate.
constexpr double kDefaultActionFailure = 0.1;
// With one episode per evaluation in a disturbed world the GA keeps whichever tree was lucky
// (tower3, action failure 0.1: estimated 5.7, 200 on fresh episodes); five, as in the
// bench/RESULTS.md disturbed runs, unless the ga: section or --ga-episodes says otherwise.
constexpr int kDisturbedGaEpisodes = 5;

// Run r of both GA variants and the evaluation episodes draw from separate streams of --seed.
std::uint64_t ga_seed(std::uint64_t seed, int run) {
  return sim::mix_seed(sim::mix_seed(seed, sim::stable_hash("ga")), static_cast<std::uint64_t>(run));
}
std::uint64_t evaluation_seed(std::uint64_t seed) { return sim::mix_seed(seed, sim::stable_hash("evaluation")); }

std::string in_dir(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

// What the report needs of one evaluation episode. Kept instead of the sim::EpisodeResult (its
// action names and poses): a million episodes per tree took gigabytes, and freeing them outlasted
// the second a signal may take.
struct EpisodeFigures {
  double cost = 0.0;
  std::uint64_t ticks = 0;
  bool success = false, goal_reached = false, timeout = false;
};

// Runs every tree on episodes 0..N-1 of the evaluation seed (the same for every tree), in
// parallel; each worker thread has a world of its own, kept from tree to tree. Empty when a
// signal stopped it.
std::vector<std::vector<EpisodeFigures>> evaluate(const std::vector<const bt::Tree*>& trees,
                                                  const WorldFactory& factory, const sim::BatchSettings& batch,
                                                  int threads, ProgressReporter& progress) {
  std::vector<std::vector<EpisodeFigures>> results(trees.size());
  sim::EpisodePool pool(factory, threads);
  sim::BatchCallbacks callbacks;
  callbacks.stop = [] { return ga::stop_requested(); };
  for (std::size_t tree = 0; tree < trees.size(); ++tree) {
    std::vector<EpisodeFigures>& figures = results[tree];
    figures.reserve(batch.episodes);
    callbacks.on_result = [&figures](std::size_t, std::uint64_t, const sim::EpisodeResult& e) {
      figures.push_back({e.cost, e.ticks, e.outcome == sim::Outcome::Success,
                         e.unmet_goals.empty() && e.outcome != sim::Outcome::Error,
                         e.outcome == sim::Outcome::Timeout});
    };
    const std::uint64_t before = tree * batch.episodes;
    callbacks.progress = [&progress, before](std::size_t done, std::size_t) { progress.update(before + done); };
    if (sim::run_batch(*trees[tree], pool, batch, callbacks).summary.interrupted) return {};
  }
  return results;
}

void fill_figures(compare::MethodRun& row, const std::vector<EpisodeFigures>& episodes) {
  row.episodes = episodes.size();
  double cost = 0.0, ticks = 0.0;
  for (const auto& e : episodes) {
    cost += e.cost;
    if (e.success) {
      ++row.successes;
      ticks += static_cast<double>(e.ticks);
    }
    row.goals_reached += e.goal_reached;
    row.timeouts += e.timeout;
  }
  row.cost = episodes.empty() ? 0.0 : cost / static_cast<double>(episodes.size());
  if (row.successes > 0) row.ticks_to_success = ticks / static_cast<double>(row.successes);
}

// Writes the data files and the script into DIR, then has gnuplot draw in a private directory
// (io::PrivateDirectory: nothing planted in DIR can redirect what it writes) from copies of the
// data files, and moves each picture into DIR by io's rules. The script names no path, so what
// runs is what DIR's cost_vs_episodes.gp says. Empty string on success.
std::string draw_plots(const std::string& dir, compare::Comparison& c) {
  io::PrivateDirectory work;
  if (std::string e = work.create(dir, compare::kPlotBase); !e.empty()) return e;
  for (const char* method : {"ga_seeded", "ga_random"}) {
    const auto curve = compare::cost_curve(c, method);
    if (curve.empty()) continue;
    const std::string data = compare::curve_data(curve, method);
    // The copy is named to the signal handler, so Ctrl-C leaves no directory behind.
    for (const std::string& path : {in_dir(dir, compare::curve_file(method)), work.file(compare::curve_file(method))})
      if (std::string e = io::write_file_atomically(path, data); !e.empty()) return e;
  }
  const std::string script = compare::gnuplot_script(c);
  if (std::string e = io::write_file_atomically(in_dir(dir, compare::kScriptFile), script); !e.empty()) return e;
  std::vector<std::string> drawn;
  for (const char* ext : {".png", ".svg"}) drawn.push_back(work.file(std::string(compare::kPlotBase) + ext));
  if (std::string e = run_with_input("gnuplot", "", script, work.path()); !e.empty()) return e;
  std::vector<std::string> plots;
  for (const std::string& from : drawn) {
    const std::string name = std::filesystem::path(from).filename().string();
    if (std::string e = io::move_into_place(from, in_dir(dir, name)); !e.empty()) return e;
    plots.push_back(name);
  }
  c.plots = std::move(plots);
  return {};
}

int compare_command(const CompareOptions& opt) {
  if (!run_directory_ok("compare", opt.out)) return kExitInvalid;
  auto loaded = load_domain(opt.domain, opt.max_ground, opt.problem, opt.max_variants);
  if (!loaded) return kExitInvalid;
  model::Disturbances disturbances = effective_disturbances(loaded->domain(), opt.world, opt.disturbances);
  if (opt.disturbances.action_failure < 0.0 && disturbances.drop_probability <= 0.0 &&
      disturbances.knock_probability <= 0.0 && disturbances.action_failure_probability <= 0.0)
    disturbances.action_failure_probability = kDefaultActionFailure;
  GaFlags flags = opt.ga;
  if (const YAML::Node& section = model::yaml_of(loaded->domain().ga);  // const: a lookup must not add the key
      flags.episodes <= 0 && !(section.IsMap() && section["episodes"]) && !ga::is_deterministic(disturbances))
    flags.episodes = kDisturbedGaEpisodes;
  // Each variant is what its name says, whatever the ga: section asks for.
  flags.keep_baseline = false;
  // Each arm's settings as evolve --from planner|random builds them from the same flags.
  flags.from = "planner";
  const std::optional<ga::GaConfig> configured = ga_config_with_flags(loaded->domain(), flags, "btforge compare");
  if (!configured) return kExitInvalid;
  ga::GaConfig config = *configured;
  flags.from = "random";
  std::optional<ga::GaConfig> random_config = ga_config_with_flags(loaded->domain(), flags, "btforge compare", false);
  if (!random_config) return kExitInvalid;

  const WorldFactory factory = world_factory(*loaded, opt.world, disturbances);
  if (!factory) return kExitInvalid;

  std::error_code ec;
  if (std::filesystem::exists(opt.out, ec) && !std::filesystem::is_directory(opt.out, ec)) {
    std::cerr << "btforge compare: error: " << opt.out << " is not a directory\n";
    return kExitInvalid;
  }
  // An earlier comparison's files (or a user's own of the same names) are not replaced silently.
  if (!opt.force)
    for (const std::string& name : {std::string(compare::kReportFile), std::string(compare::kCsvFile),
                                    std::string(compare::kJsonFile), std::string(compare::kScriptFile),
                                    std::string(compare::kPlotBase) + ".png", std::string(compare::kPlotBase) + ".svg"})
      if (std::filesystem::exists(in_dir(opt.out, name), ec)) {
        std::cerr << "btforge compare: error: " << terminal_text(in_dir(opt.out, name))
                  << " exists; give --force to replace the comparison in " << terminal_text(opt.out)
                  << ", or another --out\n";
        return kExitInvalid;
      }
  // Locked for the whole run, as evolve's: a second compare on DIR is refused up front (exit 2)
  // instead of both writing its files.
  io::RunLock lock;
  if (std::string e = lock.acquire(opt.out); !e.empty()) {
    std::cerr << "btforge compare: error: " << e << '\n';
    return lock.in_use() ? kExitInvalid : kExitRuntime;
  }

  const ProgressStyle style = progress_style(opt.quiet);
  compare::Comparison c;
  c.domain = loaded->domain().name;
  c.domain_file = opt.domain;
  if (!opt.problem.empty()) {  // as task_json names them
    c.problem = loaded->domain().problem_name;
    c.problem_file = opt.problem;
  }
  c.world = opt.world;
  c.drop_probability = disturbances.drop_probability;
  c.knock_probability = disturbances.knock_probability;
  c.action_failure_probability = disturbances.action_failure_probability;
  c.seed = opt.seed;
  c.evaluation_seed = evaluation_seed(opt.seed);
  c.runs = opt.runs;
  c.episodes = opt.episodes;
  const sim::Until until = until_of(opt.policy, sim::Until::Goal);
  c.policy = policy_name(until, opt.policy.replan);
  c.ga_policy = policy_name(config.until, false);
  c.population = config.population();
  c.generations = config.generations;
  c.ga_episodes_per_evaluation = config.episodes;
  c.selection = ga::to_string(config.selection);

  // The planner: deterministic, so once.
  const auto plan_start = std::chrono::steady_clock::now();
  const planner::Result planned = plan_domain(*loaded, {});
  c.planner_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - plan_start).count();
  c.planner_status = planner::to_string(planned.status);
  c.planner_reason = planned.reason;
  c.planner_method = planned.method;
  c.cost_terms = sim::cost_terms(loaded->domain(), opt.world == "physics");
  const bool solved = planned.status == planner::Status::Solved;
  std::vector<bt::Tree> trees;  // the trees to evaluate, parallel to c.results
  // run's budget for the planner's tree unless --max-ticks or the ga: section gives one: every
  // tree, the GA's included, is judged with the limit `run` would give the task.
  config.max_ticks = random_config->max_ticks =
      ga_max_ticks(*loaded, flags, config.max_ticks, solved ? &planned.tree : nullptr);
  c.max_ticks = config.max_ticks;
  if (solved) {
    tree_fits_ga_ticks(*loaded, planned.tree, config.max_ticks);
    compare::MethodRun row;
    row.method = "planner";
    row.genome = bt::to_genome(planned.tree, loaded->grounded.vocabulary);
    row.nodes = planned.tree.size();
    row.wall_seconds = c.planner_seconds;
    c.results.push_back(std::move(row));
    trees.push_back(planned.tree);
  }

  // The GA: R runs of each variant; run r of both has the same seed (paired).
  ga::install_stop_signal_handlers();
  // evolve's GA exactly (ga::make_problem); its episodes do not replan, as c.ga_policy says.
  ga::Problem problem = ga::make_problem(loaded->grounded, loaded->domain(), factory, {opt.world, disturbances});
  const int variants = solved ? 2 : 1;
  // One line over every generation of every GA run; the time left assumes later runs take as
  // long as the earlier ones.
  ProgressReporter ga_progress(std::cerr, style, "compare: GA generation",
                               static_cast<std::uint64_t>(opt.runs) * static_cast<std::uint64_t>(variants) *
                                   static_cast<std::uint64_t>(config.generations));
  for (int r = 0; r < opt.runs; ++r) {
    for (const char* method : {"ga_seeded", "ga_random"}) {
      const bool seeded = std::string(method) == "ga_seeded";
      if (seeded && !solved) continue;
      ga::GaConfig run_config = seeded ? config : *random_config;
      run_config.seed = ga_seed(opt.seed, r);
      problem.planner_tree = seeded ? std::optional<bt::Tree>(planned.tree) : std::nullopt;
      ga::RunOptions run;
      run.stop = [] { return ga::stop_requested(); };
      // compare evaluates every method's tree on its own episodes (below): evolve's held-out check
      // would be minutes of physics episodes whose figures nobody reads.
      run.held_out_episodes = 0;
      const int done = r * variants + (seeded || !solved ? 0 : 1);
      const std::uint64_t before = static_cast<std::uint64_t>(done) * static_cast<std::uint64_t>(config.generations);
      run.progress = [&, before, method, r](const ga::GenerationStats& g) {
        ga_progress.update(before + static_cast<std::uint64_t>(g.generation) + 1, [&] {
          std::ostringstream detail;
          detail << method << " run " << r << ", best " << std::fixed << std::setprecision(2) << g.best;
          return detail.str();
        });
      };
      ga::EvolveResult result = ga::evolve(problem, run_config, run);
      switch (result.status) {
        case ga::EvolveStatus::InvalidInput:
          ga_progress.finish();
          std::cerr << "btforge compare: error: " << result.message << '\n';
          return kExitInvalid;
        case ga::EvolveStatus::IoError:
          ga_progress.finish();
          std::cerr << "btforge compare: error: " << result.message << '\n';
          return kExitRuntime;
        case ga::EvolveStatus::Interrupted:
          ga_progress.finish();
          std::cerr << "btforge compare: interrupted in " << method << " run " << r << "; nothing written\n";
          return kExitInterrupted;
        case ga::EvolveStatus::Finished: break;
      }
      if (seeded || !solved) {
        c.ga_config = ga::to_json(result.config);
        // Each run's own seed is in its row; the configuration holds the seed they derive from.
        c.ga_config["seed"] = opt.seed;
      }
      compare::MethodRun row;
      row.method = method;
      row.run = r;
      row.seed = run_config.seed;
      row.genome = result.best_genome;
      row.nodes = result.best.size();
      row.wall_seconds = result.counters.wall_seconds;
      row.ga_fitness = result.best_cost;
      row.generations = result.generations;
      row.evaluations = result.counters.evaluations;
      row.ga_episodes = result.counters.episodes;
      row.ga_fitness_episodes = result.best_stats.episodes;
      row.ga_timeouts = result.best_stats.timeouts;
      for (const auto& g : result.history) row.history.push_back({g.generation, g.episodes, g.best, g.median});
      c.results.push_back(std::move(row));
      trees.push_back(std::move(result.best));
    }
  }
  ga_progress.finish();

  // Every final tree on the same evaluation episodes.
  ProgressReporter evaluation_progress(std::cerr, style, "compare: evaluation episode",
                                       trees.size() * static_cast<std::uint64_t>(opt.episodes));
  std::vector<const bt::Tree*> tree_pointers;
  for (const auto& t : trees) tree_pointers.push_back(&t);
  sim::BatchSettings batch;
  batch.seed = c.evaluation_seed;
  batch.episodes = static_cast<std::size_t>(opt.episodes);
  batch.episode.max_ticks = config.max_ticks;
  batch.episode.until = until;
  batch.episode.weights = loaded->domain().cost;
  batch.episode.run_episode = episode_runner(*loaded, opt.policy.replan);
  batch.keep_results = false;
  const auto episodes = evaluate(tree_pointers, factory, batch, opt.ga.threads, evaluation_progress);
  evaluation_progress.finish();
  // From here on a signal ends the process at once (btforge/io/interrupt.hpp): every file is written
  // atomically, so none is left torn, and a half-written set is what an interrupted run may leave.
  io::set_graceful_stop(false);
  if (ga::stop_requested() || (!trees.empty() && episodes.empty())) {
    std::cerr << "btforge compare: interrupted while evaluating the final trees; nothing written\n";
    return kExitInterrupted;
  }
  for (std::size_t i = 0; i < c.results.size(); ++i) fill_figures(c.results[i], episodes[i]);

  int exit_code = solved ? kExitOk : kExitNoPlan;
  // The report, table and JSON are built before any file is written, naming the pictures about to
  // be drawn: a failure to build them leaves the directory as it was, never pictures beside an
  // earlier report. Built again without the pictures when gnuplot fails.
  c.plots.clear();
  for (const char* ext : {".png", ".svg"}) c.plots.push_back(std::string(compare::kPlotBase) + ext);
  std::string report = compare::report_markdown(c), csv = compare::comparison_csv(c);
  std::string json = io::dump_json(compare::comparison_json(c), 2);
  if (std::string error = draw_plots(opt.out, c); !error.empty()) {
    std::cerr << "btforge compare: error: plots not drawn: " << error << '\n';
    exit_code = kExitRuntime;
    c.plots.clear();
    report = compare::report_markdown(c);
    json = io::dump_json(compare::comparison_json(c), 2);
  }
  for (const auto& [name, text] : {std::pair<std::string, std::string>{compare::kReportFile, report},
                                   {compare::kCsvFile, csv},
                                   {compare::kJsonFile, json + "\n"}}) {
    if (std::string e = io::write_file_atomically(in_dir(opt.out, name), text); !e.empty()) {
      std::cerr << "btforge compare: error: " << e << '\n';
      return kExitRuntime;
    }
  }

  if (opt.json) {
    std::cout << json << '\n';
    return exit_code;
  }
  std::cout << terminal_text(c.task()) << ": planner vs GA, " << opt.runs << " run(s) of " << c.generations
            << " generations x " << c.population << ", every tree on the same " << opt.episodes << " episodes in the "
            << c.world << " world, " << c.policy << " (GA fitness " << c.ga_policy << ")";
  if (c.action_failure_probability > 0) std::cout << ", action failure " << c.action_failure_probability;
  if (c.drop_probability > 0) std::cout << ", drop " << c.drop_probability;
  if (c.knock_probability > 0) std::cout << ", knock " << c.knock_probability;
  std::cout << ", seed " << opt.seed << ", tick limit " << c.max_ticks << "\n\n" << compare::summary_table(c);
  if (const std::string t = compare::tick_limit_text(c); !t.empty()) std::cout << '\n' << t << '\n';
  std::cout << "\nwritten to " << terminal_text(opt.out) << "/: report.md, comparison.csv, comparison.json";
  for (const auto& p : c.plots) std::cout << ", " << p;
  if (!c.plots.empty()) std::cout << ", " << compare::kScriptFile;
  std::cout << '\n';
  return exit_code;
}

}  // namespace

CommandRun add_compare_command(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* sub = app.add_subcommand(
      "compare",
      "Planner vs GA (seeded and unseeded): every final tree on the same disturbed episodes; table, CSV, JSON, plots");
  add_domain_arguments(*sub, opt->domain, opt->problem);
  sub->add_option("--out", opt->out, "Directory for report.md, comparison.csv/json, plots and their gnuplot script")
      ->required();
  sub->add_option("--runs", opt->runs, "Runs (seeds) of each GA variant")
      ->capture_default_str()
      ->transform(count_in(1, 1000));
  sub->add_option("--generations", opt->ga.generations, "GA generations (default: the ga: section, else 200)")
      ->transform(count_in(1, ga::kMaxGenerations));
  sub->add_option("--population", opt->ga.population, "GA population P (default: the ga: section, else 16)")
      ->transform(count_in(2, ga::kMaxPopulation));
  sub->add_option("--episodes", opt->episodes, "Evaluation episodes per final tree (the same seeds for every tree)")
      ->capture_default_str()
      ->transform(count_in(1, 1000000));
  sub->add_option("--ga-episodes", opt->ga.episodes,
                  "Episodes per GA evaluation K (default: the ga: section, else 5 in a disturbed world, which "
                  "compare's always is unless the ga: section makes it deterministic, else 1)")
      ->transform(count_in(1, 1000000));
  add_world_flag(*sub, opt->world);
  add_max_ticks_flag(*sub, opt->ga.max_ticks, "", true);
  add_disturbance_flags(*sub, opt->disturbances, "",
                        "default: the domain's disturbances: section; 0.1 when nothing else disturbs the world");
  sub->add_option("--seed", opt->seed, "Seed of the GA runs and the evaluation episodes")
      ->capture_default_str()
      ->transform(seed_value());
  sub->add_option("--threads", opt->ga.threads, "Threads for the GA and the evaluation (never changes the result)")
      ->transform(count_in(1, 1024));
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000'000));
  sub->add_option(
         "--max-variants", opt->max_variants,
         "Most variants one ground action's conditional effects compile into; past it they stay native (one leaf)")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000));
  add_policy_flags(*sub, opt->policy,
                   "Default: goal, for the evaluation episodes; the GA's fitness episodes follow the ga: section's "
                   "until (default status)");
  sub->add_flag("--json", opt->json, "Print comparison.json on stdout");
  sub->add_flag("--force", opt->force, "Replace the files of an earlier comparison in the --out directory");
  add_quiet_flag(*sub, opt->quiet);
  return [opt]() { return compare_command(*opt); };
}

}  // namespace btforge::cli
