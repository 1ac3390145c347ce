// btforge evolve --resume continues in the world and with the disturbances the checkpoint
// records: a user need not repeat --world, --drop, --knock or --action-failure, a flag that says
// otherwise is a usage error, and a checkpoint from before they were recorded still resumes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;

std::string run_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "evolve_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  return dir;
}

// generations.csv without its last column (cumulative wall seconds, which differ run to run).
std::string csv_without_wall_time(const std::string& path) {
  std::istringstream in(testing::read_all(path));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// The summary fields that must be equal for two runs to be the same run.
void expect_same_summary(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* key : {"status", "best_cost", "best_genome", "best_episodes", "best_success_rate", "generations",
                          "evaluations", "cache_hits", "episodes", "deterministic"})
    EXPECT_EQ(a[key], b[key]) << key;
}

// tower3 with `flags`: run 10 generations into `parts` and resumed to 25, and the same 25
// generations run straight into `whole`.
struct ResumedAndStraight {
  nlohmann::json resumed, straight;  // their --json summaries
  std::string resumed_err;
};
ResumedAndStraight resumed_and_straight(const std::string& flags, const std::string& parts, const std::string& whole) {
  const std::string evolve = "evolve domains/tower3.yaml --seed 9 " + flags;
  const auto first = run_cli(evolve + " --generations 10 --out " + parts);
  EXPECT_EQ(first.exit_code, 0) << first.err;
  // The resume names neither the seed nor the flags: the checkpoint has them.
  const auto resumed = run_cli("evolve domains/tower3.yaml --resume " + parts + " --generations 25 --json");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto straight = run_cli(evolve + " --generations 25 --json --out " + whole);
  EXPECT_EQ(straight.exit_code, 0) << straight.err;
  return {nlohmann::json::parse(resumed.out, nullptr, false), nlohmann::json::parse(straight.out, nullptr, false),
          resumed.err};
}

TEST(CliEvolveResume, ContinuesToTheSameResult) {
  const std::string parts = run_dir("resume"), whole = run_dir("straight");
  const ResumedAndStraight r = resumed_and_straight("", parts, whole);
  expect_same_summary(r.resumed, r.straight);
  EXPECT_TRUE(r.straight["deterministic"].get<bool>());
  EXPECT_EQ(csv_without_wall_time(parts + "/generations.csv"), csv_without_wall_time(whole + "/generations.csv"));
  std::filesystem::remove_all(parts);
  std::filesystem::remove_all(whole);
}

TEST(CliEvolveResume, KeepsTheDisturbancesWithoutRepeatingTheFlags) {
  const std::string parts = run_dir("resume_disturbed"), whole = run_dir("straight_disturbed");
  const ResumedAndStraight r = resumed_and_straight("--action-failure 0.1", parts, whole);
  const auto cp = nlohmann::json::parse(testing::read_all(parts + "/checkpoint.json"));
  EXPECT_EQ(cp["world"]["name"], "symbolic");
  EXPECT_EQ(cp["world"]["action_failure_probability"], 0.1);
  EXPECT_EQ(r.resumed_err.find("note"), std::string::npos) << r.resumed_err;
  expect_same_summary(r.resumed, r.straight);
  EXPECT_FALSE(r.straight["deterministic"].get<bool>());
  EXPECT_EQ(csv_without_wall_time(parts + "/generations.csv"), csv_without_wall_time(whole + "/generations.csv"));
  // The domain has no disturbances: without the stored 0.1 the resumed run would differ.
  const auto undisturbed =
      nlohmann::json::parse(run_cli("evolve domains/tower3.yaml --generations 25 --seed 9 --json").out);
  EXPECT_NE(undisturbed["best_cost"], r.straight["best_cost"]);

  // Repeating the stored values is fine.
  const auto repeated = run_cli("evolve domains/tower3.yaml --resume " + parts +
                                " --generations 26 --world symbolic --action-failure 0.1 --drop 0 --json");
  EXPECT_EQ(repeated.exit_code, 0) << repeated.err;
  std::filesystem::remove_all(parts);
  std::filesystem::remove_all(whole);
}

