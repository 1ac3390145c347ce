// The physics: section: tower3's values, and located errors for bad sections.
#include <gtest/gtest.h>

#include <array>

#include <algorithm>
#include <regex>

#include "tests/common/param_name.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using sim::physics::parse_scene_config;

// tower3 with its physics: section replaced by `physics`.
std::string tower_with_physics(const std::string& physics) {
  std::string text = slurp(source_path("domains/tower3.yaml"));
  text = text.substr(0, text.find("\nphysics:"));
  return text + "\n" + physics;
}

sim::physics::SceneConfigResult parse_text(const std::string& text) {
  static std::vector<std::unique_ptr<model::Domain>> keep;  // the config points at nothing, but be safe
  auto loaded = model::load_domain_text(text, "t.yaml");
  if (!loaded.domain) throw std::runtime_error(loaded.diagnostics.front().str());
  keep.push_back(std::make_unique<model::Domain>(std::move(*loaded.domain)));
  return parse_scene_config(*keep.back());
}

std::string first_error(const sim::physics::SceneConfigResult& r) {
  for (const auto& d : r.diagnostics)
    if (d.severity == model::Severity::Error) return d.str();
  return "";
}

const char* kValid = R"(physics:
  brick: {size: [0.0318, 0.0318, 0.0192], mass: 0.006}
  bricks:
    red:   {start: [0.05, -0.0866, 0]}
    green: {start: [0.10, 0.0, 0]}
    blue:  {start: [0.05, 0.0866, 90]}
  places:
    table:  {kind: table}
    target: {kind: spot, at: [0.0, 0.0, 0]}
  predicates: {on: on, clear: clear, holding: holding, hand_empty: hand_empty, pressed: pressed}
  actions:
    pick:  {skill: pick, brick: x}
    place: {skill: place, brick: x, onto: s}
    place_on_table: {skill: place, brick: x, onto: t}
    press: {skill: press, brick: x, onto: s}
)";

TEST(SceneConfig, ShippedTower3Parses) {
  auto tower = PhysicsDomain::tower3();
  const auto& c = tower->config;
  EXPECT_EQ(c.bricks.size(), 3u);
  EXPECT_EQ(c.places.size(), 2u);
  EXPECT_DOUBLE_EQ(c.brick_size[2], 0.0192);
  EXPECT_DOUBLE_EQ(c.brick_mass, 0.006);
  EXPECT_EQ(c.predicates.size(), tower->domain.predicates.size());
  EXPECT_EQ(c.actions.size(), tower->domain.actions.size());
}

TEST(SceneConfig, MinimalSectionTakesDefaultsAndDegrees) {
  const auto r = parse_text(tower_with_physics(kValid));
  ASSERT_TRUE(r.config) << first_error(r);
  EXPECT_NEAR(r.config->bricks[2].yaw, 3.14159265358979 / 2, 1e-12);
  EXPECT_DOUBLE_EQ(r.config->contact.stiffness, 1.0e4);
  EXPECT_EQ(r.config->places[1].kind, sim::physics::PlaceKind::Spot);
  // The carry's approach, unless the file gives it: its last 6 cm at 0.1 m/s, stopping over 0.1 s.
  EXPECT_DOUBLE_EQ(r.config->gripper.approach_distance, 0.06);
  EXPECT_DOUBLE_EQ(r.config->gripper.approach_speed, 0.1);
  EXPECT_DOUBLE_EQ(r.config->gripper.approach_stop, 0.1);
}

TEST(SceneConfig, TheCarrysApproachIsReadFromTheGripperSection) {
  std::string physics = kValid;
  physics.insert(physics.find("  bricks:"),
                 "  gripper: {approach_distance: 0.04, approach_speed: 0.05, approach_stop: 0.2}\n");
  const auto r = parse_text(tower_with_physics(physics));
  ASSERT_TRUE(r.config) << first_error(r);
  EXPECT_DOUBLE_EQ(r.config->gripper.approach_distance, 0.04);
  EXPECT_DOUBLE_EQ(r.config->gripper.approach_speed, 0.05);
  EXPECT_DOUBLE_EQ(r.config->gripper.approach_stop, 0.2);
}

