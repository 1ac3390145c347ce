// The reachable bindings of the Grounder (btforge/model/grounder/grounder.hpp): the lifted delete
// relaxation explored from init, the way Fast Downward's translator grounds. Literals are
// reached in order; a binding is found when its latest-reached precondition is processed: that
// precondition is matched against the literal, the others against literals reached no later
// (earlier-listed ones strictly earlier, so each binding is found once), choosing at each step
// the precondition with the most arguments already bound and the shortest list of candidates
// (match() and extend(), below). explore() and goal_reached() are called by run(); reach() also
// by actions.cpp.
#include "btforge/model/grounder/grounder.hpp"

#include <algorithm>

#include "btforge/model/grounder/for_each_binding.hpp"

namespace btforge::model::grounder {

// ----- exploration from init ---------------------------------------------------------------------

void Grounder::reach(LiteralId l) {
  auto& order = order_[l];
  if (order >= 0) return;
  order = static_cast<std::int32_t>(queue_.size());
  queue_.push_back(l);
  const std::size_t block = rid_block(l);
  decode(l, block, scratch_);
  by_block_[block].push_back(l);
  for (std::size_t i = 0; i < scratch_.size(); ++i) by_arg_[arg_slot(block, i, scratch_[i])].push_back(l);
}

std::size_t Grounder::arg_slot(std::size_t block, std::size_t position, ObjectId o) const {
  return block_arg_offset_[block] + position * d_.objects.size() + bt::to_index(o);
}

void Grounder::explore() {
  const std::size_t np = d_.predicates.size();
  const std::size_t n_obj = d_.objects.size();
  order_.assign(rid_count_, -1);
  by_block_.assign(2 * np, {});
  block_arg_offset_.assign(2 * np, 0);
  std::size_t slots = 0;
  for (std::size_t b = 0; b < 2 * np; ++b) {
    block_arg_offset_[b] = slots;
    slots += d_.predicates[b % np].params.size() * n_obj;
  }
  by_arg_.assign(slots, {});
  triggers_.assign(2 * np, {});
  for (std::size_t ai = 0; ai < d_.actions.size(); ++ai)
    for (std::size_t k = 0; k < compiled_[ai].pre.size(); ++k) triggers_[compiled_[ai].pre[k].block].push_back({ai, k});

  for (LiteralId l : initial_literals()) reach(l);
  for (std::size_t ai = 0; ai < d_.actions.size() && !failed_; ++ai)
    if (compiled_[ai].pre.empty()) {
      std::vector<ObjectId> args(d_.actions[ai].param_types.size(), kUnbound);
      for_each_binding(ai, args, 0, [&](const std::vector<ObjectId>& b) { emit(ai, b); });
    }
  for (std::size_t head = 0; head < queue_.size() && !failed_; ++head) {
    const LiteralId t = queue_[head];
    const std::size_t block = rid_block(t);
    for (std::size_t i = 0; i < triggers_[block].size() && !failed_; ++i) {
      const auto [ai, k] = triggers_[block][i];
      std::vector<ObjectId> args(d_.actions[ai].param_types.size(), kUnbound);
      std::vector<char> matched(compiled_[ai].pre.size(), 0);
      if (!match(ai, compiled_[ai].pre[k], t, args)) continue;
      matched[k] = 1;
      extend(ai, k, static_cast<std::int32_t>(head), args, matched);
    }
  }
  // Bindings were found in reach order; the full grounder's order (template, then parameter
  // positions, last fastest) keeps ids independent of how exploration went.
  std::vector<std::size_t> perm(g_.actions.size());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
  auto key = [&](const GroundAction& a, std::size_t i) {
    const auto& types = d_.action(a.template_index).param_types;
    return g_.position_in_type[bt::to_index(types[i])][bt::to_index(a.args[i])];
  };
  // Stable: the variants of one binding (conditional.cpp) keep their order.
  std::stable_sort(perm.begin(), perm.end(), [&](std::size_t x, std::size_t y) {
    const GroundAction& a = g_.actions[x];
    const GroundAction& b = g_.actions[y];
    if (a.template_index != b.template_index) return a.template_index < b.template_index;
    for (std::size_t i = 0; i < a.args.size(); ++i)
      if (key(a, i) != key(b, i)) return key(a, i) < key(b, i);
    return false;
  });
  std::vector<GroundAction> sorted;
  sorted.reserve(perm.size());
  for (std::size_t i : perm) sorted.push_back(std::move(g_.actions[i]));
  g_.actions = std::move(sorted);
}

std::vector<LiteralId> Grounder::initial_literals() const {
  std::vector<LiteralId> out;
  bt::IdVector<char, LiteralId> in_init(rid_count_, 0);
  for (const Atom& atom : d_.init) {
    const LiteralId l = g_.find_literal(atom);  // a radix id: nothing is materialized yet
    if (l >= 0 && !in_init[l]) {
      in_init[l] = 1;
      out.push_back(l);
    }
  }
  // Closed world: the negation of every atom init does not list holds.
  for (std::size_t p = 0; p < d_.predicates.size(); ++p) {
    if (!negated_[p]) continue;
    for (LiteralId i = 0; i < block_size_[p]; ++i)
      if (!in_init[g_.first_literal_of[p] + i]) out.push_back(g_.first_negated_of[p] + i);
  }
  return out;
}

bool Grounder::goal_reached() const {
  for (const Atom& atom : d_.goal) {
    const LiteralId rid = g_.find_literal(atom);  // a radix id: nothing is materialized yet
    if (rid < 0 || order_[rid] < 0) return false;
  }
  return true;
}

// ----- matching preconditions against reached literals -------------------------------------------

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
    ObjectId& slot = args[bt::to_index(t.index)];
    if (slot == kUnbound) {
      if (!of_type(o, types[bt::to_index(t.index)])) return false;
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
    for (const Term& t : pre[j].args) bound += !t.is_param || args[bt::to_index(t.index)] != kUnbound;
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
      const std::int32_t o = order_[l];
      if (o >= 0 && o <= limit) extend(ai, trigger, latest, args, matched);
    }
    matched[best] = 0;
    return;
  }
  // Candidates: the shortest list among the bound positions, or every reached literal.
  const std::vector<LiteralId>* list = &by_block_[c.block];
  for (std::size_t i = 0; i < c.args.size(); ++i) {
    const Term& t = c.args[i];
    const ObjectId o = t.is_param ? args[bt::to_index(t.index)] : t.index;
    if (o == kUnbound) continue;
    const auto& candidates = by_arg_[arg_slot(c.block, i, o)];
    if (candidates.size() < list->size()) list = &candidates;
  }
  const std::vector<ObjectId> saved = args;
  // Indices, not iterators: emitting actions appends to these lists while they are walked.
  for (std::size_t i = 0; i < list->size() && !failed_; ++i) {
    const LiteralId l = (*list)[i];
    if (order_[l] > limit) break;  // lists are in reach order
    if (match(ai, c, l, args)) extend(ai, trigger, latest, args, matched);
    args = saved;
  }
  matched[best] = 0;
}

}  // namespace btforge::model::grounder
