// Scenes for real tasks (btforge/sim/scene_config.hpp): stacked starts, per-brick sizes and
// masses, the start layout checked against init, the derived carry height, and one located error
// per problem. Simbody-free except where a world is built.
#include <gtest/gtest.h>

#include <regex>

#include "btforge/sim/start_layout.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using sim::physics::parse_scene_config;
using sim::physics::SceneConfigResult;

SceneConfigResult parse_text(const std::string& text) {
  static std::vector<std::unique_ptr<model::Domain>> keep;  // diagnostics name the domain's file
  auto loaded = model::load_domain_text(text, "t.yaml");
  if (!loaded.domain) throw std::runtime_error(loaded.diagnostics.front().str());
  keep.push_back(std::make_unique<model::Domain>(std::move(*loaded.domain)));
  return parse_scene_config(*keep.back());
}

std::vector<std::string> errors(const SceneConfigResult& r) {
  std::vector<std::string> out;
  for (const auto& d : r.diagnostics)
    if (d.severity == model::Severity::Error) out.push_back(d.str());
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::runtime_error("no " + from);
  return s.replace(at, from.size(), to);
}

// reverse4's text, from the shipped file: a 4-brick tower stacked on spot_a.
std::string reverse4() { return slurp(source_path("domains/reverse4.yaml")); }

TEST(SceneLayout, StackedStartIsResolvedBottomUp) {
  const auto r = parse_text(reverse4());
  ASSERT_TRUE(r.config) << joined(errors(r));
  const auto& c = *r.config;
  const auto layout = c.start_layout();
  ASSERT_EQ(layout.size(), 4u);
  const double h = 0.0192;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(layout[i].x, -0.06) << c.bricks[i].name;
    EXPECT_DOUBLE_EQ(layout[i].y, 0.0) << c.bricks[i].name;
    EXPECT_NEAR(layout[i].z, (0.5 + static_cast<double>(i)) * h, 1e-12) << c.bricks[i].name;
    EXPECT_EQ(layout[i].on_brick, i == 0 ? -1 : static_cast<int>(i) - 1) << c.bricks[i].name;
  }
  EXPECT_EQ(c.place(layout[0].on_place).name, "spot_a");
  // home: is the stacked brick's table pose.
  EXPECT_DOUBLE_EQ(c.bricks[3].x, 0.06);
  EXPECT_DOUBLE_EQ(c.bricks[3].y, -0.08);
  EXPECT_NEAR(c.tallest_start_stack(), 4 * h, 1e-12);
}

TEST(SceneLayout, WithoutATablePlaceAStackedBrickNeedsNoHome) {
  std::string t = std::regex_replace(reverse4(), std::regex(R"(  table_top: \[table\][^\n]*\n)"), "");
  t = replace(t, "place: [table_top, spot]", "place: [spot]");
  t = std::regex_replace(t, std::regex(R"(\n  place_on_table:[^\n]*(\n    [^\n]*)*)"), "");
  t = replace(t, "    place_on_table: {skill: place, brick: x, onto: t}\n", "");
  t = replace(t, " clear(table),", "");
  t = replace(t, "    table:  {kind: table}\n", "");
  t = std::regex_replace(t, std::regex(R"(,\s+home: \[[^\]]*\])"), "");
  ASSERT_EQ(t.find("home:"), t.find("home: where"));  // only the comment is left
  // A spot 20 mm from the origin, where a brick without a table pose has its unused x, y.
  t = replace(t, "at: [-0.06, 0.0, 0]", "at: [-0.02, 0.0, 0]");
  const auto r = parse_text(t);
  EXPECT_TRUE(r.config) << joined(errors(r));
}

TEST(SceneLayout, StackedStartIsBuiltAndItsInitHoldsInTheScene) {
  PhysicsDomain reverse("domains/reverse4.yaml");
  auto world = reverse.world();  // throws on an init literal that does not hold
  const auto poses = world->brick_poses();
  ASSERT_EQ(poses.size(), 4u);
  EXPECT_EQ(poses[3].name, "yellow");
  EXPECT_NEAR(poses[3].position[2], 3.5 * 0.0192, 1e-9);
  EXPECT_TRUE(world->evaluate(reverse.literal("on(yellow,blue)")));
  EXPECT_TRUE(world->evaluate(reverse.literal("on(red,spot_a)")));
  EXPECT_FALSE(world->evaluate(reverse.literal("clear(blue)")));
  EXPECT_TRUE(world->evaluate(reverse.literal("clear(spot_b)")));
}

