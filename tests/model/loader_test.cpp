// One test per validation error: the exact line and column of the offending token and a
// fragment of the message. Columns are 1-based; first_error_is also checks that the source
// shows the expected token at that column, so a wrong expectation cannot pass silently.
#include <gtest/gtest.h>

#include <utility>

#include "btforge/bt/genome.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/yaml_section.hpp"
#include "tests/model/test_util.hpp"

namespace btforge::model {
namespace {

using testing::base_text;
using testing::first_error_is;
using testing::with_extra;
using testing::with_line;

TEST(Loader, BaseDomainLoadsWithoutDiagnostics) {
  const LoadResult r = load_domain_text(base_text(), "d.yaml");
  ASSERT_TRUE(r.domain.has_value());
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.front().str();
  const Domain& d = *r.domain;
  EXPECT_EQ(d.name, "t");
  EXPECT_EQ(d.file, "d.yaml");
  ASSERT_EQ(d.objects.size(), 3u);
  EXPECT_EQ(d.objects[2].name, "table");
  ASSERT_EQ(d.types.size(), 3u);
  const TypeId support = *d.find_type("support");
  ASSERT_EQ(d.type(support).objects.size(), 3u);
  EXPECT_TRUE(d.is_of_type(*d.find_object("table"), support));
  EXPECT_FALSE(d.is_of_type(*d.find_object("table"), *d.find_type("block")));
  ASSERT_EQ(d.predicates.size(), 4u);
  EXPECT_TRUE(d.predicates[3].params.empty());
  ASSERT_EQ(d.actions.size(), 2u);
  const ActionTemplate& pick = d.actions[0];
  EXPECT_EQ(pick.param_names, (std::vector<std::string>{"x", "s"}));  // file order, not sorted
  ASSERT_EQ(pick.pre.size(), 3u);
  EXPECT_EQ(pick.pre[2].predicate, *d.find_predicate("on"));
  ASSERT_EQ(pick.pre[2].args.size(), 2u);
  EXPECT_TRUE(pick.pre[2].args[1].is_param);
  EXPECT_EQ(pick.pre[2].args[1].index, 1);
  EXPECT_EQ(pick.pre[2].loc.line, 14);
  EXPECT_EQ(pick.pre[2].loc.column, 33);
  EXPECT_EQ(pick.duration_ticks, 1);
  ASSERT_EQ(d.init.size(), 5u);
  EXPECT_EQ(d.atom_name(d.init[2]), "on(b,a)");
  EXPECT_EQ(d.atom_name(d.init[0]), "hand_empty");
  ASSERT_EQ(d.goal.size(), 1u);
  EXPECT_EQ(d.goal[0].loc.line, 23);
  EXPECT_EQ(d.goal[0].loc.column, 8);
  EXPECT_FALSE(d.find_action("push").has_value());
  EXPECT_EQ(d.find_action("place"), 1);
}

TEST(Loader, ReservedNames) {
  for (const char* n : {"s", "f", "p", "p2", "p10", "sm", "fm", "p0"}) EXPECT_TRUE(bt::is_reserved_genome_word(n)) << n;
  for (const char* n : {"", "sp", "pick", "p2a", "fmx", "S", "place"})
    EXPECT_FALSE(bt::is_reserved_genome_word(n)) << n;
}

// ----- YAML and sections ----------------------------------------------------------------------

TEST(LoaderErrors, YamlSyntax) {
  EXPECT_TRUE(first_error_is(with_line(9, "  holding: block: x"), 9, 17, ":", "YAML syntax error"));
}

// A message that quotes a raw byte of the input shows it as \xNN (docs/commands.md): a control
// byte, or the first byte of a character the message cut in half; whole characters stay.
TEST(LoaderErrors, RawBytesInMessagesAreEscaped) {
  const Diagnostic d{Severity::Error, {}, std::string("bad \x16 and '\xc3' but caf\xc3\xa9\nnext")};
  EXPECT_EQ(d.str(), "error: bad \\x16 and '\\xc3' but caf\xc3\xa9\nnext");
  const LoadResult r = load_domain_text(std::string("domain: \"a\\\x16\"\n"), "d.yaml");
  ASSERT_FALSE(r.diagnostics.empty());
  const std::string shown = r.diagnostics[0].str();
  EXPECT_EQ(shown.find('\x16'), std::string::npos) << shown;
  EXPECT_NE(shown.find("\\x16"), std::string::npos) << shown;
}

// yaml-cpp reads a NUL as the start of an escape ("\0f" echoed as a form feed, "\0h" an unknown
// escape): the loader names the NUL itself, at its place, and shows it as \x00.
TEST(LoaderErrors, NulByteIsNamedAtItsPlace) {
  for (const char* tail : {"free", "xyz", "h"}) {
    const std::string text = with_line(14, std::string("    pre: [hand_empty, clear(x), on(x, s") + '\0' + tail + ")]");
    EXPECT_TRUE(first_error_is(text, 14, 40, std::string(1, '\0'), "NUL byte (\\x00)")) << tail;
    const LoadResult r = load_domain_text(text, "d.yaml");
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_NE(r.diagnostics[0].str().find(std::string("'s\\x00") + tail + ")'"), std::string::npos)
        << r.diagnostics[0].str();
    EXPECT_EQ(r.diagnostics[0].str().find("escape"), std::string::npos) << r.diagnostics[0].str();
  }
}

// An image or an archive named as a domain is said to be one, not read as YAML escapes.
TEST(LoaderErrors, BinaryFileIsNotText) {
  const std::string png = std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\x0f\x1f", 20) + "\n  a: b\n";
  const std::string gz = std::string("\x1f\x8b\x08\x08n\xff,k\0\x03warehouse.yaml\0\x9d", 26);
  std::string odd = "k: ";
  for (int i = 0; i < 200; ++i) odd += static_cast<char>(i % 7 == 0 ? 0 : 0x80 + i % 64);
  for (const auto& [text, kind] : {std::pair{png, "a PNG image"}, {gz, "gzip data"}, {odd, "binary data"}}) {
    const LoadResult r = load_domain_text(text, "d.yaml");
    ASSERT_EQ(r.diagnostics.size(), 1u) << kind;
    EXPECT_EQ(r.diagnostics[0].str(), std::string("d.yaml: error: binary content (") + kind +
                                          "), not a text file: a domain is a YAML text file");
  }
}

// Tools read FILE:LINE:COL from the start of a line, so a file name keeps the diagnostic on one
// line: its line breaks, control bytes and stray bytes are shown as \xNN.
TEST(LoaderErrors, RawBytesInFileNamesAreEscaped) {
  const Diagnostic d{Severity::Error, SourceLoc{FileName("odd/nl\nname\xff\x1b.yaml"), 3, 7}, "bad"};
  EXPECT_EQ(d.str(), "odd/nl\\x0aname\\xff\\x1b.yaml:3:7: error: bad");
}

TEST(LoaderErrors, EmptyFile) {
  const LoadResult r = load_domain_text("", "d.yaml");
  ASSERT_FALSE(r.domain);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].str().rfind("d.yaml:1:1: error: empty domain file", 0), 0u) << r.diagnostics[0].str();
}

