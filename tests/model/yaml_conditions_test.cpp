// YAML preconditions beyond a list of literals (docs/file-formats.md, "Negative preconditions and
// parameter semantics"): the scopes of quantified variables, nested quantifiers, the connectives
// YAML has not, and a precondition that contradicts itself.
#include <gtest/gtest.h>

#include <string>

#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"

namespace btforge::model {
namespace {

// A drone domain whose one action `act` has the precondition `pre` (and `more` after it).
std::string drones(const std::string& pre, const std::string& more = "") {
  return "domain: drones\n"       // 1
         "types:\n"               // 2
         "  drone: [d1, d2]\n"    // 3
         "  pad: [p1, p2, p3]\n"  // 4
         "predicates:\n"          // 5
         "  airborne: [drone]\n"  // 6
         "  charging: [drone]\n"  // 7
         "  surveyed: [pad]\n"    // 8
         "  ready: []\n"          // 9
         "actions:\n"             // 10
         "  act:\n"               // 11
         "    pre: " +            // 12
         pre +
         "\n" + more + "    add: [ready]\n" +
         "init: []\n"
         "goal: [ready]\n";
}

const Diagnostic* find_diag(const LoadResult& r, Severity s, const std::string& fragment) {
  for (const Diagnostic& d : r.diagnostics)
    if (d.severity == s && d.message.find(fragment) != std::string::npos) return &d;
  return nullptr;
}

std::string all(const LoadResult& r) {
  std::string out;
  for (const Diagnostic& d : r.diagnostics) out += d.str() + "\n";
  return out;
}

// An exists' variable is in scope in its own condition only, as in PDDL: a later forall may
// reuse its name.
TEST(YamlConditions, ExistsAndForallMayShareANameInDisjointScopes) {
  const LoadResult r = load_domain_text(
      drones("[{exists: {e: drone}, pre: [not airborne(e)]}, {forall: {e: drone}, pre: [not charging(e)]}]"),
      "scopes.yaml");
  ASSERT_TRUE(r.domain) << all(r);
  const ActionTemplate& act = r.domain->actions[0];
  EXPECT_EQ(act.param_names.size(), 1u);  // the hidden e
  EXPECT_EQ(act.shown_count(), 0u);
  ASSERT_EQ(act.pre.size(), 3u);  // not airborne(e), not charging(d1), not charging(d2)
  EXPECT_TRUE(act.pre[0].args[0].is_param);
  EXPECT_FALSE(act.pre[1].args[0].is_param);
  const GroundResult g = ground(*r.domain);
  ASSERT_TRUE(g.grounded);
  EXPECT_EQ(g.grounded->action_count(), 2u);  // one per binding of the hidden e
}

TEST(YamlConditions, AnEndedExistsVariableIsUnknownLaterOn) {
  const LoadResult r = load_domain_text(drones("[{exists: {e: drone}, pre: [not airborne(e)]}]",
                                               "    when:\n      - {if: [charging(e)], add: [ready]}\n"),
                                        "scopes.yaml");
  ASSERT_FALSE(r.domain);
  const Diagnostic* d = find_diag(r, Severity::Error, "unknown parameter or object 'e'");
  ASSERT_NE(d, nullptr) << all(r);
  EXPECT_EQ(d->loc.line, 14);
}

TEST(YamlConditions, AVariableNamedLikeAParameterIsRefusedAsSuch) {
  const std::string text = drones("[{forall: {d: drone}, pre: [not charging(d)]}, airborne(d)]");
  const LoadResult r = load_domain_text(
      text.substr(0, text.find("    pre:")) + "    params: {d: drone}\n" + text.substr(text.find("    pre:")),
      "clash.yaml");
  ASSERT_FALSE(r.domain);
  const Diagnostic* d = find_diag(r, Severity::Error, "has the name of parameter 'd' of the action (12:14)");
  ASSERT_NE(d, nullptr) << all(r);
  EXPECT_EQ(d->loc.line, 13);
  EXPECT_EQ(d->loc.column, 21);
}

TEST(YamlConditions, NestedForallIsTheConjunctionOverBothVariables) {
  const LoadResult r = load_domain_text(
      drones("[{forall: {e: drone}, pre: [{forall: {g: pad}, pre: [not surveyed(g), not charging(e)]}]}]"),
      "nested.yaml");
  ASSERT_TRUE(r.domain) << all(r);
  // airborne is unused indeed; the nested literals' predicates are used, and written once.
  ASSERT_EQ(r.diagnostics.size(), 1u) << all(r);
  EXPECT_NE(r.diagnostics[0].message.find("predicate 'airborne' is never used"), std::string::npos);
  // Each literal once: not surveyed(p1..p3), not charging(d1..d2).
  EXPECT_EQ(r.domain->actions[0].pre.size(), 5u);
}

TEST(YamlConditions, ForallInsideExistsKeepsTheHiddenParameter) {
  const LoadResult r = load_domain_text(
      drones("[{exists: {e: drone}, pre: [airborne(e), {forall: {g: pad}, pre: [not surveyed(g)]}]}]"), "nested.yaml");
  ASSERT_TRUE(r.domain) << all(r);
  const ActionTemplate& act = r.domain->actions[0];
  EXPECT_EQ(act.param_names.size(), 1u);
  EXPECT_EQ(act.pre.size(), 4u);
}

TEST(YamlConditions, ExistsInsideForallIsRefusedByName) {
  const LoadResult r = load_domain_text(
      drones("[{forall: {e: drone}, pre: [{exists: {g: pad}, pre: [surveyed(g), not charging(e)]}]}]"), "nested.yaml");
  ASSERT_FALSE(r.domain);
  const Diagnostic* d = find_diag(r, Severity::Error, "an exists inside a forall");
  ASSERT_NE(d, nullptr) << all(r);
  EXPECT_EQ(d->loc.line, 12);
  EXPECT_EQ(find_diag(r, Severity::Warning, "'surveyed' is never used"), nullptr) << all(r);
  EXPECT_EQ(find_diag(r, Severity::Warning, "'charging' is never used"), nullptr) << all(r);
}

TEST(YamlConditions, OrInAPreconditionIsNamedAsUnsupported) {
  const LoadResult r = load_domain_text(drones("[{or: [ready, not ready]}]"), "or.yaml");
  ASSERT_FALSE(r.domain);
  const Diagnostic* d = find_diag(r, Severity::Error, "disjunctive preconditions are not supported");
  ASSERT_NE(d, nullptr) << all(r);
  EXPECT_EQ(d->loc.line, 12);
  EXPECT_EQ(d->loc.column, 12);
  EXPECT_EQ(find_diag(r, Severity::Error, "quantified condition"), nullptr) << all(r);
}

TEST(YamlConditions, APreconditionWithALiteralAndItsNegationIsWarnedAtTheSecond) {
  const LoadResult r = load_domain_text(drones("[not ready, airborne(d1), ready]"), "contra.yaml");
  ASSERT_TRUE(r.domain) << all(r);
  const Diagnostic* d = find_diag(r, Severity::Warning, "'ready' contradicts 'not ready' at 12:15");
  ASSERT_NE(d, nullptr) << all(r);
  EXPECT_NE(d->message.find("action 'act' can never apply"), std::string::npos);
  EXPECT_EQ(d->loc.line, 12);
  EXPECT_EQ(d->loc.column, 36);
  // Different arguments do not contradict.
  const LoadResult fine = load_domain_text(drones("[not airborne(d2), airborne(d1)]"), "fine.yaml");
  EXPECT_EQ(find_diag(fine, Severity::Warning, "contradicts"), nullptr) << all(fine);
}

}  // namespace
}  // namespace btforge::model
