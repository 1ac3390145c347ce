#include "model/grounding.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <utility>

namespace btforge::model {
namespace {

constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

std::uint64_t mul_sat(std::uint64_t a, std::uint64_t b) {
  if (a == 0 || b == 0) return 0;
  if (a > kSaturated / b) return kSaturated;
  return a * b;
}
std::uint64_t add_sat(std::uint64_t a, std::uint64_t b) { return a > kSaturated - b ? kSaturated : a + b; }
std::string count_text(std::uint64_t n) {
  return n == kSaturated ? std::string("more than 18446744073709551615") : std::to_string(n);
}

// A ground name: "on(a,b)", or the bare head without arguments.
std::string leaf_name(const std::string& head, const std::vector<std::string>& args) {
  if (args.empty()) return head;
  std::size_t len = head.size() + 2;
  for (const auto& a : args) len += a.size() + 1;
  std::string out;
  out.reserve(len);
  out += head;
  out += '(';
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i) out += ',';
    out += args[i];
  }
  out += ')';
  return out;
}

// BehaviorTree.CPP rejects port names that are empty, do not start with a letter, or are
// "name"/"ID" (its own attributes).
bool usable_port_name(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return s != "name" && s != "ID";
}

// Ports of a predicate leaf: the slot types' names when they are distinct and usable
// (`<On block="a" support="b"/>` reads better than arg1/arg2), else arg1..argN.
std::vector<std::string> predicate_ports(const Domain& d, const Predicate& p) {
  std::vector<std::string> names;
  for (TypeId t : p.params) names.push_back(d.types[static_cast<std::size_t>(t)].name);
  bool ok = std::all_of(names.begin(), names.end(), usable_port_name);
  for (std::size_t i = 0; ok && i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j)
      if (names[i] == names[j]) ok = false;
  if (!ok)
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = "arg" + std::to_string(i + 1);
  return names;
}

std::vector<std::string> action_ports(const ActionTemplate& a) {
  std::vector<std::string> names = a.param_names;
  bool ok = std::all_of(names.begin(), names.end(), usable_port_name);
  if (!ok)
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = "arg" + std::to_string(i + 1);
  return names;
}

// Why a Domain cannot be grounded (ids out of range): the loader never produces one, but a
// Domain built by hand must not crash the grounder. Empty when consistent.
std::string inconsistency(const Domain& d) {
  const auto n_obj = static_cast<int>(d.objects.size());
  const auto n_type = static_cast<int>(d.types.size());
  const auto n_pred = static_cast<int>(d.predicates.size());
  for (const auto& t : d.types)
    for (ObjectId o : t.objects)
      if (o < 0 || o >= n_obj) return "type '" + t.name + "' lists an unknown object id";
  for (const auto& p : d.predicates)
    for (TypeId t : p.params)
      if (t < 0 || t >= n_type) return "predicate '" + p.name + "' has an unknown parameter type";
  auto check_atom = [&](const Atom& a) -> bool {
    if (a.predicate < 0 || a.predicate >= n_pred) return false;
    const auto& p = d.predicates[static_cast<std::size_t>(a.predicate)];
    if (a.args.size() != p.params.size()) return false;
    for (ObjectId o : a.args)
      if (o < 0 || o >= n_obj) return false;
    return true;
  };
  for (const auto& a : d.init)
    if (!check_atom(a)) return "an init literal has an unknown predicate, object or arity";
  for (const auto& a : d.goal)
    if (!check_atom(a)) return "a goal literal has an unknown predicate, object or arity";
  for (const auto& a : d.actions) {
    if (a.param_names.size() != a.param_types.size())
      return "action '" + a.name + "' has parameter names and types of different lengths";
    for (TypeId t : a.param_types)
      if (t < 0 || t >= n_type) return "action '" + a.name + "' has an unknown parameter type";
    for (const auto& c : a.constraints)
      for (const Term* term : {&c.left, &c.right}) {
        if (term->is_param && (term->index < 0 || term->index >= static_cast<int>(a.param_names.size())))
          return "action '" + a.name + "' constrains an unknown parameter index";
        if (!term->is_param && (term->index < 0 || term->index >= n_obj))
          return "action '" + a.name + "' constrains an unknown object";
      }
    for (const auto* list : {&a.pre, &a.add, &a.del})
      for (const auto& lt : *list) {
        if (lt.predicate < 0 || lt.predicate >= n_pred) return "action '" + a.name + "' uses an unknown predicate";
        if (lt.args.size() != d.predicates[static_cast<std::size_t>(lt.predicate)].params.size())
          return "action '" + a.name + "' uses a predicate with the wrong arity";
        for (const auto& term : lt.args) {
          if (term.is_param && (term.index < 0 || term.index >= static_cast<int>(a.param_names.size())))
            return "action '" + a.name + "' uses an unknown parameter index";
          if (!term.is_param && (term.index < 0 || term.index >= n_obj))
            return "action '" + a.name + "' uses an unknown object";
        }
      }
  }
  return {};
}