TEST(LoaderErrors, RootNotAMap) {
  EXPECT_TRUE(first_error_is("# a list\n- domain\n- types\n", 2, 1, "-", "must be a map of sections"));
}

TEST(LoaderErrors, MissingRequiredSection) {
  auto lines = testing::base_lines();
  lines.pop_back();  // no goal
  EXPECT_TRUE(first_error_is(testing::join_lines(lines), 1, 1, "domain", "missing required section 'goal'"));
}

TEST(LoaderErrors, MisspeltSectionSuggestsClosest) {
  const std::string text = with_line(6, "predicats:");
  EXPECT_TRUE(first_error_is(text, 6, 1, "predicats", "did you mean 'predicates'?"));
  // Read as the section it was meant to be: no cascade of "missing" or "unknown predicate".
  const LoadResult r = load_domain_text(text, "d.yaml");
  int errors = 0;
  for (const auto& d : r.diagnostics) errors += d.severity == Severity::Error;
  EXPECT_EQ(errors, 1);
}

TEST(LoaderErrors, UnknownSection) {
  EXPECT_TRUE(first_error_is(with_extra("extras: 3\n"), 24, 1, "extras", "unknown section 'extras'"));
}

TEST(LoaderErrors, DuplicateSection) {
  EXPECT_TRUE(first_error_is(with_extra("goal: [on(b, a)]\n"), 24, 1, "goal", "duplicate section 'goal'"));
}

