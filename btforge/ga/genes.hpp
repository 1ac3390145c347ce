#pragma once
// The genes a GA tree may be built from: the control nodes the configuration allows and every
// leaf of the domain's vocabulary (ground conditions and actions).
#include <string>
#include <vector>

#include "btforge/bt/tree.hpp"
#include "btforge/bt/vocabulary.hpp"
#include "btforge/ga/rng.hpp"

namespace btforge::ga {

struct GeneSet {
  std::vector<bt::Node> controls;    // control-node templates (Parallel with its threshold)
  std::vector<bt::Node> conditions;  // every condition leaf
  std::vector<bt::Node> actions;     // every action leaf

  // control_tokens: "s" "f" "p" "p2" "sm" "fm" (validated by ga::validate). Throws
  // std::invalid_argument on an unknown token or an empty vocabulary.
  static GeneSet from_vocabulary(const bt::Vocabulary& vocabulary, const std::vector<std::string>& control_tokens);

  std::size_t leaf_count() const { return conditions.size() + actions.size(); }
  // Uniform over all leaves (conditions and actions together), as the thesis draws them.
  bt::Node random_leaf(Rng& rng) const;
  bt::Node random_action(Rng& rng) const;
  // A condition leaf; a random leaf when the vocabulary has no conditions.
  bt::Node random_condition(Rng& rng) const;
  bt::Node random_control(Rng& rng) const;
  // A control template other than `current` (same kind and threshold counts as the same);
  // `current` itself when there is no other.
  bt::Node other_control(const bt::Node& current, Rng& rng) const;
  // A leaf other than `current`; `current` when the vocabulary has one leaf.
  bt::Node other_leaf(const bt::Node& current, Rng& rng) const;
  // A leaf of the same kind (condition or action) other than `current`; `current` when there is
  // none.
  bt::Node other_leaf_of_kind(const bt::Node& current, Rng& rng) const;
};

}  // namespace btforge::ga
