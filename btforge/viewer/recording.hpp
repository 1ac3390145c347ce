#pragma once
// An episode recorded tick by tick for the HTML viewer (btforge/viewer/page.hpp): the tree (every version
// of it, when replanning changes it), every node status change, the ground literals that hold
// after every tick, the bodies' poses (physics) and the events a user looks for when an episode
// goes wrong (drops, knocks, action failures, replans, goal literals becoming true or false).
//
// Tick t in a recording means: the statuses the tree had after tick t (0-based) and the world at
// the end of that tick, after its advance(). The world before tick 0 is `initial`.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "btforge/bt/status.hpp"
#include "btforge/bt/tree.hpp"
#include "btforge/bt/vocabulary.hpp"

namespace btforge::viewer {

// A brick pose: position in metres, unit quaternion w, x, y, z.
using Pose = std::array<double, 7>;

struct GripperState {
  double position[3] = {0.0, 0.0, 0.0};  // m: the grasp point between the finger pads
  double yaw = 0.0;                      // rad: wrist angle about the vertical
  int grasped = -1;                      // brick index held, -1 when open
};

// What a physics scene looks like, for the 3D view.
struct SceneInfo {
  std::array<double, 3> brick_size{0.0, 0.0, 0.0};  // m: the scene-wide default (physics.brick.size), a 2x2
  double table_height = 0.0;                        // m
  struct Spot {
    std::string name;
    double x = 0.0, y = 0.0, yaw = 0.0;
  };
  std::vector<std::string> bricks;  // names, in the world's brick order
  // m: each brick's own footprint x, y and height, one per name; a brick without one (a probe
  // that gives none) is brick_size.
  std::vector<std::array<double, 3>> brick_sizes;
  std::vector<Spot> spots;
};

// The world at the end of one tick. Physics only: symbolic worlds have no bodies.
struct BodyFrame {
  std::vector<Pose> bricks;  // one per SceneInfo::bricks
  GripperState gripper;
};

struct Event {
  enum class Kind { Drop, Knock, ActionFailure, Replan, GoalTrue, GoalFalse };
  std::uint64_t tick = 0;
  Kind kind = Kind::ActionFailure;
  std::string text;
};
const char* to_string(Event::Kind kind);

// One node status change; `version` indexes Recording::trees.
struct StatusChange {
  std::uint64_t tick = 0;
  std::int32_t version = 0;
  std::int32_t node = 0;
  bt::Status to = bt::Status::Idle;
};

struct TreeVersion {
  std::uint64_t from_tick = 0;  // first tick this tree was ticked in
  bt::Tree tree;
};

struct Recording {
  std::string domain, world;  // world: "symbolic" or "physics"
  std::uint64_t seed = 0;
  std::string outcome, reason;
  std::uint64_t ticks = 0;                     // ticks recorded (frames.size() for physics)
  const bt::Vocabulary* vocabulary = nullptr;  // names the trees' leaves; must outlive the recording

  std::vector<TreeVersion> trees;
  std::vector<StatusChange> changes;
  std::vector<std::string> literal_names;                // the literals recorded (all of the domain's, up to a limit)
  std::vector<std::int32_t> goal;                        // indices into literal_names
  std::vector<std::vector<std::int32_t>> true_literals;  // per tick: indices that hold after it
  std::vector<std::int32_t> initial_true;                // before tick 0
  // Ticks in which the tree was not ticked (sim::SettlePause: the world settled after a drop);
  // the statuses shown then are those of the last tick the tree ran.
  std::vector<std::uint64_t> paused;
  std::vector<Event> events;

  std::optional<SceneInfo> scene;  // physics only
  BodyFrame initial;               // physics: before tick 0
  std::vector<BodyFrame> frames;   // physics: one per tick

  // The tree version ticked in `tick`.
  std::size_t version_at(std::uint64_t tick) const;
  // Every node's status after `tick`, in the tree of version_at(tick): the changes up to and
  // including that tick replayed from all-Idle at the start of the version (a restarted executor
  // starts from Idle without reporting it).
  std::vector<bt::Status> statuses_at(std::uint64_t tick) const;
};

}  // namespace btforge::viewer
