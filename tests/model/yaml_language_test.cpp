// The YAML language's negative preconditions, (in)equalities and parameter semantics, and the
// STRIPS-external features it names when refusing them.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "btforge/model/axioms.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/state.hpp"
#include "tests/model/test_util.hpp"

namespace btforge::model {
namespace {

using testing::first_error_is;
using testing::with_line;

Grounded ground_text(const std::string& text, Domain& holder) {
  LoadResult r = load_domain_text(text, "d.yaml");
  EXPECT_TRUE(r.domain.has_value()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().str());
  holder = r.domain ? std::move(*r.domain) : Domain{};
  GroundResult g = ground(holder);
  EXPECT_TRUE(g.grounded.has_value());
  return g.grounded ? std::move(*g.grounded) : Grounded{};
}

bool has_action(const Grounded& g, const std::string& name) {
  return std::any_of(g.actions.begin(), g.actions.end(), [&](const GroundAction& a) { return a.name == name; });
}

TEST(YamlLanguage, NegatedPreconditionAndGoal) {
  const std::string text = with_line(19, "    pre: [holding(x), clear(s), not on(x, s)]");
  Domain d;
  const Grounded g = ground_text(with_line(23, "goal: [on(a, b), not on(b, a)]"), d);
  ASSERT_EQ(d.goal.size(), 2u);
  EXPECT_TRUE(d.goal[1].negated);
  EXPECT_NE(std::find(g.literal_names.begin(), g.literal_names.end(), "!on(b,a)"), g.literal_names.end());
  Domain d2;
  const Grounded g2 = ground_text(text, d2);
  const auto& place = d2.actions[1];
  ASSERT_EQ(place.pre.size(), 3u);
  EXPECT_TRUE(place.pre[2].negated);
  const auto it =
      std::find_if(g2.actions.begin(), g2.actions.end(), [](const GroundAction& a) { return a.name == "place(a,b)"; });
  ASSERT_NE(it, g2.actions.end());
  const LiteralId neg = static_cast<LiteralId>(std::find(g2.literal_names.begin(), g2.literal_names.end(), "!on(a,b)") -
                                               g2.literal_names.begin());
  EXPECT_NE(std::find(it->pre.begin(), it->pre.end(), neg), it->pre.end());
  // pick(a, b) deletes on(a, b), so it adds its negation.
  const auto pick =
      std::find_if(g2.actions.begin(), g2.actions.end(), [](const GroundAction& a) { return a.name == "pick(a,b)"; });
  ASSERT_NE(pick, g2.actions.end());
  EXPECT_NE(std::find(pick->add.begin(), pick->add.end(), neg), pick->add.end());
}

// `goal: {or: [...]}`: alternatives, each a list of literals, compiled as a PDDL `or` goal is
// (one rule per alternative of the one derived goal atom); the goal test holds where some
// alternative does.
TEST(YamlLanguage, DisjunctiveGoal) {
  Domain d;
  const Grounded g = ground_text(with_line(23, "goal: {or: [[on(a, b)], [holding(a), not on(b, a)]]}"), d);
  ASSERT_EQ(d.goal.size(), 1u);
  EXPECT_EQ(std::count_if(d.actions.begin(), d.actions.end(), [](const ActionTemplate& a) { return a.auxiliary; }), 2);
  const auto lit = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(g.literal_names.begin(), g.literal_names.end(), name) -
                                    g.literal_names.begin());
  };
  ASSERT_LT(lit("on(a,b)"), g.literal_names.size());
  State s = initial_state(g);
  EXPECT_FALSE(goal_holds(g, s));
  s.set(lit("on(a,b)"));
  evaluate_axioms(g, s);  // as every change of btforge's does
  EXPECT_TRUE(goal_holds(g, s));
  const LoadResult bad = load_domain_text(with_line(23, "goal: {or: hand_empty}"), "d.yaml");
  EXPECT_FALSE(bad.domain);
  EXPECT_TRUE(first_error_is(with_line(23, "goal: {or: hand_empty}"), 23, 8, "or", "alternatives"));
}

