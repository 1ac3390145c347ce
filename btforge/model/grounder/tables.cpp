// The tables of the Grounded (btforge/model/grounder/grounder.hpp), once the actions are known: the
// literal table materialized from radix ids (so pruning can keep only the reached literals) with
// its names, condition vocabulary and complements, and the actions renumbered to LiteralIds;
// then ground action names and the action vocabulary, achievers, deleters, init and goal, and
// the warnings for an action that has no grounding or can never apply. The leaf and port names
// both use (and conditional.cpp's messages) are at the end. materialize() and finish() are called
// by run(), in that order.
#include "btforge/model/grounder/grounder.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <unordered_set>

#include "btforge/bt/genome.hpp"
#include "btforge/bt/vocabulary.hpp"
#include "btforge/model/goal_checks.hpp"

namespace btforge::model::grounder {

// ----- the literal table -------------------------------------------------------------------------

// The literal table: every radix id, or when pruning (GroundLimits::keep_all_literals_up_to)
// the literals exploration reached, those init and the goal name, and the negations of all of
// them (an atom and its negation are both literals or neither). Ids keep the radix order.
void Grounder::materialize() {
  const bool prune = reachable_ && rid_count_ > limits_.keep_all_literals_up_to;
  bt::IdVector<char, LiteralId> keep(rid_count_, prune ? 0 : 1);
  if (prune) {
    for (LiteralId rid : queue_) keep[rid] = 1;
    for (const auto* list : {&d_.init, &d_.goal})
      for (const Atom& atom : *list)
        if (const LiteralId rid = g_.find_literal(atom); rid >= 0) keep[rid] = 1;
    for (std::size_t rid = 0; rid < rid_count_; ++rid)
      if (keep[rid])
        if (const LiteralId c = rid_complement(static_cast<LiteralId>(rid)); c >= 0) keep[c] = 1;
    g_.radix_to_id.assign(rid_count_, -1);
  }
  const auto kept = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 1));
  g_.vocabulary.reserve(kept, g_.actions.size());
  g_.literals.reserve(kept);
  g_.literal_names.reserve(kept);
  std::vector<ObjectId> args;
  std::vector<std::vector<std::string>> ports(d_.predicates.size());
  for (std::size_t p = 0; p < d_.predicates.size(); ++p) ports[p] = predicate_ports(d_, d_.predicates[p]);
  const std::size_t np = d_.predicates.size();
  std::vector<LiteralId> rid_of_id;
  for (std::size_t rid = 0; rid < rid_count_; ++rid) {
    if (!keep[rid]) continue;
    const std::size_t block = rid_block(static_cast<LiteralId>(rid));
    const std::size_t p = block % np;
    decode(static_cast<LiteralId>(rid), block, args);
    Atom atom;
    atom.predicate = static_cast<PredicateId>(p);
    atom.negated = block >= np;
    atom.args = args;
    std::vector<std::string> arg_names(args.size());
    for (std::size_t i = 0; i < args.size(); ++i) arg_names[i] = d_.object(args[i]).name;
    // A PDDL predicate named like a genome control word (`p`, `s`, `f`, `sm`, `fm`, `pN`) would
    // read back as a control node: its conditions are NAME.0(...), a name no action leaf takes
    // (those are numbered from NAME.1) and no PDDL name can be.
    const std::string& pname = d_.predicates[p].name;
    const std::string positive = bt::is_reserved_genome_word(pname) ? pname + ".0" : pname;
    const std::string head = atom.negated ? bt::negated_leaf_name(positive) : positive;
    std::string name = leaf_name(head, arg_names);
    if (!g_.radix_to_id.empty()) g_.radix_to_id[rid] = static_cast<LiteralId>(g_.literals.size());
    rid_of_id.push_back(static_cast<LiteralId>(rid));
    g_.vocabulary.add_condition(bt::LeafInfo{name, head, std::move(arg_names), ports[p]});
    g_.literal_names.push_back(std::move(name));
    g_.literals.push_back(std::move(atom));
  }
  auto id_of = [&](LiteralId rid) { return g_.radix_to_id.empty() ? rid : g_.radix_to_id[bt::to_index(rid)]; };
  g_.complement.assign(g_.literals.size(), -1);
  for (std::size_t id = 0; id < rid_of_id.size(); ++id)
    if (const LiteralId c = rid_complement(rid_of_id[id]); c >= 0) g_.complement[id] = id_of(c);
  // Actions speak radix ids until now; a deleted atom that is no literal never holds.
  const auto renumber = [&](std::vector<LiteralId>& list) {
    std::vector<LiteralId> out;
    out.reserve(list.size());
    for (LiteralId rid : list)
      if (const LiteralId id = id_of(rid); id >= 0) out.push_back(id);
    list = std::move(out);
  };
  for (GroundAction& a : g_.actions) {
    for (auto* list : {&a.pre, &a.add, &a.del}) renumber(*list);
    // A condition on an atom not kept: the atom never holds, so its negation always does and
    // the atom itself never (the effect never fires).
    std::vector<GroundEffect> kept_effects;
    for (GroundEffect& e : a.conditional) {
      bool fires = true;
      for (LiteralId rid : e.condition)
        if (id_of(rid) < 0 && rid_block(rid) < d_.predicates.size()) fires = false;
      if (!fires) continue;
      for (auto* list : {&e.condition, &e.add, &e.del}) renumber(*list);
      kept_effects.push_back(std::move(e));
    }
    a.conditional = std::move(kept_effects);
  }
  for (const auto& [ai, args] : cost_left_out_) {
    const auto [term, grounding] = cost_names(ai, args);
    for (const auto& c : compiled_[ai].add)
      if (const LiteralId rid = literal_of(c, args); rid >= 0)
        if (const LiteralId id = id_of(rid); id >= 0) g_.cost_left_out.push_back({id, grounding, term});
  }
}

