// The ground rules of derived predicates (docs/ARCHITECTURE.md, "Derived predicates"): the
// reader gives each rule as an axiom template (ActionTemplate::axiom, its condition as the
// precondition, its head as the one add), which the exploration grounds as an action, so the
// reachable atoms of a derived predicate are reached the way Fast Downward's translator reaches
// them. Here those ground "actions" leave Grounded::actions for Grounded::axioms, before the
// tables (achievers, names, the vocabulary) are built over the actions that remain.
#include <algorithm>

#include "btforge/model/axioms.hpp"
#include "btforge/model/grounder/grounder.hpp"

namespace btforge::model::grounder {

void split_axioms(const Domain& d, Grounded& g) {
  bool any = false;
  for (const Predicate& p : d.predicates) any = any || p.derived;
  if (!any) return;
  std::vector<GroundAction> kept;
  kept.reserve(g.actions.size());
  for (GroundAction& ga : g.actions) {
    const ActionTemplate& t = d.action(ga.template_index);
    if (!t.axiom) {
      kept.push_back(std::move(ga));
      continue;
    }
    GroundAxiom ax;
    ax.stratum = d.predicate(t.add.front().predicate).stratum;
    for (LiteralId l : ga.add)
      if (!g.literal(l).negated) ax.head = l;
    ax.body = std::move(ga.pre);
    std::sort(ax.body.begin(), ax.body.end());
    ax.body.erase(std::unique(ax.body.begin(), ax.body.end()), ax.body.end());
    // "p if p and ..." adds nothing to a least fixpoint.
    if (ax.head < 0 || std::binary_search(ax.body.begin(), ax.body.end(), ax.head)) continue;
    g.axioms.push_back(std::move(ax));
  }
  g.actions = std::move(kept);
  index_axioms(g);
}

}  // namespace btforge::model::grounder
