// btforge end to end through its exit codes, messages and JSON.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;

TEST(CliCheck, ValidDomainExitsZeroWithASummary) {
  const auto r = run_cli("check domains/tower3.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("domain 'tower3' is valid"), std::string::npos) << r.out;
}

// A goal literal that can never hold: check still loads the task, but warns at the goal.
TEST(CliCheck, WarnsAtAGoalLiteralNoActionAdds) {
  const std::string dir = testing::fresh_test_dir("unreachable_goal");
  std::ofstream(dir + "/d.yaml") << "domain: d\ntypes:\n  spot: [a, b]\npredicates:\n  at: [spot]\n  lit: [spot]\n"
                                    "actions:\n  go:\n    params: {from: spot, to: spot}\n    pre: [at(from)]\n"
                                    "    add: [at(to)]\n    del: [at(from)]\n"
                                    "init: [at(a)]\ngoal: [at(b), lit(b)]\n";
  const auto r = run_cli("check " + dir + "/d.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("d.yaml:14:15: warning: goal literal lit(b) can never hold (no action adds it)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("goal literal at(b)"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("1 warning(s)"), std::string::npos) << r.out;
  // plan's proof is reported at the same literal.
  const auto planned = run_cli("plan " + dir + "/d.yaml");
  EXPECT_EQ(planned.exit_code, 3) << planned.err;
  EXPECT_NE(planned.err.find("d.yaml:14:15: error: no plan (unreachable)"), std::string::npos) << planned.err;
}

// Legal but almost surely slips: an action that adds and deletes one literal, a precondition
// written twice. check warns at the second place and names the first.
TEST(CliCheck, WarnsAtAnAddedAndDeletedLiteralAndATwiceWrittenPrecondition) {
  const std::string dir = testing::fresh_test_dir("suspicious_actions");
  std::ofstream(dir + "/d.yaml") << "domain: d\ntypes:\n  spot: [a, b]\npredicates:\n  at: [spot]\n"
                                    "actions:\n  go:\n    params: {from: spot, to: spot}\n"
                                    "    pre: [at(from), at(from)]\n"
                                    "    add: [at(to)]\n    del: [at(to)]\n"
                                    "init: [at(a)]\ngoal: [at(b)]\n";
  const auto r = run_cli("check " + dir + "/d.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("d.yaml:9:21: warning: action 'go' has the precondition at(from) twice (also at 9:11)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("d.yaml:11:11: warning: action 'go' adds and deletes at(to): the add wins, so the delete "
                       "does nothing (also at 10:11)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("2 warning(s)"), std::string::npos) << r.out;
}

// The summary counts what the file says: an ADL action is one action however many variants it
// compiles into, and the compiled goal atom is no predicate of the user's.
TEST(CliCheck, SummaryCountsTheFilesActionsAndPredicates) {
  const auto r = run_cli("check tests/model/adl/keys-domain.pddl tests/model/adl/keys-problem.pddl --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["actions"], 3);
  EXPECT_EQ(j["predicates"], 8);
  EXPECT_GT(j["compiled_action_templates"].get<int>(), 3);
  const auto text = run_cli("check tests/model/adl/keys-domain.pddl tests/model/adl/keys-problem.pddl");
  EXPECT_NE(text.out.find("8 predicates, 3 actions (compiled: "), std::string::npos) << text.out;
}

// A derived goal atom is made true by its rules, not by an action: no warning when its rules can
// fire, a warning when they never can.
TEST(CliCheck, ADerivedGoalAtomIsReachableThroughItsRules) {
  const auto r = run_cli("check tests/model/derived/reach-domain.pddl tests/model/derived/reach-problem.pddl");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("goal literal"), std::string::npos) << r.err;
  const std::string dir = testing::fresh_test_dir("underivable_goal");
  std::ofstream(dir + "/d.pddl") << "(define (domain d) (:requirements :strips :derived-predicates)\n"
                                    "  (:predicates (on ?x) (lit ?x) (never ?x))\n"
                                    "  (:derived (lit ?x) (and (on ?x) (never ?x)))\n"
                                    "  (:action switch :parameters (?x) :precondition (lit ?x) :effect (on ?x)))\n";
  std::ofstream(dir + "/p.pddl") << "(define (problem p) (:domain d) (:objects a) (:init)\n  (:goal (lit a)))\n";
  const auto u = run_cli("check " + dir + "/d.pddl " + dir + "/p.pddl");
  EXPECT_EQ(u.exit_code, 0) << u.err;
  EXPECT_NE(u.err.find("p.pddl:2:11: warning: goal literal lit(a) can never hold (its rules need what never holds)"),
            std::string::npos)
      << u.err;
}

TEST(CliCheck, JsonSummaryCountsTheGrounding) {
  const auto r = run_cli("check domains/tower3.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["domain"], "tower3");
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["predicates"], 5);
  EXPECT_EQ(j["actions"], 4);  // pick, place, place_on_table, press
  EXPECT_GT(j["ground_actions"].get<int>(), 0);
}

TEST(CliCheck, MissingFileIsInvalidInput) {
  const auto r = run_cli("check domains/no_such_domain.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_such_domain.yaml"), std::string::npos) << r.err;
}

TEST(CliCheck, YamlSyntaxErrorNamesFileLineAndColumn) {
  const std::string path = ::testing::TempDir() + "broken_domain.yaml";
  {
    std::ofstream out(path);
    out << "domain: broken\ntypes:\n  block: [a, b\npredicates: {}\n";
  }
  const auto r = run_cli("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
}

TEST(CliUsage, UnknownSubcommandAndMissingArgumentsExitTwo) {
  EXPECT_EQ(run_cli("frobnicate").exit_code, 2);
  EXPECT_EQ(run_cli("run").exit_code, 2);
  EXPECT_EQ(run_cli("").exit_code, 2);
  EXPECT_EQ(run_cli("--help").exit_code, 0);
}

// More threads than the machine has: the pool takes what there is, and oneTBB has nothing to warn
// about (its warning went to stderr even under -q).
TEST(CliEvolve, MoreThreadsThanCoresPrintNoTbbWarning) {
  const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
  const auto r = run_cli("evolve domains/tower3.yaml --generations 1 --population 4 --episodes 2 -q --threads " +
                         std::to_string(cores + 2));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("TBB"), std::string::npos) << r.err;
}

// summary.json and --json say what was run: the held-out figures are `btforge run` on these
// files, in this world, under these disturbances and this policy, with held_out_seed.
TEST(CliEvolve, SummaryNamesTheTaskTheWorldAndTheDisturbances) {
  const std::string dir = testing::fresh_test_dir("evolve_task");
  const auto r = run_cli(
      "evolve domains/pddl/door-domain.pddl domains/pddl/door-problem.pddl --generations 1 --population 4 "
      "--episodes 2 --action-failure 0.2 --until goal --held-out 3 -q --json --out " +
      dir + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto printed = nlohmann::json::parse(r.out);
  const auto written = nlohmann::json::parse(testing::read_all(dir + "/run/summary.json"));
  for (const nlohmann::json* p : {&printed, &written}) {
    const nlohmann::json& j = *p;
    EXPECT_EQ(j["domain"], "door");
    EXPECT_EQ(j["problem"], "fetch-cup");
    EXPECT_EQ(j["domain_file"], "domains/pddl/door-domain.pddl");
    EXPECT_EQ(j["problem_file"], "domains/pddl/door-problem.pddl");
    EXPECT_EQ(j["world"], "symbolic");
    EXPECT_EQ(j["disturbances"]["action_failure_probability"], 0.2);
    EXPECT_EQ(j["disturbances"]["drop_probability"], 0.0);
    EXPECT_EQ(j["policy"], "until goal");
  }
}

TEST(CliRun, TowerSolutionSucceedsInEveryEpisode) {
  const auto r =
      run_cli("run domains/tower3.yaml --tree tests/data/tower3.solution.genome --episodes 5 --seed 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"episodes", "successes", "success_rate", "mean_ticks", "mean_cost", "sim_seconds", "wall_seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["episodes"], 5);
  EXPECT_EQ(j["successes"], 5);
  EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(), 1.0);
  // Each action until its effects, timed from where the one before left the hand (the lift or
  // retreat it was halted in first: physics::HandClock), then the tick that finds the goal: the
  // 103 ticks physics takes (`bench_conformance agree --domain domains/tower3.yaml`).
  EXPECT_DOUBLE_EQ(j["mean_ticks"].get<double>(), 103.0);
  EXPECT_NEAR(j["sim_seconds"].get<double>(), 5 * 10.3, 1e-9);
  ASSERT_EQ(j["results"].size(), 5u);
  EXPECT_EQ(j["results"][0]["executed_actions"].size(), 8u);
}

// A tree that acts for ever: its episode's JSON names the first sim::kListedActions (10,000)
// executed actions, says the list was cut and counts them all; a short episode's has no such field.
TEST(CliRun, ALongEpisodeListsTheFirstActionsAndCountsThemAll) {
  const std::string genome = "'s( f( s( holding(red) place_on_table(red,table) ) pick(red,table) ) on(red,target) )'";
  const auto r = run_cli("run domains/tower3.yaml --genome " + genome + " --max-ticks 1000000 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto e = nlohmann::json::parse(r.out)["results"][0];
  EXPECT_EQ(e["outcome"], "timeout");
  EXPECT_EQ(e["executed_actions"].size(), 10000u);
  EXPECT_EQ(e["executed_truncated"], true);
  EXPECT_GT(e["executed_count"].get<std::uint64_t>(), 10000u);
  const auto shorter = run_cli("run domains/tower3.yaml --genome " + genome + " --max-ticks 1000 --json");
  ASSERT_EQ(shorter.exit_code, 0) << shorter.err;
  const auto s = nlohmann::json::parse(shorter.out)["results"][0];
  EXPECT_FALSE(s.contains("executed_truncated"));
  EXPECT_FALSE(s.contains("executed_count"));
  ASSERT_GT(s["executed_actions"].size(), 10u);
  for (std::size_t i = 0; i < s["executed_actions"].size(); ++i)
    EXPECT_EQ(s["executed_actions"][i], e["executed_actions"][i]) << i;
}

// `show --episode` takes run's disturbance flags and --until, with run's defaults: every episode run
// lists by its seed replays there to the same outcome, ticks and reason.
TEST(CliShow, EpisodeReplaysTheFailedEpisodesRunListsBySeed) {
  const std::string flags = " --action-failure 0.1 --until status";
  const auto r = run_cli("run domains/tower3.yaml --episodes 20 --seed 1 --json" + flags);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::size_t failed = 0;
  for (const auto& e : j["results"]) {
    if (e["outcome"] == "success" || ++failed > 3) continue;
    const std::string seed = std::to_string(e["seed"].get<std::uint64_t>());
    const auto s = run_cli("show domains/tower3.yaml --episode --seed " + seed + flags);
    ASSERT_EQ(s.exit_code, 0) << s.err;
    EXPECT_NE(s.err.find("episode seed " + seed + ": " + e["outcome"].get<std::string>() + " after " +
                         std::to_string(e["ticks"].get<std::uint64_t>()) + " ticks: " + e["reason"].get<std::string>()),
              std::string::npos)
        << s.err;
    EXPECT_NE(s.out.find("[-]"), std::string::npos) << s.out;
  }
  EXPECT_GT(failed, 0u);
}

TEST(CliRun, RandomActionFailuresAreReproducibleFromTheSeed) {
  const std::string cmd =
      "run domains/tower3.yaml --tree tests/data/tower3.solution.genome --episodes 20 "
      "--action-failure 0.3 --max-ticks 125 --until status --json --seed ";
  const auto a = nlohmann::json::parse(run_cli(cmd + "11").out);
  const auto b = nlohmann::json::parse(run_cli(cmd + "11").out);
  EXPECT_EQ(a["results"], b["results"]);
  EXPECT_EQ(a["mean_cost"], b["mean_cost"]);
  // A failed action fails its Fallback and so the root: those episodes end early as failures.
  EXPECT_LT(a["successes"].get<int>(), 20);
  EXPECT_LT(a["mean_ticks"].get<double>(), 103.0);  // the 103 of an episode without failures
  bool saw_failure = false;
  for (const auto& e : a["results"])
    if (e["outcome"] == "failure") {
      saw_failure = true;
      EXPECT_EQ(e["reason"], "the tree returned failure");
    }
  EXPECT_TRUE(saw_failure);
  EXPECT_NE(a["results"], nlohmann::json::parse(run_cli(cmd + "12").out)["results"]);
}

TEST(CliRun, UntilGoalTicksAFailedTreeAgainUntilItSucceeds) {
  const std::string cmd = "run domains/tower3.yaml --episodes 20 --action-failure 0.3 --seed 11 --json --until ";
  const auto status = nlohmann::json::parse(run_cli(cmd + "status").out);
  const auto goal = nlohmann::json::parse(run_cli(cmd + "goal").out);
  EXPECT_EQ(status["until"], "status");
  EXPECT_EQ(goal["until"], "goal");
  EXPECT_LT(status["successes"].get<int>(), 20);  // failed actions end those episodes at once
  EXPECT_EQ(goal["successes"].get<int>(), 20);
  std::uint64_t failed_ticks = 0;
  for (const auto& e : goal["results"]) failed_ticks += e["tree_failures"].get<std::uint64_t>();
  EXPECT_GT(failed_ticks, 0u);
  EXPECT_NE(run_cli("run domains/tower3.yaml --until sometimes").exit_code, 0);
}

TEST(CliRun, InlineGenomeAndTextOutput) {
  const auto r = run_cli("run domains/tower3.yaml --genome 's( pick(red,table) place(red,target) )'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("success rate"), std::string::npos) << r.out;
}

TEST(CliRun, BadGenomeNamesTheTokenAndExitsTwo) {
  const auto r = run_cli("run domains/tower3.yaml --genome 's( pick(red,table) fly(red) )'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--genome:1:20: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown leaf 'fly(red)'"), std::string::npos) << r.err;
}

TEST(CliRun, UnclosedGenomeIsAnError) {
  const auto r = run_cli("run domains/tower3.yaml --genome 's( pick(red,table)'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not closed"), std::string::npos) << r.err;
}

TEST(CliRun, AcceptsAtMostOneTreeSource) {
  EXPECT_EQ(
      run_cli("run domains/tower3.yaml --genome 's( hand_empty )' --tree tests/data/tower3.solution.genome").exit_code,
      2);
}

TEST(CliRun, DropInTheSymbolicWorldIsRejected) {
  const auto r = run_cli("run domains/tower3.yaml --tree tests/data/tower3.solution.genome --drop 0.2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--world physics"), std::string::npos) << r.err;
}

TEST(CliRun, OutOfRangeProbabilityIsAUsageError) {
  EXPECT_EQ(run_cli("run domains/tower3.yaml --tree tests/data/tower3.solution.genome --action-failure 1.5").exit_code,
            2);
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

using testing::run_cli;

TEST(CliShow, EveryTextFormatRoundTripsThroughTheTreeReader) {
  const auto genome = run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --format genome");
  ASSERT_EQ(genome.exit_code, 0) << genome.err;
  for (const char* format : {"xml", "json"}) {
    const std::string path = ::testing::TempDir() + "tower3_tree." + format;
    const auto written =
        run_cli(std::string("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --format ") + format +
                " -o " + path);
    ASSERT_EQ(written.exit_code, 0) << written.err;
    const auto back = run_cli("show domains/tower3.yaml --tree " + path + " --format genome");
    ASSERT_EQ(back.exit_code, 0) << back.err;
    EXPECT_EQ(back.out, genome.out) << format;
  }
}

// Without --tree or --genome, show takes the planner's tree, as run does.
TEST(CliShow, WithoutATreeShowsThePlannersTree) {
  const auto planned = run_cli("plan domains/tower3.yaml --format genome");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const auto shown = run_cli("show domains/tower3.yaml --format genome");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_EQ(shown.out, planned.out);
  const auto both = run_cli("show domains/tower3.yaml --tree x.genome --genome 's( hand_empty )'");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("at most one of --tree FILE or --genome TEXT"), std::string::npos) << both.err;
}

TEST(CliShow, TextViewAndDot) {
  const auto text = run_cli("show domains/tower3.yaml --genome 's( f( holding(red) pick(red,table) ) )'");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("action pick(red,table)"), std::string::npos) << text.out;
  const auto dot = run_cli("show domains/tower3.yaml --genome 's( hand_empty )' --format dot");
  ASSERT_EQ(dot.exit_code, 0) << dot.err;
  EXPECT_NE(dot.out.find("digraph"), std::string::npos);
  EXPECT_NE(dot.out.find("ordering=\"out\""), std::string::npos);
}

TEST(CliShow, PngAndSvgThroughGraphviz) {
  const std::string png = ::testing::TempDir() + "tower3_tree.png";
  const auto r = run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --format png -o " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string bytes = testing::read_all(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const auto svg = run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --format svg");
  ASSERT_EQ(svg.exit_code, 0) << svg.err;
  EXPECT_NE(svg.out.find("<svg"), std::string::npos);
  EXPECT_EQ(run_cli("show domains/tower3.yaml --genome 's( hand_empty )' --format png").exit_code, 2);
}

