// ADL in PDDL (btforge/model/pddl_reader/reader.hpp; docs/ARCHITECTURE.md, "ADL"): conditions read as
// formulas (and, or, not, imply, forall, exists, =, atoms), effects with `forall` and `when`,
// and their compilation, once the problem's objects are known, into plain action templates as
// Fast Downward's translator normalises: imply as or, negation pushed to the literals, forall
// (and a negated exists) as the conjunction over the type's objects, exists as hidden
// parameters, then one template per disjunct of the disjunctive normal form. Conditional effects
// stay ActionTemplate::conditional for the grounder (btforge/model/grounder/conditional.cpp); a goal
// that is no conjunction of literals becomes an auxiliary action that adds a fresh goal atom.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <utility>

#include "btforge/model/pddl_reader/features.hpp"
#include "btforge/model/goal_checks.hpp"
#include "btforge/model/names.hpp"
#include "btforge/model/pddl_reader/reader.hpp"

namespace btforge::model::pddl_reader {

namespace {

using Kind = Formula::Kind;

// Bounds that keep a hostile or huge task from exhausting memory; each refusal names it.
constexpr std::size_t kMaxExpanded = 2'000'000;   // formula nodes built by the expansion
constexpr std::size_t kMaxDisjuncts = 4096;       // per condition's normal form
constexpr std::size_t kMaxConditional = 200'000;  // conditional effects per action
constexpr std::uint64_t kMaxInstances = 20'000;   // parameter assignments of compile_action's fallback

bool is_connective(const std::string& h) {
  return h == "and" || h == "or" || h == "not" || h == "imply" || h == "forall" || h == "exists";
}

bool same_term(const Term& a, const Term& b) { return a.is_param == b.is_param && a.index == b.index; }

bool same_atom(const LiteralTemplate& a, const LiteralTemplate& b) {
  if (a.predicate != b.predicate || a.args.size() != b.args.size()) return false;
  for (std::size_t i = 0; i < a.args.size(); ++i)
    if (!same_term(a.args[i], b.args[i])) return false;
  return true;
}

// The first connective of `f` (negated when !positive) that the normal form splits into
// disjuncts, for convert's refusal (YAML has no disjunction): an `or`, an `imply`, a `not` over
// an `and`, an `exists` (or a negated `forall`) taken as a disjunction over the objects (`exists_or`).
std::optional<std::pair<SourceLoc, std::string>> first_disjunction(const Formula& f, bool positive, bool exists_or) {
  switch (f.kind) {
    case Kind::Or:
      if (positive) return std::make_pair(f.loc, std::string("'or'"));
      break;
    case Kind::Imply:
      if (positive) return std::make_pair(f.loc, std::string("'imply'"));
      if (auto d = first_disjunction(f.kids[0], true, exists_or)) return d;
      return first_disjunction(f.kids[1], false, exists_or);
    case Kind::Not: {
      const Formula& k = f.kids[0];
      if (positive && k.kind == Kind::And) return std::make_pair(f.loc, std::string("a negated 'and'"));
      return first_disjunction(k, !positive, exists_or);
    }
    case Kind::Exists:
    case Kind::Forall:
      if (exists_or && (f.kind == Kind::Exists) == positive)
        return std::make_pair(f.loc, std::string("'exists' (taken as a disjunction over the objects)"));
      break;
    default: break;
  }
  if (f.kind == Kind::Imply) return std::nullopt;
  for (const Formula& k : f.kids)
    if (auto d = first_disjunction(k, positive, exists_or)) return d;
  return std::nullopt;
}

Formula constant(bool value) {
  Formula f;
  f.kind = value ? Kind::True : Kind::False;
  return f;
}

// And/Or of `kids` with the constants folded away.
Formula junction(Kind kind, std::vector<Formula> kids) {
  const Kind absorbing = kind == Kind::And ? Kind::False : Kind::True;
  Formula f;
  f.kind = kind;
  for (Formula& k : kids) {
    if (k.kind == absorbing) return constant(absorbing == Kind::True);
    if (k.kind == (absorbing == Kind::True ? Kind::False : Kind::True)) continue;
    if (k.kind == kind) {
      for (Formula& g : k.kids) f.kids.push_back(std::move(g));
    } else {
      f.kids.push_back(std::move(k));
    }
  }
  if (f.kids.empty()) return constant(kind == Kind::And);
  if (f.kids.size() == 1) return std::move(f.kids[0]);
  return f;
}

// The literals `f` (an expanded formula) is a conjunction of, besides its other conjuncts.
std::vector<const Formula*> conjunct_atoms(const Formula& f) {
  if (f.kind == Kind::Atom) return {&f};
  std::vector<const Formula*> out;
  if (f.kind == Kind::And)
    for (const Formula& k : f.kids)
      if (k.kind == Kind::Atom) out.push_back(&k);
  return out;
}

// A conjunct with duplicate literals merged; false when it contradicts itself.
bool tidy(Conjunct& c) {
  std::vector<LiteralTemplate> lits;
  for (LiteralTemplate& l : c.literals) {
    bool dup = false;
    for (const LiteralTemplate& k : lits)
      if (same_atom(k, l)) {
        if (k.negated != l.negated) return false;
        dup = true;
        break;
      }
    if (!dup) lits.push_back(std::move(l));
  }
  c.literals = std::move(lits);
  for (const TermConstraint& e : c.constraints)
    if (decided_constraint(e) == std::optional<bool>(false)) return false;
  c.constraints.erase(std::remove_if(c.constraints.begin(), c.constraints.end(),
                                     [](const TermConstraint& e) { return decided_constraint(e).has_value(); }),
                      c.constraints.end());
  return true;
}

std::string at_place(const SourceLoc& l) {
  return l.line > 0 ? " at " + std::to_string(l.line) + ":" + std::to_string(l.column) : "";
}

// Why `f` (a goal as written, or its negation when !positive) is false whatever the state: its
// (in)equalities decided false and its quantifiers over types without objects, each named at its
// place; "" when that is not what makes it false.
std::string falsity(const Domain& d, const std::vector<TypeId>& var_types, const Formula& f, bool positive) {
  const auto all_of = [&](bool positive_kids) {
    std::string out;
    for (const Formula& k : f.kids) {
      const std::string why = falsity(d, var_types, k, positive_kids);
      if (why.empty()) return std::string();
      out += (out.empty() ? "" : "; ") + why;
    }
    return out;
  };
  const auto any_of = [&](bool positive_kids) {
    for (const Formula& k : f.kids)
      if (std::string why = falsity(d, var_types, k, positive_kids); !why.empty()) return why;
    return std::string();
  };
  switch (f.kind) {
    case Kind::Equal: {
      TermConstraint c = f.equality;
      c.equal = positive;
      return decided_constraint(c) == std::optional<bool>(false)
                 ? constraint_text(d, c, {}) + at_place(f.loc) + " is false"
                 : std::string();
    }
    case Kind::Not: return falsity(d, var_types, f.kids[0], !positive);
    case Kind::And: return positive ? any_of(true) : all_of(false);
    case Kind::Or: return positive ? all_of(true) : any_of(false);
    case Kind::Imply: {
      if (positive) {
        const std::string a = falsity(d, var_types, f.kids[0], false), b = falsity(d, var_types, f.kids[1], true);
        return a.empty() || b.empty() ? std::string() : a + "; " + b;
      }
      std::string a = falsity(d, var_types, f.kids[0], true);
      return a.empty() ? falsity(d, var_types, f.kids[1], false) : a;
    }
    case Kind::Forall:
    case Kind::Exists:
      if ((f.kind == Kind::Exists) == positive)
        for (int v : f.vars)
          if (d.type(var_types[bt::to_index(v)]).objects.empty())
            return std::string(f.kind == Kind::Exists ? "the exists" : "the negated forall") + at_place(f.loc) +
                   " ranges over type '" + d.type(var_types[bt::to_index(v)]).name + "', which has no objects";
      return falsity(d, var_types, f.kids[0], positive);
    default: return "";
  }
}

}  // namespace

// Whether a precondition or goal holds more than a conjunction of literals and (in)equalities.
bool Reader::needs_formula(const SExpr& e) {
  if (!e.is_list || e.items.empty()) return false;
  const std::string h = e.head();
  if (h == "and") {
    for (std::size_t i = 1; i < e.items.size(); ++i)
      if (needs_formula(e.items[i])) return true;
    return false;
  }
  if (h == "not") return e.items.size() == 2 && is_connective(e.items[1].head());
  return h == "or" || h == "imply" || h == "forall" || h == "exists";
}

bool Reader::effect_needs_formula(const SExpr& e) {
  if (!e.is_list || e.items.empty()) return false;
  const std::string h = e.head();
  if (h == "and") {
    for (std::size_t i = 1; i < e.items.size(); ++i)
      if (effect_needs_formula(e.items[i])) return true;
    return false;
  }
  return h == "forall" || h == "when";
}

// The variables of "(forall (?x ?y - t) ...)", declared with fresh ids and shadowing any of the
// same name; false after an error.
bool Reader::declare_variables(const SExpr& list, const char* what, std::vector<int>& ids,
                               std::vector<std::pair<std::string, std::optional<int>>>& shadowed) {
  if (!list.is_list) {
    error(list.loc, std::string("expected the variables of '") + what + "' in parentheses, e.g. (?x - block)");
    return false;
  }
  bool ok = true;
  for (const Typed& v : typed_list(list, 0, "quantified variables", true)) {
    const TypeId t = resolve_type(v.type, v.type_loc);
    if (t < 0) {
      ok = false;
      continue;
    }
    auto it = param_index_.find(v.name);
    shadowed.emplace_back(v.name, it == param_index_.end() ? std::nullopt : std::optional<int>(it->second));
    const int id = static_cast<int>(var_types_.size());
    var_types_.push_back(t);
    var_names_.push_back(v.name);
    param_index_[v.name] = id;
    ids.push_back(id);
  }
  return ok;
}

void Reader::restore_variables(const std::vector<std::pair<std::string, std::optional<int>>>& shadowed) {
  for (auto it = shadowed.rbegin(); it != shadowed.rend(); ++it) {
    if (it->second)
      param_index_[it->first] = *it->second;
    else
      param_index_.erase(it->first);
  }
}

std::optional<Formula> Reader::read_formula(const SExpr& e, const Scope& scope) {
  if (!e.is_list) {
    error(e.loc, std::string("expected a condition in parentheses in the ") + scope.where + ", found " + shown(e));
    return std::nullopt;
  }
  Formula f;
  f.loc = e.loc;
  if (e.items.empty()) return f;  // "()": true
  const std::string head = e.head();
  if (head.empty()) {
    error(e.loc, std::string("expected a predicate or a connective (and, or, not, imply, forall, exists) in the ") +
                     scope.where);
    return std::nullopt;
  }
  const SourceLoc& at = e.items[0].loc;
  f.loc = at;
  // Reads every operand (so each bad one is reported) and keeps f only when all were read.
  auto with_operands = [&](std::size_t count) -> std::optional<Formula> {
    bool ok = true;
    for (std::size_t i = 1; i <= count; ++i) {
      auto k = read_formula(e.items[i], scope);
      if (k)
        f.kids.push_back(std::move(*k));
      else
        ok = false;
    }
    if (!ok) return std::nullopt;
    return f;
  };
  if (head == "and" || head == "or") {
    f.kind = head == "and" ? Kind::And : Kind::Or;
    return with_operands(e.items.size() - 1);
  }
  if (head == "not" || head == "imply") {
    const std::size_t n = head == "not" ? 1 : 2;
    if (e.items.size() != n + 1) {
      error(at, head == "not" ? "'not' takes one condition, e.g. (not (locked ?d))"
                              : "'imply' takes two conditions, e.g. (imply (locked ?d) (have-key))");
      return std::nullopt;
    }
    f.kind = head == "not" ? Kind::Not : Kind::Imply;
    return with_operands(n);
  }
  if (head == "forall" || head == "exists") {
    if (e.items.size() != 3) {
      error(at, "'" + head + "' takes a variable list and one condition, e.g. (" + head + " (?x - block) (clear ?x))");
      return std::nullopt;
    }
    f.kind = head == "forall" ? Kind::Forall : Kind::Exists;
    std::vector<std::pair<std::string, std::optional<int>>> shadowed;
    const bool ok = declare_variables(e.items[1], head.c_str(), f.vars, shadowed);
    auto body = ok ? read_formula(e.items[2], scope) : std::nullopt;
    restore_variables(shadowed);
    if (!body) return std::nullopt;
    f.kids.push_back(std::move(*body));
    return f;
  }
  if (head == "=") {
    if (e.items.size() != 3) {
      error(at, "'=' takes two arguments, got " + std::to_string(e.items.size() - 1));
      return std::nullopt;
    }
    if (e.items[1].is_list || e.items[2].is_list) {
      error(at, unsupported("numeric fluents", ":numeric-fluents"));
      return std::nullopt;
    }
    const auto l = resolve_term(e.items[1], scope), r = resolve_term(e.items[2], scope);
    if (!l || !r) return std::nullopt;
    f.kind = Kind::Equal;
    f.equality = TermConstraint{*l, *r, true, at};
    return f;
  }
  if (refuse_construct(e, head, false, std::string(scope.where) == "goal")) return std::nullopt;
  auto lit = read_atom(e, scope);
  if (!lit) return std::nullopt;
  f.kind = Kind::Atom;
  f.atom = std::move(*lit);
  return f;
}

// An effect with forall and when. `part` is the EffectPart its literals go to (-1: the action's
// own add and del); a forall or when opens a part of its own under the enclosing ones.
void Reader::read_adl_effect(const SExpr& e, const Scope& scope, ActionTemplate& a, PendingAction& pending, int part) {
  if (!e.is_list) {
    error(e.loc, "expected an effect in parentheses, found " + shown(e));
    return;
  }
  if (e.items.empty()) return;
  const std::string head = e.head();
  if (head.empty()) {
    error(e.loc, "expected a predicate, 'not', 'and', 'forall' or 'when' in the effect");
    return;
  }
  const SourceLoc& at = e.items[0].loc;
  if (head == "and") {
    for (std::size_t i = 1; i < e.items.size(); ++i) read_adl_effect(e.items[i], scope, a, pending, part);
    return;
  }
  if (head == "forall" || head == "when") {
    if (e.items.size() != 3) {
      error(at, head == "forall" ? "'forall' takes a variable list and one effect, e.g. (forall (?x - ball) (not (at "
                                   "?x)))"
                                 : "'when' takes a condition and one effect, e.g. (when (in ?x) (at ?x ?to))");
      return;
    }
    EffectPart opened;
    if (part >= 0) {
      opened.vars = pending.parts[bt::to_index(part)].vars;
      opened.conditions = pending.parts[bt::to_index(part)].conditions;
    }
    opened.loc = at;
    std::vector<std::pair<std::string, std::optional<int>>> shadowed;
    if (head == "forall") {
      if (!declare_variables(e.items[1], "forall", opened.vars, shadowed)) return restore_variables(shadowed);
    } else {
      auto condition = read_formula(e.items[1], Scope{scope.action, "effect condition"});
      if (!condition) return;
      opened.conditions.push_back(std::move(*condition));
    }
    opened.when = head == "when";
    pending.parts.push_back(std::move(opened));
    const std::size_t index = pending.parts.size() - 1, errors = errors_listed_ + errors_left_out_;
    read_adl_effect(e.items[2], scope, a, pending, static_cast<int>(index));
    if (errors == errors_listed_ + errors_left_out_) warn_idle_effect(a, pending, index);
    restore_variables(shadowed);
    return;
  }
  auto target = [&](bool add) -> std::vector<LiteralTemplate>& {
    if (part < 0) return add ? a.add : a.del;
    EffectPart& p = pending.parts[bt::to_index(part)];
    return add ? p.add : p.del;
  };
  if (head == "not") {
    const SExpr* negated = not_operand(e);
    if (!negated) return;
    if (refuse_construct(*negated, negated->head(), true, false)) return;
    if (auto lit = read_atom(*negated, scope)) target(false).push_back(std::move(*lit));
    return;
  }
  if (head == "=") {
    error(at, unsupported("numeric fluents", ":numeric-fluents"));
    return;
  }
  if (head == "increase" && e.items.size() >= 2 && e.items[1].has_head("total-cost")) {
    if (part >= 0) {
      error(at, "(increase (total-cost) ...) inside 'forall' or 'when' is not supported: an action has one cost");
      return;
    }
    return read_cost(e, scope, a);
  }
  if (refuse_construct(e, head, true, false)) return;
  if (auto lit = read_atom(e, scope)) target(true).push_back(std::move(*lit));
}

// The YAML reader's warnings for a `when` item (model::idle_effect_warnings), for the part just
// read at `index`, whose nested parts follow it: a `when` with no literal under it, at the
// innermost such `when` only; one atom added and deleted under a condition, once for each part.
void Reader::warn_idle_effect(const ActionTemplate& a, const PendingAction& pending, std::size_t index) {
  const EffectPart& part = pending.parts[index];
  bool idle = true, inner_when = false;
  for (std::size_t i = index; i < pending.parts.size(); ++i) {
    idle = idle && pending.parts[i].add.empty() && pending.parts[i].del.empty();
    inner_when = inner_when || (i > index && pending.parts[i].when);
  }
  if (idle && (!part.when || inner_when)) return;
  if (!idle && (part.conditions.empty() || part.add.empty() || part.del.empty())) return;
  for (Diagnostic& w : idle_effect_warnings(domain_, a.name, var_names_, part.add, part.del, part.loc))
    warning(w.loc, std::move(w.message));
}

Term Reader::substituted(const Term& t, const std::vector<Term>& subst) const {
  if (!t.is_param || static_cast<std::size_t>(t.index) >= subst.size()) return t;
  const Term& s = subst[bt::to_index(t.index)];
  return s.index < 0 ? t : s;
}

// `f` (or its negation when !positive) without quantifiers, implications and inner negations:
// forall over the objects of the variables' types as a conjunction, exists as hidden parameters
// (`hidden`; new ids in var_types_) or as a disjunction over the objects. `subst` maps variable
// ids to what replaces them (index -1: unchanged).
Formula Reader::expand(const Formula& f, bool positive, bool hidden, std::vector<Term>& subst) {
  if (++expanded_ > kMaxExpanded) {
    if (expanded_ == kMaxExpanded + 1)
      error(f.loc, "the quantified conditions expand to more than " + std::to_string(kMaxExpanded) +
                       " literals over the problem's objects");
    return constant(false);
  }
  switch (f.kind) {
    case Kind::True:
    case Kind::False: return constant((f.kind == Kind::True) == positive);
    case Kind::Atom: {
      Formula g = f;
      bool ground = true;
      for (Term& t : g.atom.args) {
        t = substituted(t, subst);
        ground = ground && !t.is_param;
      }
      // A ground atom no action changes is decided by init: what keeps a forall over a
      // static relation from a disjunction per object.
      if (ground && !static_pred_.empty() && static_pred_[bt::to_index(g.atom.predicate)]) {
        std::vector<int> key{g.atom.predicate, 0};
        for (const Term& t : g.atom.args) key.push_back(t.index);
        return constant((static_init_.count(key) > 0) == positive);
      }
      g.atom.negated = !positive;
      return g;
    }
    case Kind::Equal: {
      Formula g = f;
      g.equality.left = substituted(f.equality.left, subst);
      g.equality.right = substituted(f.equality.right, subst);
      g.equality.equal = positive;
      if (const std::optional<bool> v = decided_constraint(g.equality)) return constant(*v);
      return g;
    }
    case Kind::Not: return expand(f.kids[0], !positive, hidden, subst);
    case Kind::Imply: {
      std::vector<Formula> kids;
      kids.push_back(expand(f.kids[0], !positive, hidden, subst));
      kids.push_back(expand(f.kids[1], positive, hidden, subst));
      return junction(positive ? Kind::Or : Kind::And, std::move(kids));
    }
    case Kind::And:
    case Kind::Or: {
      std::vector<Formula> kids;
      for (const Formula& k : f.kids) kids.push_back(expand(k, positive, hidden, subst));
      const bool conj = (f.kind == Kind::And) == positive;
      return junction(conj ? Kind::And : Kind::Or, std::move(kids));
    }
    case Kind::Forall:
    case Kind::Exists: {
      const bool universal = (f.kind == Kind::Forall) == positive;
      // Over a type without objects a forall holds and an exists does not, hidden or not.
      for (int v : f.vars)
        if (domain_.type(var_types_[bt::to_index(v)]).objects.empty()) return constant(universal);
      const std::size_t top = std::max<std::size_t>(subst.size(), var_types_.size());
      subst.resize(top, Term{true, -1});
      if (!universal && hidden) {
        for (int v : f.vars) {
          const int id = static_cast<int>(var_types_.size());
          const TypeId type = var_types_[bt::to_index(v)];
          const std::string name = var_names_[bt::to_index(v)];
          var_types_.push_back(type);
          var_names_.push_back(name);
          subst.resize(var_types_.size(), Term{true, -1});
          subst[bt::to_index(v)] = Term{true, id};
        }
        Formula body = expand(f.kids[0], positive, hidden, subst);
        for (int v : f.vars) subst[bt::to_index(v)] = Term{true, -1};
        return body;
      }
      // Every assignment of the variables to objects of their types, last variable fastest.
      std::vector<Formula> kids;
      std::vector<std::size_t> at(f.vars.size(), 0);
      for (bool more = true; more && !failed();) {
        for (std::size_t i = 0; i < f.vars.size(); ++i) {
          const auto& objs = domain_.type(var_types_[bt::to_index(f.vars[i])]).objects;
          subst[bt::to_index(f.vars[i])] = Term{false, objs[at[i]]};
        }
        kids.push_back(expand(f.kids[0], positive, hidden, subst));
        more = false;
        for (std::size_t i = f.vars.size(); i-- > 0;) {
          const auto& objs = domain_.type(var_types_[bt::to_index(f.vars[i])]).objects;
          if (++at[i] < objs.size()) {
            more = true;
            break;
          }
          at[i] = 0;
        }
      }
      for (int v : f.vars) subst[bt::to_index(v)] = Term{true, -1};
      return junction(universal ? Kind::And : Kind::Or, std::move(kids));
    }
  }
  return constant(false);
}

// The disjunctive normal form of an expanded formula (expand()): its satisfiable disjuncts, or an
// error naming `what` when there are more than kMaxDisjuncts.
std::vector<Conjunct> Reader::normal_form(const Formula& f, const SourceLoc& loc, const std::string& what,
                                          bool* overflow) {
  bool too_many = false;
  auto dnf = [&](auto&& self, const Formula& g) -> std::vector<Conjunct> {
    if (too_many) return {};
    switch (g.kind) {
      case Kind::True: return {Conjunct{}};
      case Kind::Atom: return {Conjunct{{g.atom}, {}}};
      case Kind::Equal: return {Conjunct{{}, {g.equality}}};
      case Kind::Or: {
        std::vector<Conjunct> out;
        for (const Formula& k : g.kids) {
          for (Conjunct& c : self(self, k)) out.push_back(std::move(c));
          if (out.size() > kMaxDisjuncts) too_many = true;
        }
        return out;
      }
      case Kind::And: {
        std::vector<Conjunct> out{Conjunct{}};
        for (const Formula& k : g.kids) {
          const std::vector<Conjunct> right = self(self, k);
          std::vector<Conjunct> next;
          for (const Conjunct& l : out)
            for (const Conjunct& r : right) {
              Conjunct c = l;
              c.literals.insert(c.literals.end(), r.literals.begin(), r.literals.end());
              c.constraints.insert(c.constraints.end(), r.constraints.begin(), r.constraints.end());
              if (tidy(c)) next.push_back(std::move(c));
              if (next.size() > kMaxDisjuncts) {
                too_many = true;
                return {};
              }
            }
          out = std::move(next);
          if (out.empty()) break;
        }
        return out;
      }
      default: return {};
    }
  };
  std::vector<Conjunct> out = dnf(dnf, f);
  if (too_many && overflow) {
    *overflow = true;
    return {};
  }
  if (too_many) {
    error(loc, what + " has more than " + std::to_string(kMaxDisjuncts) +
                   " disjuncts in disjunctive normal form; btforge compiles each into an action of its own");
    return {};
  }
  std::vector<Conjunct> kept;
  for (Conjunct& c : out)
    if (tidy(c)) kept.push_back(std::move(c));
  return kept;
}

// The disjunct as `a`'s precondition and constraints; the variables at or after `shown` (the
// exists variables it uses) become hidden parameters, numbered after `a`'s parameters.
void Reader::add_disjunct(const Conjunct& c, std::size_t shown, ActionTemplate& a) const {
  std::vector<int> renumber(var_types_.size(), -1);
  auto term = [&](Term t) {
    if (!t.is_param || static_cast<std::size_t>(t.index) < shown) return t;
    int& r = renumber[bt::to_index(t.index)];
    if (r < 0) {
      r = static_cast<int>(a.param_names.size());
      a.param_names.push_back(var_names_[bt::to_index(t.index)]);
      a.param_types.push_back(var_types_[bt::to_index(t.index)]);
    }
    return Term{true, r};
  };
  for (LiteralTemplate l : c.literals) {
    for (Term& t : l.args) t = term(t);
    a.pre.push_back(std::move(l));
  }
  for (TermConstraint e : c.constraints) {
    e.left = term(e.left);
    e.right = term(e.right);
    a.constraints.push_back(e);
  }
}

void Reader::compile_adl() {
  static_pred_.assign(domain_.predicates.size(), 1);
  for (const ActionTemplate& a : domain_.actions)
    for (const auto* list : {&a.add, &a.del})
      for (const LiteralTemplate& l : *list) static_pred_[bt::to_index(l.predicate)] = 0;
  for (const PendingAction& p : pending_)
    for (const EffectPart& part : p.parts)
      for (const auto* list : {&part.add, &part.del})
        for (const LiteralTemplate& l : *list) static_pred_[bt::to_index(l.predicate)] = 0;
  // Init's atoms of the static predicates, which expand() decides.
  if (!pending_.empty() || pending_goal_)
    for (const Atom& atom : domain_.init)
      if (static_pred_[bt::to_index(atom.predicate)]) {
        std::vector<int> key{atom.predicate, 0};
        key.insert(key.end(), atom.args.begin(), atom.args.end());
        static_init_.insert(std::move(key));
      }
  if (!pending_.empty()) {
    std::vector<ActionTemplate> actions;
    std::size_t next = 0;
    for (std::size_t i = 0; i < domain_.actions.size(); ++i) {
      if (next < pending_.size() && pending_[next].index == i) {
        compile_action(pending_[next], std::move(domain_.actions[i]), actions);
        ++next;
      } else {
        actions.push_back(std::move(domain_.actions[i]));
      }
    }
    domain_.actions = std::move(actions);
    pending_.clear();
  }
  if (pending_goal_) compile_goal();
  if (!failed())
    hold_empty_goal(
        domain_, SourceLoc{domain_.problem_file.empty() ? domain_.file : domain_.problem_file},
        [&](const std::string& name) { return predicate_ids_.count(name) > 0 || action_names_.count(name) > 0; });
}

// The action compiled; when a normal form overflows, once per assignment of the parameters that
// static atoms of its conditions name (fixed by equality constraints), so init decides those
// atoms and the disjunctions they guard collapse (Fast Downward would compile such universal
// conditions into axioms, which btforge does not have).
void Reader::compile_action(const PendingAction& p, ActionTemplate a, std::vector<ActionTemplate>& out) {
  var_types_ = p.var_types;
  var_names_ = p.var_names;
  const std::size_t n = a.param_names.size();
  bool overflow = false;
  std::vector<ActionTemplate> got;
  compile_instance(p, a, std::vector<Term>(var_types_.size(), Term{true, -1}), got, &overflow);
  if (!overflow) {
    for (ActionTemplate& v : got) out.push_back(std::move(v));
    return;
  }
  std::vector<char> fixed(n, 0);
  auto mark = [&](auto&& self, const Formula& f) -> void {
    if (f.kind == Kind::Atom && static_pred_[bt::to_index(f.atom.predicate)])
      for (const Term& t : f.atom.args)
        if (t.is_param && static_cast<std::size_t>(t.index) < n) fixed[bt::to_index(t.index)] = 1;
    for (const Formula& k : f.kids) self(self, k);
  };
  if (p.pre) mark(mark, *p.pre);
  for (const EffectPart& part : p.parts)
    for (const Formula& c : part.conditions) mark(mark, c);
  std::vector<std::size_t> params;
  std::uint64_t count = 1;
  for (std::size_t i = 0; i < n; ++i)
    if (fixed[i]) {
      params.push_back(i);
      count *= std::max<std::size_t>(1, domain_.type(a.param_types[i]).objects.size());
      count = std::min<std::uint64_t>(count, 1u << 30);
    }
  // Still too many disjuncts for one instance: its exists variables (which static atoms may name
  // too: optical-telegraphs' `blocked` picks a state and a process type) become disjunctions
  // over the objects, so init decides those atoms as well.
  const auto compile_one = [&](const std::vector<Term>& subst, std::vector<ActionTemplate>& into) {
    bool again = false;
    std::vector<ActionTemplate> first;
    compile_instance(p, a, subst, first, &again);
    if (!again) {
      for (ActionTemplate& v : first) into.push_back(std::move(v));
      return;
    }
    exists_as_or_ = true;
    compile_instance(p, a, subst, into, nullptr);
    exists_as_or_ = false;
  };
  if (params.empty() || count > kMaxInstances) {
    compile_one(std::vector<Term>(var_types_.size(), Term{true, -1}), out);
    return;
  }
  std::vector<std::size_t> at(params.size(), 0);
  for (const std::size_t i : params)
    if (domain_.type(a.param_types[i]).objects.empty()) return;
  for (bool more = true; more && !failed();) {
    std::vector<Term> subst(var_types_.size(), Term{true, -1});
    std::vector<TermConstraint> pins;
    for (std::size_t k = 0; k < params.size(); ++k) {
      const ObjectId o = domain_.type(a.param_types[params[k]]).objects[at[k]];
      subst[params[k]] = Term{false, o};
      pins.push_back(TermConstraint{Term{true, static_cast<int>(params[k])}, Term{false, o}, true, a.loc});
    }
    got.clear();
    compile_one(subst, got);
    for (ActionTemplate& v : got) {
      v.constraints.insert(v.constraints.end(), pins.begin(), pins.end());
      out.push_back(std::move(v));
    }
    more = false;
    for (std::size_t k = params.size(); k-- > 0;) {
      if (++at[k] < domain_.type(a.param_types[params[k]]).objects.size()) {
        more = true;
        break;
      }
      at[k] = 0;
    }
  }
}

void Reader::compile_instance(const PendingAction& p, ActionTemplate a, const std::vector<Term>& fixed,
                              std::vector<ActionTemplate>& out, bool* overflow) {
  const std::size_t n = a.param_names.size();
  std::vector<Term> subst;
  // Effects: every object assignment of a part's forall variables, its condition's disjuncts.
  for (const EffectPart& part : p.parts) {
    std::vector<std::size_t> at(part.vars.size(), 0);
    bool empty = false;
    for (int v : part.vars) empty = empty || domain_.type(var_types_[bt::to_index(v)]).objects.empty();
    if (empty || (part.add.empty() && part.del.empty())) continue;
    subst = fixed;
    subst.resize(var_types_.size(), Term{true, -1});
    for (bool more = true; more && !failed();) {
      for (std::size_t i = 0; i < part.vars.size(); ++i)
        subst[bt::to_index(part.vars[i])] =
            Term{false, domain_.type(var_types_[bt::to_index(part.vars[i])]).objects[at[i]]};
      std::vector<Formula> conds;
      for (const Formula& c : part.conditions) conds.push_back(expand(c, true, false, subst));
      const Formula condition = junction(Kind::And, std::move(conds));
      auto lits = [&](const std::vector<LiteralTemplate>& in) {
        std::vector<LiteralTemplate> o = in;
        for (LiteralTemplate& l : o)
          for (Term& t : l.args) t = substituted(t, subst);
        return o;
      };
      for (Conjunct& c : normal_form(condition, part.loc, "a condition of action '" + a.name + "'", overflow)) {
        if (c.literals.empty() && c.constraints.empty()) {
          for (LiteralTemplate& l : lits(part.add)) a.add.push_back(std::move(l));
          for (LiteralTemplate& l : lits(part.del)) a.del.push_back(std::move(l));
          break;  // holds always: the other disjuncts add nothing
        }
        if (a.conditional.size() >= kMaxConditional) {
          error(part.loc, "action '" + a.name + "' has more than " + std::to_string(kMaxConditional) +
                              " conditional effects once its forall effects are expanded over the objects");
          return;
        }
        a.conditional.push_back(ConditionalEffect{std::move(c.literals), std::move(c.constraints), lits(part.add),
                                                  lits(part.del), part.loc});
      }
      more = false;
      for (std::size_t i = part.vars.size(); i-- > 0;) {
        const auto& objs = domain_.type(var_types_[bt::to_index(part.vars[i])]).objects;
        if (++at[i] < objs.size()) {
          more = true;
          break;
        }
        at[i] = 0;
      }
    }
  }
  if (!p.pre) {
    out.push_back(std::move(a));
    return;
  }
  subst = fixed;
  subst.resize(var_types_.size(), Term{true, -1});
  const Formula pre = expand(*p.pre, true, !exists_as_or_, subst);
  const std::vector<Conjunct> disjuncts = normal_form(
      pre, a.loc,
      a.axiom ? "the condition of derived predicate '" + a.name + "'" : "the precondition of action '" + a.name + "'",
      overflow);
  if (overflow && *overflow) return;
  if (disjuncts.empty()) {
    if (!failed())
      warning(a.loc, a.axiom
                         ? "a rule of derived predicate '" + a.name + "' never holds: its condition is unsatisfiable"
                         : "action '" + a.name + "' can never apply: its precondition is unsatisfiable");
    return;
  }
  if (disjuncts.size() > 1)
    if (auto d = first_disjunction(*p.pre, true, exists_as_or_)) {
      a.disjunction = d->second;
      a.disjunction_loc = d->first;
    }
  for (const Conjunct& c : disjuncts) {
    ActionTemplate v = a;
    add_disjunct(c, n, v);
    if (v.param_names.size() > n) v.shown_params = static_cast<int>(n);
    out.push_back(std::move(v));
  }
}

// A goal beyond a conjunction of literals: a fresh derived atom that becomes the goal, one rule
// per disjunct (its hidden parameters are the goal's exists variables). Derived, so every state
// recomputes it from the formula: a tree's goal test and the world's goal_holds see a disturbance
// that falsifies the formula, which an action adding the atom once would not (docs/ARCHITECTURE.md,
// "ADL", Goals).
void Reader::compile_goal() {
  PendingAction p = std::move(*pending_goal_);
  pending_goal_.reset();
  var_types_ = p.var_types;
  var_names_ = p.var_names;
  std::vector<Term> subst(var_types_.size(), Term{true, -1});
  const std::size_t expanded_before = expanded_;
  const Formula goal = expand(*p.pre, true, true, subst);
  if (failed()) return;
  // A literal and its negation among the goal's conjuncts are an error at the later one, as in a
  // plain conjunction (problem_file.cpp). Static atoms are decided by init in `goal`, which loses
  // the pair, so the conjuncts are read from the same expansion without that step.
  {
    const std::vector<char> statics = std::exchange(static_pred_, {});
    const std::vector<TypeId> types = var_types_;
    const std::vector<std::string> names = var_names_;
    const std::size_t expanded_after = std::exchange(expanded_, expanded_before);
    std::vector<Term> raw_subst(p.var_types.size(), Term{true, -1});
    var_types_ = p.var_types;
    var_names_ = p.var_names;
    const Formula raw = expand(*p.pre, true, true, raw_subst);
    static_pred_ = statics;
    var_types_ = types;
    var_names_ = names;
    expanded_ = expanded_after;
    std::vector<Atom> conjuncts;
    for (const Formula* f : conjunct_atoms(raw)) {
      bool ground = true;
      for (const Term& t : f->atom.args) ground = ground && !t.is_param;
      if (ground) conjuncts.push_back(ground_atom(f->atom));
    }
    const std::vector<Diagnostic> contradictions = contradictory_goal_literals(domain_, conjuncts);
    for (const Diagnostic& d : contradictions) error(d.loc, d.message);
    if (!contradictions.empty()) return;
  }
  const SourceLoc loc = p.pre->loc;
  std::vector<Conjunct> disjuncts = normal_form(goal, loc, "the goal");
  if (failed()) return;
  if (disjuncts.size() == 1 && disjuncts[0].constraints.empty() && var_types_.size() == p.var_types.size()) {
    bool ground = true;
    for (const LiteralTemplate& l : disjuncts[0].literals)
      for (const Term& t : l.args) ground = ground && !t.is_param;
    if (ground) {
      for (const LiteralTemplate& l : disjuncts[0].literals) {
        Atom atom = ground_atom(l);
        if (goal_seen_.insert(atom_key(atom)).second) domain_.goal.push_back(std::move(atom));
      }
      hold_empty_goal(domain_, loc, [&](const std::string& name) {
        return predicate_ids_.count(name) > 0 || action_names_.count(name) > 0;
      });
      return;
    }
  }
  // A fresh name: the goal atom must not meet the domain's names.
  const std::string pred = fresh_goal_name(
      [&](const std::string& name) { return predicate_ids_.count(name) > 0 || action_names_.count(name) > 0; });
  const auto pid = static_cast<PredicateId>(domain_.predicates.size());
  domain_.predicates.push_back(Predicate{pred, {}, loc});
  domain_.predicates.back().derived = true;
  predicate_ids_.emplace(pred, pid);
  if (disjuncts.empty()) {
    const std::string why = falsity(domain_, p.var_types, *p.pre, true);
    warning(loc, why.empty()               ? "the goal can never hold: no state satisfies it"
                 : p.pre->kind == Kind::Or ? "the goal can never hold: every disjunct is false: " + why
                                           : "the goal can never hold: " + why);
  }
  for (Conjunct& c : disjuncts) {
    ActionTemplate a;
    a.name = pred;
    a.loc = loc;
    a.distinct_params = false;
    a.auxiliary = true;
    a.axiom = true;
    a.shown_params = 0;
    a.cost.constant = 0;
    add_disjunct(c, 0, a);
    LiteralTemplate reached;
    reached.predicate = pid;
    reached.loc = loc;
    a.add.push_back(reached);
    domain_.actions.push_back(std::move(a));
  }
  Atom atom;
  atom.predicate = pid;
  atom.loc = loc;
  domain_.goal.push_back(atom);
}

}  // namespace btforge::model::pddl_reader
