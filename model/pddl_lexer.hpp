#pragma once
// PDDL's surface syntax: s-expressions with the position of every token. Names are lowercased
// (PDDL is case-insensitive); ';' starts a comment that runs to the end of the line.
#include <string>
#include <vector>

#include "model/diagnostic.hpp"

namespace btforge::model::pddl {

struct SExpr {
  bool is_list = false;
  std::string atom;          // a name, "?var", ":keyword" or "-" (lists: empty)
  SourceLoc loc;             // of the atom, or of a list's '('
  std::vector<SExpr> items;  // a list's elements
  SourceLoc end;             // a list's ')'

  bool is_atom(const char* text) const { return !is_list && atom == text; }
  // A list whose first element is the atom `head`.
  bool has_head(const char* head) const { return is_list && !items.empty() && items[0].is_atom(head); }
  std::string head() const { return is_list && !items.empty() && !items[0].is_list ? items[0].atom : ""; }
};

// A token as a PDDL message quotes it: bt::shown_token's form (bt/tree_parse.hpp: quoted, cut,
// control bytes as \xNN), with bytes that are not UTF-8 written as \xNN too, so a hostile file
// cannot move the terminal's cursor, flood it or print raw binary.
std::string shown(const std::string& token, bool quoted = true);

// Lists nest at most this deep: deeper input is refused, so no reader recursion overflows.
constexpr int kMaxNesting = 200;

// The single top-level list of `text`; false (with an error in `diags`) when the text is not
// exactly one balanced list. Every location shares `file` (model/diagnostic.hpp, FileName).
bool parse_sexpr(const std::string& text, const FileName& file, SExpr& out, std::vector<Diagnostic>& diags);

}  // namespace btforge::model::pddl
