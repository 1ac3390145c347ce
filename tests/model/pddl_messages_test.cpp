// What the PDDL reader says about a mistake: at the mistake, once, in the user's words (not
// btforge's internal names), and nothing after a mistake that makes the rest meaningless.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "btforge/model/names.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/yaml_writer.hpp"

namespace btforge::model {
namespace {

const std::string kDomain = R"((define (domain post)
  (:requirements :strips :typing)
  (:types place parcel - object van bike - vehicle vehicle)
  (:constants hub - place)
  (:predicates (at ?x - (either parcel vehicle) ?l - place) (carried ?p - parcel))
  (:action move
    :parameters (?v - (either van bike) ?from ?to - place)
    :precondition (at ?v ?from)
    :effect (and (at ?v ?to) (not (at ?v ?from)))))
)";

const std::string kProblem = R"((define (problem post-1) (:domain post)
  (:objects a b - place p1 p2 - parcel v - van)
  (:init (at v hub) (at p1 a) (at p2 b))
  (:goal (at v a)))
)";

// Every diagnostic as FILE:LINE:COL: SEVERITY: MESSAGE, one a line.
std::string messages(const LoadResult& r) {
  std::string all;
  for (const auto& d : r.diagnostics) all += d.str() + "\n";
  return all;
}

LoadResult load(const std::string& domain, const std::string& problem = kProblem) {
  return load_pddl_text(domain, "d.pddl", problem, "p.pddl");
}

// `text` with the first `from` replaced by `to` (which must be there).
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::size_t count(const std::string& all, const std::string& part) {
  std::size_t n = 0;
  for (auto at = all.find(part); at != std::string::npos; at = all.find(part, at + 1)) ++n;
  return n;
}

TEST(PddlMessages, TheBasePairLoads) {
  const LoadResult r = load(kDomain);
  EXPECT_TRUE(r.domain.has_value()) << messages(r);
}

// ----- parentheses -------------------------------------------------------------------------------

