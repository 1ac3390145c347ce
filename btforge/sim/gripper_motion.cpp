#include "btforge/sim/gripper_motion.hpp"

#include <algorithm>
#include <cmath>

namespace btforge::sim::physics {

int approach_profile(double distance, double cruise_seconds, double ramp, double approach_distance,
                     double approach_speed, double stop_seconds, MotionPhases& out) {
  using Phase = MotionPhase;
  const double stop_distance = 0.5 * approach_speed * stop_seconds;
  if (approach_speed <= 0.0 || stop_seconds <= 0.0 || distance < 2.0 * stop_distance) return 0;
  const double before = distance - approach_distance;
  const double t_ramp = ramp * cruise_seconds;
  // The cruise that covers `before` in cruise_seconds, its last ramp ending at the approach speed.
  const double cruise = before > 0.0 && cruise_seconds > t_ramp
                            ? (before - 0.5 * approach_speed * t_ramp) / (cruise_seconds - t_ramp)
                            : 0.0;
  if (cruise <= approach_speed || t_ramp <= 0.0) {
    // At the approach speed throughout: up, hold, stop.
    out[0] = Phase{stop_seconds, 0.0, approach_speed};
    out[1] = Phase{(distance - 2.0 * stop_distance) / approach_speed, approach_speed, approach_speed};
    out[2] = Phase{stop_seconds, approach_speed, 0.0};
    return 3;
  }
  out[0] = Phase{t_ramp, 0.0, cruise};
  out[1] = Phase{cruise_seconds - 2.0 * t_ramp, cruise, cruise};
  out[2] = Phase{t_ramp, cruise, approach_speed};
  out[3] = Phase{std::max(0.0, approach_distance - stop_distance) / approach_speed, approach_speed, approach_speed};
  out[4] = Phase{stop_seconds, approach_speed, 0.0};
  return 5;
}

double profile_seconds(const MotionPhases& phases, int count) {
  double total = 0.0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) total += phases[i].seconds;
  return total;
}

int carry_profile(const GripperConfig& g, double distance, double turn, MotionPhases& out) {
  const double cruise = std::max(
      {g.min_motion_seconds, std::max(0.0, distance - g.approach_distance) / g.speed, std::abs(turn) / kWristTurnRate});
  // The approach's constants are the scene's (GripperConfig: why a carry slows before its target).
  return approach_profile(distance, cruise, kCarryRamp, g.approach_distance, g.approach_speed, g.approach_stop, out);
}

double motion_seconds(const GripperConfig& g, double distance, double turn, bool carried_across) {
  MotionPhases phases;
  if (carried_across)
    if (const int n = carry_profile(g, distance, turn, phases)) return profile_seconds(phases, n);
  return std::max({g.min_motion_seconds, distance / g.speed, std::abs(turn) / kWristTurnRate});
}

}  // namespace btforge::sim::physics
