#pragma once
// One PA-BT step on a tree: expand a failing condition c into
//   Fallback(c, Sequence(pre(a1)..., a1), Sequence(pre(a2)..., a2), ...)
// over its achievers, or, when every achiever would undo a condition that a higher-priority
// part of the tree has achieved (a conflict), increase that part's priority instead. Shared by
// offline planning (btforge/planner/pabt/pabt.cpp) and run-time re-expansion (btforge/replan/replan.cpp).
//
// Which achievers: those that can apply where c sits. Each ancestor Sequence guarantees the
// conditions to the left of the branch (the "protected" literals: when the node is ticked they
// hold) and each ancestor Fallback that the first child failed (c itself too). An achiever is
// left out when it is unusable (relaxed-unreachable, or self-mutex preconditions), needs a
// literal that is false here (an expansion cycle), needs a literal mutex with a protected one,
// or is dominated: an earlier alternative needs a subset of its preconditions, so it always
// runs first. Preconditions already guaranteed here are not repeated. An action that adds c
// only through a conditional effect kept native is an achiever under that condition: its
// alternative tests pre + the effect's condition, and its conflicts are the deletes of the
// effects expected to fire there (docs/ARCHITECTURE.md, "Conditional effects kept native").
//
// Order: with opportunities on (set_opportunities), first the opportunistic alternatives:
// achievers that apply now, undo nothing protected and also add a goal literal whose
// goal-order predecessors all hold, guarded by those predecessors (a block lifted on the way
// goes straight to its final place, where PA-BT would put it on the table). Then alternatives
// that undo no protected literal; then fewer preconditions unmet now
// (most likely to apply), fewer deleted goal-relevant literals (Analysis::goal_relevant),
// fewer preconditions, action id. Inside an alternative the
// preconditions that cannot be achieved here come first (guards such as on(x,s) for
// pick(x,s)), then the action's precondition order (Analysis::precondition_order).
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "btforge/bt/tree.hpp"
#include "btforge/planner/analysis/analysis.hpp"
#include "btforge/planner/result.hpp"

namespace btforge::planner {

// A tree plus, per node, whether the condition there was expanded (or found to have no usable
// achiever there): such conditions are not expanded again.
struct PlanTree {
  bt::Tree tree;
  std::vector<std::uint8_t> expanded;

  // Flags for a tree built elsewhere: a condition followed by further children of a Fallback
  // counts as expanded (the PPA's condition, a guarded requirement's guards).
  static PlanTree adopt(bt::Tree tree);
  void replace(std::int32_t i, const bt::Tree& sub, const std::vector<std::uint8_t>& flags);
  void insert_child(std::int32_t parent, std::int32_t position, const bt::Tree& sub,
                    const std::vector<std::uint8_t>& flags);
  void erase(std::int32_t i);
  // Index of the position-th child of control node i.
  std::int32_t child_at(std::int32_t i, std::int32_t position) const;
};

// The literal a node stands for in its parent: a condition, or a Fallback(c, ...) whose
// alternatives all end in an action that adds c or in the test of c (so its Success means c
// holds). -1 otherwise.
model::LiteralId guarded_literal(const bt::Tree& tree, const model::Grounded& grounded, std::int32_t node);

enum class ExpandOutcome {
  Expanded,  // the condition became a fallback over its achievers
  Dead,      // no achiever can apply there; the condition is marked expanded
  Moved,     // a conflict: a subtree was moved to a higher priority instead
  TooBig,    // the expansion would exceed the node limit
};

class Expander {
 public:
  Expander(const Analysis& analysis, Statistics& stats);

  // Expands condition node `node` of `t`. `holds(l)` says whether literal l holds now.
  ExpandOutcome expand(PlanTree& t, std::int32_t node, const std::function<bool(model::LiteralId)>& holds,
                       std::size_t max_nodes);

  // As expand, never by a priority increase: for a condition that holds wherever the solved tree
  // ticks it (a goal true from init), so that the tree can re-achieve it after a disturbance
  // (pabt.cpp, expand_bare_goals). Moves there would reorder a tree already verified from init.
  ExpandOutcome expand_without_moves(PlanTree& t, std::int32_t node, const std::function<bool(model::LiteralId)>& holds,
                                     std::size_t max_nodes);

