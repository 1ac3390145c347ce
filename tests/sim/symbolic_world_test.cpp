#include "btforge/sim/symbolic_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "btforge/model/pddl_reader.hpp"
#include "btforge/sim/gripper_motion.hpp"
#include "btforge/sim/scene_config.hpp"
#include "btforge/sim/seed.hpp"
#include "tests/sim/sim_fixture.hpp"

namespace btforge {
namespace {

using testing::tower;

TEST(SymbolicWorld, ResetHoldsExactlyTheInitLiterals) {
  sim::SymbolicWorld world(tower().grounded);
  EXPECT_TRUE(world.evaluate(tower().literal("hand_empty")));
  EXPECT_TRUE(world.evaluate(tower().literal("on(red,table)")));
  EXPECT_FALSE(world.evaluate(tower().literal("on(red,target)")));
  EXPECT_FALSE(world.evaluate(tower().literal("holding(red)")));
  EXPECT_EQ(world.state().count(), tower().grounded.init.size());
}

TEST(SymbolicWorld, ActionRunsOneTickThenAppliesDeleteAndAddEffects) {
  sim::SymbolicWorld world(tower().grounded);
  testing::one_tick_actions(world);
  const auto pick = tower().action("pick(red,table)");
  EXPECT_EQ(world.start(pick), bt::Status::Running);
  // Effects only after the tick ends.
  EXPECT_FALSE(world.evaluate(tower().literal("holding(red)")));
  EXPECT_EQ(world.resume(pick), bt::Status::Running);
  world.advance();
  EXPECT_TRUE(world.evaluate(tower().literal("holding(red)")));
  EXPECT_FALSE(world.evaluate(tower().literal("hand_empty")));
  EXPECT_FALSE(world.evaluate(tower().literal("on(red,table)")));
  EXPECT_EQ(world.resume(pick), bt::Status::Success);
  ASSERT_EQ(world.executed().size(), 1u);
  EXPECT_EQ(world.executed()[0], pick);
}

TEST(SymbolicWorld, ActionWhosePreconditionsFailReturnsFailureWithoutEffects) {
  sim::SymbolicWorld world(tower().grounded);
  const auto before = world.state();
  EXPECT_EQ(world.start(tower().action("place(red,target)")), bt::Status::Failure);
  world.advance();
  EXPECT_EQ(world.state(), before);
  EXPECT_TRUE(world.executed().empty());
}

TEST(SymbolicWorld, HaltedActionNeverAppliesItsEffects) {
  sim::SymbolicWorld world(tower().grounded);
  testing::one_tick_actions(world);
  const auto pick = tower().action("pick(red,table)");
  EXPECT_EQ(world.start(pick), bt::Status::Running);
  world.advance();  // the start tick is over: a halt on a later tick takes effect
  EXPECT_TRUE(world.evaluate(tower().literal("holding(red)")));
  // A longer action: give pick a duration of 3 ticks through a custom grounded copy.
  model::Grounded slow = tower().grounded;
  slow.actions[pick].duration_ticks = 3;
  sim::SymbolicWorld slow_world(slow);
  EXPECT_EQ(slow_world.start(pick), bt::Status::Running);
  slow_world.advance();
  EXPECT_EQ(slow_world.resume(pick), bt::Status::Running);
  slow_world.advance();
  slow_world.halt(pick);
  slow_world.advance();
  EXPECT_FALSE(slow_world.evaluate(tower().literal("holding(red)")));
  EXPECT_TRUE(slow_world.executed().empty());
}

TEST(SymbolicWorld, DurationDelaysEffects) {
  model::Grounded slow = tower().grounded;
  const auto pick = tower().action("pick(red,table)");
  slow.actions[pick].duration_ticks = 3;
  sim::SymbolicWorld world(slow);
  EXPECT_EQ(world.start(pick), bt::Status::Running);
  for (int t = 0; t < 2; ++t) {
    world.advance();
    EXPECT_FALSE(world.evaluate(tower().literal("holding(red)"))) << "tick " << t;
    EXPECT_EQ(world.resume(pick), bt::Status::Running);
  }
  world.advance();
  EXPECT_TRUE(world.evaluate(tower().literal("holding(red)")));
  EXPECT_EQ(world.resume(pick), bt::Status::Success);
}

TEST(SymbolicWorld, CertainActionFailureLeavesTheStateAlone) {
  sim::SymbolicWorld world(tower().grounded);
  testing::one_tick_actions(world);
  world.set_action_failure_probability(1.0);
  world.reset(7);
  const auto before = world.state();
  const auto pick = tower().action("pick(red,table)");
  EXPECT_EQ(world.start(pick), bt::Status::Running);
  world.advance();
  EXPECT_EQ(world.resume(pick), bt::Status::Failure);
  EXPECT_EQ(world.state(), before);
}

TEST(SymbolicWorld, RandomFailuresAreReproducibleFromTheSeed) {
  auto failures = [](std::uint64_t seed) {
    sim::SymbolicWorld world(tower().grounded);
    testing::one_tick_actions(world);
    world.set_action_failure_probability(0.5);
    world.reset(seed);
    std::vector<bool> out;
    const auto pick = tower().action("pick(red,table)");
    for (int i = 0; i < 64; ++i) {
      world.start(pick);
      world.advance();
      out.push_back(world.resume(pick) == bt::Status::Failure);
      world.reset(seed + 1000 + static_cast<std::uint64_t>(i));
    }
    return out;
  };
  EXPECT_EQ(failures(3), failures(3));
  const auto f = failures(3);
  const auto fails = std::count(f.begin(), f.end(), true);
  EXPECT_GT(fails, 10);
  EXPECT_LT(fails, 54);
}

// Start k of an episode fails as its own sub-stream of the seed says (sim::action_failure_draw),
// the physics world's draw too (tests/physics/disturbances_test.cpp), so one seed fails the same
// starts in both worlds.
TEST(SymbolicWorld, EachStartFailsAsItsOwnDrawOfTheSeedSays) {
  sim::SymbolicWorld world(tower().grounded);
  testing::one_tick_actions(world);
  world.set_action_failure_probability(0.4);
  const auto pick = tower().action("pick(red,table)");
  for (std::uint64_t seed : {0u, 5u, 977u}) {
    world.reset(seed);
    const auto init = world.state();
    int fails = 0;
    for (std::uint64_t k = 0; k < 40; ++k) {
      ASSERT_EQ(world.start(pick), bt::Status::Running);
      world.advance();
      const bool failed = world.resume(pick) == bt::Status::Failure;
      EXPECT_EQ(failed, sim::action_failure_draw(seed, k, 0.4).fails) << "seed " << seed << " start " << k;
      fails += failed;
      world.set_state(init);
    }
    EXPECT_GT(fails, 5);
    EXPECT_LT(fails, 35);
  }
}

// tower3's timings as the scene gives them (btforge/sim/skill_timing.hpp), which are what its
// physics takes (`bench_conformance calibrate`, bench/RESULTS.md): pick(red) 4 ticks to above
// red (0.1 m at 0.25 m/s), 4 down (0.0904 m), the grasp, 4 up; place(red,target) 9 ticks of
// carry (its last 6 cm at 0.1 m/s), 4 down, the release, 4 up; place(green,red) 3 down onto red;
// press(blue,green) 2 ticks of the shortest motion, 3 down, a tick of push, 3 up.
TEST(SymbolicWorld, DefaultTimingsAreThePhysicsSkillsUnlessADurationIsDeclared) {
  sim::SymbolicWorld world(tower().grounded);
  const auto timing = [&](const char* action) {
    const model::ActionTiming t = world.timing(tower().action(action));
    return std::make_pair(t.effects, t.duration);
  };
  EXPECT_EQ(timing("pick(red,table)"), std::make_pair(9, 13));
  EXPECT_EQ(timing("place(red,target)"), std::make_pair(14, 18));
  EXPECT_EQ(timing("place(green,red)"), std::make_pair(13, 16));
  EXPECT_EQ(timing("press(blue,green)"), std::make_pair(7, 9));
  // A declared duration wins, even a declared 1.
  std::string text = testing::slurp(testing::source_path("domains/tower3.yaml"));
  const std::string pick_params = "params: {x: brick, s: support}\n";
  text.insert(text.find(pick_params) + pick_params.size(), "    duration: 1\n");
  auto loaded = model::load_domain_text(text, "tower3-declared.yaml");
  ASSERT_TRUE(loaded.domain);
  auto g = model::ground(*loaded.domain);
  ASSERT_TRUE(g.grounded);
  const auto& declared_timings = sim::default_timings(*g.grounded);
  const bt::IdSpan<model::ActionTiming, model::ActionId> declared(declared_timings);
  const auto pick = g.grounded->vocabulary.find("pick(red,table)")->leaf;
  const auto place = g.grounded->vocabulary.find("place(red,target)")->leaf;
  EXPECT_EQ(declared[pick].effects, 1);
  EXPECT_EQ(declared[pick].duration, 1);
  EXPECT_EQ(declared[place].duration, 18);
  // A domain without a physics: section keeps one tick.
  auto sussman = model::load_domain_file(testing::source_path("domains/sussman.yaml"));
  ASSERT_TRUE(sussman.domain);
  auto gs = model::ground(*sussman.domain);
  ASSERT_TRUE(gs.grounded);
  for (const auto& t : sim::default_timings(*gs.grounded)) EXPECT_EQ(t.duration, 1);
}

// The timings follow the scene: a slower gripper, a longer approach, taller bricks and a longer
// press each lengthen what they should, as the physics world's motions do.
TEST(SymbolicWorld, DefaultTimingsFollowTheScenesDistancesHeightsAndSpeeds) {
  const std::string tower3 = testing::slurp(testing::source_path("domains/tower3.yaml"));
  const auto timings_of = [](const std::string& text) {
    auto loaded = model::load_domain_text(text, "t.yaml");
    EXPECT_TRUE(loaded.domain);
    auto g = model::ground(*loaded.domain);
    EXPECT_TRUE(g.grounded);
    const auto t = sim::default_timings(*g.grounded);
    const auto at = [&](const char* a) { return t[bt::to_index(g.grounded->vocabulary.find(a)->leaf)]; };
    return std::array<model::ActionTiming, 3>{at("pick(red,table)"), at("place(red,target)"), at("press(blue,green)")};
  };
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = tower3;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  const auto base = timings_of(tower3);
  // Half the speed: every motion takes twice as long (pick: 8 ticks across, 8 down, 8 up).
  const auto slow = timings_of(with("speed: 0.25,", "speed: 0.125,"));
  EXPECT_EQ(slow[0].effects, 17);
  EXPECT_EQ(slow[0].duration, 25);
  // The last 6 cm of the carry at 0.05 m/s instead of 0.1: 6 ticks more.
  const auto approach = timings_of(with("speed: 0.25,", "speed: 0.25, approach_speed: 0.05,"));
  EXPECT_EQ(approach[1].effects, base[1].effects + 6);
  EXPECT_EQ(approach[0].duration, base[0].duration);
  // Bricks twice as tall, the carry height derived (3 x 0.0384 + 0.0384 + 0.02 m): pick(red) 7
  // ticks down to its centre and 7 up.
  std::string tall_text =
      with("size: [0.0318, 0.0318, 0.0192], mass: 0.006", "size: [0.0318, 0.0318, 0.0384], mass: 0.012");
  tall_text.erase(tall_text.find("carry_height: 0.10, "), std::string("carry_height: 0.10, ").size());
  const auto tall = timings_of(tall_text);
  EXPECT_EQ(tall[0].effects, 12);
  EXPECT_EQ(tall[0].duration, 19);
  // A press held 0.2 s longer: two more ticks of push, before the merge.
  const auto held = timings_of(with("press_force: 3.0", "press_force: 3.0, press_hold: 0.23"));
  EXPECT_EQ(held[2].effects, base[2].effects + 2);
  EXPECT_EQ(held[2].duration, base[2].duration + 2);
}

TEST(SymbolicWorld, ApplicableAndApplyAgreeWithTheWorld) {
  model::State s = model::initial_state(tower().grounded);
  const auto pick = tower().action("pick(green,table)");
  const auto place = tower().action("place(green,red)");
  EXPECT_TRUE(model::applicable(tower().grounded, pick, s));
  EXPECT_FALSE(model::applicable(tower().grounded, place, s));
  model::apply(tower().grounded, pick, s);
  EXPECT_TRUE(model::applicable(tower().grounded, place, s));
  model::apply(tower().grounded, place, s);
  EXPECT_TRUE(s.test(bt::to_index(tower().literal("on(green,red)"))));
  EXPECT_FALSE(s.test(bt::to_index(tower().literal("clear(red)"))));
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

// A negative precondition: open-door needs "!locked(kitchen-door)", which unlock adds.
TEST(SymbolicWorld, NegativePreconditionBlocksUntilTheAtomIsDeleted) {
  const auto loaded = model::load_pddl_files(testing::source_path("domains/pddl/door-domain.pddl"),
                                             testing::source_path("domains/pddl/door-problem.pddl"));
  ASSERT_TRUE(loaded.domain.has_value()) << loaded.diagnostics.front().str();
  const auto grounded = model::ground(*loaded.domain);
  ASSERT_TRUE(grounded.grounded.has_value());
  const model::Grounded& g = *grounded.grounded;
  auto leaf = [&](const std::string& name) { return g.vocabulary.find(name)->leaf; };
  sim::SymbolicWorld world(g);
  EXPECT_TRUE(world.evaluate(leaf("locked(kitchen-door)")));
  EXPECT_FALSE(world.evaluate(leaf("!locked(kitchen-door)")));
  EXPECT_EQ(world.start(leaf("open-door(kitchen-door,hall,kitchen)")), bt::Status::Failure);
  for (const char* step : {"grab(brass-key,hall)", "unlock(kitchen-door,brass-key,hall,kitchen)"}) {
    const auto a = leaf(step);
    ASSERT_EQ(world.start(a), bt::Status::Running) << step;
    world.advance();
    ASSERT_EQ(world.resume(a), bt::Status::Success) << step;
  }
  EXPECT_FALSE(world.evaluate(leaf("locked(kitchen-door)")));
  EXPECT_TRUE(world.evaluate(leaf("!locked(kitchen-door)")));
  EXPECT_EQ(world.start(leaf("open-door(kitchen-door,hall,kitchen)")), bt::Status::Running);
}

// The failure hook of the STRIPS rules (btforge/model/strips_world.hpp) is asked once per start of an
// applicable action and never for one whose preconditions fail, so the random draws of
// SymbolicWorld follow the applicable starts only.
class CountingFailures : public model::StripsWorld {
 public:
  using model::StripsWorld::StripsWorld;
  int asked = 0;

 private:
  bool fails_on_start(model::ActionId) override { return ++asked == 2; }
};

TEST(StripsWorld, FailureHookIsAskedOncePerApplicableStart) {
  CountingFailures world(tower().grounded);
  EXPECT_EQ(world.start(tower().action("place(red,target)")), bt::Status::Failure);
  EXPECT_EQ(world.asked, 0);
  const auto pick = tower().action("pick(red,table)");
  ASSERT_EQ(world.start(pick), bt::Status::Running);
  EXPECT_EQ(world.asked, 1);
  world.advance();
  EXPECT_EQ(world.resume(pick), bt::Status::Success);
  const auto place = tower().action("place(red,target)");
  ASSERT_EQ(world.start(place), bt::Status::Running);  // the hook says this run fails
  EXPECT_EQ(world.asked, 2);
  const auto before = world.state();
  world.advance();
  EXPECT_EQ(world.resume(place), bt::Status::Failure);
  EXPECT_EQ(world.state(), before);
  EXPECT_EQ(world.executed(), std::vector<model::ActionId>{pick});
}

// The default tick budget follows the task: a multiple of the ticks to the goal in the
// undisturbed symbolic world, but never under the flat limit it replaced.
TEST(TaskMaxTicks, AMultipleOfTheSymbolicTicksToTheGoalAndNeverBelowTheFlatLimit) {
  const bt::Tree tree =
      tower().tree(testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
  EXPECT_EQ(sim::task_max_ticks(tree, tower().grounded), sim::kMinMaxTicks);  // 9 actions, about 100 ticks
  // The same plan with every action 200 ticks long: far over the flat limit.
  model::Grounded slow = tower().grounded;
  for (auto& a : slow.actions) a.duration_ticks = 200;
  sim::SymbolicWorld world(slow);
  const sim::EpisodeResult r = sim::run_episode(tree, world, sim::EpisodeOptions{}, model::CostWeights{});
  ASSERT_EQ(r.outcome, sim::Outcome::Timeout);  // what the flat 1000 did to it
  sim::EpisodeOptions unlimited;
  unlimited.max_ticks = 100000;
  const sim::EpisodeResult full = sim::run_episode(tree, world, unlimited, model::CostWeights{});
  ASSERT_EQ(full.outcome, sim::Outcome::Success);
  EXPECT_EQ(sim::task_max_ticks(tree, slow), sim::kBudgetMargin * full.ticks);
  // A tree that never reaches the goal gets the flat limit.
  EXPECT_EQ(sim::task_max_ticks(tower().tree("s( place(red,target) )"), tower().grounded), sim::kMinMaxTicks);
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

bt::Status run_to_end(sim::SymbolicWorld& world, model::ActionId action) {
  bt::Status s = world.start(action);
  for (int i = 0; i < 20 && s == bt::Status::Running; ++i) {
    world.advance();
    s = world.resume(action);
  }
  return s;
}

// A goal that is no conjunction is a derived atom (docs/ARCHITECTURE.md, "ADL", Goals): the world
// has no bookkeeping action to run for it, and its goal test follows the formula.
TEST(SymbolicWorld, DisjunctiveGoalNeedsNoActionOfItsOwn) {
  const auto loaded = model::load_pddl_text(
      "(define (domain d) (:requirements :adl) (:predicates (ready) (done))\n"
      " (:action a :parameters () :precondition (ready) :effect (and (done) (not (ready)))))\n",
      "d.pddl", "(define (problem t) (:domain d) (:init (ready)) (:goal (or (ready) (done))))\n", "t.pddl");
  ASSERT_TRUE(loaded.domain) << loaded.diagnostics.front().str();
  const auto ground = model::ground(*loaded.domain);
  ASSERT_TRUE(ground.grounded);
  const model::Grounded& g = *ground.grounded;
  ASSERT_EQ(g.action_count(), 1u);  // `a` alone: no reach-goal
  sim::SymbolicWorld world(g);
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    world.reset(seed);
    EXPECT_TRUE(world.goal_reached());
    EXPECT_EQ(run_to_end(world, 0), bt::Status::Success) << world.last_failure();
    EXPECT_TRUE(world.goal_reached());  // by (done) now
  }
  world.set_action_failure_probability(1.0);
  world.reset(0);
  EXPECT_EQ(run_to_end(world, 0), bt::Status::Failure);
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

// The measure skips quiet ticks and bounds the ticks evaluated, not the ticks passed: a tree of
// very slow actions gets its 5x budget (it once fell back to the flat 1000 past 100,000 ticks, so
// `run` timed a working tree out).
TEST(TaskMaxTicks, MeasuresPlansOfVerySlowActions) {
  const bt::Tree tree =
      tower().tree(testing::slurp(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome"));
  model::Grounded slow = tower().grounded;
  for (auto& a : slow.actions) a.duration_ticks = 1'000'000;
  const std::optional<std::uint64_t> ticks = sim::ticks_to_goal(tree, slow);
  ASSERT_TRUE(ticks);
  EXPECT_GT(*ticks, 8'000'000u);  // 8 actions of a million ticks
  EXPECT_EQ(sim::task_max_ticks(tree, slow), sim::kBudgetMargin * *ticks);
  EXPECT_FALSE(sim::ticks_to_goal(tower().tree("s( place(red,target) )"), tower().grounded));
}

// ---- the hand's place times each run (docs/ARCHITECTURE.md "Symbolic timings from the hand's
// place"): these fail where an action's timing is fixed per ground action. ----

// Drives one action as a tree does: started, resumed each tick, `halt_after` ticks after its
// effects hold (`effect`) halted (-1: resumed until it returns Success). Returns the ticks from
// its start until its effects hold.
int run_action(sim::SymbolicWorld& world, const char* action, const char* effect, int halt_after = -1) {
  const bt::LeafId a = tower().action(action);
  const model::LiteralId e = tower().literal(effect);
  EXPECT_EQ(world.start(a), bt::Status::Running);
  int ticks = 0, effects_at = -1;
  for (int tick = 1; tick < 200; ++tick) {
    world.advance();
    if (effects_at < 0 && world.holds(e)) effects_at = tick;
    if (halt_after >= 0 && effects_at >= 0 && tick == effects_at + halt_after) {
      world.halt(a);
      return effects_at;
    }
    if (world.resume(a) != bt::Status::Running) return effects_at;
    ticks = tick;
  }
  ADD_FAILURE() << action << " still running after " << ticks << " ticks";
  return effects_at;
}

// A reactive tree halts pick at the grasp; place then first lifts the brick from there (the physics
// world's transit_above rises first): the whole lift, or what a later halt left of it.
TEST(SymbolicWorld, AHaltedPicksLiftAddsToThePlacesTime) {
  sim::SymbolicWorld world(tower().grounded);
  const model::ActionTiming pick = world.timing(tower().action("pick(red,table)"));
  const model::ActionTiming place = world.timing(tower().action("place(red,target)"));
  const int lift = pick.duration - pick.effects;
  ASSERT_GT(lift, 2);
  // pick ran to Success: the hand waits at carry height above red, as the timing assumes.
  world.reset();
  EXPECT_EQ(run_action(world, "pick(red,table)", "holding(red)"), pick.effects);
  const int after_success = run_action(world, "place(red,target)", "on(red,target)");
  EXPECT_EQ(after_success, place.effects);
  // Halted at the grasp: the place lifts the brick the whole way first.
  world.reset();
  run_action(world, "pick(red,table)", "holding(red)", 0);
  EXPECT_EQ(run_action(world, "place(red,target)", "on(red,target)"), after_success + lift);
  // Halted two ticks into the lift: less of it is left.
  world.reset();
  run_action(world, "pick(red,table)", "holding(red)", 2);
  const int partway = run_action(world, "place(red,target)", "on(red,target)");
  EXPECT_GT(partway, after_success);
  EXPECT_LT(partway, after_success + lift);
  // A place halted at its release leaves the hand down there too: the next pick rises first.
  const model::ActionTiming pick_green = world.timing(tower().action("pick(green,table)"));
  world.reset();
  run_action(world, "pick(red,table)", "holding(red)");
  run_action(world, "place(red,target)", "on(red,target)", 0);
  const int retreat = place.duration - place.effects;
  EXPECT_EQ(run_action(world, "pick(green,table)", "holding(green)"), pick_green.effects + retreat);
  // Unit timings given: every run takes its tick, wherever the hand is.
  testing::one_tick_actions(world).reset();
  run_action(world, "pick(red,table)", "holding(red)", 0);
  EXPECT_EQ(run_action(world, "place(red,target)", "on(red,target)"), 1);
}

// The first pick starts from the gripper's home (the scene's origin at carry height), not from
// above the brick's goal tower: with tower3's target moved off the origin, they differ.
TEST(SymbolicWorld, AFirstPickFromHomeTakesTheHomeDistance) {
  std::string text = testing::slurp(testing::source_path("domains/tower3.yaml"));
  const std::string spot = "at: [0.0, 0.0, 0]";
  ASSERT_NE(text.find(spot), std::string::npos);
  text.replace(text.find(spot), spot.size(), "at: [0.10, 0.10, 0]");
  auto loaded = model::load_domain_text(text, "tower3-off-origin.yaml");
  ASSERT_TRUE(loaded.domain);
  auto g = model::ground(*loaded.domain);
  ASSERT_TRUE(g.grounded);
  const auto scene = sim::physics::parse_scene_config(*loaded.domain);
  ASSERT_TRUE(scene.config);
  const sim::physics::GripperConfig& gripper = scene.config->gripper;
  const auto ticks = [](double seconds) { return static_cast<int>(std::ceil(seconds / bt::kTickSeconds - 1e-9)); };
  // red starts at (0.05, -0.0866): 0.1 m from home, 0.193 m from the target.
  const int from_home = ticks(sim::physics::motion_seconds(gripper, std::hypot(0.05, -0.0866), 0.0, false));
  const int from_goal = ticks(sim::physics::motion_seconds(gripper, std::hypot(0.05, -0.1866), 0.0, false));
  ASSERT_LT(from_home, from_goal);
  sim::SymbolicWorld world(*g.grounded);
  const bt::LeafId pick = g.grounded->vocabulary.find("pick(red,table)")->leaf;
  const model::LiteralId holding = g.grounded->vocabulary.find("holding(red)")->leaf;
  EXPECT_EQ(world.start(pick), bt::Status::Running);
  int effects_at = 0;
  while (!world.holds(holding) && effects_at < 100) {
    world.advance();
    ++effects_at;
    EXPECT_EQ(world.resume(pick), bt::Status::Running);
  }
  EXPECT_EQ(effects_at, world.timing(pick).effects - from_goal + from_home);
}

}  // namespace
}  // namespace btforge
