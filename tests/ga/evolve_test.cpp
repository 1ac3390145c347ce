#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numeric>
#include <set>

#include "btforge/bt/xml.hpp"
#include "btforge/ga/checkpoint.hpp"
#include "btforge/ga/evolve.hpp"
#include "btforge/ga/output.hpp"
#include "btforge/ga/random_genome.hpp"
#include "ga_fixture.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "run_compare.hpp"
#include "btforge/sim/symbolic_world.hpp"

namespace btforge::ga {
namespace {

using testing::temp_dir;
using testing::tower;

GaConfig small(std::uint64_t seed, int generations = 30) {
  GaConfig c;
  c.seed = seed;
  c.generations = generations;
  c.threads = 1;
  return c;
}

// Counts episodes (resets) across all worlds.
class CountingWorld : public sim::SymbolicWorld {
 public:
  CountingWorld(const model::Grounded& g, std::atomic<std::uint64_t>& resets) : SymbolicWorld(g), resets_(resets) {}
  void reset(std::uint64_t seed) override {
    ++resets_;
    SymbolicWorld::reset(seed);
  }

 private:
  std::atomic<std::uint64_t>& resets_;
};

TEST(Evolve, SeededNeverWorseThanThePlanner) {
  const Problem p = tower().problem();
  const double solution_cost = 0.1 * static_cast<double>(tower().solution().size());
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const EvolveResult r = evolve(p, small(seed));
    ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
    ASSERT_TRUE(r.planner_cost.has_value());
    EXPECT_DOUBLE_EQ(*r.planner_cost, solution_cost);
    EXPECT_LE(r.best_cost, *r.planner_cost) << "seed " << seed;
    EXPECT_EQ(r.generations, 30);
    EXPECT_EQ(r.history.size(), 30u);
    for (std::size_t g = 1; g < r.history.size(); ++g)
      EXPECT_LE(r.history[g].best, r.history[g - 1].best) << "elites keep the best in a deterministic world";
    EXPECT_EQ(r.best_genome, tower().text(r.best));
    EXPECT_EQ(r.best_stats.episodes, 1u);
  }
}

TEST(Evolve, SeededFromThePlannersTreeNeverReturnsWorse) {
  const planner::Result planned = planner::plan(planner::Problem::from_grounded(tower().grounded));
  ASSERT_EQ(planned.status, planner::Status::Solved) << planned.reason;
  for (double failure : {0.0, 0.1}) {
    Problem p = tower().problem(failure);
    p.planner_tree = planned.tree;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      GaConfig c = small(seed, 40);
      c.episodes = 3;
      const EvolveResult r = evolve(p, c);
      ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
      ASSERT_EQ(r.planner_genome, tower().text(planned.tree));
      EXPECT_LE(r.best_cost, *r.planner_cost) << "seed " << seed << " failure " << failure;
    }
  }
}

TEST(Evolve, ABoundedCacheGivesTheSameRunInADeterministicWorld) {
  // Evicted genomes met again are evaluated again, to the same cost: only the counters differ.
  GaConfig bounded = small(5, 80), unbounded = small(5, 80);
  bounded.cache_generations = 2;
  unbounded.cache_generations = 0;
  const EvolveResult a = evolve(tower().problem(), bounded), b = evolve(tower().problem(), unbounded);
  ASSERT_EQ(a.status, EvolveStatus::Finished) << a.message;
  EXPECT_EQ(a.best_genome, b.best_genome);
  EXPECT_EQ(a.best_cost, b.best_cost);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) EXPECT_EQ(a.history[g].best_genome, b.history[g].best_genome);
  EXPECT_GT(a.counters.evaluations, b.counters.evaluations);
}

