// Derived predicates of PDDL (:derived; model/pddl_reader/reader.hpp): each rule is read as an
// axiom template (ActionTemplate::axiom) whose condition is an ADL formula and whose one add is
// the head, so formulas.cpp normalises it with the actions (one template per disjunct, exists as
// hidden parameters) and the grounder grounds it by reachability like an action
// (btforge/model/grounder/axioms.cpp takes the ground rules out). Here: reading, the checks on
// where a derived predicate may appear, and the stratification (negation only on lower strata),
// as Fast Downward's translator does (docs/ARCHITECTURE.md, "Derived predicates").
#include <algorithm>
#include <string>

#include "btforge/io/text.hpp"
#include "btforge/model/pddl_reader/reader.hpp"

namespace btforge::model::pddl_reader {

// (:derived (p ?x - t ...) CONDITION)
void Reader::read_derived(const SExpr& s) {
  const SourceLoc& at = s.items[0].loc;
  if (s.items.size() != 3 || !s.items[1].is_list || s.items[1].items.empty() || s.items[1].items[0].is_list) {
    error(at,
          "(:derived (PREDICATE ?x - type ...) CONDITION) takes a predicate with its variables and one "
          "condition");
    return;
  }
  const SExpr& head = s.items[1];
  const SExpr& name = head.items[0];
  auto it = predicate_ids_.find(name.atom);
  if (it == predicate_ids_.end()) {
    error(name.loc,
          "unknown predicate " + shown(name) + " in :derived: a derived predicate is declared in :predicates");
    return;
  }
  const PredicateId pid = it->second;
  const Predicate& pred = domain_.predicate(pid);
  ActionTemplate a;
  param_index_.clear();
  a.name = pred.name;
  a.loc = name.loc;
  a.distinct_params = false;
  a.axiom = true;
  a.cost.constant = 0;
  bool ok = true;
  for (const Typed& v : typed_list(head, 1, "derived predicate's parameters", true)) {
    if (!param_index_.emplace(v.name, static_cast<int>(a.param_names.size())).second) {
      error(v.loc,
            "duplicate variable " + shown_name("?" + v.name) + " in the head of derived predicate '" + pred.name + "'");
      ok = false;
      continue;
    }
    TypeId t = v.type.empty() ? -2 : resolve_type(v.type, v.type_loc);
    if (t == -1) {
      ok = false;
      continue;
    }
    const std::size_t i = a.param_names.size();
    if (i < pred.params.size()) {
      // The rule's type, or the predicate's where the rule leaves it out or is wider: the
      // head's atoms are always of the predicate's types.
      const TypeId declared = pred.params[i];
      if (t == -2 || subtype(declared, t)) {
        t = declared;
      } else if (!subtype(t, declared)) {
        error(v.type_loc, "type mismatch: " + shown_name("?" + v.name) + " is " + io::with_article(type_name(t), true) +
                              " but argument " + std::to_string(i + 1) + " of '" + pred.name + "' must be " +
                              io::with_article(type_name(declared), true));
        ok = false;
      }
    }
    a.param_names.push_back(v.name);
    a.param_types.push_back(t < 0 ? object_type_ : t);
  }
  if (ok && a.param_names.size() != pred.params.size()) {
    error(name.loc, "wrong arity: '" + pred.name + "' takes " + std::to_string(pred.params.size()) + " argument" +
                        (pred.params.size() == 1 ? "" : "s") + ", got " + std::to_string(a.param_names.size()));
    ok = false;
  }
  if (!ok) return;
  LiteralTemplate lit;
  lit.predicate = pid;
  lit.loc = name.loc;
  for (std::size_t i = 0; i < a.param_names.size(); ++i) lit.args.push_back(Term{true, static_cast<int>(i)});
  a.add.push_back(std::move(lit));
  var_types_ = a.param_types;
  var_names_ = a.param_names;
  PendingAction pending;
  pending.pre = read_formula(s.items[2], Scope{&a, "condition of the derived predicate"});
  if (!pending.pre) return;
  domain_.predicates[bt::to_index(pid)].derived = true;
  pending.index = domain_.actions.size();
  pending.var_types = std::move(var_types_);
  pending.var_names = std::move(var_names_);
  pending_.push_back(std::move(pending));
  domain_.actions.push_back(std::move(a));
}

// A derived predicate holds by its rules alone: no effect may change it and :init may not list
// it (Fast Downward's translator refuses both too).
void Reader::check_derived_uses() {
  const auto derived = [&](const LiteralTemplate& l) { return domain_.predicate(l.predicate).derived; };
  const auto check = [&](const std::vector<LiteralTemplate>& list, const std::string& action) {
    for (const LiteralTemplate& l : list)
      if (derived(l))
        error(l.loc, "derived predicate '" + domain_.predicate(l.predicate).name + "' in an effect of action '" +
                         action + "': a derived predicate holds by its rules only");
  };
  for (const ActionTemplate& a : domain_.actions) {
    if (a.axiom) continue;
    check(a.add, a.name);
    check(a.del, a.name);
  }
  for (const PendingAction& p : pending_) {
    const ActionTemplate& a = domain_.actions[p.index];
    if (a.axiom) continue;
    for (const EffectPart& part : p.parts) {
      check(part.add, a.name);
      check(part.del, a.name);
    }
  }
}

void Reader::check_derived_init() {
  for (const Atom& atom : domain_.init)
    if (domain_.predicate(atom.predicate).derived)
      error(atom.loc, "derived predicate '" + domain_.predicate(atom.predicate).name +
                          "' in :init: a derived predicate holds by its rules only");
}

// Strata as the least solution of stratum(head) >= stratum(q) for each derived body literal q,
// + 1 when q is negated (rounds of relaxation over the rules' edges).
void Reader::stratify() {
  struct Edge {
    PredicateId from, to;
    bool negative;
    SourceLoc loc;
  };
  std::vector<Edge> edges;
  std::size_t derived_count = 0;
  for (const Predicate& p : domain_.predicates) derived_count += p.derived ? 1 : 0;
  if (derived_count == 0) return;
  for (const ActionTemplate& a : domain_.actions) {
    if (!a.axiom) continue;
    const PredicateId head = a.add.front().predicate;
    for (const LiteralTemplate& l : a.pre)
      if (domain_.predicate(l.predicate).derived) edges.push_back(Edge{l.predicate, head, l.negated, l.loc});
  }
  // Without a cycle through a negation no stratum exceeds the number of derived predicates;
  // with one they grow without bound, so this ends either way.
  std::vector<int> stratum(domain_.predicates.size(), 0);
  for (bool raised = true; raised;) {
    raised = false;
    for (const Edge& e : edges) {
      const int need = stratum[bt::to_index(e.from)] + (e.negative ? 1 : 0);
      if (stratum[bt::to_index(e.to)] >= need) continue;
      stratum[bt::to_index(e.to)] = need;
      raised = true;
      if (need <= static_cast<int>(derived_count)) continue;
      // Name a negated body literal whose predicate depends on the rule's head again.
      const auto reaches = [&](PredicateId from, PredicateId to) {
        std::vector<char> seen(domain_.predicates.size(), 0);
        std::vector<PredicateId> todo{from};
        seen[bt::to_index(from)] = 1;
        while (!todo.empty()) {
          const PredicateId q = todo.back();
          todo.pop_back();
          if (q == to) return true;
          for (const Edge& f : edges)
            if (f.from == q && !seen[bt::to_index(f.to)]) {
              seen[bt::to_index(f.to)] = 1;
              todo.push_back(f.to);
            }
        }
        return false;
      };
      const Edge* bad = &e;
      for (const Edge& f : edges)
        if (f.negative && reaches(f.to, f.from)) {
          bad = &f;
          break;
        }
      const std::string head = domain_.predicate(bad->to).name;
      const std::string body = domain_.predicate(bad->from).name;
      error(bad->loc, "derived predicate '" + head + "' depends on the negation of '" + body + "', which depends on '" +
                          head + "' again: the rules cannot be stratified (a derived predicate may be negated only " +
                          "by predicates of a higher stratum)");
      return;
    }
  }
  for (std::size_t p = 0; p < domain_.predicates.size(); ++p) domain_.predicates[p].stratum = stratum[p];
}

}  // namespace btforge::model::pddl_reader
