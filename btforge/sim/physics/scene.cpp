#include "btforge/sim/physics/scene.hpp"

#include <cmath>

#include "btforge/sim/physics/box_contact.hpp"

namespace btforge::sim::physics {

using SimTK::Transform;
using SimTK::Vec3;

Scene::Scene(const SceneConfig& config) : config_(config), matter_(system_), forces_(system_) {
  // Every brick its own body, size and mass (physics.brick gives the defaults).
  std::vector<BoxContactParams> contact(config_.bricks.size());
  std::vector<WeldGains> grasp, merge;
  GripperGains gains;
  for (std::size_t i = 0; i < config_.bricks.size(); ++i) {
    const BrickConfig& b = config_.bricks[i];
    const Vec3 size(b.size[0], b.size[1], b.size[2]);
    SimTK::Body::Rigid body(SimTK::MassProperties(b.mass, Vec3(0), SimTK::UnitInertia::brick(size / 2)));
    bricks_.emplace_back(matter_.Ground(), Transform(), body, Transform());
    BoxContactParams& p = contact[i];
    p.half_size = size / 2;
    p.table_z = config_.table_height;
    p.stiffness = config_.contact.stiffness;
    // Per sample point against a quarter of the brick's mass (four points carry a resting brick).
    p.damping = 2.0 * config_.contact.damping_ratio * std::sqrt(config_.contact.stiffness * b.mass / 4.0);
    p.damping_depth = config_.contact.damping_depth;
    p.friction = config_.contact.friction;
    p.transition_velocity = config_.contact.transition_velocity;
    grasp.push_back(
        WeldGains::for_brick(config_.gripper.grasp_stiffness, config_.gripper.grasp_damping_ratio, b.mass, size));
    gains.brick_masses.push_back(b.mass);
  }
  merge = grasp;

  // The carriage takes most of the gripper's mass; the wrist is light but not massless, so the
  // wrist yaw has well-conditioned dynamics.
  const double wrist_mass = 0.05 * config_.gripper.mass;
  const double wrist_inertia = 1e-4;
  SimTK::Body::Rigid carriage_body(
      SimTK::MassProperties(config_.gripper.mass - wrist_mass, Vec3(0), SimTK::UnitInertia(1e-3, 1e-3, 1e-3)));
  SimTK::Body::Rigid wrist_body(
      SimTK::MassProperties(wrist_mass, Vec3(0), SimTK::Inertia(wrist_inertia, wrist_inertia, wrist_inertia)));
  carriage_ = SimTK::MobilizedBody::Translation(matter_.Ground(), Transform(), carriage_body, Transform());
  wrist_ = SimTK::MobilizedBody::Pin(carriage_, Transform(), wrist_body, Transform());

  SimTK::Force::Gravity(forces_, matter_, -SimTK::ZAxis, 9.81);

  std::vector<SimTK::MobilizedBody> boxes(bricks_.begin(), bricks_.end());
  SimTK::Force::Custom(forces_, new BoxContact(boxes, std::move(contact)));

  gains.mass = config_.gripper.mass;
  gains.stiffness = config_.gripper.stiffness;
  gains.wrist_inertia = wrist_inertia;
  SimTK::Force::Custom(forces_, new GripperDrive(carriage_, wrist_, &control_, gains));
  SimTK::Force::Custom(forces_,
                       new Attachments(boxes, wrist_, carriage_, &control_, std::move(grasp), std::move(merge)));

  control_.merges.assign(bricks_.size(), Merge{});
  // A brick that starts pressed: its studs merged with the brick below, centred at its yaw.
  for (BrickIndex i = 0; i < static_cast<BrickIndex>(bricks_.size()); ++i) {
    const BrickConfig& b = config_.brick(i);
    if (!b.start_pressed) continue;
    const double up = 0.5 * (brick_height(b.start_brick) + b.size[2]);
    control_.merges[i] = Merge{b.start_brick, Transform(Vec3(0, 0, up))};
  }
  control_.path.from = control_.path.to = home();
  initial_control_ = control_;

  system_.realizeTopology();
  initial_ = system_.getDefaultState();
  // The start layout: on the table, on a spot, or centred on the brick below at its yaw.
  const std::vector<StartPose> layout = config_.start_layout();
  for (std::size_t i = 0; i < bricks_.size(); ++i) {
    const StartPose& p = layout[i];
    bricks_[i].setQToFitTransform(initial_, Transform(SimTK::Rotation(p.yaw, SimTK::ZAxis), Vec3(p.x, p.y, p.z)));
  }
  carriage_.setQ(initial_, home());
  system_.realizeModel(initial_);
  for (auto& b : bricks_) b.lock(initial_, SimTK::Motion::Position);
  system_.realize(initial_, SimTK::Stage::Acceleration);
}

Transform Scene::resting_on_table(int brick, double x, double y, double yaw) const {
  return Transform(SimTK::Rotation(yaw, SimTK::ZAxis), Vec3(x, y, config_.table_height + brick_height(brick) / 2));
}

Vec3 Scene::home() const { return Vec3(0, 0, config_.table_height + config_.gripper.carry_height); }

}  // namespace btforge::sim::physics