std::pair<std::string, std::string> Grounder::cost_names(std::size_t ai, const std::vector<ObjectId>& args) const {
  const ActionTemplate& a = d_.action(static_cast<int>(ai));
  std::string term = "(" + d_.function(a.cost.function).name;
  for (const Term& t : a.cost.args) term += " " + d_.object(value(t, args)).name;
  term += ")";
  std::string grounding = a.name + "(";
  for (std::size_t i = 0; i < args.size(); ++i) grounding += (i ? "," : "") + d_.object(args[i]).name;
  grounding += ")";
  return {term, grounding};
}

// ----- actions, achievers, init, goal and warnings -----------------------------------------------

void Grounder::finish() {
  const std::size_t nl = g_.literals.size();
  g_.achievers.assign(nl, {});
  g_.deleters.assign(nl, {});
  bt::IdVector<std::size_t> per_template(d_.actions.size(), 0);  // by template index
  std::unordered_set<std::string> taken;
  taken.reserve(g_.actions.size());
  std::unordered_set<std::string> numbered_names;
  for (const auto& p : d_.predicates) numbered_names.insert(p.name);
  for (const ActionTemplate& t : d_.actions)
    if (bt::is_reserved_genome_word(t.name)) numbered_names.insert(t.name);
  for (std::size_t a = 0; a < g_.actions.size(); ++a) {
    GroundAction& ga = g_.actions[a];
    const ActionTemplate& t = d_.action(ga.template_index);
    ++per_template[ga.template_index];
    std::vector<std::string> arg_names(ga.args.size());
    for (std::size_t i = 0; i < ga.args.size(); ++i) arg_names[i] = d_.object(ga.args[i]).name;
    // The variants of one action (its disjuncts, its conditional effects' cases: docs/
    // ARCHITECTURE.md, "ADL") print alike in plans, but a tree names each leaf, so the second
    // and later get the head NAME.2, NAME.3, ... and every tree reads back to its own actions.
    // An action named like a predicate (floortile's `up`) or a genome control word
    // (rubiks-cube's `f`) would give leaves no reader tells apart from the condition or the
    // control node: its leaves are NAME.1, NAME.2, ... from the first.
    std::string head = numbered_names.count(t.name) ? t.name + ".1" : t.name;
    ga.name = leaf_name(head, arg_names);
    for (int k = 2; !taken.insert(ga.name).second; ++k) {
      head = t.name + "." + std::to_string(k);
      ga.name = leaf_name(head, arg_names);
    }
    g_.vocabulary.add_action(bt::LeafInfo{ga.name, head, std::move(arg_names), action_ports(t)});
    for (LiteralId l : ga.add) g_.achievers[bt::to_index(l)].push_back(static_cast<ActionId>(a));
    for (LiteralId l : ga.del) g_.deleters[bt::to_index(l)].push_back(static_cast<ActionId>(a));
    // An action that may add (delete) a literal under a condition is among its achievers
    // (deleters), once.
    const auto file = [&](std::vector<ActionId>& to) {
      if (to.empty() || to.back() != static_cast<ActionId>(a)) to.push_back(static_cast<ActionId>(a));
    };
    for (const GroundEffect& e : ga.conditional) {
      for (LiteralId l : e.add) file(g_.achievers[bt::to_index(l)]);
      for (LiteralId l : e.del) file(g_.deleters[bt::to_index(l)]);
    }
  }
  bt::IdVector<char, LiteralId> in_init(nl, 0);
  for (const Atom& atom : d_.init) {
    const LiteralId l = g_.find_literal(atom);
    if (l >= 0 && !in_init[l]) {
      in_init[l] = 1;
      g_.init.push_back(l);
    }
  }
  for (std::size_t l = 0; l < nl; ++l)
    if (g_.literals[l].negated && !in_init[g_.complement[l]]) g_.init.push_back(static_cast<LiteralId>(l));
  for (const Atom& atom : d_.goal) {
    const LiteralId l = g_.find_literal(atom);
    if (l >= 0 && std::find(g_.goal.begin(), g_.goal.end(), l) == g_.goal.end()) g_.goal.push_back(l);
  }
  const std::vector<char> applicable = relaxed_applicable();
  bt::IdVector<char> any_applicable(d_.actions.size(), 0);  // by template index
  for (std::size_t a = 0; a < g_.actions.size(); ++a)
    if (applicable[a]) any_applicable[g_.actions[a].template_index] = 1;
  // One warning per action name: the variants of a disjunctive precondition share it, and one
  // that never applies is no news while another does.
  std::unordered_set<std::string> named;
  for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
    if (any_applicable[ai]) named.insert(d_.actions[ai].name);
  }
  std::unordered_set<std::string> warned;
  // The variants of one action share its cost term: the same grounding is named once.
  std::unordered_set<std::string> cost_warnings;
  for (const auto& [ai, args] : undefined_cost_) {
    const ActionTemplate& a = d_.action(static_cast<int>(ai));
    const auto [term, grounding] = cost_names(ai, args);
    if (!any_applicable[ai]) warned.insert(a.name);  // not "can never apply": this is why
    std::string message = "the cost " + term + " of " + grounding +
                          " is undefined (:init gives it no value): " + grounding +
                          " is left out, as is every grounding of '" + a.name + "' whose cost is undefined";
    if (!cost_warnings.insert(message).second) continue;
    result_.diagnostics.push_back(
        Diagnostic{Severity::Warning, a.cost.loc.line > 0 ? a.cost.loc : a.loc, std::move(message)});
  }
  for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
    // An auxiliary action is the goal's compilation, not the user's: the goal atom it adds is
    // reported as the goal (cli/planning.cpp), not this action by its compiled name.
    if (d_.actions[ai].axiom || d_.actions[ai].auxiliary || any_applicable[ai] || named.count(d_.actions[ai].name) ||
        !warned.insert(d_.actions[ai].name).second)
      continue;
    const ActionTemplate& a = d_.actions[ai];
    const auto false_constraint = std::find_if(a.constraints.begin(), a.constraints.end(), [](const TermConstraint& c) {
      const std::optional<bool> v = decided_constraint(c);
      return v && !*v;
    });
    if (false_constraint != a.constraints.end()) {
      result_.diagnostics.push_back(Diagnostic{Severity::Warning, false_constraint->loc,
                                               "action '" + a.name + "' can never apply: its precondition " +
                                                   constraint_text(d_, *false_constraint, a.param_names) +
                                                   " is false"});
      continue;
    }
    if (per_template[ai] == 0 && !has_binding(ai)) {
      result_.diagnostics.push_back(Diagnostic{Severity::Warning, a.loc,
                                               "action '" + a.name + "' has no grounding: its parameters cannot bind " +
                                                   (a.distinct_params ? "distinct " : "") + "objects of their types" +
                                                   (a.constraints.empty() ? "" : " that meet its (in)equalities")});
      continue;
    }
    result_.diagnostics.push_back(
        Diagnostic{Severity::Warning, a.loc,
                   "action '" + a.name + "' can never apply: no grounding's preconditions are reachable from init"});
  }
}