TEST(LoaderErrors, DomainNameMustBeScalar) {
  EXPECT_TRUE(first_error_is(with_line(1, "domain: [t]"), 1, 9, "[", "'domain' must be the domain's name"));
}

// The name goes into plot scripts, reports and terminals: a newline there ran shell commands
// through gnuplot. It is a name like any other, and the refused value is echoed inert.
TEST(LoaderErrors, DomainNameMustBeAName) {
  EXPECT_TRUE(first_error_is(with_line(1, "domain: \"gp\\n!touch PWNED\\n#\""), 1, 9, "\"",
                             "invalid domain name 'gp\\x0a!touch PWNED\\x0a#'"));
  EXPECT_TRUE(first_error_is(with_line(1, "domain: \"a'b\""), 1, 9, "\"", "invalid domain name"));
  EXPECT_TRUE(first_error_is(with_line(1, "domain: </script>"), 1, 9, "<", "invalid domain name"));
  EXPECT_TRUE(first_error_is(with_line(1, "domain: \"\\e[2J\""), 1, 9, "\"", "invalid domain name '\\x1b[2J'"));
}

// ----- wrong node kinds -----------------------------------------------------------------------

TEST(LoaderErrors, MapWhereListExpectedInInit) {
  EXPECT_TRUE(first_error_is(with_line(22, "init: {hand_empty: 1}"), 22, 7, "{", "must be a list of literals"));
}

TEST(LoaderErrors, ListWhereMapExpectedInTypes) {
  auto lines = testing::base_lines();
  lines[1] = "types: [block]";
  for (std::size_t i = 2; i < 5; ++i) lines[i] = "# no types";
  EXPECT_TRUE(first_error_is(testing::join_lines(lines), 2, 8, "[", "'types' must be a map"));
}

TEST(LoaderErrors, ScalarWhereListExpectedInPredicate) {
  EXPECT_TRUE(first_error_is(with_line(9, "  holding: block"), 9, 12, "block", "must list its parameter types"));
}

TEST(LoaderErrors, ScalarWhereMapExpectedInParams) {
  EXPECT_TRUE(first_error_is(with_line(13, "    params: x"), 13, 13, "x", "must map parameter names to types"));
}

TEST(LoaderErrors, ListItemThatIsAMap) {
  EXPECT_TRUE(
      first_error_is(with_line(15, "    add: [holding(x), {clear: s}]"), 15, 23, "{", "must be a literal such as"));
}

TEST(LoaderErrors, ActionBodyNotAMap) {
  auto lines = testing::base_lines();
  lines[11] = "  pick: [x]";
  for (std::size_t i = 12; i < 16; ++i) lines[i] = "  # no body";
  EXPECT_TRUE(first_error_is(testing::join_lines(lines), 12, 9, "[", "action 'pick' must be a map"));
}

TEST(LoaderErrors, UnknownActionKeySuggests) {
  EXPECT_TRUE(first_error_is(with_line(14, "    prec: [hand_empty]"), 14, 5, "prec",
                             "unknown key 'prec' in action 'pick'; did you mean 'pre'?"));
}

// ----- unknown names --------------------------------------------------------------------------

TEST(LoaderErrors, UnknownPredicateInAction) {
  EXPECT_TRUE(first_error_is(with_line(14, "    pre: [hand_empty, clearr(x), on(x, s)]"), 14, 23, "clearr",
                             "unknown predicate 'clearr'; did you mean 'clear'?"));
}

TEST(LoaderErrors, ActionUsedAsPredicate) {
  EXPECT_TRUE(first_error_is(with_line(19, "    pre: [holding(x), pick(x, s)]"), 19, 23, "pick",
                             "'pick' is an action, not a predicate"));
}

TEST(LoaderErrors, UnknownTypeInPredicate) {
  EXPECT_TRUE(first_error_is(with_line(7, "  on: [block, suport]"), 7, 15, "suport",
                             "unknown type 'suport'; did you mean 'support'?"));
}

