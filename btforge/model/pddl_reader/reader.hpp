#pragma once
// Private to the PDDL reader (btforge/model/pddl_reader/): only its .cpp files include this.
// Everyone else reads PDDL through load_pddl_files / load_pddl_text (btforge/model/pddl_reader.hpp,
// defined in btforge/model/pddl_reader/load.cpp).
//
// The Reader is one pass over a domain file and then its problem file (s-expressions from
// btforge/model/pddl_lexer.hpp): the tables of names read so far, the Domain being filled and the
// diagnostics. Its member functions are defined in one file per part:
//   load.cpp          run(): domain, then problem, then type memberships
//   lists.cpp         diagnostics, names, the (define (KIND NAME) ...) header, typed lists
//   features.cpp      :requirements and the refusal of constructs outside STRIPS
//   types.cpp         types (hierarchy, either), subtyping, constants and objects
//   domain_file.cpp   the domain's sections, predicates and actions
//   conditions.cpp    atoms, (in)equalities, conditions (pre, goal) and effects
//   problem_file.cpp  the problem's sections, :init and :goal
//   derived.cpp       :derived rules as axiom templates, where derived predicates may not
//                     appear, and the strata
//   formulas.cpp      ADL: conditions as formulas, quantified and conditional effects, and
//                     their compilation (normal form, one action per disjunct, the goal action)
#include <cstdint>
#include <deque>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "btforge/model/domain.hpp"
#include "btforge/model/pddl_lexer.hpp"
#include "btforge/model/pddl_reader/formulas.hpp"
#include "btforge/model/pddl_reader.hpp"

namespace btforge::model::pddl_reader {

using pddl::SExpr;

// A name with the type it was declared with, from a typed list "a b - t c - (either u v)".
// The type of variables whose '-' has no type after it: no type name is "-", and resolve_type
// takes it for the unknown type (-1) without a second error.
constexpr char kTypeLeftOut[] = "-";

struct Typed {
  std::string name;
  SourceLoc loc;
  std::vector<std::string> type;  // empty: object; one name; or the members of an either; kTypeLeftOut
  SourceLoc type_loc;
};

// :init's atoms as read_init reads them, before build_init makes them Atoms (once the problem's
// s-expressions are freed, so the two never take memory at once): (predicate, negated, args...)
// one after another, where each starts, and its location. In deques, so build_init frees each
// block as it is used up and the Atoms reuse it.
struct InitAtoms {
  std::deque<int> flat;
  std::vector<std::uint32_t> start;
  std::deque<SourceLoc> loc;
};

struct IntsHash {
  std::size_t operator()(const std::vector<int>& v) const {
    std::size_t h = v.size();
    for (int x : v) h ^= static_cast<std::size_t>(x) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    return h;
  }
};

class Reader {
 public:
  // The Domain when neither file has an error, and every diagnostic. Never throws.
  LoadResult run(const std::string& domain_text, const std::string& domain_file, const std::string& problem_text,
                 const std::string& problem_file);

 private:
  // Where a term is read: an action's precondition or effect, or the problem's init or goal.
  struct Scope {
    const ActionTemplate* action = nullptr;  // null in the problem (no variables)
    const char* where = "";                  // "precondition", "effect", "goal"
  };

  // ----- load.cpp -----------------------------------------------------------------------------
  // parse_sexpr, then `read` (read_domain or read_problem); false when the text has an error.
  bool parse(const std::string& text, const std::string& file, pddl::Tree& tree, void (Reader::*read)(const SExpr&));
  // predicate_used_ from the texts of both files (load.cpp), for unused_predicate_warnings.
  void mark_used_predicates(const SExpr& domain, const SExpr& problem);

