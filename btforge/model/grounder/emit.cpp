// The ground action of a complete binding (btforge/model/grounder/grounder.hpp), in radix ids, with the
// negated literals following their atoms and the action limit checked. Called for every binding
// by enumerate.cpp and match.cpp (and explore.cpp's actions without preconditions).
#include "btforge/model/grounder/grounder.hpp"

#include <algorithm>
#include <string>

namespace btforge::model::grounder {

// Records the ground action of a complete binding. In reachable mode, preconditions on static
// predicates are left out (they hold: exploration matched them against init) and the add
// effects become reached.
void Grounder::emit(std::size_t ai, const std::vector<ObjectId>& args) {
  if (failed_) return;
  const CompiledAction& ca = compiled_[ai];
  GroundAction ga;
  ga.cost = cost_of(ai, args);
  if (ga.cost < 0) return;
  ga.template_index = static_cast<int>(ai);
  ga.args = args;
  auto push_unique = [](std::vector<LiteralId>& v, LiteralId l) {
    if (std::find(v.begin(), v.end(), l) == v.end()) v.push_back(l);
  };
  for (const auto& c : ca.pre) {
    const LiteralId l = literal_of(c, args);
    if (l < 0) return;
    if (reachable_ && c.is_static) continue;
    push_unique(ga.pre, l);
  }
  for (const auto& c : ca.add) {
    const LiteralId l = literal_of(c, args);
    if (l < 0) return;
    push_unique(ga.add, l);
  }
  for (const auto& c : ca.del) {
    const LiteralId l = literal_of(c, args);
    if (l < 0) return;
    push_unique(ga.del, l);
  }
  if (!ca.conditional.empty()) {
    split_conditional(ai, args, ga);
    return;
  }
  record(ai, std::move(ga));
}

void Grounder::record(std::size_t ai, GroundAction ga) {
  auto push_unique = [](std::vector<LiteralId>& v, LiteralId l) {
    if (std::find(v.begin(), v.end(), l) == v.end()) v.push_back(l);
  };
  // Negated literals follow their atoms: adding an atom deletes its negation, deleting one
  // (that the action does not also add) adds it.
  const std::size_t n_add = ga.add.size();
  for (std::size_t i = 0; i < n_add; ++i)
    if (const LiteralId c = rid_complement(ga.add[i]); c >= 0) push_unique(ga.del, c);
  for (LiteralId l : std::vector<LiteralId>(ga.del)) {
    const LiteralId c = rid_complement(l);
    if (c < 0 || rid_block(l) >= d_.predicates.size()) continue;
    if (std::find(ga.add.begin(), ga.add.begin() + static_cast<std::ptrdiff_t>(n_add), l) ==
        ga.add.begin() + static_cast<std::ptrdiff_t>(n_add))
      push_unique(ga.add, c);
  }
  if (g_.actions.size() >= id_cap_) {
    fail(d_.actions[ai].loc,
         "grounding reached more than " + std::to_string(id_cap_) + " ground actions, the limit (--max-ground)");
    return;
  }
  ga.duration_ticks = d_.actions[ai].duration_ticks;
  if (reachable_)
    for (LiteralId l : ga.add) reach(l);
  g_.actions.push_back(std::move(ga));
}

int Grounder::cost_of(std::size_t ai, const std::vector<ObjectId>& args) {
  if (!d_.action_costs) return 1;
  if (d_.actions[ai].auxiliary) return 0;
  const CostTemplate& c = d_.actions[ai].cost;
  if (c.function < 0) return c.constant;
  cost_key_.assign(1, c.function);
  for (const Term& t : c.args) cost_key_.push_back(value(t, args));
  auto it = function_values_.find(cost_key_);
  return it == function_values_.end() ? -1 : it->second;
}

}  // namespace btforge::model::grounder
