#include "sim/physics/skills.hpp"

#include <cmath>

namespace btforge::sim::physics {

using bt::Status;
using SimTK::Vec3;

double nearest_equivalent_yaw(double yaw, double near) {
  return near + std::remainder(yaw - near, SimTK::Pi / 2);
}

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
  if (fail_at_ && host.now() >= *fail_at_) {
    host.stop();
    return fail("random action failure (disturbance)");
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

// What pick, place and press share: one wrist yaw held through the skill, and the phases
//   Transit (to carry height above the target), Descend (onto it), Act (close the fingers,
//   release, push) and Rise (straight up to carry height: the lift or the retreat).
class GripperSkill : public Skill {
 public:
  double nominal_seconds(const SkillHost& host) const override {
    const auto& c = host.config();
    return 3.0 * host.motion_duration(Vec3(0), Vec3(0, 0, c.gripper.carry_height), 0.0);
  }

 protected:
  enum class Phase { Transit, Descend, Act, Rise };

  // Carry height above `p`.
  static Vec3 above(const SkillHost& host, const Vec3& p) {
    const auto& c = host.config();
    return Vec3(p[0], p[1], c.table_height + c.gripper.carry_height);
  }
  // Turns the wrist, from now on, to `yaw` under the footprint's symmetry, nearest where it is.
  void aim(const SkillHost& host, double yaw) {
    yaw_ = nearest_equivalent_yaw(yaw, host.wrist_yaw_reference());
  }
  // Transit: starts the motion to carry height above `p`. From below carry height (a skill that
  // was halted on its way down or up) it rises straight up first: a diagonal path would drag the
  // hand, or the brick in it, through whatever stands in between.
  // Returns how long the transit will take.
  double transit_above(SkillHost& host, const Vec3& p) {
    transit_goal_ = above(host, p);
    const Vec3 from = host.reference_end();
    const double turn = std::abs(yaw_ - host.wrist_yaw_reference());
    const double dx = transit_goal_[0] - from[0], dy = transit_goal_[1] - from[1];
    rising_first_ = from[2] < transit_goal_[2] - host.config().tolerances.z &&
                    std::hypot(dx, dy) > host.config().tolerances.xy;
    phase_ = Phase::Transit;
    if (!rising_first_) {
      begin_motion(host, transit_goal_, yaw_);
      return host.motion_duration(from, transit_goal_, turn);
    }
    const Vec3 up(from[0], from[1], transit_goal_[2]);
    begin_motion(host, up, yaw_);
    return host.motion_duration(from, up, turn) + host.motion_duration(up, transit_goal_, 0.0);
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

  double yaw_ = 0.0;
  Phase phase_ = Phase::Transit;

 private:
  Vec3 transit_goal_{0};
  bool rising_first_ = false;
};

class Pick : public GripperSkill {
 public:
  explicit Pick(int brick) : brick_(brick) {}

 protected:
  Status on_start(SkillHost& host) override {
    const PoseSnapshot s = host.snapshot();
    const auto& g = host.geometry();
    if (!g.hand_empty(s)) return fail("the hand is not empty");
    if (const int top = g.rests_on_top(s, brick_); top >= 0)
      return block("something rests on the brick (" + g.describe(s, top) + ")");
    // Any pose the brick came to rest in: the fingers close about its centre at its yaw.
    const auto& pose = s.bricks[static_cast<std::size_t>(brick_)];
    aim(host, Geometry::yaw_of(pose.R()));
    transit_above(host, pose.p());
    return Status::Running;
  }

  Status on_update(SkillHost& host) override {
    const PoseSnapshot s = host.snapshot();
    switch (phase_) {
      case Phase::Transit: {
        if (in_transit(host)) return Status::Running;
        // The brick may have moved (a disturbance): aim at where it is now.
        const auto& pose = s.bricks[static_cast<std::size_t>(brick_)];
        if ((above(host, pose.p()) - host.reference_end()).norm() > host.config().tolerances.xy) {
          aim(host, Geometry::yaw_of(pose.R()));
          transit_above(host, pose.p());
          return Status::Running;
        }
        return descend(host, pose.p());
      }
      case Phase::Descend:
        if (!host.motion_done()) return Status::Running;
        host.grasp(brick_);
        return hold_a_tick(host);  // while the fingers close
      case Phase::Act:
        return rise(host);
      case Phase::Rise:
        if (!host.geometry().holding(s, brick_)) return fail("the brick was lost from the grasp");
        if (!host.motion_done()) return Status::Running;
        return Status::Success;
    }
    return Status::Running;
  }

 private:
  int brick_;
};

// The first free table position among `near` and rings round it (one and a half footprints
// apart, 8 directions, up to 3 rings) that overlaps no brick and no spot: a brick dropped on its
// start pose does not leave the other one nowhere to go.
std::optional<Vec3> free_table_position(const Geometry& g, const PoseSnapshot& s, const SceneConfig& c, const Vec3& near) {
  const double step = 3.0 * c.footprint_radius(std::max(s.grasped, 0));
  const auto usable = [&](double x, double y) {
    if (g.footprint_occupied(s, x, y, s.grasped)) return false;
    for (const auto& place : c.places)
      if (place.kind == PlaceKind::Spot && std::hypot(place.x - x, place.y - y) < step) return false;
    return true;
  };
  if (!g.footprint_occupied(s, near[0], near[1], s.grasped)) return near;  // the start pose itself
  for (int ring = 1; ring <= 3; ++ring)
    for (int k = 0; k < 8; ++k) {
      const double a = k * SimTK::Pi / 4;
      const double x = near[0] + ring * step * std::cos(a), y = near[1] + ring * step * std::sin(a);
      if (usable(x, y)) return Vec3(x, y, 0.0);
    }
  return std::nullopt;
}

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
    if (support_brick_ >= 0) {
      if (const int top = g.rests_on_top(s, support_brick_, brick_); top >= 0)
        return block("target occupied (" + g.describe(s, top) + ")");
      const auto& below = s.bricks[static_cast<std::size_t>(support_brick_)];
      if (Geometry::tilt_of(below.R()) > c.tolerances.tilt) return fail("the target brick is not upright");
      target_ = below.p() + Vec3(0, 0, 0.5 * (c.brick_height(support_brick_) + h));
      yaw = Geometry::yaw_of(below.R());
    } else if (support_place_->kind == PlaceKind::Spot) {
      if (const int in_way = g.footprint_occupant(s, support_place_->x, support_place_->y, brick_); in_way >= 0)
        return block("target occupied (" + g.describe(s, in_way) + ")");
      target_ = Vec3(support_place_->x, support_place_->y, c.table_height + h / 2);
      yaw = support_place_->yaw;
    } else {
      // On the table: back to the brick's start pose, or the nearest free place round it.
      const auto& start = c.bricks[static_cast<std::size_t>(brick_)];
      const std::optional<Vec3> free = free_table_position(g, s, c, Vec3(start.x, start.y, 0.0));
      if (!free) return block("no free room on the table near the start pose");
      target_ = Vec3((*free)[0], (*free)[1], c.table_height + h / 2);
      yaw = start.yaw;
    }
    aim(host, yaw);
    target_[2] += c.gripper.release_height;
    const double transit = transit_above(host, target_);
    host.carry_started(transit + host.motion_duration(above(host, target_), target_, 0.0));
    return Status::Running;
  }

  Status on_update(SkillHost& host) override {
    const PoseSnapshot s = host.snapshot();
    switch (phase_) {
      case Phase::Transit:
        if (!host.geometry().holding(s, brick_)) return fail("the brick was lost from the grasp");
        if (in_transit(host)) return Status::Running;
        return descend(host, target_);
      case Phase::Descend:
        if (!host.geometry().holding(s, brick_)) return fail("the brick was lost from the grasp");
        if (!host.motion_done()) return Status::Running;
        host.release();
        return hold_a_tick(host);  // let it settle
      case Phase::Act:
        return rise(host);
      case Phase::Rise:
        if (!host.motion_done()) return Status::Running;
        host.placed(brick_);
        return Status::Success;
    }
    return Status::Running;
  }

 private:
  int brick_;
  int support_brick_;
  const PlaceConfig* support_place_;
  Vec3 target_{0};
};

class Press : public GripperSkill {
 public:
  Press(int brick, int below) : brick_(brick), below_(below) {}

