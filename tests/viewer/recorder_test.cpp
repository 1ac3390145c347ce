// The recorder (btforge/viewer/recorder.hpp) against the executor and the world themselves.
#include <gtest/gtest.h>

#include <algorithm>

#include "btforge/sim/symbolic_world.hpp"
#include "tests/viewer/viewer_fixture.hpp"

namespace btforge {
namespace {

using testing::tower;
using testing::tower_tree;

sim::SymbolicWorld failing_world(double p) {
  sim::SymbolicWorld world(tower().grounded);
  world.set_action_failure_probability(p);
  return world;
}

TEST(Recorder, StatusesAndTrueLiteralsPerTickAreTheExecutorsAndTheWorlds) {
  const bt::Tree tree = tower_tree();
  std::uint64_t compared = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    sim::SymbolicWorld world = failing_world(0.1);
    const viewer::Recording rec = testing::record_episode(tower().grounded, tree, world, "symbolic", seed);
    ASSERT_EQ(rec.true_literals.size(), rec.ticks);
    compared += rec.ticks;

    sim::SymbolicWorld again = failing_world(0.1);
    std::vector<std::vector<std::int32_t>> truth;
    const auto ref = testing::reference_episode(tree, again, seed, rec.ticks, [&](std::uint64_t) {
      std::vector<std::int32_t> holds;
      for (std::size_t l = 0; l < tower().grounded.literal_count(); ++l)
        if (again.holds(static_cast<model::LiteralId>(l))) holds.push_back(static_cast<std::int32_t>(l));
      truth.push_back(holds);
    });
    for (std::uint64_t t = 0; t < rec.ticks; ++t) {
      EXPECT_EQ(rec.statuses_at(t), ref[t].status) << "tick " << t;
      EXPECT_EQ(rec.true_literals[t], truth[t]) << "tick " << t;
    }
  }
  EXPECT_GT(compared, 40u) << "the episodes were too short to compare much";
}

TEST(Recorder, RecordingDoesNotChangeTheEpisode) {
  const bt::Tree tree = tower_tree();
  sim::SymbolicWorld plain = failing_world(0.3), recorded = failing_world(0.3);
  sim::EpisodeOptions options;
  options.seed = 7;
  options.max_ticks = 400;
  const sim::EpisodeResult a = sim::run_episode(tree, plain, options, tower().domain.cost);
  sim::EpisodeResult b;
  testing::record_episode(tower().grounded, tree, recorded, "symbolic", 7, &b);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.executed_actions, b.executed_actions);
  EXPECT_EQ(a.node_visits, b.node_visits);
}

TEST(Recorder, EveryFailedActionIsAnEventAtItsTick) {
  const bt::Tree tree = tower_tree();
  std::size_t seen = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    sim::SymbolicWorld world = failing_world(0.4);
    const viewer::Recording rec = testing::record_episode(tower().grounded, tree, world, "symbolic", seed);
    // An action node turning Failure in tick t is the world's start/resume failing in t.
    std::vector<std::uint64_t> failed_nodes, events;
    for (const auto& c : rec.changes)
      if (c.to == bt::Status::Failure && tree.node(c.node).kind == bt::NodeKind::Action) failed_nodes.push_back(c.tick);
    for (const auto& e : rec.events)
      if (e.kind == viewer::Event::Kind::ActionFailure) {
        events.push_back(e.tick);
        EXPECT_NE(e.text.find(" failed"), std::string::npos) << e.text;
      }
    EXPECT_EQ(events, failed_nodes) << "seed " << seed;
    seen += events.size();
  }
  EXPECT_GT(seen, 0u) << "no episode had a failed action: the test proves nothing";
}

TEST(Recorder, GoalLiteralsBecomingTrueAreEvents) {
  const bt::Tree tree = tower_tree();
  sim::SymbolicWorld world(tower().grounded);
  sim::EpisodeResult result;
  const viewer::Recording rec = testing::record_episode(tower().grounded, tree, world, "symbolic", 1, &result);
  ASSERT_EQ(result.outcome, sim::Outcome::Success);
  std::vector<std::string> became_true;
  for (const auto& e : rec.events) {
    if (e.kind != viewer::Event::Kind::GoalTrue) continue;
    // The event's tick is the first after which the literal holds.
    const std::string name = e.text.substr(5, e.text.find(" holds") - 5);
    became_true.push_back(name);
    const auto id = static_cast<std::int32_t>(std::find(rec.literal_names.begin(), rec.literal_names.end(), name) -
                                              rec.literal_names.begin());
    const auto& now = rec.true_literals[e.tick];
    EXPECT_NE(std::find(now.begin(), now.end(), id), now.end()) << name;
    if (e.tick > 0) {
      const auto& before = rec.true_literals[e.tick - 1];
      EXPECT_EQ(std::find(before.begin(), before.end(), id), before.end()) << name;
    }
  }
  std::sort(became_true.begin(), became_true.end());
  std::vector<std::string> goal;
  for (model::LiteralId g : tower().grounded.goal) goal.push_back(tower().grounded.literal_name(g));
  std::sort(goal.begin(), goal.end());
  EXPECT_EQ(became_true, goal);
}

