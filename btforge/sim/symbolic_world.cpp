#include "btforge/sim/symbolic_world.hpp"

#include <algorithm>
#include <optional>
#include <string>

#include "btforge/bt/ids.hpp"
#include "btforge/sim/scene_config.hpp"
#include "btforge/sim/seed.hpp"
#include "btforge/sim/skill_timing.hpp"

namespace btforge::sim {

namespace {

// The scene of the domain's physics: section, when it has one that reads.
std::optional<physics::SceneConfig> scene_of(const model::Grounded& grounded) {
  if (!grounded.domain || !grounded.domain->physics.present()) return std::nullopt;
  physics::SceneConfigResult scene = physics::parse_scene_config(*grounded.domain);
  if (!scene.config) return std::nullopt;
  return std::move(*scene.config);
}

// Per ground action, the skill's ticks where it takes them (btforge/sim/skill_timing.hpp): bound
// to a skill, no duration declared in the file or set on the grounded action.
std::vector<std::optional<physics::SkillTicks>> skill_timed(const model::Grounded& grounded,
                                                            const physics::SceneConfig* scene) {
  std::vector<std::optional<physics::SkillTicks>> skills(grounded.actions.size());
  if (!scene) return skills;
  skills = physics::skill_ticks(*scene, grounded);
  for (std::size_t i = 0; i < grounded.actions.size(); ++i) {
    const model::GroundAction& a = grounded.actions[i];
    const model::ActionTemplate* t =
        grounded.domain && bt::IdSpan<model::ActionTemplate, int>(grounded.domain->actions).contains(a.template_index)
            ? &grounded.domain->action(a.template_index)
            : nullptr;
    // A duration given in the file, or set on the grounded action, wins.
    if ((t && t->duration_declared) || a.duration_ticks != 1 || !t) skills[i].reset();
  }
  return skills;
}

std::vector<model::ActionTiming> timings_of(const model::Grounded& grounded,
                                            const std::vector<std::optional<physics::SkillTicks>>& skills) {
  std::vector<model::ActionTiming> out;
  out.reserve(grounded.actions.size());
  for (std::size_t i = 0; i < grounded.actions.size(); ++i) {
    const int d = std::max(1, grounded.actions[i].duration_ticks);
    out.push_back(skills[i] ? skills[i]->timing() : model::ActionTiming{d, d});
  }
  return out;
}

}  // namespace

std::vector<model::ActionTiming> default_timings(const model::Grounded& grounded) {
  const std::optional<physics::SceneConfig> scene = scene_of(grounded);
  return timings_of(grounded, skill_timed(grounded, scene ? &*scene : nullptr));
}

void SymbolicWorld::init_timings(const model::Grounded& grounded) {
  std::optional<physics::SceneConfig> scene = scene_of(grounded);
  const std::vector<std::optional<physics::SkillTicks>> skills = skill_timed(grounded, scene ? &*scene : nullptr);
  strips_.set_timings(timings_of(grounded, skills));
  if (!scene) return;
  std::vector<bool> timed(skills.size());
  for (std::size_t i = 0; i < skills.size(); ++i) timed[i] = skills[i].has_value();
  strips_.clock.emplace(std::move(*scene), grounded, timed);
}

void SymbolicWorld::reset(std::uint64_t seed) {
  strips_.reset();
  if (strips_.clock) strips_.clock->reset();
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