TEST(LoaderErrors, ObjectUsedAsType) {
  EXPECT_TRUE(first_error_is(with_line(8, "  clear: [table]"), 8, 11, "table", "'table' is an object, not a type"));
}

TEST(LoaderErrors, UnknownTypeInParams) {
  EXPECT_TRUE(first_error_is(with_line(13, "    params: {x: blok, s: support}"), 13, 17, "blok",
                             "unknown type 'blok'; did you mean 'block'?"));
}

TEST(LoaderErrors, UnknownObjectInInit) {
  EXPECT_TRUE(first_error_is(with_line(22, "init: [hand_empty, on(a, tabel), on(b, a), clear(b), clear(table)]"), 22,
                             26, "tabel", "unknown object 'tabel' in init; did you mean 'table'?"));
}

TEST(LoaderErrors, UnknownParameterInAction) {
  EXPECT_TRUE(first_error_is(with_line(14, "    pre: [hand_empty, clear(x), on(x, q)]"), 14, 39, "q",
                             "unknown parameter or object 'q' in action 'pick'"));
}

TEST(LoaderErrors, TypeUsedAsArgument) {
  EXPECT_TRUE(
      first_error_is(with_line(15, "    add: [holding(block), clear(s)]"), 15, 19, "block", "'block' is a type"));
}

// ----- arity and types ------------------------------------------------------------------------

TEST(LoaderErrors, TooFewArguments) {
  EXPECT_TRUE(first_error_is(with_line(20, "    add: [on(x), hand_empty]"), 20, 11, "on",
                             "wrong arity: 'on' takes 2 arguments, got 1"));
}

TEST(LoaderErrors, TooManyArgumentsPointsAtTheFirstExtra) {
  EXPECT_TRUE(first_error_is(with_line(23, "goal: [on(a, b, table)]"), 23, 17, "table",
                             "wrong arity: 'on' takes 2 arguments, got 3"));
}

TEST(LoaderErrors, ArgumentsToANullaryPredicate) {
  EXPECT_TRUE(first_error_is(with_line(22, "init: [hand_empty(a), on(a, table), on(b, a), clear(b), clear(table)]"), 22,
                             19, "a", "'hand_empty' takes 0 arguments, got 1"));
}

TEST(LoaderErrors, ParameterTypeMismatch) {
  // s is a support; holding wants a block.
  EXPECT_TRUE(
      first_error_is(with_line(15, "    add: [holding(s), clear(s)]"), 15, 19, "s",
                     "type mismatch: parameter 's' is a 'support' but argument 1 of 'holding' must be a 'block'"));
}

TEST(LoaderErrors, ObjectTypeMismatchInGoal) {
  EXPECT_TRUE(first_error_is(with_line(23, "goal: [on(table, b)]"), 23, 11, "table",
                             "type mismatch: object 'table' is not a 'block'"));
}

TEST(LoaderErrors, ConstantTypeMismatchInAction) {
  EXPECT_TRUE(first_error_is(with_line(16, "    del: [hand_empty, on(table, s)]"), 16, 26, "table",
                             "type mismatch: object 'table' is not a 'block'"));
}

// ----- names ----------------------------------------------------------------------------------

TEST(LoaderErrors, NameUsedForPredicateAndAction) {
  EXPECT_TRUE(
      first_error_is(with_line(17, "  holding:"), 17, 3, "holding", "'holding' names both a predicate and an action"));
}

TEST(LoaderErrors, ReservedPredicateName) {
  EXPECT_TRUE(first_error_is(with_line(10, "  p2: []"), 10, 3, "p2", "reserved by the genome syntax"));
}

// The reserved name is the one error: its uses are read as the predicate, not reported again as
// "unknown predicate" at every literal.
TEST(LoaderErrors, ReservedPredicateNameIsReportedOnce) {
  std::string text = base_text();
  for (std::size_t at = text.find("hand_empty"); at != std::string::npos; at = text.find("hand_empty", at))
    text.replace(at, 10, "p2");
  const LoadResult r = load_domain_text(text, "d.yaml");
  ASSERT_EQ(r.diagnostics.size(), 1U) << r.diagnostics.back().str();
  EXPECT_NE(r.diagnostics[0].message.find("reserved by the genome syntax"), std::string::npos);
}

