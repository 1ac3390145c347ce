#include "btforge/ga/mutation.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "btforge/ga/random_genome.hpp"

namespace btforge::ga {
namespace {

using bt::Node;
using bt::Tree;

std::int32_t end_of(const Tree& t, std::int32_t i) { return i + t[i].size; }

// The ancestors of i, nearest first.
std::vector<std::int32_t> ancestors(const Tree& t, std::int32_t i) {
  std::vector<std::int32_t> out;
  for (std::int32_t p = t.parent(i); p >= 0; p = t.parent(p)) out.push_back(p);
  return out;
}

bool is_first_child(std::int32_t i, std::int32_t parent) { return i == parent + 1; }

bool is_last_child(const Tree& t, std::int32_t i, std::int32_t parent) { return end_of(t, i) == end_of(t, parent); }

// Position of i among its parent's children.
std::int32_t child_position(const Tree& t, std::int32_t i, std::int32_t parent) {
  std::int32_t k = 0;
  for (std::int32_t c = parent + 1; c < i; c += t[c].size) ++k;
  return k;
}

bool finish(Tree& tree, const Tree& before) {
  tree.clamp_parallel_thresholds();
  if (!tree.structure_error().empty() || tree == before) {
    tree = before;
    return false;
  }
  return true;
}

// One genome token: a node, or the up-node `)` that closes control node `node`.
struct Token {
  std::int32_t node;
  bool up;
};

std::vector<Token> tokens_of(const Tree& t) {
  std::vector<Token> out;
  std::vector<std::int32_t> open;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(t.size()); ++i) {
    while (!open.empty() && end_of(t, open.back()) <= i) {
      out.push_back({open.back(), true});
      open.pop_back();
    }
    out.push_back({i, false});
    if (bt::is_control(t[i].kind)) open.push_back(i);
  }
  while (!open.empty()) {
    out.push_back({open.back(), true});
    open.pop_back();
  }
  return out;
}

}  // namespace

const char* to_string(MutationKind kind) {
  switch (kind) {
    case MutationKind::AddLeaf: return "add_leaf";
    case MutationKind::AddControl: return "add_control";
    case MutationKind::AddUpNode: return "add_up_node";
    case MutationKind::DeleteLeaf: return "delete_leaf";
    case MutationKind::DeleteSoleLeafWithParent: return "delete_sole_leaf_with_parent";
    case MutationKind::DeleteControl: return "delete_control";
    case MutationKind::DeleteUpNode: return "delete_up_node";
    case MutationKind::SwitchLeaf: return "switch_leaf";
    case MutationKind::SwitchControlType: return "switch_control_type";
    case MutationKind::SwitchLeafToControl: return "switch_leaf_to_control";
    case MutationKind::SwitchControlToLeaf: return "switch_control_to_leaf";
    case MutationKind::InsertGuardedAction: return "insert_guarded_action";
    case MutationKind::ReplaceSubtree: return "replace_subtree";
    case MutationKind::DeleteSubtree: return "delete_subtree";
    case MutationKind::HoistSubtree: return "hoist_subtree";
  }
  return "?";
}

bool add_leaf(Tree& tree, std::int32_t parent, std::int32_t position, Node leaf) {
  if (parent < 0 || parent >= static_cast<std::int32_t>(tree.size()) || !bt::is_control(tree[parent].kind) ||
      !bt::is_leaf(leaf.kind))
    return false;
  if (position < 0 || position > tree.child_count(parent)) return false;
  const Tree before = tree;
  tree.insert_child(parent, position, Tree::make_leaf(leaf));
  return finish(tree, before);
}

