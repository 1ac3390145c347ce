#include "sim/symbolic_world.hpp"

#include "sim/seed.hpp"

namespace btforge::sim {

void SymbolicWorld::reset(std::uint64_t seed) {
  strips_.reset();
  strips_.rng.seed(seed);
}

bool SymbolicWorld::Failing::fails_on_start(model::ActionId) {
  return failure_probability > 0.0 && unit_interval(rng()) < failure_probability;
}

void SymbolicWorld::report(EpisodeResult& result) const {
  const model::Grounded& g = strips_.grounded();
  result.executed_actions.clear();
  for (model::ActionId a : strips_.executed()) result.executed_actions.push_back(g.actions[a].name);
  result.unmet_goals.clear();
  for (model::LiteralId g_lit : strips_.unmet_goals()) result.unmet_goals.push_back(g.literal_names[g_lit]);
  result.goal_error_mm = 0.0;
}

}  // namespace btforge::sim
