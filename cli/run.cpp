// btforge run DOMAIN [--tree FILE|--genome TEXT]: execute a tree (the planner's when none is
// given) for N episodes and report success rate, ticks and cost.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <variant>
#include <vector>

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
#include "btforge/sim/episode.hpp"
#include "btforge/sim/episode_batch.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "btforge/viewer/record.hpp"
#include "btforge/io/text.hpp"

namespace btforge::cli {
namespace {

struct RunOptions {
  std::string domain, problem, tree_file, genome, world = "symbolic", trace, record;
  PolicyFlags policy;  // --until (default goal), --replan
  std::size_t episodes = 1, list_failures = 20;
  std::uint64_t seed = 1;
  DisturbanceFlags disturbances;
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
                      {"tree_nodes", r.tree_nodes},
                      {"goal_error_mm", r.goal_error_mm},
                      {"unmet_goals", r.unmet_goals},
                      {"executed_actions", r.executed_actions},
                      {"reason", r.reason},
                      {"tree_failures", r.tree_failures}};
  // A long episode's list is cut (sim::kListedActions): say so, and how many there were.
  if (r.executed_count > r.executed_actions.size()) {
    j["executed_truncated"] = true;
    j["executed_count"] = r.executed_count;
  }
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

// The flags that contradict each other or name a file of the wrong kind; false after saying why.
bool flags_ok(const RunOptions& opt) {
  const char* error = nullptr;
  if (!opt.tree_file.empty() && !opt.genome.empty())
    error = "give at most one of --tree FILE or --genome TEXT";
  else if (!opt.trace.empty() && !bt::trace_format_for_path(opt.trace))
    error = "--trace wants FILE.btlog (Groot2) or FILE.jsonl";
  else if (!opt.trace.empty() && opt.policy.replan)
    error = "--trace records one fixed tree; it cannot be combined with --replan";
  else if (!opt.record.empty() && !viewer::is_record_path(opt.record))
    error = "--record wants FILE.html (the episode viewer page)";
  if (error != nullptr) std::cerr << "btforge run: error: " << error << '\n';
  return error == nullptr;
}

struct RunTree {
  bt::Tree tree;
  std::string source;  // how the summary names it
};

// The tree of --tree or --genome, else the planner's; an exit code when there is none.
std::variant<RunTree, int> choose_tree(const RunOptions& opt, const LoadedDomain& loaded) {
  if (opt.tree_file.empty() && opt.genome.empty()) {
    const planner::Result planned = plan_domain(loaded, {});
    if (planned.status != planner::Status::Solved) return kExitNoPlan;
    return RunTree{planned.tree, "the planner's tree"};
  }
  auto read = read_tree(loaded, opt.tree_file, opt.genome);
  if (!read) return kExitInvalid;
  return RunTree{std::move(*read), opt.tree_file.empty() ? "the --genome tree" : opt.tree_file};
}

// The --trace and --record files can be written, and the trace format can hold the tree.
bool outputs_ok(const RunOptions& opt, const bt::Tree& tree) {
  if (!opt.trace.empty() && !output_path_ok(opt.trace)) return false;
  if (!opt.record.empty() && !output_path_ok(opt.record)) return false;
  if (!opt.trace.empty())
    if (std::string problem = bt::trace_problem(opt.trace, tree); !problem.empty()) {
      std::cerr << "btforge run: error: " << problem << '\n';
      return false;
    }
  return true;
}

// --trace and --record: the first episode, through the trace recorder's status sink and the
// viewer's pass-through recording world (btforge/viewer/record.hpp).
class FirstEpisodeRecording : public sim::EpisodeObserver {
 public:
  FirstEpisodeRecording(const RunOptions& opt, const model::Grounded& grounded, const bt::Tree& tree)
      : opt_(opt), grounded_(grounded), tree_(tree) {}
  bool active() const { return !opt_.trace.empty() || !opt_.record.empty(); }
  bool observes(std::size_t episode) const override { return episode == 0 && active(); }

  std::string before(std::size_t, sim::EpisodeWorld*& world, sim::EpisodeOptions& options) override {
    if (!opt_.trace.empty()) options.on_status_change = trace_.episode_sink();
    if (opt_.record.empty()) return {};
    record_ = viewer::RecordSession::open(opt_.record, grounded_, *world, opt_.world);
    if (!record_->error().empty()) return record_->error();
    record_->attach(options, tree_);
    options.on_tree = record_->tree_observer();  // the tree as replanning changes it
    world = &record_->world();
    return {};
  }