// Delete relaxation over the ground actions from init: which can ever apply.
std::vector<char> Grounder::relaxed_applicable() const {
  const std::size_t nl = g_.literals.size(), na = g_.actions.size();
  bt::IdVector<char, LiteralId> reached(nl, 0);
  std::vector<char> applicable(na, 0);
  bt::IdVector<std::vector<ActionId>, LiteralId> consumers(nl);
  bt::IdVector<std::size_t, ActionId> missing(na, 0);
  std::vector<LiteralId> queue;
  for (std::size_t a = 0; a < na; ++a) {
    missing[a] = g_.actions[a].pre.size();
    for (LiteralId l : g_.actions[a].pre) consumers[l].push_back(static_cast<ActionId>(a));
  }
  auto reach_literal = [&](LiteralId l) {
    if (!reached[l]) {
      reached[l] = 1;
      queue.push_back(l);
    }
  };
  auto reach_action = [&](std::size_t a) {
    applicable[a] = 1;
    for (LiteralId l : g_.actions[a].add) reach_literal(l);
    for (const GroundEffect& e : g_.actions[a].conditional)  // conditions not checked: an over-approximation
      for (LiteralId l : e.add) reach_literal(l);
  };
  // The rules of derived predicates (axioms.cpp) reach their heads; their negations hold at first.
  bt::IdVector<std::vector<std::size_t>, LiteralId> rules_of(nl);
  std::vector<std::size_t> rule_missing(g_.axioms.size());
  for (std::size_t x = 0; x < g_.axioms.size(); ++x) {
    rule_missing[x] = g_.axioms[x].body.size();
    for (LiteralId l : g_.axioms[x].body) rules_of[l].push_back(x);
  }
  for (LiteralId l : g_.init) reach_literal(l);
  for (std::size_t a = 0; a < na; ++a)
    if (missing[a] == 0) reach_action(a);
  for (std::size_t x = 0; x < g_.axioms.size(); ++x)
    if (rule_missing[x] == 0) reach_literal(g_.axioms[x].head);
  while (!queue.empty()) {
    const LiteralId l = queue.back();
    queue.pop_back();
    for (ActionId a : consumers[l])
      if (--missing[a] == 0) reach_action(bt::to_index(a));
    for (std::size_t x : rules_of[l])
      if (--rule_missing[x] == 0) reach_literal(g_.axioms[x].head);
  }
  return applicable;
}

