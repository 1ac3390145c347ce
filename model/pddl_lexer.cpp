#include "model/pddl_lexer.hpp"

#include <cctype>

namespace btforge::model::pddl {

bool parse_sexpr(const std::string& text, const std::string& file, SExpr& out, std::vector<Diagnostic>& diags) {
  auto error = [&](SourceLoc loc, std::string msg) {
    diags.push_back(Diagnostic{Severity::Error, std::move(loc), std::move(msg)});
    return false;
  };
  int line = 1, column = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  // Skips a UTF-8 byte order mark: editors on Windows write one.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;
  std::vector<SExpr> stack;  // open lists, innermost last
  bool have_root = false;
  auto advance = [&](char c) {
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  };
  while (i < n) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance(c);
      ++i;
      continue;
    }
    if (c == ';') {
      while (i < n && text[i] != '\n') {
        ++i;
        ++column;
      }
      continue;
    }
    const SourceLoc loc{file, line, column};
    if (c == ')' && stack.empty()) return error(loc, "')' without a matching '('");
    if (have_root && stack.empty()) return error(loc, "unexpected text after the closing ')' of the definition");
    if (c == '(') {
      if (static_cast<int>(stack.size()) >= kMaxNesting)
        return error(loc, "parentheses nested deeper than " + std::to_string(kMaxNesting) + " levels");
      SExpr list;
      list.is_list = true;
      list.loc = loc;
      stack.push_back(std::move(list));
      advance(c);
      ++i;
      continue;
    }
    if (c == ')') {
      if (stack.empty()) return error(loc, "')' without a matching '('");
      SExpr done = std::move(stack.back());
      stack.pop_back();
      done.end = loc;
      advance(c);
      ++i;
      if (stack.empty()) {
        out = std::move(done);
        have_root = true;
      } else {
        stack.back().items.push_back(std::move(done));
      }
      continue;
    }
    SExpr atom;
    atom.loc = loc;
    // A '?' inside a name starts a variable: "(aircraft?a)" is (aircraft ?a), as IPC files write.
    while (i < n && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '(' && text[i] != ')' &&
           text[i] != ';' && !(text[i] == '?' && !atom.atom.empty())) {
      atom.atom.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(text[i]))));
      ++i;
      ++column;
    }
    if (stack.empty()) return error(loc, "expected '(' to start the definition, found '" + atom.atom + "'");
    stack.back().items.push_back(std::move(atom));
  }
  if (!stack.empty()) return error(stack.back().loc, "'(' is never closed: a ')' is missing at the end or inside it");
  if (!have_root) return error(SourceLoc{file, 1, 1}, "empty PDDL file: expected (define ...)");
  return true;
}

}  // namespace btforge::model::pddl
