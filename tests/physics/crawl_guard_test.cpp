// The crawl guard (btforge/sim/physics/crawl_guard.hpp) decides from counted work alone: these tests give
// it the realization counts a tick's counter readings would, and nothing else (no clock).
#include <gtest/gtest.h>

#include "btforge/sim/physics/crawl_guard.hpp"

namespace btforge::testing {
namespace {

using sim::physics::CrawlGuard;

sim::physics::IntegratorConfig limits() {
  sim::physics::IntegratorConfig in;
  in.max_tick_realizations = 1000;
  in.max_second_realizations = 3000;
  return in;
}

TEST(CrawlGuardTest, WithinBothLimitsIsNoFault) { EXPECT_EQ(CrawlGuard::check(1000, 3000, 10, limits(), 1.0), ""); }

TEST(CrawlGuardTest, ATickOverItsLimitIsAFaultNamingTheLimitAndTheSimulatedTime) {
  const std::string f = CrawlGuard::check(1250, 1250, 1, limits(), 0.4);
  EXPECT_EQ(f.rfind("numerical failure: the integrator crawls: this 0.1 s tick took more than 1000 state "
                    "realizations (physics.integrator.max_tick_realizations) at t = 0.400 s",
                    0),
            0u)
      << f;
}

TEST(CrawlGuardTest, ASecondOfCheapTicksOverItsLimitIsAFaultNamingTheSimulatedSpan) {
  const std::string f = CrawlGuard::check(500, 3500, 10, limits(), 2.0);
  EXPECT_NE(f.find("the last 1.0 s simulated took more than 3000 state realizations "
                   "(physics.integrator.max_second_realizations)"),
            std::string::npos)
      << f;
  // The tick limit is named first when both are over.
  EXPECT_NE(CrawlGuard::check(1500, 3500, 10, limits(), 2.0).find("max_tick_realizations"), std::string::npos);
}

// The text names the limit, not the count reached: where in a tick the check fell does not show.
TEST(CrawlGuardTest, TheReasonIsTheSameWhateverCountWentOverTheLimit) {
  EXPECT_EQ(CrawlGuard::check(1001, 1001, 3, limits(), 0.7), CrawlGuard::check(987654, 987654, 3, limits(), 0.7));
  EXPECT_EQ(CrawlGuard::check(10, 3001, 10, limits(), 0.7), CrawlGuard::check(999, 40000, 10, limits(), 0.7));
}

TEST(CrawlGuardTest, TheWindowHoldsTheLastSecondThisTickIncluded) {
  CrawlGuard g;
  std::uint64_t work = 100;
  // Twelve closed ticks of 10, 20, ..., 120 realizations: the window keeps the last ten.
  for (std::uint64_t k = 1; k <= 12; ++k) {
    g.begin_tick(work);
    work += 10 * k;
    const CrawlGuard::Closed c = g.end_tick(work);
    EXPECT_EQ(c.tick, 10 * k);
    EXPECT_EQ(c.ticks, std::min<std::size_t>(k, CrawlGuard::kWindowTicks));
    if (k == 12) {
      EXPECT_EQ(c.second, 30u + 40 + 50 + 60 + 70 + 80 + 90 + 100 + 110 + 120);
    }
  }
  // A tick under way counts with the nine before it.
  g.begin_tick(work);
  EXPECT_EQ(g.tick_work(work + 25), 25u);
  EXPECT_EQ(g.window_ticks(), CrawlGuard::kWindowTicks);
  EXPECT_EQ(g.window_work(work + 25), 25u + 40 + 50 + 60 + 70 + 80 + 90 + 100 + 110 + 120);
}

TEST(CrawlGuardTest, AResetEpisodeStartsWithAnEmptyWindow) {
  CrawlGuard g;
  g.begin_tick(0);
  g.end_tick(2000);
  g.reset();
  g.begin_tick(5000);
  EXPECT_EQ(g.window_ticks(), 1u);
  EXPECT_EQ(g.window_work(5500), 500u);
  const CrawlGuard::Closed c = g.end_tick(5500);
  EXPECT_EQ(c.ticks, 1u);
  EXPECT_EQ(c.second, 500u);
}

}  // namespace
}  // namespace btforge::testing