// A literal template compiled for fast grounding: id = base + sum(stride_i * position of arg i
// in slot type i).
struct CompiledLiteral {
  LiteralId base = 0;
  std::size_t block = 0;  // which literal table: predicate, or predicate count + predicate if negated
  bool is_static = false;
  std::vector<const std::int32_t*> position;  // per arg: position_in_type row of its slot type
  std::vector<std::int64_t> stride;
  std::vector<Term> args;
};

struct CompiledAction {
  std::vector<CompiledLiteral> pre, add, del;
};

constexpr ObjectId kUnbound = -1;

}  // namespace

LiteralId Grounded::find_literal(const Atom& atom) const {
  if (!domain || atom.predicate < 0 || static_cast<std::size_t>(atom.predicate) >= first_literal_of.size()) return -1;
  const Predicate& p = domain->predicates[static_cast<std::size_t>(atom.predicate)];
  if (atom.args.size() != p.params.size()) return -1;
  const LiteralId base = atom.negated ? first_negated_of[static_cast<std::size_t>(atom.predicate)]
                                      : first_literal_of[static_cast<std::size_t>(atom.predicate)];
  if (base < 0) return -1;
  std::int64_t id = 0;
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    const ObjectId o = atom.args[i];
    const auto& row = position_in_type[static_cast<std::size_t>(p.params[i])];
    if (o < 0 || static_cast<std::size_t>(o) >= row.size() || row[static_cast<std::size_t>(o)] < 0) return -1;
    const auto size = static_cast<std::int64_t>(domain->types[static_cast<std::size_t>(p.params[i])].objects.size());
    id = id * size + row[static_cast<std::size_t>(o)];
  }
  const std::int64_t rid = base + id;
  if (radix_to_id.empty()) return static_cast<LiteralId>(rid);
  return rid < static_cast<std::int64_t>(radix_to_id.size()) ? radix_to_id[static_cast<std::size_t>(rid)] : -1;
}

namespace {

// Builds a Grounded: the literal tables, then the actions (all bindings, or the reachable ones).
class Grounder {
 public:
  Grounder(std::shared_ptr<const Domain> d, const GroundLimits& limits, GroundResult& result)
      : owned_(std::move(d)), d_(*owned_), limits_(limits), result_(result) {}

  bool run() {
    if (const std::string why = inconsistency(d_); !why.empty())
      return fail(SourceLoc{d_.file, 0, 0}, "inconsistent domain: " + why);
    id_cap_ = std::min<std::uint64_t>(limits_.max_ground_actions,
                                      static_cast<std::uint64_t>(std::numeric_limits<LiteralId>::max()));
    find_static_and_negated();
    if (!limits_.reachable_only && !check_full_action_count()) return false;
    if (!build_layout()) return false;
    compile_actions();
    reachable_ = limits_.reachable_only;
    if (reachable_) {
      explore();
      // A goal the relaxation never reaches makes the task unsolvable; a small task is then
      // grounded in full, so the planner can say which precondition no action provides
      // (planner/reachability.cpp explains through the unreachable actions).
      if (!failed_ && !goal_reached() && full_action_count() <= kFullFallbackActions) {
        reachable_ = false;
        g_.actions.clear();
        enumerate_all();
      }
    } else {
      enumerate_all();
    }
    if (failed_) return false;
    materialize();
    finish();
    return true;
  }

  Grounded take() { return std::move(g_); }

 private:
  bool fail(SourceLoc loc, std::string msg) {
    result_.diagnostics.push_back(Diagnostic{Severity::Error, std::move(loc), std::move(msg)});
    failed_ = true;
    return false;
  }
  std::uint64_t type_size(TypeId t) const {
    return static_cast<std::uint64_t>(d_.types[static_cast<std::size_t>(t)].objects.size());
  }