  // For trees built elsewhere (run-time replanning of a hand-written or evolved tree): the
  // fallback at `fallback` guards a condition but lacks achievers that apply where it sits;
  // appends them as further alternatives. Dead when there is nothing to add (then not again).
  ExpandOutcome extend(PlanTree& t, std::int32_t fallback, const std::function<bool(model::LiteralId)>& holds,
                       std::size_t max_nodes);

  // A conflict seen while acting: the action at `action_node` deleted `undone`. When `undone` is
  // protected there (a higher-priority part achieved it), increases the priority of the
  // action's branch as expand() does; true when the tree changed.
  bool resolve_conflict(PlanTree& t, std::int32_t action_node, model::LiteralId undone);

  // Why the condition could not be expanded the last time it was found dead (empty if never).
  std::string dead_reason(model::LiteralId l) const;

  // Opportunistic achievers (off until called): an achiever of c that applies now, undoes
  // nothing protected and also adds a goal literal g whose goal-order predecessors all hold
  // (`edges` as GoalOrder::edges, (h, g): h first, transitively) becomes a first alternative,
  // guarded by those predecessors and its preconditions, none of them expanded. A block put
  // straight on its final place instead of on the table on its way there.
  void set_opportunities(const std::vector<model::LiteralId>& goal,
                         const std::vector<std::pair<model::LiteralId, model::LiteralId>>& edges);
  // With opportunities on, when the condition at `node` is a goal at the root Sequence that no
  // action sequence of at most two steps achieves now: a later goal there, not expanded yet,
  // whose goal-order predecessors hold and which such a short sequence achieves now without
  // undoing a goal that holds, moves before it (when nothing between them breaks it, as
  // increase_priority checks). True when the tree changed. The US strategy's "a block that
  // can go to its final place goes there first", for any goal.
  bool promote_ready_goal(PlanTree& t, std::int32_t node, const std::function<bool(model::LiteralId)>& holds);
  // Opportunistic alternatives and promoted goals so far.
  std::size_t opportunities_taken() const { return opportunities_taken_; }

 private:
  struct Protected {
    model::LiteralId literal;
    std::int32_t owner;     // the Sequence
    std::int32_t position;  // child position in the owner
    std::int32_t child;     // node index of that child
    std::int32_t level;     // index of the owner in path_
  };
  struct Alternative {
    model::ActionId action;
    // The conditional effect (GroundAction::conditional) that adds the literal, -1 when the
    // action adds it itself: the alternative's precondition is then pre + that effect's condition.
    std::int32_t effect;
    model::LiteralId conflict;  // a protected literal it deletes, or -1
    std::int32_t unmet;
    std::int32_t harm;  // goal-relevant literals it deletes
    std::int32_t pre;
  };
  // Why achievers were left out: the statistics and dead_reason's wording.
  struct Pruned {
    std::size_t unusable = 0, statically_dominated = 0, cyclic = 0, blocked = 0, dominated = 0;
    model::LiteralId cycle_pre = -1, block_pre = -1, blocker = -1;
    // Candidates blocked by a literal the tree achieves: what a priority increase could free.
    struct BlockedBy {
      model::ActionId action;
      std::int32_t effect;
      model::LiteralId pre, by;
    };
    std::vector<BlockedBy> blocked_candidates;
  };
  using Holds = std::function<bool(model::LiteralId)>;
  // expand() and extend(); `extend` is the fallback to add to, or -1. Its phases, in order:
  // the candidate achievers that can apply here, ordered (alts_); the dominated ones dropped;
  // a conflict resolved by a priority increase; a dead end explained; the branches inserted.
  ExpandOutcome expand_impl(PlanTree& t, std::int32_t node, const Holds& holds, std::size_t max_nodes,
                            std::int32_t extend, bool may_move = true);
  void gather_alternatives(const bt::Tree& tree, model::LiteralId c, const Holds& holds, Pruned& why);
  std::vector<Alternative> drop_dominated(Pruned& why);
  // An achiever under a condition: what must hold for `action` to add the literal through
  // `effect` (-1: its own precondition), in the tree's order; cached.
  struct Requirement {
    std::vector<model::LiteralId> pre, sorted, order;
  };
  const Requirement& requirement(model::ActionId action, std::int32_t effect) const;
  const std::vector<model::LiteralId>& pre_of(const Alternative& alt) const {
    return alt.effect < 0 ? g_.action(alt.action).pre : requirement(alt.action, alt.effect).pre;
  }
  // The candidates for c: the analysis' when no achiever of c has conditional effects,
  // otherwise every usable achiever under each condition that adds c.
  void candidates_for(model::LiteralId c, std::vector<std::pair<model::ActionId, std::int32_t>>& out) const;
  // What the alternative deletes and does not add again, as model::apply_effects fires the
  // effects in the state it expects where the action runs (its requirement and the protected
  // literals hold; other literals as now).
  void expected_deletes(const Alternative& alt, const Holds& holds, std::vector<model::LiteralId>& out) const;
  bool viable_now(const std::vector<model::LiteralId>& pre, model::LiteralId except, const Holds& holds) const;
  bool any_clean(const std::vector<Alternative>& kept, const Holds& holds) const;
  void drop_present(const bt::Tree& tree, std::int32_t fallback, std::vector<Alternative>& kept) const;
  bool raise_priority(PlanTree& t, std::int32_t node, const std::vector<Alternative>& kept, const Pruned& why,
                      const Holds& holds);
  std::string why_dead(model::LiteralId c, const Pruned& why, bool extending) const;
  std::vector<bt::Tree> branches(model::LiteralId c, const std::vector<Alternative>& kept) const;
  ExpandOutcome insert_branches(PlanTree& t, std::int32_t node, std::int32_t extend,
                                const std::vector<bt::Tree>& children, std::size_t max_nodes, std::size_t guarded = 0);
  // The opportunistic alternatives for c (set_opportunities), as branches: appended to
  // `children` after c; returns how many.
  // At most two steps achieve l from the state `holds` describes without undoing a goal literal
  // that holds there (and is not added again).
  bool within_two_steps(model::LiteralId l, const Holds& holds) const;
  std::size_t opportunistic_branches(model::LiteralId c, const Holds& holds, const std::vector<Alternative>& kept,
                                     std::vector<bt::Tree>& out);
  void compute_context(const bt::Tree& tree, std::int32_t node);
  bool blocked_by(model::LiteralId p, model::LiteralId* by) const;
  bool is_guard(model::LiteralId p) const;  // memoised per expansion
  bool guard_uncached(model::LiteralId p) const;
  bool increase_priority(PlanTree& t, std::int32_t node, const std::vector<model::LiteralId>& triggers);
  void collapse(PlanTree& t, std::int32_t i);