// ----- leaf and port names -----------------------------------------------------------------------

namespace {

// BehaviorTree.CPP rejects port names that are empty, do not start with a letter, or are
// "name"/"ID" (its own attributes).
bool usable_port_name(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return s != "name" && s != "ID";
}

}  // namespace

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

// Ports of a predicate leaf: its parameters' names as declared (PDDL's `(on ?x ?y - block)`
// gives x, y, as an action's ports are its parameters), else the slot types' names when they are
// distinct (`<On block="a" support="b"/>` reads better than arg1/arg2), else arg1..argN; a list
// is taken only when every name is usable and distinct.
std::vector<std::string> predicate_ports(const Domain& d, const Predicate& p) {
  const auto usable = [](const std::vector<std::string>& names) {
    if (!std::all_of(names.begin(), names.end(), usable_port_name)) return false;
    for (std::size_t i = 0; i < names.size(); ++i)
      for (std::size_t j = i + 1; j < names.size(); ++j)
        if (names[i] == names[j]) return false;
    return true;
  };
  if (p.param_names.size() == p.params.size() && usable(p.param_names)) return p.param_names;
  std::vector<std::string> names;
  for (TypeId t : p.params) names.push_back(d.type(t).name);
  if (!usable(names))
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

}  // namespace btforge::model::grounder
