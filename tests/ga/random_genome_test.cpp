#include <gtest/gtest.h>

#include <set>

#include "btforge/ga/random_genome.hpp"
#include "ga_fixture.hpp"

namespace btforge::ga {
namespace {

TEST(RandomGenome, ValidWithTheStartLengthAndAControlRoot) {
  testing::Tower tower;
  Rng rng(7);
  const GeneSet genes = tower.genes();
  std::set<std::string> distinct;
  for (int length : {2, 3, 5, 8, 13, 30}) {
    for (int k = 0; k < 300; ++k) {
      const bt::Tree t = random_genome(genes, {length, 0.5, 1000}, rng);
      ASSERT_EQ(t.structure_error(), "");
      ASSERT_EQ(static_cast<int>(t.size()), length);
      ASSERT_TRUE(bt::is_control(t[0].kind));
      const std::string g = tower.text(t);
      ASSERT_EQ(g.back(), ')') << "closed by up-nodes";
      distinct.insert(g);
    }
  }
  EXPECT_GT(distinct.size(), 1500u);
}

TEST(RandomGenome, SameSeedSameGenome) {
  testing::Tower tower;
  const GeneSet genes = tower.genes();
  Rng a(99), b(99);
  for (int k = 0; k < 50; ++k)
    EXPECT_EQ(random_genome(genes, {6, 0.5, 1000}, a), random_genome(genes, {6, 0.5, 1000}, b));
}

TEST(RandomGenome, RejectsLengthOne) {
  testing::Tower tower;
  Rng rng(1);
  EXPECT_THROW(random_genome(tower.genes(), {1, 0.5, 1000}, rng), std::invalid_argument);
}

}  // namespace
}  // namespace btforge::ga
