#pragma once
// The symbolic world's durations of the actions bound to gripper skills (the action contract's
// C3, docs/ARCHITECTURE.md), derived from the scene: each motion of the skill as the physics
// world times it (gripper_motion.hpp) over the distances and heights of the scene's layout, in
// whole 0.1 s ticks. So a scene with other brick sizes, tower heights, distances, speeds or
// approach gets the timings its physics takes (docs/file-formats.md "Symbolic durations of skills").
#include <optional>
#include <vector>

#include "btforge/model/grounding.hpp"
#include "btforge/model/strips_world.hpp"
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

}  // namespace btforge::sim::physics