TEST(SceneLayout, EveryBrickMayHaveItsOwnSizeAndMass) {
  const auto r = parse_text(slurp(source_path("domains/mixed16.yaml")));
  ASSERT_TRUE(r.config) << joined(errors(r));
  const auto& c = *r.config;
  ASSERT_EQ(c.bricks.size(), 16u);
  const auto& long1 = c.bricks[0];
  EXPECT_EQ(long1.name, "long1");
  EXPECT_DOUBLE_EQ(long1.size[0], 0.0636);
  EXPECT_DOUBLE_EQ(long1.mass, 0.012);
  const auto& square1 = c.bricks[1];  // takes physics.brick's
  EXPECT_DOUBLE_EQ(square1.size[0], 0.0318);
  EXPECT_DOUBLE_EQ(square1.mass, 0.006);
  EXPECT_DOUBLE_EQ(c.brick_height(2), 0.0384);
  EXPECT_DOUBLE_EQ(c.footprint_radius(0), 0.0318);
  // Derived carry height: the goal's tallest tower (0.0192 + 0.0192 + 0.0384 + 0.0192) plus the
  // tallest carried brick (0.0384) plus approach_clearance (0.02).
  EXPECT_NEAR(c.gripper.carry_height, 0.096 + 0.0384 + 0.02, 1e-9);
}

TEST(SceneLayout, CarryHeightIsDerivedFromTheTallestGoalStack) {
  const auto r = parse_text(slurp(source_path("domains/tower5.yaml")));
  ASSERT_TRUE(r.config) << joined(errors(r));
  EXPECT_NEAR(r.config->gripper.carry_height, 6 * 0.0192 + 0.02, 1e-9);
  // tower3 gives its own, which clears its 3-brick tower.
  EXPECT_DOUBLE_EQ(PhysicsDomain::tower3()->config.gripper.carry_height, 0.10);
}

TEST(SceneLayout, CarryHeightCountsTheStartStackBelowAGoalBrick) {
  // Goal: blue on the already built tower (red on the target, green on red): a 3-brick stack,
  // though the goal names only on(blue, green).
  std::string t = slurp(source_path("domains/tower3.yaml"));
  t = replace(t,
              "init: [hand_empty, on(red, table), on(green, table), on(blue, table),\n"
              "       clear(red), clear(green), clear(blue), clear(table), clear(target)]",
              "init: [hand_empty, on(red, target), on(green, red), on(blue, table), clear(blue), clear(green),\n"
              "       clear(table)]");
  t = replace(t, "goal: [on(red, target), on(green, red), on(blue, green), pressed(green), pressed(blue)]",
              "goal: [on(blue, green)]");
  t = replace(t, "red:   {start: [0.05, -0.0866, 0]}", "red:   {start: {on: target}, home: [0.05, -0.0866, 0]}");
  t = replace(t, "green: {start: [0.10, 0.0, 0]}", "green: {start: {on: red}, home: [0.10, 0.0, 0]}");
  t = replace(t, " carry_height: 0.10,", "");
  const auto r = parse_text(t);
  ASSERT_TRUE(r.config) << joined(errors(r));
  EXPECT_NEAR(r.config->gripper.carry_height, 4 * 0.0192 + 0.02, 1e-9);
}

TEST(SceneLayout, GivenCarryHeightBelowTheTallestStackIsAnErrorAtIt) {
  // tower5 with tower3's carry_height: the 5-brick goal tower plus the carried brick is 0.115 m.
  const std::string text =
      replace(slurp(source_path("domains/tower5.yaml")), "speed: 0.25,", "speed: 0.25, carry_height: 0.10,");
  const auto e = errors(parse_text(text));
  ASSERT_EQ(e.size(), 1u) << joined(e);
  EXPECT_TRUE(std::regex_search(
      e[0], std::regex(R"(t\.yaml:\d+:\d+: error: physics\.gripper\.carry_height 0\.100 m is too low: the goal's )"
                       R"(\(red, green, blue, yellow, white\) tallest stack is 0\.096 m high and the carried brick )"
                       R"(0\.019 m, so it must be at least 0\.115 m)")))
      << e[0];
}

TEST(SceneLayout, AMissingSpotIsOneErrorNamingIt) {
  const std::string text = replace(
      reverse4(), "    spot_b: {kind: spot, at: [0.06, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}\n", "");
  const auto e = errors(parse_text(text));
  ASSERT_EQ(e.size(), 1u) << joined(e);
  EXPECT_TRUE(std::regex_search(e[0], std::regex(R"(^t\.yaml:\d+:\d+: error: object 'spot_b' \(declared at t\.yaml:8:)"
                                                 R"(\d+\) is neither a brick nor a place of the physics scene: add it )"
                                                 R"(to physics\.places)")))
      << e[0];
}

