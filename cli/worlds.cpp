#include "cli/worlds.hpp"

#include <iostream>

#include "cli/flag_checks.hpp"
#include "btforge/replan/replan.hpp"

#include "btforge/sim/symbolic_world.hpp"
#ifdef BTFORGE_HAS_PHYSICS
#include "btforge/sim/physics/physics_world.hpp"
#endif

namespace btforge::cli {

void add_policy_flags(CLI::App& sub, PolicyFlags& flags, const std::string& default_note) {
  sub.add_option("--until", flags.until,
                 "When an episode ends: goal, when the tree succeeds (a failed tree is ticked again; it ends at "
                 "once when nothing can change, as 'stuck'); status, at the tree's first Success or Failure (the "
                 "thesis's rule). " +
                     default_note)
      ->transform(one_of({"status", "goal"}));
  sub.add_flag("--replan", flags.replan,
               "Let the planner expand conditions that fail at run time and the tree does not cover");
}

sim::Until until_of(const PolicyFlags& flags, sim::Until fallback) {
  sim::Until until = fallback;
  if (!flags.until.empty()) sim::parse_until(flags.until, until);
  return until;
}

sim::EpisodeRunner episode_runner(const LoadedDomain& loaded, bool replan) {
  return replan ? replan::episode_runner(loaded.grounded) : nullptr;
}

std::string policy_name(sim::Until until, bool replan) {
  return std::string("until ") + sim::to_string(until) + (replan ? ", replanning" : "");
}

std::vector<std::string> world_names() {
#ifdef BTFORGE_HAS_PHYSICS
  return {"symbolic", "physics"};
#else
  return {"symbolic"};
#endif
}

model::Disturbances effective_disturbances(const model::Domain& domain, const std::string& world,
                                           const DisturbanceFlags& flags) {
  model::Disturbances d = domain.disturbances;
  if (flags.drop >= 0.0) d.drop_probability = flags.drop;
  if (flags.knock >= 0.0) d.knock_probability = flags.knock;
  if (flags.action_failure >= 0.0) d.action_failure_probability = flags.action_failure;
  if (world == "symbolic" && flags.drop <= 0.0 && flags.knock <= 0.0) {
    d.drop_probability = 0.0;
    d.knock_probability = 0.0;
  }
  return d;
}

WorldFactory world_factory(const LoadedDomain& loaded, const std::string& name,
                           const model::Disturbances& disturbances) {
  const model::Grounded* grounded = &loaded.grounded;
  if (name == "symbolic") {
    if (disturbances.drop_probability > 0.0 || disturbances.knock_probability > 0.0) {
      std::cerr << "btforge: error: drops and knocks need --world physics (the symbolic world has no bricks to "
                   "drop); set them to 0 or choose the physics world\n";
      return nullptr;
    }
    const double failure = disturbances.action_failure_probability;
    return [grounded, failure]() -> std::unique_ptr<sim::EpisodeWorld> {
      auto world = std::make_unique<sim::SymbolicWorld>(*grounded);
      world->set_action_failure_probability(failure);
      return world;
    };
  }
#ifdef BTFORGE_HAS_PHYSICS
  if (name == "physics") {
    auto config = sim::physics::parse_scene_config(loaded.domain());
    if (!config.config) {
      for (const auto& d : config.diagnostics) std::cerr << d.str() << '\n';
      return nullptr;
    }
    auto probe = sim::physics::PhysicsWorld::create(*grounded, *config.config);
    for (const auto& d : probe.diagnostics) std::cerr << d.str() << '\n';
    if (!probe.world) return nullptr;
    auto shared_config = std::make_shared<sim::physics::SceneConfig>(*config.config);
    // The probe built above is handed out first, so a single-world run builds the scene once.
    auto first = std::make_shared<std::unique_ptr<sim::physics::PhysicsWorld>>(std::move(probe.world));
    return [grounded, shared_config, disturbances, first]() -> std::unique_ptr<sim::EpisodeWorld> {
      std::unique_ptr<sim::physics::PhysicsWorld> world;
      if (*first) {
        world = std::move(*first);
      } else {
        world = std::move(sim::physics::PhysicsWorld::create(*grounded, *shared_config).world);
      }
      world->set_disturbances(disturbances);
      return world;
    };
  }
#endif
  std::cerr << "btforge: error: unknown world '" << name << "' (choose from:";
  for (const auto& n : world_names()) std::cerr << ' ' << n;
  std::cerr << ")\n";
  return nullptr;
}

}  // namespace btforge::cli
