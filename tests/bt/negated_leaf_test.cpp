// A negated condition ("!locked(d)", btforge/bt/vocabulary.hpp kNegationPrefix) round-trips through
// genome text, JSON and BT.CPP XML, where its element ID is Not<Positive>.
#include <gtest/gtest.h>

#include <string>

#include "btforge/bt/genome.hpp"
#include "btforge/bt/json.hpp"
#include "btforge/bt/vocabulary.hpp"
#include "btforge/bt/xml.hpp"

namespace btforge::bt {
namespace {

Vocabulary door_vocabulary() {
  Vocabulary v;
  v.add_condition(LeafInfo{"locked(d1)", "locked", {"d1"}, {"door"}});
  v.add_condition(LeafInfo{negated_leaf_name("locked(d1)"), negated_leaf_name("locked"), {"d1"}, {"door"}});
  v.add_action(LeafInfo{"unlock(d1)", "unlock", {"d1"}, {"d"}});
  return v;
}

TEST(NegatedLeaf, SpellingAndGenomeRoundTrip) {
  EXPECT_EQ(negated_leaf_name("locked(d1)"), "!locked(d1)");
  const Vocabulary v = door_vocabulary();
  const GenomeParse parsed = parse_genome("f( !locked(d1) s( locked(d1) unlock(d1) ) )", v);
  ASSERT_TRUE(parsed.ok()) << parsed.errors.front().message;
  EXPECT_EQ(parsed.tree[1].kind, NodeKind::Condition);
  EXPECT_EQ(parsed.tree[1].leaf, 1);  // the negated one, not locked(d1)
  EXPECT_EQ(parsed.tree[3].leaf, 0);
  EXPECT_EQ(to_genome(parsed.tree, v), "f( !locked(d1) s( locked(d1) unlock(d1) ) )");
  // A '!' that starts no name is still an unexpected character.
  EXPECT_FALSE(parse_genome("f( ! locked(d1) )", v).ok());
}

TEST(NegatedLeaf, JsonAndXmlRoundTrip) {
  const Vocabulary v = door_vocabulary();
  const GenomeParse parsed = parse_genome("f( !locked(d1) s( locked(d1) unlock(d1) ) )", v);
  ASSERT_TRUE(parsed.ok());
  const TreeParse from_json = tree_from_json(to_json(parsed.tree, v), v);
  ASSERT_TRUE(from_json.ok()) << from_json.error->message;
  EXPECT_EQ(from_json.tree.nodes(), parsed.tree.nodes());
  const std::string xml = to_btcpp_xml(parsed.tree, v);
  EXPECT_NE(xml.find("<NotLocked"), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"!locked(d1)\""), std::string::npos) << xml;
  const TreeParse from_xml = parse_btcpp_xml(xml, v);
  ASSERT_TRUE(from_xml.ok()) << from_xml.error->message;
  EXPECT_EQ(from_xml.tree.nodes(), parsed.tree.nodes());
}

}  // namespace
}  // namespace btforge::bt
