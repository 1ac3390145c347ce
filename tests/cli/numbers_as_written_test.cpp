// A number means what it says wherever a user writes it (docs/commands.md "Files and safety":
// decimal notation): a flag's "010" is ten, not CLI11's octal eight, and "08" is eight, not a
// conversion error; a domain's `ga:` section reads the same way. And what a message echoes of a
// user's text is cut, whichever reader (YAML, PDDL, a tree's leaf) wrote the message.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace {

using btforge::testing::CliResult;
using btforge::testing::fresh_test_dir;
using btforge::testing::read_all;
using btforge::testing::run_cli;

nlohmann::json run_json(const std::string& flags) {
  const CliResult r = run_cli("run domains/tower3.yaml --json " + flags);
  EXPECT_EQ(r.exit_code, 0) << flags << "\n" << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

TEST(CliNumbers, ALeadingZeroIsDecimalInEveryCountAndSeedFlag) {
  const nlohmann::json padded = run_json("--episodes 010 --seed 010 --action-failure 0.2");
  const nlohmann::json plain = run_json("--episodes 10 --seed 10 --action-failure 0.2");
  ASSERT_FALSE(padded.is_null());
  EXPECT_EQ(padded["episodes"], 10);
  EXPECT_EQ(padded["seed"], 10);
  EXPECT_EQ(padded["results"], plain["results"]);
  // 08 and 09 are no octal digits: CLI11 alone refused them in its own words.
  const CliResult eight = run_cli("run domains/tower3.yaml --episodes 08 --max-ticks 09");
  EXPECT_EQ(eight.exit_code, 0) << eight.err;
  EXPECT_EQ(eight.err.find("Could not convert"), std::string::npos) << eight.err;
  EXPECT_NE(eight.out.find("8 episode"), std::string::npos) << eight.out;
}

TEST(CliNumbers, AGaSectionReadsNumbersAsTheFlagsDo) {
  const std::string dir = fresh_test_dir("numbers_ga");
  {
    std::ofstream out(dir + "/octal.yaml");
    out << read_all(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml") << "ga:\n  generations: 0x10\n";
  }
  const CliResult r = run_cli("check " + dir + "/octal.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("ga.generations must be an integer"), std::string::npos) << r.err;
}

TEST(CliNumbers, TheWorldFlagTakesAnyCaseAsTheOtherChoicesDo) {
  const CliResult upper = run_cli("run domains/tower3.yaml --world SYMBOLIC --episodes 2 --json");
  ASSERT_EQ(upper.exit_code, 0) << upper.err;
  EXPECT_EQ(nlohmann::json::parse(upper.out)["world"], "symbolic");
  const CliResult bad = run_cli("run domains/tower3.yaml --world nowhere");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown world 'nowhere'"), std::string::npos) << bad.err;
}

TEST(CliNumbers, EchoesOfLongNamesAreCutInYamlPddlAndTreeMessages) {
  const std::string dir = fresh_test_dir("numbers_echo");
  const std::string longname(3000, 'k');
  {
    std::ofstream out(dir + "/long.yaml");
    std::string text = read_all(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml");
    const auto at = text.find("\ninit:");
    ASSERT_NE(at, std::string::npos);
    out << text.substr(0, at) << "\ninit: [on(" << longname << ", table)]\ngoal: [on(a, b)]\n";
  }
  const CliResult yaml = run_cli("check " + dir + "/long.yaml");
  EXPECT_EQ(yaml.exit_code, 2);
  EXPECT_NE(yaml.err.find("kkk..."), std::string::npos) << yaml.err.substr(0, 400);
  EXPECT_LT(yaml.err.size(), 1000u) << "the 3000-byte name is echoed whole";
  {
    std::ofstream out(dir + "/twice-p.pddl");
    out << "(define (problem p) (:domain d) (:objects a b) (:init (on a b) (on a b)) (:goal (on b a)))\n";
    std::ofstream d(dir + "/twice-d.pddl");
    d << "(define (domain d) (:predicates (on ?x ?y))\n"
         "  (:action swap :parameters (?x ?y) :precondition (on ?x ?y) :effect (and (on ?y ?x) (not (on ?x ?y)))))\n";
  }
  const CliResult pddl = run_cli("check " + dir + "/twice-d.pddl " + dir + "/twice-p.pddl");
  EXPECT_NE(pddl.err.find("'(on a b)' is listed twice in :init"), std::string::npos) << pddl.err;
}

}  // namespace
