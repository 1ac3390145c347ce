// The problem file of PDDL (btforge/model/pddl_reader/reader.hpp): its sections, the :domain it names,
// :objects, the ground atoms of :init and the goal (a condition without variables).
#include "btforge/model/pddl_reader/reader.hpp"

#include <algorithm>
#include <cstdint>
#include <set>

#include "btforge/model/goal_checks.hpp"
#include "btforge/model/pddl_reader/features.hpp"

namespace btforge::model::pddl_reader {

namespace {

// The atoms of InitAtoms by their index in it, open-addressed: 4 to 8 bytes per atom where a set
// of key vectors took about 90 (a hash node and a vector each).
class InitIndex {
 public:
  explicit InitIndex(const InitAtoms& atoms) : atoms_(atoms) {}

  // Whether atom `index` is new; if so it is remembered.
  bool insert(std::uint32_t index) {
    if (2 * (used_ + 1) > slots_.size()) grow();
    if (!place(index)) return false;
    ++used_;
    return true;
  }

 private:
  using Iter = std::deque<int>::const_iterator;
  std::pair<Iter, Iter> key(std::uint32_t i) const {
    const std::size_t end = i + 1 < atoms_.start.size() ? atoms_.start[i + 1] : atoms_.flat.size();
    return {atoms_.flat.begin() + static_cast<std::ptrdiff_t>(atoms_.start[i]),
            atoms_.flat.begin() + static_cast<std::ptrdiff_t>(end)};
  }
  std::size_t hash(std::uint32_t i) const {
    const auto [from, to] = key(i);
    std::size_t h = 0x9e3779b97f4a7c15ULL;
    for (Iter x = from; x != to; ++x) h = (h ^ static_cast<std::uint32_t>(*x)) * 0x100000001b3ULL;
    return h ^ (h >> 29);
  }
  // Slots hold index + 1 (0: empty).
  bool place(std::uint32_t index) {
    const std::size_t mask = slots_.size() - 1;
    const auto [from, to] = key(index);
    for (std::size_t k = hash(index) & mask;; k = (k + 1) & mask) {
      if (slots_[k] == 0) {
        slots_[k] = index + 1;
        return true;
      }
      const auto [f2, t2] = key(slots_[k] - 1);
      if (std::equal(from, to, f2, t2)) return false;
    }
  }
  void grow() {
    std::vector<std::uint32_t> old(std::max<std::size_t>(16, 2 * slots_.size()), 0);
    old.swap(slots_);
    for (const std::uint32_t v : old)
      if (v != 0) place(v - 1);
  }

  const InitAtoms& atoms_;
  std::vector<std::uint32_t> slots_;
  std::size_t used_ = 0;
};

// How many names a typed list "a b - t c" declares (its entries that are not '-' or a type).
std::size_t typed_names(const SExpr& list, std::size_t from) {
  std::size_t n = 0;
  for (std::size_t i = from; i < list.items.size(); ++i) {
    if (list.items[i].is_atom("-"))
      ++i;
    else
      ++n;
  }
  return n;
}

}  // namespace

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
      else if (s.items[1].atom != domain_.name) {
        // An error, as in Fast Downward: the pair is most likely the wrong two files, and every
        // name of the problem would be another error, so the rest is not read.
        error(s.items[1].loc, "the problem is for domain " + shown_name(s.items[1].atom) +
                                  ", the domain file defines '" + domain_.name + "'");
        return;
      }
    } else if (head == ":requirements") {
      read_requirements(s);
    } else if (head == ":objects") {
      // Sized once: a problem of 200k objects would otherwise hold its table twice while it grows.
      const std::size_t more = typed_names(s, 1);
      domain_.objects.reserve(domain_.objects.size() + more);
      object_type_of_.reserve(object_type_of_.size() + more);
      object_ids_.reserve(object_ids_.size() + more);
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
      error(s.items[0].loc, unknown_section("problem", head, problem_sections()));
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
    const SExpr& condition = goal->items[1];
    if (condition.is_list && condition.items.size() == 1 && condition.has_head("and"))
      error(condition.loc, empty_goal_message());
    for (const Diagnostic& d : contradictory_goal_literals(domain_)) error(d.loc, d.message);
  }
}

Atom Reader::ground_atom(const LiteralTemplate& l) {
  Atom atom;
  atom.predicate = l.predicate;
  atom.loc = l.loc;
  atom.negated = l.negated;
  atom.args.reserve(l.args.size());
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
    // As Fast Downward reads it: every action costs 1, so the plan minimises the steps.
    warning(s.items[2].loc,
            "the domain has no action costs ((total-cost) is not among its :functions): the metric is the plan "
            "length");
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
    error(e.items[2].loc, "a function's value in :init is " + amount_rule(e.items[2]) + ", found " + shown(e.items[2]));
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
  std::size_t lists = 0;
  for (const SExpr& e : s.items) lists += e.is_list ? 1 : 0;
  InitAtoms& read = init_read_;
  read.start.reserve(lists);
  InitIndex seen(read);
  for (std::size_t i = 1; i < s.items.size(); ++i) {
    const SExpr& e = s.items[i];
    if (!e.is_list || e.items.empty() || e.head().empty()) {
      // Only counted once the list is full: no message built for each of millions of bad entries.
      error(e.loc, reporting() ? "expected a ground atom such as (on a b) in :init, found " + shown(e) : "");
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
    read.start.push_back(static_cast<std::uint32_t>(read.flat.size()));
    read.flat.push_back(lit->predicate);
    read.flat.push_back(lit->negated ? 1 : 0);
    for (const Term& t : lit->args) read.flat.push_back(t.index);
    if (!seen.insert(static_cast<std::uint32_t>(read.start.size() - 1))) {
      std::string atom = "(";  // as written, so that a long :init shows which one
      for (std::size_t k = 0; k < e.items.size(); ++k)
        atom += (k ? " " : "") + (e.items[k].is_list ? std::string("(...)") : e.items[k].atom.str());
      warning(lit->loc, shown_name(atom + ")") + " is listed twice in :init");
      read.flat.resize(read.start.back());
      read.start.pop_back();
      continue;
    }
    read.loc.push_back(lit->loc);
  }
}

void Reader::build_init() {
  InitAtoms read = std::move(init_read_);
  init_read_ = InitAtoms{};
  const std::size_t n = read.start.size();
  domain_.init.reserve(domain_.init.size() + n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t length = i + 1 < n ? read.start[i + 1] - read.start[i] : read.flat.size();
    Atom atom;
    atom.predicate = read.flat[0];
    atom.negated = read.flat[1] != 0;
    atom.args.assign(read.flat.begin() + 2, read.flat.begin() + static_cast<std::ptrdiff_t>(length));
    atom.loc = read.loc.front();
    read.flat.erase(read.flat.begin(), read.flat.begin() + static_cast<std::ptrdiff_t>(length));
    read.loc.pop_front();
    domain_.init.push_back(std::move(atom));
  }
}

}  // namespace btforge::model::pddl_reader