bool add_control(Tree& tree, std::int32_t node, Node control) {
  if (node < 0 || node >= static_cast<std::int32_t>(tree.size()) || !bt::is_control(control.kind)) return false;
  const Tree before = tree;
  control.leaf = -1;
  if (node == 0) {
    control.size = static_cast<std::int32_t>(tree.size()) + 1;
    tree.edit_nodes([&](std::vector<Node>& nodes) { nodes.insert(nodes.begin(), control); });
    return finish(tree, before);
  }
  // The new node adopts `node` and its right siblings: in pre-order they already follow it, so
  // the splice is one insertion plus the sizes of the new node and of every ancestor.
  const std::int32_t parent = tree.parent(node);
  const std::vector<std::int32_t> up = ancestors(tree, node);
  control.size = end_of(tree, parent) - node + 1;
  tree.edit_nodes([&](std::vector<Node>& nodes) {
    for (std::int32_t a : up) nodes[a].size += 1;
    nodes.insert(nodes.begin() + node, control);
  });
  return finish(tree, before);
}

bool add_up_node(Tree& tree, std::int32_t node) {
  if (node <= 0 || node >= static_cast<std::int32_t>(tree.size())) return false;
  const std::int32_t parent = tree.parent(node);
  if (parent <= 0 || is_first_child(node, parent)) return false;
  const Tree before = tree;
  // The moved nodes stay where they are in pre-order; only the parent's range shrinks, so they
  // become the grandparent's children right after the parent.
  const std::int32_t moved = end_of(tree, parent) - node;
  tree.edit_nodes([&](std::vector<Node>& nodes) { nodes[parent].size -= moved; });
  return finish(tree, before);
}

bool delete_leaf(Tree& tree, std::int32_t node) {
  if (node <= 0 || node >= static_cast<std::int32_t>(tree.size()) || !bt::is_leaf(tree[node].kind)) return false;
  const std::int32_t parent = tree.parent(node);
  if (tree.child_count(parent) < 2) return false;
  const Tree before = tree;
  tree.erase_subtree(node);
  return finish(tree, before);
}

bool delete_sole_leaf_with_parent(Tree& tree, std::int32_t node) {
  if (node <= 0 || node >= static_cast<std::int32_t>(tree.size()) || !bt::is_leaf(tree[node].kind)) return false;
  std::int32_t doomed = tree.parent(node);
  if (tree.child_count(doomed) != 1) return false;
  while (doomed != 0 && tree.child_count(tree.parent(doomed)) == 1) doomed = tree.parent(doomed);
  if (doomed == 0) return false;
  const Tree before = tree;
  tree.erase_subtree(doomed);
  return finish(tree, before);
}

bool delete_control(Tree& tree, std::int32_t node) {
  if (node < 0 || node >= static_cast<std::int32_t>(tree.size()) || !bt::is_control(tree[node].kind)) return false;
  const Tree before = tree;
  if (node == 0) {
    if (tree.child_count(0) != 1) return false;
    tree = tree.subtree(1);
    return finish(tree, before);
  }
  // The children stay in place in pre-order and become the parent's.
  const std::vector<std::int32_t> up = ancestors(tree, node);
  tree.edit_nodes([&](std::vector<Node>& nodes) {
    for (std::int32_t a : up) nodes[a].size -= 1;
    nodes.erase(nodes.begin() + node);
  });
  return finish(tree, before);
}

bool delete_up_node(Tree& tree, std::int32_t control) {
  if (control <= 0 || control >= static_cast<std::int32_t>(tree.size()) || !bt::is_control(tree[control].kind))
    return false;
  const std::int32_t parent = tree.parent(control);
  if (is_last_child(tree, control, parent)) return false;
  const Tree before = tree;
  const std::int32_t adopted = end_of(tree, parent) - end_of(tree, control);
  tree.edit_nodes([&](std::vector<Node>& nodes) { nodes[control].size += adopted; });
  return finish(tree, before);
}

bool switch_leaf(Tree& tree, std::int32_t node, Node leaf) {
  if (node < 0 || node >= static_cast<std::int32_t>(tree.size()) || !bt::is_leaf(tree[node].kind) ||
      !bt::is_leaf(leaf.kind))
    return false;
  const Tree before = tree;
  leaf.size = 1;
  leaf.threshold = 0;
  tree.edit_nodes([&](std::vector<Node>& nodes) { nodes[node] = leaf; });
  return finish(tree, before);
}

