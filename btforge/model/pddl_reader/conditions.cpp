// Conditions and effects of PDDL (btforge/model/pddl_reader/reader.hpp), in an action or the problem's
// init and goal: terms (variables, constants, objects), atoms with arity and type checks,
// (in)equalities as constraints, negation, conjunctions, and what STRIPS cannot say refused.
#include "btforge/model/pddl_reader/reader.hpp"

#include <algorithm>
#include <cctype>

#include "btforge/io/text.hpp"
#include "btforge/model/goal_checks.hpp"
#include "btforge/model/names.hpp"
#include "btforge/model/pddl_reader/features.hpp"

namespace btforge::model::pddl_reader {

std::optional<Term> Reader::resolve_term(const SExpr& e, const Scope& scope) {
  if (e.is_list) {
    if (scope.action == nullptr || e.items.empty())
      error(e.loc, "expected an object name, found a list");
    else
      error(e.loc, unsupported("functions as arguments", ":object-fluents"));
    return std::nullopt;
  }
  if (!e.atom.empty() && e.atom[0] == '?') {
    if (scope.action == nullptr) {
      error(e.loc, "variable " + shown_name(e.atom) + " in the " + scope.where +
                       ": quantified goals (:existential-preconditions) are not supported");
      return std::nullopt;
    }
    auto it = param_index_.find(e.atom.substr(1));
    if (it == param_index_.end()) {
      std::string hint;
      if (hinting(e.atom)) {
        std::vector<std::string> known;
        for (const auto& n : scope.action->param_names) known.push_back("?" + n);
        hint = suggestion(closest_name(e.atom, known));
      }
      error(e.loc, "unknown variable " + shown_name(e.atom) +
                       (scope.action == &goal_scope_ ? std::string(" in the goal")
                        : scope.action->axiom        ? " in derived predicate '" + scope.action->name + "'"
                                                     : " in action '" + scope.action->name + "'") +
                       hint);
      return std::nullopt;
    }
    return Term{true, it->second};
  }
  auto it = object_ids_.find(e.atom);
  if (it == object_ids_.end()) {
    std::string hint;
    if (hinting(e.atom)) {
      std::vector<std::string> known;
      for (const auto& o : domain_.objects) known.push_back(o.name);
      hint = suggestion(closest_name(e.atom, known));
    }
    error(e.loc, std::string("unknown ") + (scope.action ? "constant " : "object ") + shown_name(e.atom) + hint);
    return std::nullopt;
  }
  return Term{false, it->second};
}

TypeId Reader::term_type(const Term& t, const Scope& scope) const {
  if (t.is_param) {
    const auto i = bt::to_index(t.index);
    // Beyond the parameters: a quantified variable of an ADL condition or effect (formulas.cpp).
    return i < scope.action->param_types.size() ? scope.action->param_types[i] : var_types_[i];
  }
  return object_type_of_[bt::to_index(t.index)];
}

// (pred t1 ... tn) as a literal template; nullopt after an error.
std::optional<LiteralTemplate> Reader::read_atom(const SExpr& e, const Scope& scope) {
  const SExpr& head = e.items[0];
  auto it = predicate_ids_.find(head.atom);
  if (it == predicate_ids_.end()) {
    std::string hint;
    if (hinting(head.atom)) {
      std::vector<std::string> known;
      for (const auto& p : domain_.predicates) known.push_back(p.name);
      hint = suggestion(closest_name(head.atom, known));
    }
    error(head.loc, "unknown predicate " + shown(head) + hint);
    return std::nullopt;
  }
  const Predicate& p = domain_.predicate(it->second);
  const std::size_t n = e.items.size() - 1;
  if (n != p.params.size()) {
    error(n > p.params.size() ? e.items[p.params.size() + 1].loc : head.loc,
          "wrong arity: '" + p.name + "' takes " + std::to_string(p.params.size()) + " argument" +
              (p.params.size() == 1 ? "" : "s") + ", got " + std::to_string(n));
    return std::nullopt;
  }
  LiteralTemplate lit;
  lit.predicate = it->second;
  lit.loc = head.loc;
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    const auto term = resolve_term(e.items[i + 1], scope);
    if (!term) {
      ok = false;
      continue;
    }
    const TypeId have = term_type(*term, scope);
    if (!subtype(have, p.params[i])) {
      error(e.items[i + 1].loc, "type mismatch: " + shown(e.items[i + 1]) + " is " +
                                    io::with_article(type_name(have), true) + " but argument " + std::to_string(i + 1) +
                                    " of '" + p.name + "' must be " + io::with_article(type_name(p.params[i]), true));
      ok = false;
      continue;
    }
    lit.args.push_back(*term);
  }
  if (!ok) return std::nullopt;
  return lit;
}

