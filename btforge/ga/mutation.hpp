#pragma once
// The thesis's mutations on the flat tree. Each kind is a function of its own (tests call them on
// hand-made trees); mutate() draws add / delete / switch with p_add / p_delete / the rest, then a
// gene position in the genome text (nodes and up-nodes), then the new gene, and retries until the
// result is a valid tree different from the parent. None of them can produce an invalid tree:
// a kind that does not apply at a position returns false and leaves the tree unchanged.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "btforge/bt/tree.hpp"
#include "btforge/ga/genes.hpp"
#include "btforge/ga/rng.hpp"

namespace btforge::ga {

enum class MutationKind {
  AddLeaf,                   // a new leaf among a control node's children
  AddControl,                // a new control node adopts the node and its right siblings
  AddUpNode,                 // `)` before a node: it and its right siblings move up one level
  DeleteLeaf,                // a leaf that has siblings
  DeleteSoleLeafWithParent,  // a sole leaf child goes together with its parent
  DeleteControl,             // the parent adopts the deleted control node's children
  DeleteUpNode,              // a control node's `)` goes: it adopts its right siblings
  SwitchLeaf,                // a leaf becomes another leaf
  SwitchControlType,         // a control node becomes another kind (always for the root)
  SwitchLeafToControl,       // a leaf becomes a control node over itself and a new leaf
  SwitchControlToLeaf,       // a control node becomes a leaf; its children move to its parent
  // One step up in the grammar (MutationSettings::p_guarded, p_subtree): a whole sub-behaviour
  // at once, where the thesis's one-gene steps need two or three neutral steps in a row.
  InsertGuardedAction,  // control(c a): a random condition and a random action, anywhere
  ReplaceSubtree,       // a subtree (not the root) becomes a small random one
  // Whole subtrees at once (MutationSettings::p_prune): what a one-gene delete takes several
  // steps for, each of which must keep the goal.
  DeleteSubtree,  // a subtree goes whole (not the root; its parent keeps a child)
  HoistSubtree,   // a subtree takes its parent's place; the parent's other children go
};
constexpr int kMutationKinds = 15;
const char* to_string(MutationKind kind);

// Each returns true when it applied (the tree changed and is valid), false when the kind does not
// apply there (the tree is left as it was).
bool add_leaf(bt::Tree& tree, std::int32_t parent, std::int32_t position, bt::Node leaf);
// node == 0 wraps the whole tree in the new control node.
bool add_control(bt::Tree& tree, std::int32_t node, bt::Node control);
// `node` must not be a first child and its parent must not be the root.
bool add_up_node(bt::Tree& tree, std::int32_t node);
bool delete_leaf(bt::Tree& tree, std::int32_t node);
// When the parent is itself a sole child, the chain of sole children up to the first ancestor
// with siblings goes (a control node must keep a child); never the root.
bool delete_sole_leaf_with_parent(bt::Tree& tree, std::int32_t node);
// The root can be deleted only when it has exactly one child (which becomes the root).
bool delete_control(bt::Tree& tree, std::int32_t node);
// The inverse of add_up_node: `control` (not the root, not a last child) adopts its right
// siblings.
bool delete_up_node(bt::Tree& tree, std::int32_t control);
bool switch_leaf(bt::Tree& tree, std::int32_t node, bt::Node leaf);
bool switch_control_type(bt::Tree& tree, std::int32_t node, bt::Node control);
// As the thesis's string operator: an action becomes control(new_leaf, action); a condition
// becomes control(condition, new_leaf) (mutate() then draws an action as new_leaf).
bool switch_leaf_to_control(bt::Tree& tree, std::int32_t node, bt::Node control, bt::Node new_leaf);
// Not the root.
bool switch_control_to_leaf(bt::Tree& tree, std::int32_t node, bt::Node leaf);
// control(condition action) as child `position` of control node `parent`. Nothing of the action's
// declared preconditions or effects is used: the pair is drawn from the genes alone.
bool insert_guarded_action(bt::Tree& tree, std::int32_t parent, std::int32_t position, bt::Node control,
                           bt::Node condition, bt::Node action);
// Not the root.
bool replace_subtree(bt::Tree& tree, std::int32_t node, const bt::Tree& replacement);
// Not the root; the parent must keep another child.
bool delete_subtree(bt::Tree& tree, std::int32_t node);
// Not the root; a leaf never becomes the root.
bool hoist_subtree(bt::Tree& tree, std::int32_t node);

struct MutationSettings {
  double p_add = 0.4;
  double p_delete = 0.3;
  double p_control = 0.5;  // a new gene is a control node (else a leaf)
  double p_up_node = 0.1;  // an added/deleted gene is an up-node
  // Drawn before the thesis's add / delete / switch (which share the rest): a guarded action
  // inserted, a subtree replaced by a random one of 1 to subtree_length nodes. Both 0 draw
  // nothing, so a run with them off is the thesis's, draw for draw.
  double p_guarded = 0.0;
  double p_subtree = 0.0;
  int subtree_length = 4;
  // Drawn after those two (taking at most what they leave): a subtree deleted or hoisted into its
  // parent's place, half and half.
  // A planner's tree gets smaller by whole redundant branches (an alternative that never runs,
  // a guard the contract makes needless), each one step that keeps the goal.
  double p_prune = 0.0;
  // A third of the p_prune draws merge a Sequence under a Sequence (a Fallback under a Fallback)
  // into its parent: the same episodes with a node less.
  bool prune_flattens = false;
  // A guarded action becomes the root's first child with this probability (else a child of a
  // random control node at a random position): a Fallback root tries it before everything else,
  // so that is where a new behaviour takes over from the one that ended the episode.
  double p_front = 0.0;
  // With this probability a guarded action's condition is one that the parent tree's episode made
  // true (false at the start, true at the end: `made_true`), when there is one: the next step's
  // guard is often what the steps before it achieved. Reads the world's conditions only.
  double p_observed = 0.0;
  std::function<std::vector<bt::Node>(const bt::Tree&)> made_true;
  // A switched leaf keeps its kind (a condition stays a condition, an action an action).
  bool switch_same_kind = false;
  int attempts = 100;
};

struct Mutant {
  bt::Tree tree;
  MutationKind kind = MutationKind::SwitchLeaf;
  bool ok = false;  // false: no valid, different tree within `attempts` (tree == parent)
};

// `accept` (optional) may reject a candidate (e.g. one already in the population); a rejected
// candidate counts as a failed attempt.
Mutant mutate(const bt::Tree& parent, const GeneSet& genes, const MutationSettings& settings, Rng& rng,
              const std::function<bool(const bt::Tree&)>& accept = {});

// One mutation of the given kind at a random applicable position; nullopt when it applies
// nowhere in `parent`.
std::optional<bt::Tree> mutate_kind(const bt::Tree& parent, MutationKind kind, const GeneSet& genes, Rng& rng);

}  // namespace btforge::ga
