#pragma once
// tower3 loaded, grounded and turned into a physics world, for the physics tests.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "btforge/sim/episode.hpp"
#include "btforge/sim/physics/physics_world.hpp"
#include "btforge/sim/scene_config.hpp"
#include "tests/common/domain_fixture.hpp"

namespace btforge::testing {

// A shipped domain, loaded and grounded (the common fixture), with its scene config.
struct PhysicsDomain : LoadedTestDomain {
  sim::physics::SceneConfig config;

  explicit PhysicsDomain(const std::string& relative_path = "domains/tower3.yaml") : LoadedTestDomain(relative_path) {
    auto parsed = sim::physics::parse_scene_config(domain);
    if (!parsed.config) throw std::runtime_error(parsed.diagnostics.front().str());
    config = *parsed.config;
  }
  static std::unique_ptr<PhysicsDomain> tower3() { return std::make_unique<PhysicsDomain>("domains/tower3.yaml"); }

  std::unique_ptr<sim::physics::PhysicsWorld> world(const sim::physics::SceneConfig* with = nullptr) const {
    auto created = sim::physics::PhysicsWorld::create(grounded, with ? *with : config);
    for (const auto& d : created.diagnostics)
      if (d.severity == model::Severity::Error) throw std::runtime_error(d.str());
    return std::move(created.world);
  }
  int brick(const std::string& name) const {
    auto id = domain.find_object(name);
    return id ? config.brick_index(*id) : -1;
  }
};

// A test suite whose tests share one tower3 PhysicsDomain, loaded once for the suite.
struct Tower3PhysicsTest : ::testing::Test {
  static void SetUpTestSuite() { tower = PhysicsDomain::tower3(); }
  static void TearDownTestSuite() { tower.reset(); }
  inline static std::unique_ptr<PhysicsDomain> tower;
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
inline std::string tower_genome() { return slurp(source_path("tests/data/tower3.solution.genome")); }

// The same actions as an open-loop sequence (a Sequence with memory: each action once, in order).
inline std::string open_loop_tower_genome() {
  return "sm( pick(red,table) place(red,target) pick(green,table) place(green,red) press(green,red) "
         "pick(blue,table) place(blue,green) press(blue,green) )";
}

}  // namespace btforge::testing
