// The thesis's experiment table as a benchmark: standard (P16), only mutation (P16, no
// crossover), P20 and P100, each from scratch (random trees over the domain's leaves, the
// scratch operators of ga::scratch_operators) and seeded (the planner's tree and its mutants, the
// thesis's operators), N seeds each, in the symbolic world; a smaller physics row; and the
// symbolic scratch winners re-run once in clean physics.
//
//   bench_ga_table [--domain domains/tower3.yaml] [--runs 10] [--generations 200]
//                  [--physics-runs 2 --physics-generations 10 --physics-population 16]
//                  [--physics-from scratch|seeded|both]
//                  [--transfer] [--out DIR]
//
// Prints Markdown (bench/RESULTS.md, "GA: the thesis's experiment table"). With --out, DIR gets
// curves.csv (mean best cost per generation of every row) and curves.gp, and, when gnuplot is on
// the PATH, curves.png (the merged cost-vs-generation plot).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <time.h>

#include <CLI/CLI.hpp>

#include "btforge/bt/genome.hpp"
#include "btforge/ga/config.hpp"
#include "btforge/ga/evolve.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/sim/physics/physics_world.hpp"

using namespace btforge;

namespace {

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Row {
  std::string name;
  int population = 16;
  bool only_mutation = false;
};

struct Outcome {
  std::string label;  // "standard, scratch"
  std::string world;
  int population = 0;
  int generations = 0;
  int seeds = 0;
  int solved = 0;
  double median_cost = 0.0;
  double median_evaluations = 0.0;
  double cpu_seconds = 0.0;
  std::vector<double> mean_best;  // per generation, over the seeds
  std::vector<bt::Tree> winners;  // best trees that reached the goal
};

ga::GaConfig config_of(const Row& row, bool scratch, int generations) {
  ga::GaConfig c;
  c.set_population(row.population);
  if (row.only_mutation) {
    c.mutations += c.crossovers;
    c.crossovers = 0;
  }
  c.generations = generations;
  c.threads = 1;
  c.from = scratch ? ga::Seeding::Random : ga::Seeding::Planner;
  return scratch ? ga::scratch_operators(c) : c;
}

Outcome run_row(const ga::Problem& problem, const Row& row, bool scratch, int generations, int seeds,
                const std::string& world) {
  Outcome o;
  o.label = row.name + ", " + (scratch ? "scratch" : "seeded");
  o.world = world;
  o.population = row.population;
  o.generations = generations;
  o.seeds = seeds;
  o.mean_best.assign(static_cast<std::size_t>(generations), 0.0);
  std::vector<double> costs, evaluations;
  const double c0 = cpu_now();
  for (int k = 1; k <= seeds; ++k) {
    ga::GaConfig c = config_of(row, scratch, generations);
    c.seed = static_cast<std::uint64_t>(k);
    const ga::EvolveResult r = ga::evolve(problem, c);
    if (r.status != ga::EvolveStatus::Finished) {
      std::cerr << o.label << " seed " << k << ": " << r.message << "\n";
      continue;
    }
    const bool goal = r.best_stats.episodes > 0 && r.best_stats.goals_reached == r.best_stats.episodes;
    // One line per run on stderr: a long physics row shows how far it got.
    std::fprintf(stderr, "%s %s seed %d: best cost %.2f, goal %s, %llu evaluations, CPU %.1f s: %s\n", world.c_str(),
                 o.label.c_str(), k, r.best_cost, goal ? "yes" : "no",
                 static_cast<unsigned long long>(r.counters.evaluations), cpu_now() - c0, r.best_genome.c_str());
    o.solved += goal;
    if (goal) o.winners.push_back(r.best);
    costs.push_back(r.best_cost);
    evaluations.push_back(static_cast<double>(r.counters.evaluations));
    for (std::size_t g = 0; g < o.mean_best.size() && g < r.history.size(); ++g)
      o.mean_best[g] += r.history[g].best / static_cast<double>(seeds);
  }
  o.cpu_seconds = cpu_now() - c0;
  o.median_cost = median_of(costs);
  o.median_evaluations = median_of(evaluations);
  return o;
}

std::string csv_quoted(const std::string& s) { return "\"" + s + "\""; }

void write_plot(const std::string& dir, const std::vector<Outcome>& rows) {
  std::filesystem::create_directories(dir);
  std::size_t longest = 0;
  for (const auto& r : rows) longest = std::max(longest, r.mean_best.size());
  {
    std::ofstream csv(dir + "/curves.csv");
    csv << "generation";
    // gnuplot splits a header at every separator, quoted or not: no commas in the titles.
    for (const auto& r : rows) {
      std::string title = r.world + ": " + r.label;
      std::replace(title.begin(), title.end(), ',', ' ');
      csv << "," << csv_quoted(title);
    }
    csv << "\n";
    for (std::size_t g = 0; g < longest; ++g) {
      csv << g;
      for (const auto& r : rows) {
        csv << ",";
        if (g < r.mean_best.size()) csv << r.mean_best[g];
      }
      csv << "\n";
    }
  }
  std::ofstream gp(dir + "/curves.gp");
  gp << "set datafile separator ','\nset terminal pngcairo size 1100,700\nset output '" << dir << "/curves.png'\n"
     << "set logscale y\nset xlabel 'generation'\nset ylabel 'best cost (mean over the seeds)'\n"
     << "set key outside right\nset title 'GA on the tower: best cost per generation'\n"
     << "plot for [i=2:" << rows.size() + 1 << "] '" << dir
     << "/curves.csv' using 1:i with lines lw 2 title columnhead(i)\n";
  gp.close();
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    const std::string cmd = "gnuplot " + dir + "/curves.gp";
    if (std::system(cmd.c_str()) != 0) std::cerr << "gnuplot failed on " << dir << "/curves.gp\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The thesis's GA experiment table on the tower"};
  std::string domain_path = std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml";
  std::string out_dir;
  int runs = 10, generations = 200;
  int physics_runs = 2, physics_generations = 10, physics_population = 16;
  bool transfer = false;
  std::string physics_from = "both";
  app.add_option("--domain", domain_path);
  app.add_option("--runs", runs, "seeds per symbolic row (1..N)");
  app.add_option("--generations", generations);
  app.add_option("--physics-runs", physics_runs, "seeds of the physics rows (0: none)");
  app.add_option("--physics-generations", physics_generations);
  app.add_option("--physics-population", physics_population);
  app.add_option("--physics-from", physics_from, "scratch, seeded or both: the physics rows to run")
      ->check(CLI::IsMember({"scratch", "seeded", "both"}));
  app.add_flag("--transfer", transfer, "run every symbolic scratch winner once in clean physics");
  app.add_option("--out", out_dir, "curves.csv, curves.gp and curves.png here");
  CLI11_PARSE(app, argc, argv);

