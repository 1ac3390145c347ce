// PDDL on the command line: every command reads DOMAIN.pddl PROBLEM.pddl, `convert` writes the
// YAML that plans the same tree, a negated precondition works end to end, and mismatched pairs
// are refused by name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <string>

#include "tests/cli/run_cli.hpp"

namespace btforge::testing {
namespace {

const std::string kDoor = "domains/pddl/door-domain.pddl domains/pddl/door-problem.pddl";

TEST(CliPddl, CheckAndPlanTakeADomainAndAProblem) {
  const auto checked = run_cli("check " + kDoor + " --json");
  ASSERT_EQ(checked.exit_code, 0) << checked.err;
  EXPECT_EQ(nlohmann::json::parse(checked.out)["domain"], "door");
  const auto planned = run_cli("plan " + kDoor + " --json");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const auto j = nlohmann::json::parse(planned.out);
  EXPECT_EQ(j["status"], "solved");
  // The door is locked: the tree must check the negated literal before opening it.
  EXPECT_NE(j["genome"].get<std::string>().find("!locked(kitchen-door)"), std::string::npos) << j["genome"];
  // grab key, unlock, drop key, open, move, grab cup, move back, drop cup, close.
  EXPECT_EQ(j["executed_actions"], 9);
}

TEST(CliPddl, RunAndShowExecuteThePlannersTreeToTheGoal) {
  const auto ran = run_cli("run " + kDoor + " --json");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  const auto j = nlohmann::json::parse(ran.out);
  EXPECT_EQ(j["successes"], 1);
  // A tree with a negated leaf, given as genome text.
  const auto shown = run_cli("show " + kDoor + " --genome 'f( !open(kitchen-door) open(kitchen-door) )' --format json");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.out.find("\"!open(kitchen-door)\""), std::string::npos) << shown.out;
}

TEST(CliPddl, ConvertedYamlPlansTheSameTree) {
  for (const std::string name : {"door", "blocksworld", "logistics"}) {
    SCOPED_TRACE(name);
    const std::string pair = "domains/pddl/" + name + "-domain.pddl domains/pddl/" + name + "-problem.pddl";
    const std::string yaml = ::testing::TempDir() + "converted_" + name + ".yaml";
    const auto converted = run_cli("convert " + pair + " -o " + yaml);
    ASSERT_EQ(converted.exit_code, 0) << converted.err;
    const auto from_pddl = run_cli("plan " + pair + " --format genome");
    const auto from_yaml = run_cli("plan " + yaml + " --format genome");
    ASSERT_EQ(from_pddl.exit_code, 0) << from_pddl.err;
    ASSERT_EQ(from_yaml.exit_code, 0) << from_yaml.err;
    EXPECT_FALSE(from_pddl.out.empty());
    EXPECT_EQ(from_pddl.out, from_yaml.out);
  }
}

TEST(CliPddl, PlanWritesAValidPlanForADerivedPredicateGoal) {
  // reachable(n4) is a transitive closure and seal(n3) needs the derived cut-off(n3)
  // (tests/model/derived/): n3 is sealed first, then n4 is reached through n5.
  const auto planned =
      run_cli("plan tests/model/derived/reach-domain.pddl tests/model/derived/reach-problem.pddl --format plan");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  EXPECT_EQ(planned.out, "(seal n3)\n(open-edge n1 n5)\n(open-edge n5 n4)\n; cost = 3 (unit cost)\n");
  const auto json = run_cli("plan tests/model/derived/reach-domain.pddl tests/model/derived/reach-problem.pddl --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["status"], "solved");
  // The tree tests derived atoms in its conditions.
  EXPECT_NE(j["genome"].get<std::string>().find("reachable(n5)"), std::string::npos) << j["genome"];
}

TEST(CliPddl, MismatchedFilesAreRefusedByName) {
  const auto alone = run_cli("plan domains/pddl/door-domain.pddl");
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.err.find("a PDDL domain needs its problem file"), std::string::npos) << alone.err;
  const auto yaml_with_problem = run_cli("plan domains/door.yaml domains/pddl/door-problem.pddl");
  EXPECT_EQ(yaml_with_problem.exit_code, 2);
  EXPECT_NE(yaml_with_problem.err.find("is a YAML domain"), std::string::npos) << yaml_with_problem.err;
  const auto unsupported = run_cli("check tests/model/bad_pddl/derived.pddl tests/model/bad_pddl/good-problem.pddl");
  EXPECT_EQ(unsupported.exit_code, 2);
  EXPECT_NE(unsupported.err.find("derived.pddl:8:14: error: unknown predicate 'above' in :derived"), std::string::npos)
      << unsupported.err;
}

}  // namespace
}  // namespace btforge::testing

