// An episode that never ends runs max_ticks ticks, which `--max-ticks` allows up to a billion:
// what it keeps must not grow with them, and a stop must cut it wherever it is.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "tests/sim/sim_fixture.hpp"

namespace btforge {
namespace {

using testing::tower;

// Picks red up and puts it back for ever: the root fails at on(red,target) after every
// put-back, and an action ran, so the episode is never stuck.
const char* const kOscillating = "s( f( s( holding(red) place_on_table(red,table) ) pick(red,table) ) on(red,target) )";

TEST(LongEpisode, KeepsABoundedListOfExecutedActionsAndCountsThemAll) {
  const bt::Tree tree = tower().tree(kOscillating);
  sim::SymbolicWorld world(tower().grounded);
  testing::one_tick_actions(world);
  sim::EpisodeOptions options;
  options.max_ticks = 20 * sim::kListedActions;
  const sim::EpisodeResult r = sim::run_episode(tree, world, options, tower().domain.cost);
  ASSERT_EQ(r.outcome, sim::Outcome::Timeout) << r.reason;
  EXPECT_EQ(r.ticks, options.max_ticks);
  // The world's own list stops at the cap while the episode ticks on; the count goes on.
  EXPECT_EQ(world.executed().size(), sim::kListedActions);
  EXPECT_GT(world.executed_count(), 4 * sim::kListedActions);
  EXPECT_EQ(r.executed_actions.size(), sim::kListedActions);
  EXPECT_EQ(r.executed_count, world.executed_count());
  EXPECT_EQ(tower().grounded.action(world.last_executed()).name,
            r.executed_count % 2 ? "pick(red,table)" : "place_on_table(red,table)");

  // A short episode of the same tree lists every action, and they begin the long list.
  sim::EpisodeOptions short_options;
  short_options.max_ticks = 1000;
  const sim::EpisodeResult s = sim::run_episode(tree, world, short_options, tower().domain.cost);
  ASSERT_LT(s.executed_actions.size(), sim::kListedActions);
  EXPECT_EQ(s.executed_count, s.executed_actions.size());
  EXPECT_EQ(s.executed_actions, std::vector<std::string>(r.executed_actions.begin(),
                                                         r.executed_actions.begin() + s.executed_actions.size()));
}

// The cost of a long episode counts every executed action, not only the listed ones.
TEST(LongEpisode, ActionCostCountsTheActionsPastTheList) {
  const std::string yaml =
      "domain: d\ntypes:\n  spot: [a, b]\npredicates:\n  at: [spot]\n  seen: []\n"
      "actions:\n  go:\n    params: {from: spot, to: spot}\n    pre: [at(from)]\n    add: [at(to)]\n"
      "    del: [at(from)]\n    cost: 7\n  look:\n    add: [seen]\n"
      "init: [at(a)]\ngoal: [seen]\n";
  const auto loaded = model::load_domain_text(yaml, "d.yaml");
  ASSERT_TRUE(loaded.domain);
  const auto ground = model::ground(*loaded.domain);
  ASSERT_TRUE(ground.grounded);
  const auto parsed = bt::parse_genome("s( f( s( at(a) go(a,b) ) go(b,a) ) seen )", ground.grounded->vocabulary);
  ASSERT_TRUE(parsed.ok()) << parsed.errors.front().message;
  sim::SymbolicWorld world(*ground.grounded);
  sim::EpisodeOptions options;
  options.max_ticks = 5 * sim::kListedActions;
  const sim::EpisodeResult r = sim::run_episode(parsed.tree, world, options, loaded.domain->cost);
  ASSERT_GT(r.executed_count, sim::kListedActions);
  EXPECT_EQ(r.executed_actions.size(), sim::kListedActions);
  EXPECT_DOUBLE_EQ(r.action_cost, 7.0 * static_cast<double>(r.executed_count));
}

// A stop raised part-way (Ctrl-C: the flag io::stop_requested reads) ends the episode within
// stop_interval ticks of it, however long the episode would have run.
TEST(LongEpisode, AStopRaisedMidEpisodeEndsItWithinTheInterval) {
  const bt::Tree tree = tower().tree(kOscillating);
  sim::SymbolicWorld world(tower().grounded);
  testing::one_tick_actions(world);
  constexpr std::uint64_t kRaiseAt = 12345;
  for (const std::uint64_t interval : {std::uint64_t{1}, sim::kSymbolicStopInterval}) {
    std::atomic<bool> flag{false};
    sim::EpisodeOptions options;
    options.max_ticks = 1'000'000'000;
    options.stop_interval = interval;
    options.stop = [&flag] { return flag.load(); };
    // The flag goes up from inside tick kRaiseAt, as a signal handler's would between two polls.
    options.on_status_change = [&flag](std::uint64_t tick, std::int32_t, bt::Status, bt::Status) {
      if (tick >= kRaiseAt) flag = true;
    };
    const sim::EpisodeResult r = sim::run_episode(tree, world, options, tower().domain.cost);
    EXPECT_TRUE(r.interrupted) << interval;
    EXPECT_GT(r.ticks, kRaiseAt) << interval;
    EXPECT_LE(r.ticks, kRaiseAt + interval + 1) << interval;
    EXPECT_LE(r.executed_actions.size(), sim::kListedActions);
  }
}

}  // namespace
}  // namespace btforge
