#pragma once
// The lifted task language of a YAML domain file (docs/ARCHITECTURE.md, "Data flow": Domain): what the file
// says, with the location of every name for error messages. Grounding (btforge/model/grounding.hpp)
// turns it into dense ids.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "btforge/bt/ids.hpp"
#include "btforge/model/diagnostic.hpp"

namespace YAML {
class Node;
}

namespace btforge::model {

// A section of the domain file that another module owns (`physics:`, `ga:`), kept as parsed YAML
// with its marks, so that module validates it with the same FILE:LINE:COL rules. Opaque here,
// so that yaml-cpp is not in this header: the owner reads it through btforge/model/yaml_section.hpp.
class Section {
 public:
  Section();
  explicit Section(const YAML::Node& node);
  // The file had the section and it is not null (`physics:` alone is absent).
  bool present() const;

 private:
  friend const YAML::Node& yaml_of(const Section& section);
  std::shared_ptr<const YAML::Node> node_;
};

using ObjectId = int;
using TypeId = int;
using PredicateId = int;

struct Type {
  std::string name;
  std::vector<ObjectId> objects;  // every object of the type, unions flattened, in file order
  SourceLoc loc;
};

struct Object {
  std::string name;
  SourceLoc loc;
};

struct Predicate {
  std::string name;
  std::vector<TypeId> params;
  SourceLoc loc;
  // PDDL :derived: holds by its rules (ActionTemplate::axiom) only, never by an effect or :init;
  // `stratum` orders the rules' evaluation (negation only of lower strata).
  bool derived = false;
  int stratum = 0;
  // The parameters' names as declared (PDDL's, without '?'), which name the ports of its XML
  // condition nodes (btforge/model/grounder/tables.cpp); empty when the file gives only types
  // (YAML's `on: [brick, support]`).
  std::vector<std::string> param_names{};
};

// An argument of a literal inside an action template: a parameter (index into the action's
// params) or a constant object.
struct Term {
  bool is_param = true;
  int index = 0;  // parameter index when is_param, else ObjectId
};

struct LiteralTemplate {
  PredicateId predicate = 0;
  std::vector<Term> args;
  SourceLoc loc;
  bool negated = false;  // a precondition "not p(...)": holds when the atom does not
};

// An (in)equality between two terms of an action ("x != y", PDDL `(not (= ?x ?y))`): a binding
// that violates it is never grounded.
struct TermConstraint {
  Term left, right;
  bool equal = false;  // true: the terms must be the same object; false: different objects
  SourceLoc loc;
};

// The one bound of an action's cost and of a function value, in YAML and PDDL alike (convert
// writes only what the YAML reader takes), and of a YAML duration: plans sum them in 64 bits.
constexpr long long kMaxActionCost = 1'000'000'000;
constexpr long long kMaxDurationTicks = 1'000'000'000;

// What an action costs (PDDL :action-costs, `(increase (total-cost) X)`; YAML `cost:`): a
// constant, or a static numeric function of the action's terms whose values :init gives
// (Domain::functions). Used only when Domain::action_costs is set; otherwise every action costs 1.
struct CostTemplate {
  int constant = 1;
  int function = -1;  // into Domain::functions; -1: the constant
  std::vector<Term> args;
  SourceLoc loc;  // where the cost is written (PDDL: the `increase`)
};

// An effect that happens only when its condition holds in the state the action starts in (PDDL
// `when`, a `forall` effect expanded over its objects; YAML `when:`): the condition is a
// conjunction of literals and (in)equalities over the action's terms. The grounder compiles it
// away (docs/ARCHITECTURE.md, "ADL"), so no ground action has one.
struct ConditionalEffect {
  std::vector<LiteralTemplate> condition;   // negated: the atom must not hold
  std::vector<TermConstraint> constraints;  // decided per binding: false drops the effect
  std::vector<LiteralTemplate> add, del;
  SourceLoc loc;
};

struct ActionTemplate {
  std::string name;
  std::vector<std::string> param_names;
  std::vector<TypeId> param_types;
  std::vector<LiteralTemplate> pre, add, del;
  std::vector<TermConstraint> constraints;
  // True: the parameters bind pairwise distinct objects (btforge's YAML default). False: they
  // may coincide, as in PDDL, unless a constraint says otherwise.
  bool distinct_params = true;
  int duration_ticks = 1;  // symbolic world: ticks from start to effects
  // The file gave duration: (it then wins over the symbolic world's calibrated default).
  bool duration_declared = false;
  SourceLoc loc;
  CostTemplate cost;
  std::vector<ConditionalEffect> conditional;
  // Parameters a plan shows (`(move a b)`); the ones after them are hidden, bound by an `exists`
  // of the precondition. -1: all of them.
  int shown_params = -1;
  // Added by the reader for a goal that is no conjunction of literals: a rule (with `axiom`) of
  // the derived goal atom, no action of the user's (docs/ARCHITECTURE.md, "ADL", Goals).
  bool auxiliary = false;
  // A rule of a derived predicate (PDDL :derived, one disjunct of its condition): `pre` is the
  // body, `add` the head alone. The grounder grounds it as an action and moves the ground rules
  // to Grounded::axioms (docs/ARCHITECTURE.md, "Derived predicates"); it is no action.
  bool axiom = false;
  // PDDL: the connective that made this action one of several variants of its name (one per
  // disjunct of its precondition: "'or'", "'imply'", ...) and where it is written; empty when
  // none did. YAML has no disjunction, so convert refuses the action there.
  std::string disjunction;
  SourceLoc disjunction_loc;
  std::size_t shown_count() const {
    return shown_params < 0 ? param_names.size() : static_cast<std::size_t>(shown_params);
  }
};

// A ground atom: predicate applied to objects.
struct Atom {
  PredicateId predicate = 0;
  std::vector<ObjectId> args;
  SourceLoc loc;
  bool negated = false;  // goals only: the atom must not hold
  bool operator==(const Atom& o) const { return predicate == o.predicate && args == o.args && negated == o.negated; }
};

// A static numeric function (PDDL :functions, e.g. (road-length ?a ?b - location)); its values
// are ground in FunctionValue, from the problem's :init. `total-cost` itself is not one.
struct Function {
  std::string name;
  std::vector<TypeId> params;
  SourceLoc loc;
};
struct FunctionValue {
  int function = 0;
  std::vector<ObjectId> args;
  int value = 0;
};

struct Disturbances {
  double drop_probability = 0.0;            // a carried brick slips out, per carry
  double knock_probability = 0.0;           // a placed brick is knocked back to its start
  double action_failure_probability = 0.0;  // an action fails at random, per execution
};

// Thesis defaults: millimetres of brick error + 0.1 per node.
struct CostWeights {
  double per_millimetre = 1.0;
  double per_node = 0.1;
  double per_unmet_goal = 100.0;  // symbolic stand-in for distance
  double failure = 0.0;
  double timeout = 0.0;
  double per_tick = 0.0;
};

struct Domain {
  std::string name;
  std::string file;          // path as given to the loader
  std::string problem_file;  // PDDL: the problem file's path (init and goal come from it)
  std::string problem_name;  // PDDL: (problem NAME)
  std::vector<Object> objects;
  std::vector<Type> types;
  std::vector<Predicate> predicates;
  std::vector<ActionTemplate> actions;
  std::vector<Atom> init;
  std::vector<Atom> goal;
  Disturbances disturbances;
  CostWeights cost;
  // Plans minimise the sum of action costs (PDDL `(:metric minimize (total-cost))`, or a YAML
  // action with `cost:`); false: every action costs 1.
  bool action_costs = false;
  std::vector<Function> functions;
  std::vector<FunctionValue> function_values;
  // Sections owned by other modules:
  Section physics;  // btforge/sim/physics
  Section ga;       // ga/

