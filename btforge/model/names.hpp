#pragma once
// Names in domain files, shared by the YAML and PDDL readers: what a name may look like and the
// "did you mean" hint for a misspelt one.
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "btforge/model/domain.hpp"

namespace btforge::model {

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of
// adjacent letters each cost 1 ("tabel" is one typo away from "table").
std::size_t edit_distance(const std::string& a, const std::string& b);

// The closest candidate within a small edit distance (a typo), or "" when none is close.
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);

// "; did you mean 'BEST'?", or "" when `best` is empty.
std::string suggestion(const std::string& best);

// Letters, digits, '_' and '-', starting with a letter or '_'.
bool is_identifier(const std::string& s);

// PDDL's own words for conditions, effects and the file's structure (and, or, not, forall,
// when, define, either, ...): a predicate, action, type or object named so could not be told
// from the construct, so the PDDL reader refuses them as names.
bool is_pddl_keyword(const std::string& s);

// A PDDL (either a b) parameter type is a type of the Domain of its own, named as the file
// writes it, "(either a b)": messages quote it so, and no declared type (an identifier) can
// have the name. Such a type was not declared: counts of the domain's types leave it out.
std::string union_type_name(const std::vector<std::string>& members);
bool is_union_type_name(const std::string& name);
std::size_t declared_type_count(const Domain& d);

// The warnings of both readers for the predicates nothing names (`used[p]` 0: no action, rule,
// init or goal), one at each declaration, in declaration order. Predicates beyond `used` (a
// reader's own, such as the goal's atom) are never warned about.
std::vector<Diagnostic> unused_predicate_warnings(const std::vector<Predicate>& predicates,
                                                  const std::vector<char>& used);

// The name of the derived atom a goal beyond a conjunction compiles to ("goal-reached", numbered
// from 2 while `taken` says a predicate or action has the name), so it never meets the domain's.
std::string fresh_goal_name(const std::function<bool(const std::string&)>& taken);

}  // namespace btforge::model
