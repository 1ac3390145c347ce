#include "sim/physics/scene.hpp"

#include <cmath>

#include "sim/physics/box_contact.hpp"

namespace btforge::sim::physics {

using SimTK::Transform;
using SimTK::Vec3;

Scene::Scene(const SceneConfig& config) : config_(config), matter_(system_), forces_(system_) {
  const Vec3 size(config_.brick_size[0], config_.brick_size[1], config_.brick_size[2]);
  const double m = config_.brick_mass;
  SimTK::Body::Rigid brick_body(SimTK::MassProperties(m, Vec3(0), SimTK::UnitInertia::brick(size / 2)));
  for (std::size_t i = 0; i < config_.bricks.size(); ++i)
    bricks_.emplace_back(matter_.Ground(), Transform(), brick_body, Transform());

  // The carriage takes most of the gripper's mass; the wrist is light but not massless, so the
  // wrist yaw has well-conditioned dynamics.
  const double wrist_mass = 0.05 * config_.gripper.mass;
  const double wrist_inertia = 1e-4;
  SimTK::Body::Rigid carriage_body(SimTK::MassProperties(config_.gripper.mass - wrist_mass, Vec3(0),
                                                         SimTK::UnitInertia(1e-3, 1e-3, 1e-3)));
  SimTK::Body::Rigid wrist_body(
      SimTK::MassProperties(wrist_mass, Vec3(0), SimTK::Inertia(wrist_inertia, wrist_inertia, wrist_inertia)));
  carriage_ = SimTK::MobilizedBody::Translation(matter_.Ground(), Transform(), carriage_body, Transform());
  wrist_ = SimTK::MobilizedBody::Pin(carriage_, Transform(), wrist_body, Transform());

  SimTK::Force::Gravity(forces_, matter_, -SimTK::ZAxis, 9.81);

  BoxContactParams contact;
  contact.half_size = size / 2;
  contact.table_z = config_.table_height;
  contact.stiffness = config_.contact.stiffness;
  // Per sample point against a quarter of the brick's mass (four points carry a resting brick).
  contact.damping = 2.0 * config_.contact.damping_ratio * std::sqrt(config_.contact.stiffness * m / 4.0);
  contact.damping_depth = config_.contact.damping_depth;
  contact.friction = config_.contact.friction;
  contact.transition_velocity = config_.contact.transition_velocity;
  std::vector<SimTK::MobilizedBody> boxes(bricks_.begin(), bricks_.end());
  SimTK::Force::Custom(forces_, new BoxContact(boxes, contact));

  GripperGains gains;
  gains.mass = config_.gripper.mass;
  gains.stiffness = config_.gripper.stiffness;
  gains.wrist_inertia = wrist_inertia;
  gains.brick_mass = m;
  SimTK::Force::Custom(forces_, new GripperDrive(carriage_, wrist_, &control_, gains));
  const WeldGains grasp = WeldGains::for_brick(config_.gripper.grasp_stiffness, config_.gripper.grasp_damping_ratio, m, size);
  SimTK::Force::Custom(forces_, new Attachments(boxes, wrist_, carriage_, &control_, grasp, grasp));

  control_.merges.assign(bricks_.size(), Merge{});
  control_.path.from = control_.path.to = home();
  initial_control_ = control_;

  system_.realizeTopology();
  initial_ = system_.getDefaultState();
  for (std::size_t i = 0; i < bricks_.size(); ++i) {
    const auto& b = config_.bricks[i];
    bricks_[i].setQToFitTransform(initial_, resting_on_table(b.x, b.y, b.yaw));
  }
  carriage_.setQ(initial_, home());
  system_.realizeModel(initial_);
  for (auto& b : bricks_) b.lock(initial_, SimTK::Motion::Position);
  system_.realize(initial_, SimTK::Stage::Acceleration);
}

Transform Scene::resting_on_table(double x, double y, double yaw) const {
  return Transform(SimTK::Rotation(yaw, SimTK::ZAxis), Vec3(x, y, config_.table_height + config_.brick_size[2] / 2));
}

Vec3 Scene::home() const { return Vec3(0, 0, config_.table_height + config_.gripper.carry_height); }

}  // namespace btforge::sim::physics