// A term equality "(= a b)" as a constraint; only inside actions.
void Reader::read_equality(const SExpr& e, bool equal, const Scope& scope, ActionTemplate* action) {
  if (e.items.size() != 3) {
    error(e.items[0].loc, "'=' takes two arguments, got " + std::to_string(e.items.size() - 1));
    return;
  }
  if (e.items[1].is_list || e.items[2].is_list) {
    error(e.items[0].loc, unsupported("numeric fluents", ":numeric-fluents"));
    return;
  }
  const auto l = resolve_term(e.items[1], scope), r = resolve_term(e.items[2], scope);
  if (!l || !r) return;
  const TermConstraint constraint{*l, *r, equal, e.items[0].loc};
  if (action != nullptr) {
    action->constraints.push_back(constraint);
    return;
  }
  // A goal's terms are objects: the (in)equality is decided here, as under `or`. True, it asks
  // nothing; false, no state satisfies the goal, which the compiled goal says at this place
  // (formulas.cpp, compile_goal).
  if (decided_constraint(constraint).value_or(true) || pending_goal_) return;
  // As read_formula reads it: an equality, under a `not` for a disequality.
  Formula f;
  f.kind = Formula::Kind::Equal;
  f.equality = constraint;
  f.equality.equal = true;
  f.loc = constraint.loc;
  if (!equal) {
    Formula negation;
    negation.kind = Formula::Kind::Not;
    negation.loc = f.loc;
    negation.kids.push_back(std::move(f));
    f = std::move(negation);
  }
  pending_goal_ = PendingAction{0, std::move(f), {}, {}, {}};
}

// The list inside (not LIST); null after an error.
const SExpr* Reader::not_operand(const SExpr& e) {
  if (e.items.size() != 2 || !e.items[1].is_list || e.items[1].items.empty()) {
    error(e.items[0].loc, "'not' takes one literal, e.g. (not (locked ?d))");
    return nullptr;
  }
  return &e.items[1];
}

// A conjunction of literals (preconditions and goals); `action` is null in the goal.
void Reader::read_condition(const SExpr& e, const Scope& scope, ActionTemplate* action,
                            std::vector<LiteralTemplate>& out) {
  if (!e.is_list) {
    error(e.loc, std::string("expected a condition in parentheses in the ") + scope.where + ", found " + shown(e));
    return;
  }
  if (e.items.empty()) return;  // "()": no condition
  const std::string head = e.head();
  if (head.empty()) {
    error(e.loc, std::string("expected a predicate or 'and' in the ") + scope.where);
    return;
  }
  const bool goal = action == nullptr;
  if (head == "and") {
    for (std::size_t i = 1; i < e.items.size(); ++i) read_condition(e.items[i], scope, action, out);
    return;
  }
  if (head == "not") {
    const SExpr* negated = not_operand(e);
    if (!negated) return;
    const SExpr& inner = *negated;
    const std::string ih = inner.head();
    if (ih == "=") return read_equality(inner, false, scope, action);
    if (ih == "and" || ih == "or" || ih == "not" || ih == "imply" || ih == "exists" || ih == "forall") {
      error(inner.items[0].loc, goal ? unsupported("disjunctive goals", ":disjunctive-preconditions")
                                     : unsupported("negated compound conditions", ":disjunctive-preconditions"));
      return;
    }
    if (refuse_construct(inner, ih, false, goal)) return;
    if (auto lit = read_atom(inner, scope)) {
      lit->negated = true;
      out.push_back(std::move(*lit));
    }
    return;
  }
  if (head == "=") return read_equality(e, true, scope, action);
  if (refuse_construct(e, head, false, goal)) return;
  if (auto lit = read_atom(e, scope)) out.push_back(std::move(*lit));
}

void Reader::read_effect(const SExpr& e, const Scope& scope, ActionTemplate& a) {
  if (!e.is_list) {
    error(e.loc, "expected an effect in parentheses, found " + shown(e));
    return;
  }
  if (e.items.empty()) return;
  const std::string head = e.head();
  if (head.empty()) {
    error(e.loc, "expected a predicate, 'not' or 'and' in the effect");
    return;
  }
  if (head == "and") {
    for (std::size_t i = 1; i < e.items.size(); ++i) read_effect(e.items[i], scope, a);
    return;
  }
  if (head == "not") {
    const SExpr* negated = not_operand(e);
    if (!negated) return;
    const SExpr& inner = *negated;
    if (refuse_construct(inner, inner.head(), true, false)) return;
    if (auto lit = read_atom(inner, scope)) a.del.push_back(std::move(*lit));
    return;
  }
  if (head == "=") {
    error(e.items[0].loc, unsupported("numeric fluents", ":numeric-fluents"));
    return;
  }
  if (head == "increase" && e.items.size() >= 2 && e.items[1].has_head("total-cost")) return read_cost(e, scope, a);
  if (refuse_construct(e, head, true, false)) return;
  if (auto lit = read_atom(e, scope)) a.add.push_back(std::move(*lit));
}