TEST(LoaderErrors, ReservedActionName) {
  EXPECT_TRUE(first_error_is(with_line(17, "  sm:"), 17, 3, "sm", "reserved by the genome syntax"));
}

TEST(LoaderErrors, DuplicatePredicate) {
  EXPECT_TRUE(first_error_is(with_line(9, "  clear: [block]"), 9, 3, "clear", "duplicate predicate 'clear'"));
}

TEST(LoaderErrors, DuplicateAction) {
  EXPECT_TRUE(first_error_is(with_line(17, "  pick:"), 17, 3, "pick", "duplicate action 'pick'"));
}

TEST(LoaderErrors, DuplicateType) {
  EXPECT_TRUE(first_error_is(with_line(4, "  block: [table]"), 4, 3, "block", "duplicate type 'block'"));
}

TEST(LoaderErrors, DuplicateParameter) {
  EXPECT_TRUE(first_error_is(with_line(13, "    params: {x: block, x: support}"), 13, 24, "x",
                             "duplicate parameter 'x' in action 'pick'"));
}

TEST(LoaderErrors, ObjectListedTwiceInAType) {
  EXPECT_TRUE(first_error_is(with_line(3, "  block: [a, b, a]"), 3, 17, "a", "'a' is listed twice in type 'block'"));
}

TEST(LoaderErrors, InvalidName) {
  EXPECT_TRUE(first_error_is(with_line(3, "  block: [a, b, \"c d\"]"), 3, 17, "\"c d\"", "invalid object name 'c d'"));
}

TEST(LoaderErrors, TypeCycle) {
  // Found while flattening place: support lists place, which is being flattened.
  EXPECT_TRUE(first_error_is(with_line(4, "  place: [table, support]"), 5, 20, "place",
                             "type 'place' is part of a cycle: place -> support -> place"));
}

// ----- literal syntax -------------------------------------------------------------------------

TEST(LoaderErrors, UnclosedParenthesisPointsAtIt) {
  EXPECT_TRUE(first_error_is(with_line(19, "    pre: [holding(x), clear(s]"), 19, 28, "(",
                             "unbalanced parentheses in literal 'clear(s': '(' is never closed"));
}

TEST(LoaderErrors, UnclosedParenthesisDoesNotSwallowTheNextLiteral) {
  const std::string text = with_line(14, "    pre: [hand_empty, clear(x, on(x, s)]");
  EXPECT_TRUE(first_error_is(text, 14, 28, "(", "unbalanced parentheses"));
}

TEST(LoaderErrors, ExtraClosingParenthesis) {
  EXPECT_TRUE(first_error_is(with_line(15, "    add: [holding(x)), clear(s)]"), 15, 21, ")", "')' without '('"));
}

TEST(LoaderErrors, NestedParentheses) {
  EXPECT_TRUE(first_error_is(with_line(15, "    add: [holding(on(x)), clear(s)]"), 15, 21, "(", "nested parentheses"));
}

TEST(LoaderErrors, UnexpectedCharacter) {
  EXPECT_TRUE(first_error_is(with_line(23, "goal: [\"on(a; b)\"]"), 23, 13, ";", "unexpected character ';'"));
}

TEST(LoaderErrors, MissingArgument) {
  EXPECT_TRUE(first_error_is(with_line(23, "goal: [\"on(a,,b)\"]"), 23, 14, ",", "missing argument"));
}

// ----- positions inside scalars ---------------------------------------------------------------

TEST(LoaderErrors, DoubleQuotedLiteralColumnIsInsideTheQuotes) {
  EXPECT_TRUE(first_error_is(with_line(14, "    pre: [hand_empty, clear(x), \"on(x, q)\"]"), 14, 40, "q",
                             "unknown parameter or object 'q'"));
}

TEST(LoaderErrors, SingleQuotedLiteralColumnIsInsideTheQuotes) {
  EXPECT_TRUE(first_error_is(with_line(23, "goal: ['on(a, zz)']"), 23, 15, "zz", "unknown object 'zz'"));
}

TEST(LoaderErrors, BlockListLiteralColumn) {
  EXPECT_TRUE(first_error_is(with_line(23, "goal:\n  - on(a, b)\n  - on(b, qq)"), 25, 11, "qq", "unknown object 'qq'"));
}

