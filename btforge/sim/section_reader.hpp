#pragma once
// Reads the physics: section of a domain with locations: every problem becomes a Diagnostic at
// the offending node's file:line:col (btforge/sim/scene_config.cpp and start_layout.cpp share it).
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "btforge/model/diagnostic.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/yaml_location.hpp"
#include "btforge/model/yaml_scalars.hpp"
#include "btforge/model/yaml_section.hpp"

namespace btforge::sim::physics {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// Reads the section with locations; collects diagnostics instead of throwing.
class SectionReader {
 public:
  SectionReader(const model::Domain& domain, std::vector<model::Diagnostic>& diagnostics)
      : domain_(domain), diagnostics_(diagnostics) {}

  model::SourceLoc loc(const YAML::Node& node) const { return model::location_of(node, domain_.file); }

  void error_at(model::SourceLoc loc, const std::string& message) {
    if (loc.file.empty()) loc.file = domain_.file;
    diagnostics_.push_back({model::Severity::Error, loc, message});
  }

  void error(const YAML::Node& node, const std::string& message) {
    diagnostics_.push_back({model::Severity::Error, loc(node), message});
  }

  // Diagnostics so far: a reader compares two counts to skip the follow-ups of an entry that
  // already has an error.
  std::size_t diagnostic_count() const { return diagnostics_.size(); }

  void warning(const YAML::Node& node, const std::string& message) {
    diagnostics_.push_back({model::Severity::Warning, loc(node), message});
  }

  // Calls `visit(key, value)` for each entry of a map node; entries whose key is not in
  // `allowed` (when non-empty) are reported as unknown.
  bool for_each(const YAML::Node& map, const std::string& what, const std::set<std::string>& allowed,
                const std::function<void(const std::string&, const YAML::Node&, const YAML::Node&)>& visit) {
    if (!map.IsMap()) {
      error(map, what + " must be a map");
      return false;
    }
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) {
        error(key, what + ": keys must be names");
        continue;
      }
      const std::string name = key.as<std::string>();
      if (!allowed.empty() && allowed.count(name) == 0) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        error(key, "unknown key '" + name + "' in " + what + " (expected one of: " + list + ")");
        continue;
      }
      visit(name, key, it->second);
    }
    return true;
  }

  bool number(const YAML::Node& node, const std::string& what, double& out, double min, double max) {
    double value = 0.0;
    if (!model::parse_number(node, value)) {  // decimal notation, finite: as every other section
      error(node, what + " must be a number");
      return false;
    }
    if (value < min || value > max) {
      error(node, what + " must be in [" + fmt(min) + ", " + fmt(max) + "], got " + node.as<std::string>());
      return false;
    }
    out = value;
    return true;
  }

  bool whole_number(const YAML::Node& node, const std::string& what, int& out, int min, int max) {
    double value = 0.0;
    if (!number(node, what, value, min, max)) return false;
    if (value != std::floor(value)) {
      error(node, what + " must be a whole number, got " + node.as<std::string>());
      return false;
    }
    out = static_cast<int>(value);
    return true;
  }

  bool numbers(const YAML::Node& node, const std::string& what, std::size_t count, std::vector<double>& out) {
    if (!node.IsSequence() || node.size() != count) {
      error(node, what + " must be a list of " + std::to_string(count) + " numbers");
      return false;
    }
    out.assign(count, 0.0);
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i) ok = number(node[i], what, out[i], -1e6, 1e6) && ok;
    return ok;
  }

  bool text(const YAML::Node& node, const std::string& what, std::string& out) {
    if (!node.IsScalar()) {
      error(node, what + " must be a name");
      return false;
    }
    out = node.as<std::string>();
    return true;
  }

  const model::Domain& domain() const { return domain_; }

 private:
  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  const model::Domain& domain_;
  std::vector<model::Diagnostic>& diagnostics_;
};

}  // namespace btforge::sim::physics
