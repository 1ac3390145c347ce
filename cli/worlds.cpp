#include "cli/worlds.hpp"

#include <algorithm>
#include <cctype>
#include <iostream>

#include "cli/flag_checks.hpp"
#include "btforge/bt/tree_parse.hpp"
#include "btforge/replan/replan.hpp"

#include "btforge/sim/scene_config.hpp"
#include "btforge/sim/symbolic_world.hpp"
#ifdef BTFORGE_HAS_PHYSICS
#include "btforge/sim/physics/physics_world.hpp"
#endif

namespace btforge::cli {

namespace {

// "With --episode: probability ..." from a prefix and "Probability ...".
std::string help_text(const std::string& prefix, std::string text) {
  if (prefix.empty() || text.empty()) return text;
  text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return prefix + text;
}

}  // namespace

void add_disturbance_flags(CLI::App& sub, DisturbanceFlags& flags, const std::string& prefix,
                           const std::string& action_failure_default) {
  // The symbolic world has no bricks: the section's drops and knocks apply in physics only.
  const std::string section = "default: the domain's disturbances: section, else 0";
  sub.add_option(
         "--drop", flags.drop,
         help_text(prefix, "Probability that a carried brick is dropped, per carry onto a brick or spot (physics; " +
                               section + ")"))
      ->check(probability());
  sub.add_option(
         "--knock", flags.knock,
         help_text(prefix, "Probability that a placed brick is knocked back to its start (physics; " + section + ")"))
      ->check(probability());
  sub.add_option("--action-failure", flags.action_failure,
                 help_text(prefix, "Probability that an action fails at random (" +
                                       (action_failure_default.empty() ? section : action_failure_default) + ")"))
      ->check(probability());
}

CLI::Option* add_world_flag(CLI::App& sub, std::string& world, const std::string& prefix) {
  // "Physics" is read as physics, as --until and --format take any case; any other word is left to
  // world_problem, which names the worlds this build has.
  return sub.add_option("--world", world, help_text(prefix, "symbolic or physics"))
      ->capture_default_str()
      ->transform(spelled_as({"symbolic", "physics"}));
}

void add_max_ticks_flag(CLI::App& sub, std::uint64_t& max_ticks, const std::string& prefix, bool ga_section) {
  sub.add_option("--max-ticks", max_ticks,
                 help_text(prefix, std::string("Tick limit per episode (default: ") +
                                       (ga_section ? "the ga: section's max_ticks, else " : "") +
                                       std::to_string(sim::kBudgetMargin) + "x the ticks the " +
                                       (ga_section ? "planner's " : "") +
                                       "tree takes to the goal in the undisturbed symbolic world, "
                                       "at least " +
                                       std::to_string(sim::kMinMaxTicks) + ")"))
      ->transform(count_in(1, 1'000'000'000));
}

std::uint64_t max_ticks_of(std::uint64_t flag, const bt::Tree& tree, const model::Grounded& grounded) {
  return flag > 0 ? flag : sim::task_max_ticks(tree, grounded);
}

void add_until_flag(CLI::App& sub, std::string& until, const std::string& default_note) {
  sub.add_option("--until", until,
                 "When an episode ends: goal, when the tree succeeds (a failed tree is ticked again; it ends at "
                 "once when nothing can change, as 'stuck'); status, at the tree's first Success or Failure (the "
                 "thesis's rule). " +
                     default_note)
      ->transform(one_of({"status", "goal"}));
}

void add_policy_flags(CLI::App& sub, PolicyFlags& flags, const std::string& default_note) {
  add_until_flag(sub, flags.until, default_note);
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

nlohmann::json disturbances_json(const model::Disturbances& disturbances) {
  return {{"drop_probability", disturbances.drop_probability},
          {"knock_probability", disturbances.knock_probability},
          {"action_failure_probability", disturbances.action_failure_probability}};
}

std::string world_problem(const std::string& name, const model::Disturbances& disturbances) {
  const std::vector<std::string> names = world_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string e = "unknown world " + bt::shown_token(name) + " (choose from:";
    for (const auto& n : names) e += ' ' + n;
    return e + ")";
  }
  if (name == "symbolic" && (disturbances.drop_probability > 0.0 || disturbances.knock_probability > 0.0))
    return "drops and knocks need --world physics (the symbolic world has no bricks to drop); set them to 0 or "
           "choose the physics world";
  return {};
}

WorldFactory world_factory(const LoadedDomain& loaded, const std::string& name,
                           const model::Disturbances& disturbances) {
  if (std::string e = world_problem(name, disturbances); !e.empty()) {
    std::cerr << "btforge: error: " << e << '\n';
    return nullptr;
  }
  const model::Grounded* grounded = &loaded.grounded;
  if (!scene_reads(loaded.domain())) return nullptr;
  if (name == "symbolic") {
    const double failure = disturbances.action_failure_probability;
    return [grounded, failure]() -> std::unique_ptr<sim::EpisodeWorld> {
      auto world = std::make_unique<sim::SymbolicWorld>(*grounded);
      world->set_action_failure_probability(failure);
      return world;
    };
  }
#ifdef BTFORGE_HAS_PHYSICS
  if (name == "physics") {
    const sim::physics::SceneConfigResult scene = sim::physics::parse_scene_config(loaded.domain());
    if (!scene.config) {
      for (const auto& d : scene.diagnostics) std::cerr << d.str() << '\n';
      return nullptr;
    }
    auto probe = sim::physics::PhysicsWorld::create(*grounded, *scene.config);
    for (const auto& d : probe.diagnostics) std::cerr << d.str() << '\n';
    if (!probe.world) return nullptr;
    auto shared_config = std::make_shared<sim::physics::SceneConfig>(*scene.config);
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
  return nullptr;  // world_problem named every other world unknown
}

}  // namespace btforge::cli
