#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "btforge/ga/selection.hpp"

namespace btforge::ga {
namespace {

std::vector<double> costs_0_to(std::size_t n) {
  std::vector<double> c;
  for (std::size_t i = 0; i < n; ++i) c.push_back(static_cast<double>((i * 7) % n));  // a permutation of 0..n-1
  return c;
}

TEST(Selection, TournamentSelectsDistinctWinnersAndAlwaysTheBest) {
  Rng rng(1);
  for (std::size_t n : {2u, 3u, 5u, 8u, 12u, 16u, 17u, 31u}) {
    const auto costs = costs_0_to(n);
    const std::size_t best = static_cast<std::size_t>(std::min_element(costs.begin(), costs.end()) - costs.begin());
    for (std::size_t k = 1; k <= n; ++k) {
      for (int trial = 0; trial < 20; ++trial) {
        const auto w = tournament_selection(costs, k, rng);
        ASSERT_EQ(w.size(), k);
        ASSERT_EQ(std::set<std::size_t>(w.begin(), w.end()).size(), k) << "n " << n << " k " << k;
        ASSERT_NE(std::find(w.begin(), w.end(), best), w.end()) << "the best never loses a match";
      }
    }
  }
}

TEST(Selection, TournamentOfPairsNeverPicksTheWorstHalfTwice) {
  // 16 entries, 8 winners: one round of pairs, so each winner beat one loser: the worst never
  // wins and the winners' costs are below the median on average.
  Rng rng(2);
  const auto costs = costs_0_to(16);
  const std::size_t worst = static_cast<std::size_t>(std::max_element(costs.begin(), costs.end()) - costs.begin());
  std::vector<int> count(16, 0);
  for (int trial = 0; trial < 2000; ++trial) {
    for (std::size_t i : tournament_selection(costs, 8, rng)) ++count[i];
  }
  EXPECT_EQ(count[worst], 0);
  // Cost c wins a random pair with probability c'/15 where c' = 15 - c: the selection counts
  // decrease with cost.
  for (std::size_t i = 0; i < 16; ++i) {
    const double expected = 2000.0 * (15.0 - costs[i]) / 15.0;
    EXPECT_NEAR(count[i], expected, 120.0) << "cost " << costs[i];
  }
}

TEST(Selection, MoreWinnersThanEntriesRunsMoreBrackets) {
  Rng rng(3);
  const auto w = tournament_selection({3.0, 1.0, 2.0}, 7, rng);
  EXPECT_EQ(w.size(), 7u);
  EXPECT_EQ(std::count(w.begin(), w.end(), 1u), 3);  // in each of the three brackets
}

TEST(Selection, ElitistTakesTheCheapestInOrder) {
  const std::vector<double> costs{5.0, 1.0, 3.0, 1.0, 9.0};
  EXPECT_EQ(elitist_selection(costs, 3), (std::vector<std::size_t>{1, 3, 2}));
  EXPECT_EQ(elitist_selection(costs, 0), (std::vector<std::size_t>{}));
  EXPECT_EQ(elitist_selection(costs, 7), (std::vector<std::size_t>{1, 3, 2, 0, 4, 1, 3}));
}

TEST(Selection, SameSeedSameSelection) {
  Rng a(42), b(42);
  const auto costs = costs_0_to(16);
  EXPECT_EQ(select_parents(SelectionMethod::Tournament, costs, 6, a),
            select_parents(SelectionMethod::Tournament, costs, 6, b));
}

}  // namespace
}  // namespace btforge::ga
