// The domain file of PDDL (btforge/model/pddl_reader/reader.hpp): its sections in order (declarations
// before actions), the refused sections, :predicates and each :action's name, keys and
// :parameters; the action's condition and effect are read by conditions.cpp.
#include "btforge/model/pddl_reader/reader.hpp"

#include <algorithm>
#include <set>

#include "btforge/model/pddl_reader/features.hpp"

namespace btforge::model::pddl_reader {

void Reader::read_domain(const SExpr& root) {
  domain_.name = read_header(root, "domain");
  if (domain_.name.empty()) return;
  object_type_ = declare_type("object", root.loc);
  bool seen_actions = false;
  std::set<std::string> seen_sections;
  for (std::size_t i = 2; i < root.items.size(); ++i) {
    const SExpr& s = root.items[i];
    const std::string head = s.head();
    if (!s.is_list || head.empty() || head[0] != ':') {
      error(s.loc, "expected a section such as (:predicates ...) or (:action ...), found " + shown(s));
      continue;
    }
    const bool declares = head == ":requirements" || head == ":types" || head == ":constants" ||
                          head == ":predicates" || head == ":functions";
    if (head != ":action" && head != ":derived" && !seen_sections.insert(head).second) {
      error(s.items[0].loc, "duplicate section " + pddl::shown(head, false));
      // A second declaring section is still read (a name it repeats is an error of its own),
      // so that every use of what it declares is not an "unknown" error after this one.
      if (!declares) continue;
    }
    if (declares && seen_actions) {
      error(s.items[0].loc, head + " must come before the actions");
      continue;
    }
    if (head == ":requirements") {
      read_requirements(s);
    } else if (head == ":types") {
      read_types(s);
    } else if (head == ":constants") {
      declare_objects(typed_list(s, 1, ":constants", false), "constant");
    } else if (head == ":predicates") {
      read_predicates(s);
    } else if (head == ":action") {
      seen_actions = true;
      read_action(s);
    } else if (head == ":functions") {
      read_functions(s);
    } else if (head == ":durative-action") {
      seen_actions = true;
      error(s.items[0].loc, unsupported("durative actions", ":durative-actions"));
    } else if (head == ":derived") {
      read_derived(s);
    } else if (head == ":constraints") {
      error(s.items[0].loc, unsupported("state trajectory constraints", ":constraints"));
    } else {
      error(s.items[0].loc, unknown_section("domain", head, domain_sections()));
    }
  }
}

void Reader::read_predicates(const SExpr& section) {
  for (std::size_t i = 1; i < section.items.size(); ++i) {
    const SExpr& p = section.items[i];
    if (!p.is_list || p.items.empty() || p.items[0].is_list) {
      error(p.loc, "expected a predicate such as (on ?x ?y), found " + shown(p));
      continue;
    }
    const SExpr& name = p.items[0];
    if (!check_name(name, "predicate")) continue;
    if (predicate_ids_.count(name.atom)) {
      error(name.loc, "duplicate predicate '" + name.atom + "'");
      continue;
    }
    Predicate pred{name.atom, {}, name.loc};
    // Declared even with an unknown type (-1, which every argument takes): the type's error
    // says it all, not one "unknown predicate" per use.
    for (const Typed& v : typed_list(p, 1, "predicate's parameters", true)) {
      pred.params.push_back(resolve_type(v.type, v.type_loc));
      pred.param_names.push_back(v.name);
    }
    predicate_ids_.emplace(name.atom, static_cast<PredicateId>(domain_.predicates.size()));
    domain_.predicates.push_back(std::move(pred));
  }
}

// "(:functions (total-cost) - number (road-length ?a ?b - location) - number)": total-cost and
// the static functions action costs may name; numbers only.
void Reader::read_functions(const SExpr& section) {
  for (std::size_t i = 1; i < section.items.size(); ++i) {
    const SExpr& f = section.items[i];
    if (f.is_atom("-")) {
      if (i + 1 >= section.items.size()) {
        error(f.loc, "'-' without a type after it in :functions");
      } else if (!section.items[++i].is_atom("number")) {
        error(section.items[i].loc, unsupported("functions of objects", ":object-fluents"));
      }
      continue;
    }
    if (!f.is_list || f.items.empty() || f.items[0].is_list) {
      error(f.loc, "expected a function such as (total-cost) or (distance ?a ?b), found " + shown(f));
      continue;
    }
    const SExpr& name = f.items[0];
    if (!check_name(name, "function")) continue;
    if (function_ids_.count(name.atom) || (name.atom == "total-cost" && total_cost_declared_)) {
      error(name.loc, "duplicate function " + shown_name(name.atom));
      continue;
    }
    Function fn{name.atom, {}, name.loc};
    for (const Typed& v : typed_list(f, 1, "function's parameters", true))
      fn.params.push_back(resolve_type(v.type, v.type_loc));
    if (std::find(fn.params.begin(), fn.params.end(), -1) != fn.params.end()) continue;
    if (name.atom == "total-cost") {
      if (!fn.params.empty()) error(name.loc, "(total-cost) takes no arguments");
      total_cost_declared_ = true;
      continue;
    }
    function_ids_.emplace(name.atom, static_cast<int>(domain_.functions.size()));
    domain_.functions.push_back(std::move(fn));
  }
}

void Reader::read_action(const SExpr& s) {
  if (s.items.size() < 2 || !check_name(s.items[1], "action")) {
    if (s.items.size() < 2) error(s.loc, "(:action NAME ...) needs a name");
    return;
  }
  // An action named like a predicate or a genome control word is read as Fast Downward reads it;
  // its leaves get names of their own (btforge/model/grounder/tables.cpp).
  const SExpr& name = s.items[1];
  if (!action_names_.insert(name.atom).second) {
    error(name.loc, "duplicate action '" + name.atom + "'");
    return;
  }
  ActionTemplate a;
  param_index_.clear();
  a.name = name.atom;
  a.loc = name.loc;
  a.distinct_params = false;  // PDDL: parameters may coincide unless (not (= ?x ?y))
  const SExpr* pre = nullptr;
  const SExpr* eff = nullptr;
  std::set<std::string> keys;
  for (std::size_t i = 2; i < s.items.size(); ++i) {
    const SExpr& k = s.items[i];
    if (k.is_list || k.atom.empty() || k.atom[0] != ':') {
      error(k.loc, "expected :parameters, :precondition or :effect in action '" + a.name + "', found " + shown(k));
      continue;
    }
    if (i + 1 >= s.items.size()) {
      error(k.loc, pddl::shown(k.atom, false) + " of action '" + a.name + "' has no value");
      break;
    }
    const SExpr& v = s.items[++i];
    if (!keys.insert(k.atom).second) {
      error(k.loc, "duplicate " + pddl::shown(k.atom, false) + " in action '" + a.name + "'");
      continue;
    }
    if (k.atom == ":parameters") {
      if (!v.is_list) {
        error(v.loc, ":parameters must be a list such as (?x - block), found " + shown(v));
        continue;
      }
      for (const Typed& p : typed_list(v, 0, "action's parameters", true)) {
        if (!param_index_.emplace(p.name, static_cast<int>(a.param_names.size())).second) {
          error(p.loc, "duplicate parameter " + shown_name("?" + p.name) + " in action '" + a.name + "'");
          continue;
        }
        a.param_names.push_back(p.name);
        a.param_types.push_back(resolve_type(p.type, p.type_loc));
      }
    } else if (k.atom == ":precondition") {
      pre = &v;
    } else if (k.atom == ":effect") {
      eff = &v;
    } else if (k.atom == ":duration") {
      error(k.loc, unsupported("durative actions", ":durative-actions"));
    } else {
      error(k.loc, "unknown key " + pddl::shown(k.atom, false) + " in action '" + a.name +
                       "' (expected :parameters, :precondition, :effect)");
    }
  }
  if (std::find(a.param_types.begin(), a.param_types.end(), -1) != a.param_types.end()) return;
  const Scope scope{&a, "precondition"};
  const bool adl_pre = pre && needs_formula(*pre), adl_eff = eff && effect_needs_formula(*eff);
  PendingAction pending;
  var_types_ = a.param_types;
  var_names_ = a.param_names;
  if (pre && adl_pre)
    pending.pre = read_formula(*pre, scope);
  else if (pre)
    read_condition(*pre, scope, &a, a.pre);
  cost_read_ = false;
  if (eff && adl_eff)
    read_adl_effect(*eff, Scope{&a, "effect"}, a, pending, -1);
  else if (eff)
    read_effect(*eff, Scope{&a, "effect"}, a);
  if ((adl_pre && pending.pre) || (adl_eff && !adl_pre)) {
    // Quantifiers range over the problem's objects too: compiled after the problem (formulas.cpp).
    pending.index = domain_.actions.size();
    pending.var_types = std::move(var_types_);
    pending.var_names = std::move(var_names_);
    pending_.push_back(std::move(pending));
  }
  // With (total-cost) declared, an action that does not increase it costs nothing (PDDL 3.1).
  if (total_cost_declared_ && !cost_read_) a.cost.constant = 0;
  domain_.actions.push_back(std::move(a));
}

}  // namespace btforge::model::pddl_reader
