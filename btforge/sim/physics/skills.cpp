#include "btforge/sim/physics/skills.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "btforge/sim/gripper_motion.hpp"

namespace btforge::sim::physics {

using bt::Status;
using SimTK::Vec3;

double nearest_equivalent_yaw(double yaw, double near) { return near + std::remainder(yaw - near, SimTK::Pi / 2); }

Status Skill::start(SkillHost& host) {
  if (host.settling()) {
    waiting_ = true;
    host.stop();
    phase_deadline_ = host.now() + host.config().gripper.timeout;
    return Status::Running;
  }
  const Status s = on_start(host);
  if (s == Status::Failure) host.stop();
  return s;
}

Status Skill::update(SkillHost& host) {
  // A random failure in the middle of moving a brick aside would leave that brick in the hand,
  // which no condition of the tree describes: it waits for the sub-motion to end.
  if (fail_at_ && host.now() >= *fail_at_ && !in_sub_motion()) {
    host.stop();
    return fail(kRandomFailure);
  }
  if (waiting_) {
    if (host.settling()) {
      if (host.now() > phase_deadline_) return fail("timed out waiting for the bricks to come to rest");
      return Status::Running;
    }
    waiting_ = false;
    const Status s = on_start(host);
    if (s == Status::Failure) host.stop();
    return s;
  }
  if (host.now() > phase_deadline_) {
    host.stop();
    return fail("timed out");
  }
  const Status s = on_update(host);
  if (s == Status::Failure) host.stop();
  return s;
}

void Skill::begin_motion(SkillHost& host, const Vec3& target, double yaw) {
  const double duration = host.move_to(target, yaw);
  phase_deadline_ = host.now() + duration + host.config().gripper.timeout;
}

namespace {

// The first free table position among `near` and rings round it (one and a half footprints
// apart, 8 directions, up to 3 rings) that overlaps no brick and no spot: a brick dropped on its
// start pose does not leave the other one nowhere to go. `near` itself is taken when no brick
// covers it (a brick's own start pose may be a spot it starts on); with `strict` it must be
// clear of the spots too, and every candidate keeps a corner's reach (any yaw) from other bricks.
std::optional<Vec3> free_table_position(const Geometry& g, const PoseSnapshot& s, const SceneConfig& c,
                                        const Vec3& near, int moving, bool strict) {
  const double r = c.footprint_radius(moving);
  const double step = 3.0 * r;
  const auto clear_of_bricks = [&](double x, double y) {
    if (g.footprint_occupied(s, x, y, moving)) return false;
    if (!strict) return true;
    for (BrickIndex k = 0; k < s.brick_count(); ++k) {
      if (k == moving || k == s.grasped) continue;
      // Two squares of any yaw do not overlap when their centres are their half-diagonals apart.
      const double apart = std::sqrt(2.0) * (r + c.footprint_radius(k)) + 2e-3;
      if (std::hypot(s.bricks[k].p()[0] - x, s.bricks[k].p()[1] - y) < apart) return false;
    }
    return true;
  };
  const auto clear_of_spots = [&](double x, double y) {
    for (const auto& place : c.places)
      if (place.kind == PlaceKind::Spot && std::hypot(place.x - x, place.y - y) < step) return false;
    return true;
  };
  const auto usable = [&](double x, double y) { return clear_of_bricks(x, y) && clear_of_spots(x, y); };
  if (strict ? usable(near[0], near[1]) : !g.footprint_occupied(s, near[0], near[1], moving)) return near;
  for (int ring = 1; ring <= 3; ++ring)
    for (int k = 0; k < 8; ++k) {
      const double a = k * SimTK::Pi / 4;
      const double x = near[0] + ring * step * std::cos(a), y = near[1] + ring * step * std::sin(a);
      if (usable(x, y)) return Vec3(x, y, 0.0);
    }
  return std::nullopt;
}

// What pick, place and press share: one wrist yaw held through the skill, and the phases
//   Transit (to carry height above the target), Descend (onto it), Act (close the fingers,
//   release, push) and Rise (straight up to carry height: the lift or the retreat).
class GripperSkill : public Skill {
 public:
  // The transit and the descent, each taken as long as a rise to carry height.
  double nominal_seconds_to_effect(const SkillHost& host) const override {
    const auto& c = host.config();
    return 2.0 * host.motion_duration(Vec3(0), Vec3(0, 0, c.gripper.carry_height), 0.0);
  }

