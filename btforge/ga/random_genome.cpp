#include "btforge/ga/random_genome.hpp"

#include <stdexcept>
#include <vector>

#include "btforge/bt/ids.hpp"

namespace btforge::ga {

bt::Tree random_genome(const GeneSet& genes, const RandomGenomeSettings& settings, Rng& rng) {
  if (settings.length < 2) throw std::invalid_argument("random_genome: length must be at least 2");
  for (int attempt = 0; attempt < settings.attempts; ++attempt) {
    std::vector<bt::Node> nodes;
    bt::IdVector<std::int32_t, std::int32_t> child_counts;  // by tree position
    std::vector<std::int32_t> open;                         // unclosed control nodes
    nodes.push_back(genes.random_control(rng));
    child_counts.push_back(0);
    open.push_back(0);
    for (int k = 1; k < settings.length; ++k) {
      const bool control = rng.chance(settings.p_control);
      const bt::Node gene = control ? genes.random_control(rng) : genes.random_leaf(rng);
      ++child_counts[open.back()];
      nodes.push_back(gene);
      child_counts.push_back(0);
      if (control) {
        open.push_back(static_cast<std::int32_t>(nodes.size()) - 1);
      } else if (gene.kind == bt::NodeKind::Action && open.size() > 1) {
        open.pop_back();  // the up-node after an action
      }
    }
    // Closing up-nodes; a control node closed without a child makes the genome invalid.
    bool valid = true;
    for (std::int32_t c : open)
      if (child_counts[c] == 0) valid = false;
    if (!valid) continue;
    bt::Tree tree = bt::Tree::from_preorder(std::move(nodes), child_counts.vector());
    tree.clamp_parallel_thresholds();
    if (tree.structure_error().empty()) return tree;
  }
  throw std::runtime_error("random_genome: no valid genome within the attempt limit");
}

}  // namespace btforge::ga
