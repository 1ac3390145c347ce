#pragma once
// The symbolic world's durations of the actions bound to gripper skills (the action contract's
// C3, docs/ARCHITECTURE.md), derived from the scene: each motion of the skill as the physics
// world times it (gripper_motion.hpp) over the distances and heights of the scene's layout, in
// whole 0.1 s ticks. So a scene with other brick sizes, tower heights, distances, speeds or
// approach gets the timings its physics takes (docs/file-formats.md "Symbolic durations of skills").
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "btforge/model/grounding.hpp"
#include "btforge/model/strips_world.hpp"
#include "btforge/sim/gripper_motion.hpp"
#include "btforge/sim/scene_config.hpp"

namespace btforge::sim::physics {

// The phases of a skill in ticks, as the skills of btforge/sim/physics/skills.cpp run them: each
// motion starts at a tick and ends at the first tick at or after its reference's end.
//   pick:  transit (empty hand, carry height), descend, close (a tick), lift
//   place: transit (carrying: the approach profile), descend, open (a tick), retreat
//   press: transit, descend, push (kPressRampSeconds + press_hold), retreat
// The effects hold at the tick after the grasp or release (at the end of the descent) or the
// merge (at the end of the push); Success comes when the lift or retreat ends.
struct SkillTicks {
  int transit = 0, descend = 0, act = 0, rise = 0;
  bool effects_after_act = false;  // press: the merge ends the push
  model::ActionTiming timing() const {
    return {transit + descend + (effects_after_act ? act : 0) + 1, transit + descend + act + rise};
  }
};

// Where the gripper's reference is (at rest, or where a halt stopped it) and its wrist's yaw.
struct HandPlace {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
};

// One motion of a skill: from its start tick (advances since the skill's start) over `seconds`,
// its profile as the physics world's GripperPath has it (gripper_motion.hpp motion_progress).
// A carry's phases are the run's (one carry at most).
struct SkillMotion {
  int start = 0;
  int phase_count = 0;
  double seconds = 0.0, ramp = 0.0;
  HandPlace from, to;
};

// A skill's run as the physics world's skills move the hand (btforge/sim/physics/skills.cpp):
// from `from`, a transit to carry height above the target (rising straight up first when below
// it and elsewhere: transit_above), the descent, the act held at the bottom, the rise.
struct SkillRun {
  SkillTicks ticks;
  std::array<SkillMotion, 5> motions{};
  std::size_t motion_count = 0;
  MotionPhases carry{};  // the phases of the motion with phase_count > 0
  // Where the run leaves the hand after `advances` ticks: the reference then, as the physics
  // world's stop() holds it. `applied`: its effects hold; one that ends without them (a halt
  // before them, a random failure) never began its rise.
  HandPlace where(int advances, bool applied) const;
};

// The run of `skill` from the hand at `from` onto the brick whose centre is (or, placed, comes to
// be) at `target`, turning the wrist to its yaw under the footprint's symmetry, in scene `c`.
SkillRun plan_skill(const SceneConfig& c, SkillKind skill, const HandPlace& from, const HandPlace& target);

// Per ground action of `grounded` (whose domain's physics: section `c` is), its skill's ticks;
// none for an action bound to no skill, or whose brick parameter names no brick. Where the hand
// comes from and goes, in a plan that builds the goal's towers:
//   pick(b): from above b's goal position (the tower it has just worked on; the gripper's home,
//     the scene's origin, for a brick the goal does not place) to above b where it lies (on the
//     action's support: its start, a spot, its table pose, or a brick where the goal puts it);
//   place(b, s): from above b's start to above s (a spot, b's table pose, or the brick s where
//     the goal puts it, else where it starts), turning from b's start yaw to s's;
//   press(b, s): where the place onto s left the hand, so no transit but the shortest motion.
// Heights are those of the brick on its support there; the hand travels at carry height.
std::vector<std::optional<SkillTicks>> skill_ticks(const SceneConfig& c, const model::Grounded& grounded);

// The symbolic world's gripper (docs/ARCHITECTURE.md "Symbolic timings from the hand's place"):
// where the hand is and where each brick lies, so that each skill's action is timed when it
// starts from where the hand actually is (plan_skill), as the physics world's skills move it:
// home at reset, where the last action ended, or where a halt stopped it (inside its descent,
// its lift or retreat). Bricks lie where they start until a place's effects put them on its target.
class HandClock {
 public:
  // `timed`: per ground action, whether it takes its skill's time (sim::default_timings).
  HandClock(SceneConfig c, const model::Grounded& grounded, const std::vector<bool>& timed);
  // The hand at home (carry height above the scene's origin, wrist at 0), bricks at their start.
  void reset();
  // Times the run of `a` that starts now; false (nothing changes) for an action it does not time.
  // A run still open (done, not yet resumed) leaves the hand where it ended.
  bool start(model::ActionId a, model::ActionTiming& timing);
  // The run of `a` ends after `advances` ticks (`applied`: its effects hold); another's changes nothing.
  void end(model::ActionId a, int advances, bool applied);
  const HandPlace& hand() const { return hand_; }

 private:
  // What a place puts where is the scene's, fixed when the clock is made: a place onto a brick
  // puts its brick `on_brick` above where that one lies, any other onto `fixed`.
  struct Bound {
    SkillKind skill = SkillKind::Pick;
    int brick = -1, support_brick = -1;
    double on_brick = 0.0;
    HandPlace fixed;
  };
  HandPlace target_of(const Bound& b) const;
  // Plans the run of `a` from the hand onto `target` (runs_) and keeps its keys (planned_).
  void replan(model::ActionId a, SkillKind skill, const HandPlace& target);
  // A run planned from a hand place onto a target: an episode that repeats another (the GA's)
  // starts each action from the same places, so each action keeps its last plan. What start()
  // and end() read per run is here, the plan itself (SkillRun, read when the run ends where it
  // did not end last time) in runs_: the GA's episodes start and end runs by the million.
  struct Planned {
    bool valid = false;
    bool ended_applied = false;
    int ended_after = -1;  // its last end (advances, applied) and where that left the hand
    model::ActionTiming timing;
    HandPlace from, target, ended;
  };

  SceneConfig c_;
  std::vector<std::optional<Bound>> actions_;
  PerBrick<HandPlace> start_;
  PerBrick<HandPlace> bricks_;
  std::vector<Planned> planned_;  // per ground action
  std::vector<SkillRun> runs_;    // per ground action: its last plan
  HandPlace hand_;
  model::ActionId running_ = -1;  // its run: planned_'s
};

}  // namespace btforge::sim::physics