TEST(Evolve, NoGenomeIsEvaluatedTwiceInADeterministicWorld) {
  std::atomic<std::uint64_t> resets{0};
  Problem p = tower().problem();
  p.make_world = [&]() -> std::unique_ptr<sim::EpisodeWorld> {
    return std::make_unique<CountingWorld>(tower().grounded, resets);
  };
  const std::string dir = temp_dir("cache");
  GaConfig c = small(3, 60);
  c.cache_generations = 0;  // no bound: every genome stays known
  const EvolveResult r = testing::evolve_in(dir, p, c);
  ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
  const auto checkpoint = load_checkpoint(dir);
  ASSERT_TRUE(checkpoint.state) << checkpoint.error;
  // Plus the final episode of the best and of the planner's tree (their costs as `run` prints them),
  // which are not the run's evaluations, under until status and again until goal.
  EXPECT_EQ(r.counters.episodes + 4, resets.load());
  EXPECT_EQ(r.counters.evaluations, r.counters.episodes);
  EXPECT_EQ(r.counters.evaluations, checkpoint.state->cache.size()) << "one evaluation per distinct genome";
  EXPECT_GT(r.counters.cache_hits, 0u) << "offspring that had been seen before";
  std::filesystem::remove_all(dir);
}

TEST(Evolve, DisturbedWorldAccumulatesEpisodesUpToTheCap) {
  const Problem p = tower().problem(0.2);
  GaConfig c = small(5, 25);
  c.episodes = 3;
  c.max_episodes = 9;
  const std::string dir = temp_dir("accumulate");
  const EvolveResult r = testing::evolve_in(dir, p, c);
  ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
  EXPECT_FALSE(r.deterministic);
  const auto checkpoint = load_checkpoint(dir);
  ASSERT_TRUE(checkpoint.state);
  std::uint64_t total = 0;
  bool some_accumulated = false;
  for (const auto& e : checkpoint.state->cache.to_json()) {
    const auto n = e["episodes"].get<std::uint64_t>();
    EXPECT_EQ(n % 3, 0u);
    EXPECT_LE(n, 9u);
    if (n > 3) some_accumulated = true;
    total += n;
  }
  EXPECT_TRUE(some_accumulated) << "survivors are re-evaluated";
  EXPECT_EQ(total, r.counters.episodes);
  EXPECT_GT(r.counters.evaluations, checkpoint.state->cache.size());
  EXPECT_LE(r.best_cost, *r.planner_cost);
  std::filesystem::remove_all(dir);
}

TEST(Evolve, ThreadCountDoesNotChangeTheResult) {
  for (double failure : {0.0, 0.25}) {
    const Problem p = tower().problem(failure);
    GaConfig c = small(11, 20);
    c.episodes = 4;
    c.from = Seeding::Mixed;
    GaConfig c2 = c;
    c2.threads = 2;
    const EvolveResult a = evolve(p, c);
    const EvolveResult b = evolve(p, c2);
    ASSERT_EQ(a.status, EvolveStatus::Finished) << a.message;
    testing::expect_same_run(a, b);
  }
}

TEST(Evolve, SameSeedSameRunOtherSeedOtherRun) {
  const Problem p = tower().problem();
  GaConfig c = small(8, 15);
  c.from = Seeding::Random;
  const EvolveResult a = evolve(p, c);
  const EvolveResult b = evolve(p, c);
  testing::expect_same_run(a, b);
  c.seed = 9;
  const EvolveResult d = evolve(p, c);
  // Two random starts that both stay at the same cost still differ in their trees.
  std::vector<std::string> bests_a, bests_d;
  for (const auto& g : a.history) bests_a.push_back(g.best_genome);
  for (const auto& g : d.history) bests_d.push_back(g.best_genome);
  EXPECT_NE(bests_a, bests_d);
}

TEST(Evolve, TheScratchOperatorsBuildTheTowerFromRandomTrees) {
  // Under the action contract the thesis's operators alone reach tower3's goal from random trees
  // in 0 of 10 runs at this budget (bench/RESULTS.md, "GA from scratch"); seed 1 with the
  // scratch operators reaches it.
  Problem p = tower().problem();
  p.planner_tree.reset();
  GaConfig c = scratch_operators({});
  c.from = Seeding::Random;
  c.set_population(100);
  c.generations = 200;
  c.threads = 1;
  c.seed = 1;
  const EvolveResult r = evolve(p, c);
  ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
  EXPECT_EQ(r.best_stats.goals_reached, r.best_stats.episodes) << r.best_genome;
}