struct BadSection {
  const char* name;  // the test name's last part
  std::string physics;
  std::string expected;  // regex on the first error, "file:line:col: error: ..."
};
void PrintTo(const BadSection& b, std::ostream* os) { *os << b.name; }

class SceneConfigErrors : public ::testing::TestWithParam<BadSection> {};

TEST_P(SceneConfigErrors, NamesTheLocation) {
  const auto r = parse_text(tower_with_physics(GetParam().physics));
  EXPECT_FALSE(r.config);
  const std::string e = first_error(r);
  EXPECT_TRUE(std::regex_search(e, std::regex(GetParam().expected))) << e;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::runtime_error("no " + from);
  return s.replace(at, from.size(), to);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneConfigErrors,
    ::testing::Values(
        BadSection{"UnknownKey", replace(kValid, "  brick: {", "  brik: {"),
                   R"(t\.yaml:\d+:3: error: unknown key 'brik')"},
        BadSection{"MassNotANumber", replace(kValid, "mass: 0.006", "mass: heavy"),
                   R"(t\.yaml:\d+:\d+: error: physics.brick.mass must be a number)"},
        BadSection{"MassOutOfRange", replace(kValid, "mass: 0.006", "mass: -1"),
                   R"(error: physics.brick.mass must be in)"},
        BadSection{"UnknownBrick",
                   replace(kValid, "    red:   {start: [0.05, -0.0866, 0]}", "    rouge: {start: [0.05, -0.0866, 0]}"),
                   R"(t\.yaml:\d+:5: error: 'rouge' is not an object)"},
        BadSection{"StartNotThreeNumbers", replace(kValid, "{start: [0.10, 0.0, 0]}", "{start: [0.10, 0.0]}"),
                   R"(must be a list of 3 numbers)"},
        BadSection{"SpotWithoutAt", replace(kValid, "{kind: spot, at: [0.0, 0.0, 0]}", "{kind: spot}"),
                   R"(spot 'target' needs at:)"},
        BadSection{"UnknownGeometricTest", replace(kValid, "pressed: pressed}", "pressed: squashed}"),
                   R"(unknown geometric test 'squashed')"},
        BadSection{"TestWithWrongArity", replace(kValid, "holding: holding,", "holding: hand_empty,"),
                   R"(test hand_empty takes 0 argument)"},
        BadSection{"PredicateWithoutTest", replace(kValid, ", pressed: pressed}", "}"),
                   R"(predicate pressed has no geometric test)"},
        BadSection{"UnknownSkill",
                   replace(kValid, "{skill: press, brick: x, onto: s}", "{skill: squash, brick: x, onto: s}"),
                   R"(unknown skill 'squash')"},
        BadSection{"BrickNotAParameter",
                   replace(kValid, "{skill: place, brick: x, onto: s}", "{skill: place, brick: y, onto: s}"),
                   R"('y' is not a parameter of action place)"},
        BadSection{"PlaceWithoutOnto", replace(kValid, "{skill: place, brick: x, onto: s}", "{skill: place, brick: x}"),
                   R"(action place needs onto:)"},
        BadSection{
            "StepBudgetNotWhole",
            replace(kValid, "  brick: {", "  integrator: {max_steps_per_tick: 2000.5}\n  brick: {"),
            R"(t\.yaml:\d+:\d+: error: physics.integrator.max_steps_per_tick must be a whole number, got 2000.5)"},
        BadSection{"StepBudgetTooSmall",
                   replace(kValid, "  brick: {", "  integrator: {max_steps_per_tick: 3}\n  brick: {"),
                   R"(physics.integrator.max_steps_per_tick must be in \[10, )"},
        BadSection{"TickWorkBudgetTooSmall",
                   replace(kValid, "  brick: {", "  integrator: {max_tick_realizations: 0}\n  brick: {"),
                   R"(t\.yaml:\d+:\d+: error: physics.integrator.max_tick_realizations must be in \[100, )"},
        BadSection{"ApproachSpeedZero", replace(kValid, "  brick: {", "  gripper: {approach_speed: 0}\n  brick: {"),
                   R"(t\.yaml:\d+:\d+: error: physics.gripper.approach_speed must be in \[0.001, 5\])"},
        BadSection{"ApproachDistanceNegative",
                   replace(kValid, "  brick: {", "  gripper: {approach_distance: -0.06}\n  brick: {"),
                   R"(t\.yaml:\d+:\d+: error: physics.gripper.approach_distance must be in \[0, 1\])"},
        BadSection{"ApproachStopNotANumber",
                   replace(kValid, "  brick: {", "  gripper: {approach_stop: soon}\n  brick: {"),
                   R"(t\.yaml:\d+:\d+: error: physics.gripper.approach_stop must be a number)"},
        BadSection{"NoTablePlace", replace(kValid, "    table:  {kind: table}\n", ""),
                   R"(t\.yaml:\d+:\d+: error: object 'table' \(declared at t\.yaml:\d+:\d+\) is neither a brick nor a )"
                   R"(place of the physics scene: add it to physics\.places)"}),
    ParamName());

