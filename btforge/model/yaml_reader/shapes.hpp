#pragma once
// Private to the YAML domain reader (btforge/model/yaml_reader/): only its .cpp files include this.
// What a YAML domain file may contain at each level (the section names and the keys of an
// action, of `disturbances:` and of `cost:`), how a node's kind is named in a message, and the
// readers of one scalar (a bool, a tick count, a number), so every section refuses a value in
// the same words.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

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

// `true` or `false` exactly; false (out untouched) for anything else.
bool parse_bool(const YAML::Node& v, bool& out);
// A whole number from lo to hi, digits only.
bool parse_whole(const YAML::Node& v, long long lo, long long hi, long long& out);
// A finite number, the whole scalar (strtod syntax, no leading space).
bool parse_number(const YAML::Node& v, double& out);

}  // namespace btforge::model::yaml_reader
