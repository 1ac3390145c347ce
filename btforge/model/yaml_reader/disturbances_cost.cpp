// `disturbances:` (probabilities) and `cost:` (non-negative weights) of a YAML domain
// (btforge/model/yaml_reader/reader.hpp): two maps of known keys to numbers, read by one routine.
#include "btforge/model/yaml_reader/reader.hpp"

#include <algorithm>
#include <unordered_set>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/model/names.hpp"
#include "btforge/model/yaml_reader/shapes.hpp"

namespace btforge::model::yaml_reader {

namespace {
constexpr double kMaxCostWeight = 1e6;
}  // namespace

template <class Assign>
void Reader::parse_number_map(const YAML::Node& key, const YAML::Node& value, const std::string& section,
                              const std::vector<std::string>& keys, bool probability, Assign assign) {
  if (value.IsNull()) return;
  if (!value.IsMap()) {
    error(value_loc(key, value),
          bt::shown_token(section) + " must be a map of " + join(keys, ", ") + ", not " + kind_name(value));
    return;
  }
  std::unordered_set<std::string> seen;
  for (auto it = value.begin(); it != value.end(); ++it) {
    const YAML::Node k = it->first;
    const YAML::Node v = it->second;
    if (!k.IsScalar()) {
      error(loc_of(k), "a key of " + bt::shown_token(section) + " must be a plain name, not " + kind_name(k));
      continue;
    }
    const std::string& name = k.Scalar();
    if (std::find(keys.begin(), keys.end(), name) == keys.end()) {
      const std::string best = closest_name(name, keys);
      error(loc_of(k), "unknown key " + bt::shown_token(name) + " in " + bt::shown_token(section) +
                           (best.empty() ? " (expected " + join(keys, ", ") + ")" : suggestion(best)));
      continue;
    }
    if (!seen.insert(name).second) {
      error(loc_of(k), "duplicate key " + bt::shown_token(name) + " in " + bt::shown_token(section));
      continue;
    }
    double x = 0;
    const std::string shown = v.IsScalar() ? bt::shown_token(v.Scalar()) : kind_name(v);
    if (!parse_number(v, x)) {
      error(value_loc(k, v), name + " must be a number, not " + shown);
      continue;
    }
    if (probability && (x < 0.0 || x > 1.0)) {
      error(loc_of(v), name + " is a probability and must lie in [0, 1], not " + shown);
      continue;
    }
    if (!probability && x < 0.0) {
      error(loc_of(v), name + " is a cost weight and must not be negative, not " + shown);
      continue;
    }
    // A weight beyond kMaxCostWeight would make an episode's cost overflow to inf (reported
    // as null in --json) long before it says anything a smaller weight could not.
    if (!probability && !(x <= kMaxCostWeight)) {
      error(loc_of(v), name + " is a cost weight and must lie in [0, 1e6], not " + shown);
      continue;
    }
    assign(name, x);
  }
}

void Reader::parse_disturbances(const YAML::Node& key, const YAML::Node& value) {
  Disturbances& d = domain_.disturbances;
  parse_number_map(key, value, "disturbances", disturbance_keys(), true, [&d](const std::string& k, double x) {
    if (k == "drop_probability")
      d.drop_probability = x;
    else if (k == "knock_probability")
      d.knock_probability = x;
    else
      d.action_failure_probability = x;
  });
}

void Reader::parse_cost(const YAML::Node& key, const YAML::Node& value) {
  CostWeights& c = domain_.cost;
  parse_number_map(key, value, "cost", cost_keys(), false, [&c](const std::string& k, double x) {
    if (k == "per_millimetre")
      c.per_millimetre = x;
    else if (k == "per_node")
      c.per_node = x;
    else if (k == "per_unmet_goal")
      c.per_unmet_goal = x;
    else if (k == "failure")
      c.failure = x;
    else if (k == "timeout")
      c.timeout = x;
    else
      c.per_tick = x;
  });
}

}  // namespace btforge::model::yaml_reader
