#include "btforge/sim/episode_batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <set>

#include "btforge/sim/seed.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "tests/sim/sim_fixture.hpp"

namespace btforge {
namespace {

using testing::tower;

constexpr std::size_t kEpisodes = 60;

const bt::Tree& solution() {
  static const bt::Tree tree =
      tower().tree(testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
  return tree;
}

// Random action failures make the episodes differ, so a wrong seed or order shows.
sim::WorldFactory flaky_worlds() {
  return [] {
    auto world = std::make_unique<sim::SymbolicWorld>(tower().grounded);
    world->set_action_failure_probability(0.3);
    return world;
  };
}

sim::BatchSettings settings(std::size_t episodes = kEpisodes) {
  sim::BatchSettings batch;
  batch.seed = 11;
  batch.episodes = episodes;
  batch.episode.max_ticks = 125;  // some episodes time out (103 ticks without a failure)
  batch.episode.until = sim::Until::Status;
  batch.episode.weights = tower().domain.cost;
  return batch;
}

sim::BatchResult run(int threads, const sim::BatchSettings& batch = settings(), const sim::BatchCallbacks& c = {}) {
  sim::EpisodePool pool(flaky_worlds(), threads);
  return sim::run_batch(solution(), pool, batch, c);
}

void expect_same_episodes(const std::vector<sim::EpisodeResult>& a, const std::vector<sim::EpisodeResult>& b,
                          std::size_t count) {
  ASSERT_GE(a.size(), count);
  ASSERT_GE(b.size(), count);
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_EQ(a[i].outcome, b[i].outcome) << i;
    EXPECT_EQ(a[i].ticks, b[i].ticks) << i;
    EXPECT_EQ(a[i].cost, b[i].cost) << i;
    EXPECT_EQ(a[i].executed_actions, b[i].executed_actions) << i;
    EXPECT_EQ(a[i].reason, b[i].reason) << i;
  }
}

void expect_same_summary(const sim::EpisodeSummary& a, const sim::EpisodeSummary& b) {
  EXPECT_EQ(a.episodes, b.episodes);
  EXPECT_EQ(a.successes, b.successes);
  EXPECT_EQ(a.goals_reached, b.goals_reached);
  EXPECT_EQ(a.ticks, b.ticks);  // exact: added in episode order
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.sim_seconds, b.sim_seconds);
}

TEST(EpisodeBatch, EpisodeIIsTheEpisodeSeededFromTheRunSeedAndI) {
  const sim::BatchResult batch = run(1);
  ASSERT_EQ(batch.results.size(), kEpisodes);
  std::vector<sim::EpisodeResult> alone;
  sim::EpisodeSummary summary;
  auto world = flaky_worlds()();
  for (std::size_t i = 0; i < kEpisodes; ++i) {
    alone.push_back(settings().episode.run(solution(), *world, settings().episode.options(sim::episode_seed(11, i))));
    summary.add(alone.back());
  }
  expect_same_episodes(batch.results, alone, kEpisodes);
  expect_same_summary(batch.summary, summary);
  EXPECT_EQ(batch.summary.requested, kEpisodes);
  EXPECT_FALSE(batch.summary.interrupted);
  // The failures make a mixed batch: a test that every episode passes alike would prove nothing.
  EXPECT_GT(batch.summary.successes, 0u);
  EXPECT_LT(batch.summary.successes, kEpisodes);
}

TEST(EpisodeBatch, TheSameForAnyThreadCount) {
  const sim::BatchResult one = run(1);
  for (int threads : {2, 3, 0}) {
    const sim::BatchResult many = run(threads);
    expect_same_episodes(one.results, many.results, kEpisodes);
    expect_same_summary(one.summary, many.summary);
  }
}

TEST(EpisodeBatch, ResultsArriveInEpisodeOrderWithTheirSeeds) {
  std::vector<std::size_t> order;
  std::vector<std::uint64_t> seeds;
  sim::BatchCallbacks c;
  c.on_result = [&](std::size_t i, std::uint64_t seed, const sim::EpisodeResult&) {
    order.push_back(i);
    seeds.push_back(seed);
  };
  sim::BatchSettings batch = settings();
  batch.keep_results = false;
  const sim::BatchResult r = run(3, batch, c);
  EXPECT_TRUE(r.results.empty());
  ASSERT_EQ(order.size(), kEpisodes);
  for (std::size_t i = 0; i < kEpisodes; ++i) {
    EXPECT_EQ(order[i], i);
    EXPECT_EQ(seeds[i], sim::episode_seed(11, i));
  }
}

TEST(EpisodeBatch, ProgressCountsEveryEpisodeAndItsSuccesses) {
  for (int threads : {1, 2}) {
    std::mutex mutex;
    std::multiset<std::size_t> done;
    std::size_t most_successes = 0;
    sim::BatchCallbacks c;
    c.progress = [&](std::size_t d, std::size_t successes) {
      const std::lock_guard<std::mutex> lock(mutex);
      done.insert(d);
      most_successes = std::max(most_successes, successes);
    };
    const sim::BatchResult r = run(threads, settings(), c);
    ASSERT_EQ(done.size(), kEpisodes) << threads;
    std::size_t expected = 1;
    for (std::size_t d : done) EXPECT_EQ(d, expected++) << threads;  // 1 .. N, each once
    EXPECT_EQ(most_successes, r.summary.successes) << threads;
  }
}

TEST(EpisodeBatch, AStopEndsTheBatchWithThePartialSummaryMarked) {
  const sim::BatchResult full = run(1);
  for (int threads : {1, 2}) {
    std::atomic<std::size_t> done{0};
    std::atomic<bool> interrupt{false};
    sim::BatchCallbacks c;
    c.progress = [&](std::size_t, std::size_t) {
      if (++done == 7) interrupt = true;
    };
    c.stop = [&] { return interrupt.load(); };
    const sim::BatchResult r = run(threads, settings(), c);
    EXPECT_TRUE(r.summary.interrupted) << threads;
    EXPECT_EQ(r.summary.requested, kEpisodes);
    // With two threads the stop may cut episode 0 itself (the other thread did the 7), and a
    // cut episode is no result: the prefix may be empty then.
    EXPECT_LT(r.summary.episodes, kEpisodes) << threads;
    if (threads == 1) {
      EXPECT_EQ(r.summary.episodes, 7u);
    }
    // The summary is that of episodes 0 .. k-1 of the uninterrupted batch.
    ASSERT_EQ(r.results.size(), r.summary.episodes);
    expect_same_episodes(r.results, full.results, r.summary.episodes);
    sim::EpisodeSummary prefix;
    for (std::size_t i = 0; i < r.summary.episodes; ++i) prefix.add(full.results[i]);
    expect_same_summary(r.summary, prefix);
  }
}

// Ctrl-C during a long episode (a physics one runs for seconds) stops it at its next tick: the
// stop is polled inside the episode, the cut episode is no result, and the summary covers none.
TEST(EpisodeBatch, AStopEndsTheRunningEpisodeAtItsNextTick) {
  std::atomic<int> polls{0};
  sim::BatchCallbacks c;
  c.stop = [&] { return ++polls > 3; };  // the batch's poll, then the first episode's ticks
  const sim::BatchResult r = run(1, settings(), c);
  EXPECT_TRUE(r.summary.interrupted);
  EXPECT_EQ(r.summary.episodes, 0u);
  EXPECT_TRUE(r.results.empty());
  EXPECT_LE(polls.load(), 6);  // no episode ran on to its end before the stop was seen
}

TEST(EpisodeBatch, NoEpisodesHaveRatesOfZero) {
  std::atomic<bool> interrupt{true};
  sim::BatchCallbacks c;
  c.stop = [&] { return interrupt.load(); };
  const sim::BatchResult r = run(1, settings(), c);
  EXPECT_TRUE(r.summary.interrupted);
  EXPECT_EQ(r.summary.episodes, 0u);
  EXPECT_EQ(r.summary.success_rate(), 0.0);
  EXPECT_EQ(r.summary.mean_cost(), 0.0);
}

// Sees episode 2 only: its status changes, and then fails the batch.
class Watcher : public sim::EpisodeObserver {
 public:
  bool observes(std::size_t episode) const override { return episode == 2; }
  std::string before(std::size_t episode, sim::EpisodeWorld*&, sim::EpisodeOptions& options) override {
    seen_before = episode;
    options.on_status_change = [this](std::uint64_t, std::int32_t, bt::Status, bt::Status) { ++changes; };
    return {};
  }
  std::string after(std::size_t episode, const sim::EpisodeResult&, std::uint64_t seed) override {
    seen_after = episode;
    seed_after = seed;
    return fail_after ? "cannot write" : "";
  }
  std::size_t seen_before = 99, seen_after = 99, changes = 0;
  std::uint64_t seed_after = 0;
  bool fail_after = false;
};

TEST(EpisodeBatch, AnObserverSeesItsEpisodeAndItsErrorStopsTheBatch) {
  Watcher watcher;
  sim::BatchSettings batch = settings();
  batch.observer = &watcher;
  const sim::BatchResult watched = run(1, batch);
  EXPECT_EQ(watcher.seen_before, 2u);
  EXPECT_EQ(watcher.seen_after, 2u);
  EXPECT_EQ(watcher.seed_after, sim::episode_seed(11, 2));
  EXPECT_GT(watcher.changes, 0u);
  expect_same_episodes(watched.results, run(1).results, kEpisodes);  // watching changes nothing

  Watcher failing;
  failing.fail_after = true;
  batch.observer = &failing;
  const sim::BatchResult stopped = run(1, batch);
  EXPECT_EQ(stopped.error, "cannot write");
  EXPECT_FALSE(stopped.summary.interrupted);
  EXPECT_EQ(stopped.summary.episodes, 2u);  // the episodes before the failing one
}

}  // namespace
}  // namespace btforge
