#include <gtest/gtest.h>

#include "btforge/ga/crossover.hpp"
#include "btforge/ga/random_genome.hpp"
#include "ga_fixture.hpp"

namespace btforge::ga {
namespace {

using testing::tower;

TEST(Crossover, SwapsTheChosenSubtrees) {
  const bt::Tree x = tower().tree("s( f( on(red,target) place(red,target) ) pick(red,table) )");
  const bt::Tree y = tower().tree("f( hand_empty s( holding(blue) place(blue,green) ) )");
  auto [a, b] = swap_subtrees(x, 1, y, 2);
  EXPECT_EQ(tower().text(a), "s( s( holding(blue) place(blue,green) ) pick(red,table) )");
  EXPECT_EQ(tower().text(b), "f( hand_empty f( on(red,target) place(red,target) ) )");
  // A single leaf for a large subtree.
  auto [c, d] = swap_subtrees(x, 4, y, 2);
  EXPECT_EQ(tower().text(c), "s( f( on(red,target) place(red,target) ) s( holding(blue) place(blue,green) ) )");
  EXPECT_EQ(tower().text(d), "f( hand_empty pick(red,table) )");
}

TEST(Crossover, ThousandsOfRandomPairsGiveValidTrees) {
  Rng rng(21);
  const GeneSet genes = tower().genes({"s", "f", "p", "p2", "sm"});
  int differ = 0;
  for (int k = 0; k < 5000; ++k) {
    const bt::Tree x = random_genome(genes, {2 + static_cast<int>(rng.below(20)), 0.5, 1000}, rng);
    const bt::Tree y = random_genome(genes, {2 + static_cast<int>(rng.below(20)), 0.5, 1000}, rng);
    auto offspring = crossover(x, y, rng);
    ASSERT_TRUE(offspring.has_value());
    const auto& [a, b] = *offspring;
    ASSERT_EQ(a.structure_error(), "") << tower().text(x) << " x " << tower().text(y);
    ASSERT_EQ(b.structure_error(), "") << tower().text(x) << " x " << tower().text(y);
    ASSERT_EQ(a.size() + b.size(), x.size() + y.size()) << "crossover only moves nodes";
    ASSERT_TRUE(bt::is_control(a[0].kind)) << "the root is never a crossover point";
    ASSERT_EQ(tower().tree(tower().text(a)), a);
    if (a != x) ++differ;
  }
  EXPECT_GT(differ, 4500);
}

TEST(Crossover, OneNodeParentSwapsAsAWhole) {
  Rng rng(1);
  const bt::Tree leaf = tower().tree("pick(red,table)");
  const bt::Tree y = tower().tree("s( hand_empty press(green,red) )");
  auto offspring = crossover(leaf, y, rng);
  ASSERT_TRUE(offspring);
  EXPECT_EQ(offspring->first.size(), 1u);
  EXPECT_EQ(offspring->second.size(), 3u);
  EXPECT_EQ(offspring->second.structure_error(), "");
}

TEST(Crossover, AcceptRejectingEverythingGivesNothing) {
  Rng rng(1);
  const bt::Tree x = tower().solution();
  EXPECT_FALSE(crossover(x, x, rng, 50, [](const bt::Tree&, const bt::Tree&) { return false; }).has_value());
}

}  // namespace
}  // namespace btforge::ga