 protected:
  enum class Phase { Transit, Descend, Act, Rise };

  // Carry height above `p`.
  static Vec3 above(const SkillHost& host, const Vec3& p) {
    const auto& c = host.config();
    return Vec3(p[0], p[1], c.table_height + c.gripper.carry_height);
  }
  // Turns the wrist, from now on, to `yaw` under the footprint's symmetry, nearest where it is.
  void aim(const SkillHost& host, double yaw) { yaw_ = nearest_equivalent_yaw(yaw, host.wrist_yaw_reference()); }
  // Transit: starts the motion to carry height above `p`. From below carry height (a skill that
  // was halted on its way down or up) it rises straight up first: a diagonal path would drag the
  // hand, or the brick in it, through whatever stands in between.
  // Returns how long the transit will take; before_approach_ is how long until the hand comes
  // within the approach zone above `p` (seconds_outside_approach).
  double transit_above(SkillHost& host, const Vec3& p) {
    transit_goal_ = above(host, p);
    const Vec3 from = host.reference_end();
    const double turn = std::abs(yaw_ - host.wrist_yaw_reference());
    const double dx = transit_goal_[0] - from[0], dy = transit_goal_[1] - from[1];
    rising_first_ =
        from[2] < transit_goal_[2] - host.config().tolerances.z && std::hypot(dx, dy) > host.config().tolerances.xy;
    phase_ = Phase::Transit;
    if (!rising_first_) {
      begin_motion(host, transit_goal_, yaw_);
      before_approach_ = seconds_outside_approach(host, from, transit_goal_, turn);
      return host.motion_duration(from, transit_goal_, turn);
    }
    const Vec3 up(from[0], from[1], transit_goal_[2]);
    begin_motion(host, up, yaw_);
    const double rise = host.motion_duration(from, up, turn);
    const double across = seconds_outside_approach(host, up, transit_goal_, 0.0);
    before_approach_ = std::hypot(dx, dy) > host.config().gripper.approach_distance ? rise + across : 0.0;
    return rise + host.motion_duration(up, transit_goal_, 0.0);
  }
  // Seconds from the start of the hand's motion from `from` to `to` (turning `turn`) until it is
  // within the approach zone of `to`: horizontally closer than gripper.approach_distance, the
  // stretch a carry covers slowly before its target (btforge/sim/gripper_motion.hpp
  // approach_profile). A brick let go there falls onto the target about aligned: a place, no
  // disturbance, so place schedules its drops before it.
  static double seconds_outside_approach(const SkillHost& host, const Vec3& from, const Vec3& to, double turn) {
    const auto& c = host.config();
    const double across = std::hypot(to[0] - from[0], to[1] - from[1]);
    const double before = across - c.gripper.approach_distance;
    if (before <= 0.0) return 0.0;
    MotionPhases phases;
    const int n = std::abs(to[2] - from[2]) <= c.tolerances.z ? carry_profile(c.gripper, across, turn, phases) : 0;
    // The ramp, the cruise and the ramp down to the approach speed cover all but approach_distance.
    if (n == 5) return phases[0].seconds + phases[1].seconds + phases[2].seconds;
    if (n == 3) {
      // At the approach speed throughout, after a ramp up that covers half its speed's distance.
      // Within the ramp, the time in proportion is earlier than the hand's (it speeds up).
      const double ramp = phases[0].seconds, ramp_distance = 0.5 * phases[0].v1 * ramp;
      return before >= ramp_distance ? ramp + (before - ramp_distance) / phases[0].v1 : ramp * before / ramp_distance;
    }
    // Minimum jerk along the line: the fraction s = 10 u^3 - 15 u^4 + 6 u^5 of it at u of the
    // duration, increasing; bisection for s = before / across.
    const double f = before / across;
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < 50; ++k) {
      const double u = 0.5 * (lo + hi);
      if (smoothstep(u).shape < f)
        lo = u;
      else
        hi = u;
    }
    return lo * host.motion_duration(from, to, turn);
  }
  // True while the transit goes on (the rise first, then the move across).
  bool in_transit(SkillHost& host) {
    if (!host.motion_done()) return true;
    if (!rising_first_) return false;
    rising_first_ = false;
    begin_motion(host, transit_goal_, yaw_);
    return true;
  }
  // Transit ends: starts the descent onto `target`.
  Status descend(SkillHost& host, const Vec3& target) {
    begin_motion(host, target, yaw_);
    phase_ = Phase::Descend;
    return Status::Running;
  }
  // Act, when the fingers close or open: holds the pose for a tick.
  Status hold_a_tick(SkillHost& host) {
    begin_motion(host, host.reference_end(), yaw_);
    phase_ = Phase::Act;
    return Status::Running;
  }
  // Act ends: starts the rise to carry height.
  Status rise(SkillHost& host) {
    begin_motion(host, above(host, host.reference_end()), yaw_);
    phase_ = Phase::Rise;
    return Status::Running;
  }

