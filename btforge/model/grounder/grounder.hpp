#pragma once
// Private to the grounder (btforge/model/grounder/): only its .cpp files include this. Everyone else
// grounds a Domain through ground() (btforge/model/grounding.hpp, defined in btforge/model/grounder/ground.cpp).
//
// The Grounder is one grounding of one Domain: the literal layout, the compiled action
// templates, the exploration state and the Grounded being filled. Its member functions are
// defined in one file per part, in the order run() calls them:
//   grounder.cpp      run(): the order of the parts, the reachable mode's full fallback; fail
//   consistency.cpp   why a hand-built Domain cannot be grounded (ids out of range)
//   layout.cpp        the literal tables' shape: static and negated predicates, saturating counts
//                     and the full grounding's limit, the mixed-radix layout (radix ids, their
//                     tables, decoding, negation)
//   actions.cpp       action templates compiled to radix-id arithmetic; the ground action of a
//                     complete binding, its cost, recorded under the action limit
//   conditional.cpp   a ground action's conditional effects compiled into variants
//   bindings.cpp      whether a partial binding meets the distinct and (in)equality constraints;
//                     every binding of every action; whether an action has any binding
//   explore.cpp       the reachable bindings: the lifted delete relaxation from init and its
//                     precondition matching against reached literals
//   axioms.cpp        the ground rules of derived predicates taken out of the actions
//   tables.cpp        the literal table materialized from radix ids, actions renumbered; names,
//                     achievers, deleters, init, goal and the never-applicable warnings; the
//                     ground and port names of leaves (free functions)
// for_each_binding, a template, is defined in for_each_binding.hpp.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <map>
#include <set>
#include <unordered_map>
#include <vector>

#include "btforge/model/grounding.hpp"

namespace btforge::model::grounder {

// A literal template compiled for fast grounding: id = base + sum(stride_i * position of arg i
// in slot type i).
struct CompiledLiteral {
  LiteralId base = 0;
  std::size_t block = 0;  // which literal table: predicate, or predicate count + predicate if negated
  bool is_static = false;
  // Negated, of a predicate no action adds; positive, of one no action deletes: the literal
  // holds in every reachable state where init has it (Grounder::invariant_holds).
  bool monotone = false;
  std::vector<const std::int32_t*> position;  // per arg: position_in_type row of its slot type
  std::vector<std::int64_t> stride;
  std::vector<Term> args;
};

struct CompiledEffect {
  std::vector<CompiledLiteral> condition, add, del;
};

// A ground conditional effect before it is split or kept: (radix id of an atom, the value its
// condition requires), and the radix ids it adds and deletes.
struct TestedEffect {
  std::vector<std::pair<LiteralId, bool>> condition;
  std::vector<LiteralId> add, del;
};

struct CompiledAction {
  std::vector<CompiledLiteral> pre, add, del;
  std::vector<CompiledEffect> conditional;  // ActionTemplate::conditional, same order
};

constexpr ObjectId kUnbound = -1;

// ----- consistency.cpp ----------------------------------------------------------------------
std::string inconsistency(const Domain& d);

// ----- layout.cpp ---------------------------------------------------------------------------
std::uint64_t mul_sat(std::uint64_t a, std::uint64_t b);
std::uint64_t add_sat(std::uint64_t a, std::uint64_t b);
std::string count_text(std::uint64_t n);

// ----- axioms.cpp --------------------------------------------------------------------------
// The ground rules of derived predicates out of g.actions into g.axioms (before finish()).
void split_axioms(const Domain& d, Grounded& g);

// ----- tables.cpp ---------------------------------------------------------------------------
std::string leaf_name(const std::string& head, const std::vector<std::string>& args);
std::vector<std::string> predicate_ports(const Domain& d, const Predicate& p);
std::vector<std::string> action_ports(const ActionTemplate& a);

// Builds a Grounded: the literal tables, then the actions (all bindings, or the reachable ones).
class Grounder {
 public:
  Grounder(std::shared_ptr<const Domain> d, const GroundLimits& limits, GroundResult& result)
      : owned_(std::move(d)), d_(*owned_), limits_(limits), result_(result) {}

  // True when grounding succeeded (take() then holds the result); errors go to the result's
  // diagnostics either way.
  bool run();

  Grounded take() { return std::move(g_); }

 private:
  // ----- grounder.cpp -------------------------------------------------------------------------
  bool fail(SourceLoc loc, std::string msg);
  std::uint64_t type_size(TypeId t) const;

  // ----- layout.cpp ---------------------------------------------------------------------------
  void find_static_and_negated();
  std::uint64_t full_action_count() const;
  bool check_full_action_count();
  bool build_layout();
  std::size_t rid_block(LiteralId rid) const;
  LiteralId block_base(std::size_t block) const;
  void decode(LiteralId rid, std::size_t block, std::vector<ObjectId>& args) const;
  LiteralId rid_complement(LiteralId rid) const;

  // ----- actions.cpp --------------------------------------------------------------------------
  CompiledLiteral compile(const LiteralTemplate& lt) const;
  void compile_actions();
  static LiteralId literal_of(const CompiledLiteral& c, const std::vector<ObjectId>& args);
  void emit(std::size_t ai, const std::vector<ObjectId>& args);
  // Whether init satisfies the action's static preconditions over its parameters under `args`.
  bool static_pre_holds(std::size_t ai, const std::vector<ObjectId>& args);
  // The ground action's effects completed (negated literals following their atoms), the limit
  // checked, and the action recorded (and its adds reached when exploring).
  void record(std::size_t ai, GroundAction ga);
  // add and del completed with negated literals (radix ids), as an action's or an effect's.
  void complete(std::vector<LiteralId>& add, std::vector<LiteralId>& del) const;
  // The action's cost under Domain::action_costs (1 without); -1 when it names a function value
  // :init does not give (the action is then never applicable, as in PDDL).
  int cost_of(std::size_t ai, const std::vector<ObjectId>& args);