// `not not p` is refused by name at the second sign (a list entry is one literal with one sign),
// and says what to write instead.
TEST(YamlLanguage, DoubleNegationIsNamed) {
  EXPECT_TRUE(first_error_is(with_line(19, "    pre: [holding(x), not not clear(s)]"), 19, 27, "not",
                             "double negation in literal 'not not clear(s)': a literal takes one 'not'"));
  EXPECT_TRUE(first_error_is(with_line(19, "    pre: [holding(x), \"not !clear(s)\"]"), 19, 28, "!",
                             "write 'clear(s)' for the atom itself, 'not clear(s)' for its negation"));
}

TEST(YamlLanguage, QuotedBangIsANegationAndATagIsNamed) {
  Domain d;
  ground_text(with_line(19, "    pre: [holding(x), clear(s), \"!on(x, s)\"]"), d);
  EXPECT_TRUE(d.actions[1].pre[2].negated);
  EXPECT_TRUE(first_error_is(with_line(19, "    pre: [holding(x), !on(x, s)]"), 19, 23, "!on",
                             "as a tag, not a literal; write a negated literal as 'not"));
}

TEST(YamlLanguage, NegationOutsidePreconditionsAndGoalsIsRefused) {
  EXPECT_TRUE(
      first_error_is(with_line(20, "    add: [not on(x, s), hand_empty]"), 20, 11, "not on", "cannot be an effect"));
  EXPECT_TRUE(first_error_is(with_line(22, "init: [hand_empty, not on(a, table)]"), 22, 20, "not on",
                             "init lists the atoms that hold"));
}

TEST(YamlLanguage, DistinctParametersPerActionAndPerDomain) {
  // By default x and s bind different objects; distinct: false lets them coincide.
  Domain d;
  Grounded g = ground_text(with_line(18, "    params: {x: block, s: support}\n    distinct: false"), d);
  EXPECT_TRUE(has_action(g, "place(a,a)"));
  EXPECT_TRUE(d.actions[0].distinct_params);  // pick keeps the default
  EXPECT_FALSE(d.actions[1].distinct_params);
  g = ground_text(testing::base_text(), d);
  EXPECT_FALSE(has_action(g, "place(a,a)"));
  // Domain-wide, with x != s restoring the old meaning for place.
  g = ground_text("distinct_parameters: false\n" + with_line(19, "    pre: [holding(x), clear(s), x != s]"), d);
  EXPECT_FALSE(has_action(g, "place(a,a)"));
  EXPECT_TRUE(has_action(g, "place(a,b)"));
  ASSERT_EQ(d.actions[1].constraints.size(), 1u);
  EXPECT_FALSE(d.actions[1].constraints[0].equal);
  EXPECT_TRUE(first_error_is(with_line(18, "    params: {x: block, s: support}\n    distinct: maybe"), 19, 15, "maybe",
                             "distinct of action 'place' must be true"));
}

TEST(YamlLanguage, FeaturesOutsideStripsAreNamed) {
  EXPECT_TRUE(first_error_is(with_line(23, "goal: [\"on(a, b) or on(b, a)\"]"), 23, 18, "or",
                             "disjunctive goals are not supported"));
  EXPECT_TRUE(first_error_is(with_line(19, "    pre: [holding(x) | clear(s)]"), 19, 22, "|",
                             "disjunctive preconditions are not supported"));
  EXPECT_TRUE(first_error_is(with_line(19, "    pre: [forall(x), clear(s)]"), 19, 11, "forall",
                             "quantified conditions ('forall') are not supported"));
  EXPECT_TRUE(first_error_is(with_line(19, "    pre: [holding(x), fuel > 3]"), 19, 28, ">",
                             "numeric conditions and effects (numeric fluents) are not supported"));
}

}  // namespace
}  // namespace btforge::model
