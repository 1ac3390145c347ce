// btforge evolve DOMAIN: the genetic algorithm, seeded from the planner's tree or from scratch.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/exit_codes.hpp"
#include "cli/flag_checks.hpp"
#include "cli/ga_flags.hpp"
#include "cli/planning.hpp"
#include "cli/progress.hpp"
#include "cli/worlds.hpp"
#include "btforge/ga/checkpoint.hpp"
#include "btforge/ga/config.hpp"
#include "btforge/ga/evolve.hpp"
#include "btforge/ga/output.hpp"
#include "btforge/io/interrupt.hpp"
#include "btforge/io/run_lock.hpp"
#include "btforge/io/text.hpp"
#include "btforge/sim/episode.hpp"
#ifdef BTFORGE_HAS_MPI
#include <mpi.h>

#include "btforge/ga/mpi/mpi_evaluator.hpp"
#endif

namespace btforge::cli {
namespace {

struct EvolveOptions {
  std::string domain, problem, world = "symbolic", out, resume;
  GaFlags ga;  // --from, --population, --generations, --threads, --episodes, --seed, --selection, --keep-baseline
  std::uint64_t seed = 0;      // --seed as parsed; into ga.seed when given
  bool keep_baseline = false;  // --keep-baseline as parsed; into ga.keep_baseline when given
  bool world_given = false, seed_given = false, keep_baseline_given = false, held_out_given = false, json = false,
       mpi = false;
  bool force = false, quiet = false;
  double mpi_timeout = 120.0;
  std::uint32_t held_out = ga::kHeldOutEpisodes;  // --held-out
  DisturbanceFlags disturbances;                  // --drop, --knock, --action-failure
  std::size_t max_ground = model::GroundLimits::kDefaultMaxGroundActions;
  std::size_t max_variants = model::GroundLimits{}.max_effect_variants;
  PolicyFlags policy;  // of the fitness episodes: --until (default: the ga: section's, else status), --replan
};

#ifdef BTFORGE_HAS_MPI
// --mpi: this process's rank, and on rank 0 the evaluator that feeds the others.
struct MpiSession {
  int rank = 0, size = 1;
  std::unique_ptr<ga::mpi::MpiEvaluator> evaluator;
};
#else
struct MpiSession {};
#endif

// A flag given with --resume and the value the checkpoint stores for it.
struct FlagCheck {
  const char* flag;
  bool contradicts;
  std::string stored, given;
};

// Prints every contradicting flag (the flag, the stored and the given value); true when none.
template <std::size_t N>
bool flags_agree(const FlagCheck (&checks)[N], const std::string& file) {
  bool agree = true;
  for (const FlagCheck& c : checks) {
    if (!c.contradicts) continue;
    std::cerr << "btforge evolve: error: " << c.flag << ' ' << c.given << " contradicts the run in " << file
              << ", which has " << c.flag << ' ' << c.stored << "; leave " << c.flag
              << " out to resume with the stored value\n";
    agree = false;
  }
  return agree;
}

// The world to evolve in. A new run: --world and the disturbance flags over the domain's
// disturbances. --resume: the checkpoint's, so that the run continues as it began; a flag that
// says otherwise is an error (printed; nullopt). A checkpoint written before the world was
// recorded resumes with the flags over the domain's disturbances, which `notes` says on stderr.
// A checkpoint that cannot be read is left to ga::resume to report.
std::optional<ga::WorldChoice> choose_world(const EvolveOptions& opt, const model::Domain& domain,
                                            const ga::RunState* checkpoint, bool notes) {
  const ga::WorldChoice from_flags{opt.world, effective_disturbances(domain, opt.world, opt.disturbances)};
  if (!checkpoint) return from_flags;
  const std::string file = (std::filesystem::path(opt.resume) / ga::kCheckpointFile).string();
  if (!checkpoint->world) {
    const bool flags_given = opt.world_given || opt.disturbances.any_given();
    if (notes)
      std::cerr << "btforge evolve: note: " << file
                << " does not record the world and its disturbances (an older btforge wrote it); resuming in "
                << ga::to_string(from_flags) << ": the domain's disturbances"
                << (flags_given ? " with the flags given over them\n" : "\n");
    return from_flags;
  }
  const ga::WorldChoice& stored = *checkpoint->world;
  const model::Disturbances& d = stored.disturbances;
  // nlohmann writes the shortest text that reads back to the same double.
  auto exact = [](double x) { return nlohmann::json(x).dump(); };
  const DisturbanceFlags& f = opt.disturbances;
  const FlagCheck checks[] = {
      {"--world", opt.world_given && opt.world != stored.name, stored.name, opt.world},
      {"--drop", f.drop >= 0.0 && f.drop != d.drop_probability, exact(d.drop_probability), exact(f.drop)},
      {"--knock", f.knock >= 0.0 && f.knock != d.knock_probability, exact(d.knock_probability), exact(f.knock)},
      {"--action-failure", f.action_failure >= 0.0 && f.action_failure != d.action_failure_probability,
       exact(d.action_failure_probability), exact(f.action_failure)},
  };
  if (!flags_agree(checks, file)) return std::nullopt;
  return stored;
}

// --resume continues the run as it began: a GA flag that says otherwise is an error naming the
// flag, the stored and the given value (printed; false), as choose_world does for the world.
bool resume_flags_agree(const EvolveOptions& opt, const ga::RunState& checkpoint) {
  const ga::GaConfig& c = checkpoint.config;
  const std::string file = (std::filesystem::path(opt.resume) / ga::kCheckpointFile).string();
  ga::Seeding from = c.from;
  ga::SelectionMethod selection = c.selection;
  ga::Objective objective = c.objective;
  const bool objective_ok = opt.ga.objective.empty() || ga::parse_objective(opt.ga.objective, objective);
  const bool from_ok = opt.ga.from.empty() || ga::parse_seeding(opt.ga.from, from);
  const bool selection_ok = opt.ga.selection.empty() || ga::parse_selection(opt.ga.selection, selection);
  const int done = checkpoint.generation + 1;
  const FlagCheck checks[] = {
      {"--seed", opt.seed_given && opt.seed != c.seed, std::to_string(c.seed), std::to_string(opt.seed)},
      {"--population", opt.ga.population > 0 && opt.ga.population != c.population(), std::to_string(c.population()),
       std::to_string(opt.ga.population)},
      {"--from", !opt.ga.from.empty() && (!from_ok || from != c.from), ga::to_string(c.from), opt.ga.from},
      {"--selection", !opt.ga.selection.empty() && (!selection_ok || selection != c.selection),
       ga::to_string(c.selection), opt.ga.selection},
      {"--episodes", opt.ga.episodes > 0 && opt.ga.episodes != c.episodes, std::to_string(c.episodes),
       std::to_string(opt.ga.episodes)},
      {"--keep-baseline", opt.keep_baseline_given && !c.keep_baseline, "off", "on"},
      {"--objective", !opt.ga.objective.empty() && (!objective_ok || objective != c.objective),
       ga::to_string(c.objective), opt.ga.objective},
      {"--replan", opt.policy.replan && !c.replan, "off", "on"},
      {"--until", !opt.policy.until.empty() && opt.policy.until != sim::to_string(c.until), sim::to_string(c.until),
       opt.policy.until},
      {"--max-ticks", opt.ga.max_ticks > 0 && opt.ga.max_ticks != c.max_ticks, std::to_string(c.max_ticks),
       std::to_string(opt.ga.max_ticks)},
      // A checkpoint older than the field takes the flag (default ga::kHeldOutEpisodes).
      {"--held-out",
       opt.held_out_given && checkpoint.held_out_episodes && opt.held_out != *checkpoint.held_out_episodes,
       checkpoint.held_out_episodes ? std::to_string(*checkpoint.held_out_episodes) : "", std::to_string(opt.held_out)},
  };
  bool agree = flags_agree(checks, file);
  if (opt.ga.generations > 0 && opt.ga.generations < done) {
    std::cerr << "btforge evolve: error: --generations " << opt.ga.generations << " is below the " << done
              << " generation(s) the run in " << file << " has done already\n";
    agree = false;
  }
  return agree;
}

// The run directory of a new run (or of a resume into another --out) must not hold a run already,
// unless --force says to start over in it (then its old files go first, so that an interrupted
// new run never mixes with the old one). Prints; false on refusal.
bool claim_run_directory(const EvolveOptions& opt, const std::string& dir) {
  const char* files[] = {ga::kCheckpointFile, ga::kJournalFile, ga::kCompactJournalFile,
                         "generations.csv",   "best.genome",    "best.xml",
                         "planner.genome",    "planner.xml",    "summary.json"};
  const std::filesystem::path d(dir);
  std::error_code ec;
  const bool holds_run =
      std::filesystem::exists(d / ga::kCheckpointFile, ec) || std::filesystem::exists(d / ga::kJournalFile, ec);
  if (holds_run && !opt.force) {
    std::cerr << "btforge evolve: error: " << dir << " holds a run already (" << ga::kCheckpointFile
              << "); continue it with --resume " << dir << ", or give --force to start over in it\n";
    return false;
  }
  if (holds_run)
    for (const char* f : files) std::filesystem::remove(d / f, ec);
  return true;
}

// The tick limit of every episode, and when most episodes of the best or the planner's tree ended
// there (fitness or held out), that the figures measure the limit rather than the trees.
void tick_limit_note(const ga::EvolveResult& result, std::ostream& out) {
  const std::uint64_t limit = result.config.max_ticks;
  out << "  tick limit " << limit << " per episode (--max-ticks)\n";
  const ga::CostStats* stats[] = {&result.best_stats, result.planner_stats ? &*result.planner_stats : nullptr,
                                  result.held_out_best ? &*result.held_out_best : nullptr,
                                  result.held_out_planner ? &*result.held_out_planner : nullptr};
  for (const ga::CostStats* s : stats)
    if (s && s->mostly_timeouts()) {
      out << "  warning: most episodes ended at the tick limit " << limit
          << ": the figures measure the limit, not the trees; raise --max-ticks\n";
      return;
    }
}

// The run's figures: the GA's fitness of the best and the planner's tree (what it ranked by),
// then both on the same fresh episodes with the costs `btforge run` prints for them (the flags
// that reproduce them given), and whether the best is better than the planner's tree. "Better"
// is said only when it reaches the goal and succeeds at least as often and costs less there.
void print_figures(const ga::EvolveResult& result, const ga::WorldChoice& world, const model::Domain& domain,
                   bool replan, const std::string& run_dir) {
  // A cost alone hides a tree that never reaches the goal: the rates go beside it.
  const auto rates = [](const ga::CostStats& s) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(2) << "goal rate " << s.goal_rate() << ", success rate " << s.success_rate()
        << " over " << s.episodes << " episode(s)";
    if (s.timeouts > 0) out << ", " << s.timeouts << " at the tick limit";
    return out.str();
  };
  const ga::GaConfig& c = result.config;
  std::cout << std::fixed << std::setprecision(2) << "  best fitness " << result.best_cost << " ("
            << rates(result.best_stats) << "), " << result.best.size() << " nodes";
  if (result.planner_cost)
    std::cout << "; planner's tree: fitness " << *result.planner_cost << " ("
              << (result.planner_stats ? rates(*result.planner_stats) : std::string("no rates")) << "), "
              << result.planner_nodes << " nodes";
  else if (!result.planner_genome)
    std::cout << "; planner's tree " << ga::planner_absent_reason(result);
  std::cout << '\n';
  const auto number = [](double x) {
    std::ostringstream out;
    out << x;
    return out.str();
  };
  std::cout << "  fitness: the cost `btforge run` prints";
  if (c.distance_weight != 0.0) {
    std::cout << ", below the goal + the goal agenda's distance (" << number(c.distance_weight)
              << " per relaxed action to the next goal)";
    if (world.name != "symbolic" && c.pose_weight != 1.0)
      std::cout << " with the brick error at " << number(c.pose_weight) << " of its weight";
  }
  std::cout << ", + " << number(domain.cost.per_unmet_goal) << " for a goal reached without the root's Success\n";
  if (!result.deterministic)
    std::cout << "  " << c.episodes << " episode(s) per evaluation (--episodes), up to " << c.episode_cap()
              << " per tree\n";
  tick_limit_note(result, std::cout);
  if (!result.held_out_best) return;
  const ga::CostStats& best = *result.held_out_best;
  std::ostringstream flags;
  flags << "--world " << world.name << " --seed " << result.held_out_seed << " --episodes " << best.episodes
        << " --until " << sim::to_string(c.until) << " --max-ticks " << c.max_ticks;
  const model::Disturbances& d = world.disturbances;
  if (d.action_failure_probability > 0) flags << " --action-failure " << d.action_failure_probability;
  if (d.drop_probability > 0) flags << " --drop " << d.drop_probability;
  if (d.knock_probability > 0) flags << " --knock " << d.knock_probability;
  if (replan) flags << " --replan";
  std::cout << "  " << (result.deterministic ? "its episode" : "held out") << " (cost as `btforge run " << flags.str()
            << "` prints it"
            << (result.deterministic      ? "; the world is deterministic"
                : result.held_out_planner ? ": fresh episodes, the same for both"
                                          : ": fresh episodes")
            << "): best tree " << best.mean() << " (" << rates(best) << ")";
  if (result.held_out_planner)
    std::cout << "; planner's tree " << result.held_out_planner->mean() << " (" << rates(*result.held_out_planner)
              << ")";
  std::cout << '\n';
  const std::string fitness_policy = std::string("until ") + sim::to_string(c.until);
  if (result.held_out_goal_best) {
    std::cout << "  the same episodes until goal (`--until goal`, run's default): best tree "
              << result.held_out_goal_best->mean() << " (" << rates(*result.held_out_goal_best) << ")";
    if (result.held_out_goal_planner)
      std::cout << "; planner's tree " << result.held_out_goal_planner->mean() << " ("
                << rates(*result.held_out_goal_planner) << ")";
    std::cout << '\n';
  }
  if (const std::optional<bool> beats = result.beats_planner()) {
    const ga::CostStats& planner = *result.held_out_planner;
    if (*beats)
      std::cout << "  better than the planner's tree " << fitness_policy
                << ": as often at the goal and successful or more, and cheaper\n";
    else if (best.goal_rate() < planner.goal_rate())
      std::cout << "  no tree better than the planner's found: the planner's tree reaches the goal more often\n";
    else if (best.success_rate() < planner.success_rate())
      std::cout << "  no tree better than the planner's found: the planner's tree succeeds more often\n";
    else
      std::cout << "  no tree better than the planner's found: it costs no more than the best\n";
  }
  if (const char* winner = result.held_out_winner()) {
    const bool best_won = std::string(winner) == "best";
    std::cout << "  held-out winner " << fitness_policy << ": " << (best_won ? "the best tree" : "the planner's tree");
    if (!run_dir.empty()) std::cout << ", " << run_dir << (best_won ? "/best.genome" : "/planner.genome");
    std::cout << '\n';
    if (result.ranking_flips())
      std::cout << "  warning: until goal (run's default, a robot that ticks its tree until it succeeds) the "
                << (best_won ? "planner's tree" : "best tree")
                << " wins: the ranking flips between the two policies; choose the tree for the policy it will run "
                   "under\n";
  }
}

int evolve(const EvolveOptions& opt, MpiSession* mpi) {
#ifdef BTFORGE_HAS_MPI
  const bool worker = mpi && mpi->rank > 0;
#else
  const bool worker = false;
#endif
  // The directory this process writes: --out, else the resumed run's. Locked for the whole run
  // (a second btforge on it is refused with this one's pid); workers of --mpi write nothing.
  const std::string run_dir = opt.out.empty() ? opt.resume : opt.out;
  if (!worker && !opt.out.empty() && !run_directory_ok("evolve", opt.out)) return kExitInvalid;
  // The domain and the ga: section first: a refused task leaves no directory and no lock behind.
  auto loaded = load_domain(opt.domain, opt.max_ground, opt.problem, opt.max_variants);
  if (!loaded) return kExitInvalid;
  const std::optional<ga::GaConfig> configured = ga_config_with_flags(loaded->domain(), opt.ga, "btforge evolve");
  if (!configured) return kExitInvalid;
  if (!scene_reads(loaded->domain())) return kExitInvalid;
  // A new run's world is the flags': one world_factory would refuse makes no run directory.
  if (opt.resume.empty())
    if (std::string e = world_problem(opt.world, effective_disturbances(loaded->domain(), opt.world, opt.disturbances));
        !e.empty()) {
      std::cerr << "btforge: error: " << e << '\n';
      return kExitInvalid;
    }
  io::RunLock lock;
  if (!worker && !run_dir.empty()) {
    std::error_code ec;
    if (std::filesystem::exists(run_dir, ec) && !std::filesystem::is_directory(run_dir, ec)) {
      std::cerr << "btforge evolve: error: " << run_dir << " is not a directory\n";
      return kExitInvalid;
    }
    if (std::string e = lock.acquire(run_dir); !e.empty()) {
      std::cerr << "btforge evolve: error: " << e << '\n';
      return kExitInvalid;
    }
    // The same directory under another spelling (R/, ./R, a link to R) is the resumed run, which
    // --force must not delete: compared as files, not as strings.
    const bool new_run_dir =
        opt.resume.empty() || (!opt.out.empty() && !std::filesystem::equivalent(opt.out, opt.resume, ec));
    if (!opt.out.empty() && new_run_dir && !claim_run_directory(opt, opt.out)) return kExitInvalid;
  }
  ga::GaConfig config = *configured;
  config.until = until_of(opt.policy, config.until);
  config.replan = opt.policy.replan;
  if (opt.policy.replan && opt.mpi) {
    std::cerr << "btforge evolve: error: --replan runs episodes on rank 0's threads only; it cannot be combined with "
                 "--mpi\n";
    return kExitInvalid;
  }

  std::optional<ga::WorldChoice> world;
  std::uint64_t max_ticks = config.max_ticks;  // the MPI workers' episodes, the planner tree's check
  [[maybe_unused]] sim::Until until = config.until;
  [[maybe_unused]] double distance_weight = config.distance_weight;
  [[maybe_unused]] double pose_weight = config.pose_weight;
  bool replan = config.replan;
  int generations_done = 0, generations_total = config.generations;  // for the progress line
  {
    // Read here for the world and the tick limit; ga::resume reads it again for the rest.
    std::optional<ga::RunState> checkpoint;
    if (!opt.resume.empty()) {
      ga::CheckpointLoad load = ga::load_checkpoint(opt.resume);
      // A worker that cannot read the checkpoint would evaluate in the flags' world, not the
      // run's: stop it with an error rather than let it give wrong fitness values.
      if (worker && !load.state) {
        std::cerr << "btforge evolve: error: --mpi worker cannot read the checkpoint to resume (" << load.error
                  << "); every rank needs " << opt.resume << " on a file system it can read\n";
        return kExitInvalid;
      }
      checkpoint = std::move(load.state);
      if (!worker && !checkpoint) {
        std::cerr << "btforge evolve: error: " << load.error << '\n';
        return kExitInvalid;
      }
      if (checkpoint && !resume_flags_agree(opt, *checkpoint)) return kExitInvalid;
    }
    world = choose_world(opt, loaded->domain(), checkpoint ? &*checkpoint : nullptr, !worker);
    if (!world) return kExitInvalid;
    if (checkpoint) {  // the run's tick limit, policy and distance weight are the checkpoint's
      max_ticks = checkpoint->config.max_ticks;
      until = checkpoint->config.until;
      distance_weight = checkpoint->config.distance_weight;
      pose_weight = checkpoint->config.pose_weight;
      replan = checkpoint->config.replan;
      generations_done = checkpoint->generation + 1;
      generations_total = opt.ga.generations > 0 ? opt.ga.generations : checkpoint->config.generations;
    }
  }
  WorldFactory factory = world_factory(*loaded, world->name, world->disturbances);
  if (!factory) return kExitInvalid;

  ga::Problem problem =
      ga::make_problem(loaded->grounded, loaded->domain(), factory, *world, episode_runner(*loaded, replan));
  // The planner's tree seeds the run and, on a new run given no tick limit, sizes it as `run` sizes
  // its own (ga_max_ticks): a slow scene's working tree must not score as a timeout.
  const bool seeded = opt.resume.empty() ? config.from != ga::Seeding::Random || config.keep_baseline : true;
  const bool size_ticks = opt.resume.empty() && max_ticks_from_planner(*loaded, opt.ga);
  if (!worker && (seeded || size_ticks)) {
    planner::Result planned = plan_domain(*loaded, {});
    if (planned.status == planner::Status::Solved) {
      if (size_ticks) max_ticks = config.max_ticks = ga_max_ticks(*loaded, opt.ga, config.max_ticks, &planned.tree);
      if (seeded) {
        problem.planner_tree = planned.tree;
        tree_fits_ga_ticks(*loaded, planned.tree, max_ticks);
      }
    } else if (opt.resume.empty() && config.from == ga::Seeding::Planner) {
      return kExitNoPlan;  // plan_domain said why; --from random still works
    }
  }
#ifdef BTFORGE_HAS_MPI
  if (mpi && mpi->rank > 0) {  // a worker: evaluates what rank 0 sends until it says stop
    // The job's stdout and stderr are rank 0's: a worker stopped by mpirun says nothing there.
    io::set_interrupt_stdout_note("");
    io::set_interrupt_stderr_note("");
    return ga::mpi::run_worker(MPI_COMM_WORLD, loaded->grounded.vocabulary, factory,
                               ga::mpi::WorkerFaults::from_environment(mpi->rank), problem.distance) == 0
               ? kExitOk
               : kExitRuntime;
  }
  if (mpi && mpi->size == 1) std::cerr << "btforge evolve: --mpi with one rank: evaluating on rank 0 alone\n";
  if (mpi && mpi->size > 1) {
    ga::mpi::MpiOptions mo;
    mo.timeout_seconds = opt.mpi_timeout;
    mo.log = [](const std::string& line) { std::cerr << "btforge evolve: mpi: " << line << '\n'; };
    mpi->evaluator = std::make_unique<ga::mpi::MpiEvaluator>(MPI_COMM_WORLD, mo);
    ga::EpisodeSettings settings;
    settings.weights = loaded->domain().cost;
    settings.max_ticks = max_ticks;
    settings.until = until;
    settings.distance_weight = distance_weight;
    settings.pose_weight = pose_weight;
    mpi->evaluator->set_settings(settings);
    problem.evaluator = mpi->evaluator.get();
  }
#else
  (void)mpi;
#endif

  ga::install_stop_signal_handlers();
  ga::RunOptions run;
  run.out_dir = opt.out;
  // What `btforge run` needs besides held_out_seed and config to reproduce the held-out figures.
  run.task = {{"world", world->name},
              {"disturbances", disturbances_json(world->disturbances)},
              {"policy", policy_name(until, replan)}};
  run.task.update(task_json(loaded->domain(), opt.domain, opt.problem));
  run.stop = [] { return ga::stop_requested(); };
  ProgressReporter progress(std::cerr, progress_style(opt.quiet), "evolve: generation",
                            static_cast<std::uint64_t>(generations_total),
                            static_cast<std::uint64_t>(generations_done));
  run.progress = [&progress](const ga::GenerationStats& g) {
    progress.update(static_cast<std::uint64_t>(g.generation) + 1, [&g] {
      std::ostringstream detail;
      detail << std::fixed << std::setprecision(2) << "best " << g.best << ", median " << g.median << ", "
             << g.evaluations << " evaluations, " << g.cache_hits << " cache hits";
      return detail.str();
    });
  };
  run.held_out_episodes = opt.held_out;  // on --resume, the checkpoint's (ga::resume)
  // The held-out episodes get a line of their own once the generations' line is done.
  std::optional<ProgressReporter> held_out_progress;
  run.held_out_progress = [&](std::uint64_t done, std::uint64_t total) {
    if (!held_out_progress) {
      progress.finish();
      held_out_progress.emplace(std::cerr, progress_style(opt.quiet), "evolve: held-out episode", total);
    }
    held_out_progress->update(done);
  };
  ga::EvolveResult result;
  if (opt.resume.empty()) {
    result = ga::evolve(problem, config, run);
  } else {
    ga::ResumeOverrides overrides;
    if (opt.ga.threads > 0) overrides.threads = opt.ga.threads;
    if (opt.ga.generations > 0) overrides.generations = opt.ga.generations;
    result = ga::resume(problem, opt.resume, run, overrides);
  }
  progress.finish();
  if (held_out_progress) held_out_progress->finish();
  // An MPI job that lost its workers stops like an interrupted run (checkpoint written), but it
  // is a runtime failure (exit 1), not the user's Ctrl-C (130).
  bool evaluator_failed = false;
#ifdef BTFORGE_HAS_MPI
  if (mpi && mpi->evaluator && !mpi->evaluator->failure().empty()) {
    std::cerr << "btforge evolve: error: " << mpi->evaluator->failure() << '\n';
    evaluator_failed = true;
  }
#endif
  const int interrupted_exit = evaluator_failed ? kExitRuntime : kExitInterrupted;

  const bool interrupted = result.status == ga::EvolveStatus::Interrupted;
  switch (result.status) {
    case ga::EvolveStatus::InvalidInput:
      std::cerr << "btforge evolve: error: " << result.message << '\n';
      return kExitInvalid;
    case ga::EvolveStatus::IoError:
      std::cerr << "btforge evolve: error: " << result.message << '\n';
      return kExitRuntime;
    case ga::EvolveStatus::Interrupted:
      if (result.generations == 0) {
        // Nothing complete to report or to write: say so, not "best cost 0.00".
        std::cerr << "btforge evolve: interrupted before generation 0 was complete; nothing was written"
                  << (opt.resume.empty() ? "" : " (the run in " + opt.resume + " is as it was)") << '\n';
        if (opt.json) std::cout << io::dump_json(ga::summary_json(result), 2) << '\n';
        return interrupted_exit;
      }
      std::cerr << "btforge evolve: interrupted after generation " << result.generations - 1 << " ("
                << result.generations << " complete)" << (run_dir.empty() ? "" : "; resume with --resume " + run_dir)
                << '\n';
      break;
    case ga::EvolveStatus::Finished: break;
  }
  // A stop during the held-out episodes (the GA itself had finished): the results are written
  // without those figures, and the exit says it was interrupted.
  const bool held_out_cut = result.status == ga::EvolveStatus::Finished && ga::stop_requested() &&
                            !result.best_genome.empty() && !result.held_out_best;
  if (held_out_cut)
    std::cerr << "btforge evolve: interrupted during the held-out episodes; the run's results are written without "
                 "the held-out figures\n";
  if (opt.json) {
    std::cout << io::dump_json(ga::summary_json(result), 2) << '\n';
  } else {
    std::cout << task_label(loaded->domain()) << ": " << result.generations << " generation(s) of "
              << result.config.population() << " in the " << world->name << " world, seed " << result.config.seed
              << ", from " << ga::to_string(result.config.from) << ", fitness episodes "
              << policy_name(result.config.until, replan) << '\n';
    if (!result.best_genome.empty()) print_figures(result, *world, loaded->domain(), replan, run_dir);
    std::cout << "  " << result.counters.evaluations << " evaluations, " << result.counters.cache_hits
              << " cache hits, " << result.counters.episodes << " episodes, " << std::fixed << std::setprecision(2)
              << result.counters.wall_seconds << " s wall";
    if (result.held_out_best) std::cout << " (" << result.held_out_seconds << " s of it the held-out episodes)";
    std::cout << '\n';
    if (!result.best_genome.empty()) std::cout << "  best: " << result.best_genome << '\n';
    if (!run_dir.empty())
      std::cout << "  written to " << run_dir << "/ (checkpoint.json, run.journal, generations.csv, "
                << (result.best_genome.empty() ? "" : "best.genome, best.xml, ")
                << (result.best_genome.empty() || !result.planner_genome ? "" : "planner.genome, planner.xml, ")
                << "summary.json)\n";
  }
  return interrupted || held_out_cut ? interrupted_exit : kExitOk;
}

// Without --mpi, exactly the single-process command.
int evolve(const EvolveOptions& opt) {
  if (!opt.mpi) return evolve(opt, nullptr);
#ifndef BTFORGE_HAS_MPI
  std::cerr << "btforge evolve: error: --mpi: this btforge was built without MPI (configure with -DBTFORGE_MPI=ON and "
               "libopenmpi-dev installed)\n";
  return kExitInvalid;
#else
  MPI_Init(nullptr, nullptr);
  MpiSession session;
  MPI_Comm_rank(MPI_COMM_WORLD, &session.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &session.size);
  int code = kExitRuntime;
  try {
    code = evolve(opt, &session);
  } catch (const std::exception& e) {
    std::cerr << "btforge evolve: rank " << session.rank << ": error: " << e.what() << '\n';
  }
  const bool clean = !session.evaluator || session.evaluator->shutdown();
  if (session.evaluator) {
    const std::vector<int> lost = session.evaluator->lost_ranks();
    if (!lost.empty()) {
      std::cerr << "btforge evolve: mpi: lost worker rank(s):";
      for (int r : lost) std::cerr << ' ' << r;
      std::cerr << '\n';
    }
  }
  session.evaluator.reset();
  if (!clean) {
    // A hung rank would keep MPI_Finalize waiting for ever: end the job, with this run's code.
    std::cout.flush();
    std::cerr << "btforge evolve: mpi: a worker rank did not acknowledge the stop; ending the job with MPI_Abort"
              << std::endl;
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  MPI_Finalize();
  return code;
#endif
}

}  // namespace

CommandRun add_evolve_command(CLI::App& app) {
  auto opt = std::make_shared<EvolveOptions>();
  CLI::App* sub = app.add_subcommand("evolve", "Evolve trees with the genetic algorithm");
  add_domain_arguments(*sub, opt->domain, opt->problem);
  sub->add_option("--from", opt->ga.from,
                  "Initial population: planner, random or mixed (default: the ga: section, else planner)")
      ->transform(one_of({"planner", "random", "mixed"}));
  sub->add_option("--population", opt->ga.population, "Population size P (elites + crossovers + mutations)")
      ->transform(count_in(2, ga::kMaxPopulation));
  sub->add_option("--generations", opt->ga.generations, "Generations, the initial one included")
      ->transform(count_in(1, ga::kMaxGenerations));
  sub->add_option("--threads", opt->ga.threads, "Evaluation threads (never changes the result)")
      ->transform(count_in(1, ga::kMaxThreads));
  sub->add_option("--episodes", opt->ga.episodes, "Episodes per evaluation (disturbed worlds)")
      ->transform(count_in(1, ga::kMaxEpisodes));
  auto* seed = sub->add_option("--seed", opt->seed, "Run seed")->transform(seed_value());
  auto* held_out =
      sub->add_option(
             "--held-out", opt->held_out,
             "Episodes of the final check of the best and the planner's tree on fresh draws (disturbed worlds; "
             "a deterministic one runs 1; 0 skips it)")
          ->capture_default_str()
          ->transform(count_in(0, ga::kMaxEpisodes));
  sub->add_option("--selection", opt->ga.selection, "tournament or elitist")
      ->transform(one_of({"tournament", "elitist"}));
  sub->add_option("--objective", opt->ga.objective,
                  "cost (the mean cost) or robust (the goal rate first, then the cost; for disturbed worlds)")
      ->transform(one_of({"cost", "robust"}));
  auto* keep_baseline =
      sub->add_flag("--keep-baseline", opt->keep_baseline, "Keep the planner's tree in every generation");
  auto* world = add_world_flag(*sub, opt->world);
  add_disturbance_flags(*sub, opt->disturbances);
  add_max_ticks_flag(*sub, opt->ga.max_ticks, "", true);
  sub->add_option(
      "--out", opt->out,
      "Directory for checkpoints, generations.csv, best.genome, best.xml, planner.genome, planner.xml, "
      "summary.json (locked while the run lasts; one holding a run is refused without --resume or --force)");
  sub->add_flag("--force", opt->force, "Start a new run in an --out directory that holds one (its files are removed)");
  sub->add_option("--resume", opt->resume,
                  "Continue the run checkpointed in DIR (in its world, with its disturbances)");
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000'000));
  sub->add_option(
         "--max-variants", opt->max_variants,
         "Most variants one ground action's conditional effects compile into; past it they stay native (one leaf)")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000));
  add_policy_flags(*sub, opt->policy,
                   "Default: the ga: section's until, else status (a tree that ever fails pays for it)");
  sub->add_flag("--json", opt->json, "Print the summary as JSON on stdout");
  add_quiet_flag(*sub, opt->quiet);
  sub->add_flag("--mpi", opt->mpi, "Under mpirun: rank 0 runs the GA, the other ranks evaluate (same result)");
  sub->add_option("--mpi-timeout", opt->mpi_timeout, "With --mpi: seconds a worker may hold work without answering")
      ->check(positive_seconds())
      ->capture_default_str();
  return [opt, seed, world, keep_baseline, held_out]() {
    opt->world_given = world->count() > 0;
    opt->held_out_given = held_out->count() > 0;
    opt->seed_given = seed->count() > 0;
    opt->keep_baseline_given = keep_baseline->count() > 0;
    if (seed->count() > 0) opt->ga.seed = opt->seed;
    if (opt->keep_baseline) opt->ga.keep_baseline = true;
    return evolve(*opt);
  };
}

}  // namespace btforge::cli
