#pragma once
// The STRIPS world: the state is a bitset over ground literals. An action checks its
// preconditions when it starts (Failure if they do not hold), runs for its duration, then applies
// its delete and add effects. Deterministic unless disturbances are on.
#include <cstdint>
#include <random>
#include <vector>

#include "bt/world.hpp"
#include "sim/episode.hpp"
#include "model/grounding.hpp"
#include "model/state.hpp"

namespace btforge::sim {

using model::State;  // model/state.hpp

class SymbolicWorld : public EpisodeWorld {
 public:
  explicit SymbolicWorld(const model::Grounded& grounded);

  // Back to the domain's init state; disturbances draw from a generator seeded with `seed`.
  void reset(std::uint64_t seed = 0) override;
  void report(EpisodeResult& result) const override;
  void set_state(const State& state);
  const State& state() const { return state_; }
  // Probability that a running action fails at random instead of completing.
  void set_action_failure_probability(double p) { failure_probability_ = p; }

  bool evaluate(bt::LeafId condition) override;
  bt::Status start(bt::LeafId action) override;
  bt::Status resume(bt::LeafId action) override;
  void halt(bt::LeafId action) override;
  void advance() override;

  bool holds(model::LiteralId literal) const { return state_.test(static_cast<std::size_t>(literal)); }
  std::vector<model::LiteralId> unmet_goals() const;
  bool goal_reached() const;
  // Actions that completed (effects applied) since reset, in order.
  const std::vector<model::ActionId>& executed() const { return executed_; }
  std::uint64_t ticks() const { return ticks_; }

 private:
  struct Running {
    model::ActionId action;
    int remaining;
    bool done;
    bool failed;
    bool started_this_tick;
  };
  Running* find_running(model::ActionId action);

  const model::Grounded& grounded_;
  State state_;
  std::vector<Running> running_;
  std::vector<model::ActionId> executed_;
  std::uint64_t ticks_ = 0;
  double failure_probability_ = 0.0;
  std::mt19937_64 rng_;
};

}  // namespace btforge::sim
