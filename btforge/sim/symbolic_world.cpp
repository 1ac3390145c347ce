#include "btforge/sim/symbolic_world.hpp"

#include <algorithm>
#include <map>
#include <string>

#include "btforge/bt/ids.hpp"
#include "btforge/model/yaml_section.hpp"
#include "btforge/sim/seed.hpp"

namespace btforge::sim {

namespace {

// Action template name -> skill name, from `physics: actions:` (btforge/sim/physics/scene_config.cpp
// validates the section; here anything malformed just binds nothing).
std::map<std::string, std::string> skills_of(const model::Domain& domain) {
  std::map<std::string, std::string> out;
  try {
    const YAML::Node& physics = model::yaml_of(domain.physics);
    if (!physics.IsMap() || !physics["actions"] || !physics["actions"].IsMap()) return out;
    for (const auto& kv : physics["actions"]) {
      const YAML::Node& skill = kv.second.IsMap() ? kv.second["skill"] : YAML::Node();
      if (kv.first.IsScalar() && skill && skill.IsScalar()) out[kv.first.Scalar()] = skill.Scalar();
    }
  } catch (const YAML::Exception&) {
    out.clear();
  }
  return out;
}

}  // namespace

std::vector<model::ActionTiming> default_timings(const model::Grounded& grounded) {
  std::map<std::string, std::string> skills;
  if (grounded.domain) skills = skills_of(*grounded.domain);
  std::vector<model::ActionTiming> out;
  out.reserve(grounded.actions.size());
  for (const model::GroundAction& a : grounded.actions) {
    const int d = std::max(1, a.duration_ticks);
    const model::ActionTemplate* t =
        grounded.domain && bt::IdSpan<model::ActionTemplate, int>(grounded.domain->actions).contains(a.template_index)
            ? &grounded.domain->action(a.template_index)
            : nullptr;
    // A duration given in the file, or set on the grounded action, wins.
    if ((t && t->duration_declared) || a.duration_ticks != 1 || !t) {
      out.push_back({d, d});
      continue;
    }
    const auto s = skills.find(t->name);
    if (s == skills.end())
      out.push_back({d, d});
    else if (s->second == "pick")
      out.push_back(kPickTiming);
    else if (s->second == "place")
      out.push_back(kPlaceTiming);
    else if (s->second == "press")
      out.push_back(kPressTiming);
    else
      out.push_back({d, d});
  }
  return out;
}

void SymbolicWorld::reset(std::uint64_t seed) {
  strips_.reset();
  strips_.episode_seed = seed;
  strips_.starts = 0;
}

// The run fails at its effects tick (model::StripsWorld), which is where physics fails at the
// latest: both decide from the start's own draw.
bool SymbolicWorld::Failing::fails_on_start(model::ActionId) {
  return action_failure_draw(episode_seed, starts++, failure_probability).fails;
}

void SymbolicWorld::report(EpisodeResult& result) const {
  const model::Grounded& g = strips_.grounded();
  // strips_ keeps the first kListedActions only (the constructor's limit).
  result.executed_actions.clear();
  for (model::ActionId a : strips_.executed()) result.executed_actions.push_back(g.action(a).name);
  result.executed_count = strips_.executed_count();
  result.action_cost = strips_.executed_action_cost();
  result.unmet_goals.clear();
  for (model::LiteralId g_lit : strips_.unmet_goals()) result.unmet_goals.push_back(g.literal_names[g_lit]);
  result.goal_error_mm = 0.0;
}

std::optional<std::uint64_t> ticks_to_goal(const bt::Tree& tree, const model::Grounded& grounded) {
  SymbolicWorld world(grounded);
  EpisodeOptions options;
  // Quiet ticks are skipped, so the ticks passed are not the measure's cost: the ticks evaluated
  // are bounded instead (a tree that never reaches the goal), and a plan of long actions is
  // measured whatever its length in ticks.
  options.max_ticks = UINT64_MAX / (2 * kBudgetMargin);
  std::uint64_t evaluated = 0;
  options.stop = [&evaluated] { return ++evaluated > 100 * kMinMaxTicks; };
  const EpisodeResult r = run_episode(tree, world, options, model::CostWeights{});
  if (r.outcome != Outcome::Success) return std::nullopt;
  return r.ticks;
}

std::uint64_t task_max_ticks(const bt::Tree& tree, const model::Grounded& grounded) {
  const std::optional<std::uint64_t> ticks = ticks_to_goal(tree, grounded);
  return ticks ? std::max(kMinMaxTicks, kBudgetMargin * *ticks) : kMinMaxTicks;
}

}  // namespace btforge::sim
