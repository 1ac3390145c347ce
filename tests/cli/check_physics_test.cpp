// btforge check on the physics: section: every error `run --world physics` would report about
// the scene, at file:line:col, before anything is planned or run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::read_all;
using testing::run_cli;

#ifdef BTFORGE_HAS_PHYSICS

// `domain` (a path in the source tree) with `from` replaced by `to`, written to a temp file.
std::string edited(const std::string& domain, const std::string& from, const std::string& to) {
  std::string text = read_all(std::string(BTFORGE_SOURCE_DIR) + "/" + domain);
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("no " + from + " in " + domain);
  text.replace(at, from.size(), to);
  const std::string path =
      ::testing::TempDir() + "edited_" + std::to_string(std::hash<std::string>{}(from + to)) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

int error_lines(const std::string& err) {
  int n = 0;
  for (std::size_t at = err.find("error:"); at != std::string::npos; at = err.find("error:", at + 1)) ++n;
  return n;
}

TEST(CliCheckPhysics, ShippedScenesAreValidWithTheirCarryHeight) {
  for (const char* d : {"tower3", "tower5", "towers2x3", "towers4x3", "reverse4", "mixed16"}) {
    const auto r = run_cli(std::string("check domains/") + d + ".yaml");
    EXPECT_EQ(r.exit_code, 0) << d << ": " << r.err;
    EXPECT_NE(r.out.find("physics scene:"), std::string::npos) << r.out;
  }
  const auto r = run_cli("check domains/tower5.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["physics"]["bricks"], 5);
  EXPECT_NEAR(j["physics"]["carry_height"].get<double>(), 6 * 0.0192 + 0.02, 1e-9);
}

TEST(CliCheckPhysics, SpotMissingFromPlacesIsOneErrorNamingIt) {
  const std::string path =
      edited("domains/reverse4.yaml",
             "    spot_b: {kind: spot, at: [0.06, 0.0, 0], tolerance: 0.005, yaw_tolerance_deg: 10}\n", "");
  const auto r = run_cli("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(error_lines(r.err), 1) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(std::regex_replace(path, std::regex(R"([.])"), R"(\.)") +
                                                  R"(:\d+:\d+: error: object 'spot_b' .* physics\.places)")))
      << r.err;
}

TEST(CliCheckPhysics, CarryHeightBelowTheTallestStackIsAnError) {
  // The 6-brick tower of the issue with tower3's carry_height would crawl at run time.
  const std::string path = edited("domains/tower5.yaml", "speed: 0.25,", "speed: 0.25, carry_height: 0.10,");
  const auto r = run_cli("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(error_lines(r.err), 1) << r.err;
  EXPECT_TRUE(
      std::regex_search(r.err, std::regex(R"(:\d+:\d+: error: physics\.gripper\.carry_height 0\.100 m is too low)")))
      << r.err;
}

// A scene copied from the old shipped encoding: place over every support deletes clear(table).
TEST(CliCheckPhysics, DeletingClearOfTheTableIsAnErrorWithTheFix) {
  const std::string path =
      edited("domains/reverse4.yaml", "params: {x: brick, s: stackable}", "params: {x: brick, s: support}");
  const auto r = run_cli("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(
      std::regex_search(r.err, std::regex(R"(:\d+:\d+: error: action place deletes clear\(s\), but s can be )"
                                          R"(table \(a place of kind table\) and clear\(table\) always holds)")))
      << r.err;
  EXPECT_NE(r.err.find("place_on_table"), std::string::npos) << r.err;
}

TEST(CliCheckPhysics, InitThatTheStartLayoutContradictsIsAnError) {
  const std::string path = edited("domains/reverse4.yaml", "on(green, red)", "on(green, table)");
  const auto r = run_cli("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex(R"(:33:\d+: error: init literal on\(green,table\) does not hold in )"
                                                  R"(the start layout: green starts on red)")))
      << r.err;
}

TEST(CliCheckPhysics, BadPhysicsValueIsReportedByCheckNotOnlyByRun) {
  const std::string path = edited("domains/tower3.yaml", "mass: 0.006}", "mass: heavy}");
  const auto r = run_cli("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex(R"(:\d+:\d+: error: physics\.brick\.mass must be a number)")))
      << r.err;
}

// A scene check refuses (here two bricks start at one place) is refused by every command that
// runs the domain, in the symbolic world too, with check's own message and exit code: that world
// would otherwise take one tick per action instead of the scene's skills, and say nothing.
TEST(CliCheckPhysics, EveryRunningCommandRefusesASceneCheckRefuses) {
  const std::string path =
      edited("domains/tower3.yaml", "green: {start: [0.10, 0.0, 0]}", "green: {start: [0.05, 0.0866, 0]}");
  const auto checked = run_cli("check " + path);
  ASSERT_EQ(checked.exit_code, 2);
  ASSERT_NE(checked.err.find(path + ":"), std::string::npos) << checked.err;
  ASSERT_NE(checked.err.find("overlap at the start"), std::string::npos) << checked.err;
  const std::string dir = testing::fresh_test_dir("scene_refused");
  for (const std::string& command : {"run " + path + " --episodes 1", "run " + path + " --world physics --episodes 1",
                                     "evolve " + path + " --generations 1 --out " + dir + "/evolve",
                                     "compare " + path + " --runs 1 --generations 1 --out " + dir + "/compare",
                                     "show " + path + " --episode --format text"}) {
    const auto r = run_cli(command);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.out;
    EXPECT_EQ(r.err, checked.err) << command;
  }
  // Refused before a run directory is made.
  EXPECT_FALSE(std::filesystem::exists(dir + "/evolve"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/compare"));
}

// The commands that only read the domain refuse it too, the lean front's plan included: a tree
// planned from a domain check refuses would meet the error only at `run` (it did, before).
TEST(CliCheckPhysics, PlanAndShowRefuseASceneCheckRefuses) {
  const std::string path =
      edited("domains/tower3.yaml", "green: {start: [0.10, 0.0, 0]}", "green: {start: [0.05, 0.0866, 0]}");
  const auto checked = run_cli("check " + path);
  ASSERT_EQ(checked.exit_code, 2);
  const std::string picture = testing::fresh_test_dir("scene_refused_plan") + "/tree.svg";
  for (const std::string& command :
       {"plan " + path, "plan " + path + " --format dot", "plan " + path + " --json",
        "plan " + path + " --format svg -o " + picture, "show " + path, "show " + path + " --format json"}) {
    const auto r = run_cli(command);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.out;
    EXPECT_EQ(r.err, checked.err) << command;
  }
  EXPECT_FALSE(std::filesystem::exists(picture));
  // --json answers on stdout with check's located error.
  const auto json = run_cli("plan " + path + " --json");
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_NE(j.dump().find("overlap at the start"), std::string::npos) << json.out;
  // A bad value in the section, refused at its line and column as check does.
  const std::string mass = edited("domains/tower3.yaml", "mass: 0.006}", "mass: heavy}");
  const auto plan = run_cli("plan " + mass + " --format genome");
  EXPECT_EQ(plan.exit_code, 2);
  EXPECT_TRUE(std::regex_search(plan.err, std::regex(R"(:45:\d+: error: physics\.brick\.mass must be a number)")))
      << plan.err;
  EXPECT_EQ(plan.out, "");
}

#endif

}  // namespace
}  // namespace btforge