  // Static: no action adds or deletes the predicate. Negated: some precondition or goal says
  // "not", so the predicate gets a table of negated literals.
  void find_static_and_negated() {
    const std::size_t np = d_.predicates.size();
    static_.assign(np, 1);
    negated_.assign(np, 0);
    for (const auto& a : d_.actions) {
      for (const auto* list : {&a.add, &a.del})
        for (const auto& lt : *list) static_[static_cast<std::size_t>(lt.predicate)] = 0;
      for (const auto& lt : a.pre)
        if (lt.negated) negated_[static_cast<std::size_t>(lt.predicate)] = 1;
    }
    for (const auto& atom : d_.goal)
      if (atom.negated) negated_[static_cast<std::size_t>(atom.predicate)] = 1;
  }

  std::uint64_t full_action_count() const {
    std::uint64_t n = 0;
    for (const auto& a : d_.actions) {
      std::uint64_t c = 1;
      for (TypeId t : a.param_types) c = mul_sat(c, type_size(t));
      n = add_sat(n, c);
    }
    return n;
  }

  bool goal_reached() const {
    for (const Atom& atom : d_.goal) {
      const LiteralId rid = g_.find_literal(atom);  // a radix id: nothing is materialized yet
      if (rid < 0 || order_[static_cast<std::size_t>(rid)] < 0) return false;
    }
    return true;
  }

