// The index evaluate_axioms (btforge/model/axioms.hpp) walks: the ground rules by stratum, each
// rule's body with its own stratum's derived literals first, and which rules wait on which.
#include "btforge/model/axioms.hpp"

#include <algorithm>

namespace btforge::model {

void index_axioms(Grounded& g) {
  AxiomTables& t = g.axiom_tables;
  t = AxiomTables{};
  const Domain& d = *g.domain;
  const std::size_t n = g.literals.size();
  const auto derived = [&](LiteralId l) { return d.predicate(g.literal(l).predicate).derived; };
  const auto stratum_of = [&](LiteralId l) { return d.predicate(g.literal(l).predicate).stratum; };
  int strata = 0;
  for (std::size_t l = 0; l < n; ++l)
    if (derived(static_cast<LiteralId>(l))) strata = std::max(strata, stratum_of(static_cast<LiteralId>(l)) + 1);
  if (strata == 0) return;  // no derived literal: nothing to evaluate
  std::stable_sort(g.axioms.begin(), g.axioms.end(),
                   [](const GroundAxiom& a, const GroundAxiom& b) { return a.stratum < b.stratum; });
  t.stratum_begin.assign(static_cast<std::size_t>(strata) + 1, 0);
  for (const GroundAxiom& a : g.axioms) ++t.stratum_begin[bt::to_index(a.stratum) + 1];
  for (std::size_t k = 0; k + 1 < t.stratum_begin.size(); ++k) t.stratum_begin[k + 1] += t.stratum_begin[k];
  t.inner_count.assign(g.axioms.size(), 0);
  std::vector<std::uint32_t> watched(n + 1, 0);
  for (std::size_t a = 0; a < g.axioms.size(); ++a) {
    GroundAxiom& ax = g.axioms[a];
    const auto inner = [&](LiteralId l) { return derived(l) && !g.literal(l).negated && stratum_of(l) == ax.stratum; };
    const auto mid = std::stable_partition(ax.body.begin(), ax.body.end(), inner);
    t.inner_count[a] = static_cast<std::int32_t>(mid - ax.body.begin());
    for (auto it = ax.body.begin(); it != mid; ++it) ++watched[bt::to_index(*it) + 1];
  }
  for (std::size_t l = 0; l < n; ++l) watched[l + 1] += watched[l];
  t.watch_begin = watched;
  t.watch.resize(watched[n]);
  for (std::size_t a = 0; a < g.axioms.size(); ++a) {
    const GroundAxiom& ax = g.axioms[a];
    for (auto it = ax.body.begin(); it != ax.body.begin() + t.inner_count[a]; ++it)
      t.watch[watched[bt::to_index(*it)]++] = static_cast<std::int32_t>(a);
  }
  std::vector<std::vector<std::pair<LiteralId, LiteralId>>> negations(static_cast<std::size_t>(strata));
  for (std::size_t l = 0; l < n; ++l) {
    const auto id = static_cast<LiteralId>(l);
    if (!derived(id)) continue;
    if (!g.literals[l].negated) {
      t.derived.push_back(id);
      continue;
    }
    const LiteralId atom = l < g.complement.size() ? g.complement[l] : -1;
    negations[bt::to_index(stratum_of(id))].emplace_back(id, atom);
  }
  t.negated_begin.push_back(0);
  for (const auto& list : negations) {
    for (const auto& [neg, atom] : list) {
      t.negated.push_back(neg);
      t.negated_atom.push_back(atom);
    }
    t.negated_begin.push_back(static_cast<std::uint32_t>(t.negated.size()));
  }
}

}  // namespace btforge::model
