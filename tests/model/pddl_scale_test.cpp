// The PDDL reader on large generated inputs: linear work (no pairwise duplicate check in :init,
// no walk along a type chain per type or per object), one shared file name for every location,
// a bounded error list; tokens in messages quoted and cleaned. Counts are asserted, not times
// (bench/planner holds the timing).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "btforge/model/pddl_lexer.hpp"
#include "btforge/model/pddl_reader.hpp"

namespace btforge::model {
namespace {

std::string all_messages(const LoadResult& r) {
  std::string all;
  for (const auto& d : r.diagnostics) all += d.str() + "\n";
  return all;
}

std::size_t count(const LoadResult& r, Severity s) {
  return static_cast<std::size_t>(
      std::count_if(r.diagnostics.begin(), r.diagnostics.end(), [&](const Diagnostic& d) { return d.severity == s; }));
}

const std::string kPairDomain =
    "(define (domain d) (:requirements :strips) (:predicates (pp ?x ?y) (q)) "
    "(:action a :parameters (?x ?y) :precondition (pp ?x ?y) :effect (q)))";

TEST(PddlScale, TwoHundredThousandInitAtomsAndTheirDuplicatesAreCountedOnce) {
  const int n = 450;  // 450 * 450 = 202,500 distinct atoms
  std::string problem = "(define (problem p) (:domain d) (:objects";
  for (int i = 0; i < n; ++i) problem += " o" + std::to_string(i);
  problem += ") (:init";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) problem += " (pp o" + std::to_string(i) + " o" + std::to_string(j) + ")";
  for (int k = 0; k < 1000; ++k) problem += " (pp o" + std::to_string(k % n) + " o" + std::to_string(k / n) + ")";
  problem += ") (:goal (q)))";
  const LoadResult r = load_pddl_text(kPairDomain, "a-domain-file-with-a-long-name.pddl", problem,
                                      "a-problem-file-with-a-long-name.pddl");
  ASSERT_TRUE(r.domain) << all_messages(r).substr(0, 2000);
  EXPECT_EQ(r.domain->init.size(), static_cast<std::size_t>(n * n));
  // 1000 duplicates: the list shows the first ones and counts the rest.
  EXPECT_EQ(count(r, Severity::Warning), kMaxPddlDiagnostics + 1);
  EXPECT_NE(r.diagnostics.back().message.find("... and 900 more warnings"), std::string::npos)
      << r.diagnostics.back().message;
  // Every atom's location points at one stored copy of the file name: a location holds a pointer.
  static_assert(sizeof(FileName) == sizeof(void*), "a location copies a pointer, not the name");
  EXPECT_EQ(r.domain->init.front().loc.file, "a-problem-file-with-a-long-name.pddl");
  EXPECT_TRUE(r.domain->init.front().loc.file.shares(r.domain->init.back().loc.file));
}

std::string chain_domain(int n, bool closed) {
  std::string d = "(define (domain d) (:requirements :strips :typing) (:types t0 - object";
  for (int i = 1; i < n; ++i) d += " t" + std::to_string(i) + " - t" + std::to_string(i - 1);
  if (closed) d += " t0 - t" + std::to_string(n - 1);
  d += ") (:predicates (top ?x - t0) (bottom ?x - t" + std::to_string(n - 1) + ") (q)) ";
  d += "(:action a :parameters (?x - t" + std::to_string(n - 1) + ") :precondition (bottom ?x) :effect (q)))";
  return d;
}

TEST(PddlScale, AChainOfFortyThousandTypesGivesEachTypeItsObject) {
  const int n = 40000;
  const std::string problem =
      "(define (problem p) (:domain d) (:objects deep - t39999 shallow - t0) "
      "(:init (top deep) (bottom deep) (top shallow)) (:goal (q)))";
  const LoadResult r = load_pddl_text(chain_domain(n, false), "d.pddl", problem, "p.pddl");
  ASSERT_TRUE(r.domain) << all_messages(r).substr(0, 2000);
  // object, t0 .. t39999: 'deep' is in every one, 'shallow' in object and t0.
  ASSERT_EQ(r.domain->types.size(), static_cast<std::size_t>(n + 1));
  std::size_t memberships = 0;
  for (const Type& t : r.domain->types) memberships += t.objects.size();
  EXPECT_EQ(memberships, static_cast<std::size_t>(n + 1) + 2);
  const Type& t0 = r.domain->type(*r.domain->find_type("t0"));
  EXPECT_EQ(t0.objects.size(), 2u);
}

TEST(PddlScale, ACycleOfFortyThousandTypesIsReportedOnceWithTheRestCounted) {
  const int n = 40000;
  const std::string problem = "(define (problem p) (:domain d) (:objects o - t0) (:init) (:goal (q)))";
  const LoadResult r = load_pddl_text(chain_domain(n, true), "d.pddl", problem, "p.pddl");
  ASSERT_FALSE(r.domain);
  EXPECT_EQ(count(r, Severity::Error), kMaxPddlDiagnostics + 1);
  EXPECT_NE(r.diagnostics.front().message.find("is its own ancestor"), std::string::npos);
  EXPECT_NE(r.diagnostics.back().message.find("... and " + std::to_string(n - kMaxPddlDiagnostics) + " more errors"),
            std::string::npos)
      << r.diagnostics.back().message;
}

TEST(PddlScale, AFileOfManyBadAtomsGivesABoundedListThatCountsThem) {
  const std::size_t n = 500000;
  std::string problem = "(define (problem p) (:domain d) (:objects o) (:init";
  problem.reserve(problem.size() + 2 * n + 32);
  for (std::size_t i = 0; i < n; ++i) problem += " a";
  problem += ") (:goal (q)))";
  const LoadResult r = load_pddl_text(kPairDomain, "d.pddl", problem, "a-problem-file-with-a-long-name.pddl");
  ASSERT_FALSE(r.domain);
  ASSERT_EQ(r.diagnostics.size(), kMaxPddlDiagnostics + 1);
  EXPECT_NE(r.diagnostics.front().message.find("expected a ground atom"), std::string::npos);
  EXPECT_EQ(r.diagnostics.back().message, "... and " + std::to_string(n - kMaxPddlDiagnostics) + " more errors");
  EXPECT_EQ(r.diagnostics.back().str().rfind("a-problem-file-with-a-long-name.pddl: error: ", 0), 0u);
  EXPECT_TRUE(r.diagnostics.front().loc.file.shares(r.diagnostics[50].loc.file));
}

// The s-expression tree is one array of 8-byte nodes, a list's elements side by side in it, so a
// file of one-letter atoms costs a small multiple of its size (bench/planner/pddl_reader_scale.sh).
TEST(PddlScale, ATreeIsOneArrayOfSmallNodesWithEachListsElementsSideBySide) {
  static_assert(sizeof(pddl::SExpr) == 8, "a node is two 32-bit words");
  const std::string text = "(define (Problem P) (:init (at a b) (at c d) x))";
  pddl::Tree tree;
  std::vector<Diagnostic> diags;
  ASSERT_TRUE(pddl::parse_sexpr(text, "p.pddl", tree, diags));
  const pddl::SExpr& root = tree.root();
  ASSERT_EQ(root.items.size(), 3u);
  EXPECT_EQ(&root.items[1], &root.items[0] + 1);
  const pddl::SExpr& init = root.items[2];
  ASSERT_EQ(init.items.size(), 4u);
  EXPECT_EQ(init.items.end() - init.items.begin(), 4);
  EXPECT_EQ(&init.items[3], &init.items[0] + 3);
  EXPECT_EQ(init.items[2].items[1].atom, "c");
  EXPECT_EQ(root.items[1].items[1].atom, "p");  // lowercased
  EXPECT_TRUE(init.items[3].items.empty());
  EXPECT_EQ(init.items[1].atom.size(), 0u);  // a list's atom is empty

  // Past the first windows of the array (detail::kWindow nodes each): every element still in
  // its place, in lists long and short.
  std::string big = "(define (flat";
  const int n = 150000;
  for (int i = 0; i < n; ++i) big += " a" + std::to_string(i);
  big += ")";
  for (int i = 0; i < n; ++i) big += " (x b" + std::to_string(i) + ")";
  big += ")";
  ASSERT_TRUE(pddl::parse_sexpr(big, "big.pddl", tree, diags));
  const pddl::SExpr& flat = tree.root().items[1];
  ASSERT_EQ(flat.items.size(), static_cast<std::size_t>(n + 1));
  int wrong = 0, seen = 0;
  for (int i = 0; i < n; ++i) wrong += flat.items[bt::to_index(i) + 1].atom != "a" + std::to_string(i);
  for (const pddl::SExpr& e : tree.root().items) {
    if (!e.has_head("x")) continue;
    wrong += e.items.size() != 2 || e.items[1].atom != "b" + std::to_string(seen);
    ++seen;
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(seen, n);
  EXPECT_EQ(static_cast<SourceLoc>(tree.root().end).column, static_cast<int>(big.size()));
}

// Lines and columns are computed from byte offsets when asked for: the same numbers the lexer
// gave when it counted them per token (a byte order mark and a '\r' as before, a tab one column).
TEST(PddlScale, LocationsComputedOnDemandCountAsTheLexerDid) {
  const std::string text = "\xEF\xBB\xBF(define ; (comment\r\n\t(DOMAIN d?x) \n\n  (:a\n b)\n)";
  pddl::Tree tree;
  std::vector<Diagnostic> diags;
  ASSERT_TRUE(pddl::parse_sexpr(text, "d.pddl", tree, diags));
  const pddl::SExpr& root = tree.root();
  auto at = [](const SourceLoc& l) { return std::to_string(l.line) + ":" + std::to_string(l.column); };
  EXPECT_EQ(at(root.loc), "1:1");  // the byte order mark is not a column
  EXPECT_EQ(at(root.items[0].loc), "1:2");
  const pddl::SExpr& header = root.items[1];
  EXPECT_EQ(at(header.loc), "2:2");
  ASSERT_EQ(header.items.size(), 3u);  // "d?x" is d ?x
  EXPECT_EQ(header.items[2].atom, "?x");
  EXPECT_EQ(at(header.items[2].loc), "2:11");
  EXPECT_EQ(at(header.end), "2:13");
  EXPECT_EQ(at(root.items[2].items[1].loc), "5:2");
  EXPECT_EQ(at(root.items[2].end), "5:3");
  EXPECT_EQ(at(root.end), "6:1");
  EXPECT_TRUE(static_cast<SourceLoc>(root.loc).file.shares(FileName("d.pddl")));

  // The errors of the lexer itself keep their places.
  auto first_error = [](const std::string& t) {
    pddl::Tree tr;
    std::vector<Diagnostic> d;
    EXPECT_FALSE(pddl::parse_sexpr(t, "x.pddl", tr, d));
    return d.empty() ? std::string() : d.front().str();
  };
  EXPECT_EQ(first_error("(a\n  (b\n"),
            "x.pddl:2:3: error: '(' is never closed: a ')' is missing at the end or inside it");
  EXPECT_EQ(first_error("(a)\r\n  ; c\n x"),
            "x.pddl:3:2: error: unexpected text after the closing ')' of the definition: the definition opened at "
            "1:1 was closed by the ')' at 1:3 (one ')' too many before it?)");
  EXPECT_EQ(first_error("\n\n Hello (a)"), "x.pddl:3:2: error: expected '(' to start the definition, found 'hello'");
  EXPECT_EQ(first_error(" ; only\n"), "x.pddl:1:1: error: empty PDDL file: expected (define ...)");
}

// The first error of the problem `(:goal (pp o TOKEN))` against kPairDomain's one object.
std::string goal_error(const std::string& token) {
  const std::string problem = "(define (problem p) (:domain d) (:objects o) (:init) (:goal (pp o " + token + ")))";
  const LoadResult r = load_pddl_text(kPairDomain, "d.pddl", problem, "p.pddl");
  EXPECT_FALSE(r.domain);
  return r.diagnostics.empty() ? "" : r.diagnostics.front().message;
}

TEST(PddlScale, BadTokensAreQuotedCutAndEscaped) {
  // An ESC sequence that would clear the terminal, and a NUL.
  std::string m = goal_error(std::string("x\x1b[2J") + '\0' + "y");
  EXPECT_EQ(m, "unknown object 'x\\x1b[2j\\x00y'");
  // Bytes that are not UTF-8 are escaped; valid UTF-8 stays as it is.
  m = goal_error("caf\xc3\xa9\xff\xfe");
  EXPECT_EQ(m, "unknown object 'caf\xc3\xa9\\xff\\xfe'");
  // A 1 MiB name gives a short line.
  m = goal_error(std::string(1 << 20, 'z'));
  EXPECT_LT(m.size(), 200u);
  EXPECT_NE(m.find("zzz...'"), std::string::npos) << m;
  // Outside quotes too: an unknown section keyword.
  const LoadResult r = load_pddl_text("(define (domain d) (:bogus\x1b[2J))", "d.pddl",
                                      "(define (problem p) (:domain d) (:goal (and)))", "p.pddl");
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics.front().message.find('\x1b'), std::string::npos) << r.diagnostics.front().message;
  EXPECT_NE(r.diagnostics.front().message.find(":bogus\\x1b[2j"), std::string::npos) << r.diagnostics.front().message;
}

}  // namespace
}  // namespace btforge::model
