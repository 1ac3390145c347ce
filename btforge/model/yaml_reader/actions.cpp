// `actions:` of a YAML domain (btforge/model/yaml_reader/reader.hpp): an action's name and keys, its
// params, the literals of pre, add and del resolved against the params and objects (with type
// checks), the (in)equalities of pre, the unused-parameter warning, `distinct` and `duration`.
#include "btforge/model/yaml_reader/reader.hpp"

#include <algorithm>
#include <map>
#include <unordered_set>

#include "btforge/bt/genome.hpp"
#include "btforge/bt/tree_parse.hpp"
#include "btforge/io/text.hpp"
#include "btforge/model/names.hpp"
#include "btforge/model/yaml_reader/shapes.hpp"

namespace btforge::model::yaml_reader {

void Reader::collect_action_names(const YAML::Node& value) {
  if (!value.IsMap()) return;
  for (auto it = value.begin(); it != value.end(); ++it)
    if (it->first.IsScalar()) action_names_.insert(it->first.Scalar());
}

void Reader::parse_actions(const YAML::Node& key, const YAML::Node& value) {
  if (value.IsNull()) return;
  if (!value.IsMap()) {
    error(value_loc(key, value),
          "'actions' must be a map from action name to its params, pre, add and del, not " + kind_name(value));
    return;
  }
  std::unordered_set<std::string> seen;
  for (auto it = value.begin(); it != value.end(); ++it) {
    const YAML::Node k = it->first;
    if (!k.IsScalar()) {
      error(loc_of(k), "an action name must be a plain name, not " + kind_name(k));
      continue;
    }
    const std::string& name = k.Scalar();
    const SourceLoc loc = loc_of(k);
    bool name_ok = check_identifier(name, loc, "action");
    if (name_ok && bt::is_reserved_genome_word(name)) {
      error(loc, bt::shown_token(name) + " is reserved by the genome syntax (s, f, p, pN, sm, fm) and " +
                     "cannot name an action");
      name_ok = false;
    }
    if (name_ok && predicate_ids_.count(name)) {
      error(loc,
            bt::shown_token(name) + " names both a predicate and an action; leaf names must say " + "which they are");
      name_ok = false;
    }
    if (name_ok && !seen.insert(name).second) {
      error(loc, "duplicate action " + bt::shown_token(name));
      name_ok = false;
    }
    ActionTemplate a = parse_action_body(name, k, it->second);
    a.name = name;
    a.loc = loc;
    if (name_ok) domain_.actions.push_back(std::move(a));
  }
}

ActionTemplate Reader::parse_action_body(const std::string& name, const YAML::Node& key, const YAML::Node& body) {
  ActionTemplate a;
  param_locs_.clear();
  closed_params_.clear();
  if (body.IsNull()) {
    warning(loc_of(key), "action " + bt::shown_token(name) + " has no params, pre, add or del");
    return a;
  }
  if (!body.IsMap()) {
    error(loc_of(body), "action " + bt::shown_token(name) +
                            " must be a map with params, pre, add, del (and duration), not " + kind_name(body));
    return a;
  }
  std::map<std::string, std::pair<YAML::Node, YAML::Node>> parts;
  for (auto it = body.begin(); it != body.end(); ++it) {
    const YAML::Node k = it->first;
    if (!k.IsScalar()) {
      error(loc_of(k), "a key of action " + bt::shown_token(name) + " must be a plain name, not " + kind_name(k));
      continue;
    }
    const std::string& part = k.Scalar();
    const auto& keys = action_keys();
    if (std::find(keys.begin(), keys.end(), part) == keys.end()) {
      const std::string best = closest_name(part, keys);
      error(loc_of(k), "unknown key " + bt::shown_token(part) + " in action " + bt::shown_token(name) +
                           (best.empty() ? " (expected params, pre, add, del, duration)" : suggestion(best)));
      continue;
    }
    if (parts.count(part)) {
      error(loc_of(k), "duplicate key " + bt::shown_token(part) + " in action " + bt::shown_token(name));
      continue;
    }
    parts.emplace(part, std::make_pair(k, it->second));
  }
  if (auto p = parts.find("params"); p != parts.end()) parse_params(name, p->second, a);
  std::vector<char> used(a.param_names.size(), 0);
  std::vector<YAML::Node> quantified;
  for (const char* part : {"pre", "add", "del"}) {
    auto p = parts.find(part);
    if (p == parts.end()) continue;
    auto& out = part[0] == 'p' ? a.pre : part[0] == 'a' ? a.add : a.del;
    const std::string what = std::string("'") + part + "' of action " + bt::shown_token(name);
    // Quantified conditions (maps in pre) are read after the literals (effects.cpp).
    YAML::Node list = p->second.second;
    if (part[0] == 'p' && list.IsSequence()) {
      YAML::Node plain(YAML::NodeType::Sequence);
      plain.SetStyle(list.Style());
      for (const YAML::Node& item : list) {
        if (item.IsMap())
          quantified.push_back(item);
        else
          plain.push_back(item);
      }
      if (!quantified.empty()) list = plain;
    }
    for (const auto& group : literal_groups(p->second.first, list, what)) {
      auto lit = parse_literal(group, what);
      if (!lit) continue;
      if (part[0] != 'p' && (lit->negated || lit->kind != ParsedLiteral::Atom)) {
        error(lit->negated ? loc_in(group.front(), 0) : lit->head_loc,
              bt::shown_token(lit->text) + " cannot be an effect: " + what + " lists atoms" +
                  (lit->negated ? "; to make an atom false, list it in del" : ""));
        continue;
      }
      if (lit->kind != ParsedLiteral::Atom) {
        if (auto c = resolve_constraint(*lit, a, name, used)) a.constraints.push_back(*c);
        continue;
      }
      auto tmpl = resolve_template_literal(*lit, a, name, used);
      if (tmpl) out.push_back(std::move(*tmpl));
    }
  }
  // After the plain literals, so those never see a quantified variable.
  for (const YAML::Node& q : quantified) parse_quantified(name, q, a, used);
  if (auto p = parts.find("when"); p != parts.end()) parse_when(name, p->second, a, used);
  warn_contradictory_pre(name, a);
  for (std::size_t i = 0; i < std::min(a.param_names.size(), param_locs_.size()); ++i)
    if (!used[i])
      warning(param_locs_[i], "parameter " + bt::shown_token(a.param_names[i]) + " of action " + bt::shown_token(name) +
                                  " is never used");
  if (auto p = parts.find("distinct"); p != parts.end()) {
    const YAML::Node& v = p->second.second;
    bool b = true;
    if (!parse_bool(v, b))
      error(value_loc(p->second.first, v),
            "distinct of action " + bt::shown_token(name) + " must be true (parameters bind different objects) or " +
                "false (they may coincide), not " + (v.IsScalar() ? bt::shown_token(v.Scalar()) : kind_name(v)));
    else
      a.distinct_params = b;
  } else {
    a.distinct_params = distinct_default_;
  }
  if (auto p = parts.find("duration"); p != parts.end()) {
    const YAML::Node& v = p->second.second;
    long long ticks = 0;
    if (!parse_whole(v, 1, kMaxDurationTicks, ticks)) {
      error(value_loc(p->second.first, v), "duration of action " + bt::shown_token(name) +
                                               " must be a whole number of ticks from 1 to " +
                                               std::to_string(kMaxDurationTicks) + ", not " +
                                               (v.IsScalar() ? bt::shown_token(v.Scalar()) : kind_name(v)));
    } else {
      a.duration_ticks = static_cast<int>(ticks);
      a.duration_declared = true;
    }
  }
  if (auto p = parts.find("cost"); p != parts.end()) {
    // A cost makes plans minimise the sum of costs; actions without one cost 1.
    const YAML::Node& v = p->second.second;
    long long cost = 0;
    if (!parse_whole(v, 0, kMaxActionCost, cost)) {
      error(value_loc(p->second.first, v), "cost of action " + bt::shown_token(name) +
                                               " must be a whole number from 0 to " + std::to_string(kMaxActionCost) +
                                               ", not " + (v.IsScalar() ? bt::shown_token(v.Scalar()) : kind_name(v)));
    } else {
      a.cost.constant = static_cast<int>(cost);
      domain_.action_costs = true;
    }
  }
  return a;
}

// As the goal check does (btforge/model/goal_checks.hpp), at the later literal; a warning, since
// the file still means something: an action that never applies.
void Reader::warn_contradictory_pre(const std::string& action, const ActionTemplate& a) {
  const auto text = [&](const LiteralTemplate& l) {
    std::string out = std::string(l.negated ? "not " : "") + domain_.predicate(l.predicate).name;
    for (std::size_t i = 0; i < l.args.size(); ++i)
      out += std::string(i ? ", " : "(") +
             (l.args[i].is_param ? a.param_names[bt::to_index(l.args[i].index)] : domain_.object(l.args[i].index).name);
    return out + (l.args.empty() ? "" : ")");
  };
  const auto same_atom = [](const LiteralTemplate& x, const LiteralTemplate& y) {
    if (x.predicate != y.predicate || x.args.size() != y.args.size()) return false;
    for (std::size_t i = 0; i < x.args.size(); ++i)
      if (x.args[i].is_param != y.args[i].is_param || x.args[i].index != y.args[i].index) return false;
    return true;
  };
  // A forall repeats its literals' location: one warning per written literal.
  std::vector<std::pair<int, int>> warned;
  for (std::size_t j = 0; j < a.pre.size(); ++j)
    for (std::size_t i = 0; i < j; ++i)
      if (a.pre[i].negated != a.pre[j].negated && same_atom(a.pre[i], a.pre[j])) {
        const std::pair<int, int> at{a.pre[j].loc.line, a.pre[j].loc.column};
        if (std::find(warned.begin(), warned.end(), at) != warned.end()) break;
        warned.push_back(at);
        warning(a.pre[j].loc, bt::shown_token(text(a.pre[j])) + " contradicts " + bt::shown_token(text(a.pre[i])) +
                                  " at " + std::to_string(a.pre[i].loc.line) + ":" +
                                  std::to_string(a.pre[i].loc.column) + ": action " + bt::shown_token(action) +
                                  " can never apply");
        break;
      }
}

void Reader::parse_params(const std::string& action, const std::pair<YAML::Node, YAML::Node>& kv, ActionTemplate& a) {
  param_locs_.clear();
  const YAML::Node& params = kv.second;
  if (params.IsNull()) return;
  if (!params.IsMap()) {
    error(loc_of(params), "params of action " + bt::shown_token(action) +
                              " must map parameter names to types, e.g. {x: block}, not " + kind_name(params));
    return;
  }
  for (auto it = params.begin(); it != params.end(); ++it) {
    const YAML::Node k = it->first;
    if (!k.IsScalar()) {
      error(loc_of(k), "a parameter name must be a plain name, not " + kind_name(k));
      continue;
    }
    const std::string& pname = k.Scalar();
    const SourceLoc loc = loc_of(k);
    if (!check_identifier(pname, loc, "parameter")) continue;
    if (std::find(a.param_names.begin(), a.param_names.end(), pname) != a.param_names.end()) {
      error(loc, "duplicate parameter " + bt::shown_token(pname) + " in action " + bt::shown_token(action));
      continue;
    }
    const TypeId t = resolve_type(it->second, k);
    a.param_names.push_back(pname);
    a.param_types.push_back(t);
    param_locs_.push_back(loc);
    all_param_names_.insert(pname);
  }
}

// A term of a constraint: a parameter or an object.
std::optional<Term> Reader::resolve_term(const std::string& name, const SourceLoc& loc, const ActionTemplate& a,
                                         const std::string& action, std::vector<char>& used) {
  if (const int pi = param_index(a, name); pi >= 0) {
    used[bt::to_index(pi)] = 1;
    return Term{true, pi};
  }
  auto oi = object_ids_.find(name);
  if (oi != object_ids_.end()) return Term{false, oi->second};
  std::vector<std::string> names = a.param_names;
  for (const auto& o : domain_.objects) names.push_back(o.name);
  error(loc, "unknown parameter or object " + bt::shown_token(name) + " in action " + bt::shown_token(action) +
                 suggestion(closest_name(name, names)));
  return std::nullopt;
}

std::optional<TermConstraint> Reader::resolve_constraint(const ParsedLiteral& lit, const ActionTemplate& a,
                                                         const std::string& action, std::vector<char>& used) {
  const auto l = resolve_term(lit.head, lit.head_loc, a, action, used);
  const auto r = resolve_term(lit.args[0], lit.arg_locs[0], a, action, used);
  if (!l || !r) return std::nullopt;
  return TermConstraint{*l, *r, lit.kind == ParsedLiteral::Equal, lit.head_loc};
}

std::optional<LiteralTemplate> Reader::resolve_template_literal(const ParsedLiteral& lit, const ActionTemplate& a,
                                                                const std::string& action, std::vector<char>& used) {
  // A parameter named in a literal counts as used even when the literal has an error, so an
  // error does not also surface as an "unused parameter" warning.
  for (const auto& arg : lit.args)
    if (const int pi = param_index(a, arg); pi >= 0) used[bt::to_index(pi)] = 1;
  const auto pid = resolve_head(lit);
  if (!pid) return std::nullopt;
  const Predicate& p = domain_.predicate(*pid);
  LiteralTemplate out;
  out.predicate = *pid;
  out.loc = lit.head_loc;
  out.negated = lit.negated;
  bool ok = true;
  for (std::size_t i = 0; i < lit.args.size(); ++i) {
    const std::string& arg = lit.args[i];
    const SourceLoc& loc = lit.arg_locs[i];
    const TypeId slot = p.params[i];
    if (const int pi = param_index(a, arg); pi >= 0) {
      const auto index = bt::to_index(pi);
      used[index] = 1;
      const TypeId pt = a.param_types[index];
      if (pt >= 0 && slot >= 0 && !subtype(pt, slot)) {
        error(loc, "type mismatch: parameter " + bt::shown_token(arg) + " is " + io::with_article(type_name(pt), true) +
                       " but argument " + std::to_string(i + 1) + " of " + bt::shown_token(p.name) + " must be " +
                       io::with_article(type_name(slot), true));
        ok = false;
      }
      out.args.push_back(Term{true, static_cast<int>(index)});
      continue;
    }
    auto oi = object_ids_.find(arg);
    if (oi != object_ids_.end()) {
      if (slot >= 0 && !member(oi->second, slot)) {
        error(loc, "type mismatch: object " + bt::shown_token(arg) + " is not " +
                       io::with_article(type_name(slot), true) + " (argument " + std::to_string(i + 1) + " of " +
                       bt::shown_token(p.name) + ")");
        ok = false;
      }
      out.args.push_back(Term{false, oi->second});
      continue;
    }
    ok = false;
    if (!types_usable_) continue;
    if (type_ids_.count(arg)) {
      error(loc, bt::shown_token(arg) + " is a type; declare a parameter of that type in params of " + "action " +
                     bt::shown_token(action));
      continue;
    }
    std::vector<std::string> names = a.param_names;
    for (const auto& o : domain_.objects) names.push_back(o.name);
    error(loc, "unknown parameter or object " + bt::shown_token(arg) + " in action " + bt::shown_token(action) +
                   suggestion(closest_name(arg, names)));
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace btforge::model::yaml_reader
