// btforge evolve --mpi under mpirun: the same result as one process with the same seed, also
// when a worker hangs or dies.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/run_cli.hpp"

namespace {

struct Outcome : btforge::testing::CliResult {
  nlohmann::json json() const { return nlohmann::json::parse(out); }
};

Outcome shell(const std::string& command) { return {btforge::testing::run_shell(command)}; }

Outcome single(const std::string& args) { return {btforge::testing::run_cli(args)}; }

// CI runs as root; two cores host three ranks.
Outcome ranks(int k, const std::string& args, const std::string& mpirun_options = "") {
  return shell(std::string(BTFORGE_MPIRUN) + " --allow-run-as-root --oversubscribe " + mpirun_options + " -np " +
               std::to_string(k) + " " + BTFORGE_BINARY + " " + args + " --mpi");
}

void expect_same_run(const Outcome& one, const Outcome& many) {
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(many.exit_code, 0) << many.err;
  const auto a = one.json(), b = many.json();
  for (const char* key : {"status", "best_cost", "best_genome", "evaluations", "episodes", "cache_hits", "generations",
                          "best_episodes", "best_cost_stddev", "best_success_rate"})
    EXPECT_EQ(a.at(key), b.at(key)) << key;
}

const std::string kSymbolic = "evolve domains/tower3.yaml --generations 15 --population 20 --seed 5 --json";
// Random action failures: several episodes per genome and re-evaluations of survivors.
const std::string kDisturbed = kSymbolic + " --action-failure 0.2 --episodes 3";

TEST(MpiEvolve, ThreeRanksMatchOneProcessInTheSymbolicWorld) {
  const Outcome one = single(kSymbolic);
  expect_same_run(one, ranks(3, kSymbolic));
  EXPECT_GT(one.json().at("evaluations").get<int>(), 100);
}

TEST(MpiEvolve, ThreeRanksMatchOneProcessWithActionFailures) {
  const Outcome one = single(kDisturbed);
  expect_same_run(one, ranks(3, kDisturbed));
  const auto j = one.json();
  EXPECT_FALSE(j.at("deterministic").get<bool>());
  EXPECT_GT(j.at("episodes").get<int>(), j.at("evaluations").get<int>());
}

TEST(MpiEvolve, TwoRanksAndOneRankMatchToo) {
  const Outcome one = single(kDisturbed);
  expect_same_run(one, ranks(2, kDisturbed));
  const Outcome alone = ranks(1, kDisturbed);
  expect_same_run(one, alone);
  EXPECT_NE(alone.err.find("one rank"), std::string::npos) << alone.err;
}

TEST(MpiEvolve, CheckpointOfAnMpiRunResumesToTheSameEnd) {
  const std::string dir = ::testing::TempDir() + "mpi_resume_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  const std::string base =
      "evolve domains/tower3.yaml --population 20 --seed 8 --action-failure 0.2 --episodes 2 --json";
  ASSERT_EQ(ranks(3, base + " --generations 6 --out " + dir).exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(dir + "/checkpoint.json"));
  // The world's disturbances come from the flags, not the checkpoint: give them again.
  const Outcome resumed =
      ranks(3, "evolve domains/tower3.yaml --action-failure 0.2 --json --generations 12 --resume " + dir);
  expect_same_run(single(base + " --generations 12"), resumed);
  std::filesystem::remove_all(dir);
}

TEST(MpiEvolve, ASilentWorkerIsReportedAndTheOtherFinishesTheSameRun) {
  const Outcome one = single(kDisturbed);
  const Outcome many =
      ranks(3, kDisturbed + " --mpi-timeout 1", "-x BTFORGE_MPI_TEST_SILENT_RANK=2 -x BTFORGE_MPI_TEST_SILENT_AFTER=3");
  expect_same_run(one, many);
  EXPECT_NE(many.err.find("rank 2 did not answer within 1 s"), std::string::npos) << many.err;
  EXPECT_NE(many.err.find("re-sent"), std::string::npos) << many.err;
}

TEST(MpiEvolve, NoWorkerLeftStopsWithAClearErrorAndACheckpoint) {
  const std::string dir = ::testing::TempDir() + "mpi_lost_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  const Outcome r = ranks(2, kDisturbed + " --mpi-timeout 1 --out " + dir,
                          "-x BTFORGE_MPI_TEST_SILENT_RANK=1 -x BTFORGE_MPI_TEST_SILENT_AFTER=20");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("error: no worker rank is left"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("resume with --resume " + dir), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint.json"));
  EXPECT_EQ(r.json().at("status"), "interrupted");
  std::filesystem::remove_all(dir);
}

// A worker that exits abruptly (no MPI_Finalize) mid-run. Open MPI 4.1's mpirun kills the whole
// job for that unless told --enable-recovery; with it, rank 0 re-sends the dead rank's work.
TEST(MpiEvolve, ADeadWorkerUnderEnableRecoveryLeavesTheSameRun) {
  const Outcome one = single(kDisturbed);
  const Outcome many = ranks(3, kDisturbed + " --mpi-timeout 1",
                             "--enable-recovery -x BTFORGE_MPI_TEST_SILENT_RANK=2 -x BTFORGE_MPI_TEST_EXIT_AFTER=3");
  expect_same_run(one, many);
  EXPECT_NE(many.err.find("rank 2 did not answer"), std::string::npos) << many.err;
}

// Without --enable-recovery the same crash ends the job: documented (docs/user-guide.md
// "Running on a cluster"), and checked so the guide stays true.
TEST(MpiEvolve, ADeadWorkerWithoutRecoveryEndsTheJob) {
  const Outcome many =
      ranks(3, kDisturbed + " --mpi-timeout 1", "-x BTFORGE_MPI_TEST_SILENT_RANK=2 -x BTFORGE_MPI_TEST_EXIT_AFTER=3");
  EXPECT_NE(many.exit_code, 0);
  EXPECT_NE(many.err.find("exited with non-zero status"), std::string::npos) << many.err;
}

}  // namespace