// A wrong key inside a binding is reported once, at the key: the binding is not then also "has
// no skill" (or "no geometric test") at the map's first line.
TEST(SceneConfig, AnErrorInsideABindingIsReportedOnceAtItsKey) {
  for (const auto& [from, to, expected] : std::vector<std::array<std::string, 3>>{
           {"{skill: place, brick: x, onto: s}", "{skill: place, brick: x, ontoo: s}", "unknown key 'ontoo'"},
           {"pressed: pressed}", "pressed: squashed}", "unknown geometric test 'squashed'"}}) {
    SCOPED_TRACE(to);
    const auto r = parse_text(tower_with_physics(replace(kValid, from, to)));
    EXPECT_FALSE(r.config);
    std::size_t errors = 0;
    std::string all;
    for (const auto& d : r.diagnostics) {
      errors += d.severity == model::Severity::Error;
      all += d.str() + "\n";
    }
    EXPECT_EQ(errors, 1u) << all;
    EXPECT_NE(all.find(expected), std::string::npos) << all;
    EXPECT_EQ(all.find("has no"), std::string::npos) << all;
  }
}

// A section that leaves out its maps gets one error per missing map, at the section, not "must
// be a map" without a location nor one "neither a brick nor a place" per object.
TEST(SceneConfig, MissingMapsAreNamedAtTheSection) {
  const auto r = parse_text(tower_with_physics("physics:\n  bindings: {on: on}\n"));
  EXPECT_FALSE(r.config);
  std::string all;
  for (const auto& d : r.diagnostics) {
    all += d.str() + "\n";
    EXPECT_GT(d.loc.line, 0) << d.str();
  }
  EXPECT_NE(all.find("physics: needs a bricks: map"), std::string::npos) << all;
  EXPECT_NE(all.find("physics: needs an actions: map"), std::string::npos) << all;
  EXPECT_EQ(all.find("neither a brick nor a place"), std::string::npos) << all;
  EXPECT_EQ(all.find("must be a map"), std::string::npos) << all;
}

