#include "model/grounding.hpp"

#include <algorithm>
#include <cctype>
#include <limits>

namespace btforge::model {
namespace {

constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

std::uint64_t mul_sat(std::uint64_t a, std::uint64_t b) {
  if (a == 0 || b == 0) return 0;
  if (a > kSaturated / b) return kSaturated;
  return a * b;
}
std::uint64_t add_sat(std::uint64_t a, std::uint64_t b) {
  return a > kSaturated - b ? kSaturated : a + b;
}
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
    for (const auto* list : {&a.pre, &a.add, &a.del})
      for (const auto& lt : *list) {
        if (lt.predicate < 0 || lt.predicate >= n_pred)
          return "action '" + a.name + "' uses an unknown predicate";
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
  std::vector<const std::int32_t*> position;  // per arg: position_in_type row of its slot type
  std::vector<std::int64_t> stride;
  std::vector<Term> args;
};

}  // namespace

LiteralId Grounded::find_literal(const Atom& atom) const {
  if (!domain || atom.predicate < 0 ||
      static_cast<std::size_t>(atom.predicate) >= first_literal_of.size())
    return -1;
  const Predicate& p = domain->predicates[static_cast<std::size_t>(atom.predicate)];
  if (atom.args.size() != p.params.size()) return -1;
  std::int64_t id = 0;
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    const ObjectId o = atom.args[i];
    const auto& row = position_in_type[static_cast<std::size_t>(p.params[i])];
    if (o < 0 || static_cast<std::size_t>(o) >= row.size() || row[static_cast<std::size_t>(o)] < 0)
      return -1;
    const auto size = static_cast<std::int64_t>(
        domain->types[static_cast<std::size_t>(p.params[i])].objects.size());
    id = id * size + row[static_cast<std::size_t>(o)];
  }
  return first_literal_of[static_cast<std::size_t>(atom.predicate)] + static_cast<LiteralId>(id);
}

