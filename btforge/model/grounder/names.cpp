// Ground names and port names of leaves (btforge/model/grounder/grounder.hpp): "on(a,b)", and the ports
// BehaviorTree.CPP XML shows for a predicate's or an action's arguments. Used by literals.cpp
// (conditions) and tables.cpp (actions).
#include "btforge/model/grounder/grounder.hpp"

#include <algorithm>
#include <cctype>

namespace btforge::model::grounder {

namespace {

// BehaviorTree.CPP rejects port names that are empty, do not start with a letter, or are
// "name"/"ID" (its own attributes).
bool usable_port_name(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return s != "name" && s != "ID";
}

}  // namespace

// A ground name: "on(a,b)", or the bare head without arguments.
std::string leaf_name(const std::string& head, const std::vector<std::string>& args) {
  if (args.empty()) return head;
  std::size_t len = head.size() + 2;
  for (const auto& a : args) len += a.size() + 1;
  std::string out;
  out.reserve(len);
  out += head;
  out += '(';
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i) out += ',';
    out += args[i];
  }
  out += ')';
  return out;
}

// Ports of a predicate leaf: the slot types' names when they are distinct and usable
// (`<On block="a" support="b"/>` reads better than arg1/arg2), else arg1..argN.
std::vector<std::string> predicate_ports(const Domain& d, const Predicate& p) {
  std::vector<std::string> names;
  for (TypeId t : p.params) names.push_back(d.types[static_cast<std::size_t>(t)].name);
  bool ok = std::all_of(names.begin(), names.end(), usable_port_name);
  for (std::size_t i = 0; ok && i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j)
      if (names[i] == names[j]) ok = false;
  if (!ok)
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = "arg" + std::to_string(i + 1);
  return names;
}

std::vector<std::string> action_ports(const ActionTemplate& a) {
  std::vector<std::string> names = a.param_names;
  bool ok = std::all_of(names.begin(), names.end(), usable_port_name);
  if (!ok)
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = "arg" + std::to_string(i + 1);
  return names;
}

}  // namespace btforge::model::grounder
