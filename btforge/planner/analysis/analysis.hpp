#pragma once
// Everything the planner knows about a problem before it ticks anything: reachability, mutexes,
// the actions it may use, expansion cycles, threats between literals and the order of each
// action's preconditions. Computed once per problem, shared by planning and run-time replanning.
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/planner/analysis/cycles.hpp"
#include "btforge/planner/analysis/goal_order.hpp"
#include "btforge/planner/analysis/mutex.hpp"
#include "btforge/planner/problem.hpp"
#include "btforge/planner/analysis/reachability.hpp"

namespace btforge::planner {

class Analysis {
 public:
  explicit Analysis(const Problem& problem);
  Analysis(const Analysis&) = delete;
  Analysis& operator=(const Analysis&) = delete;

  const Problem& problem() const { return problem_; }
  const model::Grounded& grounded() const { return *problem_.grounded; }
  const Reachability& reachability() const { return reachability_; }
  const Mutexes& mutexes() const { return mutexes_; }
  const Cycles& cycles() const { return cycles_; }
  const ThreatModel& threats() const { return threats_; }
  // Reachable from init and its preconditions are not mutex with each other.
  bool usable(model::ActionId a) const { return usable_[a] != 0; }
  std::size_t usable_count() const { return usable_count_; }
  // The preconditions of `a` ordered so that achieving an earlier one does not break a later
  // one (clear(y) before holding(x) for stack(x,y)); computed on first use.
  const std::vector<model::LiteralId>& precondition_order(model::ActionId a) const;

  // The usable achievers of c that are not dominated by another one: b is dominated by a when
  // pre(a) is a proper subset of pre(b) (or equal, with a first) and del(a) a subset of
  // del(b). Wherever b could be an alternative, a passes every filter b passes and sorts
  // before it (fewer unmet, fewer harmed, fewer preconditions), so the expander's dominance
  // pruning would drop b anyway (putdown(x) dominates stack(x,y) for hand_empty). Cached.
  const std::vector<model::ActionId>& candidate_achievers(model::LiteralId c) const;

  // Goal literals and the preconditions of their usable achievers: deleting one of them is
  // likely to cost work later (the expander's last tie-break).
  bool goal_relevant(model::LiteralId l) const { return goal_relevant_[l] != 0; }

  // Why the goal can never be reached from init, naming the literal; empty when no proof.
  // Sets *literal to the goal literal concerned.
  std::string unreachable_goal(model::LiteralId* literal) const;

 private:
  Problem problem_;
  Reachability reachability_;
  Mutexes mutexes_;
  // Before usable_: its initializer counts into usable_count_, which a later default
  // initializer would reset to 0.
  std::size_t usable_count_ = 0;
  bt::IdVector<char, model::ActionId> usable_;
  Cycles cycles_;
  ThreatModel threats_;
  bt::IdVector<char, model::LiteralId> goal_relevant_;
  mutable bt::IdVector<std::vector<model::ActionId>, model::LiteralId> candidates_;
  mutable bt::IdVector<char, model::LiteralId> candidates_done_;
  mutable bt::IdVector<std::vector<model::LiteralId>, model::ActionId> pre_order_;
  mutable bt::IdVector<char, model::ActionId> pre_order_done_;
};

}  // namespace btforge::planner