  // ---- moving a loose brick out of the way (docs/file-formats.md "Physics predicates") ----
  // `obstacle` lies loose where this skill must act (on the brick to pick, on the target);
  // `own` is the brick this skill carries (place) or -1. Moves the topmost loose brick of what
  // lies there to free table room, `own` set down first and picked up again, then starts the
  // skill over (on_start looks again). Blocked, with the reason named, when it cannot: a brick
  // stands aligned on the loose one (moving it would change an on() atom), the table has no
  // room, or bricks keep coming back. A tilted brick is grasped as it lies (GraspTilt).
  Status clear_way(SkillHost& host, int obstacle, int own, const std::string& what) {
    const PoseSnapshot s = host.snapshot();
    const auto& g = host.geometry();
    const auto& c = host.config();
    int top = obstacle;
    for (std::size_t n = 0; n < s.bricks.size(); ++n) {
      // Only a loose brick goes aside: one that is on() a brick or a spot satisfies an atom the
      // tree may have made true on purpose (a tower beside), and moving it would undo that, the
      // tree would put it back and this skill would take it again (docs/ARCHITECTURE.md
      // "Physics: only a loose brick is moved aside").
      if (!g.on_table(s, top)) return block(what + " (" + g.describe(s, top) + "): moving it aside would undo that");
      const int above = g.rests_on_top(s, top, own);
      if (above < 0) break;
      if (g.on_brick(s, above, top))
        return block(what + " (" + g.describe(s, obstacle) + "), and " + g.describe(s, above) +
                     ": moving it aside would undo that");
      top = above;
    }
    if (asides_ >= kMaxAsides)
      return block(what + " (" + g.describe(s, top) + ") after moving " + std::to_string(asides_) + " bricks aside");
    if (!free_table_position(g, s, c, home_of(c, top), top, true))
      return block(what + " (" + g.describe(s, top) + ") and no free table room to move it to");
    ops_.clear();
    if (own >= 0) ops_.push_back({Op::Put, own});
    ops_.push_back({Op::Fetch, top});
    ops_.push_back({Op::Put, top});
    if (own >= 0) ops_.push_back({Op::Fetch, own});
    next_op_ = 0;
    op_started_ = false;
    ++asides_;
    host.freeze_conditions(true);
    return step_aside(host);
  }
  bool in_sub_motion() const override { return next_op_ < ops_.size(); }
  void halt(SkillHost& host) override {
    host.stop();
    // A brick being moved aside is let go where it is (the skill's own brick stays held).
    if (!in_sub_motion()) return;
    const int held = host.snapshot().grasped;
    if (held >= 0 && held != own_brick()) host.release();
  }
  // The sub-motion goes on; on_update calls this first while in_sub_motion().
  Status step_aside(SkillHost& host) {
    const Op& op = ops_[next_op_];
    const PoseSnapshot s = host.snapshot();
    const auto& g = host.geometry();
    const auto& c = host.config();
    const BrickIndex b = op.brick;
    const std::string lost = "moving " + c.brick(b).name + " aside: the brick was lost from the grasp";
    if (op.kind == Op::Fetch) {
      if (!op_started_) {
        op_started_ = true;
        aim(host, Geometry::yaw_of(s.bricks[b].R()));
        transit_above(host, s.bricks[b].p());
        return Status::Running;
      }
      switch (phase_) {
        case Phase::Transit:
          if (in_transit(host)) return Status::Running;
          if ((above(host, s.bricks[b].p()) - host.reference_end()).norm() > c.tolerances.xy) {
            aim(host, Geometry::yaw_of(s.bricks[b].R()));  // it moved meanwhile
            transit_above(host, s.bricks[b].p());
            return Status::Running;
          }
          return descend(host, s.bricks[b].p());
        case Phase::Descend:
          if (!host.motion_done()) return Status::Running;
          host.grasp(op.brick);
          return hold_a_tick(host);
        case Phase::Act: return rise(host);
        case Phase::Rise:
          if (!g.holding(s, op.brick)) return fail(lost);
          if (!host.motion_done()) return Status::Running;
          return next_op(host);
      }
      return Status::Running;
    }
    if (!op_started_) {
      const std::optional<Vec3> free = free_table_position(g, s, c, home_of(c, op.brick), op.brick, true);
      if (!free) return block("moving " + c.brick(b).name + " aside: no free table room");
      op_started_ = true;
      op_target_ =
          Vec3((*free)[0], (*free)[1], c.table_height + c.brick_height(op.brick) / 2 + c.gripper.release_height);
      aim(host, host.wrist_yaw_reference());  // any yaw will do on the table: no turn
      transit_above(host, op_target_);
      return Status::Running;
    }
    switch (phase_) {
      case Phase::Transit:
        if (!g.holding(s, op.brick)) return fail(lost);
        if (in_transit(host)) return Status::Running;
        return descend(host, op_target_);
      case Phase::Descend:
        if (!g.holding(s, op.brick)) return fail(lost);
        if (!host.motion_done()) return Status::Running;
        host.release();
        return hold_a_tick(host);
      case Phase::Act: return rise(host);
      case Phase::Rise:
        if (!host.motion_done()) return Status::Running;
        return next_op(host);
    }
    return Status::Running;
  }

