// The mixed-radix literal layout (btforge/model/grounder/grounder.hpp): every type-correct atom gets a
// radix id, positive tables predicate by predicate, then the negated ones; the table a radix id
// lies in, its objects and its negation. build_layout() is called by run(); the others by every
// part that speaks radix ids (compile, emit, explore, match, literals).
#include "btforge/model/grounder/grounder.hpp"

#include <algorithm>
#include <iterator>
#include <limits>

namespace btforge::model::grounder {

bool Grounder::build_layout() {
  const std::size_t np = d_.predicates.size();
  std::uint64_t n_literals = 0;
  std::size_t biggest = 0;
  std::uint64_t biggest_count = 0;
  for (std::size_t p = 0; p < np; ++p) {
    std::uint64_t c = 1;
    for (TypeId t : d_.predicates[p].params) c = mul_sat(c, type_size(t));
    if (negated_[p]) c = mul_sat(c, 2);
    n_literals = add_sat(n_literals, c);
    if (c > biggest_count) {
      biggest_count = c;
      biggest = p;
    }
  }
  const std::uint64_t literal_cap = std::min<std::uint64_t>(
      limits_.max_ground_literals, static_cast<std::uint64_t>(std::numeric_limits<LiteralId>::max()));
  if (n_literals > literal_cap)
    return fail(d_.predicates[biggest].loc, "grounding would create " + count_text(n_literals) +
                                                " ground literals, more than the limit " + std::to_string(literal_cap));
  g_.domain = owned_;
  const std::size_t n_obj = d_.objects.size();
  g_.position_in_type.assign(d_.types.size(), std::vector<std::int32_t>(n_obj, -1));
  for (std::size_t t = 0; t < d_.types.size(); ++t) {
    const auto& objs = d_.types[t].objects;
    for (std::size_t i = 0; i < objs.size(); ++i) {
      auto& slot = g_.position_in_type[t][static_cast<std::size_t>(objs[i])];
      if (slot < 0) slot = static_cast<std::int32_t>(i);
    }
  }
  g_.first_literal_of.assign(np, 0);
  g_.first_negated_of.assign(np, -1);
  block_size_.assign(np, 0);
  // Radix ids: positive tables predicate by predicate, then the negated ones in the same order.
  LiteralId next = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t p = 0; p < np; ++p) {
      if (pass == 1 && !negated_[p]) continue;
      std::uint64_t count = 1;
      for (TypeId t : d_.predicates[p].params) count *= type_size(t);
      block_size_[p] = static_cast<LiteralId>(count);
      (pass == 0 ? g_.first_literal_of : g_.first_negated_of)[p] = next;
      if (count > 0) block_starts_.push_back({next, pass == 0 ? p : np + p});
      next += static_cast<LiteralId>(count);
    }
  rid_count_ = static_cast<std::size_t>(next);
  return true;
}

// The table (block) a radix id lies in: predicate p, or predicate count + p when negated.
std::size_t Grounder::rid_block(LiteralId rid) const {
  auto it = std::upper_bound(block_starts_.begin(), block_starts_.end(), std::make_pair(rid, ~std::size_t{0}));
  return std::prev(it)->second;
}

LiteralId Grounder::block_base(std::size_t block) const {
  const std::size_t np = d_.predicates.size();
  return block < np ? g_.first_literal_of[block] : g_.first_negated_of[block - np];
}

// The objects of a radix id, into `args` (mixed radix, last argument fastest).
void Grounder::decode(LiteralId rid, std::size_t block, std::vector<ObjectId>& args) const {
  const Predicate& pred = d_.predicates[block % d_.predicates.size()];
  std::int64_t rest = rid - block_base(block);
  args.resize(pred.params.size());
  for (std::size_t i = pred.params.size(); i-- > 0;) {
    const auto& objs = d_.types[static_cast<std::size_t>(pred.params[i])].objects;
    const auto size = static_cast<std::int64_t>(objs.size());
    args[i] = objs[static_cast<std::size_t>(rest % size)];
    rest /= size;
  }
}

// The negation of a radix id (or the atom of a negation); -1 when its predicate has none.
LiteralId Grounder::rid_complement(LiteralId rid) const {
  const std::size_t np = d_.predicates.size();
  const std::size_t block = rid_block(rid);
  const std::size_t p = block % np;
  if (!negated_[p]) return -1;
  return block < np ? rid - g_.first_literal_of[p] + g_.first_negated_of[p]
                    : rid - g_.first_negated_of[p] + g_.first_literal_of[p];
}

}  // namespace btforge::model::grounder
