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
std::vector<std::int32_t> derivation_rank(const model::Grounded& g, const model::State& s) {
  std::vector<std::int32_t> rank(g.literal_count(), -1);
  const model::AxiomTables& t = g.axiom_tables;
  std::int32_t round = 0;
  for (std::size_t k = 0; k + 1 < t.stratum_begin.size(); ++k) {
    for (bool more = true; more;) {
      more = false;
      ++round;
      for (std::uint32_t a = t.stratum_begin[k]; a < t.stratum_begin[k + 1]; ++a) {
        const model::GroundAxiom& ax = g.axioms[a];
        if (rank[static_cast<std::size_t>(ax.head)] >= 0) continue;
        bool fires = true;
        for (std::int32_t i = 0; i < t.inner_count[a] && fires; ++i) {
          const std::int32_t r = rank[static_cast<std::size_t>(ax.body[static_cast<std::size_t>(i)])];
          fires = r >= 0 && r < round;
        }
        for (std::size_t i = static_cast<std::size_t>(t.inner_count[a]); i < ax.body.size() && fires; ++i)
          fires = s.test(static_cast<std::size_t>(ax.body[i]));
        if (fires) {
          rank[static_cast<std::size_t>(ax.head)] = round;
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
    for (std::size_t a = 0; a < g.axioms.size(); ++a)
      rules_[static_cast<std::size_t>(g.axioms[a].head)].push_back(static_cast<std::int32_t>(a));
  }

  // `cur` (true in `after`) with every derived literal false in `before` replaced as above.
  std::vector<model::LiteralId> expand(const std::vector<model::LiteralId>& cur, const model::State& before,
                                       const model::State& after) {
    const model::AxiomTables& t = g_.axiom_tables;
    std::vector<model::LiteralId> out, todo(cur.rbegin(), cur.rend());
    std::vector<std::int32_t> rank;
    std::vector<char> seen(g_.literal_count(), 0);
    while (!todo.empty()) {
      const model::LiteralId l = todo.back();
      todo.pop_back();
      if (seen[static_cast<std::size_t>(l)]) continue;
      seen[static_cast<std::size_t>(l)] = 1;
      const model::Atom& atom = g_.literals[static_cast<std::size_t>(l)];
      const bool derived = g_.domain->predicates[static_cast<std::size_t>(atom.predicate)].derived;
      if (!derived || before.test(static_cast<std::size_t>(l)) || !after.test(static_cast<std::size_t>(l))) {
        out.push_back(l);
        continue;
      }
      if (!atom.negated) {
        if (rank.empty()) rank = derivation_rank(g_, after);
        const std::int32_t mine = rank[static_cast<std::size_t>(l)];
        for (std::int32_t a : rules_[static_cast<std::size_t>(l)]) {
          const model::GroundAxiom& ax = g_.axioms[static_cast<std::size_t>(a)];
          bool supports = true;
          for (std::int32_t i = 0; i < t.inner_count[static_cast<std::size_t>(a)] && supports; ++i) {
            const std::int32_t r = rank[static_cast<std::size_t>(ax.body[static_cast<std::size_t>(i)])];
            supports = r >= 0 && r < mine;
          }
          for (std::size_t i = 0; i < ax.body.size() && supports; ++i)
            supports = after.test(static_cast<std::size_t>(ax.body[i]));
          if (!supports) continue;
          todo.insert(todo.end(), ax.body.rbegin(), ax.body.rend());
          break;
        }
        continue;
      }
      // !d: every rule for d stays blocked by one of its literals that is false in `after`,
      // through that literal's complement (itself expanded when it is derived).
      const model::LiteralId d = g_.complement[static_cast<std::size_t>(l)];
      if (d < 0) continue;  // d was never grounded: !d always holds
      for (std::int32_t a : rules_[static_cast<std::size_t>(d)]) {
        const model::GroundAxiom& ax = g_.axioms[static_cast<std::size_t>(a)];
        model::LiteralId block = -1;
        for (model::LiteralId b : ax.body)
          if (!after.test(static_cast<std::size_t>(b)) && g_.complement[static_cast<std::size_t>(b)] >= 0) {
            block = g_.complement[static_cast<std::size_t>(b)];
            break;
          }
        if (block >= 0) todo.push_back(block);
      }
    }
    return out;
  }

 private:
  const model::Grounded& g_;
  std::vector<std::vector<std::int32_t>> rules_;  // derived atom -> the rules that derive it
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
