#include "sim/physics/predicates.hpp"

#include <cmath>

namespace btforge::sim::physics {

using SimTK::Vec3;

double Geometry::yaw_of(const SimTK::Rotation& R) {
  const Vec3 x(R.col(0));
  return std::atan2(x[1], x[0]);
}

double Geometry::yaw_difference_mod90(double a, double b) {
  return std::remainder(a - b, SimTK::Pi / 2);
}

double Geometry::tilt_of(const SimTK::Rotation& R) {
  return std::acos(std::min(1.0, std::abs(R.col(2)[2])));
}

bool Geometry::held(const PoseSnapshot& s, int brick) const { return s.grasped == brick; }

bool Geometry::on_brick(const PoseSnapshot& s, int brick, int below) const {
  if (brick == below || held(s, brick) || held(s, below)) return false;
  const auto& t = config_.tolerances;
  const auto& a = s.bricks[static_cast<std::size_t>(brick)];
  const auto& b = s.bricks[static_cast<std::size_t>(below)];
  if (tilt_of(a.R()) > t.tilt || tilt_of(b.R()) > t.tilt) return false;
  const Vec3 d = a.p() - b.p();
  if (std::abs(d[2] - 0.5 * (config_.brick_height(brick) + config_.brick_height(below))) > t.z) return false;
  if (std::hypot(d[0], d[1]) > t.xy) return false;
  return std::abs(yaw_difference_mod90(yaw_of(a.R()), yaw_of(b.R()))) <= t.yaw;
}

bool Geometry::resting_on_table(const PoseSnapshot& s, int brick) const {
  if (held(s, brick)) return false;
  const auto& a = s.bricks[static_cast<std::size_t>(brick)];
  if (tilt_of(a.R()) > config_.tolerances.tilt) return false;
  return std::abs(a.p()[2] - (config_.table_height + config_.brick_height(brick) / 2)) <= config_.tolerances.z;
}

bool Geometry::on_spot(const PoseSnapshot& s, int brick, const PlaceConfig& spot) const {
  if (!resting_on_table(s, brick)) return false;
  const auto& a = s.bricks[static_cast<std::size_t>(brick)];
  const double tolerance = spot.tolerance > 0.0 ? spot.tolerance : config_.tolerances.xy;
  if (std::hypot(a.p()[0] - spot.x, a.p()[1] - spot.y) > tolerance) return false;
  const double yaw_tolerance = spot.yaw_tolerance > 0.0 ? spot.yaw_tolerance : config_.tolerances.yaw;
  return std::abs(yaw_difference_mod90(yaw_of(a.R()), spot.yaw)) <= yaw_tolerance;
}

bool Geometry::on_table(const PoseSnapshot& s, int brick) const {
  if (!resting_on_table(s, brick)) return false;
  for (const auto& place : config_.places)
    if (place.kind == PlaceKind::Spot && on_spot(s, brick, place)) return false;
  return true;
}

bool Geometry::clear_brick(const PoseSnapshot& s, int brick) const {
  const auto& b = s.bricks[static_cast<std::size_t>(brick)];
  for (std::size_t i = 0; i < s.bricks.size(); ++i) {
    if (static_cast<int>(i) == brick || held(s, static_cast<int>(i))) continue;
    const int k = static_cast<int>(i);
    const double h = 0.5 * (config_.brick_height(brick) + config_.brick_height(k));  // centres apart when stacked
    const double footprint = config_.footprint_radius(brick) + config_.footprint_radius(k);
    const Vec3 d = s.bricks[i].p() - b.p();
    if (d[2] > 0.5 * h && d[2] < 1.5 * h && std::hypot(d[0], d[1]) < footprint) return false;
  }
  return true;
}

bool Geometry::footprint_occupied(const PoseSnapshot& s, double x, double y, int except) const {
  for (std::size_t i = 0; i < s.bricks.size(); ++i) {
    if (static_cast<int>(i) == except || held(s, static_cast<int>(i))) continue;
    const int k = static_cast<int>(i);
    const double h = config_.brick_height(k);
    const double footprint = config_.footprint_radius(k) + (except >= 0 ? config_.footprint_radius(except) : config_.footprint_radius(k));
    const Vec3& p = s.bricks[i].p();
    if (p[2] < config_.table_height + 1.5 * h && std::hypot(p[0] - x, p[1] - y) < footprint) return true;
  }
  return false;
}

bool Geometry::clear_place(const PoseSnapshot& s, const PlaceConfig& place) const {
  if (place.kind == PlaceKind::Table) return true;  // the table always has room
  for (std::size_t i = 0; i < s.bricks.size(); ++i)
    if (on_spot(s, static_cast<int>(i), place)) return false;
  return true;
}

bool Geometry::holding(const PoseSnapshot& s, int brick) const {
  if (s.grasped != brick) return false;
  return (s.bricks[static_cast<std::size_t>(brick)].p() - s.grasp_point).norm() <= config_.tolerances.grasp;
}

bool Geometry::pressed(const PoseSnapshot& s, int brick) const {
  const int below = s.merges[static_cast<std::size_t>(brick)].below;
  return below >= 0 && on_brick(s, brick, below);
}

}  // namespace btforge::sim::physics