  bool check_full_action_count() {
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

  bool build_layout() {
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
                                                  " ground literals, more than the limit " +
                                                  std::to_string(literal_cap));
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
  std::size_t rid_block(LiteralId rid) const {
    auto it = std::upper_bound(block_starts_.begin(), block_starts_.end(), std::make_pair(rid, ~std::size_t{0}));
    return std::prev(it)->second;
  }
  LiteralId block_base(std::size_t block) const {
    const std::size_t np = d_.predicates.size();
    return block < np ? g_.first_literal_of[block] : g_.first_negated_of[block - np];
  }
  // The objects of a radix id, into `args` (mixed radix, last argument fastest).
  void decode(LiteralId rid, std::size_t block, std::vector<ObjectId>& args) const {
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
  LiteralId rid_complement(LiteralId rid) const {
    const std::size_t np = d_.predicates.size();
    const std::size_t block = rid_block(rid);
    const std::size_t p = block % np;
    if (!negated_[p]) return -1;
    return block < np ? rid - g_.first_literal_of[p] + g_.first_negated_of[p]
                      : rid - g_.first_negated_of[p] + g_.first_literal_of[p];
  }

  // The literal table: every radix id, or when pruning (GroundLimits::keep_all_literals_up_to)
  // the literals exploration reached, those init and the goal name, and the negations of all of
  // them (an atom and its negation are both literals or neither). Ids keep the radix order.
  void materialize() {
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

  CompiledLiteral compile(const LiteralTemplate& lt) const {
    const Predicate& pred = d_.predicates[static_cast<std::size_t>(lt.predicate)];
    const auto p = static_cast<std::size_t>(lt.predicate);
    CompiledLiteral c;
    // A negated literal of a predicate without a negated table cannot happen: every negated
    // precondition gave its predicate one (find_static_and_negated).
    c.base = lt.negated ? g_.first_negated_of[p] : g_.first_literal_of[p];
    c.block = lt.negated ? d_.predicates.size() + p : p;
    c.is_static = static_[p] != 0;
    c.args = lt.args;
    std::int64_t stride = 1;
    c.stride.assign(pred.params.size(), 0);
    c.position.assign(pred.params.size(), nullptr);
    for (std::size_t i = pred.params.size(); i-- > 0;) {
      c.stride[i] = stride;
      c.position[i] = g_.position_in_type[static_cast<std::size_t>(pred.params[i])].data();
      stride *= static_cast<std::int64_t>(type_size(pred.params[i]));
    }
    return c;
  }

  void compile_actions() {
    compiled_.resize(d_.actions.size());
    for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
      const ActionTemplate& a = d_.actions[ai];
      for (const auto& lt : a.pre) compiled_[ai].pre.push_back(compile(lt));
      for (const auto& lt : a.add) compiled_[ai].add.push_back(compile(lt));
      for (const auto& lt : a.del) compiled_[ai].del.push_back(compile(lt));
    }
  }

  // The literal a compiled template names under `args`; -1 when an argument is unbound or not
  // of its slot's type (only possible in a hand-built domain).
  static LiteralId literal_of(const CompiledLiteral& c, const std::vector<ObjectId>& args) {
    std::int64_t id = c.base;
    for (std::size_t i = 0; i < c.args.size(); ++i) {
      const ObjectId o = c.args[i].is_param ? args[static_cast<std::size_t>(c.args[i].index)] : c.args[i].index;
      if (o < 0) return -1;
      const std::int32_t pos = c.position[i][o];
      if (pos < 0) return -1;
      id += c.stride[i] * pos;
    }
    return static_cast<LiteralId>(id);
  }

  static ObjectId value(const Term& t, const std::vector<ObjectId>& args) {
    return t.is_param ? args[static_cast<std::size_t>(t.index)] : t.index;
  }

  // Whether the bound part of `args` meets the action's constraints (distinct parameters and
  // (in)equalities); unbound parameters are not judged yet.
  bool consistent(std::size_t ai, const std::vector<ObjectId>& args) const {
    const ActionTemplate& a = d_.actions[ai];
    if (a.distinct_params)
      for (std::size_t i = 0; i < args.size(); ++i)
        for (std::size_t j = i + 1; j < args.size(); ++j)
          if (args[i] >= 0 && args[i] == args[j]) return false;
    for (const TermConstraint& c : a.constraints) {
      const ObjectId l = value(c.left, args), r = value(c.right, args);
      if (l < 0 || r < 0) continue;
      if ((l == r) != c.equal) return false;
    }
    return true;
  }

  bool of_type(ObjectId o, TypeId t) const {
    return g_.position_in_type[static_cast<std::size_t>(t)][static_cast<std::size_t>(o)] >= 0;
  }

  // Records the ground action of a complete binding. In reachable mode, preconditions on static
  // predicates are left out (they hold: exploration matched them against init) and the add
  // effects become reached.
  void emit(std::size_t ai, const std::vector<ObjectId>& args) {
    if (failed_) return;
    const CompiledAction& ca = compiled_[ai];
    GroundAction ga;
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

  // ----- every binding ------------------------------------------------------------------------
  // Depth-first over parameters in order, last parameter fastest; a constraint broken by a
  // prefix prunes every binding below it.
  template <class Visit>
  void for_each_binding(std::size_t ai, std::vector<ObjectId>& args, std::size_t depth, Visit&& visit) {
    const ActionTemplate& a = d_.actions[ai];
    if (failed_) return;
    if (depth == a.param_types.size()) {
      visit(args);
      return;
    }
    if (args[depth] != kUnbound) {
      for_each_binding(ai, args, depth + 1, visit);
      return;
    }
    for (ObjectId o : d_.types[static_cast<std::size_t>(a.param_types[depth])].objects) {
      args[depth] = o;
      if (consistent(ai, args)) for_each_binding(ai, args, depth + 1, visit);
      if (failed_ || stop_enumeration_) break;
    }
    args[depth] = kUnbound;
  }

  void enumerate_all() {
    for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
      std::vector<ObjectId> args(d_.actions[ai].param_types.size(), kUnbound);
      for_each_binding(ai, args, 0, [&](const std::vector<ObjectId>& b) { emit(ai, b); });
    }
  }

  // ----- reachable bindings (the lifted delete relaxation) -----------------------------------
  // Literals are reached in order; a binding is found when its latest-reached precondition is
  // processed: that precondition is matched against the literal, the others against literals
  // reached no later (earlier-listed ones strictly earlier, so each binding is found once),
  // choosing at each step the precondition with the most arguments already bound and the
  // shortest list of candidates.
  void reach(LiteralId l) {
    auto& order = order_[static_cast<std::size_t>(l)];
    if (order >= 0) return;
    order = static_cast<std::int32_t>(queue_.size());
    queue_.push_back(l);
    const std::size_t block = rid_block(l);
    decode(l, block, scratch_);
    by_block_[block].push_back(l);
    for (std::size_t i = 0; i < scratch_.size(); ++i) by_arg_[arg_slot(block, i, scratch_[i])].push_back(l);
  }
  std::size_t arg_slot(std::size_t block, std::size_t position, ObjectId o) const {
    return block_arg_offset_[block] + position * d_.objects.size() + static_cast<std::size_t>(o);
  }

  void explore() {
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
      for (std::size_t k = 0; k < compiled_[ai].pre.size(); ++k)
        triggers_[compiled_[ai].pre[k].block].push_back({ai, k});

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
      const auto& types = d_.actions[static_cast<std::size_t>(a.template_index)].param_types;
      return g_.position_in_type[static_cast<std::size_t>(types[i])][static_cast<std::size_t>(a.args[i])];
    };
    std::sort(perm.begin(), perm.end(), [&](std::size_t x, std::size_t y) {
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

  std::vector<LiteralId> initial_literals() const {
    std::vector<LiteralId> out;
    std::vector<char> in_init(rid_count_, 0);
    for (const Atom& atom : d_.init) {
      const LiteralId l = g_.find_literal(atom);  // a radix id: nothing is materialized yet
      if (l >= 0 && !in_init[static_cast<std::size_t>(l)]) {
        in_init[static_cast<std::size_t>(l)] = 1;
        out.push_back(l);
      }
    }
    // Closed world: the negation of every atom init does not list holds.
    for (std::size_t p = 0; p < d_.predicates.size(); ++p) {
      if (!negated_[p]) continue;
      for (LiteralId i = 0; i < block_size_[p]; ++i)
        if (!in_init[static_cast<std::size_t>(g_.first_literal_of[p] + i)]) out.push_back(g_.first_negated_of[p] + i);
    }
    return out;
  }

  // Binds the arguments of precondition `c` to those of literal `l`; false on a clash.
  bool match(std::size_t ai, const CompiledLiteral& c, LiteralId l, std::vector<ObjectId>& args) {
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

  void extend(std::size_t ai, std::size_t trigger, std::int32_t latest, std::vector<ObjectId>& args,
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

  // ----- tables and warnings -----------------------------------------------------------------
  void finish() {
    const std::size_t nl = g_.literals.size();
    g_.achievers.assign(nl, {});
    g_.deleters.assign(nl, {});
    std::vector<std::size_t> per_template(d_.actions.size(), 0);
    for (std::size_t a = 0; a < g_.actions.size(); ++a) {
      GroundAction& ga = g_.actions[a];
      const ActionTemplate& t = d_.actions[static_cast<std::size_t>(ga.template_index)];
      ++per_template[static_cast<std::size_t>(ga.template_index)];
      std::vector<std::string> arg_names(ga.args.size());
      for (std::size_t i = 0; i < ga.args.size(); ++i)
        arg_names[i] = d_.objects[static_cast<std::size_t>(ga.args[i])].name;
      ga.name = leaf_name(t.name, arg_names);
      g_.vocabulary.add_action(bt::LeafInfo{ga.name, t.name, std::move(arg_names), action_ports(t)});
      for (LiteralId l : ga.add) g_.achievers[static_cast<std::size_t>(l)].push_back(static_cast<ActionId>(a));
      for (LiteralId l : ga.del) g_.deleters[static_cast<std::size_t>(l)].push_back(static_cast<ActionId>(a));
    }
    std::vector<char> in_init(nl, 0);
    for (const Atom& atom : d_.init) {
      const LiteralId l = g_.find_literal(atom);
      if (l >= 0 && !in_init[static_cast<std::size_t>(l)]) {
        in_init[static_cast<std::size_t>(l)] = 1;
        g_.init.push_back(l);
      }
    }
    for (std::size_t l = 0; l < nl; ++l)
      if (g_.literals[l].negated && !in_init[static_cast<std::size_t>(g_.complement[l])])
        g_.init.push_back(static_cast<LiteralId>(l));
    for (const Atom& atom : d_.goal) {
      const LiteralId l = g_.find_literal(atom);
      if (l >= 0 && std::find(g_.goal.begin(), g_.goal.end(), l) == g_.goal.end()) g_.goal.push_back(l);
    }
    const std::vector<char> applicable = relaxed_applicable();
    std::vector<char> any_applicable(d_.actions.size(), 0);
    for (std::size_t a = 0; a < g_.actions.size(); ++a)
      if (applicable[a]) any_applicable[static_cast<std::size_t>(g_.actions[a].template_index)] = 1;
    for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
      if (any_applicable[ai]) continue;
      const ActionTemplate& a = d_.actions[ai];
      if (per_template[ai] == 0 && !has_binding(ai)) {
        result_.diagnostics.push_back(Diagnostic{Severity::Warning, a.loc,
                                                 "action '" + a.name +
                                                     "' has no grounding: its parameters cannot bind " +
                                                     (a.distinct_params ? "distinct " : "") + "objects of their types" +
                                                     (a.constraints.empty() ? "" : " that meet its (in)equalities")});
        continue;
      }
      result_.diagnostics.push_back(
          Diagnostic{Severity::Warning, a.loc,
                     "action '" + a.name + "' can never apply: no grounding's preconditions are reachable from init"});
    }
  }

  bool has_binding(std::size_t ai) {
    // A member buffer, not a local: GCC 12 at -O2 reports a false -Wfree-nonheap-object on the
    // local vector's destructor once for_each_binding is inlined here.
    std::vector<ObjectId>& args = binding_probe_;
    args.assign(d_.actions[ai].param_types.size(), kUnbound);
    bool found = false;
    stop_enumeration_ = false;
    for_each_binding(ai, args, 0, [&](const std::vector<ObjectId>&) {
      found = true;
      stop_enumeration_ = true;
    });
    stop_enumeration_ = false;
    return found;
  }

  // Delete relaxation over the ground actions from init: which can ever apply.
  std::vector<char> relaxed_applicable() const {
    const std::size_t nl = g_.literals.size(), na = g_.actions.size();
    std::vector<char> reached(nl, 0), applicable(na, 0);
    std::vector<std::vector<ActionId>> consumers(nl);
    std::vector<std::size_t> missing(na, 0);
    std::vector<LiteralId> queue;
    for (std::size_t a = 0; a < na; ++a) {
      missing[a] = g_.actions[a].pre.size();
      for (LiteralId l : g_.actions[a].pre) consumers[static_cast<std::size_t>(l)].push_back(static_cast<ActionId>(a));
    }
    auto reach_literal = [&](LiteralId l) {
      if (!reached[static_cast<std::size_t>(l)]) {
        reached[static_cast<std::size_t>(l)] = 1;
        queue.push_back(l);
      }
    };
    auto reach_action = [&](std::size_t a) {
      applicable[a] = 1;
      for (LiteralId l : g_.actions[a].add) reach_literal(l);
    };
    for (LiteralId l : g_.init) reach_literal(l);
    for (std::size_t a = 0; a < na; ++a)
      if (missing[a] == 0) reach_action(a);
    while (!queue.empty()) {
      const LiteralId l = queue.back();
      queue.pop_back();
      for (ActionId a : consumers[static_cast<std::size_t>(l)])
        if (--missing[static_cast<std::size_t>(a)] == 0) reach_action(static_cast<std::size_t>(a));
    }
    return applicable;
  }

  std::shared_ptr<const Domain> owned_;
  const Domain& d_;
  const GroundLimits& limits_;
  GroundResult& result_;
  Grounded g_;
  bool failed_ = false;
  bool stop_enumeration_ = false;
  std::vector<ObjectId> binding_probe_;  // has_binding's argument buffer
  bool reachable_ = true;                // grounding by reachability (false: every binding, as written)
  static constexpr std::uint64_t kFullFallbackActions = 100'000;
  std::uint64_t id_cap_ = 0;
  std::vector<char> static_, negated_;  // per predicate
  std::vector<CompiledAction> compiled_;
  // Radix ids: every type-correct literal's place in the mixed-radix layout (find_literal).
  std::size_t rid_count_ = 0;
  std::vector<LiteralId> block_size_;                            // per predicate
  std::vector<std::pair<LiteralId, std::size_t>> block_starts_;  // (first radix id, block), sorted
  std::vector<ObjectId> scratch_;                                // decode's output
  // Exploration state.
  std::vector<std::int32_t> order_;               // LiteralId -> when reached, -1
  std::vector<LiteralId> queue_;                  // reached literals in order
  std::vector<std::vector<LiteralId>> by_block_;  // table -> its reached literals
  std::vector<std::size_t> block_arg_offset_;
  std::vector<std::vector<LiteralId>> by_arg_;                              // (table, position, object) -> literals
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> triggers_;  // table -> (action, pre)
};

}  // namespace

GroundResult ground(std::shared_ptr<const Domain> d, const GroundLimits& limits) {
  GroundResult result;
  Grounder grounder(std::move(d), limits, result);
  if (grounder.run()) result.grounded = grounder.take();
  return result;
}

GroundResult ground(const Domain& d, const GroundLimits& limits) {
  return ground(std::make_shared<const Domain>(d), limits);
}

}  // namespace btforge::model
