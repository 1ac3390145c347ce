// The genome codec: valid genomes, every error with its token position, whitespace in names.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "btforge/bt/genome.hpp"
#include "tests/bt/random_tree.hpp"

namespace btforge::bt {
namespace {

using testing::make_leaf_info;

Vocabulary tower_vocabulary() {
  Vocabulary v;
  for (const char* x : {"red", "green", "blue"}) {
    v.add_condition(make_leaf_info("holding", {x}, {"x"}));
    v.add_condition(make_leaf_info("pressed", {x}, {"x"}));
  }
  v.add_condition(make_leaf_info("on", {"red", "target"}, {"x", "s"}));
  v.add_condition(make_leaf_info("on", {"green", "red"}, {"x", "s"}));
  v.add_condition(make_leaf_info("on", {"blue", "green"}, {"x", "s"}));
  for (const char* x : {"red", "green", "blue"}) v.add_action(make_leaf_info("pick", {x, "table"}, {"x", "s"}));
  v.add_action(make_leaf_info("place", {"red", "target"}, {"x", "s"}));
  v.add_action(make_leaf_info("place", {"green", "red"}, {"x", "s"}));
  v.add_action(make_leaf_info("place", {"blue", "green"}, {"x", "s"}));
  v.add_action(make_leaf_info("press", {"green", "red"}, {"x", "y"}));
  v.add_action(make_leaf_info("press", {"blue", "green"}, {"x", "y"}));
  return v;
}

struct ExpectedError {
  const char* genome;
  std::size_t token;
  std::size_t offset;
  const char* message_part;
};

TEST(Genome, ParsesTheDesignExample) {
  const Vocabulary v = tower_vocabulary();
  const GenomeParse p = parse_genome("s( f( on(green,red) s( holding(green) place(green,red) ) ) )", v);
  ASSERT_TRUE(p.ok()) << p.errors[0].message;
  ASSERT_EQ(p.tree.size(), 6u);
  EXPECT_EQ(p.tree[0].kind, NodeKind::Sequence);
  EXPECT_EQ(p.tree[1].kind, NodeKind::Fallback);
  EXPECT_EQ(p.tree[2].kind, NodeKind::Condition);
  EXPECT_EQ(v.name(p.tree[2]), "on(green,red)");
  EXPECT_EQ(p.tree[3].kind, NodeKind::Sequence);
  EXPECT_EQ(p.tree[5].kind, NodeKind::Action);
  EXPECT_EQ(p.tree[0].size, 6);
  EXPECT_EQ(p.tree[3].size, 3);
  EXPECT_EQ(p.tree.structure_error(), "");
}

TEST(Genome, ParsesEveryControlToken) {
  const Vocabulary v = tower_vocabulary();
  const GenomeParse p =
      parse_genome("sm( fm( pick(red,table) ) p( pressed(red) pressed(blue) ) p2( pressed(red) pressed(blue) ) )", v);
  ASSERT_TRUE(p.ok()) << p.errors[0].message;
  EXPECT_EQ(p.tree[0].kind, NodeKind::SequenceMemory);
  EXPECT_EQ(p.tree[1].kind, NodeKind::FallbackMemory);
  EXPECT_EQ(p.tree[3].kind, NodeKind::Parallel);
  EXPECT_EQ(p.tree[3].threshold, 0);
  EXPECT_EQ(p.tree[6].kind, NodeKind::Parallel);
  EXPECT_EQ(p.tree[6].threshold, 2);
}

TEST(Genome, ASingleLeafIsATree) {
  const Vocabulary v = tower_vocabulary();
  const GenomeParse p = parse_genome("  pick(red,table)\n", v);
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(p.tree.size(), 1u);
  EXPECT_EQ(p.tree[0].kind, NodeKind::Action);
  EXPECT_EQ(to_genome(p.tree, v), "pick(red,table)");
}

TEST(Genome, WhitespaceInsideLeafNamesIsIgnored) {
  const Vocabulary v = tower_vocabulary();
  const GenomeParse a = parse_genome("s( on(green,red) )", v);
  const GenomeParse b = parse_genome("s(\n  on( green , red )\n)", v);
  const GenomeParse c = parse_genome("s( on (green,\tred) )", v);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok()) << b.errors[0].message;
  ASSERT_TRUE(c.ok()) << c.errors[0].message;
  EXPECT_EQ(a.tree, b.tree);
  EXPECT_EQ(a.tree, c.tree);
  EXPECT_EQ(to_genome(b.tree, v), "s( on(green,red) )");
}

// Domains write a nullary literal either way (`hand_empty` or `hand_empty()` in YAML, as BT.CPP
// XML's compact form has no ports): a tree written by hand may too.
TEST(Genome, ANullaryLeafMayCarryEmptyParentheses) {
  const Vocabulary v = testing::make_test_vocabulary();
  const GenomeParse p = parse_genome("s( hand_empty() pick(a,b) hand_empty ( ) )", v);
  ASSERT_TRUE(p.ok()) << p.errors[0].message;
  EXPECT_EQ(to_genome(p.tree, v), "s( hand_empty pick(a,b) hand_empty )");
  EXPECT_FALSE(parse_genome("s( pick() )", v).ok());
}

// Only predicates a domain negates have negated conditions: a hand-written "!on(a,b)" in a domain
// that never negates `on` should say so, not only that the leaf is unknown.
TEST(Genome, AnUnknownNegationSaysTheDomainNeverNegatesIt) {
  const Vocabulary v = testing::make_test_vocabulary();
  const GenomeParse p = parse_genome("s( !on(a,b) pick(a,b) )", v);
  ASSERT_FALSE(p.ok());
  const std::string& m = p.errors[0].message;
  EXPECT_NE(m.find("'!on(a,b)'"), std::string::npos) << m;
  EXPECT_NE(m.find("never negates 'on'"), std::string::npos) << m;
  const GenomeParse q = parse_genome("s( !on(a,zz) )", v);
  ASSERT_FALSE(q.ok());
  EXPECT_EQ(q.errors[0].message.find("never negates"), std::string::npos) << q.errors[0].message;
}

TEST(Genome, TokensKeepLeafParenthesesAndOffsets) {
  std::vector<std::size_t> offsets;
  const auto tokens = genome_tokens("s( on(a, b)  p2( x ) )", &offsets);
  EXPECT_EQ(tokens, (std::vector<std::string>{"s(", "on(a,b)", "p2(", "x", ")", ")"}));
  EXPECT_EQ(offsets, (std::vector<std::size_t>{0, 3, 13, 17, 19, 21}));
}

TEST(Genome, TowerSolutionFileRoundTrips) {
  std::ifstream in(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/tower3.solution.genome");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const Vocabulary v = tower_vocabulary();
  const GenomeParse p = parse_genome(text.str(), v);
  ASSERT_TRUE(p.ok()) << p.errors[0].message << " at token " << p.errors[0].token;
  const std::string genome = to_genome(p.tree, v);
  const GenomeParse again = parse_genome(genome, v);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.tree, p.tree);
  EXPECT_EQ(to_genome(again.tree, v), genome);
}

TEST(Genome, EveryErrorNamesItsToken) {
  const Vocabulary v = tower_vocabulary();
  const ExpectedError cases[] = {
      {"", 0, 0, "empty genome"},
      {"   \n ", 0, 5, "empty genome"},
      {")", 0, 0, "without an open control node"},
      {"s( pressed(red) ) )", 3, 18, "after the root was closed"},
      {"s( pressed(red) ) pressed(blue)", 3, 18, "after the root was closed"},
      {"s( )", 1, 3, "has no children"},
      {"s( f( ) )", 2, 6, "has no children"},
      {"p3( pressed(red) pressed(blue) )", 3, 31, "needs at least 3 children, has 2"},
      {"s( pressed(red) flying(red) )", 2, 16, "unknown leaf 'flying(red)'"},
      {"s( on(green,red )", 2, 17, "not closed"},
      {"s( on(green,red", 1, 3, "no ')' closes the arguments of 'on('"},
      {"s( pressed(red)", 2, 15, "1 control node(s) not closed"},
      {"s( f( pressed(red)", 3, 18, "2 control node(s) not closed"},
      {"s( pressed(red) , pressed(blue) )", 2, 16, "unexpected character ','"},
      {"s( ( pressed(red) )", 1, 3, "unexpected character '('"},
      {"q( pressed(red) )", 0, 0, "'q' is not a control node"},
      {"s( p0( pressed(red) ) )", 1, 3, "'p0' is not a control node"},
      {"s( pressed(red)) pick(red,table)", 3, 17, "after the root was closed"},
  };
  for (const ExpectedError& c : cases) {
    SCOPED_TRACE(std::string("genome: ") + c.genome);
    const GenomeParse p = parse_genome(c.genome, v);
    ASSERT_FALSE(p.ok());
    ASSERT_EQ(p.errors.size(), 1u);
    EXPECT_EQ(p.errors[0].token, c.token);
    EXPECT_EQ(p.errors[0].offset, c.offset);
    EXPECT_NE(p.errors[0].message.find(c.message_part), std::string::npos) << p.errors[0].message;
    EXPECT_TRUE(p.tree.empty());
  }
}

TEST(Genome, ControlTokensAreCanonical) {
  EXPECT_EQ(control_token(Node::control(NodeKind::Sequence)), "s(");
  EXPECT_EQ(control_token(Node::control(NodeKind::Fallback)), "f(");
  EXPECT_EQ(control_token(Node::control(NodeKind::SequenceMemory)), "sm(");
  EXPECT_EQ(control_token(Node::control(NodeKind::FallbackMemory)), "fm(");
  EXPECT_EQ(control_token(Node::control(NodeKind::Parallel)), "p(");
  EXPECT_EQ(control_token(Node::control(NodeKind::Parallel, 12)), "p12(");
}

// One rule for control words: the reader, the GA's lists and the domain readers agree.
TEST(GenomeControlWords, OneRuleForEveryReader) {
  NodeKind kind;
  std::int32_t m = -1;
  ASSERT_TRUE(control_word("p", kind, m));
  EXPECT_EQ(kind, NodeKind::Parallel);
  EXPECT_EQ(m, 0);
  ASSERT_TRUE(control_word("p12", kind, m));
  EXPECT_EQ(m, 12);
  ASSERT_TRUE(control_word("fm", kind, m));
  EXPECT_EQ(kind, NodeKind::FallbackMemory);
  for (const char* w : {"p0", "p01", "p1234567", "p2a", "S", "", "sf"}) EXPECT_FALSE(is_control_word(w)) << w;
  // Reserved: every control word, and p-digits that are not control words but look like them.
  for (const char* w : {"s", "f", "sm", "fm", "p", "p3", "p0", "p01", "p1234567"})
    EXPECT_TRUE(is_reserved_genome_word(w)) << w;
  for (const char* w : {"pick", "p2a", "place", "s1"}) EXPECT_FALSE(is_reserved_genome_word(w)) << w;
  // The reader takes exactly the control words as control nodes.
  const Vocabulary v = tower_vocabulary();
  EXPECT_TRUE(parse_genome("p2( holding(red) pick(red,table) )", v).ok());
  EXPECT_FALSE(parse_genome("p0( holding(red) pick(red,table) )", v).ok());
}

}  // namespace
}  // namespace btforge::bt
