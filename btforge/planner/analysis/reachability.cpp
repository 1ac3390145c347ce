#include "btforge/planner/analysis/reachability.hpp"

#include <algorithm>
#include <set>

#include "btforge/model/goal_checks.hpp"

namespace btforge::planner {

Reachability::Reachability(const model::Grounded& g, const model::State& from, const std::vector<char>& allowed)
    : grounded_(&g) {
  const std::size_t nl = g.literal_count(), na = g.action_count();
  // Derived predicates: the ground rules fire like actions after them (ids na and up, in the
  // same layer: a rule takes no step), and a negated derived literal is reached at once.
  const std::size_t nt = na + g.axioms.size();
  const auto pre_of = [&](std::size_t a) -> const std::vector<model::LiteralId>& {
    return a < na ? g.actions[a].pre : g.axioms[a - na].body;
  };
  level_.assign(nl, -1);
  action_level_.assign(na, -1);
  std::vector<std::uint32_t> missing(nt, 0);
  // A left-out action misses one more precondition than it has, so it never fires.
  for (std::size_t a = 0; a < nt; ++a)
    missing[a] = static_cast<std::uint32_t>(pre_of(a).size()) + (a >= na || allowed.empty() || allowed[a] ? 0 : 1);
  // Consumers of each literal (actions that need it), built once.
  std::vector<std::uint32_t> offsets(nl + 1, 0);
  for (std::size_t a = 0; a < nt; ++a)
    for (model::LiteralId p : pre_of(a)) ++offsets[bt::to_index(p) + 1];
  for (std::size_t l = 0; l < nl; ++l) offsets[l + 1] += offsets[l];
  std::vector<model::ActionId> consumers(offsets[nl]);
  {
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t a = 0; a < nt; ++a)
      for (model::LiteralId p : pre_of(a)) consumers[fill[bt::to_index(p)]++] = static_cast<model::ActionId>(a);
  }
  // Layer by layer, so levels are h_max values.
  std::vector<model::LiteralId> layer, next;
  for (std::size_t l = 0; l < nl; ++l)
    if (from.test(l) || (g.literals[l].negated && g.domain->predicate(g.literals[l].predicate).derived)) {
      level_[l] = 0;
      layer.push_back(static_cast<model::LiteralId>(l));
    }
  std::vector<model::ActionId> fired;
  for (std::size_t a = 0; a < nt; ++a)
    if (missing[a] == 0) fired.push_back(static_cast<model::ActionId>(a));
  std::int32_t depth = 0;
  while (!layer.empty() || !fired.empty()) {
    for (model::LiteralId l : layer)
      for (std::uint32_t k = offsets[bt::to_index(l)]; k < offsets[bt::to_index(l) + 1]; ++k)
        if (--missing[bt::to_index(consumers[k])] == 0) fired.push_back(consumers[k]);
    next.clear();
    for (std::size_t i = 0; i < fired.size(); ++i) {
      const std::size_t a = bt::to_index(fired[i]);
      if (a >= na) {
        // A rule's head holds in the layer its body does; its consumers may fire there too.
        const model::LiteralId e = g.axioms[a - na].head;
        if (level_[e] >= 0) continue;
        level_[e] = depth;
        for (std::uint32_t k = offsets[bt::to_index(e)]; k < offsets[bt::to_index(e) + 1]; ++k)
          if (--missing[bt::to_index(consumers[k])] == 0) fired.push_back(consumers[k]);
        continue;
      }
      action_level_[a] = depth;
      const auto reach = [&](const std::vector<model::LiteralId>& add) {
        for (model::LiteralId e : add)
          if (level_[e] < 0) {
            level_[e] = depth + 1;
            next.push_back(e);
          }
      };
      reach(g.actions[a].add);
      // Conditional effects with the action, conditions unchecked: reached early, never late.
      for (const model::GroundEffect& ce : g.actions[a].conditional) reach(ce.add);
    }
    fired.clear();
    layer.swap(next);
    ++depth;
  }
}

std::string Reachability::explain_goal(model::LiteralId l) const {
  if (grounded_ == nullptr || l < 0 || reachable(l)) return {};
  const model::Grounded& g = *grounded_;
  if (!g.domain || !model::is_compiled_goal_predicate(*g.domain, g.literal(l).predicate)) return {};
  // The goal's derived atom has one rule per disjunct (btforge/model/pddl_reader/formulas.cpp).
  // Without a rule left the reader said why at the goal already.
  const auto rule_of_goal = [&](const model::GroundAxiom& ax) { return ax.head == l; };
  if (std::none_of(g.axioms.begin(), g.axioms.end(), rule_of_goal))
    return "every disjunct of it is false whatever the state";
  std::string why;
  std::set<std::string> seen;
  for (const model::GroundAxiom& ax : g.axioms) {
    if (!rule_of_goal(ax)) continue;
    std::string needs;
    for (model::LiteralId p : ax.body)
      if (!reachable(p)) needs += (needs.empty() ? "" : ", ") + g.literal_name(p);
    if (needs.empty() || !seen.insert(needs).second) continue;
    if (seen.size() > 3) {
      why += "; ...";
      break;
    }
    why += std::string(why.empty() ? "" : "; ") + "a disjunct needs " + needs;
  }
  return "none of its disjuncts can be reached from init" + (why.empty() ? std::string() : " (" + why + ")");
}

std::string Reachability::explain(model::LiteralId l) const {
  if (grounded_ == nullptr || reachable(l)) return {};
  if (std::string goal = explain_goal(l); !goal.empty()) return goal;
  const model::Grounded& g = *grounded_;
  const auto& first = g.achievers_of(l);
  if (first.empty()) return g.why_no_achiever(l);
  std::string out =
      first.size() == 1 ? "" : "none of its " + std::to_string(first.size()) + " achievers can ever apply: ";
  std::vector<model::LiteralId> seen{l};
  model::LiteralId cur = l;
  // Follows the first achiever's first unreachable precondition a few steps down.
  for (int step = 0; step < 4; ++step) {
    const auto& ach = g.achievers_of(cur);
    if (ach.empty()) return out + ", which no action adds";
    const model::ActionId a = ach.front();
    model::LiteralId missing = -1;
    for (model::LiteralId p : g.action(a).pre)
      if (!reachable(p)) {
        missing = p;
        break;
      }
    if (missing < 0) return out;  // cannot happen for an unreachable literal
    if (step > 0) out += ach.size() == 1 ? ", whose only achiever " : ", whose achiever ";
    out += g.action_text(a) + " needs " + g.literal_name(missing);
    if (std::find(seen.begin(), seen.end(), missing) != seen.end()) return out + " (a cycle)";
    seen.push_back(missing);
    cur = missing;
  }
  return out + ", ...";
}

}  // namespace btforge::planner