  // ----- conditional.cpp ----------------------------------------------------------------------
  // The ground action `ga` split by the conditional effects that hold under `args`
  // (docs/ARCHITECTURE.md, "ADL"); false after an error.
  bool split_conditional(std::size_t ai, const std::vector<ObjectId>& args, GroundAction& ga);
  bool in_init(LiteralId rid);
  // Whether literal `l` (a radix id) of compiled template `c` holds in every reachable state: it is
  // monotone and init has it, so reachable mode leaves it out of preconditions and effect
  // conditions, as it does a static one.
  bool invariant_holds(const CompiledLiteral& c, LiteralId l);
  bool keep_native(std::size_t ai, const std::vector<TestedEffect>& effects, GroundAction& ga);

  // ----- bindings.cpp, for_each_binding.hpp ---------------------------------------------------
  static ObjectId value(const Term& t, const std::vector<ObjectId>& args);
  bool consistent(std::size_t ai, const std::vector<ObjectId>& args) const;
  bool of_type(ObjectId o, TypeId t) const;
  template <class Visit>  // defined in for_each_binding.hpp
  void for_each_binding(std::size_t ai, std::vector<ObjectId>& args, std::size_t depth, Visit&& visit);
  void enumerate_all();
  bool has_binding(std::size_t ai);

  // ----- explore.cpp --------------------------------------------------------------------------
  void reach(LiteralId l);
  std::size_t arg_slot(std::size_t block, std::size_t position, ObjectId o) const;
  void explore();
  std::vector<LiteralId> initial_literals() const;
  bool goal_reached() const;
  bool match(std::size_t ai, const CompiledLiteral& c, LiteralId l, std::vector<ObjectId>& args);
  void extend(std::size_t ai, std::size_t trigger, std::int32_t latest, std::vector<ObjectId>& args,
              std::vector<char>& matched);

  // ----- tables.cpp ---------------------------------------------------------------------------
  void materialize();
  void finish();
  std::vector<char> relaxed_applicable() const;

  std::shared_ptr<const Domain> owned_;
  const Domain& d_;
  const GroundLimits& limits_;
  GroundResult& result_;
  Grounded g_;
  bool failed_ = false;
  bool stop_enumeration_ = false;
  std::vector<ObjectId> binding_probe_;  // has_binding's argument buffer
  bool reachable_ = true;                // grounding by reachability (false: every binding, as written)
  bool fallback_ = false;                // the full grounding after an unreachable goal (run())
  static constexpr std::uint64_t kFullFallbackActions = 100'000;
  std::uint64_t id_cap_ = 0;
  bt::IdVector<char, PredicateId> static_, negated_;  // per predicate
  bt::IdVector<char, PredicateId> added_, deleted_;   // per predicate: some action (or rule) adds, deletes it
  // Static function values (Domain::function_values) as (function, args...) -> value.
  struct KeyHash {
    std::size_t operator()(const std::vector<int>& v) const {
      std::size_t h = v.size();
      for (int x : v) h ^= static_cast<std::size_t>(x) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      return h;
    }
  };
  std::unordered_map<std::vector<int>, int, KeyHash> function_values_;
  std::vector<int> cost_key_;  // emit's buffer
  // Per action template, the first grounding left out because :init gives its cost no value:
  // named in a warning (tables.cpp), not hidden behind "can never apply".
  std::map<std::size_t, std::vector<ObjectId>> undefined_cost_;
  // Every such grounding (enumeration may meet one more than once), up to kMaxCostLeftOut, for
  // Grounded::cost_left_out (materialize).
  static constexpr std::size_t kMaxCostLeftOut = 4096;
  std::set<std::pair<std::size_t, std::vector<ObjectId>>> cost_left_out_;
  // False in the full grounding after an exploration that found some: those matched init.
  bool record_left_out_ = true;
  // The cost term and the name of a grounding: "(dist s g)", "drive(s,g)".
  std::pair<std::string, std::string> cost_names(std::size_t ai, const std::vector<ObjectId>& args) const;
  std::vector<CompiledAction> compiled_;
  bt::IdVector<char, LiteralId> in_init_;  // radix id -> listed in init (conditional effects' static conditions)
  // Radix ids: every type-correct literal's place in the mixed-radix layout (find_literal).
  std::size_t rid_count_ = 0;
  std::vector<LiteralId> block_size_;                            // per predicate
  std::vector<std::pair<LiteralId, std::size_t>> block_starts_;  // (first radix id, block), sorted
  std::vector<ObjectId> scratch_;                                // decode's output
  // Exploration state.
  bt::IdVector<std::int32_t, LiteralId> order_;   // LiteralId -> when reached, -1
  std::vector<LiteralId> queue_;                  // reached literals in order
  std::vector<std::vector<LiteralId>> by_block_;  // table -> its reached literals
  std::vector<std::size_t> block_arg_offset_;
  std::vector<std::vector<LiteralId>> by_arg_;                              // (table, position, object) -> literals
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> triggers_;  // table -> (action, pre)
};

}  // namespace btforge::model::grounder
