// Physics scenario benchmark (one core):
//   bench_physics rtf [--episodes N] [--drop P] [--knock P] [--seed S] [--planner]   real-time
//                                     factor of episodes of the thesis's tree (--planner, or a
//                                     --domain without --genome: the planner's tree), the slowest
//                                     tick and simulated second in realizations (what the crawl
//                                     guard counts), crawls, and how far dropped bricks came to rest
//   bench_physics reliability [--episodes N] [--drop P] [--knock P] [--seed S] [--until status|goal] [--replan]
//                             [--rows planner,replan,thesis,open]
//                                     the planner's tree, with --replan also the planner's tree
//                                     re-expanded at run time (`btforge run --replan`), the
//                                     thesis's reactive tree (tower3 only) and the open-loop
//                                     sequence of the planner's actions; --rows picks which
// Reads domains/tower3.yaml and tests/data/tower3.solution.genome from the source tree (or
// --domain / --genome; --genome none, the default with --domain, skips the thesis's tree). Every failed episode is
// listed with its outcome and reason; "unrecoverable" counts the dead ends the world names
// (sim::EpisodeWorld::dead_end) apart from the other failures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "btforge/bt/genome.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/replan/replan.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/physics/physics_world.hpp"
#include "btforge/sim/seed.hpp"
#include "btforge/sim/symbolic_world.hpp"

using namespace btforge;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(1);
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Totals {
  int episodes = 0, successes = 0, errors = 0, unrecoverable = 0;
  std::vector<std::string> failures;  // "episode E: outcome: reason", one per episode that did not succeed
  double sim_seconds = 0.0, wall_seconds = 0.0, cpu_seconds = 0.0;
  std::uint64_t drops = 0, realizations = 0, steps = 0, reinitialisations = 0;
  std::uint64_t slowed = 0;            // intervals whose energy gain the world took out (PhysicsStats::slowed_bricks)
  std::uint64_t slowest_second = 0;    // the most realizations one simulated second took
  std::uint64_t slowest_tick = 0;      // and one 0.1 s tick (what the crawl guard counts)
  int crawls = 0;                      // episodes the crawl guard ended
  int far_drops = 0;                   // episodes with a dropped brick at rest > kFarDrop from where it fell
  int far_landings = 0;                // ... > kFarDrop from where it landed
  double farthest_drop = 0.0;          // m
  double farthest_from_landing = 0.0;  // m: the same from where the brick first struck something
};

constexpr double kFarDrop = 0.15;  // m: a dropped brick resting farther than this was thrown
int only_episode = -1;             // --only E: run just episode E (for looking into one)
sim::Until until = sim::Until::Status;