 protected:
  Status on_start(SkillHost& host) override {
    const PoseSnapshot s = host.snapshot();
    const auto& g = host.geometry();
    const auto& c = host.config();
    if (!g.hand_empty(s)) return fail("the hand is not empty");
    if (const int top = g.rests_on_top(s, brick_); top >= 0)
      return block("something rests on the brick (" + g.describe(s, top) + ")");
    const auto& a = s.bricks[static_cast<std::size_t>(brick_)];
    const auto& b = s.bricks[static_cast<std::size_t>(below_)];
    const Vec3 d = a.p() - b.p();
    const double capture = c.tolerances.press_capture;
    if (std::hypot(d[0], d[1]) > capture || std::abs(d[2] - 0.5 * (c.brick_height(brick_) + c.brick_height(below_))) > capture ||
        Geometry::tilt_of(a.R()) > 0.1 || Geometry::tilt_of(b.R()) > 0.1)
      return fail("the brick does not rest on the one below closely enough to press");
    aim(host, Geometry::yaw_of(a.R()));
    transit_above(host, a.p());
    return Status::Running;
  }

  Status on_update(SkillHost& host) override {
    const PoseSnapshot s = host.snapshot();
    const auto& c = host.config();
    switch (phase_) {
      case Phase::Transit:
        if (in_transit(host)) return Status::Running;
        // The palm touches the top face: the grasp point sits at the brick's centre.
        return descend(host, s.bricks[static_cast<std::size_t>(brick_)].p());
      case Phase::Descend:
        if (!host.motion_done()) return Status::Running;
        host.push(brick_, c.gripper.press_force);
        push_started_ = host.now();
        phase_ = Phase::Act;
        return Status::Running;
      case Phase::Act:
        // The force ramps up over 50 ms, then holds press_hold.
        if (host.now() - push_started_ < 0.05 + c.gripper.press_hold - 1e-9) return Status::Running;
        host.push(brick_, 0.0);
        host.merge(brick_, below_);
        return rise(host);
      case Phase::Rise:
        if (!host.motion_done()) return Status::Running;
        return Status::Success;
    }
    return Status::Running;
  }

 private:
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
