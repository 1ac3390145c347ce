// Conditional effects and quantified conditions of a YAML action (btforge/model/yaml_reader/reader.hpp;
// docs/ARCHITECTURE.md, "ADL"). Beside pre, add and del, the key `when:`
//   when:
//     - forall: {b: ball}     # optional: the effect for every object of the types
//       if: [in(b)]           # literals (negation, x != y allowed) in the state the action starts in
//       add: [at(b, t)]
//       del: [at(b, f)]
// becomes ActionTemplate::conditional, one per object assignment of its forall variables (the
// grounder compiles them away). In pre, an entry `{forall: {b: ball}, pre: [...]}` is the
// conjunction over the objects, and `{exists: {k: key}, pre: [...]}` gives the action hidden
// parameters (ActionTemplate::shown_params), bound to any objects, also equal to the others.
#include <algorithm>
#include <functional>
#include <set>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/model/goal_checks.hpp"
#include "btforge/model/names.hpp"
#include "btforge/model/yaml_reader/reader.hpp"
#include "btforge/model/yaml_reader/shapes.hpp"

namespace btforge::model::yaml_reader {

namespace {

// Calls `visit` with every assignment of objects to variables of `types` (last fastest).
void each_assignment(const Domain& d, const std::vector<TypeId>& types,
                     const std::function<void(const std::vector<ObjectId>&)>& visit) {
  for (TypeId t : types)
    if (d.type(t).objects.empty()) return;
  std::vector<std::size_t> at(types.size(), 0);
  std::vector<ObjectId> objects(types.size());
  for (bool more = true; more;) {
    for (std::size_t i = 0; i < types.size(); ++i) objects[i] = d.type(types[i]).objects[at[i]];
    visit(objects);
    more = false;
    for (std::size_t i = types.size(); i-- > 0;) {
      if (++at[i] < d.type(types[i]).objects.size()) {
        more = true;
        break;
      }
      at[i] = 0;
    }
  }
}

Term bound(Term t, std::size_t n, const std::vector<ObjectId>& objects) {
  if (!t.is_param || static_cast<std::size_t>(t.index) < n) return t;
  return Term{false, objects[bt::to_index(t.index) - n]};
}

}  // namespace

int Reader::param_index(const ActionTemplate& a, const std::string& name) const {
  // The innermost first: a name is declared twice only after declare_variables' error, and the
  // quantifier's own uses then read its variable, not the parameter it shadows.
  for (std::size_t i = a.param_names.size(); i-- > 0;)
    if (a.param_names[i] == name && !(i < closed_params_.size() && closed_params_[i])) return static_cast<int>(i);
  return -1;
}

void Reader::truncate_params(ActionTemplate& a, std::size_t n, std::vector<char>& used) {
  a.param_names.resize(n);
  a.param_types.resize(n);
  used.resize(n);
  if (closed_params_.size() > n) closed_params_.resize(n);
}

bool Reader::declare_variables(const std::string& name, const YAML::Node& vars, ActionTemplate& a) {
  if (!vars || vars.IsNull()) return true;
  if (!vars.IsMap()) {
    error(loc_of(vars), "the variables of action " + bt::shown_token(name) +
                            " must map names to types, e.g. {b: ball}, not " + kind_name(vars));
    return false;
  }
  bool ok = true;
  for (auto it = vars.begin(); it != vars.end(); ++it) {
    const std::string v = it->first.IsScalar() ? it->first.Scalar() : "";
    if (!check_identifier(v, loc_of(it->first), "variable")) {
      ok = false;
      continue;
    }
    // A name is taken where the variable is read: by a parameter of the action or by a variable
    // of an enclosing quantifier. A quantifier that has ended frees its names.
    if (const int taken = param_index(a, v); taken >= 0) {
      const auto at = bt::to_index(taken);
      const bool parameter = at < param_locs_.size();
      error(
          loc_of(it->first),
          "variable " + bt::shown_token(v) + " of action " + bt::shown_token(name) + " has the name of " +
              (parameter ? "parameter " + bt::shown_token(v) + " of the action (" +
                               std::to_string(param_locs_[at].line) + ":" + std::to_string(param_locs_[at].column) + ")"
                         : "a variable of an enclosing quantifier") +
              "; give it a name of its own");
      ok = false;
      // Declared all the same, of no type, so that its uses add no type mismatch to this error.
      a.param_names.push_back(v);
      a.param_types.push_back(-1);
      continue;
    }
    const TypeId t = resolve_type(it->second, it->first);
    ok = ok && t >= 0;
    a.param_names.push_back(v);
    a.param_types.push_back(t);
  }
  return ok;
}

bool Reader::read_literals(const std::string& name, const YAML::Node& key, const YAML::Node& list,
                           const std::string& what, bool atoms_only, ActionTemplate& a, std::vector<char>& used,
                           std::vector<LiteralTemplate>& lits, std::vector<TermConstraint>& constraints) {
  bool ok = true;
  used.resize(a.param_names.size(), 0);
  for (const auto& group : literal_groups(key, list, what)) {
    auto lit = parse_literal(group, what);
    if (!lit) {
      ok = false;
      continue;
    }
    if (atoms_only && (lit->negated || lit->kind != ParsedLiteral::Atom)) {
      error(lit->head_loc, bt::shown_token(lit->text) + " cannot be an effect: " + what + " lists atoms");
      ok = false;
      continue;
    }
    if (lit->kind != ParsedLiteral::Atom) {
      if (auto c = resolve_constraint(*lit, a, name, used))
        constraints.push_back(*c);
      else
        ok = false;
      continue;
    }
    if (auto tmpl = resolve_template_literal(*lit, a, name, used))
      lits.push_back(std::move(*tmpl));
    else
      ok = false;
  }
  return ok;
}

void Reader::parse_when(const std::string& name, const std::pair<YAML::Node, YAML::Node>& kv, ActionTemplate& a,
                        std::vector<char>& used) {
  const YAML::Node& list = kv.second;
  if (list.IsNull()) return;
  if (!list.IsSequence()) {
    error(value_loc(kv.first, list), "when of action '" + name +
                                         "' must be a list of conditional effects such as "
                                         "{if: [in(b)], add: [at(b, t)]}, not " +
                                         kind_name(list));
    return;
  }
  static const std::vector<std::string> keys = {"forall", "if", "add", "del"};
  for (const YAML::Node& entry : list) {
    if (!entry.IsMap()) {
      error(loc_of(entry), "a conditional effect of action '" + name +
                               "' must be a map with if, add, del (and forall), not " + kind_name(entry));
      continue;
    }
    const std::size_t n = a.param_names.size();
    std::vector<std::pair<YAML::Node, YAML::Node>> parts(keys.size());
    bool ok = true;
    for (auto it = entry.begin(); it != entry.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
      const auto at = std::find(keys.begin(), keys.end(), k);
      if (at == keys.end()) {
        error(loc_of(it->first), "unknown key " + bt::shown_token(k) + " in a conditional effect of action " +
                                     bt::shown_token(name) + suggestion(closest_name(k, keys)));
        ok = false;
        continue;
      }
      parts[bt::to_index(at - keys.begin())] = {it->first, it->second};
    }
    // The forall variables are parameters while the entry's literals are read.
    ok = declare_variables(name, parts[0].second, a) && ok;
    ConditionalEffect ce;
    ce.loc = loc_of(entry);
    std::vector<TermConstraint> unused;
    for (std::size_t part = 1; part < keys.size(); ++part)
      if (parts[part].first)
        ok = read_literals(name, parts[part].first, parts[part].second,
                           bt::shown_token(keys[part]) + " of a conditional effect of action " + bt::shown_token(name),
                           part > 1, a, used,
                           part == 1   ? ce.condition
                           : part == 2 ? ce.add
                                       : ce.del,
                           part == 1 ? ce.constraints : unused) &&
             ok;
    if (ok)
      for (Diagnostic& w : idle_effect_warnings(domain_, name, a.param_names, ce.add, ce.del, ce.loc))
        warning(w.loc, std::move(w.message));
    const std::vector<TypeId> types(a.param_types.begin() + static_cast<std::ptrdiff_t>(n), a.param_types.end());
    truncate_params(a, n, used);
    if (!ok) continue;
    each_assignment(domain_, types, [&](const std::vector<ObjectId>& objects) {
      ConditionalEffect e = ce;
      for (auto* lits : {&e.condition, &e.add, &e.del})
        for (LiteralTemplate& l : *lits)
          for (Term& t : l.args) t = bound(t, n, objects);
      for (TermConstraint& c : e.constraints) {
        c.left = bound(c.left, n, objects);
        c.right = bound(c.right, n, objects);
      }
      a.conditional.push_back(std::move(e));
    });
  }
}

void Reader::parse_quantified(const std::string& name, const YAML::Node& entry, ActionTemplate& a,
                              std::vector<char>& used) {
  std::vector<LiteralTemplate> lits;
  std::vector<TermConstraint> constraints;
  if (!read_quantified(name, entry, a, used, false, lits, constraints)) return;
  a.pre.insert(a.pre.end(), lits.begin(), lits.end());
  a.constraints.insert(a.constraints.end(), constraints.begin(), constraints.end());
}

bool Reader::read_quantified(const std::string& name, const YAML::Node& entry, ActionTemplate& a,
                             std::vector<char>& used, bool in_forall, std::vector<LiteralTemplate>& out,
                             std::vector<TermConstraint>& out_constraints) {
  const bool universal = static_cast<bool>(entry["forall"]);
  if (universal == static_cast<bool>(entry["exists"]) || !entry["pre"] || entry.size() != 2) {
    // A connective PDDL has but YAML has not is named, not taken for a malformed quantifier.
    for (auto it = entry.begin(); it != entry.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
      if (k == "or" || k == "imply" || k == "and" || k == "not") {
        error(loc_of(it->first),
              bt::shown_token(k) + " in a precondition of action " + bt::shown_token(name) + ": " +
                  (k == "and" ? "a list of literals already is their conjunction"
                   : k == "not"
                       ? "write not before a literal (not door_open); a negated formula is not supported"
                       : std::string("disjunctive preconditions are not supported in YAML (one action per case, or "
                                     "a PDDL domain, which has them)")));
        return false;
      }
    }
    error(loc_of(entry), "a quantified condition of action '" + name +
                             "' is {forall: {b: ball}, pre: [...]} or {exists: {b: ball}, pre: [...]}");
    return false;
  }
  YAML::Node vars_key;
  YAML::Node key;
  for (auto it = entry.begin(); it != entry.end(); ++it)
    if (it->first.IsScalar()) (it->first.Scalar() == "pre" ? key : vars_key) = it->first;
  bool ok = true;
  if (in_forall && !universal) {
    // Hidden parameters would pick one object for every object of the forall.
    error(loc_of(vars_key), "an exists inside a forall (action '" + name +
                                "') is not supported in YAML; a PDDL domain has it, or give the action a parameter");
    ok = false;
  }
  const std::size_t n = a.param_names.size();
  ok = declare_variables(name, entry[universal ? "forall" : "exists"], a) && ok;
  // Nested quantified conditions (maps in pre) after the literals, as at the top of an action.
  YAML::Node list = entry["pre"];
  std::vector<YAML::Node> nested;
  if (list.IsSequence()) {
    YAML::Node plain(YAML::NodeType::Sequence);
    plain.SetStyle(list.Style());
    for (const YAML::Node& item : list) (item.IsMap() ? nested.push_back(item) : plain.push_back(item));
    if (!nested.empty()) list = plain;
  }
  std::vector<LiteralTemplate> lits;
  std::vector<TermConstraint> constraints;
  ok = read_literals(name, key, list, "'pre' of a quantified condition of action " + bt::shown_token(name), false, a,
                     used, lits, constraints) &&
       ok;
  for (const YAML::Node& q : nested)
    ok = read_quantified(name, q, a, used, in_forall || universal, lits, constraints) && ok;
  if (!universal) {
    if (!ok) {
      truncate_params(a, n, used);
      return false;
    }
    // Hidden parameters: the shown ones stay first (a plan prints those only). Their names end
    // with this condition.
    if (a.shown_params < 0) a.shown_params = static_cast<int>(n);
    closed_params_.resize(a.param_names.size(), 0);
    std::fill(closed_params_.begin() + static_cast<std::ptrdiff_t>(n), closed_params_.end(), 1);
    out.insert(out.end(), lits.begin(), lits.end());
    out_constraints.insert(out_constraints.end(), constraints.begin(), constraints.end());
    return true;
  }
  // No exists inside (refused above), so the parameters from n on are this forall's variables.
  const std::vector<TypeId> types(a.param_types.begin() + static_cast<std::ptrdiff_t>(n), a.param_types.end());
  truncate_params(a, n, used);
  if (!ok) return false;
  // A literal of a nested forall that names none of this one's variables comes out once per
  // object: kept once, as it was written once (check warns of a precondition written twice).
  std::set<std::vector<int>> expanded;
  each_assignment(domain_, types, [&](const std::vector<ObjectId>& objects) {
    for (LiteralTemplate l : lits) {
      std::vector<int> key = {l.predicate, l.negated ? 1 : 0, l.loc.line, l.loc.column};
      for (Term& t : l.args) {
        t = bound(t, n, objects);
        key.insert(key.end(), {t.is_param ? 1 : 0, t.index});
      }
      if (expanded.insert(std::move(key)).second) out.push_back(std::move(l));
    }
    for (TermConstraint c : constraints) {
      c.left = bound(c.left, n, objects);
      c.right = bound(c.right, n, objects);
      out_constraints.push_back(c);
    }
  });
  return true;
}

}  // namespace btforge::model::yaml_reader
