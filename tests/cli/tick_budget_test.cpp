// evolve and compare judge every tree with the tick limit `run` gives the task (its default:
// sim::task_max_ticks of the planner's tree) unless --max-ticks or the ga: section sets one, keep
// it on --resume, and count the episodes that ended at the limit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::fresh_test_dir;
using testing::read_all;
using testing::run_cli;

// domains/door.yaml with a move that takes 1500 ticks: the planner's tree needs more than the
// GaConfig default of 1000 ticks to reach the goal.
std::string slow_door(const std::string& dir) {
  std::string text = read_all(std::string(BTFORGE_SOURCE_DIR) + "/domains/door.yaml");
  const std::string from = "duration: 5";
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + 1))
    text.replace(at, from.size(), "duration: 1500");
  const std::string path = dir + "/slow_door.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(CliTickBudget, EvolveSizesTheLimitAsRunDoes) {
  const std::string dir = fresh_test_dir("tick_evolve");
  const std::string domain = slow_door(dir);
  const auto r = run_cli("evolve " + domain + " --generations 2 --population 4 --seed 1 --quiet --out " + dir + "/ev");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = nlohmann::json::parse(read_all(dir + "/ev/summary.json"));
  EXPECT_GT(s["config"]["max_ticks"].get<std::uint64_t>(), 3000u);
  EXPECT_EQ(s["planner_goal_rate"].get<double>(), 1.0);
  EXPECT_EQ(s["planner_timeouts"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(s["held_out_planner"]["timeouts"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(r.out.find("raise --max-ticks"), std::string::npos) << r.out;
}

TEST(CliTickBudget, ALimitTooShortIsCountedAndNamed) {
  const std::string dir = fresh_test_dir("tick_short");
  const std::string domain = slow_door(dir);
  const auto r = run_cli("evolve " + domain +
                         " --generations 2 --population 4 --seed 1 --max-ticks 1000 --quiet --out " + dir + "/ev");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = nlohmann::json::parse(read_all(dir + "/ev/summary.json"));
  EXPECT_EQ(s["config"]["max_ticks"].get<std::uint64_t>(), 1000u);
  EXPECT_EQ(s["planner_timeouts"].get<std::uint64_t>(), s["planner_episodes"].get<std::uint64_t>());
  EXPECT_NE(r.out.find("at the tick limit"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("raise --max-ticks"), std::string::npos) << r.out;
}

TEST(CliTickBudget, ResumeKeepsTheLimitAndRefusesAnother) {
  const std::string dir = fresh_test_dir("tick_resume");
  const std::string domain = slow_door(dir);
  const std::string out = dir + "/ev";
  ASSERT_EQ(
      run_cli("evolve " + domain + " --generations 2 --population 4 --seed 1 --max-ticks 4000 --quiet --out " + out)
          .exit_code,
      0);
  const auto refused = run_cli("evolve " + domain + " --resume " + out + " --generations 3 --max-ticks 5000 --quiet");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--max-ticks 5000 contradicts the run"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("which has --max-ticks 4000"), std::string::npos) << refused.err;
  const auto resumed = run_cli("evolve " + domain + " --resume " + out + " --generations 3 --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto s = nlohmann::json::parse(read_all(out + "/summary.json"));
  EXPECT_EQ(s["config"]["max_ticks"].get<std::uint64_t>(), 4000u);
}

TEST(CliTickBudget, CompareSizesTheLimitAsRunDoes) {
  const std::string dir = fresh_test_dir("tick_compare");
  const std::string domain = slow_door(dir);
  const auto r =
      run_cli("compare " + domain + " --runs 1 --generations 1 --population 2 --episodes 3 --ga-episodes 1 " +
              "--quiet --json --out " + dir + "/cmp");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto c = nlohmann::json::parse(r.out);
  EXPECT_GT(c["max_ticks"].get<std::uint64_t>(), 3000u);
  ASSERT_EQ(c["results"][0]["method"], "planner");
  EXPECT_EQ(c["results"][0]["timeouts"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(c["results"][0]["goal_rate"].get<double>(), 1.0);

  const auto short_limit = run_cli("compare " + domain + " --runs 1 --generations 1 --population 2 --episodes 3 " +
                                   "--ga-episodes 1 --max-ticks 1000 --quiet --out " + dir + "/cmp_short");
  ASSERT_EQ(short_limit.exit_code, 0) << short_limit.err;
  EXPECT_NE(short_limit.out.find("raise --max-ticks"), std::string::npos) << short_limit.out;
  const auto j = nlohmann::json::parse(read_all(dir + "/cmp_short/comparison.json"));
  EXPECT_EQ(j["results"][0]["timeouts"].get<std::uint64_t>(), 3u);
  EXPECT_NE(read_all(dir + "/cmp_short/report.md").find("raise --max-ticks"), std::string::npos);
}

}  // namespace
}  // namespace btforge
