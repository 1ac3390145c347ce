#pragma once
// A sequential plan turned into a reactive tree by regression (the triangle-table /
// teleo-reactive construction; "Behavior Trees in Robotics and AI", section 7.1 on
// backchaining). For plan a1..an and goal G, R_n = G and R_{i-1} = (R_i \ add(a_i)) ∪ pre(a_i):
// R_{i-1} is what must hold so that a_i..a_n reach the goal. The tree is
//
//   Fallback( Sequence(G), Sequence(R_{n-1}, a_n), ..., Sequence(R_0, a_1) )
//
// Each tick runs the action of the latest step whose regressed condition holds, so the tree
// resumes from whatever step the world is in, skips steps a disturbance did for it, and redoes
// steps a disturbance undid, as long as the state satisfies some R_i; from any such state it
// reaches the goal (executing a_{i+1} from R_i makes R_{i+1} hold, so the index only grows).
// Conditions inside a Sequence are in literal-id order.
#include <vector>

#include "bt/tree.hpp"
#include "model/grounding.hpp"

namespace btforge::planner {

// The regressed conditions R_0..R_n of `plan` for `goal` (sorted literal ids each).
std::vector<std::vector<model::LiteralId>> regress_plan(const model::Grounded& g,
                                                        const std::vector<model::LiteralId>& goal,
                                                        const std::vector<model::ActionId>& plan);
bt::Tree tree_from_plan(const model::Grounded& g, const std::vector<model::LiteralId>& goal,
                        const std::vector<model::ActionId>& plan);

}  // namespace btforge::planner
