// Grounding: counts, ids, distinct-object bindings, achievers and deleters, the vocabulary, the
// --max-ground bound and the never-applicable warnings.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "btforge/bt/genome.hpp"
#include "btforge/bt/xml.hpp"
#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "tests/model/test_util.hpp"
#include "tests/support/blocksworld_yaml.hpp"

namespace btforge::model {
namespace {

Domain load_ok(const std::string& text) {
  LoadResult r = load_domain_text(text, "d.yaml");
  EXPECT_TRUE(r.domain.has_value()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().str());
  return r.domain ? std::move(*r.domain) : Domain{};
}

class BaseGrounding : public ::testing::Test {
 protected:
  void SetUp() override {
    domain = load_ok(testing::base_text());
    GroundResult r = ground(domain);
    ASSERT_TRUE(r.grounded.has_value());
    EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.front().str();
    g = std::move(*r.grounded);
  }
  LiteralId lit(const std::string& name) const {
    for (std::size_t i = 0; i < g.literal_names.size(); ++i)
      if (g.literal_names[i] == name) return static_cast<LiteralId>(i);
    return -1;
  }
  ActionId act(const std::string& name) const {
    for (std::size_t i = 0; i < g.actions.size(); ++i)
      if (g.actions[i].name == name) return static_cast<ActionId>(i);
    return -1;
  }
  Domain domain;
  Grounded g;
};

TEST_F(BaseGrounding, Counts) {
  // on: block x support = 2 x 3, clear: 3, holding: 2, hand_empty: 1.
  EXPECT_EQ(g.literal_count(), 12u);
  // pick and place bind x (2 blocks) and s (3 supports) to distinct objects: 2 * 3 - 2 each.
  EXPECT_EQ(g.action_count(), 8u);
  ASSERT_NE(g.domain, nullptr);  // the result owns a copy of the domain
  EXPECT_EQ(g.domain->name, domain.name);
  EXPECT_NE(g.domain.get(), &domain);
}

// A Grounded owns its lifted domain: it outlives the Domain it was grounded from, and a moved or
// copied Grounded still names its domain, so no caller has to keep the Domain from moving.
TEST(GroundedOwnership, AGroundedOutlivesTheDomainItCameFrom) {
  std::optional<Grounded> kept;
  {
    const Domain d = load_ok(testing::base_text());
    kept = std::move(*ground(d).grounded);
  }
  ASSERT_NE(kept->domain, nullptr);
  EXPECT_FALSE(kept->domain->actions.empty());
  const Grounded copy = *kept;
  EXPECT_EQ(copy.domain, kept->domain);  // shared, not copied again
  auto shared = std::make_shared<const Domain>(load_ok(testing::base_text()));
  EXPECT_EQ(ground(shared).grounded->domain, shared);
}

TEST_F(BaseGrounding, LiteralIdsAreDenseInPredicateThenArgumentOrder) {
  const std::vector<std::string> expected = {"on(a,a)",      "on(a,b)",     "on(a,table)", "on(b,a)",
                                             "on(b,b)",      "on(b,table)", "clear(a)",    "clear(b)",
                                             "clear(table)", "holding(a)",  "holding(b)",  "hand_empty"};
  EXPECT_EQ(g.literal_names, expected);
  for (std::size_t i = 0; i < g.literals.size(); ++i) {
    EXPECT_EQ(domain.atom_name(g.literals[i]), g.literal_names[i]);
    EXPECT_EQ(g.find_literal(g.literals[i]), static_cast<LiteralId>(i));
  }
}

TEST_F(BaseGrounding, FindLiteralRejectsWhatWasNotGrounded) {
  const PredicateId on = *domain.find_predicate("on");
  const ObjectId a = *domain.find_object("a"), table = *domain.find_object("table");
  EXPECT_EQ(g.find_literal(Atom{on, {a, table}, {}}), lit("on(a,table)"));
  EXPECT_EQ(g.find_literal(Atom{on, {table, a}, {}}), -1);  // table is no block
  EXPECT_EQ(g.find_literal(Atom{on, {a}, {}}), -1);         // arity
  EXPECT_EQ(g.find_literal(Atom{99, {}, {}}), -1);
  EXPECT_EQ(g.find_literal(Atom{on, {a, 42}, {}}), -1);
}

TEST_F(BaseGrounding, ActionsBindDistinctObjectsInParameterOrder) {
  std::vector<std::string> names;
  for (const auto& a : g.actions) names.push_back(a.name);
  EXPECT_EQ(names, (std::vector<std::string>{"pick(a,b)", "pick(a,table)", "pick(b,a)", "pick(b,table)", "place(a,b)",
                                             "place(a,table)", "place(b,a)", "place(b,table)"}));
  for (const auto& a : g.actions) {
    ASSERT_EQ(a.args.size(), 2u);
    EXPECT_NE(a.args[0], a.args[1]) << a.name;
    EXPECT_EQ(a.duration_ticks, 1);
  }
  EXPECT_EQ(g.action(act("place(b,a)")).template_index, 1);
}

TEST_F(BaseGrounding, PreAddDelAreLiteralIds) {
  const GroundAction& pick = g.action(act("pick(a,b)"));
  EXPECT_EQ(pick.pre, (std::vector<LiteralId>{lit("hand_empty"), lit("clear(a)"), lit("on(a,b)")}));
  EXPECT_EQ(pick.add, (std::vector<LiteralId>{lit("holding(a)"), lit("clear(b)")}));
  EXPECT_EQ(pick.del, (std::vector<LiteralId>{lit("hand_empty"), lit("on(a,b)")}));
  const GroundAction& place = g.action(act("place(b,table)"));
  EXPECT_EQ(place.add, (std::vector<LiteralId>{lit("on(b,table)"), lit("hand_empty")}));
}

TEST_F(BaseGrounding, AchieversAndDeleters) {
  ASSERT_EQ(g.achievers.size(), g.literal_count());
  ASSERT_EQ(g.deleters.size(), g.literal_count());
  EXPECT_EQ(g.achievers_of(lit("on(a,b)")), (std::vector<ActionId>{act("place(a,b)")}));
  EXPECT_EQ(g.deleters_of(lit("on(a,b)")), (std::vector<ActionId>{act("pick(a,b)")}));
  // clear(table) is added by picking either block off the table, deleted by placing on it.
  EXPECT_EQ(g.achievers_of(lit("clear(table)")), (std::vector<ActionId>{act("pick(a,table)"), act("pick(b,table)")}));
  EXPECT_EQ(g.deleters_of(lit("clear(table)")), (std::vector<ActionId>{act("place(a,table)"), act("place(b,table)")}));
  EXPECT_TRUE(g.achievers_of(lit("on(a,a)")).empty());
  EXPECT_EQ(g.achievers_of(lit("hand_empty")).size(), 4u);
}

TEST_F(BaseGrounding, InitAndGoal) {
  EXPECT_EQ(g.init, (std::vector<LiteralId>{lit("hand_empty"), lit("on(a,table)"), lit("on(b,a)"), lit("clear(b)"),
                                            lit("clear(table)")}));
  EXPECT_EQ(g.goal, (std::vector<LiteralId>{lit("on(a,b)")}));
}

TEST_F(BaseGrounding, VocabularyMatchesIds) {
  ASSERT_EQ(g.vocabulary.conditions().size(), g.literal_count());
  ASSERT_EQ(g.vocabulary.actions().size(), g.action_count());
  for (std::size_t i = 0; i < g.literal_count(); ++i) EXPECT_EQ(g.vocabulary.conditions()[i].name, g.literal_names[i]);
  for (std::size_t i = 0; i < g.action_count(); ++i) EXPECT_EQ(g.vocabulary.actions()[i].name, g.actions[i].name);
  const auto on_ab = g.vocabulary.find("on(a, b)");
  ASSERT_TRUE(on_ab.has_value());
  EXPECT_EQ(on_ab->kind, bt::NodeKind::Condition);
  EXPECT_EQ(on_ab->leaf, lit("on(a,b)"));
  const auto place = g.vocabulary.find("place(b,table)");
  ASSERT_TRUE(place.has_value());
  EXPECT_EQ(place->kind, bt::NodeKind::Action);
  EXPECT_EQ(place->leaf, act("place(b,table)"));
  const bt::LeafInfo& on_info = g.vocabulary.conditions()[bt::to_index(lit("on(a,table)"))];
  EXPECT_EQ(on_info.head, "on");
  EXPECT_EQ(on_info.args, (std::vector<std::string>{"a", "table"}));
  EXPECT_EQ(on_info.port_names, (std::vector<std::string>{"block", "support"}));
  const bt::LeafInfo& pick_info = g.vocabulary.actions()[bt::to_index(act("pick(b,a)"))];
  EXPECT_EQ(pick_info.head, "pick");
  EXPECT_EQ(pick_info.args, (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(pick_info.port_names, (std::vector<std::string>{"x", "s"}));
  EXPECT_TRUE(g.vocabulary.conditions()[bt::to_index(lit("hand_empty"))].port_names.empty());
}

TEST(Grounding, RepeatedSlotTypesGetNumberedPorts) {
  const Domain d = load_ok(testing::with_line(10, "  hand_empty: []\n  above: [block, block]"));
  const GroundResult r = ground(d);
  ASSERT_TRUE(r.grounded);
  const auto above = r.grounded->vocabulary.find("above(b,a)");
  ASSERT_TRUE(above.has_value());
  const auto& info = r.grounded->vocabulary.conditions()[bt::to_index(above->leaf)];
  EXPECT_EQ(info.args, (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(info.port_names, (std::vector<std::string>{"arg1", "arg2"}));
}

// PDDL names a predicate's parameters: its XML condition nodes' ports are those names, as an
// action's are its parameters (YAML lists types only and keeps the type names above). The XML
// written so reads back, ports checked as BT.CPP checks them.
TEST(Grounding, PddlPredicatePortsAreTheDeclaredParameterNames) {
  const LoadResult l = load_pddl_text(
      "(define (domain w) (:types room)\n"
      " (:predicates (dusty ?r - room) (adj ?from ?to - room) (label ?name - room))\n"
      " (:action sweep :parameters (?x - room) :precondition (adj ?x ?x) :effect (not (dusty ?x))))\n",
      "d.pddl",
      "(define (problem p) (:domain w) (:objects ra rb - room)\n"
      " (:init (dusty ra) (adj ra ra) (adj ra rb) (label ra)) (:goal (not (dusty ra))))\n",
      "p.pddl");
  ASSERT_TRUE(l.domain);
  const GroundResult r = ground(*l.domain);
  ASSERT_TRUE(r.grounded);
  const bt::Vocabulary& v = r.grounded->vocabulary;
  const auto ports = [&](const std::string& leaf) {
    const auto node = v.find(leaf);
    return node ? v.info(*node).port_names : std::vector<std::string>{"(no leaf)"};
  };
  EXPECT_EQ(ports("dusty(ra)"), (std::vector<std::string>{"r"}));
  EXPECT_EQ(ports("adj(ra,rb)"), (std::vector<std::string>{"from", "to"}));
  // A parameter named `name` (BT.CPP's reserved attribute): the type's name instead.
  EXPECT_EQ(ports("label(ra)"), (std::vector<std::string>{"room"}));
  EXPECT_EQ(ports("sweep(ra)"), (std::vector<std::string>{"x"}));
  const bt::GenomeParse tree = bt::parse_genome("s( adj(ra,rb) dusty(ra) sweep(ra) )", v);
  ASSERT_TRUE(tree.ok());
  const std::string xml = bt::to_btcpp_xml(tree.tree, v);
  EXPECT_NE(xml.find("<Adj name=\"adj(ra,rb)\" from=\"ra\" to=\"rb\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<input_port name=\"from\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Dusty name=\"dusty(ra)\" r=\"ra\"/>"), std::string::npos) << xml;
  const bt::TreeParse back = bt::parse_btcpp_xml(xml, v);
  ASSERT_TRUE(back.ok()) << back.error->message;
  EXPECT_EQ(bt::to_genome(back.tree, v), bt::to_genome(tree.tree, v));
}

TEST(Grounding, FullGroundingLimitIsCheckedBeforeAllocating) {
  const Domain d = load_ok(testing::base_text());
  GroundLimits limits;
  limits.reachable_only = false;
  limits.max_ground_actions = 11;  // pick and place: 2 x 3 bindings each before distinctness
  const GroundResult r = ground(d, limits);
  EXPECT_FALSE(r.grounded);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Error);
  EXPECT_EQ(r.diagnostics[0].message,
            "grounding would create 12 ground actions, more than the limit 11 (--max-ground)");
  EXPECT_EQ(r.diagnostics[0].loc.line, 12);
  limits.max_ground_actions = 12;
  EXPECT_TRUE(ground(d, limits).grounded);
}

TEST(Grounding, ReachableGroundingStopsAtTheLimit) {
  const Domain d = load_ok(testing::base_text());
  GroundLimits limits;
  limits.max_ground_actions = 7;  // 8 reachable
  const GroundResult r = ground(d, limits);
  EXPECT_FALSE(r.grounded);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "grounding reached more than 7 ground actions, the limit (--max-ground)");
  limits.max_ground_actions = 8;
  EXPECT_TRUE(ground(d, limits).grounded);
}

TEST(Grounding, HugeDomainFailsFastWithoutOverflow) {
  // 12 parameters over 1000 objects: 10^36 bindings, far past 64 bits. The limit can only be
  // reported from the counted bindings (an enumeration would not end, and this test with it), and
  // the count must not wrap below the limit.
  std::string objs;
  for (int i = 0; i < 1000; ++i) objs += (i ? ", o" : "o") + std::to_string(i);
  std::string params, pre;
  for (int i = 0; i < 12; ++i) {
    params += (i ? ", v" : "v") + std::to_string(i) + ": thing";
    pre += (i ? ", q(v" : "q(v") + std::to_string(i) + ")";
  }
  const std::string text = "domain: huge\ntypes:\n  thing: [" + objs +
                           "]\npredicates:\n  q: [thing]\n"
                           "actions:\n  a:\n    params: {" +
                           params + "}\n    pre: [" + pre +
                           "]\n"
                           "    add: [q(v0)]\ninit: [q(o1)]\ngoal: [q(o2)]\n";
  const Domain d = load_ok(text);
  GroundLimits full;
  full.reachable_only = false;
  const GroundResult r = ground(d, full);
  EXPECT_FALSE(r.grounded);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_NE(r.diagnostics[0].message.find("ground actions, more than the limit " +
                                          std::to_string(GroundLimits::kDefaultMaxGroundActions) + " (--max-ground)"),
            std::string::npos)
      << r.diagnostics[0].message;
  // By reachability only q(o1) holds, so every parameter must be o1, which distinct parameters
  // forbid: no action, found without enumerating the bindings.
  const GroundResult reach = ground(d);
  ASSERT_TRUE(reach.grounded);
  EXPECT_EQ(reach.grounded->action_count(), 0u);
}

TEST(Grounding, LiteralCountIsBoundedToo) {
  std::string objs;
  for (int i = 0; i < 400; ++i) objs += (i ? ", o" : "o") + std::to_string(i);
  const std::string text = "domain: wide\ntypes:\n  t: [" + objs +
                           "]\npredicates:\n  r: [t, t, t]\n"
                           "actions:\n  a:\n    params: {x: t}\n    pre: [r(x, x, x)]\n    add: []\n"
                           "init: []\ngoal: [r(o1, o2, o3)]\n";
  const Domain d = load_ok(text);
  const GroundResult r = ground(d);  // 400^3 = 64 million literals
  EXPECT_FALSE(r.grounded);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message, "grounding would create 64000000 ground literals, more than the limit 10000000");
}

TEST(Grounding, WarnsAboutActionsThatCanNeverApply) {
  auto lines = testing::base_lines();
  lines[9] = "  hand_empty: []\n  broken: [block]";
  lines[20] += "\n  fix:\n    params: {x: block}\n    pre: [broken(x)]\n    add: [clear(x)]";
  const Domain d = load_ok(testing::join_lines(lines));
  const GroundResult r = ground(d);
  ASSERT_TRUE(r.grounded);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Warning);
  EXPECT_EQ(r.diagnostics[0].loc.line, 23);
  EXPECT_EQ(r.diagnostics[0].loc.column, 3);
  EXPECT_EQ(r.diagnostics[0].message,
            "action 'fix' can never apply: no grounding's preconditions are reachable from init");
}

TEST(Grounding, ReachabilityFollowsChainsOfActions) {
  // place is only reachable after pick: no warning for either.
  const GroundResult r = ground(load_ok(testing::base_text()));
  ASSERT_TRUE(r.grounded);
  EXPECT_TRUE(r.diagnostics.empty());
}

TEST(Grounding, WarnsAboutActionsWithoutGroundings) {
  const std::string text = testing::with_line(16,
                                              "    del: [hand_empty, on(x, s)]\n"
                                              "  swap:\n    params: {p1x: place, p2x: place}\n"
                                              "    pre: [clear(p1x), clear(p2x)]\n    add: [hand_empty]");
  const GroundResult r = ground(load_ok(text));
  ASSERT_TRUE(r.grounded);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].loc.line, 17);
  EXPECT_NE(r.diagnostics[0].message.find("action 'swap' has no grounding"), std::string::npos);
}

TEST(Grounding, HandBuiltInconsistentDomainIsAnErrorNotACrash) {
  Domain d = load_ok(testing::base_text());
  d.actions[0].pre[0].predicate = 77;
  const GroundResult r = ground(d);
  EXPECT_FALSE(r.grounded);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_NE(r.diagnostics[0].message.find("inconsistent domain"), std::string::npos);
}

TEST(Grounding, FiftyBlockBlocksworldGroundsEveryLiteralAndAction) {
  // Its speed is measured by bench_bt (BM_GroundBlocksworld50), not here.
  const Domain d = load_ok(testing::blocksworld_yaml(50));
  const GroundResult r = ground(d);
  ASSERT_TRUE(r.grounded);
  EXPECT_EQ(r.grounded->literal_count(), 2500u + 3u * 50u + 1u);
  EXPECT_EQ(r.grounded->action_count(), 50u + 50u + 2u * 50u * 49u);
  EXPECT_TRUE(r.diagnostics.empty());
}

}  // namespace
}  // namespace btforge::model
