#pragma once
// Where a YAML node sits in its file, as diagnostics print it (1-based line and column). The one
// reader of yaml-cpp marks: the domain loader, the GA's `ga:` section (btforge/ga/config.cpp) and the
// physics section (btforge/sim/section_reader.hpp) all report locations through it.
#include <string>

#include <yaml-cpp/yaml.h>

#include "btforge/model/diagnostic.hpp"

namespace btforge::model {

// `file` with the node's line and column; line and column 0 (unknown) for a node that is
// undefined, invalid (a lookup of a missing key) or has no mark.
SourceLoc location_of(const YAML::Node& node, const std::string& file);

}  // namespace btforge::model
