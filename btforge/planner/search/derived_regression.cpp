// The regression of a plan over a task with derived predicates (btforge/planner/search/
// plan_tree.hpp; docs/ARCHITECTURE.md, "Derived predicates"). No action adds a derived literal,
// so plain regression would carry it back to init, where it may not hold. Instead, along the
// plan's own states, a derived literal that step i makes true is replaced by what makes it
// true in s_{i+1}: for an atom, the body of a rule that fires there, its derived literals
// expanded the same way in the order the fixpoint reached them; for a negated atom, one false
// body literal of every rule for it, as its complement. What regression then gives holds in
// s_i; from_plan (btforge/planner/solve.cpp) ticks the tree to check it reaches the goal.
#include <algorithm>

#include "btforge/model/axioms.hpp"
#include "btforge/model/state.hpp"
#include "btforge/planner/search/plan_tree.hpp"

namespace btforge::planner {

namespace {

// When each derived atom became true in the least fixpoint of `s` (naive rounds, stratum by
// stratum): a rule supports an atom only through atoms reached before it.
bt::IdVector<std::int32_t, model::LiteralId> derivation_rank(const model::Grounded& g, const model::State& s) {
  bt::IdVector<std::int32_t, model::LiteralId> rank(g.literal_count(), -1);
  const model::AxiomTables& t = g.axiom_tables;
  std::int32_t round = 0;
  for (std::size_t k = 0; k + 1 < t.stratum_begin.size(); ++k) {
    for (bool more = true; more;) {
      more = false;
      ++round;
      for (std::uint32_t a = t.stratum_begin[k]; a < t.stratum_begin[k + 1]; ++a) {
        const model::GroundAxiom& ax = g.axioms[a];
        if (rank[ax.head] >= 0) continue;
        bool fires = true;
        const auto inner = static_cast<std::size_t>(t.inner_count[a]);
        for (std::size_t i = 0; i < inner && fires; ++i) {
          const std::int32_t r = rank[ax.body[i]];
          fires = r >= 0 && r < round;
        }
        for (std::size_t i = inner; i < ax.body.size() && fires; ++i) fires = s.test(bt::to_index(ax.body[i]));
        if (fires) {
          rank[ax.head] = round;
          more = true;
        }
      }
    }
  }
  return rank;
}

class Expander {
 public:
  Expander(const model::Grounded& g) : g_(g), rules_(g.literal_count()) {
    for (std::size_t a = 0; a < g.axioms.size(); ++a) rules_[g.axioms[a].head].push_back(static_cast<std::int32_t>(a));
  }

  // `cur` (true in `after`) with every derived literal false in `before` replaced as above.
  std::vector<model::LiteralId> expand(const std::vector<model::LiteralId>& cur, const model::State& before,
                                       const model::State& after) {
    const model::AxiomTables& t = g_.axiom_tables;
    std::vector<model::LiteralId> out, todo(cur.rbegin(), cur.rend());
    bt::IdVector<std::int32_t, model::LiteralId> rank;
    bt::IdVector<char, model::LiteralId> seen(g_.literal_count(), 0);
    while (!todo.empty()) {
      const model::LiteralId l = todo.back();
      todo.pop_back();
      if (seen[l]) continue;
      seen[l] = 1;
      const model::Atom& atom = g_.literal(l);
      const bool derived = g_.domain->predicate(atom.predicate).derived;
      if (!derived || before.test(bt::to_index(l)) || !after.test(bt::to_index(l))) {
        out.push_back(l);
        continue;
      }
      if (!atom.negated) {
        if (rank.empty()) rank = derivation_rank(g_, after);
        const std::int32_t mine = rank[l];
        for (std::int32_t a : rules_[l]) {
          const model::GroundAxiom& ax = g_.axioms[bt::to_index(a)];
          bool supports = true;
          const auto inner = static_cast<std::size_t>(t.inner_count[bt::to_index(a)]);
          for (std::size_t i = 0; i < inner && supports; ++i) {
            const std::int32_t r = rank[ax.body[i]];
            supports = r >= 0 && r < mine;
          }
          for (std::size_t i = 0; i < ax.body.size() && supports; ++i) supports = after.test(bt::to_index(ax.body[i]));
          if (!supports) continue;
          todo.insert(todo.end(), ax.body.rbegin(), ax.body.rend());
          break;
        }
        continue;
      }
      // !d: every rule for d stays blocked by one of its literals that is false in `after`,
      // through that literal's complement (itself expanded when it is derived).
      const model::LiteralId d = g_.complement_of(l);
      if (d < 0) continue;  // d was never grounded: !d always holds
      for (std::int32_t a : rules_[d]) {
        const model::GroundAxiom& ax = g_.axioms[bt::to_index(a)];
        model::LiteralId block = -1;
        for (model::LiteralId b : ax.body)
          if (!after.test(bt::to_index(b)) && g_.complement_of(b) >= 0) {
            block = g_.complement_of(b);
            break;
          }
        if (block >= 0) todo.push_back(block);
      }
    }
    return out;
  }

 private:
  const model::Grounded& g_;
  bt::IdVector<std::vector<std::int32_t>, model::LiteralId> rules_;  // derived atom -> the rules that derive it
};

}  // namespace

std::vector<std::vector<model::LiteralId>> regress_plan_derived(const model::Grounded& g, const model::State& init,
                                                                const std::vector<model::LiteralId>& goal,
                                                                const std::vector<model::ActionId>& plan) {
  std::vector<model::State> states(1, init);
  for (model::ActionId a : plan) {
    states.push_back(states.back());
    model::apply(g, a, states.back());
  }
  Expander expander(g);
  return regress_plan_with(
      g, goal, plan,
      [&](std::size_t i, const std::vector<model::LiteralId>& r) {
        return expander.expand(r, states[i], states[i + 1]);
      },
      &states);
}

}  // namespace btforge::planner