GroundResult ground(const Domain& d, const GroundLimits& limits) {
  GroundResult result;
  auto fail = [&](SourceLoc loc, std::string msg) {
    result.diagnostics.push_back(Diagnostic{Severity::Error, std::move(loc), std::move(msg)});
    return std::move(result);
  };
  if (const std::string why = inconsistency(d); !why.empty())
    return fail(SourceLoc{d.file, 0, 0}, "inconsistent domain: " + why);

  // Bounds first, before anything is allocated: ids are int32 and the limit is the user's.
  const std::uint64_t id_cap =
      std::min<std::uint64_t>(limits.max_ground_actions,
                              static_cast<std::uint64_t>(std::numeric_limits<LiteralId>::max()));
  auto type_size = [&](TypeId t) {
    return static_cast<std::uint64_t>(d.types[static_cast<std::size_t>(t)].objects.size());
  };
  std::uint64_t n_actions = 0;
  std::size_t biggest_action = 0;
  std::uint64_t biggest_action_count = 0;
  for (std::size_t a = 0; a < d.actions.size(); ++a) {
    std::uint64_t c = 1;
    for (TypeId t : d.actions[a].param_types) c = mul_sat(c, type_size(t));
    n_actions = add_sat(n_actions, c);
    if (c > biggest_action_count) {
      biggest_action_count = c;
      biggest_action = a;
    }
  }
  if (n_actions > id_cap)
    return fail(d.actions[biggest_action].loc,
                "grounding would create " + count_text(n_actions) +
                    " ground actions, more than the limit " + std::to_string(id_cap) +
                    " (--max-ground)");

  std::uint64_t n_literals = 0;
  std::size_t biggest_pred = 0;
  std::uint64_t biggest_pred_count = 0;
  for (std::size_t p = 0; p < d.predicates.size(); ++p) {
    std::uint64_t c = 1;
    for (TypeId t : d.predicates[p].params) c = mul_sat(c, type_size(t));
    n_literals = add_sat(n_literals, c);
    if (c > biggest_pred_count) {
      biggest_pred_count = c;
      biggest_pred = p;
    }
  }
  if (n_literals > id_cap)
    return fail(d.predicates[biggest_pred].loc,
                "grounding would create " + count_text(n_literals) +
                    " ground literals, more than the limit " + std::to_string(id_cap) +
                    " (--max-ground)");
  Grounded g;
  g.domain = &d;
  const std::size_t n_obj = d.objects.size();
  g.position_in_type.assign(d.types.size(), std::vector<std::int32_t>(n_obj, -1));
  for (std::size_t t = 0; t < d.types.size(); ++t) {
    const auto& objs = d.types[t].objects;
    for (std::size_t i = 0; i < objs.size(); ++i) {
      auto& slot = g.position_in_type[t][static_cast<std::size_t>(objs[i])];
      if (slot < 0) slot = static_cast<std::int32_t>(i);
    }
  }

  // Literals: predicate by predicate, arguments in mixed radix (last argument fastest).
  g.literals.reserve(n_literals);
  g.literal_names.reserve(n_literals);
  g.first_literal_of.resize(d.predicates.size());
  for (std::size_t p = 0; p < d.predicates.size(); ++p) {
    const Predicate& pred = d.predicates[p];
    g.first_literal_of[p] = static_cast<LiteralId>(g.literals.size());
    const std::size_t arity = pred.params.size();
    std::vector<std::size_t> digit(arity, 0);
    bool empty = false;
    for (TypeId t : pred.params) empty = empty || type_size(t) == 0;
    if (empty) continue;
    const auto ports = predicate_ports(d, pred);
    while (true) {
      Atom atom;
      atom.predicate = static_cast<PredicateId>(p);
      atom.args.resize(arity);
      std::vector<std::string> arg_names(arity);
      for (std::size_t i = 0; i < arity; ++i) {
        atom.args[i] = d.types[static_cast<std::size_t>(pred.params[i])].objects[digit[i]];
        arg_names[i] = d.objects[static_cast<std::size_t>(atom.args[i])].name;
      }
      std::string name = leaf_name(pred.name, arg_names);
      g.vocabulary.add_condition(bt::LeafInfo{name, pred.name, std::move(arg_names), ports});
      g.literal_names.push_back(std::move(name));
      g.literals.push_back(std::move(atom));
      bool done = true;
      for (std::size_t i = arity; i-- > 0;) {
        if (++digit[i] < type_size(pred.params[i])) {
          done = false;
          break;
        }
        digit[i] = 0;
      }
      if (done) break;
    }
  }

  // Actions: every binding of distinct objects, parameters in order, last parameter fastest.
  std::vector<std::size_t> template_first(d.actions.size() + 1, 0);
  std::vector<char> used(n_obj, 0);
  for (std::size_t ai = 0; ai < d.actions.size(); ++ai) {
    const ActionTemplate& a = d.actions[ai];
    template_first[ai] = g.actions.size();
    auto compile = [&](const std::vector<LiteralTemplate>& list) {
      std::vector<CompiledLiteral> out;
      for (const auto& lt : list) {
        const Predicate& pred = d.predicates[static_cast<std::size_t>(lt.predicate)];
        CompiledLiteral c;
        c.base = g.first_literal_of[static_cast<std::size_t>(lt.predicate)];
        c.args = lt.args;
        std::int64_t stride = 1;
        c.stride.assign(pred.params.size(), 0);
        c.position.assign(pred.params.size(), nullptr);
        for (std::size_t i = pred.params.size(); i-- > 0;) {
          c.stride[i] = stride;
          c.position[i] = g.position_in_type[static_cast<std::size_t>(pred.params[i])].data();
          stride *= static_cast<std::int64_t>(type_size(pred.params[i]));
        }
        out.push_back(std::move(c));
      }
      return out;
    };
    const auto pre = compile(a.pre), add = compile(a.add), del = compile(a.del);
    const auto ports = action_ports(a);
    const std::size_t n_params = a.param_types.size();
    std::vector<ObjectId> args(n_params);
    // Ids of a compiled list under the current binding; false when some argument is not of its
    // slot's type (only possible in a hand-built domain), which drops the binding.
    auto instantiate = [&](const std::vector<CompiledLiteral>& list, std::vector<LiteralId>& out) {
      out.clear();
      for (const auto& c : list) {
        std::int64_t id = c.base;
        for (std::size_t i = 0; i < c.args.size(); ++i) {
          const ObjectId o = c.args[i].is_param ? args[static_cast<std::size_t>(c.args[i].index)]
                                                : c.args[i].index;
          const std::int32_t pos = c.position[i][o];
          if (pos < 0) return false;
          id += c.stride[i] * pos;
        }
        const auto lid = static_cast<LiteralId>(id);
        if (std::find(out.begin(), out.end(), lid) == out.end()) out.push_back(lid);
      }
      return true;
    };
    std::vector<LiteralId> pre_ids, add_ids, del_ids;
    auto emit = [&]() {
      if (!instantiate(pre, pre_ids) || !instantiate(add, add_ids) || !instantiate(del, del_ids))
        return;
      GroundAction ga;
      ga.template_index = static_cast<int>(ai);
      ga.args = args;
      ga.pre = pre_ids;
      ga.add = add_ids;
      ga.del = del_ids;
      ga.duration_ticks = a.duration_ticks;
      std::vector<std::string> arg_names(n_params);
      for (std::size_t i = 0; i < n_params; ++i)
        arg_names[i] = d.objects[static_cast<std::size_t>(args[i])].name;
      ga.name = leaf_name(a.name, arg_names);
      g.vocabulary.add_action(bt::LeafInfo{ga.name, a.name, std::move(arg_names), ports});
      g.actions.push_back(std::move(ga));
    };
    // Depth-first over parameters; `used` enforces distinct objects as the binding grows, so
    // a clash prunes the whole subtree of bindings below it.
    std::vector<std::size_t> choice(n_params, 0);
    std::size_t depth = 0;
    if (n_params == 0) {
      emit();
      continue;
    }
    while (true) {
      const auto& objs = d.types[static_cast<std::size_t>(a.param_types[depth])].objects;
      if (choice[depth] >= objs.size()) {
        choice[depth] = 0;
        if (depth == 0) break;
        --depth;
        used[static_cast<std::size_t>(args[depth])] = 0;
        ++choice[depth];
        continue;
      }
      const ObjectId o = objs[choice[depth]];
      if (used[static_cast<std::size_t>(o)]) {
        ++choice[depth];
        continue;
      }
      args[depth] = o;
      if (depth + 1 == n_params) {
        emit();
        ++choice[depth];
        continue;
      }
      used[static_cast<std::size_t>(o)] = 1;
      ++depth;
    }
  }
  template_first[d.actions.size()] = g.actions.size();

  g.achievers.assign(g.literals.size(), {});
  g.deleters.assign(g.literals.size(), {});
  for (std::size_t a = 0; a < g.actions.size(); ++a) {
    for (LiteralId l : g.actions[a].add)
      g.achievers[static_cast<std::size_t>(l)].push_back(static_cast<ActionId>(a));
    for (LiteralId l : g.actions[a].del)
      g.deleters[static_cast<std::size_t>(l)].push_back(static_cast<ActionId>(a));
  }
  for (const Atom& atom : d.init) {
    const LiteralId l = g.find_literal(atom);
    if (l >= 0 && std::find(g.init.begin(), g.init.end(), l) == g.init.end()) g.init.push_back(l);
  }
  for (const Atom& atom : d.goal) {
    const LiteralId l = g.find_literal(atom);
    if (l >= 0 && std::find(g.goal.begin(), g.goal.end(), l) == g.goal.end()) g.goal.push_back(l);
  }

  // Delete relaxation from init: an action is reachable when all its preconditions are; a
  // template none of whose groundings is reachable can never apply.
  std::vector<char> reached(g.literals.size(), 0);
  std::vector<std::vector<ActionId>> consumers(g.literals.size());
  std::vector<std::size_t> missing(g.actions.size(), 0);
  std::vector<char> applicable(g.actions.size(), 0);
  std::vector<LiteralId> queue;
  for (std::size_t a = 0; a < g.actions.size(); ++a) {
    missing[a] = g.actions[a].pre.size();
    for (LiteralId l : g.actions[a].pre)
      consumers[static_cast<std::size_t>(l)].push_back(static_cast<ActionId>(a));
  }
  auto reach_action = [&](std::size_t a) {
    applicable[a] = 1;
    for (LiteralId l : g.actions[a].add)
      if (!reached[static_cast<std::size_t>(l)]) {
        reached[static_cast<std::size_t>(l)] = 1;
        queue.push_back(l);
      }
  };
  for (LiteralId l : g.init)
    if (!reached[static_cast<std::size_t>(l)]) {
      reached[static_cast<std::size_t>(l)] = 1;
      queue.push_back(l);
    }
  for (std::size_t a = 0; a < g.actions.size(); ++a)
    if (missing[a] == 0) reach_action(a);
  while (!queue.empty()) {
    const LiteralId l = queue.back();
    queue.pop_back();
    for (ActionId a : consumers[static_cast<std::size_t>(l)])
      if (--missing[static_cast<std::size_t>(a)] == 0) reach_action(static_cast<std::size_t>(a));
  }
  for (std::size_t ai = 0; ai < d.actions.size(); ++ai) {
    const std::size_t begin = template_first[ai], end = template_first[ai + 1];
    if (begin == end) {
      result.diagnostics.push_back(Diagnostic{
          Severity::Warning, d.actions[ai].loc,
          "action '" + d.actions[ai].name +
              "' has no grounding: its parameters cannot bind distinct objects of their types"});
      continue;
    }
    bool any = false;
    for (std::size_t a = begin; a < end && !any; ++a) any = applicable[a] != 0;
    if (!any)
      result.diagnostics.push_back(Diagnostic{
          Severity::Warning, d.actions[ai].loc,
          "action '" + d.actions[ai].name +
              "' can never apply: no grounding's preconditions are reachable from init"});
  }
  result.grounded = std::move(g);
  return result;
}

}  // namespace btforge::model
