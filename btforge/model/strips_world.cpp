#include "btforge/model/strips_world.hpp"

#include <algorithm>
#include <cassert>
#include <string>
#include <unordered_set>

#include "btforge/model/axioms.hpp"

namespace btforge::model {

StripsWorld::StripsWorld(const Grounded& grounded, EffectTiming timing) : grounded_(grounded), effect_timing_(timing) {
  timings_.reserve(grounded_.actions.size());
  for (const GroundAction& a : grounded_.actions) {
    const int d = std::max(1, a.duration_ticks);
    timings_.push_back({d, d});
  }
  reset();
}

void StripsWorld::set_timings(std::vector<ActionTiming> timings) {
  assert(timings.size() == grounded_.actions.size());
  for (ActionTiming& t : timings) {
    t.effects = std::max(1, t.effects);
    t.duration = std::max(t.effects, t.duration);
  }
  timings_ = std::move(timings);
}

void StripsWorld::set_state(const State& state) {
  state_ = state;
  // A caller that mirrors a sensor into one atom must not leave its negation behind: a negative
  // condition is a literal of its own, and a stale one makes conditions and goal_reached() lie.
  for (std::size_t i = 0; i < grounded_.literal_count(); ++i) {
    const auto l = static_cast<LiteralId>(i);
    if (grounded_.literal(l).negated) continue;
    const LiteralId c = grounded_.complement_of(l);
    if (c < 0) continue;
    if (state_.test(i))
      state_.reset(bt::to_index(c));
    else
      state_.set(bt::to_index(c));
  }
  evaluate_axioms(grounded_, state_);
}

void StripsWorld::reset() {
  state_ = initial_state(grounded_);
  running_.clear();
  executed_.clear();
  executed_count_ = 0;
  last_executed_ = -1;
  executed_cost_ = 0.0;
  failed_ = Failed{};
  ticks_ = 0;
  tick_changed_ = false;
  tick_resumes_ = 0;
  last_tick_quiet_ = false;
}

StripsWorld::Running* StripsWorld::find_running(ActionId action) {
  for (auto& r : running_)
    if (r.action == action) return &r;
  return nullptr;
}

ActionId StripsWorld::applicable_variant(ActionId action) {
  if (!variants_built_) {
    variants_built_ = true;
    const Domain& d = *grounded_.domain;
    // Variants come from conditional effects (one template) and from disjunctions (templates
    // of one name); a STRIPS task has neither and needs no table.
    std::unordered_set<std::string> names;
    bool any = false;
    for (const ActionTemplate& t : d.actions) any = any || !t.conditional.empty() || !names.insert(t.name).second;
    std::unordered_map<std::string, ActionId> first;
    for (std::size_t a = 0; any && a < grounded_.actions.size(); ++a) {
      const GroundAction& ga = grounded_.actions[a];
      const ActionTemplate& t = d.action(ga.template_index);
      std::string key = t.name;
      for (std::size_t i = 0; i < std::min(t.shown_count(), ga.args.size()); ++i)
        key += " " + std::to_string(ga.args[i]);
      const auto [it, fresh] = first.emplace(key, static_cast<ActionId>(a));
      if (!fresh) variants_[it->second].push_back(static_cast<ActionId>(a));
    }
  }
  const auto it = variants_.find(action);
  if (it == variants_.end()) return -1;
  for (ActionId v : it->second)
    if (applicable(grounded_, v, state_)) return v;
  return -1;
}

bt::Status StripsWorld::start(bt::LeafId action) {
  // C1: a refused start touches nothing but the note of why.
  ActionId variant = action;
  for (LiteralId l : grounded_.action(action).pre)
    if (!holds(l)) {
      variant = applicable_variant(action);
      if (variant >= 0) break;
      failed_ = Failed{Failed::Kind::Precondition, action, l};
      return bt::Status::Failure;
    }
  const Fate fate = fails_on_start(action) ? Fate::FailsAtRandom : Fate::Runs;
  // The same ground action can sit at two places of a tree; a start there while the other one
  // is about to be halted restarts the one execution instead of running it twice. It is the
  // latest start, so it goes last (C2 fails the later of two runs).
  bool restart = false;
  if (Running* r = find_running(action)) {
    end_run(*r);
    restart = true;
  }
  running_.push_back(Running{action, 0, false, fate, restart, -1, variant, timings_[bt::to_index(action)], false});
  tick_changed_ = true;
  return bt::Status::Running;
}

bt::Status StripsWorld::resume(bt::LeafId action) {
  Running* r = find_running(action);
  if (r == nullptr) return start(action);
  ++tick_resumes_;
  const ActionTiming& t = r->timing;
  bt::Status s = bt::Status::Running;
  if (r->fate == Fate::OneAgent) {
    failed_ = Failed{Failed::Kind::OneAgent, action, r->blocker};
    s = bt::Status::Failure;
  } else if (r->fate == Fate::FailsAtRandom) {
    if (r->advances >= t.effects) {
      failed_ = Failed{Failed::Kind::Random, action, -1};
      s = bt::Status::Failure;
    }
  } else if (r->advances >= t.duration) {
    if (!r->applied) {  // EffectTiming::AtSuccess
      r->applied = true;
      complete(*r);
    }
    s = bt::Status::Success;
  }
  if (s != bt::Status::Running) {
    end_run(*r);
    tick_changed_ = true;
  }
  return s;
}

void StripsWorld::halt(bt::LeafId action) {
  Running* r = find_running(action);
  if (r == nullptr) return;
  tick_changed_ = true;
  if (r->absorbs_halt) {
    r->absorbs_halt = false;
    return;
  }
  // C4: before its effects the run is cancelled; after them they stay (what was done stays).
  end_run(*r);
}

void StripsWorld::end_run(const Running& r) {
  if (r.timed) run_ended(r.action, r.advances, r.applied);
  running_.erase(running_.begin() + (&r - running_.data()));
}

void StripsWorld::complete(const Running& r) {
  apply(grounded_, r.variant, state_);
  if (executed_.size() < executed_limit_) executed_.push_back(r.variant);
  ++executed_count_;
  last_executed_ = r.variant;
  if (grounded_.domain) executed_cost_ += metric_cost(grounded_, r.variant);
}

// C2: of the runs still in progress, the first started goes on and the others fail.
void StripsWorld::fail_later_starts() {
  const Running* first = nullptr;
  for (auto& r : running_) {
    if (r.fate == Fate::OneAgent || r.advances >= r.timing.duration) continue;
    if (first == nullptr) {
      first = &r;
    } else {
      r.fate = Fate::OneAgent;
      r.blocker = first->action;
    }
  }
}

void StripsWorld::advance() {
  ++ticks_;
  if (running_.size() > 1) fail_later_starts();
  bool event = false;
  for (auto& r : running_) {
    r.absorbs_halt = false;
    if (r.fate == Fate::OneAgent) continue;
    if (r.advances == 0 && !r.timed && times_run(r.action, r.timing)) {
      r.timed = true;
      r.timing.effects = std::max(1, r.timing.effects);
      r.timing.duration = std::max(r.timing.effects, r.timing.duration);
    }
    const ActionTiming& t = r.timing;
    if (r.advances >= t.duration) continue;
    ++r.advances;
    event = event || r.advances == t.effects || r.advances == t.duration;
    if (r.advances == t.effects && r.fate == Fate::Runs && effect_timing_ == EffectTiming::AtCompletion) {
      r.applied = true;
      complete(r);
    }
  }
  last_tick_quiet_ = !tick_changed_ && !event && tick_resumes_ == 1 && running_.size() == 1;
  tick_changed_ = false;
  tick_resumes_ = 0;
}

std::uint64_t StripsWorld::quiet_ticks() const {
  if (!last_tick_quiet_) return 0;
  const Running& r = running_.front();
  const ActionTiming& t = r.timing;
  if (r.fate == Fate::OneAgent) return 0;
  const int next_event = r.fate == Fate::FailsAtRandom || r.advances < t.effects ? t.effects : t.duration;
  return next_event > r.advances + 1 ? static_cast<std::uint64_t>(next_event - r.advances - 1) : 0;
}

void StripsWorld::skip(std::uint64_t ticks) {
  assert(ticks <= quiet_ticks());
  if (ticks == 0) return;
  ticks_ += ticks;
  running_.front().advances += static_cast<int>(ticks);
  // The skipped ticks were like the last one: quiet_ticks() counts on from here.
}

std::string StripsWorld::last_failure() const {
  const auto name = [&](ActionId a) { return grounded_.action(a).name; };
  switch (failed_.kind) {
    case Failed::Kind::None: return {};
    case Failed::Kind::Precondition:
      return name(failed_.action) + ": precondition " + grounded_.literal_name(failed_.detail) + " does not hold";
    case Failed::Kind::OneAgent: return name(failed_.action) + ": one agent: " + name(failed_.detail) + " is running";
    case Failed::Kind::Random: return name(failed_.action) + ": random action failure (disturbance)";
  }
  return {};
}

std::vector<LiteralId> StripsWorld::unmet_goals() const { return unmet_goal_literals(grounded_, state_); }

bool StripsWorld::goal_reached() const { return goal_holds(grounded_, state_); }

}  // namespace btforge::model
