#pragma once
// Random valid trees for property tests. Header-only so other test folders can reuse it:
//   #include "tests/bt/random_tree.hpp"
// Everything takes the generator explicitly (fixed seeds in tests, no global randomness).
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "btforge/bt/tree.hpp"
#include "btforge/bt/vocabulary.hpp"

namespace btforge::bt::testing {

struct RandomTreeLimits {
  std::int32_t max_depth = 6;     // a single leaf has depth 1
  std::int32_t max_children = 4;  // per control node
  std::int32_t max_nodes = 60;    // soft cap: once reached, only leaves are added
  double leaf_probability = 0.4;  // below the root, chance that a node is a leaf
};

inline LeafInfo make_leaf_info(const std::string& head, const std::vector<std::string>& args,
                               const std::vector<std::string>& ports) {
  LeafInfo info;
  info.head = head;
  info.args = args;
  info.port_names = ports;
  info.name = head;
  if (!args.empty()) {
    info.name += '(';
    for (std::size_t k = 0; k < args.size(); ++k) info.name += (k ? "," : "") + args[k];
    info.name += ')';
  }
  return info;
}

// A small blocks-world vocabulary plus names that stress the formats: a head that is a BT.CPP
// built-in ("sequence"), heads that CamelCase to the same ID ("hand_empty", "handEmpty"), a
// port called "name" (reserved by BT.CPP), a port starting with a digit, a head with '-' and
// '.', a leaf without arguments, and a condition and an action with the same ID.
inline Vocabulary make_test_vocabulary() {
  Vocabulary v;
  const std::vector<std::string> blocks = {"a", "b", "c"};
  const std::vector<std::string> supports = {"a", "b", "c", "table"};
  v.add_condition(make_leaf_info("hand_empty", {}, {}));
  v.add_condition(make_leaf_info("handEmpty", {}, {}));
  for (const auto& x : blocks) v.add_condition(make_leaf_info("holding", {x}, {"x"}));
  for (const auto& s : supports) v.add_condition(make_leaf_info("clear", {s}, {"s"}));
  for (const auto& x : blocks)
    for (const auto& s : supports)
      if (x != s) v.add_condition(make_leaf_info("on", {x, s}, {"x", "s"}));
  v.add_condition(make_leaf_info("sequence", {"a"}, {"name"}));
  v.add_condition(make_leaf_info("at.spot-1", {"a", "b"}, {"1st", "ID"}));
  v.add_condition(make_leaf_info("Pick", {"a"}, {"x"}));  // CamelCases like the action below
  for (const auto& x : blocks)
    for (const auto& s : supports)
      if (x != s) {
        v.add_action(make_leaf_info("pick", {x, s}, {"x", "s"}));
        v.add_action(make_leaf_info("place", {x, s}, {"x", "s"}));
      }
  v.add_action(make_leaf_info("press", {"b", "a"}, {"top", "bottom"}));
  v.add_action(make_leaf_info("wait", {}, {}));
  v.add_action(make_leaf_info("move_to", {"a", "b"}, {"from", "from"}));  // duplicate port names
  return v;
}

inline Node random_leaf(std::mt19937_64& rng, const Vocabulary& vocabulary) {
  const auto conditions = static_cast<std::int64_t>(vocabulary.conditions().size());
  const auto actions = static_cast<std::int64_t>(vocabulary.actions().size());
  std::uniform_int_distribution<std::int64_t> pick(0, conditions + actions - 1);
  const std::int64_t k = pick(rng);
  return k < conditions ? Node::condition(static_cast<LeafId>(k)) : Node::action(static_cast<LeafId>(k - conditions));
}

namespace detail {
inline Tree random_subtree(std::mt19937_64& rng, const Vocabulary& vocabulary, const RandomTreeLimits& limits,
                           std::int32_t depth, std::int32_t& budget) {
  std::bernoulli_distribution leaf_coin(limits.leaf_probability);
  --budget;
  const bool leaf = depth >= limits.max_depth || budget <= 0 || (depth > 1 && leaf_coin(rng));
  if (leaf) return Tree::make_leaf(random_leaf(rng, vocabulary));
  static constexpr NodeKind kinds[] = {NodeKind::Sequence, NodeKind::Fallback, NodeKind::Parallel,
                                       NodeKind::SequenceMemory, NodeKind::FallbackMemory};
  std::uniform_int_distribution<int> kind_pick(0, 4);
  const NodeKind kind = kinds[kind_pick(rng)];
  std::uniform_int_distribution<std::int32_t> count_pick(1, std::max<std::int32_t>(1, limits.max_children));
  const std::int32_t count = count_pick(rng);
  std::vector<Tree> children;
  for (std::int32_t c = 0; c < count; ++c)
    children.push_back(random_subtree(rng, vocabulary, limits, depth + 1, budget));
  std::int32_t threshold = 0;
  if (kind == NodeKind::Parallel) {
    std::uniform_int_distribution<std::int32_t> m_pick(0, count);  // 0: `p(`, all children
    threshold = m_pick(rng);
  }
  return Tree::make_control(kind, children, threshold);
}
}  // namespace detail

// A random tree that passes Tree::structure_error(). The root is a control node unless
// max_depth is 1.
inline Tree random_tree(std::mt19937_64& rng, const Vocabulary& vocabulary, const RandomTreeLimits& limits = {}) {
  std::int32_t budget = limits.max_nodes;
  return detail::random_subtree(rng, vocabulary, limits, 1, budget);
}

}  // namespace btforge::bt::testing
