#include "btforge/model/goal_checks.hpp"

#include "btforge/model/names.hpp"

#include <map>
#include <string>
#include <utility>

namespace btforge::model {

namespace {

std::string atom_name(const Domain& d, const Atom& atom) {
  std::string out = d.predicate(atom.predicate).name;
  if (atom.args.empty()) return out;
  out += '(';
  for (std::size_t i = 0; i < atom.args.size(); ++i) out += (i ? "," : "") + d.object(atom.args[i]).name;
  return out + ')';
}

std::string place(const SourceLoc& l) {
  return l.line > 0 ? " at " + std::to_string(l.line) + ":" + std::to_string(l.column) : "";
}

}  // namespace

std::vector<Diagnostic> contradictory_goal_literals(const Domain& domain) {
  return contradictory_goal_literals(domain, domain.goal);
}

std::vector<Diagnostic> contradictory_goal_literals(const Domain& domain, const std::vector<Atom>& literals) {
  std::vector<Diagnostic> out;
  std::map<std::pair<PredicateId, std::vector<ObjectId>>, const Atom*> seen[2];  // [negated]
  for (const Atom& atom : literals) {
    const auto key = std::make_pair(atom.predicate, atom.args);
    seen[atom.negated ? 1 : 0].emplace(key, &atom);
    const auto other = seen[atom.negated ? 0 : 1].find(key);
    if (other == seen[atom.negated ? 0 : 1].end()) continue;
    const std::string name = atom_name(domain, atom);
    out.push_back({Severity::Error, atom.loc,
                   "the goal asks for " + std::string(atom.negated ? "not " : "") + name + " and for " +
                       (atom.negated ? "" : "not ") + name + place(other->second->loc) + ": no state satisfies both"});
  }
  return out;
}

std::optional<bool> decided_constraint(const TermConstraint& c) {
  const bool same = c.left.is_param == c.right.is_param && c.left.index == c.right.index;
  if (same) return c.equal;
  if (c.left.is_param || c.right.is_param) return std::nullopt;
  return same == c.equal;
}

std::string constraint_text(const Domain& domain, const TermConstraint& c, const std::vector<std::string>& params) {
  // A PDDL task has its problem file; each format's own spelling.
  const bool pddl = !domain.problem_file.empty();
  const auto term = [&](const Term& t) {
    if (!t.is_param) return domain.object(t.index).name;
    const auto i = bt::to_index(t.index);
    return (pddl ? "?" : "") + (i < params.size() ? params[i] : std::string());
  };
  if (pddl) {
    const std::string eq = "(= " + term(c.left) + " " + term(c.right) + ")";
    return c.equal ? eq : "(not " + eq + ")";
  }
  return term(c.left) + (c.equal ? " == " : " != ") + term(c.right);
}

void hold_empty_goal(Domain& domain, const SourceLoc& loc, const std::function<bool(const std::string&)>& taken) {
  if (!domain.goal.empty()) return;
  const auto pid = static_cast<PredicateId>(domain.predicates.size());
  domain.predicates.push_back(Predicate{fresh_goal_name(taken), {}, loc});
  Atom atom;
  atom.predicate = pid;
  atom.loc = loc;
  domain.init.push_back(atom);
  domain.goal.push_back(std::move(atom));
}

bool is_compiled_goal_predicate(const Domain& domain, PredicateId p) {
  if (p < 0 || bt::to_index(p) + 1 != domain.predicates.size()) return false;
  const Predicate& pred = domain.predicate(p);
  if (!pred.params.empty() || pred.name.rfind("goal-reached", 0) != 0) return false;
  for (const ActionTemplate& a : domain.actions)
    if (!a.auxiliary)
      for (const LiteralTemplate& l : a.add)
        if (l.predicate == p) return false;
  return true;
}

std::vector<Diagnostic> idle_effect_warnings(const Domain& domain, const std::string& action,
                                             const std::vector<std::string>& vars,
                                             const std::vector<LiteralTemplate>& add,
                                             const std::vector<LiteralTemplate>& del, const SourceLoc& loc) {
  std::vector<Diagnostic> out;
  if (add.empty() && del.empty()) {
    out.push_back(
        {Severity::Warning, loc, "a conditional effect of action '" + action + "' has no add or del: it does nothing"});
    return out;
  }
  const auto text = [&](const LiteralTemplate& l) {
    std::string t = domain.predicate(l.predicate).name;
    for (std::size_t i = 0; i < l.args.size(); ++i)
      t += std::string(i ? ", " : "(") +
           (l.args[i].is_param ? vars[bt::to_index(l.args[i].index)] : domain.object(l.args[i].index).name);
    return t + (l.args.empty() ? "" : ")");
  };
  for (const LiteralTemplate& d : del)
    for (const LiteralTemplate& a : add) {
      bool same = a.predicate == d.predicate && a.args.size() == d.args.size();
      for (std::size_t i = 0; same && i < a.args.size(); ++i)
        same = a.args[i].is_param == d.args[i].is_param && a.args[i].index == d.args[i].index;
      if (!same) continue;
      out.push_back({Severity::Warning, d.loc,
                     "a conditional effect of action '" + action + "' adds and deletes " + text(d) +
                         ": the add wins, so the delete does nothing (also at " + std::to_string(a.loc.line) + ":" +
                         std::to_string(a.loc.column) + ")"});
      break;
    }
  return out;
}

std::string empty_goal_message() {
  return "the goal is empty: list at least one literal (a goal that holds already is planned as its conditions)";
}

}  // namespace btforge::model
