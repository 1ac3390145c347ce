#include "btforge/sim/physics/goal_poses.hpp"

#include <functional>

namespace btforge::sim::physics {

using SimTK::Vec3;

PerBrick<std::optional<Vec3>> goal_positions(bt::IdSpan<BoundLiteral, model::LiteralId> literals,
                                             const std::vector<model::LiteralId>& goal_literals,
                                             const SceneConfig& config, const std::vector<Vec3>& positions) {
  const auto n = static_cast<BrickIndex>(positions.size());
  const bt::IdSpan<Vec3, BrickIndex> at(positions);
  PerBrick<BrickIndex> support_brick(positions.size(), -1);
  PerBrick<const PlaceConfig*> support_place(positions.size(), nullptr);
  for (model::LiteralId id : goal_literals) {
    const BoundLiteral& b = literals[id];
    if (b.test != GeometricTest::On || b.brick < 0) continue;
    support_brick[b.brick] = b.other_brick;
    if (b.place && b.place->kind == PlaceKind::Spot) support_place[b.brick] = b.place;
  }
  PerBrick<std::optional<Vec3>> goal(positions.size());
  auto h = [&](BrickIndex i) { return config.brick_height(i); };
  std::function<std::optional<Vec3>(BrickIndex, int)> resolve = [&](BrickIndex i, int depth) -> std::optional<Vec3> {
    if (goal[i]) return goal[i];
    if (depth > n) return std::nullopt;  // a cycle in the goal: no pose
    if (support_place[i]) return Vec3(support_place[i]->x, support_place[i]->y, config.table_height + h(i) / 2);
    const BrickIndex s = support_brick[i];
    if (s < 0) return std::nullopt;
    std::optional<Vec3> base = resolve(s, depth + 1);
    if (!base) base = at[s];
    return *base + Vec3(0, 0, 0.5 * (h(s) + h(i)));
  };
  for (BrickIndex i = 0; i < n; ++i) goal[i] = resolve(i, 0);
  return goal;
}

double goal_error_mm(bt::IdSpan<BoundLiteral, model::LiteralId> literals,
                     const std::vector<model::LiteralId>& goal_literals, const SceneConfig& config,
                     const std::vector<Vec3>& positions) {
  const auto goal = goal_positions(literals, goal_literals, config, positions);
  const bt::IdSpan<Vec3, BrickIndex> at(positions);
  double error = 0.0;
  for (BrickIndex i = 0; i < static_cast<BrickIndex>(goal.size()); ++i)
    if (goal[i]) error += 1000.0 * (at[i] - *goal[i]).norm();
  return error;
}

}  // namespace btforge::sim::physics
