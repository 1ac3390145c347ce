#pragma once
// A seeded random Blocksworld generator (4-operator domain: pickup, putdown, stack, unstack) for
// the planner's tests and benchmarks. Header-only so bench/planner can use it too.
//
// A random state: the blocks in a random order, each one put on the previous one with
// probability 3/4 or on the table otherwise (towers of about four blocks). Init and goal are
// drawn independently; the goal lists on(x,y) atoms only, like the IPC-2000 Blocksworld track
// (where a tower's bottom block ends up does not matter). Deterministic for a seed on every
// platform: it uses std::mt19937_64's raw output, not the library's distributions.
#include <cstdint>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "btforge/bt/ids.hpp"

namespace btforge::planner::testing {

struct BlocksworldState {
  // below[i]: index of the block that block i stands on, or -1 for the table.
  std::vector<int> below;
};

inline std::uint64_t bounded(std::mt19937_64& rng, std::uint64_t n) { return rng() % n; }

// A block goes on the table with probability 1/table_one_in (4: towers of about four blocks;
// 12: a few tall towers, closer to the IPC-2000 instances' uniformly random states).
inline BlocksworldState random_blocksworld_state(int blocks, std::mt19937_64& rng, std::uint64_t table_one_in = 4) {
  std::vector<int> order(static_cast<std::size_t>(blocks));  // order[k]: the block at position k
  std::iota(order.begin(), order.end(), 0);
  for (std::size_t i = order.size(); i-- > 1;) std::swap(order[i], order[bounded(rng, i + 1)]);
  BlocksworldState s;
  s.below.assign(order.size(), -1);
  for (std::size_t k = 1; k < order.size(); ++k)
    if (bounded(rng, table_one_in) != 0) s.below[bt::to_index(order[k])] = order[k - 1];
  return s;
}

inline std::string block_name(int i) { return "b" + std::to_string(i + 1); }

// The init and goal states of instance (blocks, seed); the goal's table entries mean "anywhere".
inline std::pair<BlocksworldState, BlocksworldState> blocksworld_instance(int blocks, std::uint64_t seed,
                                                                          std::uint64_t table_one_in = 4) {
  std::mt19937_64 rng(seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(blocks));
  BlocksworldState init = random_blocksworld_state(blocks, rng, table_one_in);
  BlocksworldState goal = random_blocksworld_state(blocks, rng, table_one_in);
  bool any = false;
  for (int b : goal.below) any = any || b >= 0;
  if (!any && blocks > 1) goal.below[0] = 1;  // at least one on(x,y) goal
  return {std::move(init), std::move(goal)};
}

// The YAML text of a random instance with `blocks` blocks (4..50 and beyond).
inline std::string blocksworld_yaml(int blocks, std::uint64_t seed, std::uint64_t table_one_in = 4) {
  const auto [init, goal] = blocksworld_instance(blocks, seed, table_one_in);
  std::string y;
  y += "# Random Blocksworld, " + std::to_string(blocks) + " blocks, seed " + std::to_string(seed) + "\n";
  y += "domain: blocksworld_" + std::to_string(blocks) + "_" + std::to_string(seed) + "\n";
  y += "types:\n  block: [";
  for (int i = 0; i < blocks; ++i) y += (i ? ", " : "") + block_name(i);
  y += "]\n";
  y += R"(predicates:
  on: [block, block]
  ontable: [block]
  clear: [block]
  holding: [block]
  hand_empty: []
actions:
  pickup:
    params: {x: block}
    pre: [hand_empty, clear(x), ontable(x)]
    add: [holding(x)]
    del: [hand_empty, clear(x), ontable(x)]
  putdown:
    params: {x: block}
    pre: [holding(x)]
    add: [ontable(x), clear(x), hand_empty]
    del: [holding(x)]
  stack:
    params: {x: block, y: block}
    pre: [holding(x), clear(y)]
    add: [on(x, y), clear(x), hand_empty]
    del: [holding(x), clear(y)]
  unstack:
    params: {x: block, y: block}
    pre: [hand_empty, clear(x), on(x, y)]
    add: [holding(x), clear(y)]
    del: [hand_empty, clear(x), on(x, y)]
)";
  bt::IdVector<char, int> covered(init.below.size(), 0);
  for (int b : init.below)
    if (b >= 0) covered[b] = 1;
  y += "init: [hand_empty";
  for (int i = 0; i < blocks; ++i) {
    const int b = bt::IdSpan<int, int>(init.below)[i];
    y += b < 0 ? ", ontable(" + block_name(i) + ")" : ", on(" + block_name(i) + ", " + block_name(b) + ")";
    if (!covered[i]) y += ", clear(" + block_name(i) + ")";
  }
  y += "]\ngoal: [";
  bool first = true;
  for (int i = 0; i < blocks; ++i) {
    const int b = bt::IdSpan<int, int>(goal.below)[i];
    if (b < 0) continue;
    y += (first ? "" : ", ") + std::string("on(") + block_name(i) + ", " + block_name(b) + ")";
    first = false;
  }
  y += "]\n";
  return y;
}

}  // namespace btforge::planner::testing
