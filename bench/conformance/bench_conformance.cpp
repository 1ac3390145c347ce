// The conformance benchmark: does a tree do in the symbolic world what it does in the physics
// world? (docs/ARCHITECTURE.md, "The action contract, as the worlds implement it".)
//   bench_conformance calibrate [--domain D]...
//       runs the planner's plan action by action in physics (no disturbances) and prints, per
//       action, the ticks until each add and delete literal of the action holds its new value
//       and until the skill returns Success, beside the symbolic world's timing of that action
//       (sim::default_timings: effects/success); then per skill the ranges, and by how many ticks
//       the symbolic world is off (symbolic minus physics).
//   bench_conformance agree [--domain D]... [--trees N] [--seed S] [--max-ticks T]
//                           [--until goal|status] [--timing calibrated|unit] [--verbose]
//       N trees per scene (the planner's; mutants of it, 1-4 GA mutations; random genomes; trees
//       a short symbolic GA run evolved, from the planner's tree and from random starts; random
//       trees with Parallel and memory nodes), each run once in the symbolic world and once in
//       the physics world without disturbances, through sim::run_episode. Reports agreement on
//       "the goal holds at the end" over all trees and over those that reach it in either world,
//       and lists every disagreement. --timing unit gives every action the one tick of before (in
//       the episodes and in the GA that evolves the trees).
// An episode whose tree acts no more (a tick in which no action started, ran or was halted, twice
// in a row, with nothing running and the scene at rest: every later tick is the same) ends there
// as "stuck" (sim::EpisodeWorld::dead_end), so dead random trees cost nothing; that cannot change
// whether the goal holds at the end.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "btforge/bt/genome.hpp"
#include "btforge/ga/config.hpp"
#include "btforge/ga/evolve.hpp"
#include "btforge/ga/genes.hpp"
#include "btforge/ga/mutation.hpp"
#include "btforge/ga/random_genome.hpp"
#include "btforge/ga/rng.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/planner/solve.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/physics/physics_world.hpp"
#include "btforge/sim/symbolic_world.hpp"

using namespace btforge;

namespace {

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Passes everything through; ends the episode once the tree can no longer change anything.
class StuckEnds final : public sim::EpisodeWorld {
 public:
  explicit StuckEnds(sim::EpisodeWorld& inner) : w_(inner) {}
  void reset(std::uint64_t seed) override {
    w_.reset(seed);
    running_.clear();
    acted_ = false;
    idle_ = 0;
  }
  std::string fault() const override { return w_.fault(); }
  std::string dead_end() const override {
    std::string d = w_.dead_end();
    if (d.empty() && idle_ >= 2) d = "stuck (the tree acts no more)";
    return d;
  }
  void report(sim::EpisodeResult& r) const override { w_.report(r); }
  bool at_rest() const override { return w_.at_rest(); }
  bool evaluate(bt::LeafId c) override { return w_.evaluate(c); }
  bt::Status start(bt::LeafId a) override {
    const bt::Status s = w_.start(a);
    if (s != bt::Status::Failure) acted_ = true;
    if (s == bt::Status::Running) running_.insert(a);
    return s;
  }
  bt::Status resume(bt::LeafId a) override {
    acted_ = true;
    const bt::Status s = w_.resume(a);
    if (s != bt::Status::Running) running_.erase(a);
    return s;
  }
  void halt(bt::LeafId a) override {
    acted_ = true;
    running_.erase(a);
    w_.halt(a);
  }
  void advance() override {
    w_.advance();
    idle_ = !acted_ && running_.empty() && w_.at_rest() ? idle_ + 1 : 0;
    acted_ = false;
  }

