// IdVector / IdSpan (btforge/bt/ids.hpp): tables indexed by the id itself. This file is built
// with the id checks on (tests/bt/CMakeLists.txt), so the negative-id checks run in Release too;
// it instantiates the templates only over types of its own, so no other object file holds a
// copy built without them.
#include "btforge/bt/ids.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "btforge/bt/tree.hpp"

namespace btforge::bt {
namespace {

struct Entry {
  std::string name;
  bool operator==(const Entry& o) const { return name == o.name; }
};
using EntryId = std::int16_t;

TEST(Ids, ToIndexIsTheIdForEveryNonNegativeId) {
  EXPECT_EQ(to_index(EntryId{0}), 0u);
  EXPECT_EQ(to_index(EntryId{7}), 7u);
  EXPECT_EQ(to_index(EntryId{32767}), 32767u);
}

TEST(Ids, IdVectorIndexesByIdAndKeepsTheVectorsSizes) {
  IdVector<Entry, EntryId> v(3, Entry{"x"});
  v[EntryId{1}].name = "one";
  v.push_back(Entry{"three"});
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[EntryId{0}].name, "x");
  EXPECT_EQ(v[EntryId{1}].name, "one");
  EXPECT_EQ(v[EntryId{3}].name, "three");
  EXPECT_EQ(v.vector()[1].name, "one");  // the same storage the vector interface sees
  std::string all;
  for (const Entry& e : v) all += e.name + ",";
  EXPECT_EQ(all, "x,one,x,three,");
  v.assign(2, Entry{"y"});
  EXPECT_EQ(v, (IdVector<Entry, EntryId>{Entry{"y"}, Entry{"y"}}));
}

TEST(Ids, ContainsRejectsNoneAndIdsPastTheEnd) {
  const IdVector<Entry, EntryId> v(2);
  EXPECT_TRUE(v.contains(0));
  EXPECT_TRUE(v.contains(1));
  EXPECT_FALSE(v.contains(2));
  EXPECT_FALSE(v.contains(-1));
  const IdSpan<Entry, EntryId> s = v;
  EXPECT_TRUE(s.contains(1));
  EXPECT_FALSE(s.contains(-1));
  EXPECT_FALSE(s.contains(2));
}

TEST(Ids, IdSpanReadsATableOwnedElsewhere) {
  const std::vector<Entry> table{{"a"}, {"b"}, {"c"}};
  const IdSpan<Entry, EntryId> s(table);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(&s[EntryId{2}], &table[2]);  // a view: no copy
  const IdSpan<Entry, EntryId> none;
  EXPECT_FALSE(none.contains(0));
  EXPECT_TRUE(none.empty());
}

TEST(Ids, TreeNodeTakesTheNodesPosition) {
  const Tree t =
      Tree::make_control(NodeKind::Sequence, {Tree::make_leaf(Node::condition(4)), Tree::make_leaf(Node::action(9))});
  EXPECT_EQ(t.node(0).kind, NodeKind::Sequence);
  EXPECT_EQ(t.node(1).leaf, 4);
  EXPECT_EQ(t.node(std::int32_t{2}).leaf, 9);
}

#ifdef NDEBUG
#error "tests/bt/ids_test.cpp must be built with assertions (see tests/bt/CMakeLists.txt)"
#endif

TEST(IdsDeathTest, ANegativeIdIsCaughtNotTurnedIntoAHugeIndex) {
  IdVector<Entry, EntryId> v(2);
  const IdSpan<Entry, EntryId> s = v;
  EXPECT_DEATH(v[EntryId{-1}], "negative id");
  EXPECT_DEATH(s[EntryId{-1}], "negative id");
  EXPECT_DEATH(to_index(EntryId{-1}), "negative id");
}

TEST(IdsDeathTest, AnIdPastTheEndIsCaught) {
  IdVector<Entry, EntryId> v(2);
  const IdSpan<Entry, EntryId> s = v;
  EXPECT_DEATH(v[EntryId{2}], "past the end");
  EXPECT_DEATH(s[EntryId{2}], "past the end");
}

}  // namespace
}  // namespace btforge::bt
