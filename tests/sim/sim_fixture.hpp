#pragma once
// tower3 for the symbolic-world tests: loaded once per test program and shared (they only read it).
#include "btforge/sim/symbolic_world.hpp"
#include "tests/common/domain_fixture.hpp"

namespace btforge::testing {

inline const LoadedTestDomain& tower() {
  static const LoadedTestDomain d("domains/tower3.yaml");
  return d;
}

// Every action one tick, as before the calibrated symbolic timings (sim::default_timings): for
// the tests about ticking and tracing, whose tick-by-tick expectations stay short.
inline sim::SymbolicWorld& one_tick_actions(sim::SymbolicWorld& world) {
  world.set_timings(std::vector<model::ActionTiming>(world.timings().size()));
  return world;
}

}  // namespace btforge::testing
