#pragma once
// Livelock detection, shared by PA-BT's planning loop (btforge/planner/pabt/pabt.cpp) and run-time
// replanning (btforge/replan/replan.cpp): the same state after the same completed action, while the tree
// has not changed, means the tree would go round forever. The remedy is the paper's run-time
// conflict resolution: an action in the loop deleted a literal that a higher-priority part of
// the tree had achieved, so that action's subtree is moved before the part it undoes.
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"
#include "btforge/planner/pabt/expansion.hpp"

namespace btforge::planner {

class LivelockWatch {
 public:
  // The tree changed, or the world was disturbed: what was seen no longer means a loop.
  void clear();
  // Records that `done` completed, run by tree node `node` (-1 when not known), leaving `state`.
  // True when the same state followed the same action since clear(): a loop.
  bool repeats(std::int32_t node, model::ActionId done, const model::State& state);
  // After repeats() said true: tries a priority increase for the loop's actions, the latest
  // first, for each literal it deletes; true when one was made.
  bool resolve(Expander& expander, PlanTree& t, const model::Grounded& g) const;

 private:
  struct Sighting {
    model::ActionId done;
    model::State state;
    bool operator==(const Sighting& o) const { return done == o.done && state == o.state; }
  };
  struct SightingHash {
    std::size_t operator()(const Sighting& s) const;
  };
  // Whole states, not their hashes: a collision must not look like a loop (two single-literal
  // states of 200 literals collided under the hash this replaced, tests/planner/livelock_test.cpp).
  std::unordered_map<Sighting, std::size_t, SightingHash> seen_;  // -> index into log_
  std::vector<std::pair<std::int32_t, model::ActionId>> log_;     // (node, action) since clear()
  std::size_t loop_start_ = 0;                                    // log_ index of the repeated state's first sighting
};

}  // namespace btforge::planner
