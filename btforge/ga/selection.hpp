#pragma once
// Parent selection over costs (lower is better).
#include <cstddef>
#include <vector>

#include "btforge/ga/config.hpp"
#include "btforge/ga/rng.hpp"

namespace btforge::ga {

// Knock-out tournament as in the thesis's code: shuffle, pad the bracket with byes up to
// count * 2^r entries, then pair neighbours and keep the better of each pair until `count`
// remain. Returns `count` distinct indices (the best individual always survives). When count
// exceeds the population, further brackets are run and their winners appended.
std::vector<std::size_t> tournament_selection(const std::vector<double>& costs, std::size_t count, Rng& rng);

// The `count` cheapest, cheapest first (ties: lower index first); repeats from the top when
// count exceeds the population.
std::vector<std::size_t> elitist_selection(const std::vector<double>& costs, std::size_t count);

std::vector<std::size_t> select_parents(SelectionMethod method, const std::vector<double>& costs, std::size_t count,
                                        Rng& rng);

}  // namespace btforge::ga