TEST(CliShow, BadXmlTreeFileNamesTheLine) {
  const std::string path = ::testing::TempDir() + "bad_tree.xml";
  {
    std::ofstream out(path);
    out << "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"MainTree\">\n    <Fly name=\"fly(red)\"/>\n"
           "  </BehaviorTree>\n</root>\n";
  }
  const auto r = run_cli("show domains/tower3.yaml --tree " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ":3"), std::string::npos) << r.err;
}

TEST(CliShow, UnknownFormatIsAUsageError) {
  EXPECT_EQ(run_cli("show domains/tower3.yaml --genome 's( hand_empty )' --format pdf").exit_code, 2);
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

using testing::run_cli;

TEST(CliPlan, TowerPlanIsATreeThatRunsToSuccess) {
  const std::string path = ::testing::TempDir() + "tower3_planned.genome";
  const auto planned = run_cli("plan domains/tower3.yaml --format genome -o " + path);
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  EXPECT_NE(planned.err.find("planned"), std::string::npos) << planned.err;
  const auto ran = run_cli("run domains/tower3.yaml --tree " + path + " --json");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  const auto j = nlohmann::json::parse(ran.out);
  EXPECT_EQ(j["successes"], 1);
  EXPECT_EQ(j["results"][0]["unmet_goals"].size(), 0u);
}

TEST(CliPlan, JsonReportsStatisticsAndTheTree) {
  const auto r = run_cli("plan domains/door.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"nodes", "depth", "planning_seconds", "expansions", "conflicts_resolved", "tree", "genome"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "solved");
  EXPECT_GT(j["nodes"].get<int>(), 3);
  EXPECT_GT(j["expansions"].get<int>(), 0);
}

TEST(CliPlan, UnreachableGoalExitsThreeNamingTheLiteral) {
  const std::string path = ::testing::TempDir() + "unreachable.yaml";
  {
    std::ofstream out(path);
    out << "domain: stuck\ntypes:\n  block: [a, b]\npredicates:\n  on: [block, block]\n  clear: [block]\n"
           "actions:\n  touch:\n    params: {x: block}\n    pre: [clear(x)]\n    add: [clear(x)]\n    del: []\n"
           "init: [clear(a), clear(b)]\ngoal: [on(a, b)]\n";
  }
  const auto r = run_cli("plan " + path);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("on(a,b)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no action adds it"), std::string::npos) << r.err;
  const auto j = run_cli("plan " + path + " --json");
  EXPECT_EQ(j.exit_code, 3);
  EXPECT_NE(nlohmann::json::parse(j.out)["reason"].get<std::string>().find("on(a,b)"), std::string::npos);
}

TEST(CliPlan, BadDomainIsInvalidInputNotNoPlan) {
  const std::string path = ::testing::TempDir() + "bad_plan_domain.yaml";
  {
    std::ofstream out(path);
    out << "domain: bad\ntypes:\n  block: [a]\npredicates:\n  clear: [block]\nactions: {}\ninit: [clear(z)]\ngoal: "
           "[]\n";
  }
  const auto r = run_cli("plan " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ":7:"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

using testing::run_cli;

TEST(CliRun, WithoutATreeRunsThePlannersTree) {
  const auto r = run_cli("run domains/blocksworld4.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["successes"], 1);
  EXPECT_GT(j["nodes"].get<int>(), 10);
}

TEST(CliRun, TraceWritesAGroot2LogAndJsonLines) {
  const std::string btlog = ::testing::TempDir() + "tower3_trace.btlog";
  const std::string jsonl = ::testing::TempDir() + "tower3_trace.jsonl";
  ASSERT_EQ(run_cli("run domains/tower3.yaml --tree tests/data/tower3.solution.genome --trace " + btlog).exit_code, 0);
  ASSERT_EQ(run_cli("run domains/tower3.yaml --tree tests/data/tower3.solution.genome --trace " + jsonl).exit_code, 0);
  const std::string bytes = testing::read_all(btlog);
  ASSERT_GT(bytes.size(), 19u);
  EXPECT_EQ(bytes.substr(0, 18), "BTCPP4-FileLogger2");
  EXPECT_EQ(bytes[18], '\x01');
  const std::string lines = testing::read_all(jsonl);
  std::istringstream in(lines);
  std::string line, last;
  int count = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    ++count;
    EXPECT_TRUE(nlohmann::json::accept(line)) << line;
  }
  EXPECT_GT(count, 20);
  EXPECT_EQ(run_cli("run domains/tower3.yaml --tree tests/data/tower3.solution.genome --trace out.txt").exit_code, 2);
}

TEST(CliRun, ReplanRecoversFromRandomActionFailures) {
  const std::string args = "run domains/tower3.yaml --episodes 20 --action-failure 0.2 --seed 5 --json";
  const auto plain = nlohmann::json::parse(run_cli(args + " --until status").out);
  const auto r = run_cli(args + " --until status --replan");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto replanned = nlohmann::json::parse(r.out);
  EXPECT_TRUE(replanned["replan"].get<bool>());
  EXPECT_GE(replanned["successes"].get<int>(), plain["successes"].get<int>());
  EXPECT_LT(plain["successes"].get<int>(), 20);  // without replanning some episodes fail
}

// C7: the default policy ticks a failed tree again, so the planner's tree recovers from random
// failures by itself; every output names the policy.
TEST(CliRun, TheDefaultPolicyIsUntilGoalAndIsNamed) {
  const std::string args = "run domains/tower3.yaml --episodes 20 --action-failure 0.2 --seed 5";
  const auto j = nlohmann::json::parse(run_cli(args + " --json").out);
  EXPECT_EQ(j["until"], "goal");
  EXPECT_EQ(j["policy"], "until goal");
  EXPECT_EQ(j["successes"].get<int>(), 20);
  const auto status = nlohmann::json::parse(run_cli(args + " --json --until status --replan").out);
  EXPECT_EQ(status["policy"], "until status, replanning");
  const auto text = run_cli(args + " --until status --list-failures 0");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("symbolic world, until status, seed 5"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("episode seed"), std::string::npos) << "--list-failures 0 lists none";
  EXPECT_NE(text.out.find("\n  15 episode(s) that did not succeed"), std::string::npos) << text.out;
}

// A dead tree costs one tick under the default policy, not the tick limit.
TEST(CliRun, AStuckTreeEndsAtOnce) {
  const auto j = nlohmann::json::parse(
      run_cli("run domains/tower3.yaml --genome 's( on(green,red) )' --max-ticks 1000 --json").out);
  EXPECT_EQ(j["results"][0]["outcome"], "failure");
  EXPECT_EQ(j["results"][0]["ticks"], 1);
  EXPECT_EQ(j["results"][0]["reason"].get<std::string>().rfind("stuck:", 0), 0u) << j["results"][0]["reason"];
}

TEST(CliEvolve, TheFitnessPolicyIsSelectableAndNamed) {
  const std::string args = "evolve domains/tower3.yaml --generations 2 --population 4 --threads 1 --seed 1";
  const auto plain = run_cli(args);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(plain.out.find("fitness episodes until status"), std::string::npos) << plain.out;
  const auto goal = run_cli(args + " --until goal --replan --action-failure 0.2 --json");
  ASSERT_EQ(goal.exit_code, 0) << goal.err;
  EXPECT_EQ(nlohmann::json::parse(goal.out)["config"]["until"], "goal");
  EXPECT_EQ(run_cli(args + " --until sometimes").exit_code, 2);
}

#ifdef BTFORGE_HAS_PHYSICS
TEST(CliRunPhysics, PlannedTowerStandsInThePhysicsWorld) {
  const auto r = run_cli("run domains/tower3.yaml --world physics --episodes 1 --seed 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["world"], "physics");
  EXPECT_EQ(j["successes"], 1) << r.out;
  const auto& e = j["results"][0];
  ASSERT_TRUE(e.contains("final_poses"));
  EXPECT_EQ(e["final_poses"].size(), 3u);
  EXPECT_LT(e["goal_error_mm"].get<double>(), 3.0);
  // The blue brick is on top: two brick heights above the table plus half its own.
  EXPECT_GT(e["final_poses"]["blue"]["z_mm"].get<double>(), e["final_poses"]["green"]["z_mm"].get<double>());
}
#endif

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

using testing::run_cli;

TEST(CliEvolve, SeededRunBeatsOrMatchesThePlannerAndWritesItsFiles) {
  const std::string dir = ::testing::TempDir() + "evolve_tower3_" + std::to_string(::getpid());
  const auto r = run_cli("evolve domains/tower3.yaml --generations 30 --seed 4 --threads 2 --json --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"best_cost", "planner_cost", "generations", "evaluations", "cache_hits", "episodes", "wall_seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_LE(j["best_cost"].get<double>(), j["planner_cost"].get<double>());
  for (const char* file : {"generations.csv", "best.genome", "best.xml", "summary.json"})
    EXPECT_FALSE(testing::read_all(dir + "/" + file).empty()) << file;
  // The best genome is a tree the domain accepts and that still reaches the goal.
  const auto ran = run_cli("run domains/tower3.yaml --tree " + dir + "/best.genome --json");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_EQ(nlohmann::json::parse(ran.out)["successes"], 1);
  // Same seed, other thread count: the same answer.
  const auto one =
      nlohmann::json::parse(run_cli("evolve domains/tower3.yaml --generations 30 --seed 4 --threads 1 --json").out);
  EXPECT_EQ(one["best_cost"], j["best_cost"]);
  EXPECT_EQ(one["evaluations"], j["evaluations"]);
}

// Under action failures the GA's figure is its fitness; the held-out figures are `run`'s for the
// same episodes (the flags it prints), and "better than the planner's tree" only comes with
// held-out goal and success rates at least the planner's.
TEST(CliEvolve, HeldOutFiguresAreWhatRunPrintsAndAWinNeedsThePlannersRates) {
  const std::string dir = ::testing::TempDir() + "evolve_held_out_" + std::to_string(::getpid());
  const std::string flags = "--generations 40 --seed 3 --action-failure 0.1 -q";
  const auto text = run_cli("evolve domains/tower3.yaml " + flags + " --force --out " + dir);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("best fitness "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("nodes; planner's tree: fitness "), std::string::npos) << text.out;
  const auto j = nlohmann::json::parse(testing::read_all(dir + "/summary.json"));
  EXPECT_EQ(j["best_fitness"], j["best_cost"]);
  EXPECT_EQ(j["planner_nodes"], 64);
  const auto& best = j["held_out_best"];
  const auto& planner = j["held_out_planner"];
  const bool beats = j["beats_planner"].get<bool>();
  EXPECT_EQ(beats, best["goal_rate"] >= planner["goal_rate"] && best["success_rate"] >= planner["success_rate"] &&
                       best["cost"] < planner["cost"]);
  EXPECT_EQ(text.out.find("better than the planner's tree") != std::string::npos, beats) << text.out;
  EXPECT_EQ(text.out.find("no tree better than the planner's found") != std::string::npos, !beats) << text.out;
  // The winner is named, and both trees are files: best.genome, planner.genome.
  EXPECT_EQ(j["held_out_winner"], beats ? "best" : "planner");
  EXPECT_NE(text.out.find(beats ? "held-out winner until status: the best tree, " + dir + "/best.genome\n"
                                : "held-out winner until status: the planner's tree, " + dir + "/planner.genome\n"),
            std::string::npos)
      << text.out;
  EXPECT_EQ(testing::read_all(dir + "/planner.genome"), j["planner_genome"].get<std::string>() + "\n");
  EXPECT_NE(text.out.find("planner.genome, planner.xml, summary.json)"), std::string::npos) << text.out;
  // The wall time counts the held-out episodes.
  EXPECT_GT(j["held_out_seconds"].get<double>(), 0.0);
  EXPECT_GE(j["wall_seconds"].get<double>(), j["held_out_seconds"].get<double>());
  EXPECT_NE(text.out.find(" s of it the held-out episodes)"), std::string::npos) << text.out;
  const std::string episodes = " --seed " + std::to_string(j["held_out_seed"].get<std::uint64_t>()) +
                               " --episodes 200 --until status --max-ticks 1000 --action-failure 0.1 --json";
  EXPECT_NE(text.out.find("btforge run --world symbolic" + episodes.substr(0, episodes.size() - 7)), std::string::npos)
      << text.out;
  for (const auto& [tree, figures] : {std::pair<std::string, nlohmann::json>{" --tree " + dir + "/best.genome", best},
                                      {" --tree " + dir + "/planner.genome", planner}}) {
    const auto ran = run_cli("run domains/tower3.yaml" + tree + episodes);
    ASSERT_EQ(ran.exit_code, 0) << ran.err;
    const auto r = nlohmann::json::parse(ran.out);
    EXPECT_DOUBLE_EQ(r["mean_cost"].get<double>(), figures["cost"].get<double>()) << tree;
    EXPECT_EQ(r["successes"].get<double>() / 200.0, figures["success_rate"].get<double>()) << tree;
  }
  // The same episodes until goal, run's default, for both trees, and whether the ranking flips.
  EXPECT_EQ(j["held_out_policy"], "status");
  const auto& goal_best = j["held_out_goal_best"];
  const auto& goal_planner = j["held_out_goal_planner"];
  ASSERT_TRUE(goal_best.is_object() && goal_planner.is_object()) << j.dump(1);
  EXPECT_NE(text.out.find("the same episodes until goal"), std::string::npos) << text.out;
  const bool goal_beats = j["beats_planner_until_goal"].get<bool>();
  EXPECT_EQ(j["ranking_flips"].get<bool>(), goal_beats != beats);
  EXPECT_EQ(text.out.find("the ranking flips") != std::string::npos, goal_beats != beats) << text.out;
  std::string goal_episodes = episodes;
  goal_episodes.replace(goal_episodes.find("--until status"), 14, "--until goal");
  for (const auto& [tree, figures] :
       {std::pair<std::string, nlohmann::json>{" --tree " + dir + "/best.genome", goal_best},
        {" --tree " + dir + "/planner.genome", goal_planner}}) {
    const auto ran = run_cli("run domains/tower3.yaml" + tree + goal_episodes);
    ASSERT_EQ(ran.exit_code, 0) << ran.err;
    const auto r = nlohmann::json::parse(ran.out);
    EXPECT_DOUBLE_EQ(r["mean_cost"].get<double>(), figures["cost"].get<double>()) << tree;
    EXPECT_EQ(r["goals_reached"].get<double>() / 200.0, figures["goal_rate"].get<double>()) << tree;
  }
  std::filesystem::remove_all(dir);
}

// --held-out sets how many held-out episodes run (the flags printed for `run` say it); 0 skips them.
TEST(CliEvolve, HeldOutEpisodesAreAnOption) {
  const std::string flags =
      "evolve domains/tower3.yaml --generations 3 --population 6 --seed 3 --action-failure 0.1 -q";
  const auto some = run_cli(flags + " --held-out 30");
  ASSERT_EQ(some.exit_code, 0) << some.err;
  EXPECT_NE(some.out.find(" --episodes 30 --until status"), std::string::npos) << some.out;
  EXPECT_NE(some.out.find("over 30 episode(s)"), std::string::npos) << some.out;
  const auto j = nlohmann::json::parse(run_cli(flags + " --held-out 30 --json").out);
  EXPECT_EQ(j["held_out_best"]["episodes"], 30);
  EXPECT_EQ(j["held_out_planner"]["episodes"], 30);
  const auto none = run_cli(flags + " --held-out 0 --json");
  ASSERT_EQ(none.exit_code, 0) << none.err;
  const auto n = nlohmann::json::parse(none.out);
  EXPECT_TRUE(n["held_out_best"].is_null());
  EXPECT_TRUE(n["held_out_winner"].is_null());
  EXPECT_EQ(n["held_out_seconds"], 0.0);
  EXPECT_EQ(n["best_genome"], j["best_genome"]) << "the GA itself does not change";
  const auto text = run_cli(flags + " --held-out 0");
  EXPECT_EQ(text.out.find("held out"), std::string::npos) << text.out;
  EXPECT_EQ(run_cli(flags + " --held-out -1").exit_code, 2);
}

TEST(CliEvolve, BadOptionsAreUsageErrors) {
  EXPECT_EQ(run_cli("evolve domains/tower3.yaml --from nowhere").exit_code, 2);
  EXPECT_EQ(run_cli("evolve domains/tower3.yaml --selection lottery").exit_code, 2);
  EXPECT_EQ(run_cli("evolve domains/tower3.yaml --population 1").exit_code, 2);
  EXPECT_EQ(run_cli("evolve domains/tower3.yaml --resume /nonexistent/dir").exit_code == 0, false);
}

}  // namespace
}  // namespace btforge

namespace btforge {
namespace {

using testing::run_cli;

TEST(CliShow, EpisodeMarksEveryNodeWithItsLastStatus) {
  // After 50 ticks of the tower tree red stands on the target and green is being placed (pick
  // takes 9 ticks to its effects, place 14 onto the target plus the 4 of the lift pick was halted
  // in, pick(green) 13 with place's retreat, and place onto red 17 with the lift: physics::HandClock).
  const auto r = run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --episode --max-ticks 50");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("[+]     condition on(red,target)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[-]     condition on(green,red)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[~]       action place(green,red)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[ ]     condition on(blue,green)"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("timeout after 50 ticks"), std::string::npos) << r.err;
  const auto dot = run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --episode --format dot");
  ASSERT_EQ(dot.exit_code, 0) << dot.err;
  EXPECT_NE(dot.out.find("green"), std::string::npos);  // success outlines
}

}  // namespace
}  // namespace btforge
