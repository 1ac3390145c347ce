#include "btforge/sim/physics/crawl_guard.hpp"

#include <algorithm>

#include "btforge/bt/world.hpp"
#include "btforge/sim/number_text.hpp"

namespace btforge::sim::physics {

std::uint64_t CrawlGuard::window_work(std::uint64_t work_now) const {
  std::uint64_t sum = work_now - tick_start_;
  const std::size_t first = tick_work_.size() >= kWindowTicks ? tick_work_.size() - (kWindowTicks - 1) : 0;
  for (std::size_t i = first; i < tick_work_.size(); ++i) sum += tick_work_[i];
  return sum;
}

std::size_t CrawlGuard::window_ticks() const { return std::min(tick_work_.size() + 1, kWindowTicks); }

CrawlGuard::Closed CrawlGuard::end_tick(std::uint64_t work_now) {
  tick_work_.push_back(work_now - tick_start_);
  if (tick_work_.size() > kWindowTicks) tick_work_.pop_front();
  Closed c;
  for (std::uint64_t w : tick_work_) c.second += w;
  c.tick = tick_work_.back();
  c.ticks = tick_work_.size();
  return c;
}

std::string CrawlGuard::check(std::uint64_t tick, std::uint64_t second, std::size_t ticks, const IntegratorConfig& in,
                              double now) {
  std::string what;
  if (tick > static_cast<std::uint64_t>(in.max_tick_realizations))
    what = "this 0.1 s tick took more than " + std::to_string(in.max_tick_realizations) +
           " state realizations (physics.integrator.max_tick_realizations)";
  else if (second > static_cast<std::uint64_t>(in.max_second_realizations))
    what = "the last " + fmt("%.1f", bt::kTickSeconds * static_cast<double>(ticks)) + " s simulated took more than " +
           std::to_string(in.max_second_realizations) +
           " state realizations (physics.integrator.max_second_realizations)";
  else
    return {};
  return "numerical failure: the integrator crawls: " + what + " at t = " + fmt("%.3f", now) +
         " s; a contact too stiff for the stepper (physics.contact.stiffness, physics.integrator.accuracy) or a "
         "held brick dragged through others (physics.gripper.carry_height)";
}

}  // namespace btforge::sim::physics