  std::string after(std::size_t, const sim::EpisodeResult& result, std::uint64_t seed) override {
    finished_ = true;
    if (record_)
      if (std::string error = record_->write(result, seed); !error.empty()) return error;
    if (!opt_.trace.empty()) return bt::write_trace_file(opt_.trace, tree_, grounded_.vocabulary, trace_);
    return {};
  }

  // A first episode that Ctrl-C stopped has no after(): what it would have written, which the
  // user is told of rather than left to find missing.
  std::vector<std::string> unwritten_notes() const {
    std::vector<std::string> out;
    if (finished_) return out;
    for (const std::string* file : {&opt_.record, &opt_.trace})
      if (!file->empty())
        out.push_back("the first episode was interrupted before it ended: no recording was written to " + *file);
    return out;
  }

 private:
  const RunOptions& opt_;
  const model::Grounded& grounded_;
  const bt::Tree& tree_;
  bt::TraceRecorder trace_;
  std::unique_ptr<viewer::RecordSession> record_;
  bool finished_ = false;
};

// The episodes the summary shows: every one with --json (memory grows with it), else the first
// --list-failures that did not succeed, and a count of the rest.
struct ShownEpisodes {
  bool all = false;
  std::size_t most_failures = 0;
  nlohmann::json results = nlohmann::json::array();
  std::size_t unshown_failures = 0;

