// btforge plan when PA-BT gives up: the complete search's tree, its method in --json, exit 3
// with "unsolvable (proved: ...)" or "gave up (limit ...)", and --replan on the search's tree.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;

TEST(CliPlanSearch, TreeFromTheSearchWherePabtGivesUp) {
  const auto pabt = run_cli("plan tests/planner/data/pabt_gives_up.yaml --method pabt");
  EXPECT_EQ(pabt.exit_code, 3);
  EXPECT_NE(pabt.err.find("expansion cycle"), std::string::npos) << pabt.err;
  const auto r = run_cli("plan tests/planner/data/pabt_gives_up.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["method"], "search-gbfs-ff");
  EXPECT_GT(j["plan_length"].get<int>(), 0);
  EXPECT_EQ(j["executed_actions"], j["plan_length"]);
  EXPECT_GE(j["searches"].get<int>(), 1);
  EXPECT_EQ(j["time_limits"], 0);  // the search stopped on its own, not at the CPU-time safety net
  const auto d = nlohmann::json::parse(run_cli("plan domains/door.yaml --json").out);
  EXPECT_EQ(d["method"], "pabt");
  // tower3: PA-BT's plan equals the lower bound, so no quality search runs.
  EXPECT_EQ(nlohmann::json::parse(run_cli("plan domains/tower3.yaml --json").out)["searches"], 0);
}

TEST(CliPlanSearch, ProvedUnsolvableAndGaveUpExitThree) {
  const auto u = run_cli("plan tests/planner/data/pigeonhole.yaml");
  EXPECT_EQ(u.exit_code, 3);
  EXPECT_NE(u.err.find("unsolvable (proved: "), std::string::npos) << u.err;
  const auto g = run_cli("plan tests/planner/data/pabt_gives_up.yaml --max-states 2 --json");
  EXPECT_EQ(g.exit_code, 3);
  EXPECT_EQ(nlohmann::json::parse(g.out)["reason"].get<std::string>().rfind("gave up (limit", 0), 0u) << g.out;
}

TEST(CliPlanSearch, ReplanRecoversTheSearchTreeFromRandomActionFailures) {
  const auto r =
      run_cli("run tests/planner/data/pabt_gives_up.yaml --episodes 10 --action-failure 0.3 --seed 3 --replan --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["successes"], 10) << r.out;
}

}  // namespace
}  // namespace btforge
