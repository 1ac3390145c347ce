#pragma once
// Grounding: every ground literal and action interned once as a dense id. The planner, the
// worlds and the GA speak these ids; names appear only at the edges.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/bt/vocabulary.hpp"
#include "btforge/model/domain.hpp"

namespace btforge::model {

using LiteralId = std::int32_t;  // == bt::LeafId of a Condition
using ActionId = std::int32_t;   // == bt::LeafId of an Action

// A conditional effect kept as such (docs/ARCHITECTURE.md, "Conditional effects kept native"):
// where every condition literal holds in the state the action applies in, add and del join the
// action's own (deletes before adds). add and del are completed like the action's: an added atom
// deletes its negation, a deleted one adds it.
struct GroundEffect {
  std::vector<LiteralId> condition, add, del;
};

struct GroundAction {
  int template_index = 0;      // into Domain::actions
  std::vector<ObjectId> args;  // one per template parameter
  std::vector<LiteralId> pre, add, del;
  // Empty unless the grounder kept this action's conditional effects instead of splitting it
  // into variants (GroundLimits::max_effect_variants); model::apply_effects applies them.
  std::vector<GroundEffect> conditional;
  int duration_ticks = 1;
  int cost = 1;      // Domain::action_costs: the action's cost; otherwise 1
  std::string name;  // "place(green,red)"
};

// A ground rule of a derived predicate: `head` holds when every body literal does (a negated
// literal as "!p"), in the least fixpoint of its stratum (btforge/model/axioms.hpp).
struct GroundAxiom {
  LiteralId head = -1;
  std::vector<LiteralId> body;
  int stratum = 0;
};

// evaluate_axioms' index over Grounded::axioms, built by index_axioms (btforge/model/axioms.hpp).
struct AxiomTables {
  std::vector<std::uint32_t> stratum_begin;      // rules of stratum k: [k], [k + 1]; empty: no derived literal
  std::vector<std::int32_t> inner_count;         // per rule: its first body literals, derived in its stratum
  std::vector<std::uint32_t> watch_begin;        // LiteralId -> its range of watch
  std::vector<std::int32_t> watch;               // rules with the literal among their inner ones
  std::vector<LiteralId> derived;                // every derived atom's literal
  std::vector<std::uint32_t> negated_begin;      // per stratum: its range of negated, negated_atom
  std::vector<LiteralId> negated, negated_atom;  // a negated derived literal, its atom (-1: none)
};

struct GroundLimits {
  // Reachable grounding only knows the count once it has built that many actions (about 360
  // bytes each), so the default keeps a refused task near 400 MB; --max-ground raises it.
  static constexpr std::size_t kDefaultMaxGroundActions = 1'000'000;
  std::size_t max_ground_actions = kDefaultMaxGroundActions;
  std::size_t max_ground_literals = 10'000'000;
  // True (the default): only the actions reachable from init in the delete relaxation, found by
  // exploring the lifted task the way Fast Downward's translator does, with preconditions on
  // static predicates (never added or deleted) compiled away. False: every type-correct binding
  // that meets the parameter constraints, preconditions as written (what tests compare with).
  bool reachable_only = true;
  // Reachable mode on a task with more type-correct literals than this: only the literals
  // exploration reached (and init's, the goal's and their negations) become conditions. Smaller
  // tasks keep every type-correct literal, so trees (and the GA) may name any of them.
  std::size_t keep_all_literals_up_to = 20'000;
  // A ground action with conditional effects becomes one plain action per combination of its
  // conditions that matters (preconditions partitioning the states); when that would take more
  // than this many for one ground action, the action keeps its conditional effects instead
  // (GroundAction::conditional). 0: always keep them.
  std::size_t max_effect_variants = 256;
};

// A grounded task. It shares ownership of its lifted domain, so a Grounded may be moved, copied
// and kept anywhere without a Domain to keep in place beside it.
struct Grounded {
  std::shared_ptr<const Domain> domain;  // the lifted domain it was grounded from
  // LiteralId -> atom. Every type-correct atom of every predicate, then, for each predicate a
  // precondition or goal uses negated, every negated atom ("!locked(d)", Atom::negated): a
  // negative precondition is a literal of its own that actions deleting the atom add, so the
  // planner and the worlds need nothing new for it.
  std::vector<Atom> literals;
  std::vector<std::string> literal_names;
  std::vector<GroundAction> actions;
  // Derived predicates: their ground rules, by stratum. A state's derived literals (and their
  // negations) are a function of its basic ones, kept so by model::apply (btforge/model/axioms.hpp).
  std::vector<GroundAxiom> axioms;
  AxiomTables axiom_tables;
  std::vector<LiteralId> init, goal;
  std::vector<std::vector<ActionId>> achievers;  // LiteralId -> actions that add it
  std::vector<std::vector<ActionId>> deleters;   // LiteralId -> actions that delete it
  bt::Vocabulary vocabulary;                     // conditions == literals, actions == actions, same ids
  // Groundings left out because :init gives their cost no value (Fast Downward drops them too),
  // one entry per literal each would add, so a literal no kept action adds can say why.
  struct CostLeftOut {
    LiteralId adds = -1;
    std::string action;  // "drive(s,g)"
    std::string cost;    // "(dist s g)"
  };
  std::vector<CostLeftOut> cost_left_out;
  // Index tables behind find_literal, filled by ground(): literals are numbered predicate by
  // predicate in file order (negated tables after all positive ones), arguments in mixed radix
  // over the slot types' object lists (last argument fastest), leaving out those not kept.
  std::vector<LiteralId> first_literal_of;  // PredicateId -> its first LiteralId
  std::vector<LiteralId> first_negated_of;  // PredicateId -> first negated, or -1
  std::vector<LiteralId> complement;        // LiteralId -> its negation, or -1
  // first_literal_of and first_negated_of give an atom's place in the mixed-radix layout of all
  // type-correct atoms (its radix id); this maps it to its LiteralId, -1 when the atom was not
  // kept (grounding by reachability keeps the reachable literals). Empty: the identity.
  std::vector<LiteralId> radix_to_id;
  std::vector<std::vector<std::int32_t>> position_in_type;  // [TypeId][ObjectId] -> index, -1

