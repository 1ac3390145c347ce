#pragma once
// The geometric tests predicates are bound to (scene_config.hpp GeometricTest), on a snapshot of
// the bodies' poses. Tolerances come from the physics: section (0.1-1 mm, as in the thesis).
#include <algorithm>
#include <string>
#include <vector>

#include <Simbody.h>

#include "btforge/sim/physics/gripper.hpp"
#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

struct PoseSnapshot {
  PerBrick<SimTK::Transform> bricks;
  SimTK::Vec3 grasp_point{0};
  int grasped = -1;
  PerBrick<Merge> merges;

  BrickIndex brick_count() const { return static_cast<BrickIndex>(bricks.size()); }
};

class Geometry {
 public:
  explicit Geometry(const SceneConfig& config) : config_(config) {
    for (BrickIndex i = 0; i < static_cast<BrickIndex>(config.bricks.size()); ++i)
      largest_footprint_ = std::max(largest_footprint_, config.footprint_radius(i));
  }

  // Yaw of a brick about z, and the difference of two yaws modulo the square footprint's 90 degrees.
  static double yaw_of(const SimTK::Rotation& R);
  static double yaw_difference_mod90(double a, double b);
  // Angle between the brick's z axis and the vertical, ignoring which way up.
  static double tilt_of(const SimTK::Rotation& R);

  bool held(const PoseSnapshot& s, int brick) const;

  // What the predicates mean in physics (docs/file-formats.md "Physics predicates"). Every brick that is not
  // held is on exactly one support, so a brick at rest is always somewhere a pick applies:
  //   on(x, b)      x rests on brick b *aligned*: centre within tolerances.xy of b's top centre,
  //                 at one brick height, yaw within tolerances.yaw (mod 90), both upright, and b
  //                 stands (below). The pose place(x, b) makes and a goal demands. A brick
  //                 aligned on a loose one is loose too: the tower is wrong from the loose one
  //                 up, and the skill that picks the loose one moves what lies on it aside.
  //   on(x, spot)   x stands on the table aligned on the spot (its tolerance and yaw tolerance).
  //   on(x, table)  x is loose: anywhere else at any yaw (flat on the table, off-centre or
  //                 rotated on another brick or a spot, leaning, on its side). pick(x, table)
  //                 picks it from where it lies; a misaligned brick in the tower is therefore
  //                 not on its support, and the tree picks it and places it again.
  //   clear(b)      no brick is aligned on b (the symbolic meaning); a loose brick lying on b
  //                 does not count, so the tree goes on to pick that brick or to place onto b.
  //                 The skills look at the loose contact themselves (rests_on_top) and fail
  //                 with the brick named when one is in the way.
  //   clear(spot)   no brick is aligned on the spot; clear(table) always holds.
  bool on_brick(const PoseSnapshot& s, int brick, int below) const;
  // Upright on the table (on a spot aligned or clear of every spot), or aligned on a brick that
  // stands: a support a brick placed on it is on. A brick lying off-centre or rotated on
  // another, or on the table partly on a spot (a tower knocked off its spot), and everything
  // aligned above it, do not.
  bool stands(const PoseSnapshot& s, int brick) const;
  bool on_spot(const PoseSnapshot& s, int brick, const PlaceConfig& spot) const;
  // Not held and aligned on no brick and no spot: loose.
  bool on_table(const PoseSnapshot& s, int brick) const;
  bool on_place(const PoseSnapshot& s, int brick, const PlaceConfig& place) const {
    return place.kind == PlaceKind::Table ? on_table(s, brick) : on_spot(s, brick, place);
  }
  bool clear_brick(const PoseSnapshot& s, int brick) const;
  bool clear_place(const PoseSnapshot& s, const PlaceConfig& place) const;
  bool holding(const PoseSnapshot& s, int brick) const;
  bool hand_empty(const PoseSnapshot& s) const { return s.grasped < 0; }
  bool pressed(const PoseSnapshot& s, int brick) const;

  // A free brick (not `except`, not held) lies on top of `brick` in any pose (support contact:
  // its centre between half and one and a half brick heights above, its underside down at the
  // other's top within tolerances.z, and the two real footprints, oriented rectangles, overlapping
  // by more than tolerances.xy). The first such brick, or -1.
  int rests_on_top(const PoseSnapshot& s, int brick, int except = -1) const;
  // Another brick (not `except`, not held) overlaps the footprint at (x, y) on the table: the
  // first such brick, or -1.
  int footprint_occupant(const PoseSnapshot& s, double x, double y, int except) const;
  bool footprint_occupied(const PoseSnapshot& s, double x, double y, int except) const {
    return footprint_occupant(s, x, y, except) >= 0;
  }
  // How a brick lies, for failure reasons: "red rests on green 9.1 mm off-centre, rotated 12
  // degrees", "red leans 35 degrees", "red stands aligned on spot target", "red lies on the table" (loose,
  // as on_table means it).
  std::string describe(const PoseSnapshot& s, int brick) const;

 private:
  bool resting_on_table(const PoseSnapshot& s, int brick) const;
  bool lies_on(const PoseSnapshot& s, int upper, int lower) const;
  // on_brick's geometric test alone, whether or not `below` stands.
  bool aligned_on(const PoseSnapshot& s, int brick, int below) const;
  // Resting on the table with its footprint over a spot it is not aligned on.
  bool partly_on_a_spot(const PoseSnapshot& s, int brick) const;
  const std::string& name(int brick) const { return config_.brick(brick).name; }
  const SceneConfig& config_;
  double largest_footprint_ = 0.0;  // the largest brick's footprint_radius
};

}  // namespace btforge::sim::physics
