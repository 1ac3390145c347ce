// Messages a new user met that said too little or the wrong thing: each names what is wrong at
// its FILE:LINE:COL, and says the rule (a range, a cap, a missing child).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;
using testing::run_shell;

// A small valid domain, with `extra` appended (a section or a replaced goal).
std::string write_domain(const std::string& name, const std::string& goal, const std::string& extra = "") {
  const std::string dir = testing::fresh_test_dir(name);
  const std::string path = dir + "/d.yaml";
  std::ofstream(path) << "domain: d\ntypes:\n  item: [cup]\npredicates:\n  clean: [item]\n"
                         "actions:\n  wash: {params: {i: item}, add: [clean(i)]}\n"
                         "  soil: {params: {i: item}, del: [clean(i)]}\n"
                         "init: []\ngoal: "
                      << goal << "\n"
                      << extra;
  return path;
}

TEST(CliMessages, ANonDomainFileStopsEarlyWithAHint) {
  const std::string dir = testing::fresh_test_dir("not_a_domain");
  std::ofstream out(dir + "/status.yaml");
  for (int i = 0; i < 60; ++i) out << "Key" << i << ": value\n";
  out.close();
  const auto r = run_cli("check " + dir + "/status.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a btforge domain?"), std::string::npos) << r.err;
  EXPECT_LT(std::count(r.err.begin(), r.err.end(), '\n'), 10) << r.err;
}

// A domain with many errors lists as many as a PDDL file does, then how many more.
TEST(CliMessages, TheYamlErrorListIsCappedAsThePddlOneIs) {
  std::string init = "[";
  for (int i = 0; i < 150; ++i) init += (i ? ", clean(x" : "clean(x") + std::to_string(i) + ")";
  const std::string path = testing::fresh_test_dir("many_errors") + "/d.yaml";
  std::ofstream(path) << "domain: d\ntypes:\n  item: [cup]\npredicates:\n  clean: [item]\n"
                         "actions:\n  wash: {params: {i: item}, add: [clean(i)]}\n"
                         "init: "
                      << init << "]\ngoal: [clean(cup)]\n";
  const auto r = run_cli("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 101) << r.err.substr(0, 400);
  EXPECT_NE(r.err.find("error: ... and 50 more errors"), std::string::npos) << r.err.substr(r.err.size() - 400);
}

TEST(CliMessages, AYamlTabIndentationIsNamedAtTheTab) {
  const std::string dir = testing::fresh_test_dir("tabs");
  std::ofstream(dir + "/d.yaml") << "domain: tabs\ntypes:\n\titem: [cup]\npredicates:\n  clean: [item]\n";
  const auto r = run_cli("check " + dir + "/d.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("d.yaml:3:1: error: YAML syntax error: a tab in the indentation"), std::string::npos) << r.err;
}

TEST(CliMessages, DeepYamlSaysItIsNestedTooDeeply) {
  const std::string dir = testing::fresh_test_dir("deep_yaml");
  std::ofstream(dir + "/d.yaml") << "domain: deep\ntypes:\n  item: " << std::string(100000, '[') << "\n";
  const auto r = run_cli("check " + dir + "/d.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nested too deeply"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("bad file"), std::string::npos) << r.err;
}

TEST(CliMessages, ATruncatedXmlTreeNamesTheUnclosedElement) {
  const std::string dir = testing::fresh_test_dir("xml_trunc");
  std::ofstream(dir + "/t.xml") << "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"M\">\n    <Sequence>\n"
                                   "      <Condition ID=\"clean\" i=\"cup\"/>\n";
  const auto r = run_cli("run domains/tower3.yaml --tree " + dir + "/t.xml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("t.xml:3:5: error: XML syntax: the file ends inside <Sequence>"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("XML_ERROR"), std::string::npos) << r.err;
}

TEST(CliMessages, RangesSayTheRange) {
  const auto seed = run_cli("check " + write_domain("ga_seed", "[clean(cup)]", "ga: {seed: 18446744073709551616}\n"));
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_NE(seed.err.find("ga.seed must be an integer from 0 to 18446744073709551615"), std::string::npos) << seed.err;

  const auto weight = run_cli("check " + write_domain("cost_weight", "[clean(cup)]", "cost: {per_node: 1e308}\n"));
  EXPECT_EQ(weight.exit_code, 2);
  EXPECT_NE(weight.err.find("d.yaml:11:18: error: per_node is a cost weight and must lie in [0, 1e6], not '1e308'"),
            std::string::npos)
      << weight.err;

  const std::string dir = testing::fresh_test_dir("pddl_cap");
  std::ofstream(dir + "/d.pddl")
      << "(define (domain d) (:requirements :action-costs)\n (:predicates (p))\n"
         " (:functions (total-cost) - number)\n"
         " (:action a :parameters () :effect (and (p) (increase (total-cost) 2147483647))))\n";
  std::ofstream(dir + "/p.pddl") << "(define (problem q) (:domain d) (:init (= (total-cost) 0)) (:goal (p))\n"
                                    " (:metric minimize (total-cost)))\n";
  const auto cost = run_cli("check " + dir + "/d.pddl " + dir + "/p.pddl");
  EXPECT_EQ(cost.exit_code, 2);
  EXPECT_NE(cost.err.find("an action cost is an integer from 0 to 1000000000"), std::string::npos) << cost.err;
}

TEST(CliMessages, P0IsAParallelWithoutAThreshold) {
  const auto r = run_cli("run domains/tower3.yaml --genome 'p0( hand_empty )'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'p0(' is no control node: a Parallel pM( needs M >= 1"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("unknown leaf"), std::string::npos) << r.err;
}

// A conditional effect converts (YAML's when:); a disjunction, which YAML has not, is refused
// at its connective, not at the action's name.
TEST(CliMessages, ConvertRefusalsNameTheConstructsPlace) {
  const std::string dir = testing::fresh_test_dir("convert_when");
  std::ofstream(dir + "/d.pddl")
      << "(define (domain d) (:requirements :adl)\n (:predicates (ok) (q) (r))\n"
         " (:action a :parameters () :effect (when (ok) (q)))\n"
         " (:action b :parameters () :precondition (or (ok) (q)) :effect (and (not (ok)) (r)))\n"
         " (:action c :parameters () :effect (not (q))))\n";
  std::ofstream(dir + "/p.pddl") << "(define (problem q) (:domain d) (:init (ok)) (:goal (q)))\n";
  const auto when = run_cli("convert " + dir + "/d.pddl " + dir + "/p.pddl");
  EXPECT_EQ(when.exit_code, 2) << when.err;  // b's or
  EXPECT_NE(when.err.find(dir + "/d.pddl:4:43: error: YAML cannot say the disjunctive precondition 'or' of action 'b'"),
            std::string::npos)
      << when.err;
  std::ofstream(dir + "/d.pddl") << "(define (domain d) (:requirements :adl)\n (:predicates (ok) (q) (r))\n"
                                    " (:action a :parameters () :effect (when (ok) (q)))\n"
                                    " (:action c :parameters () :effect (not (ok))))\n";
  const auto ok = run_cli("convert " + dir + "/d.pddl " + dir + "/p.pddl");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("    when:\n      - if:\n          - ok\n        add:\n          - q\n"), std::string::npos)
      << ok.out;
}

// An empty goal is an error of the file, so check and plan agree (both exit 2 at the goal).
TEST(CliMessages, AnEmptyGoalIsAnErrorForCheckAndPlan) {
  const std::string path = write_domain("empty_goal", "[]");
  for (const std::string command : {"check", "plan"}) {
    const auto r = run_cli(command + " " + path);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("d.yaml:10:7: error: the goal is empty"), std::string::npos) << command << ": " << r.err;
  }
  const std::string dir = testing::fresh_test_dir("empty_goal_pddl");
  std::ofstream(dir + "/d.pddl") << "(define (domain d) (:predicates (ok)) (:action a :parameters () :effect (ok)))\n";
  std::ofstream(dir + "/p.pddl") << "(define (problem q) (:domain d) (:init) (:goal (and)))\n";
  const auto p = run_cli("check " + dir + "/d.pddl " + dir + "/p.pddl");
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("p.pddl:1:48: error: the goal is empty"), std::string::npos) << p.err;
}