  // ----- lists.cpp ----------------------------------------------------------------------------
  void error(const SourceLoc& loc, std::string msg);
  void warning(const SourceLoc& loc, std::string msg);
  void report(Severity severity, const SourceLoc& loc, std::string msg);
  // Whether another error would still be listed: work that only improves a message (a "did
  // you mean") is skipped once the list is full, so a file of bad names stays linear.
  bool reporting() const { return errors_listed_ < kMaxPddlDiagnostics; }
  bool failed() const { return errors_listed_ > 0; }
  // Whether to look for a "did you mean" for `word`: not once the list is full, and not for a
  // word too long to be a typo (the edit distance is quadratic in the length).
  bool hinting(const std::string& word) const { return reporting() && word.size() <= 80; }
  // The "... and K more" lines for what the bounded list left out.
  void finish_diagnostics();
  static std::string shown(const SExpr& e);
  static std::string shown_name(const std::string& name);
  bool check_name(const SExpr& e, const char* what);
  std::string read_header(const SExpr& root, const char* kind);
  std::vector<Typed> typed_list(const SExpr& list, std::size_t from, const char* what, bool variables);

  // ----- features.cpp -------------------------------------------------------------------------
  void read_requirements(const SExpr& section);
  bool refuse_construct(const SExpr& e, const std::string& head, bool effect, bool goal);

  // ----- types.cpp ----------------------------------------------------------------------------
  TypeId declare_type(const std::string& name, const SourceLoc& loc);
  void read_types(const SExpr& section);
  TypeId resolve_type(const std::vector<std::string>& names, const SourceLoc& loc);
  void break_type_cycles();
  void index_types();
  bool descends(TypeId sub, TypeId super) const;
  bool subtype(TypeId sub, TypeId super);
  std::vector<TypeId> ancestors(TypeId t) const;
  std::string type_name(TypeId t) const;
  void finish_types();
  void declare_objects(const std::vector<Typed>& list, const char* what);

  // ----- domain_file.cpp ----------------------------------------------------------------------
  void read_domain(const SExpr& root);
  void read_predicates(const SExpr& section);
  void read_functions(const SExpr& section);
  void read_action(const SExpr& s);

  // ----- derived.cpp --------------------------------------------------------------------------
  void read_derived(const SExpr& s);
  void check_derived_uses();
  void check_derived_init();
  void stratify();

  // ----- conditions.cpp -----------------------------------------------------------------------
  std::optional<Term> resolve_term(const SExpr& e, const Scope& scope);
  TypeId term_type(const Term& t, const Scope& scope) const;
  std::optional<LiteralTemplate> read_atom(const SExpr& e, const Scope& scope);
  void read_equality(const SExpr& e, bool equal, const Scope& scope, ActionTemplate* action);
  const SExpr* not_operand(const SExpr& e);
  void read_condition(const SExpr& e, const Scope& scope, ActionTemplate* action, std::vector<LiteralTemplate>& out);
  void read_effect(const SExpr& e, const Scope& scope, ActionTemplate& a);
  static std::optional<int> read_amount(const SExpr& e);
  // What read_amount refuses in `e`, for the message: "a non-negative integer" or the cap.
  static std::string amount_rule(const SExpr& e);
  void read_cost(const SExpr& e, const Scope& scope, ActionTemplate& a);
  std::optional<std::pair<int, std::vector<Term>>> function_term(const SExpr& x, const Scope& scope);

  // ----- formulas.cpp -------------------------------------------------------------------------
  static bool needs_formula(const SExpr& e);
  static bool effect_needs_formula(const SExpr& e);
  std::optional<Formula> read_formula(const SExpr& e, const Scope& scope);
  bool declare_variables(const SExpr& list, const char* what, std::vector<int>& ids,
                         std::vector<std::pair<std::string, std::optional<int>>>& shadowed);
  void restore_variables(const std::vector<std::pair<std::string, std::optional<int>>>& shadowed);
  void read_adl_effect(const SExpr& e, const Scope& scope, ActionTemplate& a, PendingAction& pending, int part);
  void warn_idle_effect(const ActionTemplate& a, const PendingAction& pending, std::size_t index);
  Formula expand(const Formula& f, bool positive, bool hidden, std::vector<Term>& subst);
  // `overflow` set: too many disjuncts set it instead of an error.
  std::vector<Conjunct> normal_form(const Formula& f, const SourceLoc& loc, const std::string& what,
                                    bool* overflow = nullptr);
  Term substituted(const Term& t, const std::vector<Term>& subst) const;
  void compile_adl();
  void compile_action(const PendingAction& p, ActionTemplate a, std::vector<ActionTemplate>& out);
  void compile_instance(const PendingAction& p, ActionTemplate a, const std::vector<Term>& fixed,
                        std::vector<ActionTemplate>& out, bool* overflow);
  void compile_goal();
  void add_disjunct(const Conjunct& c, std::size_t shown, ActionTemplate& a) const;

