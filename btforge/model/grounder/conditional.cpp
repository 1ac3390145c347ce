// Conditional effects compiled away at grounding (docs/ARCHITECTURE.md, "ADL"): each of a ground
// action's conditional effects is grounded and simplified (static conditions decided from init,
// conditions the precondition implies dropped, effects it contradicts dropped); the remaining
// state-dependent ones split the action into plain variants whose preconditions partition the
// states the action applies in. Part of the Grounder (btforge/model/grounder/grounder.hpp), called by
// actions.cpp only.
#include <algorithm>
#include <string>
#include <utility>

#include "btforge/model/grounder/grounder.hpp"

namespace btforge::model::grounder {

namespace {

// An atom (a radix id of a positive table) and the truth value a variant requires of it.
using Test = std::pair<LiteralId, bool>;

// A variant under construction: what it requires beyond the action's precondition and the
// effects that fire under it.
struct Variant {
  std::vector<Test> tests;
  std::vector<LiteralId> add, del;
};

// The value `tests` gives `atom`: 1 true, 0 false, -1 not decided.
int lookup(const std::vector<Test>& tests, LiteralId atom) {
  for (const Test& t : tests)
    if (t.first == atom) return t.second ? 1 : 0;
  return -1;
}

}  // namespace

bool Grounder::in_init(LiteralId rid) {
  if (in_init_.empty()) {
    in_init_.assign(rid_count_, 0);
    for (const Atom& atom : d_.init)
      if (const LiteralId l = g_.find_literal(atom); l >= 0) in_init_[l] = 1;
  }
  return in_init_[rid] != 0;
}

bool Grounder::split_conditional(std::size_t ai, const std::vector<ObjectId>& args, GroundAction& ga) {
  const ActionTemplate& t = d_.actions[ai];
  const CompiledAction& ca = compiled_[ai];
  const std::size_t np = d_.predicates.size();
  auto push_unique = [](std::vector<LiteralId>& list, LiteralId l) {
    if (std::find(list.begin(), list.end(), l) == list.end()) list.push_back(l);
  };
  // A literal as (atom, value); every predicate a condition tests has a negated table.
  auto test_of = [&](LiteralId l) { return rid_block(l) < np ? Test{l, true} : Test{rid_complement(l), false}; };
  std::vector<Test> known;  // what the precondition already requires
  for (LiteralId l : ga.pre)
    if (rid_block(l) < np || rid_complement(l) >= 0) known.push_back(test_of(l));
  std::vector<TestedEffect> effects;
  for (std::size_t k = 0; k < ca.conditional.size(); ++k) {
    const CompiledEffect& ce = ca.conditional[k];
    bool fires = true;
    for (const TermConstraint& c : t.conditional[k].constraints)
      if ((value(c.left, args) == value(c.right, args)) != c.equal) fires = false;
    TestedEffect g;
    for (std::size_t i = 0; i < ce.condition.size() && fires; ++i) {
      const LiteralId l = literal_of(ce.condition[i], args);
      if (l < 0) {
        fires = false;
        break;
      }
      const Test test = test_of(l);
      if (ce.condition[i].is_static) {
        fires = in_init(test.first) == test.second;
        continue;
      }
      if (reachable_ && invariant_holds(ce.condition[i], l)) continue;
      const int by_pre = lookup(known, test.first), own = lookup(g.condition, test.first);
      const int want = test.second ? 1 : 0;
      if ((by_pre >= 0 && by_pre != want) || (own >= 0 && own != want))
        fires = false;  // contradicted by the precondition or by the condition itself
      else if (by_pre < 0 && own < 0)
        g.condition.push_back(test);
    }
    if (!fires) continue;
    for (const auto* list : {&ce.add, &ce.del})
      for (const auto& c : *list) {
        const LiteralId l = literal_of(c, args);
        if (l >= 0) (list == &ce.add ? g.add : g.del).push_back(l);
      }
    // "when l, delete l" changes nothing where the condition fails: unconditional, it needs no
    // variant (schedule's surface and temperature resets); an add of l elsewhere still wins, as
    // in PDDL. "when not l, add l" only once no effect may delete l (below): an unconditional
    // add would undo that delete where l held (a toggle).
    if (g.condition.size() == 1) {
      const Test& c = g.condition[0];
      if (c.second && g.add.empty() && g.del.size() == 1 && g.del[0] == c.first) g.condition.clear();
    }
    if (g.condition.empty()) {
      for (LiteralId l : g.add) push_unique(ga.add, l);
      for (LiteralId l : g.del) push_unique(ga.del, l);
    } else {
      effects.push_back(std::move(g));
    }
  }
  for (std::size_t k = 0; k < effects.size();) {
    const TestedEffect& g = effects[k];
    const bool adds_own = g.condition.size() == 1 && !g.condition[0].second && g.del.empty() && g.add.size() == 1 &&
                          g.add[0] == g.condition[0].first;
    bool deleted = adds_own && std::find(ga.del.begin(), ga.del.end(), g.add[0]) != ga.del.end();
    for (std::size_t j = 0; j < effects.size() && adds_own && !deleted; ++j)
      deleted = std::find(effects[j].del.begin(), effects[j].del.end(), g.add[0]) != effects[j].del.end();
    if (adds_own && !deleted) {
      push_unique(ga.add, g.add[0]);
      effects.erase(effects.begin() + static_cast<std::ptrdiff_t>(k));
    } else {
      ++k;
    }
  }
  // Branch on the first undecided literal of the next effect: a variant where it fails (the
  // effect does not fire) and one where it holds (the effect's next literal is looked at).
  // The leaves' tests are exclusive and cover every state, so exactly one variant applies
  // wherever the action does.
  std::vector<Variant> leaves;
  bool too_many = false;
  auto walk = [&](auto&& self, std::size_t k, Variant v) -> void {
    if (too_many) return;
    if (k == effects.size()) {
      if (leaves.size() >= limits_.max_effect_variants) {
        too_many = true;
        return;
      }
      leaves.push_back(std::move(v));
      return;
    }
    const TestedEffect& e = effects[k];
    for (const Test& test : e.condition) {
      const int have = lookup(v.tests, test.first);
      if (have == static_cast<int>(test.second)) continue;
      if (have >= 0) return self(self, k + 1, std::move(v));
      Variant fails = v;
      fails.tests.push_back({test.first, !test.second});
      self(self, k + 1, std::move(fails));
      v.tests.push_back(test);
      return self(self, k, std::move(v));
    }
    v.add.insert(v.add.end(), e.add.begin(), e.add.end());
    v.del.insert(v.del.end(), e.del.begin(), e.del.end());
    self(self, k + 1, std::move(v));
  };
  walk(walk, 0, Variant{});
  if (too_many) return keep_native(ai, effects, ga);
  for (Variant& v : leaves) {
    GroundAction out = ga;
    for (const Test& test : v.tests) push_unique(out.pre, test.second ? test.first : rid_complement(test.first));
    for (LiteralId l : v.add) push_unique(out.add, l);
    for (LiteralId l : v.del) push_unique(out.del, l);
    record(ai, std::move(out));
    if (failed_) return false;
  }
  return true;
}

// Too many variants: the action keeps its state-dependent effects (docs/ARCHITECTURE.md,
// "Conditional effects kept native"), each condition a literal (a false atom as its negated
// literal, which every tested predicate has) and its effects completed as record() completes
// the action's.
bool Grounder::keep_native(std::size_t ai, const std::vector<TestedEffect>& effects, GroundAction& ga) {
  auto push_unique = [](std::vector<LiteralId>& list, LiteralId l) {
    if (std::find(list.begin(), list.end(), l) == list.end()) list.push_back(l);
  };
  for (const TestedEffect& t : effects) {
    GroundEffect e;
    bool ok = true;
    for (const auto& [atom, value] : t.condition) {
      const LiteralId l = value ? atom : rid_complement(atom);
      if (l < 0) ok = false;
      push_unique(e.condition, l);
    }
    if (!ok) {
      return fail(d_.actions[ai].loc, "internal: a conditional effect of '" + d_.actions[ai].name +
                                          "' tests an atom with no negated literal");
    }
    for (LiteralId l : t.add) push_unique(e.add, l);
    for (LiteralId l : t.del) push_unique(e.del, l);
    complete(e.add, e.del);
    ga.conditional.push_back(std::move(e));
  }
  record(ai, std::move(ga));
  return !failed_;
}

}  // namespace btforge::model::grounder
