#pragma once
// Private to the YAML domain reader (btforge/model/yaml_reader/): only its .cpp files include this.
// Everyone else reads a YAML domain through load_domain_file / load_domain_text
// (btforge/model/domain.hpp, defined in btforge/model/yaml_reader/load.cpp).
//
// The Reader is one pass over one file's text: the tables of names read so far (types, objects,
// predicates, actions, parameters), the Domain being filled and the diagnostics. Its member
// functions are defined in one file per part of the format, in the order run() reads them:
//   reader.cpp             diagnostics and locations shared by every part
//   sections.cpp           the top level: which sections, in which order they are read
//   types.cpp              types and their objects, unions, membership, type references
//   predicates.cpp         predicates, and a literal's predicate (name and arity)
//   literals.cpp           a YAML list of literals split into literal texts
//   actions.cpp            actions: keys, params, pre/add/del, (in)equalities, distinct, duration
//   init_goal.cpp          the ground lists init and goal
//   disturbances_cost.cpp  the number maps disturbances and cost
// The tables of known keys and the scalar readers are free functions in shapes.hpp.
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "btforge/model/domain.hpp"
#include "btforge/model/literal_syntax.hpp"

namespace btforge::model::yaml_reader {

class Reader {
 public:
  // `text` must outlive the Reader; `file` is only used in locations.
  Reader(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  // The Domain when there is no error, and every diagnostic in file order. Never throws.
  LoadResult run();

 private:
  // An entry of a type's list, before unions are flattened: a member type or an object.
  struct Member {
    bool is_type = false;
    int id = 0;
    SourceLoc loc;
  };

  // ----- reader.cpp: diagnostics and locations ------------------------------------------------
  void error(SourceLoc loc, std::string msg);
  void warning(SourceLoc loc, std::string msg);
  SourceLoc loc_of(const YAML::Node& n) const;
  SourceLoc loc_in(const Fragment& f, std::size_t offset) const;
  SourceLoc value_loc(const YAML::Node& key, const YAML::Node& value) const;
  bool check_identifier(const std::string& name, const SourceLoc& loc, const char* what);

  // ----- sections.cpp: the top level ----------------------------------------------------------
  void parse();
  const std::pair<YAML::Node, YAML::Node>* section(const std::string& name) const;
  void parse_name(const YAML::Node& key, const YAML::Node& value);

  // ----- types.cpp ----------------------------------------------------------------------------
  void parse_types(const YAML::Node& key, const YAML::Node& value);
  void flatten_types();
  void build_membership();
  bool member(ObjectId o, TypeId t) const;
  bool subtype(TypeId sub, TypeId super) const;
  TypeId resolve_type(const YAML::Node& node, const YAML::Node& holder);
  std::string type_name(TypeId t) const;

  // ----- predicates.cpp -----------------------------------------------------------------------
  void parse_predicates(const YAML::Node& key, const YAML::Node& value);
  void warn_unused_predicates();
  std::optional<PredicateId> resolve_head(const ParsedLiteral& lit);

  // ----- literals.cpp -------------------------------------------------------------------------
  Fragment fragment_of(const YAML::Node& n) const;
  std::vector<std::vector<Fragment>> literal_groups(const YAML::Node& key, const YAML::Node& list,
                                                    const std::string& what);
  std::optional<ParsedLiteral> parse_literal(const std::vector<Fragment>& frags, const std::string& what);

  // ----- actions.cpp --------------------------------------------------------------------------
  void collect_action_names(const YAML::Node& value);
  void parse_actions(const YAML::Node& key, const YAML::Node& value);
  ActionTemplate parse_action_body(const std::string& name, const YAML::Node& key, const YAML::Node& body);
  void warn_contradictory_pre(const std::string& action, const ActionTemplate& a);
  void parse_params(const std::string& action, const std::pair<YAML::Node, YAML::Node>& kv, ActionTemplate& a);
  std::optional<Term> resolve_term(const std::string& name, const SourceLoc& loc, const ActionTemplate& a,
                                   const std::string& action, std::vector<char>& used);
  std::optional<TermConstraint> resolve_constraint(const ParsedLiteral& lit, const ActionTemplate& a,
                                                   const std::string& action, std::vector<char>& used);
  std::optional<LiteralTemplate> resolve_template_literal(const ParsedLiteral& lit, const ActionTemplate& a,
                                                          const std::string& action, std::vector<char>& used);

  // ----- effects.cpp --------------------------------------------------------------------------
  void parse_when(const std::string& name, const std::pair<YAML::Node, YAML::Node>& kv, ActionTemplate& a,
                  std::vector<char>& used);
  void parse_quantified(const std::string& name, const YAML::Node& entry, ActionTemplate& a, std::vector<char>& used);
  // One quantified condition (nested ones inside its pre too) as literals over `a`'s parameters,
  // an exists' variables kept as hidden parameters; `in_forall`: inside a forall, where an exists
  // cannot become hidden parameters.
  bool read_quantified(const std::string& name, const YAML::Node& entry, ActionTemplate& a, std::vector<char>& used,
                       bool in_forall, std::vector<LiteralTemplate>& lits, std::vector<TermConstraint>& constraints);
  // The index of the parameter `name` names where it is read (an exists' hidden parameters are
  // out of scope after their condition), or -1.
  int param_index(const ActionTemplate& a, const std::string& name) const;
  // Drops the parameters from `n` on (a quantifier's variables after its literals are read).
  void truncate_params(ActionTemplate& a, std::size_t n, std::vector<char>& used);
  // Quantified variables appended to `a`'s parameters while their literals are read.
  bool declare_variables(const std::string& name, const YAML::Node& vars, ActionTemplate& a);
  bool read_literals(const std::string& name, const YAML::Node& key, const YAML::Node& list, const std::string& what,
                     bool atoms_only, ActionTemplate& a, std::vector<char>& used, std::vector<LiteralTemplate>& lits,
                     std::vector<TermConstraint>& constraints);

  // ----- init_goal.cpp ------------------------------------------------------------------------
  void parse_goal(const YAML::Node& key, const YAML::Node& value);
  void parse_ground_list(const YAML::Node& key, const YAML::Node& value, const std::string& what,
                         std::vector<Atom>& out);

  // ----- disturbances_cost.cpp ----------------------------------------------------------------
  template <class Assign>  // instantiated in disturbances_cost.cpp only
  void parse_number_map(const YAML::Node& key, const YAML::Node& value, const std::string& section,
                        const std::vector<std::string>& keys, bool probability, Assign assign);
  void parse_disturbances(const YAML::Node& key, const YAML::Node& value);
  void parse_cost(const YAML::Node& key, const YAML::Node& value);

  const std::string& text_;
  std::string file_;
  Domain domain_;
  std::vector<Diagnostic> diags_;
  SourceLoc root_loc_;
  bool types_usable_ = true;
  bool predicates_usable_ = true;
  std::map<std::string, std::pair<YAML::Node, YAML::Node>> sections_;
  std::unordered_map<std::string, TypeId> type_ids_;
  std::unordered_map<std::string, ObjectId> object_ids_;
  std::unordered_map<std::string, PredicateId> predicate_ids_;
  std::unordered_set<std::string> action_names_;
  std::unordered_set<std::string> all_param_names_;
  std::vector<std::vector<Member>> members_;
  std::vector<std::vector<char>> member_of_;  // [type][object]
  std::vector<char> predicate_used_;
  std::vector<SourceLoc> param_locs_;  // of the action being parsed
  // [parameter] of the action being parsed: a hidden parameter whose exists has ended, so its
  // name is free again for another quantifier, as in PDDL.
  std::vector<char> closed_params_;
  bool distinct_default_ = true;  // distinct_parameters
};

}  // namespace btforge::model::yaml_reader
