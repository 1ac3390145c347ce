#pragma once
// How long the gripper's motions take (Simbody-free): the physics world moves by these
// (btforge/sim/physics/skill_host.cpp move_to), and the symbolic world times the skills' actions
// by them (skill_timing.hpp), so the two agree on a scene's geometry and speeds.
#include <array>

#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

// One phase of a speed profile along a straight line (m/s): the speed turns from v0 to v1
// along a smoothstep (or holds) over `seconds`.
struct MotionPhase {
  double seconds = 0.0, v0 = 0.0, v1 = 0.0;
};
using MotionPhases = std::array<MotionPhase, 5>;

inline constexpr double kWristTurnRate = 2.0;      // rad/s: average wrist turn rate of a motion
inline constexpr double kCarryRamp = 1.0 / 6.0;    // of a carry's duration to reach its cruise speed, and to stop
inline constexpr double kPressRampSeconds = 0.05;  // press's force ramps up over this, then holds press_hold

// A carry that slows before its target, as an arm approaching where it will set a brick down
// does: over its first `cruise_seconds` it ramps up (over `ramp` of that time) and cruises to
// cover all but the last `approach_distance`, which it travels at `approach_speed`, and stops
// along a smoothstep over `stop_seconds`. The cruise speed is what covers the distance before
// the approach in cruise_seconds; a carry too short for a cruise faster than the approach is
// travelled at the approach speed throughout. Returns the phases' count (0: too short for
// either, use minimum jerk) and writes them to `out`.
int approach_profile(double distance, double cruise_seconds, double ramp, double approach_distance,
                     double approach_speed, double stop_seconds, MotionPhases& out);
// The sum of the phases' durations.
double profile_seconds(const MotionPhases& phases, int count);

// A brick carried across at carry height (GripperConfig's approach): the phases of its motion
// over `distance`, the wrist turning `turn` rad; 0 when too short for a profile.
int carry_profile(const GripperConfig& g, double distance, double turn, MotionPhases& out);
// Seconds of a motion over `distance` turning `turn`: a carry across at carry height
// (`carried_across`) takes its profile's time; any other motion (minimum jerk) takes
// distance / speed, turn / kWristTurnRate, and never less than min_motion_seconds.
double motion_seconds(const GripperConfig& g, double distance, double turn, bool carried_across);

// The smoothstep 10 x^3 - 15 x^4 + 6 x^5 on x in [0, 1], its slope, and its integral over [0, x]:
// the shape of a minimum-jerk move (its position) and of a ramp between two speeds (the speed).
// One evaluation, so that every caller rounds alike (motion_progress, physics' drop timing).
struct Smoothstep {
  double shape = 0.0, slope = 0.0, area = 0.0;
};
inline Smoothstep smoothstep(double x) {
  const double x2 = x * x, x3 = x2 * x;
  return {x3 * (10.0 - 15.0 * x + 6.0 * x2), 30.0 * x2 * (1.0 - 2.0 * x + x2), x2 * x2 * (2.5 - 3.0 * x + x2)};
}

// How far a motion of `duration` s over `length` m that started at clock time `t0` has come at
// time `t`, as fractions of the line: s (done), ds (per s) and dds (per s^2). Its profile:
// `count` > 0 phases (approach_profile), else a cruise between ramps each `ramp` of the duration
// (0 < ramp < 0.5), else minimum jerk. The one evaluation of the profile: the physics world's
// reference (btforge/sim/physics/gripper.cpp GripperPath::at, t0 the motion's start in simulated
// time) and the symbolic world's hand at a halt (skill_timing.hpp SkillRun::where, t0 = 0) call
// it. A phase's start is t0 plus the phases before it, and its progress t minus that start: so
// GripperPath::at rounds as it always has. Passing (t - t0, 0) instead gives the same figures to
// a few ulps, and a carry's reference then sits on the other side of an exact boundary: the tick
// that ends where the approach begins lands 0.06 m from its target in one rounding and 1.4e-17 m
// closer in the other (docs/ARCHITECTURE.md "Symbolic timings from the hand's place").
struct MotionProgress {
  double s = 0.0, ds = 0.0, dds = 0.0;
};
MotionProgress motion_progress(double t, double t0, double duration, double length, double ramp,
                               const MotionPhases& phases, int count);

}  // namespace btforge::sim::physics
