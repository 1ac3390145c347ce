#pragma once
// The crawl guard: ends an episode whose integration has become too slow to finish (a contact
// too stiff for the stepper collapsing into tiny steps), measured in this thread's CPU time.
// Two limits from physics.integrator (scene_config.hpp IntegratorConfig): max_tick_cpu_seconds
// for one 0.1 s tick, max_cpu_seconds for the last simulated second (kWindowTicks ticks). The
// physics world's tick loop (physics_world.cpp) opens and closes each tick here and asks check()
// at its end; its stepping (integration.cpp) asks every kCheckSteps integrator steps.
// Simbody-free: the decision is a function of the CPU times given, so tests feed it times.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "sim/physics/scene_config.hpp"

namespace btforge::sim::physics {

// This thread's CPU clock (s): neither a loaded machine nor other threads (GA evaluation) make a
// healthy episode look slow.
double thread_cpu_seconds();

class CrawlGuard {
 public:
  static constexpr std::uint64_t kCheckSteps = 200;  // integrator steps between two checks (well under 0.1 s CPU)
  static constexpr std::size_t kWindowTicks = 10;    // the last simulated second

  // Forgets the ticks of the last episode.
  void reset() { tick_cpu_.clear(); }
  // A tick starts at CPU time `cpu_now`.
  void begin_tick(double cpu_now) { tick_start_ = cpu_now; }
  // CPU seconds this tick has taken so far.
  double tick_seconds(double cpu_now) const { return cpu_now - tick_start_; }
  // CPU seconds of the last kWindowTicks ticks, this one so far included, and how many ticks that is.
  double window_seconds(double cpu_now) const;
  std::size_t window_ticks() const;

  struct Closed {
    double tick = 0.0;      // CPU seconds of the tick just closed
    double second = 0.0;    // of the last ticks kept, that one included
    std::size_t ticks = 0;  // how many ticks `second` covers
  };
  // The tick ends at `cpu_now`; it joins the window (the oldest leaves it beyond kWindowTicks).
  Closed end_tick(double cpu_now);

  // The fault when this tick's integration (`tick` CPU seconds so far) took more than
  // max_tick_cpu_seconds, or the last `ticks` ticks' (`second`) more than max_cpu_seconds; empty
  // otherwise. `now` (simulated s) and `steps` (integrator steps in this tick) go into the text.
  // Checked every kCheckSteps steps and at each tick's end, so a crawl ends after about
  // max_tick_cpu_seconds of CPU time once it collapses into tiny steps (1 by default: 2 s, with
  // the slowdown before, of wall time while the thread has a core to itself), a sustained
  // slowness after about max_cpu_seconds. Two limits because a pile-up after drops among 12
  // bricks costs up to about 2 CPU s in its simulated second but spread over several ticks,
  // while a crawl piles up in one tick. CPU time, not wall time, so that the outcome of an
  // episode does not depend on the machine's load (on this 2-core machine loaded six times over,
  // healthy drop episodes took more than 1 s of wall time per simulated second).
  static std::string check(double tick, double second, std::size_t ticks, const IntegratorConfig& limits, double now,
                           std::uint64_t steps);

 private:
  std::deque<double> tick_cpu_;  // CPU seconds of the last ticks' advance(), newest last
  double tick_start_ = 0.0;      // CPU clock when this tick began
};

}  // namespace btforge::sim::physics
