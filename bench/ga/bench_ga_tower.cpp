// The ICRA 2022 tower budget (population 16, 200 generations, 10 seeds, symbolic world): does
// the planner-seeded GA beat the planner's cost, how fast is a run, how often does the unseeded GA
// solve the tower, how many evaluations per second on 1 and 2 threads, and the cost curve.
//
//   bench_ga_tower [--domain domains/tower3.yaml] [--runs 10] [--generations 200] [--population 16]
//                  [--threads 1] [--seed-tree FILE] [--failure P --episodes K] [--out DIR]
//                  [--thesis-operators] [--p-guarded P --p-front P --parsimony W --crossovers N]
//
// Prints a Markdown report on stdout (bench/RESULTS.md, "GA", is made from it).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <time.h>

#include <CLI/CLI.hpp>

#include "btforge/bt/genome.hpp"
#include "btforge/ga/evaluation.hpp"
#include "btforge/ga/evolve.hpp"
#include "btforge/ga/mutation.hpp"
#include "btforge/ga/output.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/planner/pabt/pabt.hpp"

using namespace btforge;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Run {
  std::uint64_t seed = 0;
  ga::EvolveResult result;
  double cpu_seconds = 0.0;  // process CPU time: what the run costs when the machine is shared
};

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::vector<Run> runs_of(const ga::Problem& problem, ga::GaConfig config, int runs) {
  std::vector<Run> out;
  for (int k = 1; k <= runs; ++k) {
    config.seed = static_cast<std::uint64_t>(k);
    const double c0 = cpu_now();
    ga::EvolveResult r = ga::evolve(problem, config);
    if (r.status != ga::EvolveStatus::Finished) {
      std::cerr << "seed " << config.seed << ": " << r.message << "\n";
      std::exit(1);
    }
    out.push_back({config.seed, std::move(r), cpu_now() - c0});
  }
  return out;
}

void print_curve(const char* title, const std::vector<Run>& runs, int generations) {
  std::printf("\n%s: best cost per generation over %zu seeds (min / mean / max)\n\n", title, runs.size());
  std::printf("| generation | min | mean | max |\n|---:|---:|---:|---:|\n");
  for (int g : {0, 1, 2, 5, 10, 20, 50, 100, 150, generations - 1}) {
    if (g < 0 || g >= generations) continue;
    double lo = 1e300, hi = -1e300, sum = 0;
    for (const auto& r : runs) {
      const double b = r.result.history[bt::to_index(g)].best;
      lo = std::min(lo, b);
      hi = std::max(hi, b);
      sum += b;
    }
    std::printf("| %d | %.2f | %.2f | %.2f |\n", g, lo, sum / static_cast<double>(runs.size()), hi);
  }
}

// Mean cost and goal rate of a tree over `episodes` fresh episodes (seeds the GA never used): an
// estimate free of the selection bias of the GA's own few-episode means.
std::pair<double, double> validate(const ga::Problem& problem, const bt::Tree& tree, const bt::Vocabulary& vocabulary,
                                   std::uint64_t seed, std::uint32_t episodes, std::uint64_t max_ticks) {
  ga::EvaluationBatch batch;
  batch.run_seed = 1'000'000 + seed;
  batch.tasks.push_back({bt::to_genome(tree, vocabulary), tree, 0, episodes});
  ga::LocalEvaluator evaluator(
      problem.make_world, {problem.weights, max_ticks, sim::Until::Status, nullptr, ga::GaConfig{}.distance_weight}, 1,
      problem.distance);
  ga::CostStats stats;
  const auto samples = evaluator.evaluate(batch, {});
  for (const auto& sample : samples.at(0)) stats.add(sample);
  return {stats.mean(), stats.goal_rate()};
}

struct Rate {
  double per_wall_second = 0.0;
  double cpu_per_wall = 0.0;  // cores the evaluator actually got (machine shared with builds)
};