bool switch_control_type(Tree& tree, std::int32_t node, Node control) {
  if (node < 0 || node >= static_cast<std::int32_t>(tree.size()) || !bt::is_control(tree[node].kind) ||
      !bt::is_control(control.kind))
    return false;
  const Tree before = tree;
  tree.edit_nodes([&](std::vector<Node>& nodes) {
    nodes[node].kind = control.kind;
    nodes[node].threshold = control.kind == bt::NodeKind::Parallel ? control.threshold : 0;
  });
  return finish(tree, before);
}

bool switch_leaf_to_control(Tree& tree, std::int32_t node, Node control, Node new_leaf) {
  if (node < 0 || node >= static_cast<std::int32_t>(tree.size()) || !bt::is_leaf(tree[node].kind) ||
      !bt::is_control(control.kind) || !bt::is_leaf(new_leaf.kind))
    return false;
  const Tree before = tree;
  const Node old = tree[node];
  std::vector<Tree> children;
  if (old.kind == bt::NodeKind::Action) {
    children = {Tree::make_leaf(new_leaf), Tree::make_leaf(old)};
  } else {
    children = {Tree::make_leaf(old), Tree::make_leaf(new_leaf)};
  }
  control.leaf = -1;
  tree.replace_subtree(node, Tree::make_control(control.kind, children, control.threshold));
  return finish(tree, before);
}

bool switch_control_to_leaf(Tree& tree, std::int32_t node, Node leaf) {
  if (node <= 0 || node >= static_cast<std::int32_t>(tree.size()) || !bt::is_control(tree[node].kind) ||
      !bt::is_leaf(leaf.kind))
    return false;
  const Tree before = tree;
  // The children follow the new leaf in pre-order and so become its siblings, in order.
  leaf.size = 1;
  leaf.threshold = 0;
  tree.edit_nodes([&](std::vector<Node>& nodes) { nodes[node] = leaf; });
  return finish(tree, before);
}

bool insert_guarded_action(Tree& tree, std::int32_t parent, std::int32_t position, Node control, Node condition,
                           Node action) {
  if (parent < 0 || parent >= static_cast<std::int32_t>(tree.size()) || !bt::is_control(tree[parent].kind) ||
      !bt::is_control(control.kind) || !bt::is_leaf(condition.kind) || action.kind != bt::NodeKind::Action)
    return false;
  if (position < 0 || position > tree.child_count(parent)) return false;
  const Tree before = tree;
  tree.insert_child(
      parent, position,
      Tree::make_control(control.kind, {Tree::make_leaf(condition), Tree::make_leaf(action)}, control.threshold));
  return finish(tree, before);
}

bool replace_subtree(Tree& tree, std::int32_t node, const Tree& replacement) {
  if (node <= 0 || node >= static_cast<std::int32_t>(tree.size()) || replacement.empty()) return false;
  const Tree before = tree;
  tree.replace_subtree(node, replacement);
  return finish(tree, before);
}

bool delete_subtree(Tree& tree, std::int32_t node) {
  if (node <= 0 || node >= static_cast<std::int32_t>(tree.size())) return false;
  if (tree.child_count(tree.parent(node)) < 2) return false;
  const Tree before = tree;
  tree.erase_subtree(node);
  return finish(tree, before);
}

bool hoist_subtree(Tree& tree, std::int32_t node) {
  if (node <= 0 || node >= static_cast<std::int32_t>(tree.size())) return false;
  const std::int32_t parent = tree.parent(node);
  if (parent == 0 && !bt::is_control(tree[node].kind)) return false;
  const Tree before = tree;
  Tree moved = tree.subtree(node);
  if (parent == 0)
    tree = std::move(moved);
  else
    tree.replace_subtree(parent, moved);
  return finish(tree, before);
}

