#pragma once
// Private to the YAML domain reader (btforge/model/yaml_reader/): only its .cpp files include this.
// What a YAML domain file may contain at each level (the section names and the keys of an
// action, of `disturbances:` and of `cost:`), how a node's kind is named in a message, and the
// readers of one scalar are btforge/model/yaml_scalars.hpp's.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "btforge/model/yaml_scalars.hpp"

namespace btforge::model::yaml_reader {

// The sections a domain file may have, in the order `unknown section` lists them.
const std::vector<std::string>& known_sections();
const std::vector<std::string>& required_sections();
// The keys of one action, of `disturbances:` and of `cost:`.
const std::vector<std::string>& action_keys();
const std::vector<std::string>& disturbance_keys();
const std::vector<std::string>& cost_keys();

// "a map", "a list", "a scalar 'x'", "nothing": what a message says was found instead.
std::string kind_name(const YAML::Node& n);
std::string join(const std::vector<std::string>& parts, const std::string& sep);

}  // namespace btforge::model::yaml_reader
