#pragma once
// The thesis's crossover: swap a random subtree (a single leaf up to a large subtree) of one
// parent with a random subtree of the other. In the flat tree both are contiguous ranges, so the
// swap is two range splices and can never break the structure (the parents' child counts do not
// change).
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>

#include "btforge/bt/tree.hpp"
#include "btforge/ga/rng.hpp"

namespace btforge::ga {

// The two offspring of swapping the subtree at `a` in `x` with the one at `b` in `y`.
std::pair<bt::Tree, bt::Tree> swap_subtrees(const bt::Tree& x, std::int32_t a, const bt::Tree& y, std::int32_t b);

// Crossover points are uniform over the non-root nodes (the whole tree for a one-node parent).
// `accept` (optional) may reject an offspring pair (e.g. identical to a parent); then other
// points are tried, up to `attempts` times. nullopt when no acceptable pair was found.
std::optional<std::pair<bt::Tree, bt::Tree>> crossover(
    const bt::Tree& x, const bt::Tree& y, Rng& rng, int attempts = 100,
    const std::function<bool(const bt::Tree&, const bt::Tree&)>& accept = {});

}  // namespace btforge::ga