  const Analysis& analysis_;
  const model::Grounded& g_;
  Statistics& stats_;
  // The expander's own loops are counted into Statistics::work, so that PA-BT's work budget,
  // not the CPU safety net, ends planning where actions have thousands of achievers (conditional
  // effects compiled into variants): a state's tick is cheap, scanning achievers is not.
  void count(std::size_t units) const { stats_.work += units; }
  std::uint32_t stamp_ = 0;
  bt::IdVector<std::uint32_t, model::LiteralId> pos_mark_, soft_mark_, neg_mark_;
  bt::IdVector<std::uint32_t, std::int32_t> group_mark_;      // mutex group -> stamp_
  bt::IdVector<model::LiteralId, std::int32_t> group_owner_;  // mutex group -> its protected literal
  mutable bt::IdVector<std::uint32_t, model::LiteralId> guard_stamp_;
  mutable bt::IdVector<std::uint8_t, model::LiteralId> guard_value_;
  std::vector<std::int32_t> path_, path_pos_;
  std::vector<Protected> positive_;
  std::vector<model::LiteralId> negative_;
  std::vector<Alternative> alts_;
  bt::IdVector<std::vector<std::int32_t>, model::LiteralId> bucket_;  // dominance index: literal -> kept alternatives
  std::vector<model::LiteralId> touched_;
  std::set<std::pair<model::LiteralId, model::LiteralId>> decided_;  // (a, b): a was moved before b
  std::unordered_map<model::LiteralId, std::string> dead_;
  mutable std::map<std::pair<model::ActionId, std::int32_t>, Requirement> requirements_;
  std::vector<std::pair<model::ActionId, std::int32_t>> candidates_;
  std::vector<model::LiteralId> deletes_;
  // set_opportunities: per goal literal its predecessors (transitive), empty for non-goals;
  // per action whether it adds a goal literal.
  bool opportunistic_ = false;
  bt::IdVector<char, model::LiteralId> is_goal_;
  bt::IdVector<std::vector<model::LiteralId>, model::LiteralId> ready_when_;
  bt::IdVector<char, model::ActionId> adds_goal_;
  std::size_t opportunities_taken_ = 0;
};

}  // namespace btforge::planner