// ----- ground literals ------------------------------------------------------------------------

TEST(LoaderErrors, InitLiteralNotGround) {
  EXPECT_TRUE(first_error_is(with_line(22, "init: [hand_empty, on(x, table), on(b, a), clear(b), clear(table)]"), 22,
                             23, "x", "init literal 'on(x, table)' is not ground: 'x' is a parameter name"));
}

TEST(LoaderErrors, GoalLiteralNotGround) {
  EXPECT_TRUE(first_error_is(with_line(23, "goal: [on(a, s)]"), 23, 14, "s", "goal literal 'on(a, s)' is not ground"));
}

TEST(LoaderErrors, GoalLiteralWithATypeIsNotGround) {
  EXPECT_TRUE(
      first_error_is(with_line(23, "goal: [on(block, b)]"), 23, 11, "block", "'block' is a type, not an object"));
}

// ----- numbers --------------------------------------------------------------------------------

TEST(LoaderErrors, ProbabilityOutOfRange) {
  EXPECT_TRUE(first_error_is(with_extra("disturbances:\n  drop_probability: 1.5\n"), 25, 21, "1.5",
                             "drop_probability is a probability and must lie in [0, 1]"));
}

TEST(LoaderErrors, ProbabilityNotANumber) {
  EXPECT_TRUE(first_error_is(with_extra("disturbances: {knock_probability: high}\n"), 24, 35, "high",
                             "knock_probability must be a number"));
}

TEST(LoaderErrors, UnknownDisturbanceSuggests) {
  EXPECT_TRUE(first_error_is(with_extra("disturbances: {drop_probabilty: 0.1}\n"), 24, 16, "drop_probabilty",
                             "did you mean 'drop_probability'?"));
}

TEST(LoaderErrors, NegativeCostWeight) {
  EXPECT_TRUE(first_error_is(with_extra("cost:\n  per_node: -0.1\n"), 25, 13, "-0.1", "must not be negative"));
}

TEST(LoaderErrors, DurationZero) {
  EXPECT_TRUE(first_error_is(with_line(16, "    del: [hand_empty, on(x, s)]\n    duration: 0"), 17, 15, "0",
                             "duration of action 'pick' must be a whole number of ticks from 1 to 1000000000"));
}

TEST(LoaderErrors, DurationNotAnInteger) {
  EXPECT_TRUE(first_error_is(with_line(16, "    del: [hand_empty, on(x, s)]\n    duration: 1.5"), 17, 15, "1.5",
                             "whole number of ticks"));
}

// ----- collecting, ordering, never throwing ---------------------------------------------------

TEST(Loader, CollectsSeveralErrorsInFileOrder) {
  auto lines = testing::base_lines();
  lines[6] = "  on: [block, suport]";                       // 7:15
  lines[13] = "    pre: [hand_empty, clear(x), on(x, q)]";  // 14:39
  lines[22] = "goal: [on(a, zz)]";                          // 23:14
  const LoadResult r = load_domain_text(testing::join_lines(lines), "d.yaml");
  ASSERT_FALSE(r.domain);
  std::vector<std::pair<int, int>> at;
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error) at.emplace_back(d.loc.line, d.loc.column);
  EXPECT_EQ(at, (std::vector<std::pair<int, int>>{{7, 15}, {14, 39}, {23, 14}}));
}

TEST(Loader, DiagnosticStrFormat) {
  const LoadResult r = load_domain_text(with_line(23, "goal: [on(a, zz)]"), "dir/d.yaml");
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].str(), "dir/d.yaml:23:14: error: unknown object 'zz' in goal");
}

TEST(Loader, MissingFileIsAnErrorNotAThrow) {
  const LoadResult r = load_domain_file("/nonexistent/dir/domain.yaml");
  EXPECT_FALSE(r.domain);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_NE(r.diagnostics[0].message.find("cannot open"), std::string::npos);
}

// ----- warnings -------------------------------------------------------------------------------

