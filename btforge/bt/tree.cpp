#include "btforge/bt/tree.hpp"

#include <algorithm>
#include <stdexcept>

namespace btforge::bt {

Tree Tree::from_preorder(std::vector<Node> nodes, const std::vector<std::int32_t>& child_counts) {
  if (nodes.size() != child_counts.size()) throw std::invalid_argument("from_preorder: size mismatch");
  Tree t;
  t.nodes_ = std::move(nodes);
  // Sizes from the back: a node's size is 1 + the sizes of its next child_count siblings-in-line.
  std::vector<std::int32_t> stack;  // indices of finished subtrees, innermost last
  for (std::int32_t i = static_cast<std::int32_t>(t.nodes_.size()) - 1; i >= 0; --i) {
    std::int32_t size = 1;
    for (std::int32_t c = 0; c < child_counts[i]; ++c) {
      if (stack.empty()) throw std::invalid_argument("from_preorder: too few nodes for child counts");
      size += t.nodes_[stack.back()].size;
      stack.pop_back();
    }
    t.nodes_[i].size = size;
    stack.push_back(i);
  }
  if (stack.size() > 1) throw std::invalid_argument("from_preorder: more than one root");
  return t;
}

std::vector<std::int32_t> Tree::children(std::int32_t i) const {
  std::vector<std::int32_t> out;
  const std::int32_t end = i + nodes_[i].size;
  for (std::int32_t c = i + 1; c < end; c += nodes_[c].size) out.push_back(c);
  return out;
}

std::int32_t Tree::child_count(std::int32_t i) const {
  std::int32_t n = 0;
  const std::int32_t end = i + nodes_[i].size;
  for (std::int32_t c = i + 1; c < end; c += nodes_[c].size) ++n;
  return n;
}

std::int32_t Tree::parent(std::int32_t i) const {
  for (std::int32_t p = i - 1; p >= 0; --p)
    if (p + nodes_[p].size > i) return p;
  return -1;
}

std::int32_t Tree::depth() const {
  if (nodes_.empty()) return 0;
  std::int32_t best = 0;
  std::vector<std::int32_t> ends;  // subtree ends of the open ancestors
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(nodes_.size()); ++i) {
    while (!ends.empty() && ends.back() <= i) ends.pop_back();
    ends.push_back(i + nodes_[i].size);
    best = std::max(best, static_cast<std::int32_t>(ends.size()));
  }
  return best;
}

Tree Tree::subtree(std::int32_t i) const {
  Tree t;
  t.nodes_.assign(nodes_.begin() + i, nodes_.begin() + i + nodes_[i].size);
  return t;
}

void Tree::replace_subtree(std::int32_t i, const Tree& replacement) {
  const std::int32_t old_size = nodes_[i].size;
  const std::int32_t delta = static_cast<std::int32_t>(replacement.size()) - old_size;
  for (std::int32_t p = parent(i); p >= 0; p = parent(p)) nodes_[p].size += delta;
  nodes_.erase(nodes_.begin() + i, nodes_.begin() + i + old_size);
  nodes_.insert(nodes_.begin() + i, replacement.nodes_.begin(), replacement.nodes_.end());
}

void Tree::insert_child(std::int32_t i, std::int32_t position, const Tree& child) {
  std::int32_t at = i + 1;
  for (std::int32_t c = 0; c < position; ++c) at += nodes_[at].size;
  const auto delta = static_cast<std::int32_t>(child.size());
  for (std::int32_t p = i; p >= 0; p = parent(p)) nodes_[p].size += delta;
  nodes_.insert(nodes_.begin() + at, child.nodes_.begin(), child.nodes_.end());
}

void Tree::erase_subtree(std::int32_t i) {
  const std::int32_t size = nodes_[i].size;
  for (std::int32_t p = parent(i); p >= 0; p = parent(p)) nodes_[p].size -= size;
  nodes_.erase(nodes_.begin() + i, nodes_.begin() + i + size);
}

Tree Tree::make_control(NodeKind kind, const std::vector<Tree>& children, std::int32_t threshold) {
  Tree t;
  t.nodes_.push_back(Node::control(kind, threshold));
  for (const Tree& c : children) t.nodes_.insert(t.nodes_.end(), c.nodes_.begin(), c.nodes_.end());
  t.nodes_[0].size = static_cast<std::int32_t>(t.nodes_.size());
  return t;
}

Tree Tree::make_leaf(Node leaf) {
  Tree t;
  leaf.size = 1;
  t.nodes_.push_back(leaf);
  return t;
}

void Tree::clamp_parallel_thresholds() {
  const auto n = static_cast<std::int32_t>(nodes_.size());
  for (std::int32_t i = 0; i < n; ++i) {
    if (nodes_[i].kind != NodeKind::Parallel || nodes_[i].threshold == 0) continue;
    // Counted here, not with child_count(): after a raw edit (edit_nodes) the sizes may be
    // wrong, and a size of 0 must not loop; structure_error() rejects such a tree afterwards.
    std::int32_t children = 0;
    const std::int32_t end = std::min(n, i + nodes_[i].size);
    for (std::int32_t c = i + 1; c < end && nodes_[c].size > 0; c += nodes_[c].size) ++children;
    if (nodes_[i].threshold > children) nodes_[i].threshold = children;
  }
}

std::string Tree::structure_error() const {
  if (nodes_.empty()) return "empty tree";
  const auto n = static_cast<std::int32_t>(nodes_.size());
  if (nodes_[0].size != n) return "root size " + std::to_string(nodes_[0].size) + " != node count " + std::to_string(n);
  for (std::int32_t i = 0; i < n; ++i) {
    const Node& node = nodes_[i];
    const std::string at = "node " + std::to_string(i) + ": ";
    if (node.size < 1 || i + node.size > n) return at + "subtree size out of range";
    if (is_leaf(node.kind)) {
      if (node.size != 1) return at + "leaf with children";
      if (node.leaf < 0) return at + "leaf without id";
      continue;
    }
    if (node.size == 1) return at + "control node without children";
    std::int32_t children = 0;
    std::int32_t c = i + 1;
    const std::int32_t end = i + node.size;
    while (c < end) {
      ++children;
      if (nodes_[c].size < 1) return "node " + std::to_string(c) + ": subtree size out of range";
      if (c + nodes_[c].size > end) return at + "child overruns its parent";
      c += nodes_[c].size;
    }
    if (node.kind == NodeKind::Parallel && (node.threshold < 0 || node.threshold > children))
      return at + "parallel threshold " + std::to_string(node.threshold) + " not in 1.." + std::to_string(children);
  }
  return {};
}

}  // namespace btforge::bt
