#pragma once
// The crawl guard: a safety net that ends an episode whose integration has become too costly to
// finish (a contact too stiff for the stepper collapsing into tiny steps). It counts work, never
// time: the state realizations the stepper made (stepper.hpp Stepper::realizations, the unit
// nearly all of the stepping's CPU time goes into), so its decision is a pure function of the
// simulation and the same on every machine at every load. Two limits from physics.integrator
// (scene_config.hpp IntegratorConfig): max_tick_realizations for one 0.1 s tick,
// max_second_realizations for the last simulated second (kWindowTicks ticks). The physics world's
// tick loop (physics_world.cpp) opens and closes each tick here and asks check() at its end; its
// stepping (integration.cpp) asks every kCheckSteps integrator steps.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

class CrawlGuard {
 public:
  static constexpr std::uint64_t kCheckSteps = 50;  // integrator steps between two checks
  static constexpr std::size_t kWindowTicks = 10;   // the last simulated second

  // Forgets the ticks of the last episode.
  void reset() { tick_work_.clear(); }
  // A tick starts when the work counter reads `work_now`.
  void begin_tick(std::uint64_t work_now) { tick_start_ = work_now; }
  // Work this tick has taken so far.
  std::uint64_t tick_work(std::uint64_t work_now) const { return work_now - tick_start_; }
  // Work of the last kWindowTicks ticks, this one so far included, and how many ticks that is.
  std::uint64_t window_work(std::uint64_t work_now) const;
  std::size_t window_ticks() const;

  struct Closed {
    std::uint64_t tick = 0;    // work of the tick just closed
    std::uint64_t second = 0;  // of the last ticks kept, that one included
    std::size_t ticks = 0;     // how many ticks `second` covers
  };
  // The tick ends at `work_now`; it joins the window (the oldest leaves it beyond kWindowTicks).
  Closed end_tick(std::uint64_t work_now);

  // The fault when this tick's integration (`tick` realizations so far) took more than
  // max_tick_realizations, or the last `ticks` ticks' (`second`) more than
  // max_second_realizations; empty otherwise. The text names the limit passed and the simulated
  // time `now`, never the count reached, which depends on where in a tick the check fell.
  static std::string check(std::uint64_t tick, std::uint64_t second, std::size_t ticks, const IntegratorConfig& limits,
                           double now);

 private:
  std::deque<std::uint64_t> tick_work_;  // work of the last ticks' advance(), newest last
  std::uint64_t tick_start_ = 0;         // work counter when this tick began
};

}  // namespace btforge::sim::physics
