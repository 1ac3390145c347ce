// Recording only observes: `run --record` and `--trace` against the same command without them,
// over many seeds (each a process of its own, so labelled slow).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "btforge_same_" + std::to_string(::getpid()) + "_" + name;
}

// Outcome, ticks, cost and actions of the one episode `args` runs (--json).
std::string episode_figures(const std::string& args) {
  const auto r = run_cli(args + " --json");
  if (r.exit_code != 0) return "exit " + std::to_string(r.exit_code) + ": " + r.err;
  const nlohmann::json e = nlohmann::json::parse(r.out)["results"][0];
  return e["outcome"].get<std::string>() + " " + std::to_string(e["ticks"].get<std::uint64_t>()) + " " +
         e["cost"].dump() + " " + e["executed_actions"].dump() + " " + e["reason"].get<std::string>();
}

// Recording only observes: --record and --trace change no episode, with or without --replan,
// under both policies (the recorder's pass-through world once hid the symbolic world from
// replanning, and 7 of these 20 seeds failed recorded where they succeeded plain).
TEST(RecordCli, RecordAndTraceLeaveEveryEpisodeUnchanged) {
  const std::string page = temp("same.html"), trace = temp("same.jsonl");
  for (const char* policy : {"", " --replan", " --until status", " --until status --replan"})
    for (int seed = 1; seed <= 20; ++seed) {
      const std::string args = "run domains/tower3.yaml --action-failure 0.2 --seed " + std::to_string(seed) + policy;
      SCOPED_TRACE(args);
      const std::string plain = episode_figures(args);
      EXPECT_EQ(episode_figures(args + " --record " + page), plain);
      if (std::string(policy).find("--replan") == std::string::npos) {
        EXPECT_EQ(episode_figures(args + " --trace " + trace + " --record " + page), plain);
      }
    }
}

#ifdef BTFORGE_HAS_PHYSICS
TEST(RecordCli, PhysicsRecordAndTraceLeaveTheEpisodeUnchanged) {
  const std::string page = temp("same_physics.html"), trace = temp("same_physics.jsonl");
  for (const char* policy : {"", " --replan", " --until status"})
    for (int seed = 1; seed <= 2; ++seed) {
      const std::string args = "run domains/tower3.yaml --world physics --action-failure 0.2 --drop 0.2 --seed " +
                               std::to_string(seed) + policy;
      SCOPED_TRACE(args);
      const std::string plain = episode_figures(args);
      EXPECT_EQ(episode_figures(args + " --record " + page), plain);
      if (std::string(policy).find("--replan") == std::string::npos) {
        EXPECT_EQ(episode_figures(args + " --trace " + trace), plain);
      }
    }
}

#endif

}  // namespace
}  // namespace btforge
