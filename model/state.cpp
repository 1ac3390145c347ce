#include "model/state.hpp"

namespace btforge::model {

State initial_state(const Grounded& grounded) {
  State s(grounded.literal_count());
  for (LiteralId l : grounded.init) s.set(static_cast<std::size_t>(l));
  return s;
}

bool applicable(const Grounded& grounded, ActionId action, const State& state) {
  for (LiteralId l : grounded.actions[action].pre)
    if (!state.test(static_cast<std::size_t>(l))) return false;
  return true;
}

void apply(const Grounded& grounded, ActionId action, State& state) {
  const auto& a = grounded.actions[action];
  for (LiteralId l : a.del) state.reset(static_cast<std::size_t>(l));
  for (LiteralId l : a.add) state.set(static_cast<std::size_t>(l));
}

}  // namespace btforge::model
