// btforge evolve --from random starts with the grammar operators a random population needs
// (ga::scratch_operators), unless the domain's ga: section chose its own; seeded runs keep the
// thesis's operators.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::fresh_test_dir;
using testing::read_all;
using testing::run_cli;

nlohmann::json evolve_config(const std::string& domain, const std::string& from, const std::string& name) {
  const std::string out = fresh_test_dir(name);
  std::filesystem::remove_all(out);
  const auto r =
      run_cli("evolve " + domain + " --from " + from + " --generations 1 --population 4 --seed 1 --quiet --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(read_all(out + "/summary.json"))["config"];
}

TEST(CliEvolveScratch, ARandomStartGetsTheGrammarOperators) {
  const nlohmann::json c = evolve_config("domains/tower3.yaml", "random", "scratch_random");
  EXPECT_DOUBLE_EQ(c["p_guarded"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(c["p_front"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(c["parsimony"].get<double>(), 0.01);
}

TEST(CliEvolveScratch, APlannerStartKeepsTheThesisOperators) {
  const nlohmann::json c = evolve_config("domains/tower3.yaml", "planner", "scratch_planner");
  EXPECT_DOUBLE_EQ(c["p_guarded"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(c["parsimony"].get<double>(), 0.0);
}

// tower3 with `ga_section` appended, evolved from random: the run's config.
nlohmann::json random_start_with(const std::string& ga_section, const std::string& name) {
  const std::string dir = fresh_test_dir(name);
  std::filesystem::create_directories(dir);
  const std::string domain = dir + "/tower3_" + name + ".yaml";
  {
    std::ofstream f(domain);
    f << read_all(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml") << "\nga:\n" << ga_section;
  }
  return evolve_config(domain, "random", name + "_run");
}

TEST(CliEvolveScratch, TheDomainsOwnOperatorsWin) {
  const nlohmann::json c = random_start_with("  p_guarded: 0.2\n", "scratch_own");
  EXPECT_DOUBLE_EQ(c["p_guarded"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(c["p_front"].get<double>(), 0.0);
}

TEST(CliEvolveScratch, OperatorsTheSectionTurnsOffStayOff) {
  // Decided from the keys the section gives, not from their values: zero on purpose is a choice.
  const nlohmann::json c = random_start_with("  p_guarded: 0\n", "scratch_off");
  EXPECT_DOUBLE_EQ(c["p_guarded"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(c["p_front"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(c["parsimony"].get<double>(), 0.0);
}

}  // namespace
}  // namespace btforge
