#pragma once
// The start layout of the physics: section (btforge/sim/scene_config.hpp): stacked starts
// resolved and checked, the layout checked against init, and the derived carry height.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "btforge/sim/scene_config.hpp"
#include "btforge/sim/section_reader.hpp"

namespace btforge::sim::physics {

// A brick's footprint on the table: an oriented rectangle (centre, half sides, yaw in rad).
struct Footprint {
  double x = 0.0, y = 0.0, half_x = 0.0, half_y = 0.0, yaw = 0.0;
};
// How deep two footprints overlap (m): the least overlap of their projections over the four
// separating axes (each rectangle's sides), so exact for any sizes and yaws; <= 0 when they are
// apart or only touch.
double footprint_overlap(const Footprint& a, const Footprint& b);
// Brick i of c at (x, y, yaw).
Footprint footprint_of(const SceneConfig& c, int brick, double x, double y, double yaw);

// Two spots must be apart: a brick on one must not be on the other too (they coincide), and the
// smallest bricks of c, one on each, must not overlap. An error at `key` (the later spot's) otherwise.
void check_spots_apart(SectionReader& r, const SceneConfig& c, const PlaceConfig& earlier, const PlaceConfig& later,
                       const YAML::Node& key);

// A stacked start names its support, resolved once every brick and place is known.
struct StartOn {
  std::string support;
  YAML::Node node;
  std::optional<YAML::Node> pressed;  // `pressed: true`
};

// Resolves the bricks' `start: {on: NAME}` and checks the start layout: supports exist, no cycle,
// one brick per support, no two bricks overlap, a table pose (home:) for every stacked brick when
// the domain has a table place, and table poses on a spot or clear of it. `declared`: the objects
// named in physics.bricks or physics.places (also those whose entry had an error); on, keys and
// homes are per brick of c.bricks.
void resolve_start_layout(SectionReader& r, SceneConfig& c, const std::set<model::ObjectId>& declared,
                          const std::vector<std::optional<StartOn>>& on, const std::vector<YAML::Node>& keys,
                          const std::vector<std::optional<YAML::Node>>& homes);

// Every init literal whose predicate is bound to a geometric test must hold in the start layout,
// and every brick's support (and pressed start) must be a literal of init.
void check_init_against_layout(SectionReader& r, const SceneConfig& c);

// What the goal's on() literals put a brick on: a brick (index into c.bricks) or a place (index
// into c.places); neither when the goal does not say.
struct GoalSupport {
  int brick = -1;
  int place = -1;
  bool said() const { return brick >= 0 || place >= 0; }
};
PerBrick<GoalSupport> goal_supports(const SceneConfig& c, const model::Domain& domain);

// Sets c.gripper.carry_height unless `given`; a given one below the tallest stack is an error.
void derive_carry_height(SectionReader& r, SceneConfig& c, const std::optional<YAML::Node>& given);

}  // namespace btforge::sim::physics
