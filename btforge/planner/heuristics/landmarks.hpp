#pragma once
// Fact landmarks and the landmark-count heuristic of LAMA (Richter and Westphal 2010), for the
// complete search (btforge/planner/search/search.hpp). A landmark is a literal every plan makes true at some
// point (the goal literals, and what every possible first achiever of a landmark needs).
// They are found by backchaining (Hoffmann, Porteous and Sebastia 2004): for landmark L, the
// possible first achievers are the achievers of L applicable in the delete relaxation from init
// without any action that adds L; a precondition they all share is a landmark P, ordered
// greedy-necessarily before L (P holds whenever L is first made true).
// Disjunctive landmarks as in LAMA's RHW method (Richter, Helmert and Westphal 2008): where the
// possible first achievers share no precondition but each needs some atom of one predicate (every
// way to serve a child at a table needs some tray there), the set of those atoms, at most four, is
// a landmark, true where any of them holds, and is backchained like the others. Without them the
// count cannot tell a state with a tray at every table from one with none (Fast Downward's
// lama-first without them does not solve childsnack pfile11-2 either; bench/RESULTS.md,
// "Childsnack: disjunctive landmarks").
//
// The count is path-dependent: a state carries the set of accepted landmarks, those reached on
// the way to it (true in a state whose predecessor had accepted all their parents). Its value is
// the landmarks not accepted plus the accepted ones required again (false now, and a goal or a
// greedy-necessary parent of one not yet accepted). Not admissible; states are packed bit words,
// one bit per ground literal (btforge/planner/search/search.hpp's layout).
#include <cstdint>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::planner {

class LandmarkGraph {
 public:
  // `usable`: actions the relaxation may use (empty: all). `init`: packed state. `disjunctive`:
  // whether disjunctive landmarks are looked for. `one_step_back`: whether backchaining also
  // looks one step behind the possible first achievers (natural_parents), as Fast Downward's
  // lm_rhw finds such landmarks in its domain transition graphs.
  LandmarkGraph(const model::Grounded& g, const std::vector<model::LiteralId>& goal, const std::uint64_t* init,
                const std::vector<char>& usable = {}, bool disjunctive = true, bool one_step_back = true);

  std::size_t size() const { return facts_.size(); }
  // Landmark i's literal; a disjunctive landmark's first.
  model::LiteralId fact(std::size_t i) const { return first_[i]; }
  // Its literals: one, or the atoms of a disjunctive landmark (sorted), any of which reaches it.
  const std::vector<model::LiteralId>& facts(std::size_t i) const { return facts_[i]; }
  bool is_disjunctive(std::size_t i) const { return disjunctive_[i] != 0; }
  // Landmarks that must hold when landmark i is first made true (indices).
  const std::vector<std::int32_t>& parents(std::size_t i) const { return parents_[i]; }
  // Landmarks that are true at some point before landmark i is first made true, not necessarily
  // then (natural orderings): they neither gate its acceptance nor are required again for it.
  const std::vector<std::int32_t>& natural_parents(std::size_t i) const { return natural_parents_[i]; }
  bool is_goal(std::size_t i) const { return goal_[i] != 0; }
  // The index of the (simple) landmark on literal l, -1 when l is none.
  std::int32_t index_of(model::LiteralId l) const { return index_[l]; }

  // 64-bit words of an accepted set.
  std::size_t words() const { return (facts_.size() + 63) / 64; }
  // The accepted set of the initial state: the landmarks true in it without parents.
  void initial(const std::uint64_t* state, std::uint64_t* accepted) const;
  // The accepted set of `state`, reached from a state whose accepted set is `from`.
  void progress(const std::uint64_t* from, const std::uint64_t* state, std::uint64_t* accepted) const;
  // LAMA's landmark count of `state` with accepted set `accepted`: each landmark counts 1, or
  // with use_action_costs the least cost + 1 of its achievers (LAMA's landmark sum, plusone).
  void use_action_costs(bool on) { costed_ = on; }
  int count(const std::uint64_t* accepted, const std::uint64_t* state) const;
  // The actions among `applicable` that make true a landmark that is needed next: not accepted
  // with every parent accepted, or accepted and required again.
  void preferred(const std::uint64_t* accepted, const std::uint64_t* state,
                 const std::vector<model::ActionId>& applicable, std::vector<model::ActionId>& out) const;

 private:
  bool holds(std::size_t i, const std::uint64_t* state) const;
  bool required_again(std::size_t i, const std::uint64_t* accepted, const std::uint64_t* state) const;
  bool wanted(std::size_t i, const std::uint64_t* accepted, const std::uint64_t* state) const;

  const model::Grounded& g_;
  std::vector<std::vector<model::LiteralId>> facts_;
  // Per landmark: its first literal and whether it has more, what the per-state code reads.
  std::vector<model::LiteralId> first_;
  std::vector<std::uint8_t> disjunctive_;
  bool any_disjunctive_ = false;
  std::vector<std::vector<std::int32_t>> parents_, children_, natural_parents_;
  std::vector<std::uint8_t> goal_;
  bt::IdVector<std::int32_t, model::LiteralId> index_;  // literal -> simple landmark, -1
  // literal -> the disjunctive landmarks it is in (one, unless a simple landmark found later
  // overlaps them: both stay, each a landmark)
  bt::IdVector<std::vector<std::int32_t>, model::LiteralId> in_disjunction_;
  std::vector<int> weight_;  // landmark -> least cost + 1 of its usable achievers
  bool costed_ = false;
};

}  // namespace btforge::planner
