// Which predicates are static (no action adds or deletes them; in reachable mode their
// preconditions are compiled away) and which get a table of negated literals. Part of the
// Grounder (btforge/model/grounder/grounder.hpp), called by run() only.
#include "btforge/model/grounder/grounder.hpp"

namespace btforge::model::grounder {

// Static: no action adds or deletes the predicate. Negated: some precondition or goal says
// "not", or a conditional effect tests it, so the predicate gets a table of negated literals.
void Grounder::find_static_and_negated() {
  const std::size_t np = d_.predicates.size();
  static_.assign(np, 1);
  negated_.assign(np, 0);
  for (const auto& a : d_.actions) {
    for (const auto* list : {&a.add, &a.del})
      for (const auto& lt : *list) static_[static_cast<std::size_t>(lt.predicate)] = 0;
    for (const auto& lt : a.pre)
      if (lt.negated) negated_[static_cast<std::size_t>(lt.predicate)] = 1;
    for (const auto& ce : a.conditional)
      for (const auto* list : {&ce.add, &ce.del})
        for (const auto& lt : *list) static_[static_cast<std::size_t>(lt.predicate)] = 0;
  }
  // A conditional effect's condition splits its action into variants that require the literal
  // or its negation (emit.cpp), so a fluent condition needs the negated table either way.
  for (const auto& a : d_.actions)
    for (const auto& ce : a.conditional)
      for (const auto& lt : ce.condition)
        if (lt.negated || !static_[static_cast<std::size_t>(lt.predicate)])
          negated_[static_cast<std::size_t>(lt.predicate)] = 1;
  for (const auto& atom : d_.goal)
    if (atom.negated) negated_[static_cast<std::size_t>(atom.predicate)] = 1;
}

}  // namespace btforge::model::grounder
