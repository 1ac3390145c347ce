// The crawl guard (sim/physics/crawl_guard.hpp) decides from CPU times alone: these tests give it
// the times a tick's clock readings would.
#include <gtest/gtest.h>

#include "sim/physics/crawl_guard.hpp"

namespace btforge::testing {
namespace {

using sim::physics::CrawlGuard;

sim::physics::IntegratorConfig limits() {
  sim::physics::IntegratorConfig in;
  in.max_tick_cpu_seconds = 1.0;
  in.max_cpu_seconds = 3.0;
  return in;
}

TEST(CrawlGuardTest, WithinBothLimitsIsNoFault) {
  EXPECT_EQ(CrawlGuard::check(0.99, 2.99, 10, limits(), 1.0, 100), "");
}

TEST(CrawlGuardTest, ASlowTickIsAFaultNamingItsLimit) {
  const std::string f = CrawlGuard::check(1.25, 1.25, 1, limits(), 0.4, 1234);
  EXPECT_EQ(f.rfind("numerical failure: the integrator crawls: this 0.1 s tick took 1.25 s CPU "
                    "(physics.integrator.max_tick_cpu_seconds 1) at t = 0.400 s, 1234 steps in this tick",
                    0),
            0u)
      << f;
}

TEST(CrawlGuardTest, ASlowSecondOfFastTicksIsAFaultNamingTheSimulatedSpan) {
  const std::string f = CrawlGuard::check(0.5, 3.5, 10, limits(), 2.0, 7);
  EXPECT_NE(f.find("the last 1.0 s simulated took 3.50 s CPU (physics.integrator.max_cpu_seconds 3)"),
            std::string::npos)
      << f;
  // The tick limit is named first when both are over.
  EXPECT_NE(CrawlGuard::check(1.5, 3.5, 10, limits(), 2.0, 7).find("max_tick_cpu_seconds"), std::string::npos);
}

TEST(CrawlGuardTest, TheWindowHoldsTheLastSecondThisTickIncluded) {
  CrawlGuard g;
  double cpu = 100.0;
  // Twelve closed ticks of 0.1, 0.2, ..., 1.2 s CPU: the window keeps the last ten.
  for (int k = 1; k <= 12; ++k) {
    g.begin_tick(cpu);
    cpu += 0.1 * k;
    const CrawlGuard::Closed c = g.end_tick(cpu);
    EXPECT_NEAR(c.tick, 0.1 * k, 1e-9);
    EXPECT_EQ(c.ticks, std::min<std::size_t>(k, CrawlGuard::kWindowTicks));
    if (k == 12) {
      EXPECT_NEAR(c.second, 0.3 + 0.4 + 0.5 + 0.6 + 0.7 + 0.8 + 0.9 + 1.0 + 1.1 + 1.2, 1e-9);
    }
  }
  // A tick under way counts with the nine before it.
  g.begin_tick(cpu);
  EXPECT_NEAR(g.tick_seconds(cpu + 0.25), 0.25, 1e-9);
  EXPECT_EQ(g.window_ticks(), CrawlGuard::kWindowTicks);
  EXPECT_NEAR(g.window_seconds(cpu + 0.25), 0.25 + 0.4 + 0.5 + 0.6 + 0.7 + 0.8 + 0.9 + 1.0 + 1.1 + 1.2, 1e-9);
}

TEST(CrawlGuardTest, AResetEpisodeStartsWithAnEmptyWindow) {
  CrawlGuard g;
  g.begin_tick(0.0);
  g.end_tick(2.0);
  g.reset();
  g.begin_tick(5.0);
  EXPECT_EQ(g.window_ticks(), 1u);
  EXPECT_DOUBLE_EQ(g.window_seconds(5.5), 0.5);
  const CrawlGuard::Closed c = g.end_tick(5.5);
  EXPECT_EQ(c.ticks, 1u);
  EXPECT_DOUBLE_EQ(c.second, 0.5);
}

TEST(CrawlGuardTest, TheThreadClockAdvancesWithWork) {
  const double t0 = sim::physics::thread_cpu_seconds();
  volatile double x = 0.0;
  for (int i = 0; i < 20000000 && sim::physics::thread_cpu_seconds() == t0; ++i) x = x + 1.0;
  EXPECT_GT(sim::physics::thread_cpu_seconds(), t0);
}

}  // namespace
}  // namespace btforge::testing