namespace {

enum class Op { Add, Delete, Switch };

std::vector<std::int32_t> control_nodes_of(const Tree& t) {
  std::vector<std::int32_t> out;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(t.size()); ++i)
    if (bt::is_control(t[i].kind)) out.push_back(i);
  return out;
}

// The pair's control alternates with its parent's, as behaviour trees nest them: under a
// Fallback a Sequence s(c a) (a runs only where c holds), under a Sequence a Fallback f(c a) (a
// runs until c holds). A pair of the parent's own kind would merge into it (s(x s(c a)) is
// s(x c a)), so drawing it would waste half of the draws. Random when the genes have no other.
Node alternate_control(const Node& parent, const GeneSet& genes, Rng& rng) {
  const bt::NodeKind want = parent.kind == bt::NodeKind::Fallback || parent.kind == bt::NodeKind::FallbackMemory
                                ? bt::NodeKind::Sequence
                                : bt::NodeKind::Fallback;
  for (const Node& c : genes.controls)
    if (c.kind == want) return c;
  return genes.random_control(rng);
}

bool guarded_at_random(Tree& t, const GeneSet& genes, const MutationSettings& s, Rng& rng) {
  const std::vector<std::int32_t> controls = control_nodes_of(t);
  if (controls.empty()) return false;
  const bool front = s.p_front > 0.0 && rng.chance(s.p_front);
  const std::int32_t parent = front ? 0 : rng.pick(controls);
  const auto position =
      front ? 0 : static_cast<std::int32_t>(rng.below(static_cast<std::uint64_t>(t.child_count(parent)) + 1));
  const Node control = alternate_control(t[parent], genes, rng);
  Node condition;
  std::vector<Node> observed;
  if (s.p_observed > 0.0 && s.made_true && rng.chance(s.p_observed)) observed = s.made_true(t);
  condition = observed.empty() ? genes.random_condition(rng) : rng.pick(observed);
  return insert_guarded_action(t, parent, position, control, condition, genes.random_action(rng));
}

Tree random_subtree(const GeneSet& genes, int max_length, Rng& rng) {
  const int length = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(std::max(1, max_length))));
  if (length == 1) return Tree::make_leaf(genes.random_leaf(rng));
  return random_genome(genes, {length, 0.5, 1000}, rng);
}

bool subtree_at_random(Tree& t, const GeneSet& genes, int max_length, Rng& rng) {
  if (t.size() < 2) return false;
  const auto node = static_cast<std::int32_t>(1 + rng.below(t.size() - 1));
  return replace_subtree(t, node, random_subtree(genes, max_length, rng));
}

// A Sequence directly under a Sequence, or a Fallback under a Fallback, ticks its children as
// the parent would tick them in its place, so merging it into the parent (DeleteControl) keeps
// every episode and saves a node. Nodes with memory or a threshold keep their own state: not
// these.
std::vector<std::int32_t> nested_same_kind(const Tree& t) {
  std::vector<std::int32_t> out;
  for (std::int32_t i = 1; i < static_cast<std::int32_t>(t.size()); ++i) {
    const bt::NodeKind k = t[i].kind;
    if ((k == bt::NodeKind::Sequence || k == bt::NodeKind::Fallback) && t[t.parent(i)].kind == k) out.push_back(i);
  }
  return out;
}

std::optional<MutationKind> prune_at_random(Tree& t, Rng& rng, bool flatten) {
  if (t.size() < 2) return std::nullopt;
  if (flatten && rng.chance(1.0 / 3.0)) {
    const std::vector<std::int32_t> nested = nested_same_kind(t);
    if (nested.empty() || !delete_control(t, rng.pick(nested))) return std::nullopt;
    return MutationKind::DeleteControl;
  }
  const auto node = static_cast<std::int32_t>(1 + rng.below(t.size() - 1));
  if (rng.chance(0.5)) {
    if (!delete_subtree(t, node)) return std::nullopt;
    return MutationKind::DeleteSubtree;
  }
  if (!hoist_subtree(t, node)) return std::nullopt;
  return MutationKind::HoistSubtree;
}

