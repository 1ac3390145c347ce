#pragma once
// Effects of a domain that the physics world can never carry out, so the two worlds would
// disagree on the same tree (docs/file-formats.md "Physics predicates").
#include "btforge/model/domain.hpp"
#include "btforge/sim/scene_config.hpp"
#include "btforge/sim/section_reader.hpp"

namespace btforge::sim::physics {

// Reports, at the effect's file:line:col, every delete of an atom that holds in every physics
// state: clear(p) of a place of kind table (a loose brick never makes the table unclear).
void check_effects_against_physics(SectionReader& reader, const SceneConfig& config, const model::Domain& domain);

}  // namespace btforge::sim::physics
