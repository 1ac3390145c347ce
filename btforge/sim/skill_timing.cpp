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

constexpr double kQuarterTurn = 3.14159265358979323846 / 2;

}  // namespace

SkillRun plan_skill(const SceneConfig& c, SkillKind skill, const HandPlace& from, const HandPlace& target) {
  const GripperConfig& g = c.gripper;
  const double carry_z = c.table_height + g.carry_height;
  const bool carrying = skill == SkillKind::Place;
  SkillRun run;
  int tick = 0;
  // A motion as the physics world's move_to starts it (btforge/sim/physics/skill_host.cpp): a
  // carry across at carry height takes the approach profile, any other minimum jerk.
  const auto move = [&](const HandPlace& a, const HandPlace& b) {
    SkillMotion& m = run.motions[run.motion_count++];
    const double length = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z));
    const double turn = b.yaw - a.yaw;
    const bool across =
        carrying && std::abs(a.z - carry_z) <= c.tolerances.z && std::abs(b.z - carry_z) <= c.tolerances.z;
    m.start = tick;
    m.from = a;
    m.to = b;
    m.seconds = motion_seconds(g, length, turn, across);
    m.phase_count = across ? carry_profile(g, length, turn, run.carry) : 0;
    m.ramp = m.phase_count == 0 && across ? kCarryRamp : 0.0;
    const int n = ticks(m.seconds);
    tick += n;
    return n;
  };
  // skills.cpp aim: the target's yaw nearest the wrist's, under the footprint's symmetry.
  const double yaw = from.yaw + std::remainder(target.yaw - from.yaw, kQuarterTurn);
  const double dx = target.x - from.x, dy = target.y - from.y;
  const HandPlace above{target.x, target.y, carry_z, yaw};
  const HandPlace bottom{target.x, target.y, target.z + (carrying ? g.release_height : 0.0), yaw};
  SkillTicks& t = run.ticks;
  // transit_above: from below carry height and elsewhere, straight up first (turning), then across.
  if (from.z < carry_z - c.tolerances.z && dx * dx + dy * dy > c.tolerances.xy * c.tolerances.xy) {
    const HandPlace up{from.x, from.y, carry_z, yaw};
    t.transit = move(from, up);
    t.transit += move(up, above);
  } else {
    t.transit = move(from, above);
  }
  t.descend = move(above, bottom);
  // The act holds the bottom: a tick while the fingers close or open, the push's ramp and hold.
  SkillMotion& act = run.motions[run.motion_count++];
  act.start = tick;
  act.from = act.to = bottom;
  t.act = skill == SkillKind::Press ? ticks(kPressRampSeconds + g.press_hold) : 1;
  t.effects_after_act = skill == SkillKind::Press;
  tick += t.act;
  t.rise = move(bottom, above);
  return run;
}

HandPlace SkillRun::where(int advances, bool applied) const {
  // Without its effects the run ended at the bottom at the latest: its rise never began.
  const int n = applied ? advances : std::min(advances, ticks.transit + ticks.descend);
  if (n >= ticks.timing().duration) return motions[motion_count - 1].to;
  std::size_t i = 0;
  while (i + 1 < motion_count && motions[i + 1].start <= n) ++i;
  const SkillMotion& m = motions[i];
  const HandPlace& a = m.from;
  const HandPlace& b = m.to;
  const double length = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z));
  // On the motion's own clock: from 0 at its start.
  const double s =
      motion_progress((n - m.start) * bt::kTickSeconds, 0.0, m.seconds, length, m.ramp, carry, m.phase_count).s;
  return HandPlace{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.z + s * (b.z - a.z), a.yaw + s * (b.yaw - a.yaw)};
}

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
  const double carry_z = c.table_height + c.gripper.carry_height;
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
  const auto at_carry = [&](const Spot& s) { return HandPlace{s.x, s.y, carry_z, s.yaw}; };
  const auto centre = [](const Spot& s) { return HandPlace{s.x, s.y, s.z, s.yaw}; };
  for (std::size_t i = 0; i < grounded.actions.size(); ++i) {
    const model::GroundAction& a = grounded.actions[i];
    const ActionBinding* binding = c.action_binding(a.template_index);
    if (!binding || binding->brick_param < 0 || bt::to_index(binding->brick_param) >= a.args.size()) continue;
    const int b = c.brick_index(a.args[bt::to_index(binding->brick_param)]);
    if (b < 0) continue;
    const model::ObjectId support = binding->support_param >= 0 && bt::to_index(binding->support_param) < a.args.size()
                                        ? a.args[bt::to_index(binding->support_param)]
                                        : -1;
    const Spot at = on_support(b, support);
    // The hand at carry height where the plan's order leaves it (above).
    HandPlace from;
    switch (binding->skill) {
      case SkillKind::Pick:
        from = goal_support[b].said() ? at_carry(goal[b]) : HandPlace{0.0, 0.0, carry_z, at.yaw};
        break;
      case SkillKind::Place: from = at_carry(start(b)); break;
      case SkillKind::Press: from = at_carry(at); break;
    }
    const SkillTicks t = plan_skill(c, binding->skill, from, centre(at)).ticks;
    out[i] = t;
  }
  return out;
}