  std::size_t literal_count() const { return literals.size(); }
  std::size_t action_count() const { return actions.size(); }
  // The tables above read by id (btforge/bt/ids.hpp: checked not negative in Debug builds).
  const GroundAction& action(ActionId a) const { return actions[bt::to_index(a)]; }
  const Atom& literal(LiteralId l) const { return literals[bt::to_index(l)]; }
  const std::string& literal_name(LiteralId l) const { return literal_names[bt::to_index(l)]; }
  const std::vector<ActionId>& achievers_of(LiteralId l) const { return achievers[bt::to_index(l)]; }
  const std::vector<ActionId>& deleters_of(LiteralId l) const { return deleters[bt::to_index(l)]; }
  LiteralId complement_of(LiteralId l) const { return complement[bt::to_index(l)]; }  // -1: none
  // -1 when the atom was not grounded.
  LiteralId find_literal(const Atom& atom) const;
  // Why no action adds l (achievers_of(l) empty): "no action adds it", or the grounding that
  // would have and was left out for an undefined cost.
  std::string why_no_achiever(LiteralId l) const;
  // Action `a` for messages: its name, or, when an exists of the precondition bound hidden
  // parameters (ActionTemplate::shown_params), its shown arguments and then the variables as the
  // file names them: "move(rooma,roomb) with ?b = b1, ?b = b1". (GroundAction::name keeps every
  // argument: it must tell variants apart for trees to read back.)
  std::string action_text(ActionId a) const;
};

struct GroundResult {
  std::optional<Grounded> grounded;
  std::vector<Diagnostic> diagnostics;  // errors (limit exceeded) and warnings (never applicable)
};

// Grounds every type-correct literal (and the negations the domain uses) and the actions
// `limits` asks for (by default the reachable ones). The result shares `domain`.
GroundResult ground(std::shared_ptr<const Domain> domain, const GroundLimits& limits = {});
// Same, from a domain the result keeps a copy of.
GroundResult ground(const Domain& domain, const GroundLimits& limits = {});

}  // namespace btforge::model
