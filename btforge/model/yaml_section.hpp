#pragma once
// The YAML of a model::Section (btforge/model/domain.hpp), for the module that owns the section:
// btforge/sim/physics reads `physics:`, btforge/ga reads `ga:`.
#include <yaml-cpp/yaml.h>

#include "btforge/model/domain.hpp"

namespace btforge::model {

// The section's node, with the marks of its file; an undefined node when the file has none.
const YAML::Node& yaml_of(const Section& section);

}  // namespace btforge::model
