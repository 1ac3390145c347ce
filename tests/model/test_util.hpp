#pragma once
// Helpers shared by the model tests: a small valid domain to edit line by line, and checks that
// an error sits exactly on the token it names.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "btforge/model/domain.hpp"

namespace btforge::model::testing {

// 23 lines; tests replace one line and expect an error on it.
inline const std::vector<std::string>& base_lines() {
  static const std::vector<std::string> lines = {
      "domain: t",                                                           // 1
      "types:",                                                              // 2
      "  block: [a, b]",                                                     // 3
      "  place: [table]",                                                    // 4
      "  support: [block, place]",                                           // 5
      "predicates:",                                                         // 6
      "  on: [block, support]",                                              // 7
      "  clear: [support]",                                                  // 8
      "  holding: [block]",                                                  // 9
      "  hand_empty: []",                                                    // 10
      "actions:",                                                            // 11
      "  pick:",                                                             // 12
      "    params: {x: block, s: support}",                                  // 13
      "    pre: [hand_empty, clear(x), on(x, s)]",                           // 14
      "    add: [holding(x), clear(s)]",                                     // 15
      "    del: [hand_empty, on(x, s)]",                                     // 16
      "  place:",                                                            // 17
      "    params: {x: block, s: support}",                                  // 18
      "    pre: [holding(x), clear(s)]",                                     // 19
      "    add: [on(x, s), hand_empty]",                                     // 20
      "    del: [holding(x), clear(s)]",                                     // 21
      "init: [hand_empty, on(a, table), on(b, a), clear(b), clear(table)]",  // 22
      "goal: [on(a, b)]",                                                    // 23
  };
  return lines;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

inline std::string base_text() { return join_lines(base_lines()); }

// The base domain with line `n` (1-based) replaced by `text` (which may hold several lines).
inline std::string with_line(std::size_t n, const std::string& text) {
  auto lines = base_lines();
  lines.at(n - 1) = text;
  return join_lines(lines);
}

// The base domain with lines appended.
inline std::string with_extra(const std::string& text) { return base_text() + text; }

inline std::string line_of(const std::string& text, int line) {
  std::istringstream in(text);
  std::string l;
  for (int i = 1; std::getline(in, l); ++i)
    if (i == line) return l;
  return {};
}

inline const Diagnostic* first_error(const LoadResult& r) {
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error) return &d;
  return nullptr;
}

// The load fails and its first error is at line:col, where the source shows `token`, with a
// message containing `fragment`.
inline ::testing::AssertionResult first_error_is(const std::string& text, int line, int col, const std::string& token,
                                                 const std::string& fragment) {
  // Guards the expectation itself: the column must be where the token is written.
  const std::string src = line_of(text, line);
  if (col < 1 || static_cast<std::size_t>(col - 1) + token.size() > src.size() ||
      src.compare(static_cast<std::size_t>(col - 1), token.size(), token) != 0)
    return ::testing::AssertionFailure() << "test expectation is off: line " << line << " col " << col
                                         << " of the text is not '" << token << "': " << src;
  const LoadResult r = load_domain_text(text, "d.yaml");
  if (r.domain) return ::testing::AssertionFailure() << "the load succeeded";
  const Diagnostic* e = first_error(r);
  if (!e) return ::testing::AssertionFailure() << "no error diagnostic";
  if (e->loc.file != "d.yaml" || e->loc.line != line || e->loc.column != col ||
      e->message.find(fragment) == std::string::npos) {
    auto f = ::testing::AssertionFailure();
    f << "expected d.yaml:" << line << ":" << col << " '" << fragment << "', got:";
    for (const auto& d : r.diagnostics) f << "\n  " << d.str();
    return f;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace btforge::model::testing