TEST(LoaderWarnings, UnusedPredicateWarnsAndLoads) {
  const LoadResult r = load_domain_text(with_line(10, "  hand_empty: []\n  broken: [block]"), "d.yaml");
  ASSERT_TRUE(r.domain.has_value());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Warning);
  EXPECT_EQ(r.diagnostics[0].loc.line, 11);
  EXPECT_EQ(r.diagnostics[0].loc.column, 3);
  EXPECT_NE(r.diagnostics[0].message.find("predicate 'broken' is never used"), std::string::npos);
}

TEST(LoaderWarnings, UnusedParameterWarns) {
  const LoadResult r = load_domain_text(with_line(18, "    params: {x: block, s: support, t: place}"), "d.yaml");
  ASSERT_TRUE(r.domain.has_value());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Warning);
  EXPECT_EQ(r.diagnostics[0].loc.line, 18);
  EXPECT_EQ(r.diagnostics[0].loc.column, 36);
  EXPECT_NE(r.diagnostics[0].message.find("parameter 't' of action 'place' is never used"), std::string::npos);
}

// ----- optional sections ----------------------------------------------------------------------

TEST(Loader, OptionalSectionsAreRead) {
  const LoadResult r =
      load_domain_text(with_extra("disturbances: {drop_probability: 0.25, action_failure_probability: 0}\n"
                                  "cost: {per_node: 0.5, timeout: 7}\n"
                                  "physics:\n  brick: {size: [31.8, 31.8, 19.2]}\n"
                                  "ga: {population: 20}\n"),
                       "d.yaml");
  ASSERT_TRUE(r.domain.has_value()) << r.diagnostics.front().str();
  EXPECT_DOUBLE_EQ(r.domain->disturbances.drop_probability, 0.25);
  EXPECT_DOUBLE_EQ(r.domain->disturbances.knock_probability, 0.0);
  EXPECT_DOUBLE_EQ(r.domain->cost.per_node, 0.5);
  EXPECT_DOUBLE_EQ(r.domain->cost.timeout, 7.0);
  EXPECT_DOUBLE_EQ(r.domain->cost.per_millimetre, 1.0);
  ASSERT_TRUE(yaml_of(r.domain->physics).IsMap());
  EXPECT_EQ(yaml_of(r.domain->physics)["brick"]["size"][2].as<double>(), 19.2);
  EXPECT_EQ(yaml_of(r.domain->physics).Mark().line, 26);  // marks kept for the physics module's errors
  ASSERT_TRUE(yaml_of(r.domain->ga).IsMap());
  EXPECT_EQ(yaml_of(r.domain->ga)["population"].as<int>(), 20);
}

TEST(Loader, DurationIsRead) {
  const LoadResult r = load_domain_text(with_line(16, "    del: [hand_empty, on(x, s)]\n    duration: 4"), "d.yaml");
  ASSERT_TRUE(r.domain.has_value());
  EXPECT_EQ(r.domain->actions[0].duration_ticks, 4);
  EXPECT_EQ(r.domain->actions[1].duration_ticks, 1);
}

TEST(Loader, UnionsFlattenInFileOrderWithoutDuplicates) {
  const LoadResult r =
      load_domain_text(with_line(5, "  support: [place, block]\n  thing: [support, a, block]"), "d.yaml");
  ASSERT_TRUE(r.domain.has_value()) << r.diagnostics.front().str();
  const Domain& d = *r.domain;
  auto names = [&](const char* type) {
    std::vector<std::string> out;
    for (ObjectId o : d.type(*d.find_type(type)).objects) out.push_back(d.object(o).name);
    return out;
  };
  EXPECT_EQ(names("support"), (std::vector<std::string>{"table", "a", "b"}));
  EXPECT_EQ(names("thing"), (std::vector<std::string>{"table", "a", "b"}));
}

TEST(Loader, BlockStyleLiteralsAndQuotedLiterals) {
  const LoadResult r = load_domain_text(with_line(23, "goal:\n  - on(a, b)\n  - \"clear(a)\""), "d.yaml");
  ASSERT_TRUE(r.domain.has_value());
  ASSERT_EQ(r.domain->goal.size(), 2u);
  EXPECT_EQ(r.domain->atom_name(r.domain->goal[1]), "clear(a)");
  EXPECT_EQ(r.domain->goal[1].loc.column, 6);
}

}  // namespace
}  // namespace btforge::model