namespace btforge::testing {
namespace {

// :action-costs end to end: `plan` reports the plan's cost beside its length, and
// `--format plan` writes the executed actions IPC-style with their cost.
TEST(CliPddl, ActionCostsArePlannedAndThePlanIsWrittenIpcStyle) {
  const std::string dir = ::testing::TempDir();
  const std::string domain = dir + "detour-domain.pddl", problem = dir + "detour-problem.pddl";
  {
    std::ofstream(domain) << R"((define (domain detour) (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place) (air ?a ?b - place))
  (:functions (total-cost) - number (length ?a ?b - place) - number)
  (:action fly :parameters (?x ?y - place) :precondition (and (at ?x) (air ?x ?y))
    :effect (and (not (at ?x)) (at ?y) (increase (total-cost) 10)))
  (:action walk :parameters (?x ?y - place) :precondition (and (at ?x) (road ?x ?y))
    :effect (and (not (at ?x)) (at ?y) (increase (total-cost) (length ?x ?y)))))
)";
    std::ofstream(problem) << R"((define (problem p) (:domain detour) (:objects a b c - place)
  (:init (at a) (air a b) (road a c) (road c b) (= (length a c) 1) (= (length c b) 2) (= (total-cost) 0))
  (:goal (at b)) (:metric minimize (total-cost)))
)";
  }
  const auto planned = run_cli("plan " + domain + " " + problem + " --json");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const auto j = nlohmann::json::parse(planned.out);
  EXPECT_EQ(j["executed_actions"], 2);
  EXPECT_EQ(j["plan_cost"], 3);
  EXPECT_EQ(j["action_costs"], true);
  EXPECT_EQ(j["time_limits"], 0);
  const auto plan = run_cli("plan " + domain + " " + problem + " --format plan");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_EQ(plan.out, "(walk a c)\n(walk c b)\n; cost = 3 (general cost)\n");
  EXPECT_NE(plan.err.find("executes 2 actions from init, cost 3"), std::string::npos) << plan.err;
}

// PDDL keeps predicates and actions apart (floortile's `up`, spider's `collect-card`): the
// action's tree leaves are numbered, NAME.1, so a genome tells them from the condition, and its
// plan keeps the file's name, so a validator replays it on the original domain.
TEST(CliPddl, AnActionNamedLikeAPredicatePlansUnderTheFilesName) {
  const std::string dir = ::testing::TempDir();
  const std::string domain = dir + "clash-domain.pddl", problem = dir + "clash-problem.pddl";
  {
    std::ofstream(domain) << R"((define (domain clash) (:requirements :strips)
  (:predicates (at ?p) (link ?a ?b) (left ?p))
  (:action left :parameters (?x ?y) :precondition (and (at ?x) (link ?x ?y))
    :effect (and (not (at ?x)) (at ?y) (left ?x))))
)";
    std::ofstream(problem) << R"((define (problem p) (:domain clash) (:objects a b)
  (:init (at a) (link a b)) (:goal (left a)))
)";
  }
  const auto plan = run_cli("plan " + domain + " " + problem + " --format plan");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_EQ(plan.out, "(left a b)\n; cost = 1 (unit cost)\n");
  const auto tree = run_cli("plan " + domain + " " + problem + " --format genome");
  ASSERT_EQ(tree.exit_code, 0) << tree.err;
  EXPECT_NE(tree.out.find("left.1(a,b)"), std::string::npos) << tree.out;
  const std::string genome = dir + "clash.genome";
  std::ofstream(genome) << tree.out;
  const auto ran = run_cli("run " + domain + " " + problem + " --tree " + genome + " --episodes 3");
  EXPECT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_NE(ran.out.find("100.0%"), std::string::npos) << ran.out;
}

