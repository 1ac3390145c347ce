// Traces of the known tower3 episode in the symbolic world: the transitions the reactive tree
// must make, the .btlog and JSON Lines files of the episode, and that a trace sink does not
// change the episode.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "btforge/bt/trace.hpp"
#include "btforge/bt/trace_reader.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "tests/sim/sim_fixture.hpp"

namespace btforge {
namespace {

using bt::Status;
using testing::tower;
constexpr Status I = Status::Idle;
constexpr Status R = Status::Running;
constexpr Status S = Status::Success;
constexpr Status F = Status::Failure;

const bt::Tree& solution() {
  static const bt::Tree t =
      tower().tree(testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
  return t;
}

// Pre-order index of the leaf with this ground name (the solution tree uses each leaf once).
std::int32_t node_of(const std::string& name) {
  const bt::Tree& t = solution();
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(t.size()); ++i)
    if (bt::is_leaf(t[i].kind) && tower().grounded.vocabulary.name(t[i]) == name) return i;
  ADD_FAILURE() << "no leaf " << name;
  return -1;
}

struct TracedEpisode {
  sim::EpisodeResult result;
  bt::TraceRecorder recorder{1700000000000000};
};

TracedEpisode traced_tower_episode() {
  TracedEpisode e;
  sim::SymbolicWorld world(tower().grounded);
  testing::one_tick_actions(world);
  sim::EpisodeOptions options;
  options.on_status_change = e.recorder.episode_sink();
  e.result = sim::run_episode(solution(), world, options, tower().domain.cost);
  return e;
}

std::vector<bt::Transition> in_tick(const std::vector<bt::Transition>& all, std::uint64_t tick) {
  std::vector<bt::Transition> out;
  for (const auto& t : all)
    if (t.tick == tick) out.push_back(t);
  return out;
}

TEST(TraceEpisode, TowerEpisodeMakesTheExpectedTransitions) {
  const TracedEpisode e = traced_tower_episode();
  ASSERT_EQ(e.result.outcome, sim::Outcome::Success) << e.result.reason;
  ASSERT_EQ(e.result.ticks, 9u);
  const auto& all = e.recorder.transitions();

  // Tick 0: everything on the way to pick(red,table) starts; the two conditions fail.
  // Nodes: 0 s(, 1 f(, 2 on(red,target), 3 s(, 4 f(, 5 holding(red), 6 pick(red,table).
  ASSERT_EQ(node_of("pick(red,table)"), 6);
  EXPECT_EQ(in_tick(all, 0),
            (std::vector<bt::Transition>{
                {0, 0, I, R}, {0, 1, I, R}, {0, 2, I, F}, {0, 3, I, R}, {0, 4, I, R}, {0, 5, I, F}, {0, 6, I, R}}));
  // Tick 1: the pick has completed, so holding(red) holds, the reactive fallback no longer reaches
  // pick (Running -> Idle, not Success) and place(red,target) starts.
  const std::int32_t place_red = node_of("place(red,target)");
  EXPECT_EQ(in_tick(all, 1),
            (std::vector<bt::Transition>{{1, 4, R, S}, {1, 5, F, S}, {1, 6, R, I}, {1, place_red, I, R}}));
  // Tick 2: on(red,target) holds; its fallback succeeds at once and the green brick's pick starts.
  const auto tick2 = in_tick(all, 2);
  const auto has = [](const std::vector<bt::Transition>& ts, const bt::Transition& t) {
    for (const auto& x : ts)
      if (x == t) return true;
    return false;
  };
  EXPECT_TRUE(has(tick2, {2, node_of("on(red,target)"), F, S}));
  EXPECT_TRUE(has(tick2, {2, place_red, R, I}));
  EXPECT_TRUE(has(tick2, {2, node_of("pick(green,table)"), I, R}));

  // The root goes Idle -> Running at tick 0 and Running -> Success on the last tick (8), and
  // nothing is recorded after it.
  std::vector<bt::Transition> root;
  for (const auto& t : all)
    if (t.node == 0) root.push_back(t);
  EXPECT_EQ(root, (std::vector<bt::Transition>{{0, 0, I, R}, {8, 0, R, S}}));
  EXPECT_EQ(all.back().tick, 8u);

  // Every action starts once (Idle -> Running) and ends once (Running -> Idle), in plan order.
  std::vector<std::string> started;
  std::map<std::int32_t, int> ends;
  for (const auto& t : all) {
    const bt::Node& node = solution()[t.node];
    if (node.kind != bt::NodeKind::Action) continue;
    if (t.from == I && t.to == R) started.push_back(tower().grounded.vocabulary.name(node));
    if (t.from == R && t.to == I) ++ends[t.node];
  }
  EXPECT_EQ(started, e.result.executed_actions);
  EXPECT_EQ(ends.size(), 8u);
  for (const auto& [node, count] : ends) EXPECT_EQ(count, 1) << node;

  // Each transition starts from the status the previous one for that node ended in.
  std::vector<Status> status(solution().size(), I);
  for (const auto& t : all) {
    EXPECT_EQ(t.from, status[t.node]) << "tick " << t.tick << " node " << t.node;
    status[t.node] = t.to;
  }
  // At the end the goal conditions (the first child of each top-level fallback) all hold.
  for (const char* goal : {"on(red,target)", "on(green,red)", "pressed(green)", "on(blue,green)", "pressed(blue)"})
    EXPECT_EQ(status[node_of(goal)], S) << goal;
}

TEST(TraceEpisode, BtlogOfTheEpisodeReplaysToTheSameStatuses) {
  const TracedEpisode e = traced_tower_episode();
  const auto& all = e.recorder.transitions();
  const bt::BtlogRead read =
      bt::read_btlog(bt::btlog_bytes(solution(), tower().grounded.vocabulary, all, e.recorder.start_time_us()));
  ASSERT_TRUE(read.ok()) << read.error;
  EXPECT_EQ(read.log->start_time_us, 1700000000000000);
  EXPECT_EQ(read.log->uids.size(), solution().size());
  ASSERT_EQ(read.log->records.size(), all.size());
  for (std::size_t k = 0; k < all.size(); ++k) {
    EXPECT_EQ(read.log->records[k].offset_us, all[k].tick * 100000) << k;
    EXPECT_EQ(read.log->records[k].uid, all[k].node + 1) << k;
    EXPECT_EQ(read.log->records[k].status, all[k].to) << k;
  }
  // The executor reports a tick's changes in pre-order: the last tick (0.8 s) opens with the
  // root's success and ends with the last action, press(blue,green), going back to idle.
  const auto last_tick_begin = std::find_if(read.log->records.begin(), read.log->records.end(),
                                            [](const bt::BtlogRecord& r) { return r.offset_us == 800000; });
  ASSERT_NE(last_tick_begin, read.log->records.end());
  EXPECT_EQ(*last_tick_begin, (bt::BtlogRecord{800000, 1, S}));
  EXPECT_EQ(read.log->records.back(),
            (bt::BtlogRecord{800000, static_cast<std::uint16_t>(node_of("press(blue,green)") + 1), I}));

  const bt::JsonlRead lines = bt::read_trace_jsonl(bt::trace_jsonl(solution(), tower().grounded.vocabulary, all));
  ASSERT_TRUE(lines.ok()) << lines.error;
  ASSERT_EQ(lines.lines.size(), read.log->records.size());
  for (std::size_t k = 0; k < lines.lines.size(); ++k) {
    EXPECT_EQ(lines.lines[k].tick, all[k].tick) << k;
    EXPECT_EQ(static_cast<std::uint64_t>(lines.lines[k].time * 1e6 + 0.5), read.log->records[k].offset_us) << k;
    EXPECT_EQ(lines.lines[k].uid, read.log->records[k].uid) << k;
    EXPECT_EQ(lines.lines[k].to, read.log->records[k].status) << k;
  }
  EXPECT_EQ(lines.lines[6].name, "pick(red,table)");
  EXPECT_EQ(lines.lines[6].kind, "action");
}

TEST(TraceEpisode, TheSinkDoesNotChangeTheEpisode) {
  sim::SymbolicWorld world(tower().grounded);
  testing::one_tick_actions(world);
  const sim::EpisodeResult plain = sim::run_episode(solution(), world, {}, tower().domain.cost);
  const TracedEpisode e = traced_tower_episode();
  EXPECT_EQ(e.result.ticks, plain.ticks);
  EXPECT_EQ(e.result.node_visits, plain.node_visits);
  EXPECT_EQ(e.result.executed_actions, plain.executed_actions);
  EXPECT_DOUBLE_EQ(e.result.cost, plain.cost);
}

// A failing episode ends with the root's Failure on its last tick.
TEST(TraceEpisode, FailingEpisodeEndsWithRootFailure) {
  const bt::Tree tree = tower().tree("s( pick(red,table) place(red,target) on(green,red) )");
  sim::SymbolicWorld world(tower().grounded);
  testing::one_tick_actions(world);
  bt::TraceRecorder recorder(0);
  sim::EpisodeOptions options;
  options.until = sim::Until::Status;
  options.on_status_change = recorder.episode_sink();
  const auto r = sim::run_episode(tree, world, options, tower().domain.cost);
  ASSERT_EQ(r.outcome, sim::Outcome::Failure);
  ASSERT_EQ(r.ticks, 3u);
  const auto& all = recorder.transitions();
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.back().tick, 2u);
  std::vector<bt::Transition> root;
  for (const auto& t : all)
    if (t.node == 0) root.push_back(t);
  EXPECT_EQ(root, (std::vector<bt::Transition>{{0, 0, I, R}, {2, 0, R, F}}));
}

}  // namespace
}  // namespace btforge
