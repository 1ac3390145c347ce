#pragma once
// What makes the planner stop (OMPL's PlannerTerminationCondition). Every loop of the
// planner is bounded by one of these; hitting one ends planning with Status::GaveUp and names
// the bound in the reason.
#include <cstddef>
#include <cstdint>

namespace btforge::planner {

struct Limits {
  std::uint64_t max_expansions = 100'000;  // conditions expanded (and priority increases)
  std::uint64_t max_ticks = 1'000'000;     // ticks evaluated, all rounds together (quiet ticks skipped)
  // Counted work (Statistics::work: tree nodes ticked plus the tree's size at each expansion),
  // PA-BT's real budget: it stops at the same point on an idle or a loaded machine. About
  // 1.5-4 ns a unit on the bench machine, so the default is some 1-3 s.
  std::uint64_t max_work = 600'000'000;
  // CPU seconds of the planning thread: a safety net far above what max_work takes. When it
  // stops PA-BT, Statistics::time_limits says so (only then can the result depend on the load).
  double max_seconds = 10.0;
  // The clock that net reads, given PA-BT's counted work so far (nullptr: thread_cpu_seconds,
  // btforge/planner/search/search.hpp, which needs no argument). Tests put a machine of known
  // speed here: the seconds it takes for that work.
  double (*cpu_clock)(std::uint64_t work) = nullptr;
  // The net reads its clock once this much counted work has passed since it last did (some
  // 1-2 ms here: a reading of the thread's CPU time is a system call of about a microsecond).
  std::uint64_t net_poll_work = 1 << 19;
  std::size_t max_nodes = 2'000'000;  // size of the tree
  // Planning acts in the symbolic world from init until the tree succeeds; the tree is solved
  // once a whole run from init succeeds without changing it. Each run is one round.
  std::uint32_t max_rounds = 64;
  // Fresh attempts with another goal order after a dead end or a livelock (pabt.hpp).
  std::uint32_t max_restarts = 16;
  // A goal literal that held wherever the solved tree tested it is expanded into its achievers
  // after planning, so that the tree re-achieves it after a disturbance (pabt.cpp,
  // expand_bare_goals). false: the tree as the runs left it (the failure closure's tests need
  // trees with holes, tests/planner/failure_closure_test.cpp).
  bool expand_bare_goals = true;
};

}  // namespace btforge::planner
