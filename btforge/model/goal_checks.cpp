#include "btforge/model/goal_checks.hpp"

#include <map>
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

std::string empty_goal_message() {
  return "the goal is empty: list at least one literal (a goal that holds already is planned as its conditions)";
}

}  // namespace btforge::model
