#pragma once
// One reader per scalar sub-section of the physics: section (brick, table, contact, gripper,
// integrator, tolerances). Each checks its keys and ranges, reports at FILE:LINE:COL through
// the SectionReader, and fills its part of the SceneConfig.
#include <array>
#include <string>

#include "btforge/sim/scene_config.hpp"
#include "btforge/sim/section_reader.hpp"

namespace btforge::sim::physics {

void read_brick_section(SectionReader& r, const YAML::Node& value, SceneConfig& c);
void read_table_section(SectionReader& r, const YAML::Node& value, SceneConfig& c);
void read_contact_section(SectionReader& r, const YAML::Node& value, SceneConfig& c);
void read_gripper_section(SectionReader& r, const YAML::Node& value, SceneConfig& c);
void read_integrator_section(SectionReader& r, const YAML::Node& value, SceneConfig& c);
void read_tolerances_section(SectionReader& r, const YAML::Node& value, SceneConfig& c);

// A brick's size [x, y, z] in m, each side in (0.002, 1] (physics.brick.size and a brick's own).
void read_size(SectionReader& r, const YAML::Node& node, const std::string& what, std::array<double, 3>& out);

}  // namespace btforge::sim::physics
