// Precondition matching for the reachable exploration (btforge/model/grounder/explore.cpp explains the
// order): binding a precondition's arguments to a reached literal's, and extending a partial
// binding precondition by precondition until every one is matched, then emitting it. Part of
// the Grounder (btforge/model/grounder/grounder.hpp), called by explore() only.
#include "btforge/model/grounder/grounder.hpp"

#include "btforge/model/grounder/for_each_binding.hpp"

namespace btforge::model::grounder {

// Binds the arguments of precondition `c` to those of literal `l`; false on a clash.
bool Grounder::match(std::size_t ai, const CompiledLiteral& c, LiteralId l, std::vector<ObjectId>& args) {
  decode(l, c.block, scratch_);
  const auto& types = d_.actions[ai].param_types;
  for (std::size_t i = 0; i < c.args.size(); ++i) {
    const Term& t = c.args[i];
    const ObjectId o = scratch_[i];
    if (!t.is_param) {
      if (t.index != o) return false;
      continue;
    }
    ObjectId& slot = args[static_cast<std::size_t>(t.index)];
    if (slot == kUnbound) {
      if (!of_type(o, types[static_cast<std::size_t>(t.index)])) return false;
      slot = o;
    } else if (slot != o) {
      return false;
    }
  }
  return consistent(ai, args);
}

void Grounder::extend(std::size_t ai, std::size_t trigger, std::int32_t latest, std::vector<ObjectId>& args,
                      std::vector<char>& matched) {
  if (failed_) return;
  const auto& pre = compiled_[ai].pre;
  // The unmatched precondition with the most bound arguments.
  std::size_t best = pre.size();
  int best_bound = -1;
  for (std::size_t j = 0; j < pre.size(); ++j) {
    if (matched[j]) continue;
    int bound = 0;
    for (const Term& t : pre[j].args) bound += !t.is_param || args[static_cast<std::size_t>(t.index)] != kUnbound;
    if (bound > best_bound) {
      best_bound = bound;
      best = j;
    }
  }
  if (best == pre.size()) {
    for_each_binding(ai, args, 0, [&](const std::vector<ObjectId>& b) { emit(ai, b); });
    return;
  }
  const CompiledLiteral& c = pre[best];
  // Earlier-listed preconditions must be reached strictly before the trigger.
  const std::int32_t limit = best < trigger ? latest - 1 : latest;
  matched[best] = 1;
  if (best_bound == static_cast<int>(c.args.size())) {
    const LiteralId l = literal_of(c, args);
    if (l >= 0) {
      const std::int32_t o = order_[static_cast<std::size_t>(l)];
      if (o >= 0 && o <= limit) extend(ai, trigger, latest, args, matched);
    }
    matched[best] = 0;
    return;
  }
  // Candidates: the shortest list among the bound positions, or every reached literal.
  const std::vector<LiteralId>* list = &by_block_[c.block];
  for (std::size_t i = 0; i < c.args.size(); ++i) {
    const Term& t = c.args[i];
    const ObjectId o = t.is_param ? args[static_cast<std::size_t>(t.index)] : t.index;
    if (o == kUnbound) continue;
    const auto& candidates = by_arg_[arg_slot(c.block, i, o)];
    if (candidates.size() < list->size()) list = &candidates;
  }
  const std::vector<ObjectId> saved = args;
  // Indices, not iterators: emitting actions appends to these lists while they are walked.
  for (std::size_t i = 0; i < list->size() && !failed_; ++i) {
    const LiteralId l = (*list)[i];
    if (order_[static_cast<std::size_t>(l)] > limit) break;  // lists are in reach order
    if (match(ai, c, l, args)) extend(ai, trigger, latest, args, matched);
    args = saved;
  }
  matched[best] = 0;
}

}  // namespace btforge::model::grounder
