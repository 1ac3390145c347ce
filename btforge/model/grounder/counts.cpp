// Counts that saturate instead of overflowing, and how many ground actions grounding every
// binding would create, checked against GroundLimits::max_ground_actions before anything is
// built. Part of the Grounder (btforge/model/grounder/grounder.hpp): the saturating helpers also serve
// layout.cpp's literal count; full_action_count and its check are called by run().
#include "btforge/model/grounder/grounder.hpp"

#include <limits>

namespace btforge::model::grounder {

namespace {

constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

}  // namespace

std::uint64_t mul_sat(std::uint64_t a, std::uint64_t b) {
  if (a == 0 || b == 0) return 0;
  if (a > kSaturated / b) return kSaturated;
  return a * b;
}
std::uint64_t add_sat(std::uint64_t a, std::uint64_t b) { return a > kSaturated - b ? kSaturated : a + b; }
std::string count_text(std::uint64_t n) {
  return n == kSaturated ? std::string("more than 18446744073709551615") : std::to_string(n);
}

std::uint64_t Grounder::full_action_count() const {
  std::uint64_t n = 0;
  for (const auto& a : d_.actions) {
    std::uint64_t c = 1;
    for (TypeId t : a.param_types) c = mul_sat(c, type_size(t));
    n = add_sat(n, c);
  }
  return n;
}

bool Grounder::check_full_action_count() {
  std::uint64_t n_actions = 0;
  std::size_t biggest = 0;
  std::uint64_t biggest_count = 0;
  for (std::size_t a = 0; a < d_.actions.size(); ++a) {
    std::uint64_t c = 1;
    for (TypeId t : d_.actions[a].param_types) c = mul_sat(c, type_size(t));
    n_actions = add_sat(n_actions, c);
    if (c > biggest_count) {
      biggest_count = c;
      biggest = a;
    }
  }
  if (n_actions > id_cap_)
    return fail(d_.actions[biggest].loc, "grounding would create " + count_text(n_actions) +
                                             " ground actions, more than the limit " + std::to_string(id_cap_) +
                                             " (--max-ground)");
  return true;
}

}  // namespace btforge::model::grounder
