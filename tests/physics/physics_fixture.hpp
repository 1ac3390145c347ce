#pragma once
// tower3 loaded, grounded and turned into a physics world, for the physics tests.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bt/genome.hpp"
#include "model/domain.hpp"
#include "model/grounding.hpp"
#include "sim/episode.hpp"
#include "sim/physics/physics_world.hpp"
#include "sim/physics/scene_config.hpp"

namespace btforge::testing {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string source_path(const std::string& relative) { return std::string(BTFORGE_SOURCE_DIR) + "/" + relative; }

// A domain (from a file or text), grounded, with its scene config.
struct PhysicsDomain {
  model::Domain domain;
  model::Grounded grounded;
  sim::physics::SceneConfig config;

  explicit PhysicsDomain(const std::string& text, const std::string& file = "tower3.yaml") {
    auto loaded = model::load_domain_text(text, file);
    for (const auto& d : loaded.diagnostics)
      if (d.severity == model::Severity::Error) throw std::runtime_error(d.str());
    domain = std::move(*loaded.domain);
    auto g = model::ground(domain);
    if (!g.grounded) throw std::runtime_error(file + " does not ground");
    grounded = std::move(*g.grounded);
    grounded.domain = &domain;
    auto parsed = sim::physics::parse_scene_config(domain);
    if (!parsed.config) throw std::runtime_error(parsed.diagnostics.front().str());
    config = *parsed.config;
  }
  static std::unique_ptr<PhysicsDomain> tower3() {
    return std::make_unique<PhysicsDomain>(read_text(source_path("domains/tower3.yaml")), "domains/tower3.yaml");
  }
  PhysicsDomain(const PhysicsDomain&) = delete;
  PhysicsDomain& operator=(const PhysicsDomain&) = delete;

  std::unique_ptr<sim::physics::PhysicsWorld> world(const sim::physics::SceneConfig* with = nullptr) const {
    auto created = sim::physics::PhysicsWorld::create(grounded, with ? *with : config);
    for (const auto& d : created.diagnostics)
      if (d.severity == model::Severity::Error) throw std::runtime_error(d.str());
    return std::move(created.world);
  }
  model::LiteralId literal(const std::string& name) const {
    auto node = grounded.vocabulary.find(name);
    if (!node || node->kind != bt::NodeKind::Condition) throw std::runtime_error("no literal " + name);
    return node->leaf;
  }
  model::ActionId action(const std::string& name) const {
    auto node = grounded.vocabulary.find(name);
    if (!node || node->kind != bt::NodeKind::Action) throw std::runtime_error("no action " + name);
    return node->leaf;
  }
  bt::Tree tree(const std::string& genome) const {
    auto parsed = bt::parse_genome(genome, grounded.vocabulary);
    if (!parsed.ok()) throw std::runtime_error("bad genome: " + parsed.errors.front().message);
    return parsed.tree;
  }
  int brick(const std::string& name) const {
    auto id = domain.find_object(name);
    return id ? config.brick_index(*id) : -1;
  }
};

// Runs one action to completion (start, then resume + advance each tick) and returns its status.
inline bt::Status run_action(sim::physics::PhysicsWorld& world, model::ActionId action, int max_ticks = 200) {
  bt::Status s = world.start(action);
  world.advance();
  for (int t = 0; s == bt::Status::Running && t < max_ticks; ++t) {
    s = world.resume(action);
    world.advance();
  }
  return s;
}

// The reactive tower tree shipped with the tests.
inline std::string tower_genome() { return read_text(source_path("tests/data/tower3.solution.genome")); }

// The same actions as an open-loop sequence (a Sequence with memory: each action once, in order).
inline std::string open_loop_tower_genome() {
  return "sm( pick(red,table) place(red,target) pick(green,table) place(green,red) press(green,red) "
         "pick(blue,table) place(blue,green) press(blue,green) )";
}

}  // namespace btforge::testing