  double yaw_ = 0.0;
  Phase phase_ = Phase::Transit;
  double before_approach_ = 0.0;  // of the last transit_above

 private:
  static constexpr int kMaxAsides = 6;  // per skill: bricks that keep coming back end it
  struct Op {
    enum Kind { Fetch, Put } kind;
    int brick;
  };
  // The skill's own brick (the one pick takes, place carries).
  virtual int own_brick() const = 0;
  // A brick's table pose (its start, or home: for a stacked start): where it goes aside.
  static Vec3 home_of(const SceneConfig& c, int brick) {
    const auto& b = c.brick(brick);
    return Vec3(b.x, b.y, 0.0);
  }
  Status next_op(SkillHost& host) {
    op_started_ = false;
    if (++next_op_ < ops_.size()) return step_aside(host);
    ops_.clear();
    next_op_ = 0;
    host.freeze_conditions(false);
    return on_start(host);  // look again: another brick may lie there
  }

  Vec3 transit_goal_{0};
  bool rising_first_ = false;
  std::vector<Op> ops_;
  std::size_t next_op_ = 0;
  bool op_started_ = false;
  Vec3 op_target_{0};
  int asides_ = 0;
};

class Pick : public GripperSkill {
 public:
  explicit Pick(int brick) : brick_(brick) {}

 protected:
  Status on_start(SkillHost& host) override {
    const PoseSnapshot s = host.snapshot();
    const auto& g = host.geometry();
    if (!g.hand_empty(s)) return fail("the hand is not empty");
    if (const int top = g.rests_on_top(s, brick_); top >= 0) {
      if (g.on_brick(s, top, brick_)) return block("something rests on the brick (" + g.describe(s, top) + ")");
      return clear_way(host, top, -1, "something rests on the brick");
    }
    // Any pose the brick came to rest in: the fingers close about its centre at its yaw.
    const auto& pose = s.bricks[brick_];
    aim(host, Geometry::yaw_of(pose.R()));
    transit_above(host, pose.p());
    return Status::Running;
  }