  // ----- problem_file.cpp ---------------------------------------------------------------------
  void read_problem(const SExpr& root);
  static Atom ground_atom(const LiteralTemplate& l);
  static std::vector<int> atom_key(const Atom& a);
  void read_init(const SExpr& s);
  void build_init();  // init_read_ -> domain_.init
  void read_metric(const SExpr& s);
  void read_function_value(const SExpr& e);

  Domain domain_;
  std::vector<Diagnostic> diags_;
  TypeId object_type_ = 0;
  std::unordered_map<std::string, TypeId> type_ids_;
  std::vector<std::vector<TypeId>> parents_;    // [TypeId] -> parents (a type declared twice has two)
  std::vector<std::vector<TypeId>> either_of_;  // [TypeId] -> members of an either type
  // index_types(): pre/post order on the forest of first parents, and the nearest type at or
  // above each on it that has a second parent (-1: none).
  std::vector<int> pre_, post_;
  std::vector<TypeId> next_multi_;
  std::unordered_map<std::string, ObjectId> object_ids_;
  std::vector<TypeId> object_type_of_;  // [ObjectId] -> declared type
  std::unordered_map<std::string, PredicateId> predicate_ids_;
  std::set<std::string> action_names_;
  std::unordered_map<std::string, int> param_index_;  // the action being read: ?name -> index
  std::unordered_set<std::uint64_t> parent_edges_;    // (type << 32 | parent) already declared
  // Atoms already in the goal and function values in :init, as (predicate, negated, args...) and
  // (function, args...), for the duplicate check (:init's atoms: problem_file.cpp, InitIndex).
  std::unordered_set<std::vector<int>, IntsHash> goal_seen_, value_seen_;
  InitAtoms init_read_;
  std::unordered_map<std::string, int> function_ids_;  // static functions (not total-cost)
  bool total_cost_declared_ = false;
  bool cost_read_ = false;  // the action being read has its (increase (total-cost) ...)
  // ADL: the variables of the action (or goal) being read, parameters first, then every
  // quantified variable and every hidden parameter an `exists` gives, by id (Term::index).
  std::vector<TypeId> var_types_;
  std::vector<std::string> var_names_;
  std::vector<PendingAction> pending_;         // actions compiled once the objects are known
  std::optional<PendingAction> pending_goal_;  // a goal that is no conjunction of literals
  ActionTemplate goal_scope_;                  // the goal's variables live here (no parameters)
  std::size_t expanded_ = 0;                   // formula nodes built by expand(), bounded
  // compile_action's last resort: a precondition's exists as the disjunction over the objects
  // (not hidden parameters), so init decides the static atoms that name its variables.
  bool exists_as_or_ = false;
  std::vector<char> static_pred_;                               // [PredicateId] -> no effect changes it (compile_adl)
  std::unordered_set<std::vector<int>, IntsHash> static_init_;  // (predicate, 0, args...) in init
  std::size_t errors_listed_ = 0, warnings_listed_ = 0;
  std::size_t errors_left_out_ = 0, warnings_left_out_ = 0;
  SourceLoc left_out_at_;                        // the file of the first diagnostic left out
  std::vector<char> predicate_used_;             // [PredicateId] -> named by an action, rule, init or goal
  std::unordered_set<std::string> reported_at_;  // "FILE:LINE:COLe" (or w): places with a message
};

}  // namespace btforge::model::pddl_reader
