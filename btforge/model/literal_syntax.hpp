#pragma once
// The syntax of one literal as a YAML domain writes it: `on(x, s)`, `not on(x, s)`, `x != y`,
// with the location of every name, and the conditions STRIPS cannot say (disjunctions,
// quantifiers, conditional effects, numbers) refused by name. btforge/model/yaml_reader/ resolves what
// this parses against the domain's predicates and parameters.
#include <optional>
#include <string>
#include <vector>

#include "btforge/model/diagnostic.hpp"

namespace btforge::model {

// A piece of literal text with the position of its first character. `exact` when the text is
// the scalar's source spelling (plain or single-line quoted without escapes), so the column of
// any character inside it is known; otherwise every character maps to the scalar's start.
struct Fragment {
  std::string text;
  int line = 0;
  int column = 0;
  bool exact = false;
};

// A literal as written: a head and argument names with their locations.
struct ParsedLiteral {
  // "x != y" and "x == y" (preconditions only) are constraints between two terms: head and
  // args[0] hold them.
  enum Kind { Atom, Equal, NotEqual } kind = Atom;
  bool negated = false;  // "not on(a, b)"
  std::string head;
  SourceLoc head_loc;
  std::vector<std::string> args;
  std::vector<SourceLoc> arg_locs;
  std::string text;  // as written, fragments joined with ", "
};

// Where character `offset` of `f` is in `file`.
SourceLoc location_in(const Fragment& f, std::size_t offset, const std::string& file);

// Parses one literal written across `frags` (a flow list splits it at its commas). Errors name
// `what` ("the preconditions of 'pick'") and go to `diagnostics`; nullopt then.
std::optional<ParsedLiteral> parse_literal(const std::vector<Fragment>& frags, const std::string& what,
                                           const std::string& file, std::vector<Diagnostic>& diagnostics);

}  // namespace btforge::model
