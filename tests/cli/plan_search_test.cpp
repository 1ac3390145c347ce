// btforge plan when PA-BT gives up: the complete search's tree, its method in --json, exit 3
// with "unsolvable (proved: ...)" or "gave up (limit ...)", and --replan on the search's tree.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <string>

#include "run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;

// The progress line of plan (SolveOptions::progress) is drawn on a terminal only: a stderr
// that is a file or a pipe keeps the summary line alone.
TEST(CliPlanProgress, OnATerminalOnly) {
  const auto file = run_cli("plan domains/tower3.yaml --format genome");
  ASSERT_EQ(file.exit_code, 0) << file.err;
  EXPECT_EQ(file.err.find("plan: work"), std::string::npos) << file.err;
  EXPECT_EQ(file.err.find('\r'), std::string::npos) << file.err;
  EXPECT_NE(file.err.find(": planned ("), std::string::npos) << file.err;
  // script(1) gives the command a terminal; its stdout is what the terminal showed.
  if (testing::run_shell("command -v script").exit_code != 0) GTEST_SKIP() << "no script(1) here";
  const auto tty = testing::run_shell("script -qec '" + std::string(BTFORGE_BINARY) +
                                      " plan domains/tower3.yaml --format genome >/dev/null' /dev/null");
  ASSERT_EQ(tty.exit_code, 0) << tty.out << tty.err;
  EXPECT_NE(tty.out.find("\rplan: work "), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find(", pabt; "), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find(": planned ("), std::string::npos) << tty.out;
}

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
  // Why PA-BT's tree is not the one planned: a note in text mode, the same in --json's notes.
  ASSERT_EQ(j["notes"].size(), 1u) << r.out;
  const std::string note = j["notes"][0];
  EXPECT_EQ(note.rfind("PA-BT made no tree (q7: no way found (", 0), 0u) << note;
  EXPECT_NE(note.find("an expansion cycle"), std::string::npos) << note;
  const std::string tail = "; the tree is the complete search's (search-gbfs-ff)";
  EXPECT_EQ(note.substr(note.size() - std::min(note.size(), tail.size())), tail) << note;
  const auto text = run_cli("plan tests/planner/data/pabt_gives_up.yaml");
  EXPECT_NE(text.err.find("planned (search-gbfs-ff)"), std::string::npos) << text.err;
  EXPECT_NE(text.err.find("btforge: note: " + note + "\n"), std::string::npos) << text.err;
  const auto d = nlohmann::json::parse(run_cli("plan domains/door.yaml --json").out);
  EXPECT_EQ(d["method"], "pabt");
  EXPECT_TRUE(d["notes"].empty()) << d;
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

// --retry-failed-steps says whether it changed the tree: on a costtrap PA-BT's branch goes; where
// a PA-BT action lies outside the plan's regression (toolbot's fix by hand) it stays, and where
// PA-BT's tree is the one planned there is nothing to leave out. Each "why" is in --json and in
// a note on stderr.
TEST(CliPlanSearch, RetryFailedStepsSaysWhenItChangedNothing) {
  const std::string dir = testing::fresh_test_dir("retry_note");
  std::ofstream(dir + "/costtrap.yaml") << R"(domain: cheap_way
types: {thing: [t]}
predicates: {done: [thing], half: [thing]}
actions:
  costly: {params: {x: thing}, pre: [], add: [done(x)], cost: 50}
  first: {params: {x: thing}, pre: [], add: [half(x)], cost: 1}
  second: {params: {x: thing}, pre: [half(x)], add: [done(x)], cost: 1}
init: []
goal: [done(t)]
)";
  std::ofstream(dir + "/toolbot.yaml") << R"(domain: toolbot
types: {tool: [driver], panel: [left, top], loc: [bench, wall, roof]}
predicates: {robot_at: [loc], tool_at: [tool, loc], has: [tool], panel_at: [panel, loc], fixed: [panel],
             empty_hand: []}
actions:
  go: {params: {a: loc, b: loc}, pre: [robot_at(a)], add: [robot_at(b)], del: [robot_at(a)], cost: 4}
  take: {params: {t: tool, l: loc}, pre: [robot_at(l), tool_at(t, l), empty_hand], add: [has(t)],
         del: [tool_at(t, l), empty_hand], cost: 1}
  put: {params: {t: tool, l: loc}, pre: [robot_at(l), has(t)], add: [tool_at(t, l), empty_hand], del: [has(t)],
        cost: 1}
  fix_with_driver: {params: {p: panel, l: loc}, pre: [robot_at(l), panel_at(p, l), has(driver)], add: [fixed(p)],
                    cost: 2}
  fix_by_hand: {params: {p: panel, l: loc}, pre: [robot_at(l), panel_at(p, l), empty_hand], add: [fixed(p)],
                cost: 30}
init: [robot_at(bench), tool_at(driver, bench), empty_hand, panel_at(left, wall), panel_at(top, roof)]
goal: [fixed(left), fixed(top), tool_at(driver, bench), robot_at(bench)]
)";
  const auto applied = run_cli("plan " + dir + "/costtrap.yaml --retry-failed-steps --json");
  ASSERT_EQ(applied.exit_code, 0) << applied.err;
  const auto a = nlohmann::json::parse(applied.out)["retry_failed_steps"];
  EXPECT_EQ(a["applied"], true) << applied.out;
  EXPECT_FALSE(a.contains("why_not"));
  const auto kept = run_cli("plan " + dir + "/toolbot.yaml --retry-failed-steps --json");
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  const auto k = nlohmann::json::parse(kept.out)["retry_failed_steps"];
  EXPECT_EQ(k["applied"], false) << kept.out;
  EXPECT_NE(k["why_not"].get<std::string>().find("is outside the plan's regression"), std::string::npos) << k;
  const auto text = run_cli("plan " + dir + "/toolbot.yaml --retry-failed-steps --format genome");
  EXPECT_NE(text.err.find("note: --retry-failed-steps changed nothing: PA-BT's branch kept ("), std::string::npos)
      << text.err;
  const auto pabt = run_cli("plan " + dir + "/toolbot.yaml --retry-failed-steps --method pabt --format genome");
  EXPECT_NE(pabt.err.find("the tree is PA-BT's own"), std::string::npos) << pabt.err;
  // Without the option nothing is said.
  const auto plain = run_cli("plan " + dir + "/toolbot.yaml --json");
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("retry_failed_steps"));
}

}  // namespace
}  // namespace btforge
