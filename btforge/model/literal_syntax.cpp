#include "btforge/model/literal_syntax.hpp"

#include <cctype>

namespace btforge::model {
namespace {

struct LitToken {
  enum Kind { Name, Open, Close, Comma, Bad } kind = Name;
  std::string text;
  SourceLoc loc;
};

class LiteralParser {
 public:
  LiteralParser(const std::string& file, std::vector<Diagnostic>& diagnostics) : file_(file), diags_(diagnostics) {}

  std::vector<LitToken> tokenize(const std::vector<Fragment>& frags) {
    std::vector<LitToken> toks;
    for (std::size_t fi = 0; fi < frags.size(); ++fi) {
      const Fragment& f = frags[fi];
      if (fi > 0) toks.push_back(LitToken{LitToken::Comma, ",", loc_in(f, 0)});
      std::size_t i = 0;
      while (i < f.text.size()) {
        const char c = f.text[i];
        if (std::isspace(static_cast<unsigned char>(c))) {
          ++i;
          continue;
        }
        if (c == '(' || c == ')' || c == ',') {
          toks.push_back(LitToken{c == '('   ? LitToken::Open
                                  : c == ')' ? LitToken::Close
                                             : LitToken::Comma,
                                  std::string(1, c), loc_in(f, i)});
          ++i;
          continue;
        }
        if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') {
          const std::size_t start = i;
          while (i < f.text.size() &&
                 (std::isalnum(static_cast<unsigned char>(f.text[i])) || f.text[i] == '_' || f.text[i] == '-'))
            ++i;
          toks.push_back(LitToken{LitToken::Name, f.text.substr(start, i - start), loc_in(f, start)});
          continue;
        }
        toks.push_back(LitToken{LitToken::Bad, std::string(1, c), loc_in(f, i)});
        ++i;
      }
    }
    return toks;
  }

  // Syntax of one literal: NAME [ '(' [ NAME { ',' NAME } ] ')' ].
  std::optional<ParsedLiteral> parse_literal(const std::vector<Fragment>& frags, const std::string& what) {
    ParsedLiteral lit;
    for (std::size_t i = 0; i < frags.size(); ++i) lit.text += (i ? ", " : "") + frags[i].text;
    std::vector<LitToken> toks = tokenize(frags);
    const SourceLoc start = loc_in(frags.front(), 0);
    if (!refuse_unsupported(toks, lit.text, what)) return std::nullopt;
    // "not not p" is p in PDDL's semantics, but a list entry is one literal with one sign: a
    // second one is far likelier a slip than meant, so it is refused by name (docs/file-formats.md).
    const auto sign = [](const LitToken& t) {
      return (t.kind == LitToken::Name && t.text == "not") || (t.kind == LitToken::Bad && t.text == "!");
    };
    if (toks.size() >= 3 && sign(toks[0]) && sign(toks[1]) && toks[2].kind == LitToken::Name) {
      std::string positive;
      for (std::size_t k = 2; k < toks.size(); ++k)
        positive += toks[k].text + (toks[k].kind == LitToken::Comma ? " " : "");
      error(toks[1].loc, "double negation in literal '" + lit.text + "': a literal takes one 'not' (or '!'); write '" +
                             positive + "' for the atom itself, 'not " + positive + "' for its negation");
      return std::nullopt;
    }
    // "not on(a, b)" / "!on(a, b)" (quoted): a negated literal.
    if (toks.size() >= 2 && toks[1].kind == LitToken::Name && sign(toks[0])) {
      lit.negated = true;
      toks.erase(toks.begin());
    }
    // "x != y", "x == y": a constraint between two terms.
    if (!lit.negated && toks.size() >= 3 && toks[0].kind == LitToken::Name && toks.back().kind == LitToken::Name) {
      std::string op;
      for (std::size_t k = 1; k + 1 < toks.size(); ++k) op += toks[k].kind == LitToken::Bad ? toks[k].text : " ";
      if (op == "!=" || op == "==" || op == "=") {
        lit.kind = op == "!=" ? ParsedLiteral::NotEqual : ParsedLiteral::Equal;
        lit.head = toks[0].text;
        lit.head_loc = toks[0].loc;
        lit.args = {toks.back().text};
        lit.arg_locs = {toks.back().loc};
        return lit;
      }
    }
    for (const auto& t : toks)
      if (t.kind == LitToken::Bad) {
        error(t.loc, "unexpected character '" + t.text + "' in literal '" + lit.text + "' of " + what);
        return std::nullopt;
      }
    if (toks.empty()) {
      error(start, "empty literal in " + what);
      return std::nullopt;
    }
    std::size_t i = 0;
    if (toks[0].kind != LitToken::Name) {
      if (toks[0].kind == LitToken::Close)
        error(toks[0].loc, "unbalanced parentheses in literal '" + lit.text + "': ')' without '('");
      else
        error(toks[0].loc, "literal '" + lit.text + "' of " + what + " must start with a predicate name");
      return std::nullopt;
    }
    lit.head = toks[0].text;
    lit.head_loc = toks[0].loc;
    i = 1;
    if (i < toks.size() && toks[i].kind == LitToken::Open) {
      const SourceLoc open_loc = toks[i].loc;
      ++i;
      bool closed = false;
      bool expect_name = true;
      bool first = true;
      while (i < toks.size()) {
        const LitToken& t = toks[i];
        if (t.kind == LitToken::Close) {
          if (expect_name && !first) {
            error(t.loc, "missing argument in literal '" + lit.text + "'");
            return std::nullopt;
          }
          closed = true;
          ++i;
          break;
        }
        if (t.kind == LitToken::Open) {
          error(t.loc, "nested parentheses in literal '" + lit.text + "': arguments must be object or parameter names");
          return std::nullopt;
        }
        if (expect_name) {
          if (t.kind != LitToken::Name) {
            error(t.loc, "missing argument in literal '" + lit.text + "'");
            return std::nullopt;
          }
          lit.args.push_back(t.text);
          lit.arg_locs.push_back(t.loc);
          expect_name = false;
        } else {
          if (t.kind != LitToken::Comma) {
            error(t.loc, "expected ',' or ')' before '" + t.text + "' in literal '" + lit.text + "'");
            return std::nullopt;
          }
          expect_name = true;
        }
        first = false;
        ++i;
      }
      if (!closed) {
        error(open_loc, "unbalanced parentheses in literal '" + lit.text + "': '(' is never closed");
        return std::nullopt;
      }
    }
    if (i < toks.size()) {
      const LitToken& t = toks[i];
      if (t.kind == LitToken::Close)
        error(t.loc, "unbalanced parentheses in literal '" + lit.text + "': ')' without '('");
      else if (t.kind == LitToken::Open)
        error(t.loc, "unexpected '(' in literal '" + lit.text + "'");
      else if (t.kind == LitToken::Comma && toks.size() > 1 && toks[1].kind != LitToken::Open)
        error(t.loc, "unexpected ',' in literal '" + lit.text +
                         "': write one literal per list entry, arguments inside parentheses");
      else
        error(t.loc, "unexpected '" + t.text + "' after literal '" + lit.text + "'");
      return std::nullopt;
    }
    return lit;
  }

