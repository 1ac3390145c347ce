#pragma once
// How far an episode's final world is from the goal, beyond the unmet goal literals of the
// thesis's cost: the gradient that lets evolution from random trees make progress
// (docs/ARCHITECTURE.md, "GA: a cost with a gradient"). Both parts are 0 whenever the goal holds,
// so a tree that reaches the goal costs exactly the thesis's cost. (The evaluator also leaves the
// per-node weight out for a tree that does not reach the goal: see btforge/ga/evaluation.cpp.)
#include <functional>
#include <memory>

#include "btforge/model/grounding.hpp"
#include "btforge/sim/episode.hpp"

namespace btforge::ga {

struct Distance {
  // Goal literals that hold but come after an unmet one in the planner's goal order (a brick
  // stacked on a tower not yet pressed): they must be undone, so they count as unmet
  // (CostWeights::per_unmet_goal each).
  double out_of_order_goals = 0.0;
  // Actions of a relaxed plan from the final state to the first unmet goal literal of the
  // planner's goal order (GaConfig::distance_weight each).
  double relaxed_plan = 0.0;
};

class GoalDistance {
 public:
  virtual ~GoalDistance() = default;
  // Called once per episode, after sim::run_episode, on the thread that ran it (which may ask
  // the world's conditions).
  virtual Distance operator()(sim::EpisodeWorld& world, const sim::EpisodeResult& result) = 0;
};

// Builds one measure per evaluation thread (measures keep scratch space and are not shared).
using DistanceFactory = std::function<std::unique_ptr<GoalDistance>()>;

// A goal agenda's progress: the goal literals out of PA-BT's goal order (btforge/planner/analysis/goal_order.hpp,
// from init) and the number of actions of FF's relaxed plan (btforge/planner/heuristics/relaxed.hpp) from the final
// state to the first unmet goal literal of that order (the number of ground actions for a literal
// the relaxation proves unreachable). The final state is the symbolic world's own
// (EpisodeWorld::symbolic), or in any other world what its conditions say (the physics world's
// geometric tests, which agree with the symbolic world by the action contract): the bricks' pose
// error alone does not see a brick picked up or pressed. An episode that ended in a fault is
// measured as far as the relaxation can be. `grounded` must outlive the factory and its measures.
DistanceFactory relaxed_plan_distance(const model::Grounded& grounded);

}  // namespace btforge::ga
