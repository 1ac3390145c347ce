#include "sim/symbolic_world.hpp"

#include <algorithm>

#include "sim/seed.hpp"

namespace btforge::sim {

SymbolicWorld::SymbolicWorld(const model::Grounded& grounded) : grounded_(grounded) { reset(0); }

void SymbolicWorld::reset(std::uint64_t seed) {
  state_ = model::initial_state(grounded_);
  running_.clear();
  executed_.clear();
  ticks_ = 0;
  rng_.seed(seed);
}

void SymbolicWorld::set_state(const State& state) { state_ = state; }

bool SymbolicWorld::evaluate(bt::LeafId condition) { return holds(condition); }

SymbolicWorld::Running* SymbolicWorld::find_running(model::ActionId action) {
  for (auto& r : running_)
    if (r.action == action) return &r;
  return nullptr;
}

bt::Status SymbolicWorld::start(bt::LeafId action) {
  if (!model::applicable(grounded_, action, state_)) return bt::Status::Failure;
  const bool fails = failure_probability_ > 0.0 && unit_interval(rng_()) < failure_probability_;
  const int duration = std::max(1, grounded_.actions[action].duration_ticks);
  // The same ground action can sit at two places of a tree; a start there while the other one
  // is about to be halted restarts the one execution instead of running it twice.
  if (Running* r = find_running(action)) {
    *r = Running{action, duration, false, fails, true};
  } else {
    running_.push_back(Running{action, duration, false, fails, true});
  }
  return bt::Status::Running;
}

bt::Status SymbolicWorld::resume(bt::LeafId action) {
  Running* r = find_running(action);
  if (r == nullptr) return start(action);
  if (!r->done) return bt::Status::Running;
  const bool failed = r->failed;
  running_.erase(running_.begin() + (r - running_.data()));
  return failed ? bt::Status::Failure : bt::Status::Success;
}

void SymbolicWorld::halt(bt::LeafId action) {
  Running* r = find_running(action);
  if (r == nullptr || r->started_this_tick) return;
  running_.erase(running_.begin() + (r - running_.data()));
}

void SymbolicWorld::advance() {
  ++ticks_;
  for (auto& r : running_) {
    r.started_this_tick = false;
    if (r.done || --r.remaining > 0) continue;
    r.done = true;
    if (!r.failed) {
      model::apply(grounded_, r.action, state_);
      executed_.push_back(r.action);
    }
  }
}

std::vector<model::LiteralId> SymbolicWorld::unmet_goals() const {
  std::vector<model::LiteralId> out;
  for (model::LiteralId g : grounded_.goal)
    if (!holds(g)) out.push_back(g);
  return out;
}

bool SymbolicWorld::goal_reached() const {
  return std::all_of(grounded_.goal.begin(), grounded_.goal.end(), [&](model::LiteralId g) { return holds(g); });
}

void SymbolicWorld::report(EpisodeResult& result) const {
  result.executed_actions.clear();
  for (model::ActionId a : executed_) result.executed_actions.push_back(grounded_.actions[a].name);
  result.unmet_goals.clear();
  for (model::LiteralId g : unmet_goals()) result.unmet_goals.push_back(grounded_.literal_names[g]);
  result.goal_error_mm = 0.0;
}

}  // namespace btforge::sim