TEST(Recorder, ATreeThatChangesStartsAVersionFromIdleAndAReplanEvent) {
  const bt::Tree first = tower_tree();
  const bt::Tree second = tower().tree("s( on(red,target) )");
  sim::SymbolicWorld world(tower().grounded);
  viewer::EpisodeRecorder recorder(tower().grounded, world, "symbolic");
  auto sink = recorder.status_sink();
  recorder.world().reset(1);
  recorder.observe_tree(0, first);
  sink(0, 0, bt::Status::Idle, bt::Status::Running);
  recorder.world().advance();
  recorder.observe_tree(1, first);  // unchanged: no new version
  recorder.observe_tree(2, second);
  sink(2, 1, bt::Status::Idle, bt::Status::Success);
  const viewer::Recording& rec = recorder.recording();
  ASSERT_EQ(rec.trees.size(), 2u);
  EXPECT_EQ(rec.trees[1].from_tick, 2u);
  EXPECT_EQ(rec.version_at(1), 0u);
  EXPECT_EQ(rec.version_at(2), 1u);
  EXPECT_EQ(rec.statuses_at(1)[0], bt::Status::Running);
  // The new version starts from Idle: the root's Running belonged to the old tree.
  EXPECT_EQ(rec.statuses_at(2), (std::vector<bt::Status>{bt::Status::Idle, bt::Status::Success}));
  ASSERT_EQ(rec.events.size(), 1u);
  EXPECT_EQ(rec.events[0].kind, viewer::Event::Kind::Replan);
  EXPECT_EQ(rec.events[0].tick, 2u);
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

// Bodies the test moves by hand, with disturbance counters it bumps.
struct ScriptedBodies {
  viewer::BodyFrame frame;
  std::uint64_t drops = 0, knocks = 0;
};
class ScriptedProbe : public viewer::BodyProbe {
 public:
  explicit ScriptedProbe(const ScriptedBodies& bodies) : bodies_(bodies) {}
  viewer::SceneInfo scene() const override {
    viewer::SceneInfo s;
    s.bricks = {"red", "green", "blue"};
    return s;
  }
  viewer::BodyFrame frame() const override { return bodies_.frame; }
  std::uint64_t drops() const override { return bodies_.drops; }
  std::uint64_t knocks() const override { return bodies_.knocks; }
  std::string last_failure() const override { return ""; }

 private:
  const ScriptedBodies& bodies_;
};

TEST(Recorder, DropsAndKnocksAreEventsNamingTheBrick) {
  ScriptedBodies bodies;
  bodies.frame.bricks.assign(3, viewer::Pose{0.0, 0.0, 0.0096, 1.0, 0.0, 0.0, 0.0});
  sim::SymbolicWorld world(testing::tower().grounded);
  viewer::EpisodeRecorder recorder(testing::tower().grounded, world, "physics",
                                   std::make_unique<ScriptedProbe>(bodies));
  recorder.world().reset(1);
  bodies.frame.gripper.grasped = 1;  // green in the hand after tick 0
  recorder.world().advance();
  bodies.drops = 1;  // and dropped in tick 1
  bodies.frame.gripper.grasped = -1;
  recorder.world().advance();
  bodies.knocks = 1;  // blue knocked back in tick 2: it moves farthest
  bodies.frame.bricks[2][0] = 0.05;
  bodies.frame.bricks[0][0] = 0.001;
  recorder.world().advance();
  recorder.world().advance();  // nothing in tick 3
  const viewer::Recording& rec = recorder.recording();
  ASSERT_EQ(rec.frames.size(), 4u);
  ASSERT_EQ(rec.events.size(), 2u);
  EXPECT_EQ(rec.events[0].kind, viewer::Event::Kind::Drop);
  EXPECT_EQ(rec.events[0].tick, 1u);
  EXPECT_EQ(rec.events[0].text, "drop: green fell from the gripper");
  EXPECT_EQ(rec.events[1].kind, viewer::Event::Kind::Knock);
  EXPECT_EQ(rec.events[1].tick, 2u);
  EXPECT_EQ(rec.events[1].text, "knock: blue was knocked back to its start");
  EXPECT_EQ(rec.paused, (std::vector<std::uint64_t>{0, 1, 2, 3})) << "no leaf was reached: the tree was not ticked";
}

}  // namespace
}  // namespace btforge
