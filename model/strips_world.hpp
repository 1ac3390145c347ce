#pragma once
// The STRIPS semantics of ticking a tree: a bt::World over a grounded task's state. An action
// checks its preconditions when it starts (Failure if they do not hold), runs for its duration,
// then applies its delete and add effects. Deterministic. The planner ticks its trees in it
// (planner/pabt.cpp, planner/solve.cpp); sim::SymbolicWorld (sim/symbolic_world.hpp) wraps it
// with random action failures and episodes, so both tick by the same rules.
#include <cstdint>
#include <vector>

#include "bt/world.hpp"
#include "model/grounding.hpp"
#include "model/state.hpp"

namespace btforge::model {

class StripsWorld : public bt::World {
 public:
  explicit StripsWorld(const Grounded& grounded);

  // Back to the task's init state, nothing running, nothing executed, tick 0.
  void reset();
  void set_state(const State& state) { state_ = state; }
  const State& state() const { return state_; }

  bool evaluate(bt::LeafId condition) final { return holds(condition); }
  bt::Status start(bt::LeafId action) final;
  bt::Status resume(bt::LeafId action) final;
  void halt(bt::LeafId action) final;
  void advance() final;

  bool holds(LiteralId literal) const { return state_.test(static_cast<std::size_t>(literal)); }
  std::vector<LiteralId> unmet_goals() const;
  bool goal_reached() const;
  // Actions that completed (effects applied) since reset, in order.
  const std::vector<ActionId>& executed() const { return executed_; }
  std::uint64_t ticks() const { return ticks_; }
  const Grounded& grounded() const { return grounded_; }

 protected:
  // Asked once per start of an applicable action: true makes this run end in Failure, without
  // effects, when its duration is over. Never asked for an action whose preconditions fail, so
  // a world that draws random numbers here draws one per applicable start, in tick order.
  virtual bool fails_on_start(ActionId) { return false; }

 private:
  struct Running {
    ActionId action;
    int remaining;
    bool done;
    bool failed;
    bool started_this_tick;
  };
  Running* find_running(ActionId action);

  const Grounded& grounded_;
  State state_;
  std::vector<Running> running_;
  std::vector<ActionId> executed_;
  std::uint64_t ticks_ = 0;
};

}  // namespace btforge::model
