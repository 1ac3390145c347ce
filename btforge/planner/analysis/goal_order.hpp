#pragma once
// Goal ordering before expansion (beyond the ICRA 2019 paper, whose fixed goal order is what
// makes published PA-BT oscillate on the Sussman anomaly): a graph with an edge g -> h when
// achieving g breaks h, so g must be achieved first; sorted topologically, cycles broken
// deterministically (by the order the goals were given). Towers come out bottom-up: achieving
// on(b,c) needs holding(b), which cannot hold while on(a,b) does.
//
// "a breaks h" (a single action): h does not hold after a whenever a applies: a deletes h
// without adding it, or adds or needs a literal mutex with h. "achieving g breaks h": every
// usable achiever of g breaks h, or needs a precondition p (false now, when a state is given)
// every achiever of which breaks h.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/planner/analysis/mutex.hpp"
#include "btforge/model/state.hpp"

namespace btforge::planner {

class ThreatModel {
 public:
  ThreatModel(const model::Grounded& grounded, const Mutexes& mutexes, const std::vector<char>& usable);

  bool action_breaks(model::ActionId a, model::LiteralId h) const;
  // Every usable achiever of g needs a precondition mutex with h: while h is kept true, g
  // cannot be achieved (even when the achiever would restore h afterwards).
  bool blocked_while(model::LiteralId g, model::LiteralId h) const;
  // `now` may be null (then every precondition counts as possibly false). With `direct_only`,
  // only the achievers themselves count (no look through their preconditions).
  bool breaks(model::LiteralId g, model::LiteralId h, const model::State* now = nullptr,
              bool direct_only = false) const;

 private:
  bool all_achievers_break(model::LiteralId p, model::LiteralId h) const;
  const model::Grounded& g_;
  const Mutexes& mutexes_;
  bt::IdSpan<char, model::ActionId> usable_;
  mutable std::unordered_map<std::uint64_t, bool> memo_;
};

struct GoalOrder {
  std::vector<model::LiteralId> order;                               // achieve in this order
  std::vector<std::pair<model::LiteralId, model::LiteralId>> edges;  // (g, h): g breaks h
  std::size_t cycles_broken = 0;                                     // edges dropped to break cycles
};

// Orders `literals` (given order = tie-break and cycle-break order). Uses Boost.Graph for the
// strong components and the topological sort.
GoalOrder order_literals(const ThreatModel& threats, const std::vector<model::LiteralId>& literals,
                         const model::State* now);

}  // namespace btforge::planner
