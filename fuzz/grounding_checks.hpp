#pragma once
// What the domain-reading targets check of grounding: a loaded domain either grounds within the
// limits or is refused with a reason, and a grounded task's tables agree with each other.
#include <cstddef>
#include <optional>

#include "fuzz/require.hpp"
#include "btforge/model/domain.hpp"
#include "btforge/model/grounding.hpp"

namespace btforge::fuzz {

// Limits small enough that a fuzzed domain cannot make one run allocate for minutes.
inline model::GroundLimits small_ground_limits() {
  model::GroundLimits limits;
  limits.max_ground_actions = 2000;
  return limits;
}

// The grounded task, or nullopt when grounding refused it (with a reason).
inline std::optional<model::Grounded> ground_and_check(const model::Domain& domain, const model::GroundLimits& limits) {
  model::GroundResult g = model::ground(domain, limits);
  if (!g.grounded) {
    require(!g.diagnostics.empty(), "a refused grounding says why");
    return std::nullopt;
  }
  const model::Grounded& grounded = *g.grounded;
  require(grounded.action_count() <= limits.max_ground_actions, "ground actions within the limit");
  require(grounded.literal_names.size() == grounded.literal_count(), "one name per literal");
  require(grounded.vocabulary.conditions().size() == grounded.literal_count(), "conditions == literals");
  require(grounded.vocabulary.actions().size() == grounded.action_count(), "vocabulary actions == actions");
  for (std::size_t l = 0; l < grounded.literal_count(); ++l)
    require(grounded.find_literal(grounded.literals[l]) == static_cast<model::LiteralId>(l),
            "find_literal inverts the literal table");
  auto in_range = [&](model::LiteralId id) {
    return id >= 0 && static_cast<std::size_t>(id) < grounded.literal_count();
  };
  for (const auto& a : grounded.actions)
    for (const auto* list : {&a.pre, &a.add, &a.del})
      for (model::LiteralId id : *list) require(in_range(id), "action literal ids in range");
  for (model::LiteralId id : grounded.init) require(in_range(id), "init ids in range");
  for (model::LiteralId id : grounded.goal) require(in_range(id), "goal ids in range");
  return std::move(g.grounded);
}

}  // namespace btforge::fuzz
