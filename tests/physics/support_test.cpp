// Which brick lies on which (Geometry::rests_on_top) by the bricks' real footprints, and a pick
// that never takes apart a tower beside the brick it picks (docs/ARCHITECTURE.md "Physics: only
// a loose brick is moved aside"). The scene is tower3's with blue made a 2x4, as the 2x4 deck of
// a bridge scene lies beside a pillar after a drop.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Simbody.h>

#include "btforge/sim/physics/predicates.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using bt::Status;
using sim::physics::Geometry;
using sim::physics::PoseSnapshot;

const double kDeg = SimTK::Pi / 180.0;
constexpr double kSide = 0.0318, kHeight = 0.0192;  // tower3's 2x2 brick

struct SupportTest : Tower3PhysicsTest {
  // tower3 with blue a 2x4 (twice as long along its x axis).
  static sim::physics::SceneConfig with_long_blue() {
    sim::physics::SceneConfig c = tower->config;
    c.brick(tower->brick("blue")).size = {2 * kSide, kSide, kHeight};
    return c;
  }
  static SimTK::Transform upright(double x, double y, double z, double yaw_deg) {
    return SimTK::Transform(SimTK::Rotation(yaw_deg * kDeg, SimTK::ZAxis), SimTK::Vec3(x, y, z));
  }
  // Blue (2x4) flat on the table at the origin turned `yaw_deg`, red one brick height up at
  // `along` m along blue's long axis and `across` m across it, turned `red_yaw_deg`; green far
  // away.
  static PoseSnapshot long_blue_and_red_above(double yaw_deg, double along, double across, double red_yaw_deg) {
    PoseSnapshot s;
    s.bricks = sim::physics::PerBrick<SimTK::Transform>(tower->config.bricks.size());
    s.merges = sim::physics::PerBrick<sim::physics::Merge>(tower->config.bricks.size());
    const double c = std::cos(yaw_deg * kDeg), sn = std::sin(yaw_deg * kDeg);
    s.bricks[tower->brick("blue")] = upright(0.0, 0.0, kHeight / 2, yaw_deg);
    s.bricks[tower->brick("red")] =
        upright(along * c - across * sn, along * sn + across * c, 1.5 * kHeight, red_yaw_deg);
    s.bricks[tower->brick("green")] = upright(0.2, 0.2, kHeight / 2, 0.0);
    return s;
  }
  // What the test before this one judged: the centres within 0.75 of the two half longer sides.
  static bool circle_says_on(double along, double across) {
    return std::hypot(along, across) < 0.75 * (kSide + kSide / 2);
  }
  static sim::BodyPose body(const std::string& name, double x, double y, double z, double yaw_deg) {
    sim::BodyPose p;
    p.name = name;
    p.position[0] = x;
    p.position[1] = y;
    p.position[2] = z;
    const SimTK::Quaternion q = SimTK::Rotation(yaw_deg * kDeg, SimTK::ZAxis).convertRotationToQuaternion();
    for (int k = 0; k < 4; ++k) p.orientation[k] = q[k];
    return p;
  }
  static void settle(sim::physics::PhysicsWorld& world) {
    for (int t = 0; t < 50 && !world.at_rest(); ++t) world.advance();
    ASSERT_TRUE(world.at_rest());
  }
  static bool holds(sim::physics::PhysicsWorld& world, const std::string& literal) {
    return world.evaluate(tower->literal(literal));
  }
};

TEST_F(SupportTest, ABrickLiesOnAnotherExactlyWhereTheirRectanglesOverlap) {
  const sim::physics::SceneConfig c = with_long_blue();
  const Geometry g(c);
  const int red = tower->brick("red"), blue = tower->brick("blue");
  // Each case one a circle round the centres gets wrong. Red's side and blue's half width are
  // 31.8 mm together across, red's half side and blue's half length 47.7 mm along.
  struct Case {
    double yaw, along, across, red_yaw;  // blue's yaw; red's place in blue's frame; red's yaw
    bool on;
  };
  const Case cases[] = {
      {0, 0.0, 0.033, 0, false},    // beside blue's long side, 1.2 mm off
      {0, 0.010, 0.033, 0, false},  // the bridge scene: 34.5 mm between centres
      {90, 0.040, 0.0, 90, true},   // over blue's end, 7.7 mm deep
      {90, 0.0, 0.034, 90, false},  // beside it, 2.2 mm off
      {30, 0.041, 0.0, 30, true},   // turned with blue, over its end
      {30, 0.0, 0.033, 30, false},  // turned with blue, beside it
      // Red square to the table, blue at 30 degrees, 40 mm off at 45 degrees to blue's long
      // axis: a corner of red 6.9 mm deep over blue.
      {30, 0.028284, 0.028284, 0, true},
  };
  for (const Case& k : cases) {
    const std::string what = "yaw " + std::to_string(k.yaw) + ", along " + std::to_string(k.along) + ", across " +
                             std::to_string(k.across) + ", red's yaw " + std::to_string(k.red_yaw);
    ASSERT_NE(circle_says_on(k.along, k.across), k.on) << what << ": not a case the circle gets wrong";
    const PoseSnapshot s = long_blue_and_red_above(k.yaw, k.along, k.across, k.red_yaw);
    EXPECT_EQ(g.rests_on_top(s, blue), k.on ? red : -1) << what;
  }
  // A brick stacked centred lies on the one below at any yaw of either, and nothing lies on it.
  for (double yaw : {0.0, 30.0, 90.0}) {
    const PoseSnapshot s = long_blue_and_red_above(yaw, 0.0, 0.0, yaw + 45.0);
    EXPECT_EQ(g.rests_on_top(s, blue), red) << yaw;
    EXPECT_EQ(g.rests_on_top(s, red), -1) << yaw;
  }
}

