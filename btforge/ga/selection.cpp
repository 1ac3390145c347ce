#include "btforge/ga/selection.hpp"

#include <algorithm>
#include <numeric>

namespace btforge::ga {
namespace {

constexpr std::size_t kBye = static_cast<std::size_t>(-1);

std::vector<std::size_t> one_bracket(const std::vector<double>& costs, std::size_t count, Rng& rng) {
  std::vector<std::size_t> entries(costs.size());
  std::iota(entries.begin(), entries.end(), std::size_t{0});
  rng.shuffle(entries);
  std::size_t bracket = count;
  while (bracket < entries.size()) bracket *= 2;
  // Byes go to every other slot from the front, so each bye meets a real entry.
  const std::size_t byes = bracket - entries.size();
  for (std::size_t k = 0; k < byes; ++k) entries.insert(entries.begin() + static_cast<std::ptrdiff_t>(2 * k), kBye);
  while (entries.size() > count) {
    std::vector<std::size_t> next;
    next.reserve(entries.size() / 2);
    for (std::size_t k = 0; k + 1 < entries.size(); k += 2) {
      const std::size_t a = entries[k], b = entries[k + 1];
      if (a == kBye)
        next.push_back(b);
      else if (b == kBye)
        next.push_back(a);
      else
        next.push_back(costs[b] < costs[a] ? b : a);
    }
    entries = std::move(next);
  }
  return entries;
}

}  // namespace

std::vector<std::size_t> tournament_selection(const std::vector<double>& costs, std::size_t count, Rng& rng) {
  std::vector<std::size_t> out;
  if (costs.empty() || count == 0) return out;
  while (out.size() < count) {
    const std::size_t want = std::min(count - out.size(), costs.size());
    for (std::size_t w : one_bracket(costs, want, rng)) out.push_back(w);
  }
  return out;
}

std::vector<std::size_t> elitist_selection(const std::vector<double>& costs, std::size_t count) {
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] < costs[b]; });
  std::vector<std::size_t> out;
  if (order.empty()) return out;
  for (std::size_t k = 0; k < count; ++k) out.push_back(order[k % order.size()]);
  return out;
}

std::vector<std::size_t> select_parents(SelectionMethod method, const std::vector<double>& costs, std::size_t count,
                                        Rng& rng) {
  if (method == SelectionMethod::Elitist) return elitist_selection(costs, count);
  return tournament_selection(costs, count, rng);
}

}  // namespace btforge::ga
