#include "btforge/sim/physics/goal_poses.hpp"

#include <functional>

namespace btforge::sim::physics {

using SimTK::Vec3;

std::vector<std::optional<Vec3>> goal_positions(const std::vector<BoundLiteral>& literals,
                                                const std::vector<model::LiteralId>& goal_literals,
                                                const SceneConfig& config, const std::vector<Vec3>& positions) {
  const std::size_t n = positions.size();
  std::vector<int> support_brick(n, -1);
  std::vector<const PlaceConfig*> support_place(n, nullptr);
  for (model::LiteralId id : goal_literals) {
    const BoundLiteral& b = literals[static_cast<std::size_t>(id)];
    if (b.test != GeometricTest::On || b.brick < 0) continue;
    support_brick[static_cast<std::size_t>(b.brick)] = b.other_brick;
    if (b.place && b.place->kind == PlaceKind::Spot) support_place[static_cast<std::size_t>(b.brick)] = b.place;
  }
  std::vector<std::optional<Vec3>> goal(n);
  auto h = [&](std::size_t i) { return config.brick_height(static_cast<int>(i)); };
  std::function<std::optional<Vec3>(std::size_t, int)> resolve = [&](std::size_t i, int depth) -> std::optional<Vec3> {
    if (goal[i]) return goal[i];
    if (depth > static_cast<int>(n)) return std::nullopt;  // a cycle in the goal: no pose
    if (support_place[i]) return Vec3(support_place[i]->x, support_place[i]->y, config.table_height + h(i) / 2);
    const int s = support_brick[i];
    if (s < 0) return std::nullopt;
    std::optional<Vec3> base = resolve(static_cast<std::size_t>(s), depth + 1);
    if (!base) base = positions[static_cast<std::size_t>(s)];
    return *base + Vec3(0, 0, 0.5 * (h(static_cast<std::size_t>(s)) + h(i)));
  };
  for (std::size_t i = 0; i < n; ++i) goal[i] = resolve(i, 0);
  return goal;
}

double goal_error_mm(const std::vector<BoundLiteral>& literals, const std::vector<model::LiteralId>& goal_literals,
                     const SceneConfig& config, const std::vector<Vec3>& positions) {
  const auto goal = goal_positions(literals, goal_literals, config, positions);
  double error = 0.0;
  for (std::size_t i = 0; i < goal.size(); ++i)
    if (goal[i]) error += 1000.0 * (positions[i] - *goal[i]).norm();
  return error;
}

}  // namespace btforge::sim::physics
