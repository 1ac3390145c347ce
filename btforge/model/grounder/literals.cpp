// The literal table of the Grounder (btforge/model/grounder/grounder.hpp): Grounded::literals, their
// names, the condition vocabulary and the complements, materialized from radix ids once the
// actions are known (so pruning can keep only the reached literals), and the actions'
// radix ids renumbered to LiteralIds. Called by run() only.
#include "btforge/model/grounder/grounder.hpp"

#include <algorithm>
#include <string>

#include "btforge/bt/vocabulary.hpp"

namespace btforge::model::grounder {

// The literal table: every radix id, or when pruning (GroundLimits::keep_all_literals_up_to)
// the literals exploration reached, those init and the goal name, and the negations of all of
// them (an atom and its negation are both literals or neither). Ids keep the radix order.
void Grounder::materialize() {
  const bool prune = reachable_ && rid_count_ > limits_.keep_all_literals_up_to;
  std::vector<char> keep(rid_count_, prune ? 0 : 1);
  if (prune) {
    for (LiteralId rid : queue_) keep[static_cast<std::size_t>(rid)] = 1;
    for (const auto* list : {&d_.init, &d_.goal})
      for (const Atom& atom : *list)
        if (const LiteralId rid = g_.find_literal(atom); rid >= 0) keep[static_cast<std::size_t>(rid)] = 1;
    for (std::size_t rid = 0; rid < rid_count_; ++rid)
      if (keep[rid])
        if (const LiteralId c = rid_complement(static_cast<LiteralId>(rid)); c >= 0)
          keep[static_cast<std::size_t>(c)] = 1;
    g_.radix_to_id.assign(rid_count_, -1);
  }
  const auto kept = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 1));
  g_.vocabulary.reserve(kept, g_.actions.size());
  g_.literals.reserve(kept);
  g_.literal_names.reserve(kept);
  std::vector<ObjectId> args;
  std::vector<std::vector<std::string>> ports(d_.predicates.size());
  for (std::size_t p = 0; p < d_.predicates.size(); ++p) ports[p] = predicate_ports(d_, d_.predicates[p]);
  const std::size_t np = d_.predicates.size();
  std::vector<LiteralId> rid_of_id;
  for (std::size_t rid = 0; rid < rid_count_; ++rid) {
    if (!keep[rid]) continue;
    const std::size_t block = rid_block(static_cast<LiteralId>(rid));
    const std::size_t p = block % np;
    decode(static_cast<LiteralId>(rid), block, args);
    Atom atom;
    atom.predicate = static_cast<PredicateId>(p);
    atom.negated = block >= np;
    atom.args = args;
    std::vector<std::string> arg_names(args.size());
    for (std::size_t i = 0; i < args.size(); ++i) arg_names[i] = d_.objects[static_cast<std::size_t>(args[i])].name;
    const std::string head = atom.negated ? bt::negated_leaf_name(d_.predicates[p].name) : d_.predicates[p].name;
    std::string name = leaf_name(head, arg_names);
    if (!g_.radix_to_id.empty()) g_.radix_to_id[rid] = static_cast<LiteralId>(g_.literals.size());
    rid_of_id.push_back(static_cast<LiteralId>(rid));
    g_.vocabulary.add_condition(bt::LeafInfo{name, head, std::move(arg_names), ports[p]});
    g_.literal_names.push_back(std::move(name));
    g_.literals.push_back(std::move(atom));
  }
  auto id_of = [&](LiteralId rid) {
    return g_.radix_to_id.empty() ? rid : g_.radix_to_id[static_cast<std::size_t>(rid)];
  };
  g_.complement.assign(g_.literals.size(), -1);
  for (std::size_t id = 0; id < rid_of_id.size(); ++id)
    if (const LiteralId c = rid_complement(rid_of_id[id]); c >= 0) g_.complement[id] = id_of(c);
  // Actions speak radix ids until now; a deleted atom that is no literal never holds.
  for (GroundAction& a : g_.actions)
    for (auto* list : {&a.pre, &a.add, &a.del}) {
      std::vector<LiteralId> out;
      out.reserve(list->size());
      for (LiteralId rid : *list)
        if (const LiteralId id = id_of(rid); id >= 0) out.push_back(id);
      *list = std::move(out);
    }
}

}  // namespace btforge::model::grounder