// A predicate and an action named `p` (legal PDDL): the plan prints the file's names, so a
// validator replays it; the tree's conditions are p.0(...), and every tree format reads back.
TEST(CliPddl, APredicateNamedLikeAGenomeControlWordPlansAndReadsBack) {
  const std::string dir = ::testing::TempDir();
  const std::string domain = dir + "p-domain.pddl", problem = dir + "p-problem.pddl";
  {
    std::ofstream(domain) << R"((define (domain pd) (:requirements :strips)
  (:predicates (p ?x) (s ?x ?y) (f))
  (:action p :parameters (?x ?y) :precondition (and (p ?x) (s ?x ?y) (f))
    :effect (and (not (p ?x)) (p ?y))))
)";
    std::ofstream(problem) << R"((define (problem x) (:domain pd) (:objects a b c)
  (:init (p a) (s a b) (s b c) (f)) (:goal (p c)))
)";
  }
  const auto plan = run_cli("plan " + domain + " " + problem + " --format plan");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_EQ(plan.out, "(p a b)\n(p b c)\n; cost = 2 (unit cost)\n");
  for (const char* format : {"genome", "xml", "json"}) {
    const std::string file = dir + "p-tree." + format;
    const auto tree = run_cli("plan " + domain + " " + problem + " --format " + format + " -o " + file);
    ASSERT_EQ(tree.exit_code, 0) << format << ": " << tree.err;
    const auto ran = run_cli("run " + domain + " " + problem + " --tree " + file + " --episodes 2");
    EXPECT_EQ(ran.exit_code, 0) << format << ": " << ran.err;
    EXPECT_NE(ran.out.find("100.0%"), std::string::npos) << format << ": " << ran.out;
  }
  const auto genome = run_cli("plan " + domain + " " + problem + " --format genome");
  EXPECT_NE(genome.out.find("p.0(c)"), std::string::npos) << genome.out;
  EXPECT_NE(genome.out.find("p.1(b,c)"), std::string::npos) << genome.out;
}

// A PDDL task without a plan is reported in its problem file, where the goal is: at the literal
// that can never hold, else at the file.
TEST(CliPddl, NoPlanIsReportedInTheProblemFile) {
  const std::string dir = ::testing::TempDir();
  const std::string domain = dir + "np-domain.pddl", never = dir + "np-never.pddl", both = dir + "np-both.pddl";
  {
    std::ofstream(domain) << R"((define (domain np) (:requirements :strips)
  (:predicates (at ?p) (lit ?p) (link ?a ?b))
  (:action go :parameters (?a ?b) :precondition (and (at ?a) (link ?a ?b)) :effect (and (not (at ?a)) (at ?b))))
)";
    std::ofstream(never) << "(define (problem x) (:domain np) (:objects a b)\n"
                            "  (:init (at a) (link a b)) (:goal (and (at b) (lit b))))\n";
    std::ofstream(both) << "(define (problem y) (:domain np) (:objects a b)\n"
                           "  (:init (at a) (link a b) (link b a)) (:goal (and (at a) (at b))))\n";
  }
  const auto unreachable = run_cli("plan " + domain + " " + never);
  EXPECT_EQ(unreachable.exit_code, 3) << unreachable.err;
  EXPECT_EQ(unreachable.err.rfind(never + ":2:49: error: no plan (unreachable)", 0), 0U) << unreachable.err;
  const auto exhausted = run_cli("plan " + domain + " " + both);
  EXPECT_EQ(exhausted.exit_code, 3) << exhausted.err;
  EXPECT_NE(exhausted.err.find("\n" + both + ": error: no plan"), std::string::npos) << exhausted.err;
}

// An ADL plan prints the user's actions only: no goal action, no hidden exists parameters; nor
// does the tree's XML hold an action for the goal (its `goal-reached` is a derived condition).
TEST(CliPddl, AdlPlanFormatShowsTheUsersActions) {
  const auto planned = run_cli("plan tests/model/adl/keys-domain.pddl tests/model/adl/keys-problem.pddl --format plan");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  EXPECT_EQ(planned.out.find("reach-goal"), std::string::npos) << planned.out;
  const auto xml = run_cli("plan tests/model/adl/keys-domain.pddl tests/model/adl/keys-problem.pddl --format xml");
  ASSERT_EQ(xml.exit_code, 0) << xml.err;
  EXPECT_EQ(xml.out.find("ReachGoal"), std::string::npos) << xml.out;
  EXPECT_NE(planned.out.find("(unlock d2)\n"), std::string::npos) << planned.out;
  EXPECT_NE(planned.out.find("; cost = 5 (unit cost)"), std::string::npos) << planned.out;
}

}  // namespace
}  // namespace btforge::testing

