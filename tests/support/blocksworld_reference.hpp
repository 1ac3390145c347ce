#pragma once
// A Blocksworld-specific optimal solver, for the benchmark and its test only (it knows what a block is; the
// planner must not): the reference that says how short a plan of a bench instance can be.
//
// Moves, not actions: in the 4-operator domain every move is a pick-up/unstack and a
// put-down/stack, so a plan of m moves has 2m actions and every plan has an even length.
// Gupta and Nau (1992): when some block can go to its final position (its goal support is final
// and clear), some optimal plan does that next; otherwise some optimal plan moves a clear
// misplaced block to the table. So the search branches only in deadlocks, over which block goes
// to the table; A* on "each misplaced block moves at least once", admissible.
#include <cstdint>
#include <functional>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

#include "tests/support/blocksworld_gen.hpp"

namespace btforge::bench {

struct BlocksworldReference {
  int moves = -1;            // optimal moves when `optimal`, else the best found
  int lower_bound = 0;       // no plan has fewer moves
  bool optimal = false;      // A* finished within max_states
  std::uint64_t states = 0;  // deadlock states expanded
};

inline BlocksworldReference blocksworld_reference(const planner::testing::BlocksworldState& init,
                                                  const planner::testing::BlocksworldState& goal,
                                                  std::uint64_t max_states = 2'000'000) {
  const int n = static_cast<int>(init.below.size());
  // gb[x]: the block x must stand on, or -2 when the goal does not say (IPC-2000's goals).
  std::vector<int> gb(static_cast<std::size_t>(n), -2), wanted_on(static_cast<std::size_t>(n), -1);
  for (int x = 0; x < n; ++x) {
    const int y = goal.below[static_cast<std::size_t>(x)];
    if (y >= 0) {
      gb[static_cast<std::size_t>(x)] = y;
      wanted_on[static_cast<std::size_t>(y)] = x;
    }
  }
  using Pos = std::vector<int>;  // pos[x]: the block below x, -1 for the table
  const auto finals = [&](const Pos& pos) {
    std::vector<signed char> f(static_cast<std::size_t>(n), -1);
    std::function<bool(int)> fin = [&](int x) -> bool {
      auto& v = f[static_cast<std::size_t>(x)];
      if (v >= 0) return v != 0;
      const int below = pos[static_cast<std::size_t>(x)];
      bool ok;
      if (below < 0)
        ok = gb[static_cast<std::size_t>(x)] == -2;
      else if (gb[static_cast<std::size_t>(x)] == below)
        ok = fin(below);
      else
        ok = gb[static_cast<std::size_t>(x)] == -2 && wanted_on[static_cast<std::size_t>(below)] < 0 && fin(below);
      v = ok ? 1 : 0;
      return ok;
    };
    for (int x = 0; x < n; ++x) fin(x);
    return f;
  };
  const auto misplaced = [&](const Pos& pos) {
    const auto f = finals(pos);
    int m = 0;
    for (int x = 0; x < n; ++x) m += f[static_cast<std::size_t>(x)] == 0;
    return m;
  };
  // Every possible move to a final position, until none is left; returns the moves made.
  const auto close = [&](Pos& pos) {
    int moves = 0;
    for (bool again = true; again;) {
      again = false;
      const auto f = finals(pos);
      std::vector<char> covered(static_cast<std::size_t>(n), 0);
      for (int x = 0; x < n; ++x)
        if (pos[static_cast<std::size_t>(x)] >= 0)
          covered[static_cast<std::size_t>(pos[static_cast<std::size_t>(x)])] = 1;
      for (int x = 0; x < n && !again; ++x) {
        if (f[static_cast<std::size_t>(x)] || covered[static_cast<std::size_t>(x)]) continue;
        const int y = gb[static_cast<std::size_t>(x)];
        if (y == -2 || (f[static_cast<std::size_t>(y)] && !covered[static_cast<std::size_t>(y)])) {
          pos[static_cast<std::size_t>(x)] = y == -2 ? -1 : y;
          ++moves;
          again = true;
        }
      }
    }
    return moves;
  };
  BlocksworldReference out;
  Pos start = init.below;
  const int g0 = close(start);
  struct Node {
    int f, g;
    Pos pos;
  };
  const auto worse = [](const Node& a, const Node& b) { return a.f != b.f ? a.f > b.f : a.g < b.g; };
  std::priority_queue<Node, std::vector<Node>, decltype(worse)> open(worse);
  std::unordered_map<std::string, int> best_g;
  const auto key = [](const Pos& p) {
    return std::string(reinterpret_cast<const char*>(p.data()), p.size() * sizeof(int));
  };
  open.push({g0 + misplaced(start), g0, start});
  best_g[key(start)] = g0;
  out.lower_bound = g0 + misplaced(start);
  while (!open.empty()) {
    Node node = open.top();
    open.pop();
    if (best_g[key(node.pos)] < node.g) continue;
    out.lower_bound = std::max(out.lower_bound, node.f);
    if (misplaced(node.pos) == 0) {
      out.moves = node.g;
      out.optimal = true;
      return out;
    }
    if (++out.states > max_states) break;
    // Deadlock: one clear misplaced block off the table goes to the table.
    const auto f = finals(node.pos);
    std::vector<char> covered(static_cast<std::size_t>(n), 0);
    for (int x = 0; x < n; ++x)
      if (node.pos[static_cast<std::size_t>(x)] >= 0)
        covered[static_cast<std::size_t>(node.pos[static_cast<std::size_t>(x)])] = 1;
    for (int x = 0; x < n; ++x) {
      if (f[static_cast<std::size_t>(x)] || covered[static_cast<std::size_t>(x)] ||
          node.pos[static_cast<std::size_t>(x)] < 0)
        continue;
      Pos next = node.pos;
      next[static_cast<std::size_t>(x)] = -1;
      const int g = node.g + 1 + close(next);
      auto [it, fresh] = best_g.emplace(key(next), g);
      if (!fresh && it->second <= g) continue;
      it->second = g;
      open.push({g + misplaced(next), g, std::move(next)});
    }
  }
  return out;
}

}  // namespace btforge::bench
