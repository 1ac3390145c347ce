#include "btforge/ga/genes.hpp"

#include <stdexcept>

#include "btforge/bt/genome.hpp"

namespace btforge::ga {
namespace {

bool same_control(const bt::Node& a, const bt::Node& b) { return a.kind == b.kind && a.threshold == b.threshold; }

bool same_leaf(const bt::Node& a, const bt::Node& b) { return a.kind == b.kind && a.leaf == b.leaf; }

}  // namespace

GeneSet GeneSet::from_vocabulary(const bt::Vocabulary& vocabulary, const std::vector<std::string>& control_tokens) {
  GeneSet g;
  for (const std::string& t : control_tokens) {
    bt::NodeKind kind;
    std::int32_t threshold;
    if (!bt::control_word(t, kind, threshold)) throw std::invalid_argument("unknown control node '" + t + "'");
    g.controls.push_back(bt::Node::control(kind, threshold));
  }
  if (g.controls.empty()) throw std::invalid_argument("no control nodes");
  for (std::size_t i = 0; i < vocabulary.conditions().size(); ++i)
    g.conditions.push_back(bt::Node::condition(static_cast<bt::LeafId>(i)));
  for (std::size_t i = 0; i < vocabulary.actions().size(); ++i)
    g.actions.push_back(bt::Node::action(static_cast<bt::LeafId>(i)));
  if (g.actions.empty()) throw std::invalid_argument("the vocabulary has no actions");
  return g;
}

bt::Node GeneSet::random_leaf(Rng& rng) const {
  const std::size_t k = rng.index_below(leaf_count());
  return k < conditions.size() ? conditions[k] : actions[k - conditions.size()];
}

bt::Node GeneSet::random_action(Rng& rng) const { return rng.pick(actions); }

bt::Node GeneSet::random_condition(Rng& rng) const {
  if (conditions.empty()) return random_leaf(rng);
  return rng.pick(conditions);
}

bt::Node GeneSet::random_control(Rng& rng) const { return rng.pick(controls); }

bt::Node GeneSet::other_control(const bt::Node& current, Rng& rng) const {
  std::vector<const bt::Node*> others;
  for (const auto& c : controls)
    if (!same_control(c, current)) others.push_back(&c);
  if (others.empty()) return current;
  return *rng.pick(others);
}

bt::Node GeneSet::other_leaf(const bt::Node& current, Rng& rng) const {
  if (leaf_count() < 2) return current;
  for (;;) {
    bt::Node n = random_leaf(rng);
    if (!same_leaf(n, current)) return n;
  }
}

bt::Node GeneSet::other_leaf_of_kind(const bt::Node& current, Rng& rng) const {
  const std::vector<bt::Node>& pool = current.kind == bt::NodeKind::Condition ? conditions : actions;
  if (pool.size() < 2) return current;
  for (;;) {
    const bt::Node& n = rng.pick(pool);
    if (!same_leaf(n, current)) return n;
  }
}

}  // namespace btforge::ga
