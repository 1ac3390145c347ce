#pragma once
// Derived predicates (PDDL :derived) at ground level: the state holds the basic atoms, and every
// derived atom is the least fixpoint of the ground rules, stratum by stratum, recomputed after
// every change (docs/ARCHITECTURE.md, "Derived predicates"). evaluate_axioms is the one place
// that computes them: model::apply and initial_state (btforge/model/state.cpp), StripsWorld's
// set_state and the search's packed successors all call it, so every world agrees.
#include <cstdint>
#include <vector>

#include "btforge/model/grounding.hpp"

namespace btforge::model {

// Fills Grounded::axiom_tables from Grounded::axioms (sorted by stratum here) and the literal
// table. Called by the grounder; a hand-built Grounded with axioms calls it too.
void index_axioms(Grounded& grounded);

// Whether the task has derived predicates (then the planner's PA-BT leaves it to the search).
inline bool has_derived(const Grounded& g) { return !g.axiom_tables.stratum_begin.empty(); }

// Sets every derived literal of `bits` (positive and negated) to its value under the rules,
// given the basic literals. `Bits` has test(i), set(i) and reset(i) (boost::dynamic_bitset, or
// the search's packed words through PackedBits).
template <class Bits>
void evaluate_axioms(const Grounded& g, Bits& bits) {
  const AxiomTables& t = g.axiom_tables;
  if (t.stratum_begin.empty()) return;
  for (LiteralId l : t.derived) bits.reset(bt::to_index(l));
  thread_local std::vector<std::int32_t> count;
  thread_local std::vector<LiteralId> queue;
  count.resize(g.axioms.size());
  for (std::size_t k = 0; k + 1 < t.stratum_begin.size(); ++k) {
    queue.clear();
    for (std::uint32_t a = t.stratum_begin[k]; a < t.stratum_begin[k + 1]; ++a) {
      const GroundAxiom& ax = g.axioms[a];
      const auto inner = static_cast<std::size_t>(t.inner_count[a]);
      bool alive = true;
      // Literals of lower strata and basic ones are settled: one test each.
      for (std::size_t i = inner; i < ax.body.size() && alive; ++i) alive = bits.test(bt::to_index(ax.body[i]));
      count[a] = alive ? static_cast<std::int32_t>(inner) : -1;
      if (alive && inner == 0) queue.push_back(ax.head);
    }
    while (!queue.empty()) {
      const LiteralId l = queue.back();
      queue.pop_back();
      if (bits.test(bt::to_index(l))) continue;
      bits.set(bt::to_index(l));
      for (std::uint32_t w = t.watch_begin[bt::to_index(l)]; w < t.watch_begin[bt::to_index(l) + 1]; ++w) {
        const auto a = bt::to_index(t.watch[w]);
        if (count[a] > 0 && --count[a] == 0) queue.push_back(g.axioms[a].head);
      }
    }
    // The negations of this stratum's atoms, which higher strata (and actions) may test.
    for (std::uint32_t i = t.negated_begin[k]; i < t.negated_begin[k + 1]; ++i) {
      const LiteralId atom = t.negated_atom[i];
      const auto n = bt::to_index(t.negated[i]);
      if (atom >= 0 && bits.test(bt::to_index(atom)))
        bits.reset(n);
      else
        bits.set(n);
    }
  }
}

// The search's packed state words as Bits.
struct PackedBits {
  std::uint64_t* words;
  bool test(std::size_t i) const { return (words[i >> 6] >> (i & 63)) & 1U; }
  void set(std::size_t i) { words[i >> 6] |= std::uint64_t{1} << (i & 63); }
  void reset(std::size_t i) { words[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
};

}  // namespace btforge::model
