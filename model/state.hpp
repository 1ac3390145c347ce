#pragma once
// The STRIPS state of a grounded task and its operations: a bitset over ground literals, whether
// an action applies, applying it, the initial state. The planner, the worlds and the GA all work
// on it (docs/ARCHITECTURE.md, "Data flow").
#include <cstdint>

#include <boost/dynamic_bitset.hpp>

#include "model/grounding.hpp"

namespace btforge::model {

using State = boost::dynamic_bitset<std::uint64_t>;

// Whether the preconditions of `action` hold in `state`.
bool applicable(const Grounded& grounded, ActionId action, const State& state);
// The state after applying `action`'s del then add effects.
void apply(const Grounded& grounded, ActionId action, State& state);
State initial_state(const Grounded& grounded);

}  // namespace btforge::model
