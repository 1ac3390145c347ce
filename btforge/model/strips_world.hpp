#pragma once
// The STRIPS semantics of ticking a tree: a bt::World over a grounded task's state, following the
// action contract (docs/ARCHITECTURE.md, "The action contract, as the worlds implement it"):
//   C1 start checks the preconditions; a failed start returns Failure and changes nothing.
//   C2 one agent: a start while another action runs does not stop it (the executor halts what
//      the tick did not reach); if two are still running at advance(), the later one fails.
//   C3 an action's effects become true after its timing's `effects` ticks (EffectTiming::
//      AtCompletion: at that advance(); AtSuccess: in the resume that returns Success), and it
//      returns Success once `duration` ticks have passed.
//   C4 a halt before the effects cancels the action without effect; later, it changes nothing.
//   C5 a run that fails (fails_on_start, one agent) returns Failure, without effects.
// Deterministic. The planner ticks its trees in it (btforge/planner/pabt/pabt.cpp, btforge/planner/solve.cpp);
// sim::SymbolicWorld (btforge/sim/symbolic_world.hpp) wraps it with random action failures, calibrated
// timings and episodes, so both tick by the same rules.
#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "btforge/bt/world.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"

namespace btforge::model {

// When a completed action's effects become visible to the tree.
//   AtCompletion: at the end of the tick it completes in (advance), so the tree sees them the
//                 next tick, when the action returns Success (a robot: the brick is placed, the
//                 skill reports on the next tick). btforge's canonical timing.
//   AtSuccess:    inside the resume that returns Success (BehaviorTree.CPP: effects are in the
//                 world when the node returns SUCCESS).
enum class EffectTiming { AtCompletion, AtSuccess };

// An action's life in ticks, counted in advance() calls from the one that ends its start tick:
// its effects apply at advance number `effects`, it returns Success at the first resume after
// advance number `duration` (1 <= effects <= duration). A declared `duration: d` is {d, d}.
struct ActionTiming {
  int effects = 1;
  int duration = 1;
};

class StripsWorld : public bt::World {
 public:
  explicit StripsWorld(const Grounded& grounded, EffectTiming timing = EffectTiming::AtCompletion);

  // Back to the task's init state, nothing running, nothing executed, tick 0.
  void reset();
  // The state's atoms decide: each negated literal is set to the opposite of its atom, then the
  // derived literals are recomputed from the basic ones (btforge/model/axioms.hpp). So a caller
  // may change an atom alone (a sensor reading) and every condition follows.
  void set_state(const State& state);
  const State& state() const { return state_; }
  void set_effect_timing(EffectTiming timing) { effect_timing_ = timing; }
  EffectTiming effect_timing() const { return effect_timing_; }
  // One timing per ground action (default: each action's duration_ticks, at least 1, for both).
  void set_timings(std::vector<ActionTiming> timings);
  const std::vector<ActionTiming>& timings() const { return timings_; }

  bool evaluate(bt::LeafId condition) final { return holds(condition); }
  bt::Status start(bt::LeafId action) final;
  bt::Status resume(bt::LeafId action) final;
  void halt(bt::LeafId action) final;
  void advance() final;

  // Ticks to come that repeat the tick that just ended, exactly: when that tick only resumed the
  // one running action (Running) besides evaluating conditions and refused starts, and its
  // advance() changed nothing, the tree does the same in the next ticks until that action's
  // next event (its effects, its completion), whatever the tree. 0 otherwise. An episode may
  // skip() them: its outcome, tick count and final state are the same.
  std::uint64_t quiet_ticks() const;
  // Advances `ticks` ticks at once (at most quiet_ticks()).
  void skip(std::uint64_t ticks);
  // After a tick that returned Running: skips its quiet ticks, at most `most`; returns how many.
  std::uint64_t skip_quiet(std::uint64_t most) {
    const std::uint64_t n = std::min(most, quiet_ticks());
    skip(n);
    return n;
  }

  bool holds(LiteralId literal) const { return state_.test(bt::to_index(literal)); }
  std::vector<LiteralId> unmet_goals() const;
  bool goal_reached() const;
  // Actions whose effects were applied since reset, in order: all of them, or the first
  // `most` after set_executed_limit(most), so that an episode of a billion ticks does not keep a
  // billion ids (sim::SymbolicWorld). The count, the last one and their cost cover them all.
  const std::vector<ActionId>& executed() const { return executed_; }
  void set_executed_limit(std::size_t most) { executed_limit_ = most; }
  std::uint64_t executed_count() const { return executed_count_; }
  ActionId last_executed() const { return last_executed_; }  // -1 when none was
  // model::executed_cost of every executed action, added in the same order (the same value).
  double executed_action_cost() const { return executed_cost_; }
  // Why the last action that failed did ("" when none did since reset): "precondition <literal>"
  // for a start refused by C1, "one agent: <A> is running" (C2), "action failure" (C5).
  std::string last_failure() const;
  std::uint64_t ticks() const { return ticks_; }
  const Grounded& grounded() const { return grounded_; }

