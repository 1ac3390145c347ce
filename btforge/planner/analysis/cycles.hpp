#pragma once
// Strong components of the literal/achiever graph: an edge c -> p when some usable achiever of
// c needs p. Backchaining walks this graph, so a literal can only come back as its own subgoal
// (an expansion cycle: holding(x) -> on(x,s) -> holding(x)) inside a non-trivial component. The
// expander cuts such alternatives (a precondition that an ancestor is already achieving) and
// uses the component to say so in its reasons.
#include <cstdint>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::planner {

class Cycles {
 public:
  Cycles() = default;
  // `usable[a]` != 0 for actions the planner may use (others add no edges).
  Cycles(const model::Grounded& grounded, const std::vector<char>& usable);

  std::int32_t component(model::LiteralId l) const { return component_[l]; }
  // Whether l can come back as its own subgoal.
  bool on_cycle(model::LiteralId l) const { return cyclic_[component(l)] != 0; }
  bool same_cycle(model::LiteralId a, model::LiteralId b) const { return component(a) == component(b) && on_cycle(a); }
  std::size_t component_count() const { return cyclic_.size(); }

 private:
  bt::IdVector<std::int32_t, model::LiteralId> component_;
  bt::IdVector<char, std::int32_t> cyclic_;  // by component
};

}  // namespace btforge::planner