  // Conditions STRIPS cannot say, named: true when the literal has none of them.
  bool refuse_unsupported(const std::vector<LitToken>& toks, const std::string& text, const std::string& what) {
    const bool goal = what.find("'goal'") != std::string::npos;
    int depth = 0;
    for (std::size_t k = 0; k < toks.size(); ++k) {
      const LitToken& t = toks[k];
      depth += t.kind == LitToken::Open ? 1 : t.kind == LitToken::Close ? -1 : 0;
      const bool word = t.kind == LitToken::Name && depth == 0;
      if ((word && (t.text == "or" || t.text == "OR")) || (t.kind == LitToken::Bad && t.text == "|")) {
        error(t.loc, std::string(goal ? "disjunctive goals are not supported"
                                      : "disjunctive preconditions are not supported") +
                         " ('" + text + "'): " + what + " is a conjunction; list each literal as an entry");
        return false;
      }
      if (word && k == 0 && (t.text == "forall" || t.text == "exists")) {
        error(t.loc, "quantified conditions ('" + t.text + "') are not supported in " + what);
        return false;
      }
      if (word && k == 0 && t.text == "when") {
        error(t.loc, "conditional effects ('when') are not supported in " + what);
        return false;
      }
      if (t.kind == LitToken::Bad && (t.text == "<" || t.text == ">" || t.text == "+" || t.text == "*")) {
        error(t.loc,
              "numeric conditions and effects (numeric fluents) are not supported ('" + text + "' in " + what + ")");
        return false;
      }
    }
    return true;
  }

 private:
  void error(SourceLoc loc, std::string msg) {
    diags_.push_back(Diagnostic{Severity::Error, std::move(loc), std::move(msg)});
  }
  SourceLoc loc_in(const Fragment& f, std::size_t offset) const { return location_in(f, offset, file_); }
  const std::string& file_;
  std::vector<Diagnostic>& diags_;
};

}  // namespace

SourceLoc location_in(const Fragment& f, std::size_t offset, const std::string& file) {
  return SourceLoc{file, f.line, f.exact ? f.column + static_cast<int>(offset) : f.column};
}

std::optional<ParsedLiteral> parse_literal(const std::vector<Fragment>& frags, const std::string& what,
                                           const std::string& file, std::vector<Diagnostic>& diagnostics) {
  return LiteralParser(file, diagnostics).parse_literal(frags, what);
}

}  // namespace btforge::model