Rate evaluations_per_second(const ga::Problem& problem, const bt::Tree& seed, const bt::Vocabulary& vocabulary,
                            int threads, int genomes, std::uint64_t max_ticks) {
  // Mutants of the seed: trees of the size the seeded GA evaluates, most of them running long.
  ga::Rng rng(7);
  const ga::GeneSet genes = ga::GeneSet::from_vocabulary(vocabulary, {"s", "f"});
  ga::EvaluationBatch batch;
  batch.run_seed = 1;
  for (int k = 0; k < genomes; ++k) {
    const ga::Mutant m = ga::mutate(seed, genes, {}, rng);
    batch.tasks.push_back({bt::to_genome(m.tree, vocabulary), m.tree, 0, 1});
  }
  // With the GA's distance term, as evolve evaluates.
  ga::LocalEvaluator evaluator(
      problem.make_world, {problem.weights, max_ticks, sim::Until::Status, nullptr, ga::GaConfig{}.distance_weight},
      threads, problem.distance);
  evaluator.evaluate(batch, {});  // warm-up: worlds built, pages touched
  Rate best;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_now();
    evaluator.evaluate(batch, {});
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = static_cast<double>(genomes) / wall;
    if (rate > best.per_wall_second) best = {rate, (cpu_now() - c0) / wall};
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"GA scenario benchmark on the tower"};
  std::string domain_path = std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml";
  std::string seed_tree;
  std::string out_dir;
  int runs = 10, generations = 200, population = 16, threads = 1, episodes = 1, rate_genomes = 4000;
  double failure = 0.0;
  bool rate_only = false, scratch_only = false;
  double distance_weight = ga::GaConfig{}.distance_weight;
  int start_length = ga::GaConfig{}.start_length;
  double p_control = ga::GaConfig{}.p_control, p_add = ga::GaConfig{}.p_add, p_delete = ga::GaConfig{}.p_delete;
  std::string selection = "tournament";
  double p_guarded = ga::GaConfig{}.p_guarded, p_subtree = ga::GaConfig{}.p_subtree;
  bool same_kind = ga::GaConfig{}.switch_same_kind;
  double parsimony = ga::GaConfig{}.parsimony, p_front = ga::GaConfig{}.p_front;
  double p_observed = 0.0;
  double p_prune = ga::GaConfig{}.p_prune;
  bool prune_flattens = ga::GaConfig{}.prune_flattens;
  app.add_option("--domain", domain_path);
  app.add_option("--runs", runs);
  app.add_option("--generations", generations);
  app.add_option("--population", population);
  app.add_option("--threads", threads);
  app.add_option("--seed-tree", seed_tree, "genome file to seed from instead of the planner's tree");
  app.add_option("--failure", failure, "probability that an action fails (disturbed symbolic world)");
  app.add_option("--episodes", episodes, "episodes per evaluation (K)");
  app.add_option("--rate-genomes", rate_genomes);
  app.add_option("--out", out_dir, "write each run's generations.csv here");
  app.add_flag("--rate-only", rate_only, "only the evaluation throughput");
  app.add_flag("--scratch-only", scratch_only, "only the unseeded runs (and the throughput)");
  app.add_option("--distance-weight", distance_weight, "GaConfig::distance_weight (0: the thesis's cost alone)");
  app.add_option("--start-length", start_length, "genes of a random initial genome");
  app.add_option("--p-control", p_control, "GaConfig::p_control");
  app.add_option("--p-add", p_add, "GaConfig::p_add");
  app.add_option("--p-delete", p_delete, "GaConfig::p_delete");
  app.add_option("--selection", selection, "tournament or elitist");
  app.add_option("--p-guarded", p_guarded, "GaConfig::p_guarded");
  app.add_option("--p-subtree", p_subtree, "GaConfig::p_subtree");
  app.add_flag("--same-kind", same_kind, "GaConfig::switch_same_kind");
  app.add_option("--parsimony", parsimony, "GaConfig::parsimony");
  app.add_option("--p-front", p_front, "GaConfig::p_front");
  app.add_option("--p-observed", p_observed, "GaConfig::p_observed (unseeded runs)");
  app.add_option("--p-prune", p_prune, "GaConfig::p_prune (seeded and unseeded runs)");
  app.add_option("--prune-flattens", prune_flattens, "GaConfig::prune_flattens (1 or 0)");
  int crossovers = -1;
  bool thesis_operators = false;
  app.add_flag("--thesis-operators", thesis_operators,
               "unseeded runs with the thesis's operators alone (default: ga::scratch_operators)");
  app.add_option("--crossovers", crossovers,
                 "crossover offspring per generation (the rest of P after the elites mutates)");
  CLI11_PARSE(app, argc, argv);

  auto loaded = model::load_domain_file(domain_path);
  if (!loaded.domain) {
    for (const auto& d : loaded.diagnostics) std::cerr << d.str() << "\n";
    return 2;
  }
  model::Domain domain = std::move(*loaded.domain);
  domain.disturbances.action_failure_probability = failure;
  auto grounded_result = model::ground(domain);
  if (!grounded_result.grounded) return 2;
  model::Grounded grounded = std::move(*grounded_result.grounded);

  bt::Tree seed;
  std::string seed_source;
  if (!seed_tree.empty()) {
    auto parsed = bt::parse_genome(slurp(seed_tree), grounded.vocabulary);
    if (!parsed.ok()) {
      std::cerr << seed_tree << ": " << parsed.errors.front().message << "\n";
      return 2;
    }
    seed = parsed.tree;
    seed_source = seed_tree;
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    const planner::Result planned = planner::plan(planner::Problem::from_grounded(grounded));
    if (planned.status != planner::Status::Solved) {
      std::cerr << "planner: " << planned.reason << "\n";
      return 3;
    }
    seed = planned.tree;
    seed_source = "planner (" + std::to_string(planned.stats.nodes) + " nodes, " +
                  std::to_string(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()) + " s)";
  }

  ga::Problem problem = ga::symbolic_problem(grounded, domain);
  problem.planner_tree = seed;
  ga::GaConfig config;
  config.set_population(population);
  if (crossovers >= 0) {
    config.mutations += config.crossovers - crossovers;
    config.crossovers = crossovers;
  }
  config.generations = generations;
  config.threads = threads;
  config.episodes = episodes;
  config.distance_weight = distance_weight;
  config.start_length = start_length;
  config.p_control = p_control;
  config.p_add = p_add;
  config.p_delete = p_delete;
  config.p_guarded = p_guarded;
  config.p_subtree = p_subtree;
  config.switch_same_kind = same_kind;
  config.parsimony = parsimony;
  config.p_front = p_front;
  config.p_prune = p_prune;
  config.prune_flattens = prune_flattens;
  if (!ga::parse_selection(selection, config.selection)) {
    std::cerr << "--selection: tournament or elitist\n";
    return 2;
  }

  std::printf(
      "# GA on %s: population %d (%d elites, %d crossovers, %d mutations), %d generations, %d seeds, "
      "%d thread(s), action failure %.2f, K = %d\n",
      domain.name.c_str(), config.population(), config.elites, config.crossovers, config.mutations, generations, runs,
      threads, failure, problem.deterministic ? 1 : episodes);
  std::printf("seed tree: %s\n%s\n", seed_source.c_str(), bt::to_genome(seed, grounded.vocabulary).c_str());

  std::vector<Run> seeded;
  if (!rate_only && !scratch_only && runs > 0) {
    // Seeded.
    config.from = ga::Seeding::Planner;
    seeded = runs_of(problem, config, runs);
    int beat = 0;
    double slowest = 0, total = 0, cpu_total = 0;
    std::uint64_t evaluations = 0;
    std::printf(
        "\n## Seeded from the planner\n\n| seed | planner cost | best cost | beats planner | best nodes | "
        "wall s | CPU s | evaluations | cache hits | episodes "
        "|\n|---:|---:|---:|:---:|---:|---:|---:|---:|---:|---:|\n");
    for (const auto& r : seeded) {
      const auto& x = r.result;
      const bool b = x.best_cost < *x.planner_cost - 1e-9;
      beat += b;
      slowest = std::max(slowest, x.counters.wall_seconds);
      total += x.counters.wall_seconds;
      evaluations += x.counters.evaluations;
      cpu_total += r.cpu_seconds;
      std::printf(
          "| %llu | %.2f | %.2f | %s | %zu | %.3f | %.3f | %llu | %llu | %llu |\n",
          static_cast<unsigned long long>(r.seed), *x.planner_cost, x.best_cost, b ? "yes" : "no", x.best.size(),
          x.counters.wall_seconds, r.cpu_seconds, static_cast<unsigned long long>(x.counters.evaluations),
          static_cast<unsigned long long>(x.counters.cache_hits), static_cast<unsigned long long>(x.counters.episodes));
    }
    if (!problem.deterministic) {
      std::printf(
          "\nValidation over 500 fresh episodes (a disturbed world's GA means come from few episodes):\n\n"
          "| seed | planner cost | planner goal rate | best cost | best goal rate | beats planner |\n"
          "|---:|---:|---:|---:|---:|:---:|\n");
      int validated_beat = 0;
      for (const auto& r : seeded) {
        const auto [pc, pg] = validate(problem, seed, grounded.vocabulary, r.seed, 500, config.max_ticks);
        const auto [bc, bg] = validate(problem, r.result.best, grounded.vocabulary, r.seed, 500, config.max_ticks);
        validated_beat += bc < pc;
        std::printf("| %llu | %.2f | %.3f | %.2f | %.3f | %s |\n", static_cast<unsigned long long>(r.seed), pc, pg, bc,
                    bg, bc < pc ? "yes" : "no");
      }
      std::printf("\nvalidated: beats the planner in %d of %d seeds\n", validated_beat, runs);
    }
    std::printf(
        "\nbeats the planner in %d of %d seeds; wall per run: mean %.3f s, slowest %.3f s; CPU per run: mean "
        "%.3f s; %.0f evaluations per CPU second end to end\n",
        beat, runs, total / runs, slowest, cpu_total / runs, static_cast<double>(evaluations) / cpu_total);
    {
      // The same run as seed 1, with a checkpoint and the output files after every generation.
      const std::string dir = (std::filesystem::temp_directory_path() / "bench_ga_tower_out").string();
      std::filesystem::remove_all(dir);
      ga::GaConfig with_out = config;
      with_out.seed = 1;
      ga::RunOptions options;
      options.out_dir = dir;
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = cpu_now();
      const ga::EvolveResult r = ga::evolve(problem, with_out, options);
      const double cpu = cpu_now() - c0;
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf(
          "seed 1 with --out (checkpoint + journal every generation, %zu cache entries, journal %.0f kB): "
          "wall %.3f s, CPU %.3f s, same best cost: %s\n",
          static_cast<std::size_t>(r.counters.evaluations),
          static_cast<double>(std::filesystem::file_size(dir + "/run.journal")) / 1024.0, wall, cpu,
          r.best_cost == seeded.front().result.best_cost ? "yes" : "NO");
      std::filesystem::remove_all(dir);
    }
    const auto& best_run = *std::min_element(seeded.begin(), seeded.end(), [](const Run& a, const Run& b) {
      return a.result.best_cost < b.result.best_cost;
    });
    std::printf("cheapest tree (seed %llu, cost %.2f): %s\n", static_cast<unsigned long long>(best_run.seed),
                best_run.result.best_cost, best_run.result.best_genome.c_str());
  }
  if (!rate_only && runs > 0) {
    // Unseeded: with the scratch operators (ga::scratch_operators), unless told otherwise.
    ga::GaConfig from_scratch = thesis_operators ? config : ga::scratch_operators(config);
    if (app.count("--p-guarded")) from_scratch.p_guarded = p_guarded;
    if (app.count("--p-front")) from_scratch.p_front = p_front;
    if (app.count("--p-observed")) from_scratch.p_observed = p_observed;
    if (app.count("--parsimony")) from_scratch.parsimony = parsimony;
    if (app.count("--p-prune")) from_scratch.p_prune = p_prune;
    from_scratch.from = ga::Seeding::Random;
    std::printf("\nunseeded operators: p_guarded %.2f, p_front %.2f, p_subtree %.2f, parsimony %.3f%s\n",
                from_scratch.p_guarded, from_scratch.p_front, from_scratch.p_subtree, from_scratch.parsimony,
                from_scratch.switch_same_kind ? ", same-kind switch" : "");
    const auto unseeded = runs_of(problem, from_scratch, runs);
    int solved = 0;
    double u_total = 0;
    std::printf(
        "\n## Unseeded (random initial population)\n\n| seed | best cost | goal reached | best nodes | wall s | "
        "evaluations |\n|---:|---:|:---:|---:|---:|---:|\n");
    for (const auto& r : unseeded) {
      const auto& x = r.result;
      const bool ok = x.best_stats.episodes > 0 && x.best_stats.goals_reached == x.best_stats.episodes;
      solved += ok;
      u_total += x.counters.wall_seconds;
      std::printf("| %llu | %.2f | %s | %zu | %.3f | %llu |\n", static_cast<unsigned long long>(r.seed), x.best_cost,
                  ok ? "yes" : "no", x.best.size(), x.counters.wall_seconds,
                  static_cast<unsigned long long>(x.counters.evaluations));
    }
    std::printf("\nunseeded GA reaches the goal in %d of %d seeds; wall per run: mean %.3f s\n", solved, runs,
                u_total / runs);
    for (const auto& r : unseeded)
      std::printf("seed %llu best: %s\n", static_cast<unsigned long long>(r.seed), r.result.best_genome.c_str());

    if (!seeded.empty()) print_curve("Seeded", seeded, generations);
    print_curve("Unseeded", unseeded, generations);

    if (!out_dir.empty()) {
      std::filesystem::create_directories(out_dir);
      for (const auto& r : seeded)
        ga::write_generations_csv(out_dir + "/seeded_" + std::to_string(r.seed) + ".csv", r.result.history);
      for (const auto& r : unseeded)
        ga::write_generations_csv(out_dir + "/unseeded_" + std::to_string(r.seed) + ".csv", r.result.history);
    }
  }

  std::printf("\n## Evaluation throughput (%d mutants of the seed tree, 1 episode each, best of 5)\n\n", rate_genomes);
  std::printf("| threads | evaluations/s | CPU s per wall s | evaluations per CPU s |\n|---:|---:|---:|---:|\n");
  for (int t : {1, 2}) {
    const Rate r = evaluations_per_second(problem, seed, grounded.vocabulary, t, rate_genomes, config.max_ticks);
    std::printf("| %d | %.0f | %.2f | %.0f |\n", t, r.per_wall_second, r.cpu_per_wall,
                r.per_wall_second / r.cpu_per_wall);
  }

  return 0;
}
