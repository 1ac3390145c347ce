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

MotionProgress motion_progress(double t, double t0, double duration, double length, double ramp,
                               const MotionPhases& phases, int count) {
  MotionProgress m;
  if (duration <= 0.0 || t >= t0 + duration) {
    m.s = 1.0;
    return m;
  }
  const double tau = std::max(0.0, (t - t0) / duration);
  if (count > 0 && length > 0.0) {
    // Each phase's smoothstep between its speeds. The phases' starts are clock times from t0,
    // not times since t0: the physics world's carries have always been rounded so (gripper_motion.hpp).
    double start = t0, covered = 0.0;
    const auto n = static_cast<std::size_t>(count);
    for (std::size_t i = 0; i < n; ++i) {
      const MotionPhase& ph = phases[i];
      const bool last = i + 1 == n;
      if (ph.seconds <= 0.0 && !last) continue;
      if (t < start + ph.seconds || last) {
        const double x = ph.seconds > 0.0 ? std::clamp((t - start) / ph.seconds, 0.0, 1.0) : 1.0;
        const Smoothstep f = smoothstep(x);
        const double dv = ph.v1 - ph.v0;
        m.s = (covered + ph.seconds * (ph.v0 * x + dv * f.area)) / length;
        m.ds = (ph.v0 + dv * f.shape) / length;
        m.dds = ph.seconds > 0.0 ? dv * f.slope / (ph.seconds * length) : 0.0;
        break;
      }
      covered += ph.seconds * 0.5 * (ph.v0 + ph.v1);
      start += ph.seconds;
    }
  } else if (ramp > 0.0 && ramp < 0.5) {
    // Cruise: the speed rises along a smoothstep (10 x^3 - 15 x^4 + 6 x^5) over the first
    // `ramp`, holds, and falls symmetrically; v = 1 / (1 - ramp) keeps the duration.
    const double v = 1.0 / (1.0 - ramp);
    const bool falling = tau > 1.0 - ramp;
    const double u = falling ? 1.0 - tau : tau;
    if (u < ramp) {
      const Smoothstep f = smoothstep(u / ramp);  // shape: speed / v
      m.s = v * ramp * f.area;
      m.ds = v * f.shape / duration;
      m.dds = v * f.slope / (ramp * duration * duration);
    } else {
      m.s = v * (0.5 * ramp + (u - ramp));
      m.ds = v / duration;
    }
    if (falling) {
      m.s = 1.0 - m.s;
      m.dds = -m.dds;
    }
  } else {
    // Minimum jerk: s = 10 tau^3 - 15 tau^4 + 6 tau^5.
    const double tau2 = tau * tau;
    const Smoothstep f = smoothstep(tau);
    m.s = f.shape;
    m.ds = f.slope / duration;
    m.dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * tau2) / (duration * duration);
  }
  return m;
}

}  // namespace btforge::sim::physics
