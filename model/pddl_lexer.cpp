#include "model/pddl_lexer.hpp"

#include <algorithm>
#include <cctype>

#include "bt/tree_parse.hpp"

namespace btforge::model::pddl {

namespace {

// Length of the valid UTF-8 sequence starting at s[i] (0 when none starts there).
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((b(i + k) >> 6) != 2) return 0;
  // Overlong forms and surrogates are not UTF-8 either.
  if (n == 2 && c < 0xc2) return 0;
  if (n == 3 && ((c == 0xe0 && b(i + 1) < 0xa0) || (c == 0xed && b(i + 1) >= 0xa0))) return 0;
  if (n == 4 && ((c == 0xf0 && b(i + 1) < 0x90) || c > 0xf4 || (c == 0xf4 && b(i + 1) >= 0x90))) return 0;
  return n;
}

}  // namespace

std::string shown(const std::string& token, bool quoted) {
  static const char kHex[] = "0123456789abcdef";
  // Cut here, at a character boundary, so shown_token never splits a UTF-8 sequence or an escape.
  std::string clean;
  std::size_t i = 0;
  while (i < token.size()) {
    const std::size_t n = utf8_length(token, i);
    if (clean.size() + (n == 0 ? 4 : n) > bt::kMaxShownToken) break;
    if (n == 0) {
      const auto u = static_cast<unsigned char>(token[i]);
      clean += "\\x";
      clean += kHex[u >> 4];
      clean += kHex[u & 15];
      ++i;
    } else {
      clean.append(token, i, n);
      i += n;
    }
  }
  std::string out = bt::shown_token(clean, quoted);
  if (i < token.size()) out.insert(out.size() - (quoted ? 1 : 0), "...");
  return out;
}

bool parse_sexpr(const std::string& text, const FileName& file, SExpr& out, std::vector<Diagnostic>& diags) {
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
    if (stack.empty()) return error(loc, "expected '(' to start the definition, found " + shown(atom.atom));
    stack.back().items.push_back(std::move(atom));
  }
  if (!stack.empty()) return error(stack.back().loc, "'(' is never closed: a ')' is missing at the end or inside it");
  if (!have_root) return error(SourceLoc{file, 1, 1}, "empty PDDL file: expected (define ...)");
  return true;
}

}  // namespace btforge::model::pddl
