// planner::Ticker (btforge/planner/pabt/ticker.hpp) is a faster bt::Executor for the planner's own trees: on
// random Sequence/Fallback trees against a scripted world, the two make the same world calls in
// the same order, return the same root status and leave the same node statuses, tick by tick.
#include "btforge/planner/pabt/ticker.hpp"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "btforge/bt/executor.hpp"
#include "tests/bt/random_tree.hpp"

namespace btforge::planner {
namespace {

// Answers every call from a hash of (seed, call number, leaf): two copies given the same calls
// give the same answers, and the log shows where two tickers part.
class ScriptedWorld : public bt::World {
 public:
  explicit ScriptedWorld(std::uint64_t seed) : seed_(seed) {}
  bool evaluate(bt::LeafId c) override { return draw("evaluate", c) % 2 == 0; }
  bt::Status start(bt::LeafId a) override { return status(draw("start", a)); }
  bt::Status resume(bt::LeafId a) override { return status(draw("resume", a)); }
  void halt(bt::LeafId a) override { log.push_back("halt " + std::to_string(a)); }
  void advance() override { log.push_back("advance"); }
  std::vector<std::string> log;

 private:
  std::uint64_t draw(const char* what, bt::LeafId leaf) {
    log.push_back(std::string(what) + ' ' + std::to_string(leaf));
    // std::mt19937_64 is fully specified, so the script is the same on every standard library.
    std::mt19937_64 hash(seed_ ^ (static_cast<std::uint64_t>(log.size()) << 20) ^ static_cast<std::uint64_t>(leaf));
    return hash();
  }
  static bt::Status status(std::uint64_t r) {
    return r % 3 == 0 ? bt::Status::Success : r % 3 == 1 ? bt::Status::Failure : bt::Status::Running;
  }
  std::uint64_t seed_;
};

// A random tree with only the kinds the ticker implements: every other control kind becomes a
// Sequence or a Fallback.
bt::Tree random_planner_tree(std::mt19937_64& rng, const bt::Vocabulary& v) {
  bt::Tree t = bt::testing::random_tree(rng, v);
  std::vector<bt::NodeKind> kinds;
  for (const bt::Node& n : t.nodes())
    kinds.push_back(bt::is_control(n.kind) ? (rng() % 2 ? bt::NodeKind::Sequence : bt::NodeKind::Fallback) : n.kind);
  EXPECT_TRUE(t.edit_nodes([&](std::vector<bt::Node>& nodes) {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      nodes[i].kind = kinds[i];
      if (bt::is_control(kinds[i])) nodes[i].threshold = 0;
    }
  }));
  return t;
}

TEST(TickerEqualsExecutor, OnRandomTreesTickByTick) {
  const bt::Vocabulary v = bt::testing::make_test_vocabulary();
  std::mt19937_64 rng(20261220);
  int trees_with_running = 0;
  for (int k = 0; k < 400; ++k) {
    const bt::Tree tree = random_planner_tree(rng, v);
    ASSERT_TRUE(Ticker::supports(tree));
    bt::Executor executor(tree);
    Ticker ticker(tree);
    ScriptedWorld a(k), b(k);
    bool saw_running = false;
    for (int tick = 0; tick < 25; ++tick) {
      const bt::Status by_executor = executor.tick(a);
      const bt::Status by_ticker = ticker.tick(b);
      ASSERT_EQ(by_executor, by_ticker) << "tree " << k << " tick " << tick;
      ASSERT_EQ(a.log, b.log) << "tree " << k << " tick " << tick;
      for (std::int32_t i : ticker.visited())
        ASSERT_EQ(executor.last_status()[bt::to_index(i)], ticker.status(i))
            << "tree " << k << " tick " << tick << " node " << i;
      saw_running = saw_running || !ticker.running().empty();
    }
    trees_with_running += saw_running ? 1 : 0;
  }
  // The script must exercise resume and halt, or the comparison proves little.
  EXPECT_GT(trees_with_running, 100);
}

// The failure closure ticks one ticker from many configurations (btforge/planner/failure_closure.cpp):
// continue_from(the running nodes a copy was left with) must make the same calls, statuses and
// running set as ticking that copy, whichever configuration the shared ticker ticked last.
TEST(TickerEqualsExecutor, ContinueFromEqualsACopy) {
  const bt::Vocabulary v = bt::testing::make_test_vocabulary();
  std::mt19937_64 rng(20261224);
  int resumed = 0;
  for (int k = 0; k < 200; ++k) {
    const bt::Tree tree = random_planner_tree(rng, v);
    Ticker copied(tree), shared(tree), other(tree);
    ScriptedWorld w0(k);
    for (int tick = 0; tick < 12; ++tick) {
      // Another configuration's tick in between: the shared ticker carries its statuses.
      ScriptedWorld wo(k + 1000 + tick);
      shared.continue_from(other.running());
      other.tick(wo);
      const std::vector<std::int32_t> running = copied.running();
      ScriptedWorld a(k * 100 + tick), b(k * 100 + tick);
      Ticker before = copied;
      const bt::Status by_copy = before.tick(a);
      shared.continue_from(running);
      const bt::Status by_shared = shared.tick(b);
      ASSERT_EQ(by_copy, by_shared) << "tree " << k << " tick " << tick;
      ASSERT_EQ(a.log, b.log) << "tree " << k << " tick " << tick;
      ASSERT_EQ(before.visited(), shared.visited());
      for (std::int32_t i : before.visited()) ASSERT_EQ(before.status(i), shared.status(i));
      ASSERT_EQ(before.running(), shared.running());
      resumed += running.empty() ? 0 : 1;
      copied.tick(w0);
    }
  }
  EXPECT_GT(resumed, 100);
}

}  // namespace
}  // namespace btforge::planner
