// run, show --episode, evolve and compare take --world, --drop, --knock and --action-failure from
// one definition (cli/worlds.hpp): a bad value gets the same message from each, and the same
// flags over the same domain give the same disturbances in every command's JSON.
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

TEST(CliSharedFlags, ABadDisturbanceGetsOneMessageFromEveryCommand) {
  const std::string dir = fresh_test_dir("shared_flags_bad");
  const std::string commands[] = {"run domains/tower3.yaml", "show domains/tower3.yaml --episode",
                                  "evolve domains/tower3.yaml", "compare domains/tower3.yaml --out " + dir + "/c"};
  for (const std::string flags :
       {"--drop 1.5", "--knock -0.1", "--action-failure nan", "--drop 0x1p-1", "--knock 0.3", "--world nowhere"}) {
    const CliResult first = run_cli(commands[0] + " " + flags);
    EXPECT_EQ(first.exit_code, 2) << flags << "\n" << first.err;
    EXPECT_NE(first.err.find("btforge: error: "), std::string::npos) << flags << "\n" << first.err;
    for (const std::string& command : commands) {
      const CliResult r = run_cli(command + " " + flags);
      EXPECT_EQ(r.exit_code, 2) << command << " " << flags << "\n" << r.err;
      EXPECT_EQ(r.err, first.err) << command << " " << flags;
    }
  }
}

// tower3 with a disturbances: section: the symbolic world leaves its drops out, a flag overrides it.
std::string disturbed_tower(const std::string& dir) {
  std::ofstream out(dir + "/tower.yaml");
  out << read_all(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml")
      << "\ndisturbances:\n  drop_probability: 0.2\n  knock_probability: 0.05\n  action_failure_probability: 0.3\n";
  return dir + "/tower.yaml";
}

nlohmann::json json_of(const CliResult& r, const std::string& what) {
  EXPECT_EQ(r.exit_code, 0) << what << "\n" << r.err;
  return r.out.empty() ? nlohmann::json() : nlohmann::json::parse(r.out);
}

// What each command reads from the flags over the domain, as its JSON reports it.
struct Read {
  nlohmann::json run, evolve, compare;
};
Read read_disturbances(const std::string& domain, const std::string& flags, const std::string& dir) {
  Read read;
  read.run = json_of(run_cli("run " + domain + " --json --episodes 1 " + flags), "run " + flags)["disturbances"];
  const auto evolved = run_cli("evolve " + domain + " --quiet --generations 1 --population 2 --held-out 0 --out " +
                               dir + "/evolve " + flags);
  EXPECT_EQ(evolved.exit_code, 0) << "evolve " << flags << "\n" << evolved.err;
  read.evolve = nlohmann::json::parse(read_all(dir + "/evolve/summary.json"))["disturbances"];
  read.compare = json_of(run_cli("compare " + domain + " --json --quiet --runs 1 --generations 1 --population 2 " +
                                 "--episodes 1 --out " + dir + "/compare " + flags),
                         "compare " + flags)["disturbances"];
  return read;
}

nlohmann::json disturbances(double drop, double knock, double action_failure) {
  return {{"drop_probability", drop}, {"knock_probability", knock}, {"action_failure_probability", action_failure}};
}

TEST(CliSharedFlags, EvolveAndCompareReadTheDisturbancesRunReads) {
  const std::string dir = fresh_test_dir("shared_flags_read");
  const std::string domain = disturbed_tower(dir);
  struct Case {
    std::string flags;
    nlohmann::json expected;
  };
  const Case cases[] = {
      {"", disturbances(0.0, 0.0, 0.3)},  // the section's, less the drops and knocks symbolic has not
      {"--action-failure 0.05", disturbances(0.0, 0.0, 0.05)},
      {"--action-failure 0", disturbances(0.0, 0.0, 0.0)},
#ifdef BTFORGE_HAS_PHYSICS
      {"--world physics --knock 0", disturbances(0.2, 0.0, 0.3)},
#endif
  };
  for (const Case& c : cases) {
    const std::string sub = dir + "/" + std::to_string(&c - cases);
    const Read read = read_disturbances(domain, c.flags, sub);
    EXPECT_EQ(read.run, c.expected) << c.flags;
    EXPECT_EQ(read.evolve, read.run) << c.flags;
    EXPECT_EQ(read.compare, read.run) << c.flags;
  }
}

}  // namespace