// The encoding the shipped scenes had: place(x, s) over every support deletes clear(table),
// which always holds in physics, so symbolically the table would hold one brick.
TEST(SceneConfig, DeletingClearOfTheTableIsAnErrorAtTheDeleteWithTheFix) {
  std::string text =
      replace(tower_with_physics(kValid), "params: {x: brick, s: stackable}", "params: {x: brick, s: support}");
  const auto r = parse_text(text);
  EXPECT_FALSE(r.config);
  // The place action's del list, and clear(s) in it.
  const std::string del = "    del: [holding(x), clear(s)]\n  place_on_table:";
  const auto at = text.find(del);
  ASSERT_NE(at, std::string::npos);
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  const auto column = 1 + del.find("clear(s)");
  const std::string where = "t.yaml:" + std::to_string(line) + ":" + std::to_string(column) + ": error: ";
  const std::string error = first_error(r);
  EXPECT_EQ(error.rfind(where, 0), 0u) << error;
  EXPECT_NE(error.find("action place deletes clear(s), but s can be table (a place of kind table) and clear(table) "
                       "always holds in the physics world"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("give place a support type without table"), std::string::npos) << error;
  EXPECT_NE(error.find("place_on_table"), std::string::npos) << error;
}

TEST(SceneConfig, DeletingClearOfTheTableByNameIsAnErrorToo) {
  std::string text =
      replace(tower_with_physics(kValid), "    del: [holding(x)]\n", "    del: [holding(x), clear(t)]\n");
  text = replace(text, "    del: []\n", "    del: [clear(table)]\n");  // press
  const auto r = parse_text(text);
  EXPECT_FALSE(r.config);
  std::string all;
  for (const auto& d : r.diagnostics) all += d.str() + "\n";
  EXPECT_NE(all.find("action place_on_table deletes clear(t), but t can be table"), std::string::npos) << all;
  EXPECT_NE(all.find("action press deletes clear(table), but table is a place of kind table"), std::string::npos)
      << all;
}

TEST(SceneConfig, InitLiteralThatDoesNotHoldIsAnErrorNamingIt) {
  // Green starts on the target spot, but init says on(green, table) and clear(target).
  auto tower = PhysicsDomain::tower3();
  sim::physics::SceneConfig moved = tower->config;
  moved.bricks[1].x = 0.0;
  moved.bricks[1].y = 0.0;
  auto created = sim::physics::PhysicsWorld::create(tower->grounded, moved);
  EXPECT_FALSE(created.world);
  std::string errors;
  for (const auto& d : created.diagnostics)
    if (d.severity == model::Severity::Error) errors += d.str() + "\n";
  EXPECT_NE(errors.find("init literal on(green,table) does not hold"), std::string::npos) << errors;
  EXPECT_NE(errors.find("init literal clear(target) does not hold"), std::string::npos) << errors;
  EXPECT_TRUE(std::regex_search(errors, std::regex(R"(domains/tower3\.yaml:\d+:\d+: error: init literal)"))) << errors;
}

TEST(SceneConfig, NoPhysicsSectionIsAnError) {
  const auto r = parse_text(tower_with_physics(""));
  EXPECT_FALSE(r.config);
  EXPECT_NE(first_error(r).find("no physics: section"), std::string::npos);
}

}  // namespace
}  // namespace btforge::testing

namespace btforge::testing {
namespace {

// A unit mistake (millimetres written as metres) still makes a valid scene, one the gripper
// needs minutes to cross: a warning at the pose, naming the distance and the travel time.
TEST(SceneConfig, APoseFarFromTheGrippersHomeIsWarnedAtItsLocation) {
  std::string physics = kValid;
  const auto replace = [&](const std::string& from, const std::string& to) {
    physics.replace(physics.find(from), from.size(), to);
  };
  replace("green: {start: [0.10, 0.0, 0]}", "green: {start: [50.0, 0.0, 0]}");
  replace("target: {kind: spot, at: [0.0, 0.0, 0]}", "target: {kind: spot, at: [0.0, -3.0, 0]}");
  const auto r = parse_text(tower_with_physics(physics));
  ASSERT_TRUE(r.config) << first_error(r);
  std::vector<model::Diagnostic> far;
  for (const auto& d : r.diagnostics)
    if (d.severity == model::Severity::Warning && d.message.find("from the gripper's home") != std::string::npos)
      far.push_back(d);
  ASSERT_EQ(far.size(), 2u);
  EXPECT_NE(far[0].message.find("the start of brick 'green' is 50 m"), std::string::npos) << far[0].str();
  EXPECT_NE(far[0].message.find("200 s"), std::string::npos) << far[0].str();  // at 0.25 m/s
  EXPECT_NE(far[1].message.find("place 'target' is 3 m"), std::string::npos) << far[1].str();
  const std::string text = tower_with_physics(physics);
  const int line = static_cast<int>(std::count(text.begin(), text.begin() + text.find("green: {start"), '\n')) + 1;
  EXPECT_EQ(far[0].loc.line, line);
  EXPECT_EQ(far[0].loc.column, 20);  // the [ of the start
  // The shipped scale has no such warning.
  for (const auto& d : parse_text(tower_with_physics(kValid)).diagnostics)
    EXPECT_EQ(d.message.find("from the gripper's home"), std::string::npos) << d.str();
}

}  // namespace
}  // namespace btforge::testing