TEST(Evolve, RandomSeedingNeedsNoPlanner) {
  Problem p = tower().problem();
  p.planner_tree.reset();
  GaConfig c = small(2, 40);
  c.from = Seeding::Random;
  const EvolveResult r = evolve(p, c);
  ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
  EXPECT_FALSE(r.planner_cost.has_value());
  EXPECT_EQ(r.best.structure_error(), "");
  // min_length (2) keeps the GA from collapsing to a single leaf, which deletes can reach.
  for (const auto& row : r.history) EXPECT_GE(tower().tree(row.best_genome).size(), 2u) << row.best_genome;
  EXPECT_LT(r.history.back().best, r.history.front().best + 1e-9);
  // The summary says why the planner's figures are null.
  const nlohmann::json j = summary_json(r);
  EXPECT_TRUE(j["planner_fitness"].is_null());
  ASSERT_TRUE(j.contains("planner_absent_reason") && j.at("planner_absent_reason").is_string()) << j.dump();
  EXPECT_NE(j.at("planner_absent_reason").get<std::string>().find("--from random"), std::string::npos);
  c.from = Seeding::Planner;
  const EvolveResult bad = evolve(p, c);
  EXPECT_EQ(bad.status, EvolveStatus::InvalidInput);
  EXPECT_NE(bad.message.find("planner"), std::string::npos);
}

TEST(Evolve, InvalidConfigurationIsReported) {
  GaConfig c = small(1);
  c.p_add = 0.9;
  c.p_delete = 0.9;
  const EvolveResult r = evolve(tower().problem(), c);
  EXPECT_EQ(r.status, EvolveStatus::InvalidInput);
  EXPECT_FALSE(r.message.empty());
}

TEST(Evolve, KeepBaselineKeepsThePlannersTreeInEveryGeneration) {
  const std::string dir = temp_dir("baseline");
  GaConfig c = small(4, 20);
  c.keep_baseline = true;
  c.elites = 0;  // so only keep_baseline can keep it
  c.crossovers = 6;
  c.mutations = 10;
  const std::string seed_genome = tower().text(tower().solution());
  int checked = 0;
  RunOptions options;
  options.out_dir = dir;
  options.progress = [&](const GenerationStats&) {
    const auto cp = load_checkpoint(dir);
    ASSERT_TRUE(cp.state);
    const auto& pop = cp.state->population;
    EXPECT_NE(std::find(pop.begin(), pop.end(), seed_genome), pop.end()) << "generation " << cp.state->generation;
    ++checked;
  };
  const EvolveResult r = evolve(tower().problem(), c, options);
  ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
  EXPECT_EQ(checked, 20);
  EXPECT_LE(r.best_cost, *r.planner_cost);
  std::filesystem::remove_all(dir);
}

TEST(Evolve, RandomStartWithKeepBaselineHoldsThePlannersTree) {
  GaConfig c = small(12, 15);
  c.from = Seeding::Random;
  c.keep_baseline = true;
  const EvolveResult r = evolve(tower().problem(), c);
  ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
  ASSERT_TRUE(r.planner_cost.has_value());
  EXPECT_LE(r.best_cost, *r.planner_cost);
  const nlohmann::json j = summary_json(r);
  ASSERT_TRUE(j.contains("planner_absent_reason"));
  EXPECT_TRUE(j.at("planner_absent_reason").is_null());
  Problem no_tree = tower().problem();
  no_tree.planner_tree.reset();
  EXPECT_EQ(evolve(no_tree, c).status, EvolveStatus::InvalidInput);
}

