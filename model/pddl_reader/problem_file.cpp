// The problem file of PDDL (model/pddl_reader/reader.hpp): its sections, the :domain it names,
// :objects, the ground atoms of :init and the goal (a condition without variables).
#include "model/pddl_reader/reader.hpp"

#include <algorithm>
#include <set>

#include "model/pddl_reader/features.hpp"

namespace btforge::model::pddl_reader {

void Reader::read_problem(const SExpr& root) {
  domain_.problem_name = read_header(root, "problem");
  if (domain_.problem_name.empty()) return;
  std::set<std::string> seen;
  const SExpr* init = nullptr;
  const SExpr* goal = nullptr;
  for (std::size_t i = 2; i < root.items.size(); ++i) {
    const SExpr& s = root.items[i];
    const std::string head = s.head();
    if (!s.is_list || head.empty() || head[0] != ':') {
      error(s.loc, "expected a section such as (:objects ...) or (:init ...), found " + shown(s));
      continue;
    }
    if (!seen.insert(head).second) {
      error(s.items[0].loc, "duplicate section " + pddl::shown(head, false));
      continue;
    }
    if (head == ":domain") {
      if (s.items.size() != 2 || s.items[1].is_list)
        error(s.loc, "expected (:domain NAME)");
      else if (s.items[1].atom != domain_.name)
        warning(s.items[1].loc, "the problem is for domain " + shown_name(s.items[1].atom) +
                                    ", the domain file defines '" + domain_.name + "'");
    } else if (head == ":requirements") {
      read_requirements(s);
    } else if (head == ":objects") {
      declare_objects(typed_list(s, 1, ":objects", false), "object");
    } else if (head == ":init") {
      init = &s;
    } else if (head == ":goal") {
      goal = &s;
    } else if (head == ":metric") {
      read_metric(s);
    } else if (head == ":constraints") {
      error(s.items[0].loc, unsupported("state trajectory constraints", ":constraints"));
    } else {
      error(s.items[0].loc,
            "unknown problem section " + pddl::shown(head, false) + " (expected :domain, :objects, :init, :goal)");
    }
  }
  if (!seen.count(":domain")) error(root.loc, "the problem has no (:domain NAME)");
  if (init) read_init(*init);
  if (!goal) {
    error(root.end, "the problem has no (:goal ...)");
  } else if (goal->items.size() != 2) {
    error(goal->loc, "(:goal ...) takes one condition, e.g. (:goal (and (on a b) (on b c)))");
  } else if (needs_formula(goal->items[1])) {
    // Compiled once the type memberships are known (formulas.cpp, compile_goal).
    param_index_.clear();
    var_types_.clear();
    var_names_.clear();
    goal_scope_.name = "goal";
    if (auto f = read_formula(goal->items[1], Scope{&goal_scope_, "goal"}))
      pending_goal_ = PendingAction{0, std::move(*f), {}, var_types_, var_names_};
  } else {
    std::vector<LiteralTemplate> lits;
    read_condition(goal->items[1], Scope{nullptr, "goal"}, nullptr, lits);
    for (const LiteralTemplate& l : lits) {
      Atom atom = ground_atom(l);
      if (!goal_seen_.insert(atom_key(atom)).second) continue;
      domain_.goal.push_back(std::move(atom));
    }
  }
}

Atom Reader::ground_atom(const LiteralTemplate& l) {
  Atom atom;
  atom.predicate = l.predicate;
  atom.loc = l.loc;
  atom.negated = l.negated;
  for (const Term& t : l.args) atom.args.push_back(t.index);
  return atom;
}

std::vector<int> Reader::atom_key(const Atom& a) {
  std::vector<int> key{a.predicate, a.negated ? 1 : 0};
  key.insert(key.end(), a.args.begin(), a.args.end());
  return key;
}

// "(:metric minimize (total-cost))": plans minimise the sum of action costs.
void Reader::read_metric(const SExpr& s) {
  if (s.items.size() != 3 || !s.items[1].is_atom("minimize") || !s.items[2].has_head("total-cost") ||
      s.items[2].items.size() != 1) {
    error(s.items[0].loc, unsupported("plan metrics other than (minimize (total-cost))", ":numeric-fluents"));
    return;
  }
  if (!total_cost_declared_) {
    error(s.items[2].loc, "(total-cost) is not declared: add (:functions (total-cost) - number) to the domain");
    return;
  }
  domain_.action_costs = true;
}

// "(= (distance a b) 7)" in :init: a static function's value; "(= (total-cost) 0)" starts the sum.
void Reader::read_function_value(const SExpr& e) {
  if (e.items.size() != 3 || !e.items[1].is_list) {
    error(e.items[0].loc, unsupported("numeric fluents", ":numeric-fluents"));
    return;
  }
  const auto amount = read_amount(e.items[2]);
  if (e.items[1].has_head("total-cost") && e.items[1].items.size() == 1) {
    if (!total_cost_declared_)
      error(e.items[1].loc, "(total-cost) is not declared: add (:functions (total-cost) - number) to the domain");
    else if (!amount || *amount != 0)
      error(e.items[2].loc, "(total-cost) starts at 0 in :init, found " + shown(e.items[2]));
    return;
  }
  const auto f = function_term(e.items[1], Scope{nullptr, "init"});
  if (!f) return;
  if (!amount) {
    error(e.items[2].loc, "a function's value in :init is a non-negative integer, found " + shown(e.items[2]));
    return;
  }
  FunctionValue v{f->first, {}, *amount};
  std::vector<int> key{f->first};
  for (const Term& t : f->second) {
    v.args.push_back(t.index);
    key.push_back(t.index);
  }
  if (!value_seen_.insert(key).second) {
    error(e.items[1].loc,
          "the value of " + shown_name(e.items[1].head()) + " for these objects is given twice in :init");
    return;
  }
  domain_.function_values.push_back(std::move(v));
}

void Reader::read_init(const SExpr& s) {
  const Scope scope{nullptr, "init"};
  for (std::size_t i = 1; i < s.items.size(); ++i) {
    const SExpr& e = s.items[i];
    if (!e.is_list || e.items.empty() || e.head().empty()) {
      error(e.loc, "expected a ground atom such as (on a b) in :init, found " + shown(e));
      continue;
    }
    const std::string head = e.head();
    if (head == "=") {
      read_function_value(e);
      continue;
    }
    if (head == "not") {
      warning(e.items[0].loc, "(not ...) in :init says nothing: what :init does not list is false");
      continue;
    }
    if (head == "and" || refuse_construct(e, head, true, false)) {
      if (head == "and") error(e.items[0].loc, ":init lists atoms, without 'and'");
      continue;
    }
    auto lit = read_atom(e, scope);
    if (!lit) continue;
    Atom atom = ground_atom(*lit);
    if (!init_seen_.insert(atom_key(atom)).second) {
      warning(atom.loc, "the atom is listed twice in :init");
      continue;
    }
    domain_.init.push_back(std::move(atom));
  }
}

}  // namespace btforge::model::pddl_reader