  Status on_update(SkillHost& host) override {
    if (in_sub_motion()) return step_aside(host);
    const PoseSnapshot s = host.snapshot();
    switch (phase_) {
      case Phase::Transit: {
        if (in_transit(host)) return Status::Running;
        // The brick may have moved (a disturbance): aim at where it is now.
        const auto& pose = s.bricks[brick_];
        if ((above(host, pose.p()) - host.reference_end()).norm() > host.config().tolerances.xy) {
          aim(host, Geometry::yaw_of(pose.R()));
          transit_above(host, pose.p());
          return Status::Running;
        }
        return descend(host, pose.p());
      }
      case Phase::Descend:
        if (!host.motion_done()) return Status::Running;
        if (fails_before_effect()) return Status::Failure;
        host.grasp(brick_);
        return hold_a_tick(host);  // while the fingers close
      case Phase::Act: return rise(host);
      case Phase::Rise:
        if (!host.geometry().holding(s, brick_)) return fail("the brick was lost from the grasp");
        if (!host.motion_done()) return Status::Running;
        return Status::Success;
    }
    return Status::Running;
  }

 private:
  int own_brick() const override { return brick_; }
  int brick_;
};

class Place : public GripperSkill {
 public:
  Place(int brick, int support_brick, const PlaceConfig* support_place)
      : brick_(brick), support_brick_(support_brick), support_place_(support_place) {}

 protected:
  Status on_start(SkillHost& host) override {
    const PoseSnapshot s = host.snapshot();
    const auto& g = host.geometry();
    const auto& c = host.config();
    if (!g.holding(s, brick_)) return fail("not holding the brick");
    const double h = c.brick_height(brick_);
    double yaw = 0.0;
    bool onto_table = false;
    if (support_brick_ >= 0) {
      if (const int top = g.rests_on_top(s, support_brick_, brick_); top >= 0) {
        if (g.on_brick(s, top, support_brick_)) return block("target occupied (" + g.describe(s, top) + ")");
        return clear_way(host, top, brick_, "target occupied");
      }
      const auto& below = s.bricks[support_brick_];
      if (Geometry::tilt_of(below.R()) > c.tolerances.tilt) return fail("the target brick is not upright");
      // Placed on a loose brick, it would be loose itself: on() could never hold.
      if (!g.stands(s, support_brick_))
        return fail("the target brick does not stand (" + g.describe(s, support_brick_) + ")");
      target_ = below.p() + Vec3(0, 0, 0.5 * (c.brick_height(support_brick_) + h));
      yaw = Geometry::yaw_of(below.R());
    } else if (support_place_->kind == PlaceKind::Spot) {
      if (const int in_way = g.footprint_occupant(s, support_place_->x, support_place_->y, brick_); in_way >= 0) {
        if (g.on_spot(s, in_way, *support_place_)) return block("target occupied (" + g.describe(s, in_way) + ")");
        return clear_way(host, in_way, brick_, "target occupied");
      }
      target_ = Vec3(support_place_->x, support_place_->y, c.table_height + h / 2);
      yaw = support_place_->yaw;
    } else {
      // On the table: back to the brick's start pose, or the nearest free place round it.
      onto_table = true;
      const auto& start = c.brick(brick_);
      const std::optional<Vec3> free = free_table_position(g, s, c, Vec3(start.x, start.y, 0.0), brick_, false);
      if (!free) return block("no free room on the table near the start pose");
      target_ = Vec3((*free)[0], (*free)[1], c.table_height + h / 2);
      yaw = start.yaw;
    }
    aim(host, yaw);
    target_[2] += c.gripper.release_height;
    // A drop may come anywhere in the transit (the rise, if any, and the move across at carry
    // height) until the hand enters the approach zone above the target, and never in the slow
    // approach or the descent: let go there, the brick falls onto its target, lands aligned and
    // counts as placed, which disturbs nothing (seconds_outside_approach).
    // A carry onto the table has no such stretch at all: a brick let go anywhere lies loose,
    // which is on(x, table) wherever it lands (docs/file-formats.md "Physics predicates"), so a
    // drop there would be this place done, only sooner and wherever the fall takes the brick.
    // It draws all the same (DisturbanceDraws::carry_started), so the later draws stay as they
    // were (docs/ARCHITECTURE.md "Physics: no drop in a carry onto the table").
    transit_above(host, target_);
    host.carry_started(onto_table ? 0.0 : before_approach_);
    return Status::Running;
  }

