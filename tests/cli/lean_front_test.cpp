// The lean btforge and btforge-full (cli/full_binary.hpp): the front writes what btforge-full
// writes, hands everything else over with the same arguments, streams and exit code, and says
// what is missing when btforge-full is not beside it.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::run_cli;
using testing::run_shell;

const std::string kFull = (std::filesystem::path(BTFORGE_BINARY).parent_path() / "btforge-full").string();

bool two_binaries() { return std::filesystem::exists(kFull); }

TEST(LeanFront, PlanWritesWhatBtforgeFullWritesInEveryFormatItKeeps) {
  if (!two_binaries()) GTEST_SKIP() << "a build without Simbody and MPI has one btforge";
  for (const char* format : {"text", "genome", "json", "dot"}) {
    const auto lean = run_cli(std::string("plan domains/tower3.yaml --format ") + format);
    const auto full = run_shell(kFull + " plan domains/tower3.yaml --format " + format);
    ASSERT_EQ(lean.exit_code, 0) << format << ": " << lean.err;
    EXPECT_EQ(lean.out, full.out) << format;
  }
  // --json's statistics and tree, all but the time planning took.
  auto lean = nlohmann::json::parse(run_cli("plan domains/tower3.yaml --json").out);
  auto full = nlohmann::json::parse(run_shell(kFull + " plan domains/tower3.yaml --json").out);
  for (const char* clock : {"planning_seconds", "wall_seconds"}) {
    lean.erase(clock);
    full.erase(clock);
  }
  EXPECT_EQ(lean, full);
}

TEST(LeanFront, OtherFormatsAndCommandsAreHandedOverWithTheirExitCodes) {
  if (!two_binaries()) GTEST_SKIP() << "a build without Simbody and MPI has one btforge";
  const auto xml = run_cli("plan domains/tower3.yaml --format xml");
  EXPECT_EQ(xml.exit_code, 0) << xml.err;
  EXPECT_NE(xml.out.find("BTCPP_format=\"4\""), std::string::npos);
  EXPECT_EQ(run_cli("check domains/tower3.yaml").exit_code, 0);
  EXPECT_EQ(run_cli("check domains/no_such_domain.yaml").exit_code, 2);
  EXPECT_EQ(run_cli("frobnicate").exit_code, 2);
  const auto version = run_cli("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("btforge 0.1.0"), std::string::npos);
  // Usage errors of plan itself come from the front, as from btforge-full.
  EXPECT_EQ(run_cli("plan").exit_code, 2);
  EXPECT_EQ(run_cli("plan domains/tower3.yaml --format nosuch").exit_code, 2);
}

TEST(LeanFront, WithoutBtforgeFullBesideItTheFrontSaysWhatIsMissing) {
  if (!two_binaries()) GTEST_SKIP() << "a build without Simbody and MPI has one btforge";
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "btforge_lean_alone";
  std::filesystem::create_directories(dir);
  const std::filesystem::path alone = dir / "btforge";
  std::filesystem::copy_file(BTFORGE_BINARY, alone, std::filesystem::copy_options::overwrite_existing);
  const auto plan = run_shell(alone.string() + " plan domains/tower3.yaml --format genome");
  EXPECT_EQ(plan.exit_code, 0) << plan.err;  // the front's own work needs nothing else
  const auto run = run_shell(alone.string() + " run domains/tower3.yaml --episodes 1");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("btforge-full"), std::string::npos) << run.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace btforge
