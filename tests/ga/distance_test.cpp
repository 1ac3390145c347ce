#include <gtest/gtest.h>

#include "btforge/ga/distance.hpp"
#include "btforge/ga/evaluation.hpp"
#include "ga_fixture.hpp"
#include "btforge/model/state.hpp"
#include "btforge/sim/symbolic_world.hpp"

namespace btforge::ga {
namespace {

using testing::tower;

// Condition leaves are literal ids, action leaves action ids (btforge/bt/vocabulary.hpp).
bt::LeafId leaf(const std::string& name) {
  const auto node = tower().grounded.vocabulary.find(name);
  if (!node) throw std::runtime_error("no leaf " + name);
  return node->leaf;
}

// The measure of a world put in `state`, as the evaluator asks it after an episode.
Distance distance_of(const model::State& state) {
  sim::SymbolicWorld world(tower().grounded);
  world.set_state(state);
  sim::EpisodeResult result;
  world.report(result);
  return (*relaxed_plan_distance(tower().grounded)())(world, result);
}

// The GA's distance part of the cost with the default weights: 100 per goal literal unmet or out
// of order, 10 per relaxed-plan action.
double weighted(const model::State& state) {
  sim::SymbolicWorld world(tower().grounded);
  world.set_state(state);
  const Distance d = distance_of(state);
  return 100.0 * (static_cast<double>(world.unmet_goals().size()) + d.out_of_order_goals) + 10.0 * d.relaxed_plan;
}

// A world that keeps its state to itself, as the physics world does: the measure asks its
// conditions.
class OpaqueWorld : public sim::SymbolicWorld {
 public:
  using SymbolicWorld::SymbolicWorld;
  const SymbolicWorld* symbolic() const override { return nullptr; }
};

TEST(Distance, AWorldWithoutASymbolicStateIsMeasuredByItsConditions) {
  model::State s = model::initial_state(tower().grounded);
  for (const char* step : {"", "pick(red,table)", "place(red,target)", "pick(green,table)"}) {
    if (*step) model::apply(tower().grounded, leaf(step), s);
    OpaqueWorld world(tower().grounded);
    world.set_state(s);
    sim::EpisodeResult result;
    world.report(result);
    const Distance opaque = (*relaxed_plan_distance(tower().grounded)())(world, result);
    EXPECT_EQ(opaque.relaxed_plan, distance_of(s).relaxed_plan) << step;
    EXPECT_EQ(opaque.out_of_order_goals, distance_of(s).out_of_order_goals) << step;
    result.outcome = sim::Outcome::Error;
    EXPECT_EQ((*relaxed_plan_distance(tower().grounded)())(world, result).relaxed_plan,
              static_cast<double>(tower().grounded.actions.size()))
        << "a fault is as far as it gets";
  }
}

TEST(Distance, FallsWithEveryStepOfThePlanAndIsZeroAtTheGoal) {
  const model::Grounded& g = tower().grounded;
  model::State s = model::initial_state(g);
  EXPECT_EQ(distance_of(s).relaxed_plan, 2.0);  // pick red, place it on the target
  double last = weighted(s);
  for (const char* step : {"pick(red,table)", "place(red,target)", "pick(green,table)", "place(green,red)",
                           "press(green,red)", "pick(blue,table)", "place(blue,green)", "press(blue,green)"}) {
    const model::ActionId a = leaf(step);
    ASSERT_TRUE(model::applicable(g, a, s)) << step;
    model::apply(g, a, s);
    EXPECT_EQ(distance_of(s).out_of_order_goals, 0.0) << step;
    EXPECT_LT(weighted(s), last) << step;
    last = weighted(s);
  }
  EXPECT_EQ(last, 0.0);
}

TEST(Distance, AGoalStackedBeforeTheOneBelowItIsOutOfOrder) {
  // Green on red while red is still on the table: on(green,red) holds, on(red,target) does not.
  model::State s = model::initial_state(tower().grounded);
  s.reset(bt::to_index(leaf("on(green,table)")));
  s.reset(bt::to_index(leaf("clear(red)")));
  s.set(bt::to_index(leaf("on(green,red)")));
  EXPECT_EQ(distance_of(s).out_of_order_goals, 1.0);
}

TEST(Distance, ARandomTreeThatPicksTheFirstBrickCostsLessThanOneThatDoesNothing) {
  // Under the thesis's cost alone both leave five goal literals unmet: the same cost but for
  // one node. The distance term is the gradient between them.
  const bt::Tree nothing = tower().tree("s( hand_empty holding(red) )");
  const bt::Tree picks = tower().tree("s( hand_empty pick(red,table) )");
  EvaluationBatch batch;
  batch.tasks.push_back({tower().text(nothing), nothing, 0, 1});
  batch.tasks.push_back({tower().text(picks), picks, 0, 1});
  const WorldFactory worlds = [] { return std::make_unique<sim::SymbolicWorld>(tower().grounded); };
  LocalEvaluator with(worlds, {tower().domain.cost, 1000, sim::Until::Status, nullptr, 10.0}, 1,
                      relaxed_plan_distance(tower().grounded));
  const auto samples = with.evaluate(batch, {});
  EXPECT_NEAR(samples.at(0).at(0).cost - samples.at(1).at(0).cost, 10.0, 1e-9);  // one relaxed step
  // Weight 0 is the thesis's cost.
  LocalEvaluator without(worlds, {tower().domain.cost, 1000, sim::Until::Status, nullptr, 0.0}, 1,
                         relaxed_plan_distance(tower().grounded));
  const auto plain = without.evaluate(batch, {});
  EXPECT_NEAR(plain.at(0).at(0).cost, plain.at(1).at(0).cost, 1e-9);
}

TEST(Distance, TheSolutionCostsItsNodesOnly) {
  const bt::Tree t = tower().solution();
  EvaluationBatch batch;
  batch.tasks.push_back({tower().text(t), t, 0, 1});
  LocalEvaluator evaluator([] { return std::make_unique<sim::SymbolicWorld>(tower().grounded); },
                           {tower().domain.cost, 1000, sim::Until::Status, nullptr, 10.0}, 1,
                           relaxed_plan_distance(tower().grounded));
  EXPECT_NEAR(evaluator.evaluate(batch, {}).at(0).at(0).cost, 0.1 * static_cast<double>(t.size()), 1e-9);
}

// A world whose bricks end 200 mm from their goal poses, whatever the tree did: the physics
// world's pose error, in a test that cannot build one.
class PosedWorld : public OpaqueWorld {
 public:
  using OpaqueWorld::OpaqueWorld;
  void report(sim::EpisodeResult& result) const override {
    OpaqueWorld::report(result);
    result.goal_error_mm = 200.0;
  }
};

TEST(Distance, BelowTheGoalThePoseErrorCountsAtItsShare) {
  EvaluationBatch batch;
  const bt::Tree partial = tower().tree("f( place(red,target) pick(red,table) )");
  const bt::Tree solution = tower().solution();
  batch.tasks.push_back({tower().text(partial), partial, 0, 1});
  batch.tasks.push_back({tower().text(solution), solution, 0, 1});
  const auto cost_with = [&](double pose_weight) {
    LocalEvaluator evaluator([] { return std::make_unique<PosedWorld>(tower().grounded); },
                             {tower().domain.cost, 1000, sim::Until::Status, nullptr, 10.0, pose_weight}, 1,
                             relaxed_plan_distance(tower().grounded));
    const auto r = evaluator.evaluate(batch, {});
    return std::make_pair(r.at(0).at(0).cost, r.at(1).at(0).cost);
  };
  const auto [partial_full, solution_full] = cost_with(1.0);
  const auto [partial_share, solution_share] = cost_with(0.05);
  EXPECT_NEAR(partial_full - partial_share, 0.95 * 200.0, 1e-9);
  // The tree that reaches the goal pays the cost's own weight: the planner's tree stays the one
  // to beat.
  EXPECT_NEAR(solution_share, 200.0 + 0.1 * static_cast<double>(solution.size()), 1e-9);
  EXPECT_EQ(solution_full, solution_share);
}

}  // namespace
}  // namespace btforge::ga
