#include "sim/physics/crawl_guard.hpp"

#include <time.h>

#include <algorithm>

#include "bt/world.hpp"
#include "sim/physics/number_text.hpp"

namespace btforge::sim::physics {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double CrawlGuard::window_seconds(double cpu_now) const {
  double sum = cpu_now - tick_start_;
  const std::size_t first = tick_cpu_.size() >= kWindowTicks ? tick_cpu_.size() - (kWindowTicks - 1) : 0;
  for (std::size_t i = first; i < tick_cpu_.size(); ++i) sum += tick_cpu_[i];
  return sum;
}

std::size_t CrawlGuard::window_ticks() const { return std::min(tick_cpu_.size() + 1, kWindowTicks); }

CrawlGuard::Closed CrawlGuard::end_tick(double cpu_now) {
  tick_cpu_.push_back(cpu_now - tick_start_);
  if (tick_cpu_.size() > kWindowTicks) tick_cpu_.pop_front();
  Closed c;
  for (double t : tick_cpu_) c.second += t;
  c.tick = tick_cpu_.back();
  c.ticks = tick_cpu_.size();
  return c;
}

std::string CrawlGuard::check(double tick, double second, std::size_t ticks, const IntegratorConfig& in, double now,
                              std::uint64_t steps) {
  std::string what;
  if (tick > in.max_tick_cpu_seconds)
    what = "this 0.1 s tick took " + fmt("%.2f", tick) + " s CPU (physics.integrator.max_tick_cpu_seconds " +
           fmt("%g", in.max_tick_cpu_seconds) + ")";
  else if (second > in.max_cpu_seconds)
    what = "the last " + fmt("%.1f", bt::kTickSeconds * static_cast<double>(ticks)) + " s simulated took " +
           fmt("%.2f", second) + " s CPU (physics.integrator.max_cpu_seconds " + fmt("%g", in.max_cpu_seconds) + ")";
  else
    return {};
  return "numerical failure: the integrator crawls: " + what + " at t = " + fmt("%.3f", now) + " s, " +
         std::to_string(steps) +
         " steps in this tick; a contact too stiff for the stepper (physics.contact.stiffness, "
         "physics.integrator.accuracy) or a held brick dragged through others (physics.gripper.carry_height)";
}

}  // namespace btforge::sim::physics
