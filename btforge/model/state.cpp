#include "btforge/model/state.hpp"

#include <algorithm>

#include "btforge/model/axioms.hpp"
#include "btforge/model/effects.hpp"
#include "btforge/model/goal_checks.hpp"

namespace btforge::model {

State initial_state(const Grounded& grounded) {
  State s(grounded.literal_count());
  for (LiteralId l : grounded.init) s.set(bt::to_index(l));
  evaluate_axioms(grounded, s);
  return s;
}

bool applicable(const Grounded& grounded, ActionId action, const State& state) {
  for (LiteralId l : grounded.actions[action].pre)
    if (!state.test(bt::to_index(l))) return false;
  return true;
}

void apply(const Grounded& grounded, ActionId action, State& state) {
  const auto& a = grounded.actions[action];
  if (!a.conditional.empty()) {
    const State before = state;
    apply_effects(grounded, a, before, state);
    evaluate_axioms(grounded, state);
    return;
  }
  for (LiteralId l : a.del) state.reset(bt::to_index(l));
  for (LiteralId l : a.add) state.set(bt::to_index(l));
  evaluate_axioms(grounded, state);
}

bool has_conditional(const Grounded& g) {
  return std::any_of(g.actions.begin(), g.actions.end(), [](const GroundAction& a) { return !a.conditional.empty(); });
}

GroundAction as_fired(const Grounded& grounded, ActionId action, const State& before) {
  const GroundAction& a = grounded.action(action);
  GroundAction out = a;
  out.conditional.clear();
  if (a.conditional.empty()) return out;
  auto push_unique = [](std::vector<LiteralId>& list, LiteralId l) {
    if (std::find(list.begin(), list.end(), l) == list.end()) list.push_back(l);
  };
  State after = before;
  apply_effects(grounded, a, before, after);
  for (const GroundEffect& e : a.conditional) {
    LiteralId failing = -1;
    for (LiteralId l : e.condition)
      if (!before.test(bt::to_index(l))) {
        failing = l;
        break;
      }
    if (failing < 0) {
      for (LiteralId l : e.condition) push_unique(out.pre, l);
      for (LiteralId l : e.add) push_unique(out.add, l);
      for (LiteralId l : e.del) push_unique(out.del, l);
    } else if (const LiteralId c = grounded.complement_of(failing); c >= 0) {
      push_unique(out.pre, c);
    }
  }
  // Only what holds after the action is its add (an atom one effect deletes and another adds).
  out.add.erase(
      std::remove_if(out.add.begin(), out.add.end(), [&](LiteralId l) { return !after.test(bt::to_index(l)); }),
      out.add.end());
  out.del.erase(
      std::remove_if(out.del.begin(), out.del.end(), [&](LiteralId l) { return after.test(bt::to_index(l)); }),
      out.del.end());
  return out;
}

double metric_cost(const Grounded& grounded, ActionId action) {
  return grounded.domain->action_costs ? grounded.action(action).cost : 0.0;
}

double executed_cost(const Grounded& grounded, const std::vector<ActionId>& executed) {
  double cost = 0.0;
  for (ActionId a : executed) cost += metric_cost(grounded, a);
  return cost;
}

bool goal_holds(const Grounded& grounded, const State& state) {
  bool all = true;
  for (LiteralId l : grounded.goal) all = all && state.test(bt::to_index(l));
  return all;
}

std::vector<LiteralId> unmet_goal_literals(const Grounded& grounded, const State& state) {
  std::vector<LiteralId> out;
  for (LiteralId l : grounded.goal)
    if (!state.test(bt::to_index(l))) out.push_back(l);
  if (out.empty()) return out;
  // A compiled goal's atom is derived: what it misses is the unmet body of its rule with fewest.
  bool compiled = false;
  std::vector<LiteralId> best;
  for (const GroundAxiom& ax : grounded.axioms) {
    if (out.size() != 1 || ax.head != out.front() ||
        !is_compiled_goal_predicate(*grounded.domain, grounded.literal(ax.head).predicate))
      continue;
    std::vector<LiteralId> missing;
    for (LiteralId l : ax.body)
      if (!state.test(bt::to_index(l))) missing.push_back(l);
    if (!compiled || missing.size() < best.size()) best = std::move(missing);
    compiled = true;
  }
  return compiled ? best : out;
}

}  // namespace btforge::model