namespace btforge::model {
namespace {

TEST(Loader, MissingPredicatesSectionDoesNotCascade) {
  auto lines = testing::base_lines();
  for (std::size_t i = 5; i < 10; ++i) lines[i] = "# no predicates";
  const LoadResult r = load_domain_text(testing::join_lines(lines), "d.yaml");
  ASSERT_FALSE(r.domain);
  ASSERT_EQ(r.diagnostics.size(), 1u) << r.diagnostics.back().str();
  EXPECT_EQ(r.diagnostics[0].message, "missing required section 'predicates'");
}

TEST(Loader, BrokenTypesSectionDoesNotCascade) {
  auto lines = testing::base_lines();
  lines[1] = "types: block";
  for (std::size_t i = 2; i < 5; ++i) lines[i] = "# no types";
  const LoadResult r = load_domain_text(testing::join_lines(lines), "d.yaml");
  ASSERT_FALSE(r.domain);
  ASSERT_EQ(r.diagnostics.size(), 1u) << r.diagnostics.back().str();
  EXPECT_EQ(r.diagnostics[0].loc.line, 2);
  EXPECT_EQ(r.diagnostics[0].loc.column, 8);
}

// ----- session 14: one error for one mistake -------------------------------------------------------

const char kLab[] =
    "domain: lab\ntypes:\n  robot: [r]\n  room: [a, b]\npredicates:\n  at: [robot, room]\n  lit: [room]\n"
    "actions:\n  go:\n    params: {x: robot, f: room, t: room}\n    pre: [at(x, f)]\n    add: [at(x, t)]\n"
    "    del: [at(x, f)]\n  light:\n    params: {x: robot, p: room}\n    pre: [at(x, p)]\n    add: [lit(p)]\n"
    "init: [at(r, a)]\ngoal: [lit(b)]\n";

std::string all_messages(const LoadResult& r) {
  std::string all;
  for (const auto& d : r.diagnostics) all += d.str() + "\n";
  return all;
}

std::string lab_with(const std::string& from, const std::string& to) {
  std::string text = kLab;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A quantifier's variable named like a parameter is one error: its own uses read it, of no
// type, and are no type mismatch against the parameter's type.
TEST(LoaderErrors, AShadowingVariableIsOneError) {
  const LoadResult r =
      load_domain_text(lab_with("pre: [at(x, f)]", "pre: [at(x, f), {forall: {x: room}, pre: [lit(x)]}]"), "d.yaml");
  EXPECT_EQ(all_messages(r),
            "d.yaml:11:31: error: variable 'x' of action 'go' has the name of parameter 'x' of the action (10:14); "
            "give it a name of its own\n");
}

// An object named like the type that lists it is no cycle of one type.
TEST(LoaderErrors, ATypeThatListsItselfIsNamedAsSuch) {
  const LoadResult r = load_domain_text(lab_with("room: [a, b]", "room: [a, b, room]"), "d.yaml");
  EXPECT_EQ(all_messages(r),
            "d.yaml:4:16: error: type 'room' lists itself: a type cannot contain itself, and an object cannot take "
            "the name of a type\n");
}

// The article goes by the type's name: "must be an 'item'".
TEST(LoaderErrors, ATypeMismatchTakesTheArticleOfTheTypesName) {
  const std::string text = lab_with("  room: [a, b]\npredicates:\n  at: [robot, room]\n  lit: [room]\n",
                                    "  room: [a, b]\n  item: [i]\npredicates:\n  at: [robot, room]\n  lit: [room]\n"
                                    "  held: [item]\n");
  const std::string edited_text = text.substr(0, text.rfind("pre: [at(x, p)]")) + "pre: [held(p)]" +
                                  text.substr(text.rfind("pre: [at(x, p)]") + std::string("pre: [at(x, p)]").size());
  EXPECT_EQ(all_messages(load_domain_text(edited_text, "d.yaml")),
            "d.yaml:17:14: warning: parameter 'x' of action 'light' is never used\n"
            "d.yaml:18:16: error: type mismatch: parameter 'p' is a 'room' but argument 1 of 'held' must be an "
            "'item'\n");
}

}  // namespace
}  // namespace btforge::model
