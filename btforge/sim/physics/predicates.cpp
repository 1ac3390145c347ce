#include "btforge/sim/physics/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "btforge/sim/start_layout.hpp"

namespace btforge::sim::physics {

using SimTK::Vec3;

double Geometry::yaw_of(const SimTK::Rotation& R) {
  const Vec3 x(R.col(0));
  return std::atan2(x[1], x[0]);
}

double Geometry::yaw_difference_mod90(double a, double b) { return std::remainder(a - b, SimTK::Pi / 2); }

double Geometry::tilt_of(const SimTK::Rotation& R) { return std::acos(std::min(1.0, std::abs(R.col(2)[2]))); }

bool Geometry::held(const PoseSnapshot& s, int brick) const { return s.grasped == brick; }

bool Geometry::on_brick(const PoseSnapshot& s, int brick, int below) const {
  return aligned_on(s, brick, below) && stands(s, below);
}

bool Geometry::stands(const PoseSnapshot& s, int brick) const {
  // An aligned brick is a brick height above its support, so the chain goes down and ends
  // within the tower; the bound only guards against a pose no scene makes.
  for (int depth = 0; depth <= s.brick_count(); ++depth) {
    if (resting_on_table(s, brick)) return !partly_on_a_spot(s, brick);
    int below = -1;
    for (BrickIndex i = 0; i < s.brick_count() && below < 0; ++i)
      if (aligned_on(s, brick, i)) below = i;
    if (below < 0) return false;
    brick = below;
  }
  return false;
}

bool Geometry::aligned_on(const PoseSnapshot& s, int brick, int below) const {
  if (brick == below || held(s, brick) || held(s, below)) return false;
  const auto& t = config_.tolerances;
  const auto& a = s.bricks[brick];
  const auto& b = s.bricks[below];
  if (tilt_of(a.R()) > t.tilt || tilt_of(b.R()) > t.tilt) return false;
  const Vec3 d = a.p() - b.p();
  if (std::abs(d[2] - 0.5 * (config_.brick_height(brick) + config_.brick_height(below))) > t.z) return false;
  if (std::hypot(d[0], d[1]) > t.xy) return false;
  return std::abs(yaw_difference_mod90(yaw_of(a.R()), yaw_of(b.R()))) <= t.yaw;
}

bool Geometry::resting_on_table(const PoseSnapshot& s, int brick) const {
  if (held(s, brick)) return false;
  const auto& a = s.bricks[brick];
  if (tilt_of(a.R()) > config_.tolerances.tilt) return false;
  return std::abs(a.p()[2] - (config_.table_height + config_.brick_height(brick) / 2)) <= config_.tolerances.z;
}

bool Geometry::partly_on_a_spot(const PoseSnapshot& s, int brick) const {
  const Vec3& p = s.bricks[brick].p();
  for (const PlaceConfig& spot : config_.places) {
    if (spot.kind != PlaceKind::Spot || on_spot(s, brick, spot)) continue;
    // The footprints of any two bricks are apart beyond the sum of their half larger sides, as
    // start_layout.cpp checks a table pose against the spots.
    if (std::hypot(p[0] - spot.x, p[1] - spot.y) < config_.footprint_radius(brick) + largest_footprint_) return true;
  }
  return false;
}

bool Geometry::on_spot(const PoseSnapshot& s, int brick, const PlaceConfig& spot) const {
  if (!resting_on_table(s, brick)) return false;
  const auto& a = s.bricks[brick];
  const double tolerance = spot.tolerance > 0.0 ? spot.tolerance : config_.tolerances.xy;
  if (std::hypot(a.p()[0] - spot.x, a.p()[1] - spot.y) > tolerance) return false;
  const double yaw_tolerance = spot.yaw_tolerance > 0.0 ? spot.yaw_tolerance : config_.tolerances.yaw;
  return std::abs(yaw_difference_mod90(yaw_of(a.R()), spot.yaw)) <= yaw_tolerance;
}

bool Geometry::on_table(const PoseSnapshot& s, int brick) const {
  if (held(s, brick)) return false;
  for (BrickIndex i = 0; i < s.brick_count(); ++i)
    if (on_brick(s, brick, i)) return false;
  for (const auto& place : config_.places)
    if (place.kind == PlaceKind::Spot && on_spot(s, brick, place)) return false;
  return true;
}

bool Geometry::clear_brick(const PoseSnapshot& s, int brick) const {
  for (BrickIndex i = 0; i < s.brick_count(); ++i)
    if (on_brick(s, i, brick)) return false;
  return true;
}

namespace {

// The table area a brick at `pose` covers: the rectangle along the horizontal direction of its
// x axis that bounds the projection of its box (exact for an upright brick, its sides and yaw;
// a tilted brick's projection grows by its height's share), and how far the box reaches above
// and below its centre.
struct Extent {
  Footprint footprint;
  double half_z = 0.0;
};

Extent extent_of(const SceneConfig& c, int brick, const SimTK::Transform& pose) {
  const auto& size = c.brick(brick).size;
  const SimTK::Rotation& R = pose.R();
  const double yaw = Geometry::yaw_of(R);
  const Vec3 u(std::cos(yaw), std::sin(yaw), 0.0), v(-std::sin(yaw), std::cos(yaw), 0.0), z(0.0, 0.0, 1.0);
  Extent e;
  e.footprint = Footprint{pose.p()[0], pose.p()[1], 0.0, 0.0, yaw};
  for (std::size_t i = 0; i < size.size(); ++i) {
    const Vec3 axis(R.col(static_cast<int>(i)));
    const double half = 0.5 * size[i];
    e.footprint.half_x += half * std::abs(SimTK::dot(axis, u));
    e.footprint.half_y += half * std::abs(SimTK::dot(axis, v));
    e.half_z += half * std::abs(SimTK::dot(axis, z));
  }
  return e;
}

}  // namespace

bool Geometry::lies_on(const PoseSnapshot& s, int upper, int lower) const {
  if (upper == lower || held(s, upper) || held(s, lower)) return false;
  const double h = 0.5 * (config_.brick_height(upper) + config_.brick_height(lower));  // centres apart when stacked
  const Vec3 d = s.bricks[upper].p() - s.bricks[lower].p();
  if (d[2] <= 0.5 * h || d[2] >= 1.5 * h) return false;
  // Support is contact: the upper brick reaches down to the lower one's top (a brick one height
  // up on a tower beside does too, so height alone does not tell them apart) ...
  const Extent a = extent_of(config_, upper, s.bricks[upper]);
  const Extent b = extent_of(config_, lower, s.bricks[lower]);
  if (d[2] - a.half_z - b.half_z > config_.tolerances.z) return false;
  // ... over the lower one's real footprint, sides and yaw: a 2x4 lying beside a tower reaches
  // within a circle of its half length of the tower's bricks without touching them. An overlap
  // within the xy tolerance is a brick that stands beside, flush, not on.
  return footprint_overlap(a.footprint, b.footprint) > config_.tolerances.xy;
}

int Geometry::rests_on_top(const PoseSnapshot& s, int brick, int except) const {
  for (BrickIndex i = 0; i < s.brick_count(); ++i)
    if (i != except && lies_on(s, i, brick)) return i;
  return -1;
}

int Geometry::footprint_occupant(const PoseSnapshot& s, double x, double y, int except) const {
  for (BrickIndex k = 0; k < s.brick_count(); ++k) {
    if (k == except || held(s, k)) continue;
    const double h = config_.brick_height(k);
    const double footprint =
        config_.footprint_radius(k) + (except >= 0 ? config_.footprint_radius(except) : config_.footprint_radius(k));
    const Vec3& p = s.bricks[k].p();
    if (p[2] < config_.table_height + 1.5 * h && std::hypot(p[0] - x, p[1] - y) < footprint) return k;
  }
  return -1;
}

std::string Geometry::describe(const PoseSnapshot& s, int brick) const {
  const auto& a = s.bricks[brick];
  char buf[160];
  const double tilt = tilt_of(a.R()) * 180.0 / SimTK::Pi;
  if (tilt > config_.tolerances.tilt * 180.0 / SimTK::Pi) {
    std::snprintf(buf, sizeof buf, "%s leans %.0f degrees", name(brick).c_str(), tilt);
    return buf;
  }
  // Upright: on the brick below it, if any, else on the table.
  const double h = config_.brick_height(brick);
  for (BrickIndex j = 0; j < s.brick_count(); ++j) {
    if (!lies_on(s, brick, j)) continue;
    if (aligned_on(s, brick, j)) {
      std::snprintf(buf, sizeof buf,
                    stands(s, j) ? "%s stands aligned on %s" : "%s stands aligned on %s, which is loose",
                    name(brick).c_str(), name(j).c_str());
      return buf;
    }
    const Vec3 d = a.p() - s.bricks[j].p();
    const double yaw = yaw_difference_mod90(yaw_of(a.R()), yaw_of(s.bricks[j].R())) * 180.0 / SimTK::Pi;
    std::snprintf(buf, sizeof buf, "%s rests on %s %.1f mm off-centre, rotated %.0f degrees", name(brick).c_str(),
                  name(j).c_str(), 1000.0 * std::hypot(d[0], d[1]), std::abs(yaw));
    return buf;
  }
  for (const PlaceConfig& spot : config_.places) {
    if (spot.kind != PlaceKind::Spot || !on_spot(s, brick, spot)) continue;
    std::snprintf(buf, sizeof buf, "%s stands aligned on spot %s at (%.1f, %.1f) mm", name(brick).c_str(),
                  spot.name.c_str(), 1000.0 * a.p()[0], 1000.0 * a.p()[1]);
    return buf;
  }
  if (std::abs(a.p()[2] - (config_.table_height + h / 2)) <= config_.tolerances.z) {
    std::snprintf(buf, sizeof buf, "%s lies on the table at (%.1f, %.1f) mm", name(brick).c_str(), 1000.0 * a.p()[0],
                  1000.0 * a.p()[1]);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%s is %.1f mm above the table", name(brick).c_str(),
                1000.0 * (a.p()[2] - config_.table_height - h / 2));
  return buf;
}

bool Geometry::clear_place(const PoseSnapshot& s, const PlaceConfig& place) const {
  if (place.kind == PlaceKind::Table) return true;  // the table always has room
  for (BrickIndex i = 0; i < s.brick_count(); ++i)
    if (on_spot(s, i, place)) return false;
  return true;
}

bool Geometry::holding(const PoseSnapshot& s, int brick) const {
  if (s.grasped != brick) return false;
  return (s.bricks[brick].p() - s.grasp_point).norm() <= config_.tolerances.grasp;
}

bool Geometry::pressed(const PoseSnapshot& s, int brick) const {
  const int below = s.merges[brick].below;
  return below >= 0 && on_brick(s, brick, below);
}

}  // namespace btforge::sim::physics
