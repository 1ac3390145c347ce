// A long run's progress line end to end (cli/progress.hpp): it waits for the first line, which a
// stderr that is no terminal gets after a few seconds (label slow).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/run_cli.hpp"

namespace {

using btforge::testing::read_all;
using btforge::testing::run_shell;

const std::string kBinary = BTFORGE_BINARY;

// ----- progress a user can see --------------------------------------------------------------------

// Not a terminal: a plain line every few seconds (cli/progress.hpp), on stderr only, so --json on
// stdout stays one document; --quiet silences it.
TEST(EverydayProgress, ALongRunWritesProgressLinesToAStderrThatIsNoTerminal) {
  const std::string dir = btforge::testing::fresh_test_dir("progress");
  const std::string quiet = dir + "/quiet";
  std::filesystem::create_directories(quiet);
  // An absolute path: run_shell's `cd SOURCE &&` goes into the first background job only.
  const std::string domain = std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml";
  const auto r =
      run_shell(kBinary + " run " + domain + " --episodes 1000000000 --quiet >" + quiet + "/out 2>" + quiet +
                "/err & q=$!; " + kBinary + " run " + domain + " --episodes 1000000000 --json >" + dir + "/out 2>" +
                dir + "/err & p=$!; i=0; until grep -q 'left' " + dir +
                "/err || [ $i -ge 1200 ]; do sleep 0.05; i=$((i+1)); done; kill -INT $p $q; wait $p; c=$?; wait $q; "
                "echo \"code=$c quiet=$?\"");
  EXPECT_NE(r.out.find("code=130"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("quiet=130"), std::string::npos) << r.out;
  const std::string err = read_all(dir + "/err");
  EXPECT_NE(err.find("run: episode "), std::string::npos) << err;
  EXPECT_NE(err.find("/1000000000 (0%), "), std::string::npos) << err;
  EXPECT_NE(err.find(" elapsed, about "), std::string::npos) << err;
  EXPECT_EQ(err.find('\r'), std::string::npos) << "a redrawn line in a file";
  EXPECT_TRUE(nlohmann::json::accept(read_all(dir + "/out")));
  EXPECT_EQ(read_all(quiet + "/err").find("run: episode"), std::string::npos) << read_all(quiet + "/err");
  std::filesystem::remove_all(dir);
}

// The held-out episodes at the end of `evolve` have a progress line of their own, and Ctrl-C
// during them still writes the run (without their figures).
TEST(EverydayProgress, EvolvesHeldOutEpisodesHaveAProgressLine) {
  const std::string dir = btforge::testing::fresh_test_dir("held_out_progress");
  const std::string domain = std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml";
  const auto r = run_shell(
      kBinary + " evolve " + domain + " --generations 2 --population 4 --action-failure 0.1 --held-out 1000000 --out " +
      dir + "/run >" + dir + "/out 2>" + dir + "/err & p=$!; i=0; until grep -q 'held-out episode' " + dir +
      "/err || [ $i -ge 2400 ]; do sleep 0.05; i=$((i+1)); done; kill -INT $p; wait $p; "
      "echo \"code=$?\"");
  EXPECT_NE(r.out.find("code=130"), std::string::npos) << r.out;
  const std::string err = read_all(dir + "/err");
  EXPECT_NE(err.find("evolve: held-out episode "), std::string::npos) << err;
  // Under --until status the held-out episodes also run until goal: twice --held-out in all.
  EXPECT_NE(err.find("/2000000 ("), std::string::npos) << err;
  EXPECT_NE(err.find("interrupted during the held-out episodes"), std::string::npos) << err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/run/best.genome"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/run/planner.genome"));
  std::filesystem::remove_all(dir);
}

}  // namespace
