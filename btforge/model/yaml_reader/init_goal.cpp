// `init:` and `goal:` of a YAML domain (btforge/model/yaml_reader/reader.hpp): ground atoms over the
// declared objects, type-checked; negation only in the goal, duplicates warned about; a goal of
// alternatives (`{or: [[...], [...]]}`) compiled to auxiliary actions.
#include "btforge/model/yaml_reader/reader.hpp"

#include "btforge/model/goal_checks.hpp"

#include <algorithm>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/io/text.hpp"
#include "btforge/model/names.hpp"

namespace btforge::model::yaml_reader {

void Reader::parse_ground_list(const YAML::Node& key, const YAML::Node& value, const std::string& what,
                               std::vector<Atom>& out) {
  std::vector<std::string> object_names;
  for (const auto& o : domain_.objects) object_names.push_back(o.name);
  for (const auto& group : literal_groups(key, value, bt::shown_token(what))) {
    auto lit = parse_literal(group, bt::shown_token(what));
    if (!lit) continue;
    if (lit->kind != ParsedLiteral::Atom) {
      error(lit->head_loc, bt::shown_token(lit->text) + " compares objects; (in)equalities belong in an action's pre");
      continue;
    }
    if (lit->negated && what == "init") {
      error(loc_in(group.front(), 0), bt::shown_token(lit->text) + " in init: init lists the atoms that hold; " +
                                          "every other atom is false already");
      continue;
    }
    const auto pid = resolve_head(*lit);
    if (!pid) continue;
    const Predicate& p = domain_.predicate(*pid);
    Atom atom;
    atom.predicate = *pid;
    atom.loc = lit->head_loc;
    atom.negated = lit->negated;
    bool ok = true;
    for (std::size_t i = 0; i < lit->args.size(); ++i) {
      const std::string& arg = lit->args[i];
      const SourceLoc& loc = lit->arg_locs[i];
      auto oi = object_ids_.find(arg);
      if (oi == object_ids_.end()) {
        ok = false;
        if (!types_usable_) continue;
        if (all_param_names_.count(arg))
          error(loc, what + " literal " + bt::shown_token(lit->text) + " is not ground: " + bt::shown_token(arg) +
                         " is a parameter name, not an object");
        else if (type_ids_.count(arg))
          error(loc, what + " literal " + bt::shown_token(lit->text) + " is not ground: " + bt::shown_token(arg) +
                         " is a type, not an object");
        else
          error(loc,
                "unknown object " + bt::shown_token(arg) + " in " + what + suggestion(closest_name(arg, object_names)));
        continue;
      }
      const TypeId slot = p.params[i];
      if (slot >= 0 && !member(oi->second, slot)) {
        error(loc, "type mismatch: object " + bt::shown_token(arg) + " is not " +
                       io::with_article(type_name(slot), true) + " (argument " + std::to_string(i + 1) + " of " +
                       bt::shown_token(p.name) + ")");
        ok = false;
        continue;
      }
      atom.args.push_back(oi->second);
    }
    if (!ok) continue;
    if (std::find(out.begin(), out.end(), atom) != out.end()) {
      warning(atom.loc, bt::shown_token(lit->text) + " is listed twice in " + what);
      continue;
    }
    out.push_back(std::move(atom));
  }
}

// `goal: {or: [[on(a, b)], [on(b, a), not clear(a)]]}`: some alternative, each a list of
// literals, must hold. Compiled as the PDDL reader compiles an `or` goal
// (btforge/model/pddl_reader/formulas.cpp, compile_goal): a fresh 0-ary derived atom becomes the
// goal, one rule per alternative, its literals the body.
void Reader::parse_goal(const YAML::Node& key, const YAML::Node& value) {
  if (value.IsNull() || ((value.IsSequence() || value.IsMap()) && value.size() == 0)) {
    error(value_loc(key, value), empty_goal_message());
    return;
  }
  if (!value.IsMap() || value.size() != 1 || !value.begin()->first.IsScalar() ||
      value.begin()->first.Scalar() != "or") {
    parse_ground_list(key, value, "goal", domain_.goal);
    return;
  }
  const YAML::Node or_key = value.begin()->first, alternatives = value.begin()->second;
  const SourceLoc loc = loc_of(or_key);
  if (!alternatives.IsSequence() || alternatives.size() == 0) {
    error(loc,
          "'or' in goal takes a list of alternatives, each a list of literals, e.g. "
          "{or: [[on(a, b)], [on(b, a)]]}");
    return;
  }
  const std::string pred = fresh_goal_name(
      [&](const std::string& name) { return predicate_ids_.count(name) > 0 || action_names_.count(name) > 0; });
  const auto pid = static_cast<PredicateId>(domain_.predicates.size());
  std::vector<ActionTemplate> reach;
  for (const YAML::Node& alternative : alternatives) {
    std::vector<Atom> atoms;
    parse_ground_list(or_key, alternative, "goal", atoms);
    ActionTemplate a;
    a.name = pred;
    a.loc = loc_of(alternative);
    a.distinct_params = false;
    a.auxiliary = true;
    a.axiom = true;
    a.cost.constant = 0;
    for (const Atom& atom : atoms) {
      LiteralTemplate l{atom.predicate, {}, atom.loc, atom.negated};
      for (ObjectId o : atom.args) l.args.push_back(Term{false, o});
      a.pre.push_back(std::move(l));
    }
    a.add.push_back(LiteralTemplate{pid, {}, loc, false});
    reach.push_back(std::move(a));
  }
  domain_.predicates.push_back(Predicate{pred, {}, loc});
  domain_.predicates.back().derived = true;
  predicate_used_.push_back(1);  // the reader's own atom: used by the goal, never warned about
  predicate_ids_.emplace(pred, pid);
  for (ActionTemplate& a : reach) domain_.actions.push_back(std::move(a));
  Atom atom;
  atom.predicate = pid;
  atom.loc = loc;
  domain_.goal.push_back(std::move(atom));
}

}  // namespace btforge::model::yaml_reader