TEST_F(SupportTest, ABrickOverTheFootprintButAboveTheTopFaceDoesNotLieOnIt) {
  const sim::physics::SceneConfig c = with_long_blue();
  const Geometry g(c);
  PoseSnapshot s = long_blue_and_red_above(0, 0.020, 0.0, 0);
  ASSERT_EQ(g.rests_on_top(s, tower->brick("blue")), tower->brick("red"));
  // 5 mm clear of blue's top (held up by something else): no contact.
  s.bricks[tower->brick("red")].updP()[2] += 0.005;
  EXPECT_EQ(g.rests_on_top(s, tower->brick("blue")), -1);
}

TEST_F(SupportTest, PickingA2x4LyingBesideATowerLeavesTheTowerStanding) {
  // Red on the target, green aligned on red, blue (2x4) on the table 1.2 mm from red's side
  // and 10 mm along: green's centre is 34.5 mm from blue's, one brick height up, as the bridge
  // scene's p2 on p1 beside the dropped deck. Green does not touch blue, so the pick takes blue
  // and moves nothing else.
  const sim::physics::SceneConfig c = with_long_blue();
  auto world = tower->world(&c);
  ASSERT_TRUE(world->set_brick_pose(body("red", 0.0, 0.0, kHeight / 2, 0.0)));
  ASSERT_TRUE(world->set_brick_pose(body("green", 0.0, 0.0, 1.5 * kHeight, 0.0)));
  ASSERT_TRUE(world->set_brick_pose(body("blue", 0.010, kSide + 0.0012, kHeight / 2, 0.0)));
  settle(*world);
  ASSERT_TRUE(holds(*world, "on(red,target)"));
  ASSERT_TRUE(holds(*world, "on(green,red)"));
  ASSERT_TRUE(holds(*world, "on(blue,table)"));
  ASSERT_EQ(run_action(*world, tower->action("pick(blue,table)"), 600), Status::Success) << world->last_failure();
  EXPECT_TRUE(holds(*world, "holding(blue)"));
  EXPECT_TRUE(holds(*world, "on(green,red)"));
  EXPECT_TRUE(holds(*world, "on(red,target)"));
  EXPECT_EQ(world->dead_end(), "");
}

TEST_F(SupportTest, ABrickOnATowerThatAlsoRestsOnTheBrickToPickIsNotMovedAside) {
  // Blue (2x4) aligned on red, which stands on the target, overhangs green lying loose beside
  // red: blue does rest on green, but it is on(blue, red), an atom moving it aside would undo
  // (and the tree would then build again). The pick ends as a dead end instead.
  const sim::physics::SceneConfig c = with_long_blue();
  auto world = tower->world(&c);
  ASSERT_TRUE(world->set_brick_pose(body("red", 0.0, 0.0, kHeight / 2, 0.0)));
  ASSERT_TRUE(world->set_brick_pose(body("blue", 0.0, 0.0, 1.5 * kHeight, 0.0)));
  ASSERT_TRUE(world->set_brick_pose(body("green", kSide + 0.0012, 0.0, kHeight / 2, 0.0)));
  settle(*world);
  ASSERT_TRUE(holds(*world, "on(blue,red)"));
  ASSERT_TRUE(holds(*world, "on(green,table)"));
  EXPECT_EQ(run_action(*world, tower->action("pick(green,table)"), 600), Status::Failure);
  EXPECT_NE(world->last_failure().find("moving it aside would undo that"), std::string::npos) << world->last_failure();
  EXPECT_NE(world->dead_end(), "");
  EXPECT_TRUE(holds(*world, "on(blue,red)"));
  EXPECT_TRUE(holds(*world, "on(green,table)"));
}

}  // namespace
}  // namespace btforge::testing
