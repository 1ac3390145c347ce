#pragma once
#include <gtest/gtest.h>

#include "btforge/ga/evolve.hpp"

namespace btforge::ga::testing {

// Two runs are the same when everything but wall time is.
inline void expect_same_run(const EvolveResult& a, const EvolveResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.best_genome, b.best_genome);
  EXPECT_EQ(a.best_cost, b.best_cost);
  EXPECT_TRUE(a.best_stats == b.best_stats);
  EXPECT_EQ(a.planner_cost, b.planner_cost);
  EXPECT_EQ(a.generations, b.generations);
  EXPECT_EQ(a.counters.evaluations, b.counters.evaluations);
  EXPECT_EQ(a.counters.cache_hits, b.counters.cache_hits);
  EXPECT_EQ(a.counters.episodes, b.counters.episodes);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) {
    const auto& x = a.history[g];
    const auto& y = b.history[g];
    EXPECT_EQ(x.generation, y.generation);
    EXPECT_EQ(x.best, y.best) << "generation " << g;
    EXPECT_EQ(x.median, y.median) << "generation " << g;
    EXPECT_EQ(x.mean, y.mean) << "generation " << g;
    EXPECT_EQ(x.evaluations, y.evaluations) << "generation " << g;
    EXPECT_EQ(x.cache_hits, y.cache_hits) << "generation " << g;
    EXPECT_EQ(x.episodes, y.episodes) << "generation " << g;
    EXPECT_EQ(x.best_genome, y.best_genome) << "generation " << g;
  }
}

}  // namespace btforge::ga::testing