TEST(CliEvolveResume, AContradictingFlagExitsTwoNamingFlagStoredAndGivenValue) {
  const std::string dir = run_dir("resume_contradiction");
  ASSERT_EQ(run_cli("evolve domains/tower3.yaml --generations 5 --seed 3 --action-failure 0.1 --out " + dir).exit_code,
            0);
  const std::string before = testing::read_all(dir + "/checkpoint.json");

  const auto failure = run_cli("evolve domains/tower3.yaml --resume " + dir + " --action-failure 0.25");
  EXPECT_EQ(failure.exit_code, 2);
  EXPECT_NE(failure.err.find("--action-failure 0.25 contradicts the run in " + dir +
                             "/checkpoint.json, which has "
                             "--action-failure 0.1"),
            std::string::npos)
      << failure.err;

  const auto world = run_cli("evolve domains/tower3.yaml --resume " + dir + " --world physics --drop 0.3");
  EXPECT_EQ(world.exit_code, 2);
  EXPECT_NE(world.err.find("--world physics contradicts"), std::string::npos) << world.err;
  EXPECT_NE(world.err.find("which has --world symbolic"), std::string::npos) << world.err;
  EXPECT_NE(world.err.find("--drop 0.3 contradicts"), std::string::npos) << world.err;
  EXPECT_NE(world.err.find("which has --drop 0.0"), std::string::npos) << world.err;

  EXPECT_EQ(testing::read_all(dir + "/checkpoint.json"), before) << "a refused resume must not touch the run";
  std::filesystem::remove_all(dir);
}

// --held-out shapes the summary as --episodes does: a resumed run ends with the final check the
// run began with (not the flag's default), and a contradicting --held-out is refused.
TEST(CliEvolveResume, KeepsTheHeldOutEpisodes) {
  const std::string parts = run_dir("resume_held_out"), whole = run_dir("straight_held_out");
  const std::string task = "evolve domains/tower3.yaml --seed 5 --action-failure 0.2 --held-out 7";
  ASSERT_EQ(run_cli(task + " --generations 4 --out " + parts).exit_code, 0);
  nlohmann::json cp = nlohmann::json::parse(testing::read_all(parts + "/checkpoint.json"));
  EXPECT_EQ(cp["held_out_episodes"], 7);
  const std::string before = testing::read_all(parts + "/checkpoint.json");
  const auto refused = run_cli("evolve domains/tower3.yaml --resume " + parts + " --generations 8 --held-out 9");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(
      refused.err.find("--held-out 9 contradicts the run in " + parts + "/checkpoint.json, which has --held-out 7"),
      std::string::npos)
      << refused.err;
  EXPECT_TRUE(testing::read_all(parts + "/checkpoint.json") == before) << "a refused resume must not touch the run";

  const auto resumed = run_cli("evolve domains/tower3.yaml --resume " + parts + " --generations 8 --json");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto straight = run_cli(task + " --generations 8 --json --out " + whole);
  ASSERT_EQ(straight.exit_code, 0) << straight.err;
  nlohmann::json a = nlohmann::json::parse(resumed.out), b = nlohmann::json::parse(straight.out);
  expect_same_summary(a, b);
  for (const char* key : {"held_out_episodes", "held_out_seed", "held_out_best", "held_out_planner"})
    EXPECT_EQ(a[key], b[key]) << key;
  EXPECT_EQ(a["held_out_episodes"], 7);
  // Repeating the stored value is fine.
  EXPECT_EQ(run_cli("evolve domains/tower3.yaml --resume " + parts + " --generations 9 --held-out 7 -q").exit_code, 0);
  std::filesystem::remove_all(parts);
  std::filesystem::remove_all(whole);
}

// A checkpoint without a checksum (version 1) would let anyone edit the journal: refused, exit 2.
TEST(CliEvolveResume, AVersionOneCheckpointIsRefused) {
  const std::string dir = run_dir("resume_old_checkpoint");
  ASSERT_EQ(run_cli("evolve domains/tower3.yaml --generations 10 --seed 9 --out " + dir).exit_code, 0);
  auto cp = nlohmann::json::parse(testing::read_all(dir + "/checkpoint.json"));
  cp.erase("world");
  cp.erase("checksum");
  cp["journal"].erase("hash");
  cp["version"] = 1;
  std::ofstream(dir + "/checkpoint.json") << cp.dump();
  const std::string journal = testing::read_all(dir + "/run.journal");

  const auto resumed = run_cli("evolve domains/tower3.yaml --resume " + dir + " --generations 25");
  EXPECT_EQ(resumed.exit_code, 2) << resumed.err;
  EXPECT_NE(resumed.err.find("checkpoint version 1 has no checksum"), std::string::npos) << resumed.err;
  EXPECT_EQ(testing::read_all(dir + "/run.journal"), journal) << "a refused resume must not touch the run";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace btforge