 private:
  sim::EpisodeWorld& w_;
  std::set<bt::LeafId> running_;
  bool acted_ = false;
  int idle_ = 0;
};

struct Scene {
  std::string path;
  model::Domain domain;
  model::Grounded grounded;
  std::unique_ptr<sim::physics::PhysicsWorld> physics;
  bt::Tree planner_tree;
};

bool load(Scene& s) {
  auto loaded = model::load_domain_file(s.path);
  if (!loaded.domain) {
    for (const auto& d : loaded.diagnostics) std::fprintf(stderr, "%s\n", d.str().c_str());
    return false;
  }
  s.domain = std::move(*loaded.domain);
  auto g = model::ground(s.domain);
  if (!g.grounded) return false;
  s.grounded = std::move(*g.grounded);
  auto created = sim::physics::PhysicsWorld::create(s.grounded);
  if (!created.world) {
    for (const auto& d : created.diagnostics) std::fprintf(stderr, "%s\n", d.str().c_str());
    return false;
  }
  s.physics = std::move(created.world);
  s.physics->set_disturbances(model::Disturbances{});
  const planner::Result planned = planner::solve(planner::Problem::from_grounded(s.grounded));
  if (planned.status != planner::Status::Solved) {
    std::fprintf(stderr, "%s: no plan: %s\n", s.path.c_str(), planned.reason.c_str());
    return false;
  }
  s.planner_tree = planned.tree;
  return true;
}

std::string skill_of(const Scene& s, model::ActionId a) {
  return s.domain.action(s.grounded.action(a).template_index).name;
}

// ---- calibrate ----
int calibrate(std::vector<Scene>& scenes) {
  for (Scene& s : scenes) {
    sim::SymbolicWorld symbolic(s.grounded);
    const sim::EpisodeResult plan = sim::run_episode(s.planner_tree, symbolic, sim::EpisodeOptions{}, s.domain.cost);
    auto& w = *s.physics;
    w.reset(0);
    std::printf("%s: the planner's plan, action by action in physics (ticks counted from the start's advance)\n",
                s.domain.name.c_str());
    std::printf("  %-22s %9s %9s %9s %9s  %s\n", "action", "deletes", "adds", "success", "symbolic",
                "per literal (tick it flips)");
    std::map<std::string, std::vector<int>> del_ticks, add_ticks, success_ticks, effects_off, success_off;
    for (const std::string& name : plan.executed_actions) {
      const auto node = s.grounded.vocabulary.find(name);
      const model::ActionId a = node->leaf;
      const model::GroundAction& ga = s.grounded.action(a);
      std::map<model::LiteralId, int> add_at, del_at;
      bt::Status st = w.start(a);
      int k = 0;
      while (st == bt::Status::Running && k < 400) {
        w.advance();
        ++k;
        for (model::LiteralId l : ga.add)
          if (!add_at.count(l) && w.evaluate(l)) add_at[l] = k;
        for (model::LiteralId l : ga.del)
          if (!del_at.count(l) && !w.evaluate(l)) del_at[l] = k;
        st = w.resume(a);
      }
      if (st != bt::Status::Success) {
        std::printf("  %s did not succeed: %s\n", name.c_str(), w.last_failure().c_str());
        break;
      }
      int last_del = 0, last_add = 0;
      std::string detail;
      for (model::LiteralId l : ga.del) {
        const int t = del_at.count(l) ? del_at[l] : -1;
        last_del = std::max(last_del, t);
        detail += " -" + s.grounded.literal_name(l) + "@" + std::to_string(t);
      }
      for (model::LiteralId l : ga.add) {
        const int t = add_at.count(l) ? add_at[l] : -1;
        last_add = std::max(last_add, t);
        detail += " +" + s.grounded.literal_name(l) + "@" + std::to_string(t);
      }
      // The symbolic world's timing of this action (sim::default_timings), effects / success.
      const model::ActionTiming sym = symbolic.timing(a);
      const std::string sym_text = std::to_string(sym.effects) + "/" + std::to_string(sym.duration);
      std::printf("  %-22s %9d %9d %9d %9s %s\n", name.c_str(), last_del, last_add, k, sym_text.c_str(),
                  detail.c_str());
      const std::string skill = skill_of(s, a);
      del_ticks[skill].push_back(last_del);
      add_ticks[skill].push_back(last_add);
      success_ticks[skill].push_back(k);
      effects_off[skill].push_back(sym.effects - std::max(last_del, last_add));
      success_off[skill].push_back(sym.duration - k);
    }
    const auto range = [](std::vector<int> v) {
      std::sort(v.begin(), v.end());
      char buf[64];
      std::snprintf(buf, sizeof buf, "%d-%d (median %d)", v.front(), v.back(), v[v.size() / 2]);
      return std::string(buf);
    };
    for (const auto& [skill, v] : success_ticks)
      std::printf("  %-6s x%-2zu  deletes by tick %s, adds by tick %s, success at tick %s\n", skill.c_str(), v.size(),
                  range(del_ticks[skill]).c_str(), range(add_ticks[skill]).c_str(), range(v).c_str());
    // Symbolic minus physics, per action of the plan: 0 is the same tick.
    for (const auto& [skill, v] : effects_off)
      std::printf("  %-6s symbolic - physics: effects %s, success %s\n", skill.c_str(), range(v).c_str(),
                  range(success_off[skill]).c_str());
  }
  return 0;
}

// ---- agree ----
struct Tree {
  std::string group;
  bt::Tree tree;
};

std::vector<Tree> make_trees(const Scene& s, int n, std::uint64_t seed, bool unit_timing) {
  std::vector<Tree> out;
  std::set<std::string> seen;
  const auto add = [&](const std::string& group, const bt::Tree& t) {
    if (static_cast<int>(out.size()) >= n || t.empty()) return;
    if (!seen.insert(bt::to_genome(t, s.grounded.vocabulary)).second) return;
    out.push_back({group, t});
  };
  add("planner", s.planner_tree);
  const ga::GeneSet genes = ga::GeneSet::from_vocabulary(s.grounded.vocabulary, {"s", "f"});
  const ga::GeneSet all_genes = ga::GeneSet::from_vocabulary(s.grounded.vocabulary, {"s", "f", "p", "sm", "fm"});
  ga::Rng rng(seed);
  // Evolved: symbolic GA runs of the default 200 generations (the GA's own world and timings),
  // from the planner's tree and from random starts; every generation's best, so the later,
  // smaller trees the cost favours are among them.
  const int evolved_share = n / 5;
  for (int run = 0; static_cast<int>(out.size()) < 1 + evolved_share && run < 24; ++run) {
    ga::Problem problem = ga::symbolic_problem(s.grounded, s.domain);
    if (unit_timing)  // as the GA evolved before the calibrated timings
      problem.make_world = [&s]() -> std::unique_ptr<sim::EpisodeWorld> {
        auto w = std::make_unique<sim::SymbolicWorld>(s.grounded);
        w->set_timings(std::vector<model::ActionTiming>(s.grounded.actions.size()));
        return w;
      };
    problem.planner_tree = s.planner_tree;
    ga::GaConfig config;
    config.generations = 200;
    config.threads = 1;
    config.seed = seed + 101 * static_cast<std::uint64_t>(run);
    config.from = run % 2 == 0 ? ga::Seeding::Planner : ga::Seeding::Random;
    config.start_length = 8;
    const ga::EvolveResult r = ga::evolve(problem, config);
    const std::string group = run % 2 == 0 ? "evolved-from-planner" : "evolved-from-random";
    for (const auto& h : r.history) {
      auto p = bt::parse_genome(h.best_genome, s.grounded.vocabulary);
      if (p.ok()) add(group, p.tree);
    }
  }
  // Mutants of the planner's tree.
  const int mutant_end = static_cast<int>(out.size()) + (n - static_cast<int>(out.size())) / 2;
  for (int i = 0; static_cast<int>(out.size()) < mutant_end && i < 20 * n; ++i) {
    bt::Tree t = s.planner_tree;
    const int k = 1 + static_cast<int>(rng.below(4));
    for (int j = 0; j < k; ++j) {
      ga::Mutant m = ga::mutate(t, genes, ga::MutationSettings{}, rng);
      if (m.ok) t = std::move(m.tree);
    }
    add("mutant", t);
  }
  // Random genomes; one in five with Parallel and memory nodes.
  for (int i = 0; static_cast<int>(out.size()) < n && i < 50 * n; ++i) {
    ga::RandomGenomeSettings rs;
    rs.length = 4 + static_cast<int>(rng.below(21));
    const bool exotic = i % 5 == 4;
    add(exotic ? "random-p-sm-fm" : "random", ga::random_genome(exotic ? all_genes : genes, rs, rng));
  }
  return out;
}

bool goal_holds(const sim::EpisodeResult& r) { return r.unmet_goals.empty() && r.outcome != sim::Outcome::Error; }

std::string describe(const sim::EpisodeResult& r) {
  std::string d = std::string(sim::to_string(r.outcome)) + " after " + std::to_string(r.ticks) + " ticks";
  if (!r.reason.empty()) d += ": " + r.reason;
  if (!r.unmet_goals.empty()) {
    d += " {unmet:";
    for (const auto& g : r.unmet_goals) d += " " + g;
    d += "}";
  }
  return d;
}

struct Counts {
  int trees = 0, sym = 0, phys = 0, both = 0, either = 0, agree = 0;
  void add(bool s, bool p) {
    ++trees;
    sym += s;
    phys += p;
    both += s && p;
    either += s || p;
    agree += s == p;
  }
};

int agree(std::vector<Scene>& scenes, int n, std::uint64_t seed, std::uint64_t max_ticks, sim::Until until,
          bool unit_timing, bool verbose) {
  int worst = 0;
  for (Scene& s : scenes) {
    const std::vector<Tree> trees = make_trees(s, n, seed, unit_timing);
    sim::SymbolicWorld symbolic(s.grounded);
    if (unit_timing) symbolic.set_timings(std::vector<model::ActionTiming>(s.grounded.actions.size()));
    StuckEnds sym_world(symbolic), phys_world(*s.physics);
    sim::EpisodeOptions options;
    options.max_ticks = max_ticks;
    options.until = until;
    std::map<std::string, Counts> by_group;
    Counts total;
    std::vector<std::string> disagreements;
    double sym_cpu = 0.0, phys_cpu = 0.0;
    std::pair<std::uint64_t, std::uint64_t> planner_ticks{0, 0};  // its episode's ticks: symbolic, physics
    for (const Tree& t : trees) {
      double c = cpu_seconds();
      const sim::EpisodeResult rs = sim::run_episode(t.tree, sym_world, options, s.domain.cost);
      sym_cpu += cpu_seconds() - c;
      c = cpu_seconds();
      const sim::EpisodeResult rp = sim::run_episode(t.tree, phys_world, options, s.domain.cost);
      phys_cpu += cpu_seconds() - c;
      if (t.group == "planner") planner_ticks = {rs.ticks, rp.ticks};
      const bool gs = goal_holds(rs), gp = goal_holds(rp);
      total.add(gs, gp);
      by_group[t.group].add(gs, gp);
      const std::string genome = bt::to_genome(t.tree, s.grounded.vocabulary);
      if (gs != gp)
        disagreements.push_back("[" + t.group + "] " + genome + "\n      symbolic: " + describe(rs) +
                                "\n      physics:  " + describe(rp));
      if (verbose)
        std::printf("  %s %s sym=%d phys=%d | %s | %s\n", t.group.c_str(), genome.c_str(), gs, gp, describe(rs).c_str(),
                    describe(rp).c_str());
    }
    std::printf(
        "%s, until %s, max %llu ticks, %s symbolic timings: %d trees; goal at the end: "
        "symbolic %d, physics %d, both %d\n",
        s.domain.name.c_str(), until == sim::Until::Goal ? "goal" : "status",
        static_cast<unsigned long long>(max_ticks), unit_timing ? "unit" : "calibrated", total.trees, total.sym,
        total.phys, total.both);
    std::printf("  agreement: %d/%d = %.1f%% of all trees; %d/%d = %.1f%% of the trees reaching the goal in either\n",
                total.agree, total.trees, 100.0 * total.agree / total.trees, total.agree - (total.trees - total.either),
                total.either,
                total.either ? 100.0 * (total.agree - (total.trees - total.either)) / total.either : 100.0);
    for (const auto& [g, c] : by_group)
      std::printf("    %-22s %4d trees: symbolic %4d, physics %4d, both %4d, agree %4d\n", g.c_str(), c.trees, c.sym,
                  c.phys, c.both, c.agree);
    std::printf("  the planner's tree: %llu ticks symbolic, %llu in physics\n",
                static_cast<unsigned long long>(planner_ticks.first),
                static_cast<unsigned long long>(planner_ticks.second));
    std::printf("  CPU: symbolic %.2f s (%.0f episodes per CPU s), physics %.1f s\n", sym_cpu,
                total.trees / std::max(sym_cpu, 1e-9), phys_cpu);
    std::printf("  %zu disagreements:\n", disagreements.size());
    for (const auto& d : disagreements) std::printf("    %s\n", d.c_str());
    worst = std::max(worst, static_cast<int>(disagreements.size()));
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The symbolic world against the physics world, tree by tree (bench/RESULTS.md, \"Conformance\")"};
  app.require_subcommand(1);
  std::vector<std::string> paths;
  int trees = 500;
  std::uint64_t seed = 1, max_ticks = 1000;
  std::string until_name = "goal", timing = "calibrated";
  bool verbose = false;
  CLI::App* calibrate_cmd = app.add_subcommand("calibrate", "skill ticks to effects and to Success in physics");
  CLI::App* agree_cmd = app.add_subcommand("agree", "goal reached or not, in both worlds, for many trees");
  for (CLI::App* c : {calibrate_cmd, agree_cmd})
    c->add_option("--domain", paths, "scene files (default: tower3, tower5, towers2x3)")->check(CLI::ExistingFile);
  agree_cmd->add_option("--trees", trees, "distinct trees per scene")->check(CLI::Range(1, 1'000'000));
  agree_cmd->add_option("--seed", seed, "seed of the GA runs, mutants and random trees");
  agree_cmd->add_option("--max-ticks", max_ticks, "tick limit of an episode")->check(CLI::Range(1, 10'000'000));
  agree_cmd->add_option("--until", until_name, "episode policy")->check(CLI::IsMember({"goal", "status"}));
  agree_cmd->add_option("--timing", timing, "symbolic action timings: calibrated, or unit (one tick, the rule before)")
      ->check(CLI::IsMember({"calibrated", "unit"}));
  agree_cmd->add_flag("--verbose", verbose, "print every tree");
  CLI11_PARSE(app, argc, argv);
  const sim::Until until = until_name == "status" ? sim::Until::Status : sim::Until::Goal;
  const bool unit = timing == "unit";
  if (paths.empty())
    for (const char* d : {"tower3", "tower5", "towers2x3"})
      paths.push_back(std::string(BTFORGE_SOURCE_DIR) + "/domains/" + d + ".yaml");
  std::vector<Scene> scenes(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    scenes[i].path = paths[i];
    if (!load(scenes[i])) return 2;
  }
  if (calibrate_cmd->parsed()) return calibrate(scenes);
  return agree(scenes, trees, seed, max_ticks, until, unit, verbose);
}
