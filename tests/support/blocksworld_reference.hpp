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

#include "btforge/bt/ids.hpp"
#include "tests/support/blocksworld_gen.hpp"

namespace btforge::bench {

// A table by block number.
template <class T>
using Blocks = bt::IdVector<T, int>;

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
  Blocks<int> gb(init.below.size(), -2), wanted_on(init.below.size(), -1);
  for (int x = 0; x < n; ++x) {
    const int y = bt::IdSpan<int, int>(goal.below)[x];
    if (y >= 0) {
      gb[x] = y;
      wanted_on[y] = x;
    }
  }
  using Pos = Blocks<int>;  // pos[x]: the block below x, -1 for the table
  const auto finals = [&](const Pos& pos) {
    Blocks<signed char> f(init.below.size(), -1);
    std::function<bool(int)> fin = [&](int x) -> bool {
      auto& v = f[x];
      if (v >= 0) return v != 0;
      const int below = pos[x];
      bool ok;
      if (below < 0)
        ok = gb[x] == -2;
      else if (gb[x] == below)
        ok = fin(below);
      else
        ok = gb[x] == -2 && wanted_on[below] < 0 && fin(below);
      v = ok ? 1 : 0;
      return ok;
    };
    for (int x = 0; x < n; ++x) fin(x);
    return f;
  };
  const auto misplaced = [&](const Pos& pos) {
    const auto f = finals(pos);
    int m = 0;
    for (int x = 0; x < n; ++x) m += f[x] == 0;
    return m;
  };
  // Every possible move to a final position, until none is left; returns the moves made.
  const auto close = [&](Pos& pos) {
    int moves = 0;
    for (bool again = true; again;) {
      again = false;
      const auto f = finals(pos);
      Blocks<char> covered(init.below.size(), 0);
      for (int x = 0; x < n; ++x)
        if (pos[x] >= 0) covered[pos[x]] = 1;
      for (int x = 0; x < n && !again; ++x) {
        if (f[x] || covered[x]) continue;
        const int y = gb[x];
        if (y == -2 || (f[y] && !covered[y])) {
          pos[x] = y == -2 ? -1 : y;
          ++moves;
          again = true;
        }
      }
    }
    return moves;
  };
  BlocksworldReference out;
  Pos start(init.below);
  const int g0 = close(start);
  struct Node {
    int f, g;
    Pos pos;
  };
  const auto worse = [](const Node& a, const Node& b) { return a.f != b.f ? a.f > b.f : a.g < b.g; };
  std::priority_queue<Node, std::vector<Node>, decltype(worse)> open(worse);
  std::unordered_map<std::string, int> best_g;
  const auto key = [](const Pos& p) {
    return std::string(reinterpret_cast<const char*>(p.vector().data()), p.size() * sizeof(int));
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
    Blocks<char> covered(init.below.size(), 0);
    for (int x = 0; x < n; ++x)
      if (node.pos[x] >= 0) covered[node.pos[x]] = 1;
    for (int x = 0; x < n; ++x) {
      if (f[x] || covered[x] || node.pos[x] < 0) continue;
      Pos next = node.pos;
      next[x] = -1;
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
