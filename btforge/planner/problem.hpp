#pragma once
// What the planner is asked to do (OMPL's ProblemDefinition): reach the goal literals
// of a grounded domain from an initial state.
#include <vector>

#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"

namespace btforge::planner {

struct Problem {
  const model::Grounded* grounded = nullptr;  // must outlive the planner and its results
  model::State init;                          // one bit per ground literal
  std::vector<model::LiteralId> goal;         // in the order the domain file lists them

  // The domain's own init and goal.
  static Problem from_grounded(const model::Grounded& grounded) {
    Problem p;
    p.grounded = &grounded;
    p.init = model::initial_state(grounded);
    p.goal = grounded.goal;
    return p;
  }
};

}  // namespace btforge::planner