namespace {
constexpr long long kMaxAmount = kMaxActionCost;
}  // namespace

// A non-negative integer written in the file ("5", "5.0"), at most kMaxAmount; nullopt otherwise.
std::optional<int> Reader::read_amount(const SExpr& e) {
  if (e.is_list || e.atom.empty()) return std::nullopt;
  std::size_t i = 0;
  long long v = 0;
  for (; i < e.atom.size() && std::isdigit(static_cast<unsigned char>(e.atom[i])); ++i) {
    v = v * 10 + (e.atom[i] - '0');
    if (v > kMaxAmount) return std::nullopt;
  }
  if (i == 0) return std::nullopt;
  if (i < e.atom.size() && e.atom[i] == '.') {
    for (++i; i < e.atom.size() && e.atom[i] == '0';) ++i;
  }
  if (i != e.atom.size()) return std::nullopt;
  return static_cast<int>(v);
}

std::string Reader::amount_rule(const SExpr& e) {
  const std::string_view text = e.is_list ? std::string_view() : e.atom.view();
  const bool digits = !text.empty() && std::isdigit(static_cast<unsigned char>(text[0])) &&
                      std::all_of(text.begin(), text.end(),
                                  [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.'; });
  return digits ? "an integer from 0 to " + std::to_string(kMaxAmount) : "a non-negative integer";
}

// "(increase (total-cost) X)", X a constant or a static function of the action's terms.
void Reader::read_cost(const SExpr& e, const Scope& scope, ActionTemplate& a) {
  if (!total_cost_declared_) {
    error(e.items[1].loc, "(total-cost) is not declared: add (:functions (total-cost) - number) to the domain");
    return;
  }
  if (e.items.size() != 3 || e.items[1].items.size() != 1) {
    error(e.items[0].loc, "expected (increase (total-cost) AMOUNT)");
    return;
  }
  if (cost_read_) {
    error(e.items[0].loc, "action '" + a.name + "' increases (total-cost) twice");
    return;
  }
  cost_read_ = true;
  const SExpr& x = e.items[2];
  if (!x.is_list) {
    const auto amount = read_amount(x);
    if (!amount) {
      error(x.loc,
            "an action cost is " + amount_rule(x) + " or a function such as (distance ?a ?b), found " + shown(x));
      return;
    }
    a.cost.constant = *amount;
    return;
  }
  const auto f = function_term(x, scope);
  if (!f) return;
  a.cost.function = f->first;
  a.cost.args = f->second;
  a.cost.loc = e.items[0].loc;
}

// "(f t1 ... tn)" of a declared static function: its id and terms; nullopt after an error.
std::optional<std::pair<int, std::vector<Term>>> Reader::function_term(const SExpr& x, const Scope& scope) {
  const std::string head = x.head();
  auto it = function_ids_.find(head);
  if (head.empty() || it == function_ids_.end()) {
    error(x.loc, "unknown function " + (head.empty() ? std::string("(a list)") : shown_name(head)) +
                     " (functions are declared in :functions)");
    return std::nullopt;
  }
  const Function& fn = domain_.function(it->second);
  if (x.items.size() - 1 != fn.params.size()) {
    error(x.loc, "wrong arity: function '" + fn.name + "' takes " + std::to_string(fn.params.size()) + " argument" +
                     (fn.params.size() == 1 ? "" : "s") + ", got " + std::to_string(x.items.size() - 1));
    return std::nullopt;
  }
  std::vector<Term> args;
  for (std::size_t i = 1; i < x.items.size(); ++i) {
    const auto term = resolve_term(x.items[i], scope);
    if (!term) return std::nullopt;
    const TypeId have = term_type(*term, scope);
    if (!subtype(have, fn.params[i - 1])) {
      error(x.items[i].loc, "type mismatch: " + shown(x.items[i]) + " is " + io::with_article(type_name(have), true) +
                                " but argument " + std::to_string(i) + " of function '" + fn.name + "' must be " +
                                io::with_article(type_name(fn.params[i - 1]), true));
      return std::nullopt;
    }
    args.push_back(*term);
  }
  return std::make_pair(it->second, std::move(args));
}

}  // namespace btforge::model::pddl_reader
