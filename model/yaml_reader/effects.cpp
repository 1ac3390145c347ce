// Conditional and quantified effects of a YAML action (model/yaml_reader/reader.hpp), the key
// `when:` beside pre, add and del:
//   when:
//     - forall: {b: ball}     # optional: the effect for every object of the types
//       if: [in(b)]           # literals (negation, x != y allowed) in the state the action starts in
//       add: [at(b, t)]
//       del: [at(b, f)]
// Each entry becomes ActionTemplate::conditional, one per object assignment of its forall
// variables (docs/ARCHITECTURE.md, "ADL"); the grounder compiles them away.
#include <algorithm>

#include "model/names.hpp"
#include "model/yaml_reader/reader.hpp"
#include "model/yaml_reader/shapes.hpp"

namespace btforge::model::yaml_reader {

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
        error(loc_of(it->first), "unknown key '" + k + "' in a conditional effect of action '" + name + "'" +
                                     suggestion(closest_name(k, keys)));
        ok = false;
        continue;
      }
      parts[static_cast<std::size_t>(at - keys.begin())] = {it->first, it->second};
    }
    // The forall variables are parameters while the entry's literals are read.
    const YAML::Node& vars = parts[0].second;
    if (vars && !vars.IsNull()) {
      if (!vars.IsMap()) {
        error(loc_of(vars), "forall of a conditional effect must map variable names to types, e.g. {b: ball}, not " +
                                kind_name(vars));
        ok = false;
      } else {
        for (auto it = vars.begin(); it != vars.end(); ++it) {
          const std::string v = it->first.IsScalar() ? it->first.Scalar() : "";
          if (!check_identifier(v, loc_of(it->first), "variable") ||
              std::find(a.param_names.begin(), a.param_names.end(), v) != a.param_names.end()) {
            if (!v.empty()) error(loc_of(it->first), "variable '" + v + "' of action '" + name + "' is declared twice");
            ok = false;
            continue;
          }
          a.param_names.push_back(v);
          a.param_types.push_back(resolve_type(it->second, it->first));
        }
      }
    }
    used.resize(a.param_names.size(), 0);
    ConditionalEffect ce;
    ce.loc = loc_of(entry);
    for (std::size_t part = 1; part < keys.size(); ++part) {
      if (!parts[part].first) continue;
      const std::string what = "'" + keys[part] + "' of a conditional effect of action '" + name + "'";
      for (const auto& group : literal_groups(parts[part].first, parts[part].second, what)) {
        auto lit = parse_literal(group, what);
        if (!lit) {
          ok = false;
          continue;
        }
        if (part > 1 && (lit->negated || lit->kind != ParsedLiteral::Atom)) {
          error(lit->head_loc, "'" + lit->text + "' cannot be an effect: " + what + " lists atoms");
          ok = false;
          continue;
        }
        if (lit->kind != ParsedLiteral::Atom) {
          if (auto c = resolve_constraint(*lit, a, name, used)) ce.constraints.push_back(*c);
          continue;
        }
        auto tmpl = resolve_template_literal(*lit, a, name, used);
        if (!tmpl) {
          ok = false;
          continue;
        }
        (part == 1 ? ce.condition : part == 2 ? ce.add : ce.del).push_back(std::move(*tmpl));
      }
    }
    std::vector<TypeId> var_types(a.param_types.begin() + static_cast<std::ptrdiff_t>(n), a.param_types.end());
    a.param_names.resize(n);
    a.param_types.resize(n);
    used.resize(n);
    if (!ok || std::find(var_types.begin(), var_types.end(), -1) != var_types.end()) continue;
    // One conditional effect per assignment of the variables, last fastest.
    std::vector<std::size_t> at(var_types.size(), 0);
    for (TypeId t : var_types)
      if (domain_.types[static_cast<std::size_t>(t)].objects.empty()) ok = false;
    for (bool more = ok; more;) {
      auto bound = [&](Term t) {
        if (!t.is_param || static_cast<std::size_t>(t.index) < n) return t;
        const std::size_t v = static_cast<std::size_t>(t.index) - n;
        return Term{false, domain_.types[static_cast<std::size_t>(var_types[v])].objects[at[v]]};
      };
      ConditionalEffect e = ce;
      for (auto* lits : {&e.condition, &e.add, &e.del})
        for (LiteralTemplate& l : *lits)
          for (Term& t : l.args) t = bound(t);
      for (TermConstraint& c : e.constraints) {
        c.left = bound(c.left);
        c.right = bound(c.right);
      }
      a.conditional.push_back(std::move(e));
      more = false;
      for (std::size_t i = var_types.size(); i-- > 0;) {
        if (++at[i] < domain_.types[static_cast<std::size_t>(var_types[i])].objects.size()) {
          more = true;
          break;
        }
        at[i] = 0;
      }
    }
  }
}

}  // namespace btforge::model::yaml_reader