TEST(Evolve, ProgressAndOutputFiles) {
  const std::string dir = temp_dir("outputs");
  std::vector<int> seen;
  RunOptions options;
  options.out_dir = dir;
  options.progress = [&](const GenerationStats& g) { seen.push_back(g.generation); };
  const EvolveResult r = evolve(tower().problem(), small(6, 12), options);
  ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
  std::vector<int> generations(12);
  std::iota(generations.begin(), generations.end(), 0);
  EXPECT_EQ(seen, generations);

  const std::string csv = testing::slurp(dir + "/generations.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "generation,best,median,mean,evaluations,cache_hits,episodes,wall_seconds");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  EXPECT_EQ(csv, generations_csv(r.history));

  std::string genome = testing::slurp(dir + "/best.genome");
  EXPECT_EQ(genome, r.best_genome + "\n");

  const auto xml = bt::parse_btcpp_xml(testing::slurp(dir + "/best.xml"), tower().vocabulary());
  ASSERT_TRUE(xml.ok());
  EXPECT_EQ(xml.tree, r.best);

  const auto summary = nlohmann::json::parse(testing::slurp(dir + "/summary.json"));
  for (const char* key :
       {"best_cost", "planner_cost", "generations", "evaluations", "cache_hits", "episodes", "wall_seconds"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["best_cost"].get<double>(), r.best_cost);
  EXPECT_EQ(summary["planner_cost"].get<double>(), *r.planner_cost);
  EXPECT_EQ(summary["generations"].get<int>(), 12);
  EXPECT_EQ(summary["evaluations"].get<std::uint64_t>(), r.counters.evaluations);
  EXPECT_EQ(summary["status"], "finished");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace btforge::ga

namespace btforge::ga {
namespace {

TEST(Evolve, ADisturbedRunReEvaluatesTheBestAndThePlannersTreeOnHeldOutEpisodes) {
  GaConfig c = small(4, 6);
  c.episodes = 2;
  const EvolveResult one = evolve(testing::tower().problem(0.2), c);
  ASSERT_EQ(one.status, EvolveStatus::Finished) << one.message;
  ASSERT_TRUE(one.held_out_best && one.held_out_planner);
  EXPECT_EQ(one.held_out_best->episodes, kHeldOutEpisodes);
  EXPECT_EQ(one.held_out_planner->episodes, kHeldOutEpisodes);
  // The same draws for both: the planner's tree re-evaluated as the best is the same figure.
  if (one.best_genome == *one.planner_genome) {
    EXPECT_TRUE(*one.held_out_best == *one.held_out_planner);
  }
  c.threads = 2;
  const EvolveResult two = evolve(testing::tower().problem(0.2), c);
  EXPECT_TRUE(*one.held_out_best == *two.held_out_best);
  EXPECT_TRUE(*one.held_out_planner == *two.held_out_planner);
  // A clean run's episodes are all alike: one, with the cost `btforge run` prints (no GA terms).
  const EvolveResult clean = evolve(testing::tower().problem(), small(4, 3));
  ASSERT_TRUE(clean.held_out_best && clean.held_out_planner);
  EXPECT_EQ(clean.held_out_best->episodes, 1u);
  EXPECT_DOUBLE_EQ(clean.held_out_planner->mean(), 0.1 * static_cast<double>(testing::tower().solution().size()));
  EXPECT_EQ(clean.planner_nodes, testing::tower().solution().size());
}

CostStats figures(int episodes, int goals, int successes, double cost) {
  CostStats s;
  for (int k = 0; k < episodes; ++k)
    s.add({cost, k < successes ? sim::Outcome::Success : sim::Outcome::Failure, 10, k < goals, cost});
  return s;
}

// The held-out episodes are the caller's count (0: none), reported as they complete, and counted
// in the run's wall time.
TEST(Evolve, HeldOutEpisodesAreTheCallersCountReportedAsTheyRunAndInTheWallTime) {
  GaConfig c = small(4, 3);
  c.episodes = 2;
  RunOptions options;
  options.held_out_episodes = 23;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> steps;
  options.held_out_progress = [&](std::uint64_t done, std::uint64_t total) { steps.emplace_back(done, total); };
  const EvolveResult r = evolve(tower().problem(0.2), c, options);
  ASSERT_EQ(r.status, EvolveStatus::Finished) << r.message;
  ASSERT_TRUE(r.held_out_best && r.held_out_planner);
  EXPECT_EQ(r.held_out_best->episodes, 23u);
  EXPECT_EQ(r.held_out_planner->episodes, 23u);
  // Under until status (the fitness policy), then the same episodes until goal: 46 in all.
  ASSERT_TRUE(r.held_out_goal_best && r.held_out_goal_planner);
  EXPECT_EQ(r.held_out_goal_best->episodes, 23u);
  ASSERT_GT(steps.size(), 2u) << "a step before the first episode, one at the end, and some between";
  EXPECT_EQ(steps.front(), (std::pair<std::uint64_t, std::uint64_t>{0, 46}));
  EXPECT_EQ(steps.back(), (std::pair<std::uint64_t, std::uint64_t>{46, 46}));
  for (std::size_t i = 1; i < steps.size(); ++i) {
    EXPECT_GT(steps[i].first, steps[i - 1].first);
    EXPECT_EQ(steps[i].second, 46u);
  }
  EXPECT_GT(r.held_out_seconds, 0.0);
  EXPECT_GE(r.counters.wall_seconds, r.history.back().wall_seconds + r.held_out_seconds);
  // The same run without them: the same GA, no figures, no steps, no time.
  options.held_out_episodes = 0;
  steps.clear();
  const EvolveResult none = evolve(tower().problem(0.2), c, options);
  ASSERT_EQ(none.status, EvolveStatus::Finished) << none.message;
  EXPECT_EQ(none.best_genome, r.best_genome);
  EXPECT_FALSE(none.held_out_best || none.held_out_planner);
  EXPECT_TRUE(steps.empty());
  EXPECT_EQ(none.held_out_seconds, 0.0);
  EXPECT_EQ(none.held_out_winner(), nullptr);
  // A deterministic world runs one, whatever the count.
  options.held_out_episodes = 50;
  const EvolveResult clean = evolve(tower().problem(), small(4, 2), options);
  ASSERT_TRUE(clean.held_out_best);
  EXPECT_EQ(clean.held_out_best->episodes, 1u);
}

TEST(Evolve, TheHeldOutWinnerIsTheBestOnlyWhenItBeatsThePlannersTree) {
  EvolveResult r;
  EXPECT_EQ(r.held_out_winner(), nullptr);
  r.held_out_best = figures(10, 10, 10, 2.0);
  EXPECT_EQ(r.held_out_winner(), nullptr);  // no planner's tree to compare with
  r.held_out_planner = figures(10, 10, 10, 6.0);
  EXPECT_STREQ(r.held_out_winner(), "best");
  r.held_out_best = figures(10, 10, 10, 6.0);  // no cheaper: the planner's tree stays the one to use
  EXPECT_STREQ(r.held_out_winner(), "planner");
  r.held_out_best = figures(10, 8, 8, 1.0);  // cheaper, but it fails more often
  EXPECT_STREQ(r.held_out_winner(), "planner");
}

// The planner's tree is written beside the best, so the held-out winner is a file either way, and
// summary.json names it; a run without a planner's tree leaves no stale planner files.
TEST(Evolve, OutputsHoldThePlannersTreeAndNameTheHeldOutWinner) {
  const std::string dir = temp_dir("winner");
  EvolveResult r;
  r.status = EvolveStatus::Finished;
  Rng rng(3);
  r.best = random_genome(tower().genes(), {8, 0.5, 1000}, rng);
  r.best_genome = tower().text(r.best);
  r.planner_genome = tower().text(tower().solution());
  r.held_out_best = figures(10, 4, 4, 150.0);
  r.held_out_planner = figures(10, 10, 10, 6.4);
  ASSERT_EQ(write_outputs(dir, r, tower().vocabulary()), "");
  EXPECT_EQ(testing::slurp(dir + "/best.genome"), r.best_genome + "\n");
  EXPECT_EQ(testing::slurp(dir + "/planner.genome"), *r.planner_genome + "\n");
  const auto xml = bt::parse_btcpp_xml(testing::slurp(dir + "/planner.xml"), tower().vocabulary());
  ASSERT_TRUE(xml.ok());
  EXPECT_EQ(xml.tree, tower().solution());
  auto summary = nlohmann::json::parse(testing::slurp(dir + "/summary.json"));
  EXPECT_EQ(summary["held_out_winner"], "planner");
  EXPECT_EQ(summary["beats_planner"], false);
  r.held_out_best = figures(10, 10, 10, 2.0);
  ASSERT_EQ(write_outputs(dir, r, tower().vocabulary()), "");
  EXPECT_EQ(nlohmann::json::parse(testing::slurp(dir + "/summary.json"))["held_out_winner"], "best");
  r.planner_genome.reset();
  r.held_out_planner.reset();
  ASSERT_EQ(write_outputs(dir, r, tower().vocabulary()), "");
  EXPECT_FALSE(std::filesystem::exists(dir + "/planner.genome"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/planner.xml"));
  EXPECT_TRUE(nlohmann::json::parse(testing::slurp(dir + "/summary.json"))["held_out_winner"].is_null());
  std::filesystem::remove_all(dir);
}

TEST(Evolve, BetterThanThePlannerNeedsItsGoalAndSuccessRatesHeldOutAndALowerCost) {
  EvolveResult r;
  EXPECT_FALSE(r.beats_planner());
  r.held_out_best = figures(10, 10, 10, 2.0);
  EXPECT_FALSE(r.beats_planner());  // no planner's tree
  r.held_out_planner = figures(10, 10, 10, 6.0);
  EXPECT_TRUE(*r.beats_planner());
  r.held_out_best = figures(10, 10, 0, 2.0);  // reaches the goal, then fails: cheap, yet no win
  EXPECT_FALSE(*r.beats_planner());
  r.held_out_best = figures(10, 9, 10, 2.0);  // succeeds as often, reaches the goal less often
  EXPECT_FALSE(*r.beats_planner());
  r.held_out_best = figures(10, 10, 10, 6.0);  // the same figures: not better
  EXPECT_FALSE(*r.beats_planner());
}

}  // namespace
}  // namespace btforge::ga

namespace btforge::ga {
namespace {

TEST(Evolve, TheRobustObjectiveRanksTheGoalRateBeforeTheCost) {
  RunState s;
  CostStats cheap_but_fragile, dear_but_robust;
  cheap_but_fragile.add({5.0, sim::Outcome::Success, 10, true});
  cheap_but_fragile.add({85.0, sim::Outcome::Failure, 10, false});
  dear_but_robust.add({50.0, sim::Outcome::Success, 10, true});
  dear_but_robust.add({50.0, sim::Outcome::Success, 10, true});
  s.cache.restore("a", cheap_but_fragile);
  s.cache.restore("b", dear_but_robust);
  EXPECT_LT(s.fitness_of("a"), s.fitness_of("b"));  // by the mean cost: 45 against 50
  s.config.objective = Objective::Robust;
  EXPECT_LT(s.fitness_of("b"), s.fitness_of("a"));
  EXPECT_EQ(s.cost_of("b"), 50.0);  // what is reported stays the cost
}

TEST(Evolve, ARobustRunIsReproducibleAndReportsItsObjective) {
  GaConfig c = small(2, 5);
  c.episodes = 2;
  c.objective = Objective::Robust;
  const EvolveResult a = evolve(testing::tower().problem(0.2), c);
  c.threads = 2;
  const EvolveResult b = evolve(testing::tower().problem(0.2), c);
  ASSERT_EQ(a.status, EvolveStatus::Finished) << a.message;
  EXPECT_EQ(a.best_genome, b.best_genome);
  EXPECT_EQ(to_json(a.config).at("objective"), "robust");
  EXPECT_EQ(config_from_json(to_json(a.config)).objective, Objective::Robust);
}

}  // namespace
}  // namespace btforge::ga

namespace btforge::ga {
namespace {

// Records the seed of every episode it is reset for.
class SeedRecorder : public sim::SymbolicWorld {
 public:
  SeedRecorder(const model::Grounded& g, std::mutex& m, std::set<std::uint64_t>& seeds)
      : SymbolicWorld(g), m_(m), seeds_(seeds) {
    set_action_failure_probability(0.2);
  }
  void reset(std::uint64_t seed) override {
    {
      std::lock_guard<std::mutex> lock(m_);
      seeds_.insert(seed);
    }
    SymbolicWorld::reset(seed);
  }

 private:
  std::mutex& m_;
  std::set<std::uint64_t>& seeds_;
};

TEST(Evolve, EveryTreeOfAGenerationMeetsTheSameEpisodesAndTheNextGenerationFreshOnes) {
  std::mutex m;
  std::set<std::uint64_t> seeds;
  Problem p = testing::tower().problem(0.2);
  p.make_world = [&]() -> std::unique_ptr<sim::EpisodeWorld> {
    return std::make_unique<SeedRecorder>(testing::tower().grounded, m, seeds);
  };
  GaConfig c = small(3, 1);  // generation 0 only: 16 trees
  c.episodes = 2;
  ASSERT_EQ(evolve(p, c).status, EvolveStatus::Finished);
  // Two episode seeds for 16 trees in generation 0, and 200 held-out ones.
  EXPECT_EQ(seeds.size(), 2u + kHeldOutEpisodes);
  seeds.clear();
  c.generations = 2;
  ASSERT_EQ(evolve(p, c).status, EvolveStatus::Finished);
  EXPECT_EQ(seeds.size(), 4u + kHeldOutEpisodes);  // generation 1 drew two fresh ones
}

}  // namespace
}  // namespace btforge::ga
