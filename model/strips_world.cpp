#include "model/strips_world.hpp"

#include <algorithm>

namespace btforge::model {

StripsWorld::StripsWorld(const Grounded& grounded) : grounded_(grounded) { reset(); }

void StripsWorld::reset() {
  state_ = initial_state(grounded_);
  running_.clear();
  executed_.clear();
  ticks_ = 0;
}

StripsWorld::Running* StripsWorld::find_running(ActionId action) {
  for (auto& r : running_)
    if (r.action == action) return &r;
  return nullptr;
}

bt::Status StripsWorld::start(bt::LeafId action) {
  if (!applicable(grounded_, action, state_)) return bt::Status::Failure;
  const bool fails = fails_on_start(action);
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

bt::Status StripsWorld::resume(bt::LeafId action) {
  Running* r = find_running(action);
  if (r == nullptr) return start(action);
  if (!r->done) return bt::Status::Running;
  const bool failed = r->failed;
  running_.erase(running_.begin() + (r - running_.data()));
  return failed ? bt::Status::Failure : bt::Status::Success;
}

void StripsWorld::halt(bt::LeafId action) {
  Running* r = find_running(action);
  if (r == nullptr || r->started_this_tick) return;
  running_.erase(running_.begin() + (r - running_.data()));
}

void StripsWorld::advance() {
  ++ticks_;
  for (auto& r : running_) {
    r.started_this_tick = false;
    if (r.done || --r.remaining > 0) continue;
    r.done = true;
    if (!r.failed) {
      apply(grounded_, r.action, state_);
      executed_.push_back(r.action);
    }
  }
}

std::vector<LiteralId> StripsWorld::unmet_goals() const {
  std::vector<LiteralId> out;
  for (LiteralId g : grounded_.goal)
    if (!holds(g)) out.push_back(g);
  return out;
}

bool StripsWorld::goal_reached() const {
  return std::all_of(grounded_.goal.begin(), grounded_.goal.end(), [&](LiteralId g) { return holds(g); });
}

}  // namespace btforge::model