// Applies operation `op` at genome token `tok` with freshly drawn genes. Returns the kind tried,
// or nullopt when nothing applies at that token.
std::optional<MutationKind> apply_at(Tree& t, Op op, const Token& tok, const GeneSet& genes, const MutationSettings& s,
                                     Rng& rng) {
  const std::int32_t i = tok.node;
  switch (op) {
    case Op::Add: {
      if (rng.chance(s.p_up_node)) {
        // `)` inserted before token `tok`.
        std::int32_t target = i;
        if (tok.up) {
          // Before the closing of i: i closes, and its own closing then ends i's parent early.
          if (i == 0) return std::nullopt;
          const std::int32_t next = end_of(t, i);
          if (next >= end_of(t, t.parent(i))) return std::nullopt;
          target = next;
        }
        if (!add_up_node(t, target)) return std::nullopt;
        return MutationKind::AddUpNode;
      }
      if (rng.chance(s.p_control)) {
        if (tok.up) return std::nullopt;  // nothing to its right to adopt
        if (!add_control(t, i, genes.random_control(rng))) return std::nullopt;
        return MutationKind::AddControl;
      }
      const Node leaf = genes.random_leaf(rng);
      if (tok.up) {
        if (!add_leaf(t, i, t.child_count(i), leaf)) return std::nullopt;
      } else {
        if (i == 0) return std::nullopt;  // nothing goes before the root
        const std::int32_t p = t.parent(i);
        if (!add_leaf(t, p, child_position(t, i, p), leaf)) return std::nullopt;
      }
      return MutationKind::AddLeaf;
    }
    case Op::Delete: {
      if (tok.up) {
        if (!delete_up_node(t, i)) return std::nullopt;
        return MutationKind::DeleteUpNode;
      }
      if (bt::is_control(t[i].kind)) {
        if (!delete_control(t, i)) return std::nullopt;
        return MutationKind::DeleteControl;
      }
      if (i == 0) return std::nullopt;
      if (t.child_count(t.parent(i)) >= 2) {
        if (!delete_leaf(t, i)) return std::nullopt;
        return MutationKind::DeleteLeaf;
      }
      if (!delete_sole_leaf_with_parent(t, i)) return std::nullopt;
      return MutationKind::DeleteSoleLeafWithParent;
    }
    case Op::Switch: {
      if (tok.up) return std::nullopt;
      if (bt::is_control(t[i].kind)) {
        // The root is always switched to another control type: a leaf root would be a 1-node tree.
        if (i == 0 || rng.chance(s.p_control)) {
          if (!switch_control_type(t, i, genes.other_control(t[i], rng))) return std::nullopt;
          return MutationKind::SwitchControlType;
        }
        if (!switch_control_to_leaf(t, i, genes.random_leaf(rng))) return std::nullopt;
        return MutationKind::SwitchControlToLeaf;
      }
      if (rng.chance(s.p_control)) {
        const Node extra = t[i].kind == bt::NodeKind::Condition ? genes.random_action(rng) : genes.random_leaf(rng);
        if (!switch_leaf_to_control(t, i, genes.random_control(rng), extra)) return std::nullopt;
        return MutationKind::SwitchLeafToControl;
      }
      const Node other = s.switch_same_kind ? genes.other_leaf_of_kind(t[i], rng) : genes.other_leaf(t[i], rng);
      if (!switch_leaf(t, i, other)) return std::nullopt;
      return MutationKind::SwitchLeaf;
    }
  }
  return std::nullopt;
}

}  // namespace