  // The tables above read by id (btforge/bt/ids.hpp: checked not negative in Debug builds).
  const Object& object(ObjectId o) const { return objects[bt::to_index(o)]; }
  const Type& type(TypeId t) const { return types[bt::to_index(t)]; }
  const Predicate& predicate(PredicateId p) const { return predicates[bt::to_index(p)]; }
  const ActionTemplate& action(int template_index) const { return actions[bt::to_index(template_index)]; }
  const Function& function(int function_index) const { return functions[bt::to_index(function_index)]; }

  std::optional<ObjectId> find_object(const std::string& name) const;
  std::optional<TypeId> find_type(const std::string& name) const;
  std::optional<PredicateId> find_predicate(const std::string& name) const;
  std::optional<int> find_action(const std::string& name) const;
  bool is_of_type(ObjectId object, TypeId type) const;
  // "on(a,b)"; "!on(a,b)" for a negated atom (the leaf spelling, btforge/bt/vocabulary.hpp)
  std::string atom_name(const Atom& atom) const;
};

struct LoadResult {
  std::optional<Domain> domain;         // set when there are no errors
  std::vector<Diagnostic> diagnostics;  // errors and warnings, in file order
};

// Parses and validates a domain file. Never throws for bad input: every problem is a Diagnostic
// naming file:line:col of the offending token.
LoadResult load_domain_file(const std::string& path);
// The whole text of a domain or problem file (`what`: "domain", "problem"); nullopt, with an
// error naming the file in `diagnostics`, when it cannot be read. Every reader reads through it.
std::optional<std::string> read_source_file(const std::string& path, const std::string& what,
                                            std::vector<Diagnostic>& diagnostics);
// Same, from text; `file` is only used in locations.
LoadResult load_domain_text(const std::string& text, const std::string& file);

}  // namespace btforge::model
