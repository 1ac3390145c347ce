// The body probe of the physics world (btforge/viewer/recorder.hpp): poses through PhysicsWorld's
// Simbody-free API, so this file needs no Simbody header.
#include "btforge/sim/physics/physics_world.hpp"
#include "btforge/viewer/recorder.hpp"

namespace btforge::viewer {
namespace {

class PhysicsProbe : public BodyProbe {
 public:
  explicit PhysicsProbe(const sim::physics::PhysicsWorld& world) : world_(world) {}

  SceneInfo scene() const override {
    const sim::physics::SceneConfig& config = world_.config();
    SceneInfo info;
    info.brick_size = config.brick_size;
    info.table_height = config.table_height;
    for (const auto& b : config.bricks) {
      info.bricks.push_back(b.name);
      info.brick_sizes.push_back(b.size);
    }
    for (const auto& p : config.places)
      if (p.kind == sim::physics::PlaceKind::Spot) info.spots.push_back({p.name, p.x, p.y, p.yaw});
    return info;
  }

  BodyFrame frame() const override {
    BodyFrame f;
    for (const sim::BodyPose& p : world_.brick_poses())
      f.bricks.push_back({p.position[0], p.position[1], p.position[2], p.orientation[0], p.orientation[1],
                          p.orientation[2], p.orientation[3]});
    const auto g = world_.gripper_pose();
    for (int k = 0; k < 3; ++k) f.gripper.position[k] = g.position[k];
    f.gripper.yaw = g.yaw;
    f.gripper.grasped = g.grasped;
    return f;
  }

  std::uint64_t drops() const override { return world_.stats().drops; }
  std::uint64_t knocks() const override { return world_.stats().knocks; }
  std::string last_failure() const override { return world_.last_failure(); }

 private:
  const sim::physics::PhysicsWorld& world_;
};

}  // namespace

std::unique_ptr<BodyProbe> make_body_probe(sim::EpisodeWorld& world) {
  if (const auto* physics = dynamic_cast<const sim::physics::PhysicsWorld*>(&world))
    return std::make_unique<PhysicsProbe>(*physics);
  return nullptr;
}

}  // namespace btforge::viewer
