// --json on a failing command: a program reads why on stdout, as one object, with the exit
// code the command would give without --json (cli/json_errors.hpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;

// A domain with one misspelt predicate at 9:26 (the add list of `wash`).
std::string typo_domain() {
  const std::string dir = testing::fresh_test_dir("json_errors");
  const std::string path = dir + "/typo.yaml";
  std::ofstream(path)
      << "domain: typo\ntypes:\n  item: [cup]\n  place: [shelf, sink]\npredicates:\n"
         "  at: [item, place]\n  washed: [item]\nactions:\n  wash: {params: {i: item}, add: [wahsed(i)]}\n"
         "init: [at(cup, shelf)]\ngoal: [washed(cup)]\n";
  return path;
}

// A valid domain whose goal literal lit(b), at 14:15, no action adds: a warning, and no plan.
std::string unreachable_goal_domain(const std::string& name) {
  const std::string path = testing::fresh_test_dir(name) + "/d.yaml";
  std::ofstream(path) << "domain: d\ntypes:\n  spot: [a, b]\npredicates:\n  at: [spot]\n  lit: [spot]\n"
                         "actions:\n  go:\n    params: {from: spot, to: spot}\n    pre: [at(from)]\n"
                         "    add: [at(to)]\n    del: [at(from)]\n"
                         "init: [at(a)]\ngoal: [at(b), lit(b)]\n";
  return path;
}

nlohmann::json parsed(const testing::CliResult& r) {
  EXPECT_FALSE(r.out.empty()) << r.err;
  return nlohmann::json::parse(r.out, nullptr, false);
}

TEST(CliJsonErrors, CheckOfAnInvalidDomainGivesItsErrorsAsObjects) {
  const std::string path = typo_domain();
  const auto r = run_cli("check " + path + " --json");
  EXPECT_EQ(r.exit_code, 2);
  const nlohmann::json j = parsed(r);
  ASSERT_TRUE(j.is_object()) << r.out;
  EXPECT_EQ(j["valid"], false);
  EXPECT_EQ(j["command"], "check");
  EXPECT_EQ(j["exit_code"], 2);
  ASSERT_EQ(j["errors"].size(), 1u) << r.out;
  const nlohmann::json& e = j["errors"][0];
  EXPECT_EQ(e["file"], path);
  EXPECT_EQ(e["line"], 9);
  EXPECT_EQ(e["column"], 35);
  EXPECT_EQ(e["severity"], "error");
  EXPECT_NE(e["message"].get<std::string>().find("unknown predicate 'wahsed'"), std::string::npos) << r.out;
  // stderr still has the human form.
  EXPECT_NE(r.err.find(path + ":9:35: error: unknown predicate"), std::string::npos) << r.err;
}

TEST(CliJsonErrors, EveryCommandAnswersOnStdoutWithItsOwnExitCode) {
  const std::string path = typo_domain();
  for (const std::string command : {"plan", "run", "show", "evolve", "compare"}) {
    const std::string out = command == "evolve" || command == "compare" ? " --out " + path + ".d" + command : "";
    // show has no --json: a tree asked for as --format json on stdout is JSON too.
    const std::string json = command == "show" ? " --genome x --format json" : " --json";
    const auto r = run_cli(command + " " + path + out + json);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    const nlohmann::json j = parsed(r);
    ASSERT_TRUE(j.is_object()) << command << ": " << r.out;
    EXPECT_EQ(j["command"], command);
    EXPECT_EQ(j["valid"], false) << command;
    ASSERT_FALSE(j["errors"].empty()) << command;
    EXPECT_EQ(j["errors"][0]["line"], 9) << command;
  }
}

TEST(CliJsonErrors, AGoalWithoutAPlanIsValidInputWithStatusNoPlan) {
  const auto r = run_cli("run " + unreachable_goal_domain("json_no_plan") + " --json");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const nlohmann::json j = parsed(r);
  ASSERT_TRUE(j.is_object()) << r.out;
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["status"], "no_plan");
  ASSERT_FALSE(j["errors"].empty());
  EXPECT_NE(j["errors"][0]["message"].get<std::string>().find("no plan"), std::string::npos) << r.out;
}

TEST(CliJsonErrors, AUsageErrorIsReportedToo) {
  const auto r = run_cli("run domains/tower3.yaml --episodes 0 --json");
  EXPECT_EQ(r.exit_code, 2);
  const nlohmann::json j = parsed(r);
  ASSERT_TRUE(j.is_object()) << r.out;
  ASSERT_FALSE(j["errors"].empty());
  EXPECT_NE(j["errors"][0]["message"].get<std::string>().find("--episodes"), std::string::npos) << r.out;
  // Without --json, stdout stays empty.
  EXPECT_TRUE(run_cli("run domains/tower3.yaml --episodes 0").out.empty());
}

TEST(CliJsonErrors, CheckWarningsAreObjectsToo) {
  const auto w = run_cli("check " + unreachable_goal_domain("json_warning") + " --json");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const nlohmann::json j = parsed(w);
  ASSERT_EQ(j["warnings"].size(), 1u) << w.out;
  EXPECT_EQ(j["warnings"][0]["line"], 14);
  EXPECT_EQ(j["warnings"][0]["column"], 15);
  EXPECT_EQ(j["warnings"][0]["severity"], "warning");
}

}  // namespace
}  // namespace btforge
