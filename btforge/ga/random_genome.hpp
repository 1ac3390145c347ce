#pragma once
// The thesis's initial population: random genomes of a start length that begin with a control
// node and end closed by up-nodes; invalid ones are regenerated.
#include "btforge/bt/tree.hpp"
#include "btforge/ga/genes.hpp"
#include "btforge/ga/rng.hpp"

namespace btforge::ga {

struct RandomGenomeSettings {
  int length = 5;          // nodes (genes), up-nodes not counted; >= 2
  double p_control = 0.5;  // a gene is a control node rather than a leaf
  int attempts = 1000;     // regenerations before giving up
};

// A valid tree with exactly `length` nodes whose root is a control node. As in the thesis's
// generator, an up-node follows every action below the root (an action usually ends a
// sub-behaviour), and the tree is closed at the end. Throws std::runtime_error if no valid genome
// was found within `attempts` (impossible for length >= 2).
bt::Tree random_genome(const GeneSet& genes, const RandomGenomeSettings& settings, Rng& rng);

}  // namespace btforge::ga
