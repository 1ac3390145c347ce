#pragma once
// The physics world's binding of the task's symbols to the scene: every ground literal to the
// geometric test that decides it (and the bricks and place it names), every ground action to the
// skill that executes it. Built once per world from the grounding and the physics: section
// (scene_config.hpp PredicateBinding, ActionBinding); read by physics_world.cpp to evaluate
// conditions, start skills and report, and by goal_poses.cpp for the goal's on() literals.
#include <vector>

#include "btforge/model/grounding.hpp"
#include "btforge/sim/physics/predicates.hpp"
#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

// A ground literal as a test on the scene.
struct BoundLiteral {
  GeometricTest test = GeometricTest::On;
  int brick = -1, other_brick = -1;  // other_brick: on(x, brick) / clear(brick)
  const PlaceConfig* place = nullptr;
  bool negated = false;  // "!p(...)": a negative precondition holds when the test does not
};

// A ground action as a skill on bricks; skill Pick with brick -1 when the action has no binding.
struct BoundAction {
  SkillKind skill = SkillKind::Pick;
  int brick = -1, support_brick = -1;
  const PlaceConfig* place = nullptr;
};

struct Bindings {
  bt::IdVector<BoundLiteral, model::LiteralId> literals;
  bt::IdVector<BoundAction, model::ActionId> actions;
};

// Places are pointed into `config`, which must outlive the result.
Bindings bind(const model::Grounded& grounded, const SceneConfig& config);

// Whether the literal's geometric test holds on `s` (its negation not applied).
bool test_holds(const BoundLiteral& b, const Geometry& geometry, const PoseSnapshot& s);

}  // namespace btforge::sim::physics