 protected:
  // Asked once per start of an applicable action: true makes this run end in Failure, without
  // effects, when its effects would have applied. Never asked for an action whose preconditions
  // fail, so a world that draws random numbers here draws one per applicable start, in tick order.
  virtual bool fails_on_start(ActionId) { return false; }
  // A world whose actions' times depend on where the previous ones left off (sim::SymbolicWorld:
  // where the hand is): asked at a run's first advance, once C2 has decided it is the one agent's,
  // whether to time it otherwise than timings()' entry (written to `timing`). run_ended() then
  // tells when that run leaves after `advances` advances (done, failed, halted or restarted),
  // `applied` if its effects are in the state. A run that is asked about owns the agent until the
  // next one is. Here nothing is timed otherwise: the planner's timings are timings()'.
  virtual bool times_run(ActionId, ActionTiming&) { return false; }
  virtual void run_ended(ActionId, int /*advances*/, bool /*applied*/) {}

 private:
  enum class Fate : std::uint8_t { Runs, FailsAtRandom, OneAgent };
  // The last failure, named only when asked (the GA's trees fail many starts).
  struct Failed {
    enum class Kind : std::uint8_t { None, Precondition, OneAgent, Random } kind = Kind::None;
    ActionId action = -1;
    std::int32_t detail = -1;  // the literal that did not hold, or the action that runs
  };
  struct Running {
    ActionId action;
    int advances;  // advance() calls since the start
    bool applied;  // its effects are in the state
    Fate fate;
    bool absorbs_halt;    // restarted this tick: the halt of the node it ran at does not cancel it
    ActionId blocker;     // Fate::OneAgent: the action that was running
    ActionId variant;     // the ground action whose effects apply: `action`, or its variant
    ActionTiming timing;  // timings()' entry, or what times_run() gave
    bool timed;           // times_run() gave it: run_ended() is told
  };
  // Takes `r` out of the runs, telling run_ended() when it was timed.
  void end_run(const Running& r);
  Running* find_running(ActionId action);
  // The variant of `action`'s ADL action that applies in the state, for a leaf that names the
  // action itself (its first variant): -1 when none does or `action` names no such group.
  ActionId applicable_variant(ActionId action);
  void complete(const Running& r);
  void fail_later_starts();

  const Grounded& grounded_;
  EffectTiming effect_timing_;
  std::vector<ActionTiming> timings_;
  State state_;
  std::vector<Running> running_;  // in the order they started
  // First variant -> its later variants (same action name and shown arguments); built at the
  // first refused start of a task with variants.
  std::unordered_map<ActionId, std::vector<ActionId>> variants_;
  bool variants_built_ = false;
  std::vector<ActionId> executed_;
  std::size_t executed_limit_ = SIZE_MAX;
  std::uint64_t executed_count_ = 0;
  ActionId last_executed_ = -1;
  double executed_cost_ = 0.0;
  Failed failed_;
  std::uint64_t ticks_ = 0;
  // What the current tick did, for quiet_ticks().
  bool tick_changed_ = false;
  int tick_resumes_ = 0;
  bool last_tick_quiet_ = false;
};

// Ticks `ticker` (bt::Executor, planner::Ticker) in `world` until the root stops Running or
// `max_ticks` ticks have passed or it was ticked `max_evaluated` times, skipping quiet ticks: an action's duration
// costs its events, not its ticks, so a plan of long actions is as cheap to check as one of short ones.
struct TickRun {
  bt::Status status = bt::Status::Running;
  std::uint64_t ticks = 0;      // ticks passed, the skipped ones included
  std::uint64_t evaluated = 0;  // ticks the tree was ticked in
};
template <class Ticker>
TickRun tick_until_done(Ticker& ticker, StripsWorld& world, std::uint64_t max_ticks,
                        std::uint64_t max_evaluated = UINT64_MAX) {
  TickRun run;
  while (run.ticks < max_ticks && run.evaluated < max_evaluated && run.status == bt::Status::Running) {
    run.status = ticker.tick(world);
    ++run.ticks;
    ++run.evaluated;
    if (run.status == bt::Status::Running) run.ticks += world.skip_quiet(max_ticks - run.ticks);
  }
  return run;
}

}  // namespace btforge::model
