#pragma once
// Where the goal puts each brick, from the goal's on() literals (binding.hpp), and the position
// error of the bricks against it: the millimetres of the episode cost (btforge/sim/episode.hpp) and
// PhysicsWorld::goal_error_mm. Called by physics_world.cpp.
#include <optional>
#include <vector>

#include <Simbody.h>

#include "btforge/sim/physics/binding.hpp"
#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

// Goal positions implied by the goal's on() literals: a spot's pose, or the support brick's goal
// (or, without one, its actual position in `positions`) plus half of each brick's height. None
// for a brick the goal does not place (or places in a cycle). `positions` is per brick.
PerBrick<std::optional<SimTK::Vec3>> goal_positions(bt::IdSpan<BoundLiteral, model::LiteralId> literals,
                                                    const std::vector<model::LiteralId>& goal,
                                                    const SceneConfig& config,
                                                    const std::vector<SimTK::Vec3>& positions);

// Millimetres of position error of the bricks at `positions` against goal_positions.
double goal_error_mm(bt::IdSpan<BoundLiteral, model::LiteralId> literals, const std::vector<model::LiteralId>& goal,
                     const SceneConfig& config, const std::vector<SimTK::Vec3>& positions);

}  // namespace btforge::sim::physics