// tower3 built already, studs merged: red on the target, green pressed on red, blue on green.
std::string built_tower3() {
  std::string t = slurp(source_path("domains/tower3.yaml"));
  t = replace(t,
              "init: [hand_empty, on(red, table), on(green, table), on(blue, table),\n"
              "       clear(red), clear(green), clear(blue), clear(table), clear(target)]",
              "init: [hand_empty, on(red, target), on(green, red), on(blue, green), pressed(green),\n"
              "       clear(blue), clear(table)]");
  t = replace(t, "red:   {start: [0.05, -0.0866, 0]}", "red:   {start: {on: target}, home: [0.05, -0.0866, 0]}");
  t = replace(t, "green: {start: [0.10, 0.0, 0]}", "green: {start: {on: red, pressed: true}, home: [0.10, 0.0, 0]}");
  t = replace(t, "blue:  {start: [0.05, 0.0866, 0]}", "blue:  {start: {on: green}, home: [0.05, 0.0866, 0]}");
  return t;
}

TEST(SceneLayout, ABrickMayStartPressedOnTheOneBelowAndPickingPullsItsStudsApart) {
  auto loaded = model::load_domain_text(built_tower3(), "t.yaml");
  ASSERT_TRUE(loaded.domain) << loaded.diagnostics.front().str();
  auto grounded = model::ground(*loaded.domain);
  ASSERT_TRUE(grounded.grounded);
  const auto parsed = parse_scene_config(*loaded.domain);
  ASSERT_TRUE(parsed.config) << joined(errors(parsed));
  auto created = sim::physics::PhysicsWorld::create(*grounded.grounded, *parsed.config);
  ASSERT_TRUE(created.world) << created.diagnostics.front().str();
  auto& world = *created.world;
  const auto& names = grounded.grounded->vocabulary;
  auto leaf = [&](const std::string& name) { return names.find(name)->leaf; };
  EXPECT_TRUE(world.evaluate(leaf("pressed(green)")));
  EXPECT_FALSE(world.evaluate(leaf("pressed(blue)")));
  // Unstack: blue off, then green, whose studs come apart as it is picked.
  ASSERT_EQ(run_action(world, leaf("pick(blue,green)")), bt::Status::Success) << world.last_failure();
  ASSERT_EQ(run_action(world, leaf("place_on_table(blue,table)")), bt::Status::Success) << world.last_failure();
  ASSERT_EQ(run_action(world, leaf("pick(green,red)")), bt::Status::Success) << world.last_failure();
  EXPECT_FALSE(world.evaluate(leaf("pressed(green)")));
  EXPECT_TRUE(world.evaluate(leaf("holding(green)")));
}

// Side by side, touching along a side, or turned clear of each other: no overlap.
TEST(SceneLayout, BricksThatOnlyTouchOrClearWhenTurnedAreApart) {
  const std::string tower3 = slurp(source_path("domains/tower3.yaml"));
  for (const char* green : {"green: {start: [0.0818, -0.0866, 0]}", "green: {start: [0.0818, -0.0548, 0]}",
                            "green: {start: [0.05, -0.0416, 45]}"}) {
    const auto r = parse_text(replace(tower3, "green: {start: [0.10, 0.0, 0]}", green));
    EXPECT_TRUE(r.config) << green << "\n" << joined(errors(r));
  }
}

TEST(SceneLayout, FootprintOverlapIsExactForTurnedRectangles) {
  using sim::physics::Footprint;
  using sim::physics::footprint_overlap;
  const double quarter = 3.14159265358979323846 / 4;
  EXPECT_NEAR(footprint_overlap(Footprint{0, 0, 0.01, 0.01, 0}, Footprint{0.015, 0.018, 0.01, 0.01, 0}), 0.002, 1e-12);
  EXPECT_LT(footprint_overlap(Footprint{0, 0, 0.01, 0.01, 0}, Footprint{0.021, 0, 0.01, 0.01, 0}), 0.0);
  // A 4 x 1 plank turned a quarter of a turn over a square beside it.
  EXPECT_GT(footprint_overlap(Footprint{0, 0, 0.02, 0.005, 2 * quarter}, Footprint{0, 0.022, 0.005, 0.005, 0}), 0.0);
  EXPECT_LT(footprint_overlap(Footprint{0, 0, 0.02, 0.005, 0}, Footprint{0, 0.022, 0.005, 0.005, 0}), 0.0);
  // Diamonds (turned squares) whose corners point at each other.
  EXPECT_LT(footprint_overlap(Footprint{0, 0, 0.01, 0.01, quarter}, Footprint{0.0285, 0, 0.01, 0.01, quarter}), 0.0);
  EXPECT_GT(footprint_overlap(Footprint{0, 0, 0.01, 0.01, quarter}, Footprint{0.028, 0, 0.01, 0.01, quarter}), 0.0);
}

