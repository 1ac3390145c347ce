#pragma once
// Names of the leaves a tree may use. `bt` knows no domain: the model fills a Vocabulary from a
// grounded domain (conditions = ground literals, actions = ground actions) and the codecs use it
// to turn names into LeafIds and back.
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "btforge/bt/tree.hpp"

namespace btforge::bt {

struct LeafInfo {
  std::string name;                     // ground name, e.g. "place(green,red)"
  std::string head;                     // template / predicate name, e.g. "place"
  std::vector<std::string> args;        // e.g. {"green", "red"}
  std::vector<std::string> port_names;  // one per arg, e.g. {"x", "s"}; used by the XML format
};

class Vocabulary {
 public:
  // Room for this many leaves in all, so adding them does not rehash (grounding adds thousands).
  void reserve(std::size_t conditions, std::size_t actions);
  LeafId add_condition(LeafInfo info);
  LeafId add_action(LeafInfo info);

  const std::vector<LeafInfo>& conditions() const { return conditions_; }
  const std::vector<LeafInfo>& actions() const { return actions_; }
  const LeafInfo& info(const Node& leaf) const {
    return leaf.kind == NodeKind::Condition ? conditions_[leaf.leaf] : actions_[leaf.leaf];
  }
  const std::string& name(const Node& leaf) const { return info(leaf).name; }

  // The leaf node for a ground name (whitespace-insensitive: "on(a, b)" == "on(a,b)").
  std::optional<Node> find(std::string_view name) const;

 private:
  std::vector<LeafInfo> conditions_;
  std::vector<LeafInfo> actions_;
  std::unordered_map<std::string, Node> by_name_;
};

// A condition that holds when a literal does not (a negative precondition) is spelt with this
// prefix in every format: "!locked(door)" in genome text, JSON and the XML name attribute (the
// XML element ID is "Not" + the positive ID). No predicate name can start with it.
constexpr char kNegationPrefix = '!';
// "!locked(door)" for "locked(door)".
std::string negated_leaf_name(std::string_view positive);

// "unknown leaf 'NAME' (...)": what the tree readers say of a name the vocabulary lacks, with the
// reason when NAME negates a condition the vocabulary has only positively.
std::string unknown_leaf_message(std::string_view name, const Vocabulary& vocabulary);

// Removes all whitespace: the canonical spelling of a ground name.
std::string canonical_leaf_name(std::string_view name);

}  // namespace btforge::bt
