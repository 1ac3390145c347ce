#pragma once
// Applying a ground action, conditional effects kept native included (docs/ARCHITECTURE.md,
// "Conditional effects kept native"): conditions are evaluated on the state before the action,
// then every delete (the action's and the firing effects') and then every add, as Fast
// Downward does. The one place that semantics lives: model::apply (btforge/model/state.cpp) and
// the search's packed successors call it, so the worlds, the episodes and the search agree.
#include <cstdint>
#include <vector>

#include "btforge/model/grounding.hpp"

namespace btforge::model {

// The search's stored (read-only) packed state words as Before.
struct ConstPackedBits {
  const std::uint64_t* words;
  bool test(std::size_t i) const { return (words[i >> 6] >> (i & 63)) & 1U; }
};

// Whether some ground action keeps conditional effects (GroundAction::conditional).
bool has_conditional(const Grounded& g);

// `after` holds `before` on entry (a separate copy); on return it is the state after `action`,
// derived literals not yet evaluated. `Before` and `After` have test(i), and After set(i) and
// reset(i) (boost::dynamic_bitset, or PackedBits / ConstPackedBits).
template <class Before, class After>
void apply_effects(const Grounded& g, const GroundAction& a, const Before& before, After& after) {
  thread_local std::vector<const GroundEffect*> fired;
  fired.clear();
  for (const GroundEffect& e : a.conditional) {
    bool holds = true;
    for (LiteralId l : e.condition) holds = holds && before.test(bt::to_index(l));
    if (holds) fired.push_back(&e);
  }
  for (LiteralId l : a.del) after.reset(bt::to_index(l));
  for (const GroundEffect* e : fired)
    for (LiteralId l : e->del) after.reset(bt::to_index(l));
  for (LiteralId l : a.add) after.set(bt::to_index(l));
  for (const GroundEffect* e : fired)
    for (LiteralId l : e->add) after.set(bt::to_index(l));
  if (fired.empty()) return;
  // An atom one effect deletes and another adds holds (adds win), and its negation, which the
  // delete's completion added, must not: every touched atom's negation follows the atom.
  const auto follow = [&](const std::vector<LiteralId>& list) {
    for (LiteralId l : list) {
      if (g.literal(l).negated) continue;
      const LiteralId c = g.complement_of(l);
      if (c < 0) continue;
      if (after.test(bt::to_index(l)))
        after.reset(bt::to_index(c));
      else
        after.set(bt::to_index(c));
    }
  };
  follow(a.add);
  follow(a.del);
  for (const GroundEffect* e : fired) {
    follow(e->add);
    follow(e->del);
  }
}

}  // namespace btforge::model
