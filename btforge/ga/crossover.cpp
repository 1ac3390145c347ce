#include "btforge/ga/crossover.hpp"

namespace btforge::ga {

std::pair<bt::Tree, bt::Tree> swap_subtrees(const bt::Tree& x, std::int32_t a, const bt::Tree& y, std::int32_t b) {
  const bt::Tree from_x = x.subtree(a);
  const bt::Tree from_y = y.subtree(b);
  bt::Tree first = x;
  bt::Tree second = y;
  first.replace_subtree(a, from_y);
  second.replace_subtree(b, from_x);
  return {std::move(first), std::move(second)};
}

namespace {
std::int32_t crossover_point(const bt::Tree& t, Rng& rng) {
  if (t.size() <= 1) return 0;
  return static_cast<std::int32_t>(1 + rng.below(t.size() - 1));
}
}  // namespace

std::optional<std::pair<bt::Tree, bt::Tree>> crossover(
    const bt::Tree& x, const bt::Tree& y, Rng& rng, int attempts,
    const std::function<bool(const bt::Tree&, const bt::Tree&)>& accept) {
  if (x.empty() || y.empty()) return std::nullopt;
  for (int attempt = 0; attempt < attempts; ++attempt) {
    const std::int32_t a = crossover_point(x, rng);
    const std::int32_t b = crossover_point(y, rng);
    auto offspring = swap_subtrees(x, a, y, b);
    if (!offspring.first.structure_error().empty() || !offspring.second.structure_error().empty()) continue;
    if (accept && !accept(offspring.first, offspring.second)) continue;
    return offspring;
  }
  return std::nullopt;
}

}  // namespace btforge::ga