// Runs `tree` in `world`; with `replan`, each episode re-expands a copy of it at run time as
// `btforge run --replan` does.
Totals run(const bt::Tree& tree, sim::physics::PhysicsWorld& world, const model::Domain& domain, int episodes,
           std::uint64_t seed, bool verbose, const planner::Analysis* replan = nullptr) {
  Totals t;
  for (int e = 0; e < episodes; ++e) {
    if (only_episode >= 0 && e != only_episode) continue;
    sim::EpisodeOptions options;
    options.seed = sim::episode_seed(seed, static_cast<std::uint64_t>(e));
    options.max_ticks = 3000;
    options.until = until;
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    sim::EpisodeResult r;
    if (replan) {
      bt::Tree working = tree;
      replan::ReplanOptions replan_options;
      replan_options.episode = options;
      r = replan::run_episode_with_replanning(*replan, working, world, replan_options, domain.cost);
    } else {
      r = sim::run_episode(tree, world, options, domain.cost);
    }
    t.cpu_seconds += static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    t.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    t.sim_seconds += r.sim_seconds;
    ++t.episodes;
    t.successes += r.outcome == sim::Outcome::Success;
    t.errors += r.outcome == sim::Outcome::Error;
    const bool dead_end = r.reason.rfind("unrecoverable: ", 0) == 0;
    t.unrecoverable += dead_end;
    if (r.outcome != sim::Outcome::Success)
      t.failures.push_back("episode " + std::to_string(e) + ": " + sim::to_string(r.outcome) + " after " +
                           std::to_string(r.ticks) + " ticks: " + r.reason);
    const auto& stats = world.stats();
    t.drops += stats.drops;
    t.realizations += stats.realizations;
    t.steps += stats.steps;
    t.reinitialisations += stats.reinitialisations;
    t.slowed += stats.slowed_bricks;
    t.slowest_second = std::max(t.slowest_second, stats.slowest_second_realizations);
    t.slowest_tick = std::max(t.slowest_tick, stats.slowest_tick_realizations);
    t.crawls += r.reason.find("crawls") != std::string::npos;
    t.far_drops += stats.farthest_drop_rest > kFarDrop;
    t.far_landings += stats.farthest_landing_rest > kFarDrop;
    t.farthest_drop = std::max(t.farthest_drop, stats.farthest_drop_rest);
    t.farthest_from_landing = std::max(t.farthest_from_landing, stats.farthest_landing_rest);
    if (verbose)
      std::printf(
          "  episode %3d: %-7s %5.1f s sim, drops %llu, steps %llu, realizations %llu, restarts %llu, retried "
          "%llu, unsolved %llu, slowest second %llu realizations, slowest tick %llu, farthest drop rest %.3f m (%.3f m "
          "from its "
          "landing; that drop flew %.3f m, let go at %.3f m/s with its centre %.3f m up)%s%s\n",
          e, sim::to_string(r.outcome), r.sim_seconds, static_cast<unsigned long long>(stats.drops),
          static_cast<unsigned long long>(stats.steps), static_cast<unsigned long long>(stats.realizations),
          static_cast<unsigned long long>(stats.reinitialisations),
          static_cast<unsigned long long>(stats.retried_steps), static_cast<unsigned long long>(stats.unsolved_steps),
          static_cast<unsigned long long>(stats.slowest_second_realizations),
          static_cast<unsigned long long>(stats.slowest_tick_realizations), stats.farthest_drop_rest,
          stats.farthest_landing_rest, stats.farthest_drop_flight, stats.farthest_drop_speed,
          stats.farthest_drop_height, r.reason.empty() ? "" : ": ", r.reason.c_str());
    if (verbose && only_episode >= 0) {
      if (stats.drops > 0)
        std::printf("    farthest drop: %s, first struck %s with its centre %.3f m up\n",
                    stats.farthest_drop_brick.c_str(), stats.farthest_drop_struck.c_str(),
                    stats.farthest_drop_strike_height);
      for (const auto& a : r.executed_actions) std::printf("    executed %s\n", a.c_str());
      for (const auto& p : r.final_poses) {
        const double* q = p.orientation;
        const double yaw = std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
        std::printf("    %-6s at (%8.2f, %8.2f, %7.2f) mm, yaw %.1f deg\n", p.name.c_str(), 1000 * p.position[0],
                    1000 * p.position[1], 1000 * p.position[2], yaw * 180 / 3.14159265358979);
      }
    }
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress reaches a log file as it happens
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: bench_physics rtf|reliability [--episodes N] [--drop P] [--seed S] [--verbose] "
                 "[--replan] [--rows planner,replan,thesis,open]\n");
    return 2;
  }
  const std::string mode = argv[1];
  int episodes = mode == "rtf" ? 10 : 100;
  double drop = mode == "rtf" ? 0.0 : 0.2;
  double knock = -1.0;  // < 0: the domain's
  std::uint64_t seed = 1;
  bool verbose = false, use_planner = false;
  std::string rows = "planner,thesis,open";
  std::string domain_path = std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml";
  std::string genome_path = std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome";
  bool domain_given = false, genome_given = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--episodes")
      episodes = std::atoi(next().c_str());
    else if (a == "--drop")
      drop = std::atof(next().c_str());
    else if (a == "--knock")
      knock = std::atof(next().c_str());
    else if (a == "--seed")
      seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--domain") {
      domain_path = next();
      domain_given = true;
    } else if (a == "--genome") {
      genome_path = next();
      genome_given = true;
    } else if (a == "--verbose")
      verbose = true;
    else if (a == "--planner")
      use_planner = true;
    else if (a == "--replan")
      rows = "planner,replan,thesis,open";
    else if (a == "--rows")
      rows = next();
    else if (a == "--until") {
      const std::string u = next();
      if (u != "status" && u != "goal") {
        std::fprintf(stderr, "--until wants status or goal\n");
        return 2;
      }
      until = u == "goal" ? sim::Until::Goal : sim::Until::Status;
    } else if (a == "--only")
      only_episode = std::atoi(next().c_str());
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (domain_given && !genome_given) genome_path = "none";  // the thesis's genome is tower3's
  auto loaded = model::load_domain_file(domain_path);
  if (!loaded.domain) {
    for (const auto& d : loaded.diagnostics) std::fprintf(stderr, "%s\n", d.str().c_str());
    return 2;
  }
  model::Domain domain = std::move(*loaded.domain);
  auto g = model::ground(domain);
  if (!g.grounded) return 2;
  model::Grounded grounded = std::move(*g.grounded);
  auto created = sim::physics::PhysicsWorld::create(grounded);
  for (const auto& d : created.diagnostics) std::fprintf(stderr, "%s\n", d.str().c_str());
  if (!created.world) return 2;
  auto& world = *created.world;
  model::Disturbances disturbances = domain.disturbances;
  disturbances.drop_probability = drop;
  if (knock >= 0.0) disturbances.knock_probability = knock;
  world.set_disturbances(disturbances);

  auto parse = [&](const std::string& text) {
    auto p = bt::parse_genome(text, grounded.vocabulary);
    if (!p.ok()) {
      std::fprintf(stderr, "bad genome: %s\n", p.errors.front().message.c_str());
      std::exit(2);
    }
    return p.tree;
  };
  const bool thesis_tree = genome_path != "none";
  const bt::Tree reactive = thesis_tree ? parse(read_text(genome_path)) : bt::Tree{};
  const planner::Result planned = planner::plan(planner::Problem::from_grounded(grounded), planner::Limits{});
  if (planned.status != planner::Status::Solved) {
    std::fprintf(stderr, "no plan: %s\n", planned.reason.c_str());
    return 2;
  }
  const char* name = domain.name.c_str();

  if (mode == "rtf") {
    if (!thesis_tree) use_planner = true;
    const Totals t = run(use_planner ? planned.tree : reactive, world, domain, episodes, seed, verbose);
    std::printf(
        "%s, %s, drop probability %.2f, %d episodes: %d succeeded, %.1f s simulated in %.3f s "
        "CPU (%.3f s wall): real-time factor %.1f per CPU second (%.1f per wall second); %.1f ms CPU per "
        "episode; %llu drops, %.0f steps and %.0f realizations per simulated second, %llu restarts; slowest "
        "simulated second %llu realizations, slowest tick %llu; %d crawls; farthest drop rest %.3f m (%d episodes "
        "over %.2f m)\n",
        name, use_planner ? "planner's tree" : "reactive tree", drop, t.episodes, t.successes, t.sim_seconds,
        t.cpu_seconds, t.wall_seconds, t.sim_seconds / t.cpu_seconds, t.sim_seconds / t.wall_seconds,
        1000.0 * t.cpu_seconds / t.episodes, static_cast<unsigned long long>(t.drops),
        static_cast<double>(t.steps) / t.sim_seconds, static_cast<double>(t.realizations) / t.sim_seconds,
        static_cast<unsigned long long>(t.reinitialisations), static_cast<unsigned long long>(t.slowest_second),
        static_cast<unsigned long long>(t.slowest_tick), t.crawls, t.farthest_drop, t.far_drops, kFarDrop);
    return 0;
  }
  if (mode == "reliability") {
    // The open loop: the actions the planner's tree executes from init in the symbolic world,
    // as a sequence with memory.
    sim::SymbolicWorld symbolic(grounded);
    const sim::EpisodeResult plan_run = sim::run_episode(planned.tree, symbolic, sim::EpisodeOptions{}, domain.cost);
    std::string open_loop_text = "sm(";
    for (const auto& a : plan_run.executed_actions) open_loop_text += " " + a;
    open_loop_text += " )";
    const bt::Tree open_loop = parse(open_loop_text);
    std::printf("%s, drop probability %.2f per carry, %d episodes (seed %llu), until %s:\n", name, drop, episodes,
                static_cast<unsigned long long>(seed), until == sim::Until::Goal ? "goal" : "status");
    const auto wanted = [&](const char* row) {
      return ("," + rows + ",").find(std::string(",") + row + ",") != std::string::npos;
    };
    const planner::Analysis analysis(planner::Problem::from_grounded(grounded));
    const auto report = [&](const char* label, const bt::Tree& tree, const planner::Analysis* replan = nullptr) {
      if (verbose) std::printf("%s:\n", label);
      const Totals t = run(tree, world, domain, episodes, seed, verbose, replan);
      std::printf(
          "  %-16s %d/%d succeeded (%.0f%%), %d unrecoverable (named), %d numerical errors (%d crawls), %llu "
          "drops, %d episodes with a dropped brick at rest over %.2f m from where it was let go (farthest %.3f m; "
          "%d from where it landed, farthest %.3f m), "
          "slowest tick %llu realizations, %llu energy gains taken out, RTF %.1f per CPU s\n",
          label, t.successes, t.episodes, 100.0 * t.successes / t.episodes, t.unrecoverable, t.errors, t.crawls,
          static_cast<unsigned long long>(t.drops), t.far_drops, kFarDrop, t.farthest_drop, t.far_landings,
          t.farthest_from_landing, static_cast<unsigned long long>(t.slowest_tick),
          static_cast<unsigned long long>(t.slowed), t.sim_seconds / t.cpu_seconds);
      for (const auto& f : t.failures) std::printf("    %s\n", f.c_str());
    };
    if (wanted("planner")) report("planner's tree:", planned.tree);
    if (wanted("replan")) report("with --replan:", planned.tree, &analysis);
    if (thesis_tree && wanted("thesis")) report("thesis tree:", reactive);
    if (wanted("open")) {
      std::printf("  open loop: %s\n", open_loop_text.c_str());
      report("open loop:", open_loop);
    }
    return 0;
  }
  std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
  return 2;
}