namespace btforge::testing {
namespace {

// A compiled ADL goal is a derived atom, no step of the user's plan: the reported length and
// cost agree with `--format plan`'s, and a tree reaching the goal's formula reaches the goal.
TEST(CliPddl, CompiledGoalAddsNoStepToLengthAndCost) {
  const std::string rooms = "tests/model/adl/rooms-domain.pddl tests/model/adl/rooms-p1.pddl";
  const auto planned = run_cli("plan " + rooms + " --method search --json");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const auto j = nlohmann::json::parse(planned.out);
  EXPECT_EQ(j["plan_cost"], 4);
  EXPECT_EQ(j["plan_length"], 4);
  EXPECT_EQ(j["executed_actions"], 4);
  const auto text = run_cli("plan " + rooms + " --format plan");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("; cost = 4"), std::string::npos) << text.out;
  const auto ran = run_cli("run " + rooms + " --genome 'sm( go.3(r1,r2) take(k1,r2) go(r2,r3) take(k2,r3) )' --json");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_EQ(nlohmann::json::parse(ran.out)["goal_rate"], 1.0) << ran.out;
}

}  // namespace
}  // namespace btforge::testing

namespace btforge::testing {
namespace {

// The cap on the variants one ground action's conditional effects compile into has a flag;
// past it the action keeps its conditional effects (fewer ground actions), never a refusal.
TEST(CliPddl, MaxVariantsFlagSetsTheCapPastWhichEffectsStayNative) {
  const std::string rooms = "tests/model/adl/rooms-domain.pddl tests/model/adl/rooms-p1.pddl";
  const auto capped = run_cli("check " + rooms + " --max-variants 1");
  EXPECT_EQ(capped.exit_code, 0) << capped.err;
  const auto split = run_cli("check " + rooms + " --max-variants 3");
  EXPECT_EQ(split.exit_code, 0) << split.err;
  EXPECT_NE(capped.out, split.out);  // "N ground actions": fewer when kept native
}

// A goal beyond a conjunction that no state satisfies (a static atom init denies, beside a
// forall) compiles to a goal atom no action adds: `check` counts the predicates the user
// declared, and the variants of an action do not repeat one warning.
TEST(CliPddl, AnUnsatisfiableQuantifiedGoalAddsNoPredicateAndNoRepeatedWarning) {
  const std::string dir = fresh_test_dir("unsat_goal");
  const std::string domain = dir + "/d.pddl", problem = dir + "/p.pddl";
  std::ofstream(domain) << R"((define (domain r)
  (:requirements :adl :typing :action-costs)
  (:types area)
  (:predicates (at ?a - area) (link ?a ?b - area) (flooded ?a - area))
  (:functions (total-cost) - number (dist ?a ?b - area) - number)
  (:action fly :parameters (?from ?to - area)
    :precondition (and (at ?from) (link ?from ?to) (or (flooded ?to) (at ?from)))
    :effect (and (not (at ?from)) (at ?to) (increase (total-cost) (dist ?from ?to))))))";
  std::ofstream(problem) << R"((define (problem r1) (:domain r)
  (:objects x y - area)
  (:init (at x) (link x y) (link y x) (= (dist x y) 1) (= (dist y x) 1) (= (total-cost) 0))
  (:goal (and (link x x) (forall (?a - area) (at ?a))))
  (:metric minimize (total-cost))))";
  const auto checked = run_cli("check " + domain + " " + problem + " --json");
  ASSERT_EQ(checked.exit_code, 0) << checked.err;
  const auto j = nlohmann::json::parse(checked.out);
  EXPECT_EQ(j["predicates"], 3) << checked.out;
  std::set<std::string> seen;
  for (const auto& w : j["warnings"]) {
    const std::string message = w["message"];
    EXPECT_TRUE(seen.insert(message).second) << "repeated: " << message;
    // fly(x,x) needs link(x,x), which init denies: no diagnostic names it.
    EXPECT_EQ(message.find("fly(x,x)"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace btforge::testing