Mutant mutate(const Tree& parent, const GeneSet& genes, const MutationSettings& settings, Rng& rng,
              const std::function<bool(const Tree&)>& accept) {
  Mutant out;
  out.tree = parent;
  if (parent.empty()) return out;
  const std::vector<Token> tokens = tokens_of(parent);
  // p_prune takes at most what the other two leave.
  const double p_grammar = std::min(1.0, settings.p_guarded + settings.p_subtree + settings.p_prune);
  for (int attempt = 0; attempt < settings.attempts; ++attempt) {
    Tree candidate = parent;
    std::optional<MutationKind> kind;
    const double g = p_grammar > 0.0 ? rng.uniform() : 1.0;
    if (g < settings.p_guarded) {
      if (guarded_at_random(candidate, genes, settings, rng)) kind = MutationKind::InsertGuardedAction;
    } else if (g < settings.p_guarded + settings.p_subtree) {
      if (subtree_at_random(candidate, genes, settings.subtree_length, rng)) kind = MutationKind::ReplaceSubtree;
    } else if (g < p_grammar) {
      kind = prune_at_random(candidate, rng, settings.prune_flattens);
    } else {
      const double r = rng.uniform();
      const Op op =
          r < settings.p_delete ? Op::Delete : (r < settings.p_delete + settings.p_add ? Op::Add : Op::Switch);
      const Token tok = rng.pick(tokens);
      kind = apply_at(candidate, op, tok, genes, settings, rng);
    }
    if (!kind) continue;
    if (accept && !accept(candidate)) continue;
    out.tree = std::move(candidate);
    out.kind = *kind;
    out.ok = true;
    return out;
  }
  return out;
}

std::optional<Tree> mutate_kind(const Tree& parent, MutationKind kind, const GeneSet& genes, Rng& rng) {
  std::vector<std::int32_t> order(parent.size());
  std::iota(order.begin(), order.end(), 0);
  rng.shuffle(order);
  for (std::int32_t i : order) {
    Tree t = parent;
    bool applied = false;
    switch (kind) {
      case MutationKind::AddLeaf:
        if (bt::is_control(t[i].kind))
          applied = add_leaf(t, i, static_cast<std::int32_t>(rng.below(t.child_count(i) + 1)), genes.random_leaf(rng));
        break;
      case MutationKind::AddControl: applied = add_control(t, i, genes.random_control(rng)); break;
      case MutationKind::AddUpNode: applied = add_up_node(t, i); break;
      case MutationKind::DeleteLeaf: applied = delete_leaf(t, i); break;
      case MutationKind::DeleteSoleLeafWithParent: applied = delete_sole_leaf_with_parent(t, i); break;
      case MutationKind::DeleteControl: applied = delete_control(t, i); break;
      case MutationKind::DeleteUpNode: applied = delete_up_node(t, i); break;
      case MutationKind::SwitchLeaf:
        if (bt::is_leaf(t[i].kind)) applied = switch_leaf(t, i, genes.other_leaf(t[i], rng));
        break;
      case MutationKind::SwitchControlType:
        if (bt::is_control(t[i].kind)) applied = switch_control_type(t, i, genes.other_control(t[i], rng));
        break;
      case MutationKind::SwitchLeafToControl:
        if (bt::is_leaf(t[i].kind))
          applied = switch_leaf_to_control(
              t, i, genes.random_control(rng),
              t[i].kind == bt::NodeKind::Condition ? genes.random_action(rng) : genes.random_leaf(rng));
        break;
      case MutationKind::SwitchControlToLeaf: applied = switch_control_to_leaf(t, i, genes.random_leaf(rng)); break;
      case MutationKind::InsertGuardedAction:
        if (bt::is_control(t[i].kind))
          applied =
              insert_guarded_action(t, i, static_cast<std::int32_t>(rng.below(t.child_count(i) + 1)),
                                    genes.random_control(rng), genes.random_condition(rng), genes.random_action(rng));
        break;
      case MutationKind::ReplaceSubtree: applied = replace_subtree(t, i, random_subtree(genes, 4, rng)); break;
      case MutationKind::DeleteSubtree: applied = delete_subtree(t, i); break;
      case MutationKind::HoistSubtree: applied = hoist_subtree(t, i); break;
    }
    if (applied) return t;
  }
  return std::nullopt;
}

}  // namespace btforge::ga