HandClock::HandClock(SceneConfig c, const model::Grounded& grounded, const std::vector<bool>& timed)
    : c_(std::move(c)),
      actions_(grounded.actions.size()),
      planned_(grounded.actions.size()),
      runs_(grounded.actions.size()) {
  for (std::size_t i = 0; i < grounded.actions.size() && i < timed.size(); ++i) {
    if (!timed[i]) continue;
    const model::GroundAction& a = grounded.actions[i];
    const ActionBinding* binding = c_.action_binding(a.template_index);
    if (!binding || binding->brick_param < 0 || bt::to_index(binding->brick_param) >= a.args.size()) continue;
    Bound bound;
    bound.skill = binding->skill;
    bound.brick = c_.brick_index(a.args[bt::to_index(binding->brick_param)]);
    if (bound.brick < 0) continue;
    int support_place = -1;
    if (binding->support_param >= 0 && bt::to_index(binding->support_param) < a.args.size()) {
      const model::ObjectId support = a.args[bt::to_index(binding->support_param)];
      bound.support_brick = c_.brick_index(support);
      support_place = c_.place_index(support);
    }
    // Where a place puts its brick (target_of): on the support brick where that lies, on a spot,
    // on the brick's table pose.
    const double h = c_.brick_height(bound.brick);
    if (bound.support_brick >= 0) {
      bound.on_brick = 0.5 * (c_.brick_height(bound.support_brick) + h);
    } else if (support_place >= 0 && c_.place(support_place).kind == PlaceKind::Spot) {
      const PlaceConfig& spot = c_.place(support_place);
      bound.fixed = HandPlace{spot.x, spot.y, c_.table_height + 0.5 * h, spot.yaw};
    } else {
      const BrickConfig& brick = c_.brick(bound.brick);
      bound.fixed = HandPlace{brick.x, brick.y, c_.table_height + 0.5 * h, brick.yaw};
    }
    actions_[i] = bound;
  }
  for (const StartPose& p : c_.start_layout()) start_.push_back(HandPlace{p.x, p.y, p.z, p.yaw});
  reset();
}

void HandClock::reset() {
  hand_ = HandPlace{0.0, 0.0, c_.table_height + c_.gripper.carry_height, 0.0};  // physics' Scene::home
  bricks_ = start_;
  running_ = -1;
}

// Where the skill acts: the brick where it lies (pick, press), or where a place puts it (Bound).
HandPlace HandClock::target_of(const Bound& b) const {
  if (b.skill != SkillKind::Place) return bricks_[b.brick];
  if (b.support_brick < 0) return b.fixed;
  const HandPlace& below = bricks_[b.support_brick];
  return HandPlace{below.x, below.y, below.z + b.on_brick, below.yaw};
}

bool HandClock::start(model::ActionId a, model::ActionTiming& timing) {
  const std::optional<Bound>& bound = actions_[bt::to_index(a)];
  if (!bound) return false;
  // One agent: a run still open when another is timed has ended (model::StripsWorld's C2).
  if (running_ >= 0) end(running_, planned_[bt::to_index(running_)].timing.duration, true);
  const HandPlace target = target_of(*bound);
  Planned& p = planned_[bt::to_index(a)];
  const auto same = [](const HandPlace& u, const HandPlace& v) {
    return u.x == v.x && u.y == v.y && u.z == v.z && u.yaw == v.yaw;
  };
  if (!p.valid || !same(p.from, hand_) || !same(p.target, target)) replan(a, bound->skill, target);
  running_ = a;
  timing = p.timing;
  return true;
}

// Out of start(): the GA's repeated episodes seldom plan, and start() stays small without it.
void HandClock::replan(model::ActionId a, SkillKind skill, const HandPlace& target) {
  SkillRun& run = runs_[bt::to_index(a)];
  run = plan_skill(c_, skill, hand_, target);
  Planned& p = planned_[bt::to_index(a)];
  p.timing = run.ticks.timing();
  p.from = hand_;
  p.target = target;
  p.valid = true;
  p.ended_after = -1;
}

void HandClock::end(model::ActionId a, int advances, bool applied) {
  if (a != running_) return;
  Planned& p = planned_[bt::to_index(a)];
  if (p.ended_after != advances || p.ended_applied != applied) {
    p.ended = runs_[bt::to_index(a)].where(advances, applied);
    p.ended_after = advances;
    p.ended_applied = applied;
  }
  hand_ = p.ended;
  if (applied && actions_[bt::to_index(a)]->skill == SkillKind::Place)
    bricks_[actions_[bt::to_index(a)]->brick] = p.target;
  running_ = -1;
}

}  // namespace btforge::sim::physics
