#pragma once
// Delete-relaxation heuristics for the complete search (btforge/planner/search/search): h_add with an FF-style
// relaxed plan (Hoffmann and Nebel 2001) and its helpful actions, and the admissible h_max
// (Bonet and Geffner 2001). Unit action costs, or for FF each action's cost + 1
// (use_action_costs: LAMA's plusone, so zero-cost actions still count). States are packed bit words, one bit per ground
// literal (btforge/planner/search/search.hpp's PackedState layout).
#include <cstdint>
#include <limits>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::planner {

class RelaxedHeuristic {
 public:
  static constexpr int kInfinite = std::numeric_limits<int>::max();

  // `usable`: actions the relaxation may use (empty: all); `goal` the literals to reach.
  RelaxedHeuristic(const model::Grounded& grounded, std::vector<model::LiteralId> goal,
                   const std::vector<char>& usable = {});

  // The number of distinct actions in a relaxed plan extracted from h_add's best supporters;
  // kInfinite when some goal literal is unreachable even ignoring deletes (a proved dead end).
  // When `helpful` is given, fills it with the relaxed plan's actions applicable in `state`.
  int ff(const std::uint64_t* state, std::vector<model::ActionId>* helpful = nullptr);
  // With `on` (and a task with costs), h_add and ff weigh each action by its cost + 1, so the
  // relaxed plan and its helpful actions favour cheap actions; ff is then the relaxed plan's
  // cost, saturated below kInfinite. hmax and lmcut stay in steps (admissible on length).
  void use_action_costs(bool on);
  // The number of actions in the relaxed plan of the last ff call (its value without costs).
  int plan_actions() const { return plan_actions_; }
  // The cost of the most expensive goal literal with max-propagation: never more than the
  // length of the shortest plan (admissible), kInfinite on a proved dead end.
  int hmax(const std::uint64_t* state);
  // LM-cut (Helmert and Domshlak 2009): admissible and at least h_max, usually much closer to
  // the optimum. Each round finds a cut of the justification graph of h_max and lowers its
  // actions' costs; `max_work` bounds the action visits of all rounds together: -1 when the
  // bound was hit (no value), kInfinite on a proved dead end.
  int lmcut(const std::uint64_t* state, std::uint64_t max_work = 50'000'000);
  // The work of every ff and hmax call so far: per exploration, a quarter of its actions and
  // literals (the arrays it sweeps), the precondition edges it visits, the literal costs it
  // offers, and log2 of the heap's size per push (twice per pop); per relaxed plan, a quarter of
  // its actions again. Deterministic, and about
  // proportional to the time they took: the quality passes' budget counts it
  // (btforge/planner/solve.hpp).
  std::uint64_t work() const { return work_; }

 private:
  // Dijkstra over literals; `use_max` picks max over preconditions instead of sum. Returns the
  // goal cost (sum or max), kInfinite when a goal literal is not reached.
  int explore(const std::uint64_t* state, bool use_max);
  // Relaxed action k: a usable action (k < real_), then the ground rules of derived predicates
  // (k < rules_end_), then each conditional effect of a usable action on its own (as Fast
  // Downward's h_add and h_FF): the action's precondition plus the effect's condition, its adds,
  // the action's cost; in a relaxed plan it stands for its action.
  bool is_rule(std::size_t k) const { return k >= real_ && k < rules_end_; }
  // The actions_ index k stands for, -1 for a rule.
  std::int32_t owner(std::size_t k) const {
    return k < real_ ? static_cast<std::int32_t>(k) : k < rules_end_ ? -1 : effect_owner_[k - rules_end_];
  }
  int step_cost(std::size_t k) const {
    const std::int32_t o = owner(k);
    return o < 0 ? 0 : costed_ ? step_cost_[bt::to_index(o)] : 1;
  }
  const std::vector<model::LiteralId>& pre_of(std::size_t k) const {
    return k < real_        ? g_.action(actions_[k]).pre
           : k < rules_end_ ? g_.axioms[k - real_].body
                            : effect_pre_[k - rules_end_];
  }
  const std::vector<model::LiteralId>& add_of(std::size_t k) const {
    return k < real_        ? g_.action(actions_[k]).add
           : k < rules_end_ ? axiom_add_[k - real_]
                            : *effect_add_[k - rules_end_];
  }

  const model::Grounded& g_;
  std::vector<model::LiteralId> goal_;
  std::vector<model::ActionId> actions_;                   // the usable ones
  std::size_t real_ = 0, rules_end_ = 0, count_ = 0;       // actions_.size(); plus the rules; plus the effects
  std::vector<std::vector<model::LiteralId>> effect_pre_;  // per conditional effect: action pre + condition
  std::vector<const std::vector<model::LiteralId>*> effect_add_;
  std::vector<std::int32_t> effect_owner_;                // per conditional effect: its action's actions_ index
  std::vector<std::vector<model::LiteralId>> axiom_add_;  // per ground rule: its head
  std::vector<model::LiteralId> always_;                  // negated derived literals
  bt::IdVector<std::vector<std::int32_t>, model::LiteralId> needed_by_;  // literal -> indices into actions_
  std::vector<std::int32_t> no_pre_;                                     // actions_ indices without preconditions
  bt::IdVector<int, model::LiteralId> lit_cost_;
  std::vector<int> act_cost_, unsat_;                       // per actions_ index
  bt::IdVector<std::int32_t, model::LiteralId> supporter_;  // literal -> actions_ index, -1
  bt::IdVector<std::uint8_t, model::LiteralId> goal_mark_;
  std::vector<std::uint8_t> plan_mark_;
  std::vector<std::pair<int, model::LiteralId>> heap_;
  bt::IdVector<std::vector<std::int32_t>, model::LiteralId> adders_;  // literal -> indices into actions_
  std::vector<model::LiteralId> stack_;
  std::uint64_t work_ = 0;
  std::vector<int> step_cost_;  // actions_ index -> cost + 1, when costed_
  bool costed_ = false;
  int plan_actions_ = 0;
};

}  // namespace btforge::planner
