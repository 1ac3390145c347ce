#pragma once
// The Simbody scene built from a SceneConfig: table (a half-space in the box contact), free
// bricks, the gripper carriage and wrist, gravity, contact and the gripper's forces. It owns the
// System; the State lives with the world.
#include <algorithm>
#include <memory>
#include <vector>

#include <Simbody.h>

#include "btforge/sim/physics/gripper.hpp"
#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

class Scene {
 public:
  explicit Scene(const SceneConfig& config);
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const SceneConfig& config() const { return config_; }
  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  // Bricks at their start poses (the start layout, stacks included), asleep; the gripper parked at home, open.
  const SimTK::State& initial_state() const { return initial_; }
  const SceneControl& initial_control() const { return initial_control_; }

  std::size_t brick_count() const { return bricks_.size(); }
  const SimTK::MobilizedBody::Free& brick(std::size_t i) const { return bricks_[i]; }
  const SimTK::MobilizedBody::Translation& carriage() const { return carriage_; }
  const SimTK::MobilizedBody::Pin& wrist() const { return wrist_; }
  // What the gripper forces read: the world changes it, then re-initialises the integrator.
  SceneControl& control() { return control_; }
  const SceneControl& control() const { return control_; }

  // Geometry shortcuts.
  SimTK::Vec3 half_size(int brick) const {
    const auto& s = config_.brick(brick).size;
    return SimTK::Vec3(s[0], s[1], s[2]) / 2;
  }
  // Half the largest brick's diagonal: a bound on how far apart touching brick centres are, halved.
  double largest_half_diagonal() const {
    double d = 0.0;
    for (std::size_t i = 0; i < bricks_.size(); ++i) d = std::max(d, half_size(static_cast<int>(i)).norm());
    return d;
  }
  double brick_height(int brick) const { return config_.brick_height(brick); }
  double table_z() const { return config_.table_height; }
  // Pose of `brick` resting on the table at (x, y, yaw).
  SimTK::Transform resting_on_table(int brick, double x, double y, double yaw) const;
  SimTK::Vec3 home() const;

 private:
  SceneConfig config_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::vector<SimTK::MobilizedBody::Free> bricks_;
  SimTK::MobilizedBody::Translation carriage_;
  SimTK::MobilizedBody::Pin wrist_;
  SceneControl control_;
  SceneControl initial_control_;
  SimTK::State initial_;
};

}  // namespace btforge::sim::physics