  auto loaded = model::load_domain_file(domain_path);
  if (!loaded.domain) {
    for (const auto& d : loaded.diagnostics) std::cerr << d.str() << "\n";
    return 2;
  }
  const model::Domain domain = std::move(*loaded.domain);
  auto grounded_result = model::ground(domain);
  if (!grounded_result.grounded) return 2;
  const model::Grounded grounded = std::move(*grounded_result.grounded);
  const planner::Result planned = planner::plan(planner::Problem::from_grounded(grounded));
  if (planned.status != planner::Status::Solved) {
    std::cerr << "planner: " << planned.reason << "\n";
    return 3;
  }

  ga::Problem symbolic = ga::symbolic_problem(grounded, domain);
  symbolic.planner_tree = planned.tree;

  ga::Problem physics = symbolic;
  physics.make_world = [&grounded]() -> std::unique_ptr<sim::EpisodeWorld> {
    auto created = sim::physics::PhysicsWorld::create(grounded);
    if (!created.world) {
      for (const auto& d : created.diagnostics) std::cerr << d.str() << "\n";
      std::abort();
    }
    created.world->set_disturbances(model::Disturbances{});
    return std::move(created.world);
  };
  physics.world = ga::WorldChoice{"physics", model::Disturbances{}};

  const ga::GaConfig scratch = ga::scratch_operators({});
  std::printf(
      "# GA experiment table on %s: %zu conditions, %zu actions; symbolic rows %d seeds x %d generations, physics "
      "rows %d seeds x %d generations (P%d); 1 thread\n",
      domain.name.c_str(), grounded.vocabulary.conditions().size(), grounded.vocabulary.actions().size(), runs,
      generations, physics_runs, physics_generations, physics_population);
  std::printf(
      "scratch: random trees of %d genes, p_guarded %.2f, p_front %.2f, parsimony %.3f; seeded: the planner's tree "
      "(%zu nodes) and its mutants, the thesis's operators\n\n",
      scratch.start_length, scratch.p_guarded, scratch.p_front, scratch.parsimony, planned.tree.size());

  const std::vector<Row> rows = {
      {"standard (P16)", 16, false}, {"only mutation (P16)", 16, true}, {"P20", 20, false}, {"P100", 100, false}};
  std::vector<Outcome> outcomes;
  for (const Row& row : rows)
    for (bool from_scratch : {true, false})
      outcomes.push_back(run_row(symbolic, row, from_scratch, generations, runs, "symbolic"));
  if (physics_runs > 0) {
    const Row row{"P" + std::to_string(physics_population), physics_population, false};
    for (bool from_scratch : {true, false})
      if (physics_from == "both" || (physics_from == "scratch") == from_scratch)
        outcomes.push_back(run_row(physics, row, from_scratch, physics_generations, physics_runs, "physics"));
  }

  std::printf(
      "| world | row | from | P x generations | goal reached | median best cost | median evaluations | CPU s |\n"
      "|---|---|---|---:|---:|---:|---:|---:|\n");
  for (const Outcome& o : outcomes) {
    const auto comma = o.label.rfind(", ");
    std::printf("| %s | %s | %s | %d x %d | %d / %d | %.2f | %.0f | %.1f |\n", o.world.c_str(),
                o.label.substr(0, comma).c_str(), o.label.substr(comma + 2).c_str(), o.population, o.generations,
                o.solved, o.seeds, o.median_cost, o.median_evaluations, o.cpu_seconds);
  }

  if (transfer) {
    // The contract's promise: a tree judged in the symbolic world behaves the same in physics.
    std::printf("\nSymbolic scratch winners, each run once in clean physics (the GA's episode policy):\n\n");
    std::printf("| row | symbolic winners | reach the goal in physics |\n|---|---:|---:|\n");
    auto world = physics.make_world();
    ga::LocalEvaluator evaluator(physics.make_world,
                                 {physics.weights, scratch.max_ticks, scratch.until, nullptr, scratch.distance_weight},
                                 1, physics.distance);
    for (const Outcome& o : outcomes) {
      if (o.world != "symbolic" || o.label.find("scratch") == std::string::npos) continue;
      ga::EvaluationBatch batch;
      batch.run_seed = 1;
      for (const bt::Tree& t : o.winners) batch.tasks.push_back({bt::to_genome(t, grounded.vocabulary), t, 0, 1});
      int reached = 0;
      if (!batch.tasks.empty())
        for (const auto& samples : evaluator.evaluate(batch, {})) reached += samples.at(0).goal_reached;
      std::printf("| %s | %zu | %d |\n", o.label.c_str(), o.winners.size(), reached);
    }
  }

  if (!out_dir.empty()) write_plot(out_dir, outcomes);
  return 0;
}
