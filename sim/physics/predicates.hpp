#pragma once
// The geometric tests predicates are bound to (scene_config.hpp GeometricTest), on a snapshot of
// the bodies' poses. Tolerances come from the physics: section (DESIGN.md: 0.1-1 mm).
#include <vector>

#include <Simbody.h>

#include "sim/physics/gripper.hpp"
#include "sim/physics/scene_config.hpp"

namespace btforge::sim::physics {

struct PoseSnapshot {
  std::vector<SimTK::Transform> bricks;
  SimTK::Vec3 grasp_point{0};
  int grasped = -1;
  std::vector<Merge> merges;
};

class Geometry {
 public:
  explicit Geometry(const SceneConfig& config) : config_(config) {}

  // Yaw of a brick about z, and the difference of two yaws modulo the square footprint's 90 degrees.
  static double yaw_of(const SimTK::Rotation& R);
  static double yaw_difference_mod90(double a, double b);
  // Angle between the brick's z axis and the vertical, ignoring which way up.
  static double tilt_of(const SimTK::Rotation& R);

  bool held(const PoseSnapshot& s, int brick) const;
  bool on_brick(const PoseSnapshot& s, int brick, int below) const;
  bool on_spot(const PoseSnapshot& s, int brick, const PlaceConfig& spot) const;
  // Resting on the table and on none of the spots.
  bool on_table(const PoseSnapshot& s, int brick) const;
  bool on_place(const PoseSnapshot& s, int brick, const PlaceConfig& place) const {
    return place.kind == PlaceKind::Table ? on_table(s, brick) : on_spot(s, brick, place);
  }
  // Nothing (not held) rests on it.
  bool clear_brick(const PoseSnapshot& s, int brick) const;
  // No brick is on the spot, as on() sees it (what clear means in the symbolic model). A brick
  // that lies across the spot without being on it does not count: place finds it in the way
  // and fails ("target occupied"), unless it is the brick being placed, which can then be picked
  // up from where it fell and put there.
  bool clear_place(const PoseSnapshot& s, const PlaceConfig& place) const;
  bool holding(const PoseSnapshot& s, int brick) const;
  bool hand_empty(const PoseSnapshot& s) const { return s.grasped < 0; }
  bool pressed(const PoseSnapshot& s, int brick) const;

  // Another brick (not `except`, not held) overlaps the footprint at (x, y) on the table.
  bool footprint_occupied(const PoseSnapshot& s, double x, double y, int except) const;

 private:
  bool resting_on_table(const PoseSnapshot& s, int brick) const;
  const SceneConfig& config_;
};

}  // namespace btforge::sim::physics