TEST(CliMessages, AGoalWithALiteralAndItsNegationIsAnError) {
  const auto r = run_cli("check " + write_domain("contradiction", "[clean(cup), not clean(cup)]"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("d.yaml:10:24: error: the goal asks for not clean(cup) and for clean(cup) at 10:8"),
            std::string::npos)
      << r.err;
}

// A ga: section whose split contradicts its population is an error where the population is
// written, in check as in evolve, never a silent rescale.
TEST(CliMessages, AGaSplitThatContradictsThePopulationIsAnError) {
  for (const auto& [ga, column] :
       {std::pair{std::string("ga:\n  elites: 2\n  crossovers: 6\n  mutations: 8\n  population: 10\n"), 15},
        std::pair{std::string("ga:\n  population: 4\n  elites: 20\n"), 15}}) {
    const std::string path = write_domain("ga_split", "[clean(cup)]", ga);
    for (const std::string command : {"check", "evolve"}) {
      const auto r =
          run_cli(command + " " + path + (command == "evolve" ? " --generations 1 --out " + path + ".d" : ""));
      EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
      const std::string line = ga.rfind("population: 10") != std::string::npos ? ":15:" : ":12:";
      EXPECT_NE(r.err.find(path + line + std::to_string(column) + ": error: ga.population is "), std::string::npos)
          << command << ": " << r.err;
      EXPECT_NE(r.err.find("elites + crossovers + mutations"), std::string::npos) << r.err;
    }
  }
  // Parts that fit are kept, the rest share what remains, whatever the order of the keys.
  const std::string fits = write_domain("ga_split_fits", "[clean(cup)]", "ga:\n  elites: 3\n  population: 10\n");
  const auto r = run_cli("evolve " + fits + " --generations 1 --json --out " + fits + ".d");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"elites\": 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"crossovers\": 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"mutations\": 5"), std::string::npos) << r.out;
}

