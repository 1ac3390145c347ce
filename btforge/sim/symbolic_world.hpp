#pragma once
// The STRIPS world of episodes: model::StripsWorld's ticking rules (btforge/model/strips_world.hpp) plus
// random action failures drawn from the episode's seed, the default timings of the skills'
// actions derived from the scene (default_timings below), and the episode report. Deterministic unless disturbances are
// on.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"
#include "btforge/model/strips_world.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/skill_timing.hpp"

namespace btforge::sim {

using model::State;  // btforge/model/state.hpp

// Ticks of a ground action in the symbolic world (the action contract's C3): a declared
// `duration: d` is {d, d}; an action the domain's `physics:` section binds to a skill takes what
// that skill takes in the physics world, derived from the scene's distances, heights and speeds
// (btforge/sim/skill_timing.hpp), its effects at the grasp, release or merge and its Success
// after the lift or retreat (docs/ARCHITECTURE.md "The action contract, as the worlds implement
// it"; `bench_conformance calibrate` measures them against physics); any other, and every action
// of a domain whose physics: section does not read, one tick. The skill's ticks here are those
// from where the plan's order leaves the hand; SymbolicWorld times each run of it from where the
// hand is when it starts (physics::HandClock).
std::vector<model::ActionTiming> default_timings(const model::Grounded& grounded);

// EpisodeOptions::stop_interval for a symbolic episode that is polled for a stop (the GA's): a tick
// takes tens of nanoseconds here, so polling this seldom costs nothing and still answers a Ctrl-C
// within a millisecond or so.
inline constexpr std::uint64_t kSymbolicStopInterval = 4096;

class SymbolicWorld : public EpisodeWorld {
 public:
  explicit SymbolicWorld(const model::Grounded& grounded,
                         model::EffectTiming timing = model::EffectTiming::AtCompletion)
      : strips_(grounded, timing) {
    init_timings(grounded);
    strips_.set_executed_limit(kListedActions);
  }

  // Back to the domain's init state; disturbances draw from a generator seeded with `seed`.
  void reset(std::uint64_t seed = 0) override;
  void report(EpisodeResult& result) const override;
  // Nothing changes here but through an action.
  bool quiescent() const override { return true; }
  const SymbolicWorld* symbolic() const override { return this; }
  void set_state(const State& state) { strips_.set_state(state); }
  const State& state() const { return strips_.state(); }
  // Probability that a running action fails at random instead of completing.
  void set_action_failure_probability(double p) { strips_.failure_probability = p; }
  void set_effect_timing(model::EffectTiming timing) { strips_.set_effect_timing(timing); }
  // Timings given fix each action's (a declared or unit timing): the hand's place no longer times them.
  void set_timings(std::vector<model::ActionTiming> timings) {
    strips_.set_timings(std::move(timings));
    strips_.clock.reset();
  }
  const std::vector<model::ActionTiming>& timings() const { return strips_.timings(); }
  // An action's timing where the plan's order leaves the hand (default_timings); a run of it is
  // timed from where the hand is when it starts (hand_clock()).
  const model::ActionTiming& timing(model::ActionId a) const { return strips_.timings()[bt::to_index(a)]; }
  // The gripper the skills' actions are timed by (physics::HandClock); none without a scene's
  // skills or after set_timings.
  const physics::HandClock* hand_clock() const { return strips_.clock ? &*strips_.clock : nullptr; }
  // model::StripsWorld::quiet_ticks and skip: ticks an episode may jump over exactly.
  std::uint64_t quiet_ticks() const { return strips_.quiet_ticks(); }
  void skip(std::uint64_t ticks) { strips_.skip(ticks); }
  std::uint64_t skip_quiet_ticks(std::uint64_t most) override { return strips_.skip_quiet(most); }
  std::string last_failure() const { return strips_.last_failure(); }

  bool evaluate(bt::LeafId condition) override { return strips_.holds(condition); }
  bt::Status start(bt::LeafId action) override { return strips_.start(action); }
  bt::Status resume(bt::LeafId action) override { return strips_.resume(action); }
  void halt(bt::LeafId action) override { strips_.halt(action); }
  void advance() override { strips_.advance(); }

  bool holds(model::LiteralId literal) const { return strips_.holds(literal); }
  std::vector<model::LiteralId> unmet_goals() const { return strips_.unmet_goals(); }
  bool goal_reached() const { return strips_.goal_reached(); }
  // Actions that completed (effects applied) since reset, in order: the first kListedActions.
  const std::vector<model::ActionId>& executed() const { return strips_.executed(); }
  // All of them, and the latest (-1 when none).
  std::uint64_t executed_count() const { return strips_.executed_count(); }
  model::ActionId last_executed() const { return strips_.last_executed(); }
  std::uint64_t ticks() const { return strips_.ticks(); }

 private:
  // The STRIPS rules with a seeded failure draw per applicable start (sim::action_failure_draw,
  // the physics world's too).
  class Failing final : public model::StripsWorld {
   public:
    using model::StripsWorld::StripsWorld;
    double failure_probability = 0.0;
    std::uint64_t episode_seed = 0;  // as after reset(0)
    std::uint64_t starts = 0;        // applicable starts since reset
    // Times each skill's run from the hand's place (C3, docs/ARCHITECTURE.md "Symbolic timings
    // from the hand's place").
    std::optional<physics::HandClock> clock;

   private:
    bool fails_on_start(model::ActionId) override;
    bool times_run(model::ActionId a, model::ActionTiming& timing) override { return clock && clock->start(a, timing); }
    void run_ended(model::ActionId a, int advances, bool applied) override {
      if (clock) clock->end(a, advances, applied);
    }
  };
  void init_timings(const model::Grounded& grounded);
  Failing strips_;
};

// The tick budget of an episode of `tree` when none is given (`--max-ticks`): kBudgetMargin
// times the ticks it takes to the goal in the undisturbed symbolic world, that is the plan's
// length in the skills' runs in this scene (physics::HandClock); never less than kMinMaxTicks,
// and kMinMaxTicks when the tree does not reach the goal there. The margin: undisturbed, the
// symbolic world takes physics' ticks (each run timed from the hand's place: mixed16's 44
// actions take 751 ticks in both, bench/RESULTS.md "Symbolic timings from the hand's place"),
// but every drop or knock repeats a carry (with drops 0.2 and knocks 0.3, episodes of up to
// 1,189 ticks, which a flat 1000 would time out).
inline constexpr std::uint64_t kMinMaxTicks = 1000;
inline constexpr std::uint64_t kBudgetMargin = 5;
std::uint64_t task_max_ticks(const bt::Tree& tree, const model::Grounded& grounded);
// The ticks `tree` takes to the goal in the undisturbed symbolic world (as above); nullopt when
// it does not reach it within 100 x kMinMaxTicks evaluated ticks.
std::optional<std::uint64_t> ticks_to_goal(const bt::Tree& tree, const model::Grounded& grounded);

}  // namespace btforge::sim