  void add(std::uint64_t seed, const sim::EpisodeResult& r) {
    const bool failed = r.outcome != sim::Outcome::Success;
    if (all || (failed && results.size() < most_failures))
      results.push_back(episode_json(r, seed));
    else if (failed)
      ++unshown_failures;
  }
};

// What the summary says besides the figures.
struct RunReport {
  const RunOptions& opt;
  const model::Domain& domain;
  const RunTree& tree;
  const model::Disturbances& disturbances;
  sim::Until until;
  const sim::EpisodeSummary& summary;
  const ShownEpisodes& shown;
  double wall_seconds;
  const std::vector<std::string>& notes;  // as on stderr
};

void print_json(const RunReport& r) {
  const sim::EpisodeSummary& s = r.summary;
  const bool replanning = r.opt.policy.replan;
  // A rate or mean of no episode (a run stopped before its first one ended) is no figure: null,
  // so a script averaging runs cannot read it as a perfect 0 cost.
  const auto measured = [&s](double v) { return s.episodes == 0 ? nlohmann::json(nullptr) : nlohmann::json(v); };
  nlohmann::json out = {{"world", r.opt.world},
                        {"seed", r.opt.seed},
                        {"nodes", r.tree.tree.size()},
                        {"disturbances", disturbances_json(r.disturbances)},
                        // The same three under the names run --json gave them first.
                        {"drop_probability", r.disturbances.drop_probability},
                        {"knock_probability", r.disturbances.knock_probability},
                        {"action_failure_probability", r.disturbances.action_failure_probability},
                        {"replan", replanning},
                        {"until", sim::to_string(r.until)},
                        {"policy", policy_name(r.until, replanning)},
                        {"episodes", s.episodes},
                        {"episodes_requested", s.requested},
                        {"interrupted", s.interrupted},
                        {"successes", s.successes},
                        {"success_rate", measured(s.success_rate())},
                        {"goals_reached", s.goals_reached},
                        {"goal_rate", measured(s.goal_rate())},
                        {"mean_ticks", measured(s.mean_ticks())},
                        {"mean_cost", measured(s.mean_cost())},
                        {"cost_terms", sim::cost_terms(r.domain, r.opt.world == "physics")},
                        {"sim_seconds", s.sim_seconds},
                        {"wall_seconds", r.wall_seconds},
                        {"results", r.shown.results},
                        {"notes", r.notes}};
  if (replanning) out["failures_recovered"] = s.failures_recovered;
  out.update(task_json(r.domain, r.opt.domain, r.opt.problem));
  std::cout << io::dump_json(out, 2) << '\n';
}

// One short line per episode: a reason or a goal list of a big task can run to thousands of
// characters, which --json keeps whole.
void print_failure_lines(const ShownEpisodes& shown) {
  for (const auto& r : shown.results) {
    if (r["outcome"] == "success") continue;
    std::cout << "  episode seed " << r["seed"].get<std::uint64_t>() << ": " << r["outcome"].get<std::string>()
              << " after " << r["ticks"].get<std::uint64_t>()
              << " ticks: " << cut_text(r["reason"].get<std::string>(), kShownReasonBytes, "--json has all of it");
    if (const auto& unmet = r["unmet_goals"]; !unmet.empty()) {
      nlohmann::json listed = nlohmann::json::array();
      for (std::size_t k = 0; k < unmet.size() && k < kShownUnmetGoals; ++k) listed.push_back(unmet[k]);
      std::cout << "; unmet goals " << io::dump_json(listed);
      if (unmet.size() > kShownUnmetGoals)
        std::cout << " and " << unmet.size() - kShownUnmetGoals << " more (--json lists all)";
    }
    std::cout << '\n';
  }
  if (shown.unshown_failures > 0)
    std::cout << "  " << (shown.results.empty() ? "" : "... and ") << shown.unshown_failures
              << (shown.results.empty() ? "" : " more") << " episode(s) that did not succeed (--json lists all)\n";
}

void print_text(const RunReport& r) {
  const sim::EpisodeSummary& s = r.summary;
  const bool replanning = r.opt.policy.replan;
  std::cout << task_label(r.domain) << ": " << s.episodes << " episode(s)"
            << (s.interrupted ? " (interrupted; " + std::to_string(s.requested) + " asked for)" : "") << " of "
            << r.tree.source << " (" << r.tree.tree.size() << " nodes) in the " << r.opt.world << " world, "
            << policy_name(r.until, replanning) << ", seed " << r.opt.seed;
  if (r.disturbances.drop_probability > 0) std::cout << ", drop " << r.disturbances.drop_probability;
  if (r.disturbances.knock_probability > 0) std::cout << ", knock " << r.disturbances.knock_probability;
  if (r.disturbances.action_failure_probability > 0)
    std::cout << ", action failure " << r.disturbances.action_failure_probability;
  std::cout << '\n' << std::fixed << std::setprecision(1);
  if (s.episodes == 0)
    std::cout << "  no episode finished: no success rate, ticks or cost to report\n";
  else
    std::cout << "  success rate " << 100.0 * s.success_rate() << "% (" << s.successes << '/' << s.episodes
              << "), goal reached in " << s.goals_reached << ", mean ticks " << s.mean_ticks() << ", mean cost "
              << std::setprecision(2) << s.mean_cost() << '\n';
  // A costed task's cost is mostly its actions' (the plan's metric): say what it adds up.
  if (r.domain.action_costs) std::cout << "  cost: " << sim::cost_terms(r.domain, r.opt.world == "physics") << '\n';
  std::cout << "  simulated " << std::setprecision(1) << s.sim_seconds << " s in " << std::setprecision(3)
            << r.wall_seconds << " s wall\n";
  if (replanning)
    std::cout << "  replanning recovered " << s.failures_recovered << " failure(s); the cost's node term counts the "
              << "tree as replanning grew it (--json: results[].tree_nodes)\n";
  print_failure_lines(r.shown);
}

// The episodes as the flags ask for them.
sim::BatchSettings batch_settings(const RunOptions& opt, const LoadedDomain& loaded, const bt::Tree& tree,
                                  sim::Until until) {
  sim::BatchSettings batch;
  batch.seed = opt.seed;
  batch.episodes = opt.episodes;
  batch.episode.max_ticks = max_ticks_of(opt.max_ticks, tree, loaded.grounded);
  batch.episode.until = until;
  batch.episode.weights = loaded.domain().cost;
  batch.episode.run_episode = episode_runner(loaded, opt.policy.replan);
  batch.keep_results = false;
  return batch;
}

int run(const RunOptions& opt) {
  if (!flags_ok(opt)) return kExitInvalid;
  auto loaded = load_domain(opt.domain, opt.max_ground, opt.problem, opt.max_variants);
  if (!loaded) return kExitInvalid;
  std::variant<RunTree, int> chosen = choose_tree(opt, *loaded);
  if (const int* exit_code = std::get_if<int>(&chosen)) return *exit_code;
  const RunTree& tree = std::get<RunTree>(chosen);
  if (!outputs_ok(opt, tree.tree)) return kExitInvalid;  // after the inputs are known

  const model::Disturbances disturbances = effective_disturbances(loaded->domain(), opt.world, opt.disturbances);
  const WorldFactory factory = world_factory(*loaded, opt.world, disturbances);
  if (!factory) return kExitInvalid;
  sim::EpisodePool pool(factory, 1);

  const auto wall_start = std::chrono::steady_clock::now();
  const sim::Until until = until_of(opt.policy, sim::Until::Goal);
  sim::BatchSettings batch = batch_settings(opt, *loaded, tree.tree, until);
  FirstEpisodeRecording recording(opt, loaded->grounded, tree.tree);
  if (recording.active()) batch.observer = &recording;

  ShownEpisodes shown{opt.json, opt.list_failures};
  ProgressReporter progress(std::cerr, progress_style(opt.quiet), "run: episode", opt.episodes);
  sim::BatchCallbacks callbacks;
  callbacks.on_result = [&](std::size_t, std::uint64_t seed, const sim::EpisodeResult& r) { shown.add(seed, r); };
  callbacks.progress = [&](std::size_t done, std::size_t successes) {
    progress.update(done, [&] { return std::to_string(successes) + " succeeded"; });
  };
  // The first Ctrl-C ends the run after the episode in progress, and the summary covers the
  // episodes done; a second one exits at once (btforge/io/interrupt.hpp).
  callbacks.stop = [] { return io::stop_requested(); };
  io::set_graceful_stop(true);
  const sim::BatchResult result = sim::run_batch(tree.tree, pool, batch, callbacks);
  progress.finish();
  if (!result.error.empty()) {
    std::cerr << "btforge run: error: " << result.error << '\n';
    return kExitRuntime;
  }
  // From here on a signal ends the process at once: the summary is all that is left to write.
  io::set_graceful_stop(false);
  const sim::EpisodeSummary& summary = result.summary;
  if (summary.interrupted)
    std::cerr << "btforge run: interrupted after " << summary.episodes << " of " << summary.requested
              << " episode(s); the summary covers those\n";
  const std::vector<std::string> notes = summary.interrupted ? recording.unwritten_notes() : std::vector<std::string>{};
  for (const std::string& note : notes) std::cerr << "btforge run: note: " << note << '\n';
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const RunReport report{opt, loaded->domain(), tree, disturbances, until, summary, shown, wall, notes};
  if (opt.json)
    print_json(report);
  else
    print_text(report);
  return summary.interrupted ? io::kExitInterrupted : kExitOk;
}

}  // namespace

CommandRun add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "Execute a tree (the planner's when none is given) for N episodes");
  add_domain_arguments(*sub, opt->domain, opt->problem);
  sub->add_option("--tree", opt->tree_file, "Tree file: genome text, BT.CPP XML or JSON");
  sub->add_option("--genome", opt->genome, "Tree as genome text");
  add_world_flag(*sub, opt->world);
  sub->add_option("--episodes", opt->episodes, "Number of episodes")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000'000));
  sub->add_option("--seed", opt->seed, "Run seed; episode i uses a seed derived from it")
      ->capture_default_str()
      ->transform(seed_value());
  add_disturbance_flags(*sub, opt->disturbances);
  add_max_ticks_flag(*sub, opt->max_ticks);
  add_policy_flags(*sub, opt->policy, "Default: goal");
  sub->add_option("--trace", opt->trace, "Record the first episode: FILE.btlog (Groot2 replay) or FILE.jsonl");
  sub->add_option("--record", opt->record,
                  "Record the first episode as FILE.html: 3D scene (physics), tree and events tick by tick, one "
                  "self-contained page");
  sub->add_option("--max-ground", opt->max_ground, "Largest number of ground actions to allow")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000'000));
  sub->add_option(
         "--max-variants", opt->max_variants,
         "Most variants one ground action's conditional effects compile into; past it they stay native (one leaf)")
      ->capture_default_str()
      ->transform(count_in(1, 1'000'000));
  sub->add_option("--list-failures", opt->list_failures,
                  "Without --json: list this many episodes that did not succeed, then count the rest")
      ->capture_default_str()
      ->transform(count_in(0, 1'000'000'000));
  sub->add_flag("--json", opt->json, "Print the results as JSON on stdout");
  add_quiet_flag(*sub, opt->quiet);
  return [opt]() { return run(*opt); };
}

}  // namespace btforge::cli
