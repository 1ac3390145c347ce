#pragma once
// Mutually exclusive literals, from lifted "at most one" invariants such as "a block is on one
// support, or held" or "something is on y, or y is clear, or y is held". Synthesised as in
// Helmert (2009), "Concise finite-domain representations for PDDL planning tasks", section 5,
// simplified to STRIPS templates whose parameters bind distinct objects: a candidate is a set of
// predicates with some argument positions fixed (the invariant's parameters) and the others
// counted (Helmert allows one counted position, which suffices for a finite-domain encoding; a
// mutex needs no such limit); it is an invariant when every action that adds one of its atoms also deletes a true
// atom of the same instance and never adds two. Instances with more than one atom true in the
// initial state are dropped (balance keeps the count from growing, not from being 3 at start).
// Conditional effects count as effects that may fire together (mutex.cpp, check).
#include <cstdint>
#include <string>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"

namespace btforge::planner {

struct InvariantPart {
  model::PredicateId predicate = 0;
  std::vector<int> param_positions;  // argument position of each invariant parameter; the others are counted
  bool operator<(const InvariantPart& o) const {
    return predicate != o.predicate ? predicate < o.predicate : param_positions < o.param_positions;
  }
  bool operator==(const InvariantPart& o) const {
    return predicate == o.predicate && param_positions == o.param_positions;
  }
};

struct Invariant {
  int arity = 0;
  // Sorted. A predicate may appear in several parts (bridges(*,y,*) and bridges(*,*,y): a
  // bridge rests on two bricks).
  std::vector<InvariantPart> parts;
  // Per parameter (empty: none): objects whose instances the invariant does not cover, e.g. a
  // table that holds any number of bricks while every brick or spot holds one.
  std::vector<std::vector<model::ObjectId>> excluded;
  std::string describe(const model::Domain& domain) const;  // "at most one of on(x,*), holding(x)"
};

// The lifted invariants of a domain (independent of the initial state).
std::vector<Invariant> synthesize_invariants(const model::Domain& domain, std::size_t max_candidates = 2000);

class Mutexes {
 public:
  Mutexes() = default;
  Mutexes(const model::Grounded& grounded, const model::State& init);

  // p != q and no state reachable from init has both.
  bool mutex(model::LiteralId p, model::LiteralId q) const {
    if (p == q) return false;
    const std::int32_t* a = groups_.data() + offsets_[p];
    const std::int32_t* ae = groups_.data() + offsets_[p + 1];
    const std::int32_t* b = groups_.data() + offsets_[q];
    const std::int32_t* be = groups_.data() + offsets_[q + 1];
    while (a != ae && b != be) {
      if (*a == *b) return true;
      if (*a < *b)
        ++a;
      else
        ++b;
    }
    return false;
  }
  // Groups ("at most one of these literals holds") a literal belongs to, sorted.
  const std::int32_t* groups_begin(model::LiteralId l) const { return groups_.data() + offsets_[l]; }
  const std::int32_t* groups_end(model::LiteralId l) const { return groups_.data() + offsets_[l + 1]; }
  std::size_t group_count() const { return group_invariant_.size(); }
  const std::vector<Invariant>& invariants() const { return invariants_; }
  // "at most one of on(a,*), holding(a) holds", for a reason text; empty when not mutex.
  std::string explain(model::LiteralId p, model::LiteralId q, const model::Grounded& grounded) const;

 private:
  std::vector<Invariant> invariants_;
  bt::IdVector<std::uint32_t, model::LiteralId> offsets_;  // literal -> range in groups_
  std::vector<std::int32_t> groups_;
  bt::IdVector<std::int32_t, std::int32_t> group_invariant_;  // group -> index into invariants_
};

}  // namespace btforge::planner
