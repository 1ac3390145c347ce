// The key tables and scalar readers of the YAML domain reader (btforge/model/yaml_reader/shapes.hpp).
#include "btforge/model/yaml_reader/shapes.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/io/text.hpp"

namespace btforge::model::yaml_reader {

const std::vector<std::string>& known_sections() {
  static const std::vector<std::string> names = {"domain",  "types", "predicates",         "actions",
                                                 "init",    "goal",  "disturbances",       "cost",
                                                 "physics", "ga",    "distinct_parameters"};
  return names;
}
const std::vector<std::string>& required_sections() {
  static const std::vector<std::string> names = {"domain", "types", "predicates", "actions", "init", "goal"};
  return names;
}
const std::vector<std::string>& action_keys() {
  static const std::vector<std::string> names = {"params", "pre", "add", "del", "when", "duration", "distinct", "cost"};
  return names;
}
const std::vector<std::string>& disturbance_keys() {
  static const std::vector<std::string> names = {"drop_probability", "knock_probability", "action_failure_probability"};
  return names;
}
const std::vector<std::string>& cost_keys() {
  static const std::vector<std::string> names = {"per_millimetre", "per_node", "per_unmet_goal",
                                                 "failure",        "timeout",  "per_tick"};
  return names;
}

std::string kind_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar " + bt::shown_token(n.Scalar());
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined node";
  }
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) out += sep;
    out += parts[i];
  }
  return out;
}

}  // namespace btforge::model::yaml_reader
