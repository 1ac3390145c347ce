// A negative precondition ("not holding(x)", the leaf "!holding(red)") in the physics world holds
// exactly when the geometric test of its atom does not.
#include <gtest/gtest.h>

#include <string>

#include "btforge/model/grounding.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

TEST(PhysicsNegatedCondition, HoldsExactlyWhenItsAtomDoesNot) {
  std::string text = slurp(source_path("domains/tower3.yaml"));
  const std::string pick_pre = "pre: [hand_empty, clear(x), on(x, s)]";
  const std::size_t at = text.find(pick_pre);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, pick_pre.size(), "pre: [hand_empty, clear(x), on(x, s), not holding(x)]");
  auto loaded = model::load_domain_text(text, "tower3_negated.yaml");
  ASSERT_TRUE(loaded.domain) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics.front().str());
  auto g = model::ground(*loaded.domain);
  ASSERT_TRUE(g.grounded);
  auto parsed = sim::physics::parse_scene_config(*loaded.domain);
  ASSERT_TRUE(parsed.config);
  auto created = sim::physics::PhysicsWorld::create(*g.grounded, *parsed.config);
  ASSERT_TRUE(created.world);
  sim::physics::PhysicsWorld& world = *created.world;
  world.reset(1);

  const bt::Vocabulary& v = g.grounded->vocabulary;
  const auto held = v.find("holding(red)"), not_held = v.find("!holding(red)"), pick = v.find("pick(red,table)");
  ASSERT_TRUE(held && not_held && pick);
  EXPECT_FALSE(world.evaluate(held->leaf));
  EXPECT_TRUE(world.evaluate(not_held->leaf));

  ASSERT_EQ(run_action(world, pick->leaf), bt::Status::Success) << world.last_failure();
  EXPECT_TRUE(world.evaluate(held->leaf));
  EXPECT_FALSE(world.evaluate(not_held->leaf));
}

}  // namespace
}  // namespace btforge::testing