struct BadLayout {
  const char* name;
  std::string text;
  std::string expected;  // regex on the only error
};
void PrintTo(const BadLayout& b, std::ostream* os) { *os << b.name; }

class SceneLayoutErrors : public ::testing::TestWithParam<BadLayout> {};

TEST_P(SceneLayoutErrors, OneLocatedErrorNamingTheBrick) {
  const auto r = parse_text(GetParam().text);
  EXPECT_FALSE(r.config);
  const auto e = errors(r);
  ASSERT_EQ(e.size(), 1u) << joined(e);
  EXPECT_TRUE(std::regex_search(e[0], std::regex(GetParam().expected))) << e[0];
}

const char* kGreen = "    green:  {start: {on: red},    home: [-0.02, -0.08, 0]}";

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneLayoutErrors,
    ::testing::Values(
        BadLayout{"UnknownSupport", replace(reverse4(), "{on: red}", "{on: purple}"),
                  R"(^t\.yaml:47:\d+: error: brick 'green' starts on 'purple', which is neither a brick in )"
                  R"(physics\.bricks nor a spot in physics\.places)"},
        // The brick with the bad start is not reported again as the unknown support of the next.
        BadLayout{"SupportNotAName", replace(reverse4(), "{on: green}", "{on: [green]}"),
                  R"(^t\.yaml:48:\d+: error: physics\.bricks\.blue\.start\.on must be a name$)"},
        BadLayout{"StartMapWithoutOn", replace(reverse4(), "{on: green}", "{}"),
                  R"(^t\.yaml:48:\d+: error: physics\.bricks\.blue\.start needs on: <brick or spot>)"},
        BadLayout{"OnTheTablePlace", replace(reverse4(), "{on: red}", "{on: table}"),
                  R"(^t\.yaml:47:\d+: error: brick 'green' starts on the table place 'table': give its table pose )"
                  R"(as start: \[x, y, yaw_deg\] instead)"},
        BadLayout{"StackedWithoutHome", replace(reverse4(), kGreen, "    green:  {start: {on: red}}"),
                  R"(^t\.yaml:47:5: error: brick 'green' starts on 'red': give it home: \[x, y, yaw_deg\])"},
        BadLayout{"HomeForAFlatBrick",
                  replace(slurp(source_path("domains/tower3.yaml")), "green: {start: [0.10, 0.0, 0]}",
                          "green: {start: [0.10, 0.0, 0], home: [0.2, 0, 0]}"),
                  R"(^t\.yaml:\d+:\d+: error: brick 'green' starts on the table: its start: is its table pose)"},
        BadLayout{"TwoOnOneBrick", replace(reverse4(), "{on: blue}", "{on: green}"),
                  R"(^t\.yaml:49:\d+: error: bricks 'blue' and 'yellow' both start on 'green')"},
        BadLayout{"Cycle", replace(reverse4(), "{on: spot_a}", "{on: yellow}"),
                  R"(^t\.yaml:46:\d+: error: the start layout has a cycle: red on yellow on blue on green on red)"},
        BadLayout{"OverlappingFlatStarts",
                  replace(slurp(source_path("domains/tower3.yaml")), "green: {start: [0.10, 0.0, 0]}",
                          "green: {start: [0.06, -0.07, 0]}"),
                  R"(^t\.yaml:\d+:5: error: bricks 'red' and 'green' overlap at the start \(centres 19\.4 mm )"
                  R"(apart, footprints overlap by 15\.2 mm\))"},
        // Squares overlapping at a corner: their centres are farther apart than the inscribed
        // circles reach, so only an exact footprint test sees it.
        BadLayout{"OverlappingAtACorner",
                  replace(slurp(source_path("domains/tower3.yaml")), "green: {start: [0.10, 0.0, 0]}",
                          "green: {start: [0.075, -0.06, 0]}"),
                  R"(^t\.yaml:\d+:5: error: bricks 'red' and 'green' overlap at the start \(centres 36\.5 mm )"
                  R"(apart, footprints overlap by 5\.2 mm\))"},
        // Turned 45 degrees, 33 mm apart: the corners reach 22.5 mm each.
        BadLayout{"OverlappingWhenTurned",
                  replace(replace(slurp(source_path("domains/tower3.yaml")), "green: {start: [0.10, 0.0, 0]}",
                                  "green: {start: [0.05, -0.0536, 45]}"),
                          "red:   {start: [0.05, -0.0866, 0]}", "red:   {start: [0.05, -0.0866, 45]}"),
                  R"(^t\.yaml:\d+:5: error: bricks 'red' and 'green' overlap at the start \(centres 33\.0 mm )"
                  R"(apart, footprints overlap by 8\.5 mm\))"},
        BadLayout{"OverlappingHomesAtACorner",
                  replace(reverse4(), "home: [-0.02, -0.08, 0]", "home: [-0.035, -0.055, 0]"),
                  R"(^t\.yaml:47:\d+: error: the table poses of bricks 'red' and 'green' overlap \(35\.4 mm apart, )"
                  R"(footprints overlap by 6\.8 mm\))"},
        BadLayout{
            "SpotsAtOnePose",
            replace(reverse4(), "spot_b: {kind: spot, at: [0.06, 0.0, 0]", "spot_b: {kind: spot, at: [-0.06, 0.0, 0]"),
            R"(^t\.yaml:53:5: error: spots 'spot_a' and 'spot_b' coincide \(centres 0\.0 mm apart, )"
            R"(tolerance 5\.0 mm\): a brick on one is on both)"},
        BadLayout{
            "OverlappingSpots",
            replace(reverse4(), "spot_b: {kind: spot, at: [0.06, 0.0, 0]", "spot_b: {kind: spot, at: [-0.04, 0.0, 0]"),
            R"(^t\.yaml:53:5: error: spots 'spot_a' and 'spot_b' overlap \(centres 20\.0 mm apart\): bricks )"
            R"('red' on both would overlap by 11\.8 mm)"},
        BadLayout{"OverlappingHomes", replace(reverse4(), "home: [0.02, -0.08, 0]", "home: [-0.01, -0.08, 0]"),
                  R"(^t\.yaml:48:\d+: error: the table poses of bricks 'green' and 'blue' overlap \(10\.0 mm apart)"},
        BadLayout{"HalfOnASpot",
                  replace(slurp(source_path("domains/tower3.yaml")), "green: {start: [0.10, 0.0, 0]}",
                          "green: {start: [0.02, 0.0, 0]}"),
                  R"(^t\.yaml:\d+:5: error: the table pose of brick 'green' is 20\.0 mm from spot 'target': on it )"
                  R"(needs at most 5\.0 mm, clear of it at least 31\.8 mm)"},
        BadLayout{"SizeOutOfRange",
                  replace(reverse4(), "home: [0.06, -0.08, 0]}", "home: [0.06, -0.08, 0], size: [0.03, 0.03, 2]}"),
                  R"(^t\.yaml:49:\d+: error: physics\.bricks\.yellow\.size must be between 0\.002 and 1 m per side)"},
        // Init and the start layout disagree: the literal, and where the brick starts.
        BadLayout{"InitOnThatDoesNotHold", replace(reverse4(), "on(green, red)", "on(green, table)"),
                  R"(^t\.yaml:33:\d+: error: init literal on\(green,table\) does not hold in the start layout: )"
                  R"(green starts on red \(physics\.bricks\.green at t\.yaml:47:5\))"},
        BadLayout{"InitClearThatDoesNotHold", replace(reverse4(), "clear(yellow)", "clear(yellow), clear(blue)"),
                  R"(^t\.yaml:34:\d+: error: init literal clear\(blue\) does not hold in the start layout: )"
                  R"(yellow starts on blue)"},
        BadLayout{"InitPressed",
                  replace(slurp(source_path("domains/tower3.yaml")), "clear(target)]", "clear(target), pressed(red)]"),
                  R"(error: init literal pressed\(red\) does not hold in the start layout: red starts with its )"
                  R"(studs apart)"},
        BadLayout{"StartsPressedWithoutInitLiteral", replace(built_tower3(), " pressed(green),", ""),
                  R"(^t\.yaml:\d+:5: error: brick green starts pressed, but init has no pressed\(green\))"},
        BadLayout{"PressedOnASpot", replace(built_tower3(), "{on: target}", "{on: target, pressed: true}"),
                  R"(^t\.yaml:\d+:\d+: error: brick 'red' starts on 'target', not on a brick: only a brick on a )"
                  R"(brick can start pressed)"},
        BadLayout{"StartWithoutInitLiteral", replace(reverse4(), "on(yellow, blue),", ""),
                  R"(^t\.yaml:49:5: error: brick yellow starts on blue \(physics\.bricks\.yellow at t\.yaml:49:5\), )"
                  R"(but init has no on\(yellow,blue\))"}),
    [](const ::testing::TestParamInfo<BadLayout>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace btforge::testing
