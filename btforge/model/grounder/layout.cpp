// The shape of the literal tables (btforge/model/grounder/grounder.hpp), decided before any action is
// grounded: which predicates are static (no action adds or deletes them; in reachable mode their
// preconditions are compiled away) and which get a table of negated literals; counts that
// saturate instead of overflowing, with the full grounding's action count checked against
// GroundLimits::max_ground_actions; then the mixed-radix layout: every type-correct atom gets a
// radix id, positive tables predicate by predicate, then the negated ones, and a radix id's
// table, objects and negation. find_static_and_negated(), check_full_action_count() and
// build_layout() are called by run(); the radix-id helpers by every part that speaks radix ids.
#include "btforge/model/grounder/grounder.hpp"

#include <algorithm>
#include <iterator>
#include <limits>

namespace btforge::model::grounder {

// ----- static and negated predicates -------------------------------------------------------------

// Static: no action adds or deletes the predicate. Negated: some precondition or goal says
// "not", or a conditional effect tests it, so the predicate gets a table of negated literals.
void Grounder::find_static_and_negated() {
  const std::size_t np = d_.predicates.size();
  static_.assign(np, 1);
  negated_.assign(np, 0);
  added_.assign(np, 0);
  deleted_.assign(np, 0);
  for (const auto& a : d_.actions) {
    for (const auto& lt : a.add) added_[lt.predicate] = 1;
    for (const auto& lt : a.del) deleted_[lt.predicate] = 1;
    for (const auto& lt : a.pre)
      if (lt.negated) negated_[lt.predicate] = 1;
    for (const auto& ce : a.conditional) {
      for (const auto& lt : ce.add) added_[lt.predicate] = 1;
      for (const auto& lt : ce.del) deleted_[lt.predicate] = 1;
    }
  }
  for (std::size_t p = 0; p < np; ++p) static_[p] = !added_[p] && !deleted_[p];
  // A conditional effect's condition splits its action into variants that require the literal
  // or its negation (conditional.cpp), so a fluent condition needs the negated table either way.
  for (const auto& a : d_.actions)
    for (const auto& ce : a.conditional)
      for (const auto& lt : ce.condition)
        if (lt.negated || !static_[lt.predicate]) negated_[lt.predicate] = 1;
  for (const auto& atom : d_.goal)
    if (atom.negated) negated_[atom.predicate] = 1;
}

// ----- saturating counts and the full grounding's limit ------------------------------------------

namespace {

constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

}  // namespace

std::uint64_t mul_sat(std::uint64_t a, std::uint64_t b) {
  if (a == 0 || b == 0) return 0;
  if (a > kSaturated / b) return kSaturated;
  return a * b;
}
std::uint64_t add_sat(std::uint64_t a, std::uint64_t b) { return a > kSaturated - b ? kSaturated : a + b; }
std::string count_text(std::uint64_t n) {
  return n == kSaturated ? std::string("more than 18446744073709551615") : std::to_string(n);
}

std::uint64_t Grounder::full_action_count() const {
  std::uint64_t n = 0;
  for (const auto& a : d_.actions) {
    std::uint64_t c = 1;
    for (TypeId t : a.param_types) c = mul_sat(c, type_size(t));
    n = add_sat(n, c);
  }
  return n;
}

bool Grounder::check_full_action_count() {
  std::uint64_t n_actions = 0;
  std::size_t biggest = 0;
  std::uint64_t biggest_count = 0;
  for (std::size_t a = 0; a < d_.actions.size(); ++a) {
    std::uint64_t c = 1;
    for (TypeId t : d_.actions[a].param_types) c = mul_sat(c, type_size(t));
    n_actions = add_sat(n_actions, c);
    if (c > biggest_count) {
      biggest_count = c;
      biggest = a;
    }
  }
  if (n_actions > id_cap_)
    return fail(d_.actions[biggest].loc, "grounding would create " + count_text(n_actions) +
                                             " ground actions, more than the limit " + std::to_string(id_cap_) +
                                             " (--max-ground)");
  return true;
}

// ----- the mixed-radix layout --------------------------------------------------------------------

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
      auto& slot = g_.position_in_type[t][bt::to_index(objs[i])];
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
    const auto& objs = d_.type(pred.params[i]).objects;
    const auto size = static_cast<std::int64_t>(objs.size());
    args[i] = objs[bt::to_index(rest % size)];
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
