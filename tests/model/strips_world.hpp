#pragma once
// A minimal STRIPS world over a Grounded domain, for checking the shipped solution trees
// without depending on btforge/sim/: an action checks its preconditions when it starts, runs for its
// duration in ticks, then applies del and add effects.
#include <map>
#include <vector>

#include "btforge/bt/world.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::model::testing {

class StripsWorld : public bt::World {
 public:
  explicit StripsWorld(const Grounded& g) : g_(g), state_(g.literal_count(), 0) {
    for (LiteralId l : g.init) state_[l] = 1;
  }
  bool evaluate(bt::LeafId c) override { return state_[c] != 0; }
  bt::Status start(bt::LeafId a) override {
    for (LiteralId l : g_.action(a).pre)
      if (!state_[l]) return bt::Status::Failure;
    running_[a] = g_.action(a).duration_ticks;
    return bt::Status::Running;
  }
  bt::Status resume(bt::LeafId a) override {
    auto it = running_.find(a);
    if (it == running_.end()) return bt::Status::Failure;
    if (it->second > 0) return bt::Status::Running;
    running_.erase(it);
    return bt::Status::Success;
  }
  void halt(bt::LeafId a) override { running_.erase(a); }
  void advance() override {
    for (auto& [a, left] : running_) {
      if (left <= 0 || --left > 0) continue;
      const GroundAction& ga = g_.action(a);
      for (LiteralId l : ga.del) state_[l] = 0;
      for (LiteralId l : ga.add) state_[l] = 1;
      ++completed;
    }
  }
  bool goal_reached() const {
    for (LiteralId l : g_.goal)
      if (!state_[l]) return false;
    return true;
  }
  int completed = 0;

 private:
  const Grounded& g_;
  bt::IdVector<char, LiteralId> state_;
  std::map<bt::LeafId, int> running_;
};

}  // namespace btforge::model::testing
