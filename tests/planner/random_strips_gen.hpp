#pragma once
// Seeded random propositional STRIPS tasks (predicates without arguments) for property tests of
// the complete search and the plan-to-tree construction. Header-only like blocksworld_gen.hpp.
//
// `solvable_by_walk`: the goal is taken from the state a random walk of applicable actions
// reaches from init, so the task is solvable by construction; otherwise the goal is a random
// set of literals and the task may be unsolvable. Deterministic for a seed (raw mt19937_64).
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace btforge::planner::testing {

inline std::string random_strips_yaml(std::uint64_t seed, bool solvable_by_walk, int props = 10, int actions = 16) {
  std::mt19937_64 rng(seed * 0x2545f4914f6cdd1dULL + 7);
  const auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); };
  const auto pick_index = [&](std::size_t n) -> std::size_t { return rng() % n; };  // the draw pick makes
  struct Act {
    std::set<int> pre, add, del;
  };
  std::vector<Act> acts(static_cast<std::size_t>(actions));
  for (Act& a : acts) {
    const int np = 1 + pick(3), na = 1 + pick(2), nd = pick(3);
    for (int k = 0; k < np; ++k) a.pre.insert(pick(props));
    for (int k = 0; k < na; ++k) {
      const int p = pick(props);
      if (!a.pre.count(p)) a.add.insert(p);
    }
    for (int k = 0; k < nd; ++k) {
      const int p = pick(props);
      if (!a.add.count(p)) a.del.insert(p);
    }
    if (a.add.empty()) a.add.insert((*a.pre.begin() + 1) % props == *a.pre.begin() ? 0 : (*a.pre.begin() + 1) % props);
    for (int p : a.add) a.del.erase(p);
  }
  std::set<int> init;
  for (int p = 0; p < props; ++p)
    if (pick(3) == 0) init.insert(p);
  if (init.empty()) init.insert(0);
  std::set<int> goal;
  if (solvable_by_walk) {
    std::set<int> s = init;
    const int steps = 2 + pick(10);
    for (int k = 0; k < steps; ++k) {
      std::vector<std::size_t> app;  // indices into acts
      for (std::size_t i = 0; i < acts.size(); ++i) {
        bool ok = true;
        for (int p : acts[i].pre) ok = ok && s.count(p);
        if (ok) app.push_back(i);
      }
      if (app.empty()) break;
      const Act& a = acts[app[pick_index(app.size())]];
      for (int p : a.del) s.erase(p);
      for (int p : a.add) s.insert(p);
    }
    std::vector<int> fresh, all(s.begin(), s.end());
    for (int p : s)
      if (!init.count(p)) fresh.push_back(p);
    const std::vector<int>& from = fresh.empty() ? all : fresh;
    const int ng = 1 + pick(3);
    for (int k = 0; k < ng && !from.empty(); ++k) goal.insert(from[pick_index(from.size())]);
    if (goal.empty()) goal.insert(*init.begin());
  } else {
    const int ng = 1 + pick(3);
    for (int k = 0; k < ng; ++k) goal.insert(pick(props));
  }
  const auto list = [](const std::set<int>& ps) {
    std::string t = "[";
    bool first = true;
    for (int p : ps) {
      t += (first ? "q" : ", q") + std::to_string(p);
      first = false;
    }
    return t + "]";
  };
  std::string y = "# Random STRIPS task, seed " + std::to_string(seed) + "\ndomain: random_" + std::to_string(seed) +
                  "\ntypes:\n  thing: [token]\npredicates:\n";
  for (int p = 0; p < props; ++p) y += "  q" + std::to_string(p) + ": []\n";
  y += "actions:\n";
  for (std::size_t i = 0; i < acts.size(); ++i) {
    const Act& a = acts[i];
    y += "  act" + std::to_string(i) + ":\n    pre: " + list(a.pre) + "\n    add: " + list(a.add) + "\n";
    if (!a.del.empty()) y += "    del: " + list(a.del) + "\n";
  }
  y += "init: " + list(init) + "\ngoal: " + list(goal) + "\n";
  return y;
}

}  // namespace btforge::planner::testing