  Status on_update(SkillHost& host) override {
    if (in_sub_motion()) return step_aside(host);
    const PoseSnapshot s = host.snapshot();
    switch (phase_) {
      case Phase::Transit:
        if (!host.geometry().holding(s, brick_)) return fail("the brick was lost from the grasp");
        if (in_transit(host)) return Status::Running;
        return descend(host, target_);
      case Phase::Descend:
        if (!host.geometry().holding(s, brick_)) return fail("the brick was lost from the grasp");
        if (!host.motion_done()) return Status::Running;
        if (fails_before_effect()) return Status::Failure;
        host.release();
        host.placed(brick_);       // now: the tree moves on once on() holds, before the retreat
        return hold_a_tick(host);  // let it settle
      case Phase::Act: return rise(host);
      case Phase::Rise:
        if (!host.motion_done()) return Status::Running;
        return Status::Success;
    }
    return Status::Running;
  }

 private:
  int own_brick() const override { return brick_; }
  int brick_;
  int support_brick_;
  const PlaceConfig* support_place_;
  Vec3 target_{0};
};

class Press : public GripperSkill {
 public:
  Press(int brick, int below) : brick_(brick), below_(below) {}
  // The merge comes after the push.
  double nominal_seconds_to_effect(const SkillHost& host) const override {
    return GripperSkill::nominal_seconds_to_effect(host) + kPressRampSeconds + host.config().gripper.press_hold;
  }

 protected:
  Status on_start(SkillHost& host) override {
    const PoseSnapshot s = host.snapshot();
    const auto& g = host.geometry();
    const auto& c = host.config();
    if (!g.hand_empty(s)) return fail("the hand is not empty");
    if (const int top = g.rests_on_top(s, brick_); top >= 0) {
      if (g.on_brick(s, top, brick_)) return block("something rests on the brick (" + g.describe(s, top) + ")");
      return clear_way(host, top, -1, "something rests on the brick");
    }
    const auto& a = s.bricks[brick_];
    const auto& b = s.bricks[below_];
    const Vec3 d = a.p() - b.p();
    const double capture = c.tolerances.press_capture;
    if (std::hypot(d[0], d[1]) > capture ||
        std::abs(d[2] - 0.5 * (c.brick_height(brick_) + c.brick_height(below_))) > capture ||
        Geometry::tilt_of(a.R()) > 0.1 || Geometry::tilt_of(b.R()) > 0.1)
      return fail("the brick does not rest on the one below closely enough to press");
    aim(host, Geometry::yaw_of(a.R()));
    transit_above(host, a.p());
    return Status::Running;
  }

  Status on_update(SkillHost& host) override {
    if (in_sub_motion()) return step_aside(host);
    const PoseSnapshot s = host.snapshot();
    const auto& c = host.config();
    switch (phase_) {
      case Phase::Transit:
        if (in_transit(host)) return Status::Running;
        // The palm touches the top face: the grasp point sits at the brick's centre.
        return descend(host, s.bricks[brick_].p());
      case Phase::Descend:
        if (!host.motion_done()) return Status::Running;
        host.push(brick_, c.gripper.press_force);
        push_started_ = host.now();
        phase_ = Phase::Act;
        return Status::Running;
      case Phase::Act:
        // The force ramps up (gripper_motion.hpp kPressRampSeconds), then holds press_hold.
        if (host.now() - push_started_ < kPressRampSeconds + c.gripper.press_hold - 1e-9) return Status::Running;
        host.push(brick_, 0.0);
        if (fails_before_effect()) return Status::Failure;
        host.merge(brick_, below_);
        return rise(host);
      case Phase::Rise:
        if (!host.motion_done()) return Status::Running;
        return Status::Success;
    }
    return Status::Running;
  }

 private:
  int own_brick() const override { return brick_; }
  int brick_, below_;
  double push_started_ = 0.0;
};

}  // namespace

std::unique_ptr<Skill> make_pick(int brick) { return std::make_unique<Pick>(brick); }
std::unique_ptr<Skill> make_place(int brick, int support_brick, const PlaceConfig* support_place) {
  return std::make_unique<Place>(brick, support_brick, support_place);
}
std::unique_ptr<Skill> make_press(int brick, int below) { return std::make_unique<Press>(brick, below); }

}  // namespace btforge::sim::physics
