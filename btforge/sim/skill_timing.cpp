#include "btforge/sim/skill_timing.hpp"

#include <algorithm>
#include <cmath>

#include "btforge/bt/world.hpp"
#include "btforge/sim/gripper_motion.hpp"
#include "btforge/sim/start_layout.hpp"

namespace btforge::sim::physics {

namespace {

// A brick's centre and yaw.
struct Spot {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
};

// Where each brick is when the goal holds: on its goal support (a spot, its table pose, or a
// brick where that one is then), else where it starts (also in a goal that is a cycle).
PerBrick<Spot> goal_layout(const SceneConfig& c, const model::Domain& domain) {
  const std::size_t n = c.bricks.size();
  const std::vector<StartPose> start = c.start_layout();
  const PerBrick<GoalSupport> goal = goal_supports(c, domain);
  PerBrick<Spot> out(n);
  PerBrick<int> state(n, 0);  // 0 unresolved, 1 resolving, 2 done
  const auto resolve = [&](int b, const auto& self) -> void {
    if (state[b] == 2) return;
    const StartPose& s = start[bt::to_index(b)];
    out[b] = Spot{s.x, s.y, s.z, s.yaw};
    if (state[b] == 1) return;  // a cycle: where it starts
    state[b] = 1;
    const double h = c.brick_height(b);
    const GoalSupport& g = goal[b];
    if (g.brick >= 0) {
      self(g.brick, self);
      const Spot& below = out[g.brick];
      out[b] = Spot{below.x, below.y, below.z + 0.5 * (c.brick_height(g.brick) + h), below.yaw};
    } else if (g.place >= 0 && c.place(g.place).kind == PlaceKind::Spot) {
      const PlaceConfig& spot = c.place(g.place);
      out[b] = Spot{spot.x, spot.y, c.table_height + 0.5 * h, spot.yaw};
    } else if (g.place >= 0) {
      const BrickConfig& brick = c.brick(b);
      out[b] = Spot{brick.x, brick.y, c.table_height + 0.5 * h, brick.yaw};
    }
    state[b] = 2;
  };
  for (int b = 0; b < static_cast<int>(n); ++b) resolve(b, resolve);
  return out;
}

int ticks(double seconds) { return std::max(1, static_cast<int>(std::ceil(seconds / bt::kTickSeconds - 1e-9))); }

}  // namespace

std::vector<std::optional<SkillTicks>> skill_ticks(const SceneConfig& c, const model::Grounded& grounded) {
  std::vector<std::optional<SkillTicks>> out(grounded.actions.size());
  if (!grounded.domain) return out;
  const std::vector<StartPose> start_poses = c.start_layout();
  const PerBrick<Spot> goal = goal_layout(c, *grounded.domain);
  const PerBrick<GoalSupport> goal_support = goal_supports(c, *grounded.domain);
  const auto start = [&](int b) {
    const StartPose& s = start_poses[bt::to_index(b)];
    return Spot{s.x, s.y, s.z, s.yaw};
  };
  const GripperConfig& g = c.gripper;
  const double carry_z = c.table_height + g.carry_height;
  // Brick b lying on the support object `support` (a brick where the goal puts it, a spot, the
  // table place: b's table pose); where b starts when the action names no support.
  const auto on_support = [&](int b, model::ObjectId support) {
    const double h = c.brick_height(b);
    if (const int below = support >= 0 ? c.brick_index(support) : -1; below >= 0) {
      if (start_poses[bt::to_index(b)].on_brick == below) return start(b);
      const Spot& s = goal[below];
      return Spot{s.x, s.y, s.z + 0.5 * (c.brick_height(below) + h), s.yaw};
    }
    if (const int p = support >= 0 ? c.place_index(support) : -1; p >= 0) {
      const PlaceConfig& place = c.place(p);
      if (place.kind == PlaceKind::Spot) return Spot{place.x, place.y, c.table_height + 0.5 * h, place.yaw};
      const BrickConfig& brick = c.brick(b);
      return Spot{brick.x, brick.y, c.table_height + 0.5 * h, brick.yaw};
    }
    return start(b);
  };
  const auto across = [&](const Spot& from, const Spot& to, bool carrying) {
    const double turn = std::remainder(to.yaw - from.yaw, 3.14159265358979323846 / 2);
    return ticks(motion_seconds(g, std::hypot(to.x - from.x, to.y - from.y), turn, carrying));
  };
  const auto vertical = [&](double z) { return ticks(motion_seconds(g, std::max(0.0, carry_z - z), 0.0, false)); };
  for (std::size_t i = 0; i < grounded.actions.size(); ++i) {
    const model::GroundAction& a = grounded.actions[i];
    const ActionBinding* binding = c.action_binding(a.template_index);
    if (!binding || binding->brick_param < 0 || bt::to_index(binding->brick_param) >= a.args.size()) continue;
    const int b = c.brick_index(a.args[bt::to_index(binding->brick_param)]);
    if (b < 0) continue;
    const model::ObjectId support = binding->support_param >= 0 && bt::to_index(binding->support_param) < a.args.size()
                                        ? a.args[bt::to_index(binding->support_param)]
                                        : -1;
    SkillTicks t;
    switch (binding->skill) {
      case SkillKind::Pick: {
        const Spot at = on_support(b, support);
        const Spot from = goal_support[b].said() ? goal[b] : Spot{0.0, 0.0, 0.0, at.yaw};
        t.transit = across(from, at, false);
        t.descend = t.rise = vertical(at.z);
        t.act = 1;
        break;
      }
      case SkillKind::Place: {
        const Spot to = on_support(b, support);
        t.transit = across(start(b), to, true);
        t.descend = t.rise = vertical(to.z + g.release_height);
        t.act = 1;
        break;
      }
      case SkillKind::Press: {
        const Spot at = on_support(b, support);
        t.transit = across(at, at, false);
        t.descend = t.rise = vertical(at.z);
        t.act = ticks(kPressRampSeconds + g.press_hold);
        t.effects_after_act = true;
        break;
      }
    }
    out[i] = t;
  }
  return out;
}

}  // namespace btforge::sim::physics
