#pragma once
// What makes the planner stop (OMPL's PlannerTerminationCondition). Every loop of the
// planner is bounded by one of these; hitting one ends planning with Status::GaveUp and names
// the bound in the reason.
#include <cstddef>
#include <cstdint>

namespace btforge::planner {

struct Limits {
  std::uint64_t max_expansions = 100'000;  // conditions expanded (and priority increases)
  std::uint64_t max_ticks = 1'000'000;     // ticks of the symbolic world, all rounds together
  double max_seconds = 10.0;               // wall-clock time
  std::size_t max_nodes = 2'000'000;       // size of the tree
  // Planning acts in the symbolic world from init until the tree succeeds; the tree is solved
  // once a whole run from init succeeds without changing it. Each run is one round.
  std::uint32_t max_rounds = 64;
  // Fresh attempts with another goal order after a dead end or a livelock (pabt.hpp).
  std::uint32_t max_restarts = 16;
};

}  // namespace btforge::planner