TEST(CliMessages, AGaIntegerTooBigForItsTypeStatesTheRange) {
  const std::string path = write_domain("ga_huge", "[clean(cup)]", "ga:\n  population: 99999999999999999999999\n");
  const auto r = run_cli("check " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("ga.population must be an integer from 2 to "), std::string::npos) << r.err;
}

// A grounding dropped because :init gives its cost no value is named where the cost is written,
// not hidden behind "can never apply".
TEST(CliMessages, AnUndefinedActionCostIsNamedAtTheIncrease) {
  const std::string dir = testing::fresh_test_dir("undefined_cost");
  std::ofstream(dir + "/d.pddl") << "(define (domain roads)\n  (:requirements :typing :action-costs)\n"
                                    "  (:types city)\n  (:predicates (at ?c - city) (road ?a ?b - city))\n"
                                    "  (:functions (total-cost) - number (dist ?a ?b - city) - number)\n"
                                    "  (:action drive :parameters (?a ?b - city)\n"
                                    "    :precondition (and (at ?a) (road ?a ?b))\n"
                                    "    :effect (and (at ?b) (not (at ?a)) (increase (total-cost) (dist ?a ?b)))))\n";
  std::ofstream(dir + "/p.pddl") << "(define (problem r) (:domain roads)\n  (:objects s g - city)\n"
                                    "  (:init (at s) (road s g) (= (total-cost) 0))\n"
                                    "  (:goal (at g)) (:metric minimize (total-cost)))\n";
  const auto r = run_cli("plan " + dir + "/d.pddl " + dir + "/p.pddl");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(dir + "/d.pddl:8:41: warning: the cost (dist s g) of drive(s,g) is undefined"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("can never apply"), std::string::npos) << r.err;
}

// ----- session 14 ---------------------------------------------------------------------------------

// The summary counts every warning, also those the list leaves out ("... and K more warnings").
TEST(CliMessages, CheckCountsTheWarningsItLeavesOut) {
  const std::string dir = testing::fresh_test_dir("many_warnings");
  std::ofstream domain(dir + "/d.pddl");
  domain << "(define (domain d) (:requirements :strips)\n (:predicates (p)";
  for (int i = 0; i < 150; ++i) domain << " (unused" << i << ")";
  domain << ")\n (:action a :parameters () :precondition () :effect (p)))\n";
  domain.close();
  std::ofstream(dir + "/p.pddl") << "(define (problem q) (:domain d) (:init) (:goal (p)))\n";
  const auto r = run_cli("check " + dir + "/d.pddl " + dir + "/p.pddl");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: ... and 50 more warnings"), std::string::npos) << r.err.substr(0, 400);
  EXPECT_NE(r.out.find("; 150 warning(s)"), std::string::npos) << r.out;
}

// A flag that a known flag begins ("--action-failure" of "--action-failure-probability", as the
// YAML key reads) is too far for a typo's edit distance, and still the likely meaning.
TEST(CliMessages, AFlagThatExtendsAKnownFlagGetsADidYouMean) {
  const auto r = run_cli("run domains/tower3.yaml --action-failure-probability 0.2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option --action-failure-probability; did you mean '--action-failure'?"),
            std::string::npos)
      << r.err;
  const auto plan = run_cli("plan domains/tower3.yaml --max-seconds-total 3");
  EXPECT_NE(plan.err.find("did you mean '--max-seconds'?"), std::string::npos) << plan.err;
}

// A named pipe as an input is refused by its name: open() would wait for a writer for ever. A
// shell pipe through /dev/stdin is still read (tests/cli/safety_test.cpp).
TEST(CliMessages, ANamedPipeAsDomainIsRefusedNotWaitedFor) {
  const std::string dir = testing::fresh_test_dir("fifo_domain");
  ASSERT_EQ(std::system(("mkfifo " + dir + "/d.yaml").c_str()), 0);
  const auto r = run_shell("timeout 20 " + std::string(BTFORGE_BINARY) + " check " + dir + "/d.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("d.yaml: error: cannot read domain file: is a named pipe (FIFO), not a regular file"),
            std::string::npos)
      << r.err;
  const auto tree =
      run_shell("timeout 20 " + std::string(BTFORGE_BINARY) + " run domains/tower3.yaml --tree " + dir + "/d.yaml");
  EXPECT_EQ(tree.exit_code, 2) << tree.err;
  EXPECT_NE(tree.err.find("is a named pipe (FIFO)"), std::string::npos) << tree.err;
}

}  // namespace
}  // namespace btforge
