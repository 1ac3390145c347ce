#pragma once
// The one tree representation shared by the planner, the GA and execution: a flat pre-order
// array. A subtree is the contiguous range [i, i + nodes[i].size), so crossover, mutation and
// the planner's substitutions are range splices and ticking walks the array.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "btforge/bt/ids.hpp"

namespace btforge::bt {

enum class NodeKind : std::uint8_t {
  Sequence,        // s(   memoryless: re-ticks from the first child
  Fallback,        // f(
  Parallel,        // p( / pM(   succeeds when >= M children succeed
  SequenceMemory,  // sm(  resumes from its running child
  FallbackMemory,  // fm(
  Condition,
  Action,
};

constexpr bool is_control(NodeKind k) { return k != NodeKind::Condition && k != NodeKind::Action; }
constexpr bool is_leaf(NodeKind k) { return !is_control(k); }

// Leaf ids index the Vocabulary's conditions (for Condition) or actions (for Action).
using LeafId = std::int32_t;

struct Node {
  NodeKind kind = NodeKind::Sequence;
  // Parallel: the success threshold M; 0 means "all children" (the `p(` token).
  // Leaves: unused (0).
  std::int32_t threshold = 0;
  LeafId leaf = -1;       // leaves only; -1 for control nodes
  std::int32_t size = 1;  // nodes in this subtree, itself included

  static Node control(NodeKind k, std::int32_t threshold = 0) { return Node{k, threshold, -1, 1}; }
  static Node condition(LeafId id) { return Node{NodeKind::Condition, 0, id, 1}; }
  static Node action(LeafId id) { return Node{NodeKind::Action, 0, id, 1}; }
  bool operator==(const Node& o) const {
    return kind == o.kind && threshold == o.threshold && leaf == o.leaf && size == o.size;
  }
  bool operator!=(const Node& o) const { return !(*this == o); }
};

class Tree {
 public:
  Tree() = default;
  // Takes nodes whose kinds, leaves and thresholds are set; computes sizes from `child_counts`
  // (one entry per node, 0 for leaves) in pre-order.
  static Tree from_preorder(std::vector<Node> nodes, const std::vector<std::int32_t>& child_counts);

  const std::vector<Node>& nodes() const { return nodes_; }
  std::size_t size() const { return nodes_.size(); }
  bool empty() const { return nodes_.empty(); }
  const Node& operator[](std::size_t i) const { return nodes_[i]; }
  // Node i as the int32 positions children() and parent() give (checked not negative).
  const Node& node(std::int32_t i) const { return nodes_[to_index(i)]; }

  // Children of node i, in order (indices into nodes()).
  std::vector<std::int32_t> children(std::int32_t i) const;
  std::int32_t child_count(std::int32_t i) const;
  // Parent index of node i, or -1 for the root. O(n).
  std::int32_t parent(std::int32_t i) const;
  // Depth of the tree: a single leaf has depth 1.
  std::int32_t depth() const;

  // The subtree rooted at i as a tree of its own.
  Tree subtree(std::int32_t i) const;
  // Replace the subtree rooted at i with `replacement`, fixing ancestor sizes.
  void replace_subtree(std::int32_t i, const Tree& replacement);
  // Insert `child` as the `position`-th child of control node i (position == child_count
  // appends).
  void insert_child(std::int32_t i, std::int32_t position, const Tree& child);
  // Remove the subtree rooted at i (not the root), fixing ancestor sizes.
  void erase_subtree(std::int32_t i);

  // Builds a control node over children.
  static Tree make_control(NodeKind kind, const std::vector<Tree>& children, std::int32_t threshold = 0);
  static Tree make_leaf(Node leaf);

  // Edits the node array in place, for the GA's genome-token mutations (btforge/ga/mutation.cpp), which
  // shift subtree ranges in ways no operation above expresses. Afterwards Parallel thresholds
  // are clamped (clamp_parallel_thresholds) and the result must be consistent
  // (structure_error()); when it is not, the tree is left as it was and false is returned.
  template <class Edit>
  bool edit_nodes(Edit&& edit) {
    std::vector<Node> saved = nodes_;
    edit(nodes_);
    clamp_parallel_thresholds();
    if (structure_error().empty()) return true;
    nodes_ = std::move(saved);
    return false;
  }
  // Lowers every Parallel threshold above its node's child count to that count (a removed
  // child must not leave `p3(` with two children).
  void clamp_parallel_thresholds();

  // Empty string when the structure is consistent (sizes add up, control nodes have at least
  // one child, leaves have ids, Parallel thresholds within 1..N); else the first problem found.
  std::string structure_error() const;

  bool operator==(const Tree& o) const { return nodes_ == o.nodes_; }
  bool operator!=(const Tree& o) const { return !(*this == o); }

 private:
  std::vector<Node> nodes_;
};

}  // namespace btforge::bt