// Each mistake in the parentheses gives exactly these messages and nothing else.
TEST(PddlMessages, ParenthesisMistakesAreNamedWhereTheyAreAndOnlyThere) {
  struct Case {
    const char* what;
    std::string domain, problem, expected;
  };
  const std::vector<Case> cases = {
      {"a missing define is named where the definition starts",
       edited(kDomain, "(define (domain post)", "(domain post)"), kProblem,
       "d.pddl:1:1: error: expected (define (domain NAME) ...), found (domain ...): the 'define' is missing\n"},
      {"a stray ')' says where the definition opened and which ')' closed it",
       edited(kDomain, "(:constants hub - place)", "(:constants hub - place))"), kProblem,
       "d.pddl:5:3: error: unexpected text after the closing ')' of the definition: the definition opened at "
       "1:1 was closed by the ')' at 4:27 (one ')' too many before it?)\n"},
      {"a stray ')' in a problem too", kDomain, edited(kProblem, "(at p2 b))", "(at p2 b)))"),
       "p.pddl:4:3: error: unexpected text after the closing ')' of the definition: the definition opened at "
       "1:1 was closed by the ')' at 3:41 (one ')' too many before it?)\n"},
      // A dangling '-' and a ')' that closes :types (and then the definition) too soon.
      {"the first real mistake inside a definition closed early comes first",
       edited(kDomain, "(:types place parcel - object van bike - vehicle vehicle)",
              "(:types place parcel - object - )\n van bike - vehicle vehicle)"),
       kProblem,
       "d.pddl:3:33: error: '-' without a type after it in the :types\n"
       "d.pddl:5:3: error: unexpected text after the closing ')' of the definition: the definition opened at "
       "1:1 was closed by the ')' at 4:28 (one ')' too many before it?)\n"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    EXPECT_EQ(messages(load(c.domain, c.problem)), c.expected);
  }
}

// ----- either types -------------------------------------------------------------------------------

TEST(PddlMessages, AnEitherTypeIsNamedAsTheFileWritesIt) {
  const std::string domain = edited(kDomain, ":effect (and (at ?v ?to) (not (at ?v ?from)))))",
                                    ":effect (and (at ?v ?to) (carried ?v) (not (at ?v ?from)))))");
  const LoadResult r = load(domain);
  EXPECT_NE(messages(r).find("type mismatch: '?v' is a '(either van bike)' but argument 1 of 'carried' must be a "
                             "'parcel'"),
            std::string::npos)
      << messages(r);
  EXPECT_EQ(messages(r).find("either-"), std::string::npos) << messages(r);
}

TEST(PddlMessages, EitherTypesAreNotCountedAsDeclaredAndConvertNamesThemForYaml) {
  const LoadResult r = load(kDomain);
  ASSERT_TRUE(r.domain.has_value());
  // object, place, parcel, van, bike, vehicle; the two unions are the reader's.
  EXPECT_EQ(declared_type_count(*r.domain), 6u);
  EXPECT_EQ(r.domain->types.size(), 8u);
  const std::string yaml = to_yaml(*r.domain);
  EXPECT_NE(yaml.find("parcel_or_vehicle: ["), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("v: van_or_bike"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("either"), std::string::npos) << yaml;
  const LoadResult back = load_domain_text(yaml, "converted.yaml");
  EXPECT_TRUE(back.domain.has_value()) << messages(back);
}

// ----- one message per mistake -------------------------------------------------------------------

TEST(PddlMessages, AnUnknownTypeOfATypedListIsOneErrorAndItsNamesStayDeclared) {
  const LoadResult r = load(kDomain, edited(kProblem, "p1 p2 - parcel", "p1 p2 - parcl"));
  EXPECT_EQ(messages(r), "p.pddl:2:33: error: unknown type 'parcl'; did you mean 'parcel'?\n");
}

TEST(PddlMessages, AnUnknownTypeOfAPredicateIsOneErrorNotOnePerUse) {
  const LoadResult r = load(edited(kDomain, "(carried ?p - parcel)", "(carried ?p ?q - parcl)"),
                            edited(kProblem, "(at p2 b))", "(at p2 b) (carried p1 p2) (carried p2 p1))"));
  EXPECT_EQ(messages(r), "d.pddl:5:78: error: unknown type 'parcl'; did you mean 'parcel'?\n");
}

TEST(PddlMessages, AfterTheWrongDomainNothingElse) {
  // Another domain's problem: its types, objects and predicates are all unknown here.
  const LoadResult r = load(kDomain, R"((define (problem other-1) (:domain other)
  (:objects r1 - robot x y - room)
  (:init (in r1 x) (door x y))
  (:goal (in r1 y)))
)");
  EXPECT_EQ(messages(r), "p.pddl:1:36: error: the problem is for domain 'other', the domain file defines 'post'\n");
}

// ----- unused predicates ---------------------------------------------------------------------------

TEST(PddlMessages, APredicateNothingNamesIsWarnedAboutAsInYaml) {
  // `carried` is declared and used nowhere; `at` is used by the action, init and goal.
  const LoadResult r = load(kDomain);
  ASSERT_TRUE(r.domain.has_value());
  EXPECT_EQ(messages(r), "d.pddl:5:62: warning: predicate 'carried' is never used by any action, init or goal\n");
  // Named only in :init, or only in a :derived body, or only in the goal, it is used.
  for (const auto& problem : {edited(kProblem, "(at p2 b))", "(at p2 b) (carried p1))"),
                              edited(kProblem, "(:goal (at v a))", "(:goal (and (at v a) (not (carried p1))))")}) {
    const LoadResult used = load(kDomain, problem);
    EXPECT_EQ(messages(used), "") << problem;
  }
}

// ----- section lists -----------------------------------------------------------------------------

// The sections an "unknown section" message lists, from its "(expected A, B, ...)".
std::vector<std::string> listed_sections(const std::string& message) {
  std::vector<std::string> out;
  const auto from = message.find("(expected ");
  const auto to = message.find(')', from);
  if (from == std::string::npos || to == std::string::npos) return out;
  std::string list = message.substr(from + 10, to - from - 10);
  for (std::size_t at = 0; at <= list.size();) {
    const auto comma = list.find(", ", at);
    out.push_back(list.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (comma == std::string::npos) break;
    at = comma + 2;
  }
  return out;
}

TEST(PddlMessages, AnUnknownDomainSectionListsEverySectionTheReaderTakes) {
  const LoadResult r = load(edited(kDomain, "(:constants", "(:extends post)\n  (:constants"));
  ASSERT_FALSE(r.diagnostics.empty());
  const std::string message = r.diagnostics.front().message;
  const auto sections = listed_sections(message);
  for (const char* must : {":requirements", ":types", ":constants", ":predicates", ":functions", ":action", ":derived"})
    EXPECT_NE(std::find(sections.begin(), sections.end(), must), sections.end()) << must << " in " << message;
  // Each one listed is read as a section, not refused as unknown.
  for (const std::string& section : sections) {
    const LoadResult with = load(edited(kDomain, "(:constants", "(" + section + ")\n  (:constants"));
    EXPECT_EQ(messages(with).find("unknown domain section"), std::string::npos) << section << "\n" << messages(with);
  }
}

TEST(PddlMessages, AnUnknownProblemSectionListsEverySectionTheReaderTakesAndATypoIsNamed) {
  const LoadResult r = load(kDomain, edited(kProblem, "(:goal", "(:goall"));
  ASSERT_FALSE(r.diagnostics.empty());
  const std::string message = r.diagnostics.front().message;
  EXPECT_NE(message.find("did you mean ':goal'?"), std::string::npos) << message;
  const auto sections = listed_sections(message);
  for (const char* must : {":domain", ":requirements", ":objects", ":init", ":goal", ":metric"})
    EXPECT_NE(std::find(sections.begin(), sections.end(), must), sections.end()) << must << " in " << message;
  for (const std::string& section : sections) {
    const LoadResult with = load(kDomain, edited(kProblem, "(:init", "(" + section + ")\n  (:init"));
    EXPECT_EQ(messages(with).find("unknown problem section"), std::string::npos) << section << "\n" << messages(with);
  }
}

// ----- the metric --------------------------------------------------------------------------------

TEST(PddlMessages, AMetricOnADomainWithoutCostsIsThePlanLengthWithAWarning) {
  const LoadResult r =
      load(kDomain, edited(kProblem, "(:goal (at v a)))", "(:goal (at v a)) (:metric minimize (total-cost)))"));
  ASSERT_TRUE(r.domain.has_value()) << messages(r);
  EXPECT_FALSE(r.domain->action_costs);
  EXPECT_NE(messages(r).find("p.pddl:4:38: warning: the domain has no action costs ((total-cost) is not among its "
                             ":functions): the metric is the plan length\n"),
            std::string::npos)
      << messages(r);
}

// ----- timed initial literals ------------------------------------------------------------------

TEST(PddlMessages, ATimedInitialLiteralIsRefusedByNameEvenWithAPredicateAt) {
  const LoadResult r = load(kDomain, edited(kProblem, "(at p2 b))", "(at p2 b) (at 10 (carried p1)))"));
  const std::string all = messages(r);
  EXPECT_EQ(count(all, "error"), 1u) << all;
  EXPECT_NE(all.find("p.pddl:3:42: error: timed initial literals (:timed-initial-literals) are not supported"),
            std::string::npos)
      << all;
}

// ----- keywords as names -----------------------------------------------------------------------

TEST(PddlMessages, AKeywordCannotNameAPredicateAnActionATypeOrAnObject) {
  struct Case {
    std::string from, to, at, what;
  };
  const std::vector<Case> cases = {
      {"(carried ?p - parcel)", "(carried ?p - parcel) (and ?x)", "d.pddl:5:84", "cannot name a predicate"},
      {"(carried ?p - parcel)", "(carried ?p - parcel) (forall)", "d.pddl:5:84", "cannot name a predicate"},
      {"(:action move", "(:action define", "d.pddl:6:12", "cannot name an action"},
      {"van bike - vehicle", "van either - vehicle", "d.pddl:3:37", "cannot be a name in the :types"},
      {"(:constants hub - place)", "(:constants hub when - place)", "d.pddl:4:19",
       "cannot be a name in the :constants"},
  };
  for (const Case& c : cases) {
    const LoadResult r = load(edited(kDomain, c.from, c.to));
    const std::string all = messages(r);
    EXPECT_FALSE(r.domain.has_value()) << c.to;
    ASSERT_FALSE(r.diagnostics.empty()) << c.to;
    EXPECT_EQ(r.diagnostics.front().str().rfind(c.at + ": error: ", 0), 0u) << all;
    EXPECT_NE(all.find("is a PDDL keyword and " + c.what), std::string::npos) << all;
  }
  const LoadResult r = load(kDomain, edited(kProblem, "v - van", "v or - van"));
  EXPECT_NE(messages(r).find("p.pddl:2:42: error: 'or' is a PDDL keyword and cannot be a name in the :objects"),
            std::string::npos)
      << messages(r);
}

// ----- a file given alone ------------------------------------------------------------------------

TEST(PddlMessages, AProblemGivenAloneIsCalledAProblem) {
  EXPECT_EQ(pddl_file_alone_message(kProblem),
            "this is a PDDL problem; give its domain file first: DOMAIN.pddl PROBLEM.pddl");
  EXPECT_EQ(pddl_file_alone_message("; a comment\n(DEFINE (Problem x) (:domain post))"),
            "this is a PDDL problem; give its domain file first: DOMAIN.pddl PROBLEM.pddl");
  EXPECT_EQ(pddl_file_alone_message(kDomain),
            "a PDDL domain needs its problem file after it: DOMAIN.pddl PROBLEM.pddl");
  EXPECT_EQ(pddl_file_alone_message("(oops"),
            "a PDDL domain needs its problem file after it: DOMAIN.pddl PROBLEM.pddl");
}

// ----- session 14: the list left open, binary files, follow-on errors ------------------------------

// A ')' swallowed by a comment shifts every ')' after it, so the file ends with only the
// definition open; the list left open is the one where an action's keyword first stands inside a
// literal.
TEST(PddlMessages, AnUnclosedLiteralIsNamedWhereTheNextKeywordStandsInsideIt) {
  const LoadResult r = load(edited(kDomain, ":precondition (at ?v ?from)", ":precondition (at ?v ?from ; from)"));
  EXPECT_EQ(messages(r),
            "d.pddl:8:19: error: '(' is never closed: ':effect' at 9:5 cannot stand inside the list opened here, "
            "so a ')' is missing before it (the file ends with the definition opened at 1:1 still open)\n");
}

// A problem's name list left open holds the sections that follow it.
TEST(PddlMessages, AnUnclosedNameListIsNamedWhereTheFirstSectionStandsInsideIt) {
  const LoadResult r = load(kDomain, edited(kProblem, "(problem post-1)", "(problem post-1"));
  EXPECT_EQ(messages(r),
            "p.pddl:1:9: error: '(' is never closed: '(:domain' at 1:25 cannot stand inside the list opened here, so "
            "a ')' is missing before it (the file ends with the definition opened at 1:1 still open)\n");
  // An init atom left open: the goal is read inside it.
  const LoadResult atom = load(kDomain, edited(kProblem, "(at p2 b))", "(at p2 b)"));
  EXPECT_EQ(messages(atom),
            "p.pddl:3:3: error: '(' is never closed: '(:goal' at 4:3 cannot stand inside the list opened here, so a "
            "')' is missing before it (the file ends with the definition opened at 1:1 still open)\n");
}

// Without a misplaced section or keyword there is no better guess than the list still open.
TEST(PddlMessages, AListOpenAtTheEndIsStillNamedWhenNothingPointsElsewhere) {
  const LoadResult r = load(kDomain, edited(kProblem, "(:goal (at v a)))", "(:goal (at v a))"));
  EXPECT_EQ(messages(r), "p.pddl:1:1: error: '(' is never closed: a ')' is missing at the end or inside it\n");
}

// As the YAML reader says it (tests/model/loader_test.cpp), before the lexer reads the bytes
// as a token.
TEST(PddlMessages, ABinaryFileIsNotText) {
  const std::string gz = std::string("\x1f\x8b\x08\x08n\xff,k\0\x03post.pddl\0\x9d", 21);
  std::string odd = "(define ";
  for (int i = 0; i < 200; ++i) odd += static_cast<char>(i % 7 == 0 ? 0 : 0x80 + i % 64);
  EXPECT_EQ(messages(load(gz)),
            "d.pddl: error: binary content (gzip data), not a text file: a PDDL domain or problem is a text file\n");
  EXPECT_EQ(messages(load(kDomain, odd)),
            "p.pddl: error: binary content (binary data), not a text file: a PDDL domain or problem is a text file\n");
}

// A second (:predicates is one error; what it declares is still declared, so its uses are not
// an "unknown predicate" each.
TEST(PddlMessages, ADuplicateDeclaringSectionIsOneError) {
  const LoadResult r =
      load(edited(kDomain, "(:predicates (at ?x - (either parcel vehicle) ?l - place) (carried ?p - parcel))",
                  "(:predicates (carried ?p - parcel))\n  (:predicates (at ?x - (either parcel vehicle) ?l - place))"));
  EXPECT_EQ(messages(r), "d.pddl:6:4: error: duplicate section :predicates\n");
}

// A '-' with no type after it is one error: its variables take no type, and their uses are no
// "type mismatch" against 'object'.
TEST(PddlMessages, ADanglingDashIsOneErrorNotOnePerUse) {
  const LoadResult r = load(edited(kDomain, "(?v - (either van bike) ?from ?to - place)", "(?from ?to - place ?v -)"));
  EXPECT_EQ(messages(r), "d.pddl:7:39: error: '-' without a type after it in the action's parameters\n");
}

// "an 'object'", "a 'place'": the article goes by the type's name.
TEST(PddlMessages, ATypeMismatchTakesTheArticleOfTheTypesName) {
  const LoadResult r = load(edited(kDomain, "?from ?to - place)", "?from ?to)"));
  EXPECT_EQ(messages(r).substr(0, messages(r).find('\n') + 1),
            "d.pddl:8:26: error: type mismatch: '?from' is an 'object' but argument 2 of 'at' must be a 'place'\n");
}

}  // namespace
}  // namespace btforge::model
