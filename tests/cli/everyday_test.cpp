// Everyday use of the command line: progress, Ctrl-C, suggestions, readable pictures, small edges.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using btforge::testing::read_all;
using btforge::testing::run_cli;
using btforge::testing::run_shell;

const std::string kBinary = BTFORGE_BINARY;

std::string fresh_dir(const std::string& name) { return btforge::testing::fresh_test_dir("everyday_" + name); }

// Starts `args` in the background with stderr to DIR/err, waits (up to a minute) until `ready`
// (a shell test) holds, sends SIGINT and prints the exit code last on stdout as "code=N".
btforge::testing::CliResult interrupt_when(const std::string& args, const std::string& dir, const std::string& ready) {
  return run_shell(kBinary + " " + args + " >" + dir + "/out 2>" + dir + "/err & p=$!; i=0; until " + ready +
                   " || [ $i -ge 1200 ]; do sleep 0.05; i=$((i+1)); done; kill -INT $p; wait $p; echo code=$?");
}

// ----- Ctrl-C keeps what was done -----------------------------------------------------------------

TEST(EverydayInterrupt, CtrlCInRunPrintsAndWritesTheSummaryOfTheEpisodesDone) {
  const std::string dir = fresh_dir("interrupt");
  // The trace file appears when episode 1 is done: from then on the loop runs.
  auto r = interrupt_when("run domains/tower3.yaml --episodes 1000000000 --json --trace " + dir + "/t.jsonl", dir,
                          "[ -e " + dir + "/t.jsonl ]");
  EXPECT_NE(r.out.find("code=130"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read_all(dir + "/out"));
  EXPECT_TRUE(j.at("interrupted").get<bool>());
  const auto done = j.at("episodes").get<std::uint64_t>();
  EXPECT_GE(done, 1u);
  EXPECT_LT(done, 1000000000u);
  EXPECT_EQ(j.at("episodes_requested").get<std::uint64_t>(), 1000000000u);
  EXPECT_EQ(j.at("results").size(), done);  // every episode done, and only those
  EXPECT_EQ(j.at("successes").get<std::uint64_t>(), done);
  EXPECT_DOUBLE_EQ(j.at("success_rate").get<double>(), 1.0);
  EXPECT_NE(read_all(dir + "/err").find("btforge run: interrupted after " + std::to_string(done) + " of 1000000000"),
            std::string::npos);

  fs::remove(dir + "/t.jsonl");
  r = interrupt_when("run domains/tower3.yaml --episodes 1000000000 --trace " + dir + "/t.jsonl", dir,
                     "[ -e " + dir + "/t.jsonl ]");
  EXPECT_NE(r.out.find("code=130"), std::string::npos) << r.out;
  const std::string text = read_all(dir + "/out");
  EXPECT_NE(text.find(" episode(s) (interrupted; 1000000000 asked for) of the planner's tree"), std::string::npos)
      << text;
  EXPECT_NE(text.find("success rate 100.0%"), std::string::npos) << text;
  fs::remove_all(dir);
}

TEST(EverydayInterrupt, ARunStoppedBeforeItsFirstEpisodeEndedReportsNoFigures) {
  const std::string dir = fresh_dir("interrupt_none");
  // Every action fails and the tick limit is out of reach: the one episode cannot end in a
  // second, so the stop comes before any episode is done.
  const std::string args = "run domains/tower3.yaml --action-failure 1 --max-ticks 1000000000 --episodes 1";
  auto r = interrupt_when(args + " --json", dir, "[ $i -ge 20 ]");
  EXPECT_NE(r.out.find("code=130"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read_all(dir + "/out"));
  EXPECT_EQ(j.at("episodes").get<std::uint64_t>(), 0u);
  for (const char* key : {"success_rate", "goal_rate", "mean_ticks", "mean_cost"})
    EXPECT_TRUE(j.at(key).is_null()) << key << ": " << j.at(key);

  r = interrupt_when(args, dir, "[ $i -ge 20 ]");
  EXPECT_NE(r.out.find("code=130"), std::string::npos) << r.out;
  const std::string text = read_all(dir + "/out");
  EXPECT_NE(text.find("no episode finished: no success rate, ticks or cost to report"), std::string::npos) << text;
  EXPECT_EQ(text.find("mean cost"), std::string::npos) << text;
  fs::remove_all(dir);
}

// ----- the command line suggests ------------------------------------------------------------------

TEST(EverydaySuggestions, MisspeltOptionsCommandsAndValuesGetTheClosestName) {
  auto r = run_cli("plan domains/tower3.yaml --fromat dot");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("btforge: error: unknown option --fromat; did you mean '--format'?"), std::string::npos)
      << r.err;
  r = run_cli("run domains/tower3.yaml --episdoes 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("did you mean '--episodes'?"), std::string::npos) << r.err;
  r = run_cli("pln domains/tower3.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("btforge: error: unknown command 'pln'; did you mean 'plan'?"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("A subcommand is required"), std::string::npos) << r.err;
  r = run_cli("plan domains/tower3.yaml --format pgn");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--format must be one of text, genome, json, dot, xml, png, svg, html, plan, not 'pgn'; did "
                       "you mean 'png'?"),
            std::string::npos)
      << r.err;
}

// `--tree "$T"` with T unset: an empty value is an error at every option that takes one, never
// "option not given" (the planner's tree run, a run saved nowhere, a resume that starts afresh).
TEST(EverydaySuggestions, AnEmptyValueIsRefusedAtEveryOption) {
  const std::string dir = fresh_dir("empty_values");
  for (const char* args :
       {"run domains/tower3.yaml --tree ''", "run domains/tower3.yaml --genome ''",
        "run domains/tower3.yaml --record ''", "run domains/tower3.yaml --trace ''", "plan domains/tower3.yaml -o ''",
        "show domains/tower3.yaml --genome ''", "evolve domains/tower3.yaml --generations 2 --out ''",
        "evolve domains/tower3.yaml --generations 2 --resume ''", "compare domains/tower3.yaml --out ''", "check ''"}) {
    SCOPED_TRACE(args);
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("must not be empty"), std::string::npos) << r.err;
  }
}

TEST(EverydaySuggestions, EnumValuesAreReadInAnyCase) {
  const std::string dir = fresh_dir("case");
  auto r = run_cli("plan domains/tower3.yaml --format GENOME -o " + dir + "/t.genome");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_all(dir + "/t.genome"), run_cli("plan domains/tower3.yaml --format genome").out);
  r = run_cli("run domains/tower3.yaml --until Goal --tree " + dir + "/t.genome");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("until goal"), std::string::npos) << r.out;
  r = run_cli("plan domains/tower3.yaml --format PNG -o " + dir + "/t.png");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_all(dir + "/t.png").substr(1, 3), "PNG");
  fs::remove_all(dir);
}

TEST(EverydaySuggestions, AnUnknownLeafInATreeFileGetsTheClosestGroundLeaf) {
  const std::string dir = fresh_dir("leaf");
  for (const char* format : {"genome", "json", "xml"}) {
    const std::string file = dir + "/t." + format;
    ASSERT_EQ(run_cli("plan domains/tower3.yaml --format " + std::string(format) + " -o " + file).exit_code, 0);
    std::string text = read_all(file);
    // BT.CPP XML names a leaf by its ID and ports: misspell a port value there.
    const std::string right = std::string(format) == "xml" ? "\"red\"" : "on(red,target)";
    const std::string wrong = std::string(format) == "xml" ? "\"rde\"" : "on(red,trget)";
    for (auto at = text.find(right); at != std::string::npos; at = text.find(right, at))
      text.replace(at, right.size(), wrong);
    std::ofstream(file) << text;
    const auto r = run_cli("run domains/tower3.yaml --tree " + file);
    EXPECT_EQ(r.exit_code, 2) << format;
    const std::string leaf = std::string(format) == "xml" ? "'on(rde,target)'" : "'on(red,trget)'";
    EXPECT_NE(r.err.find("unknown leaf " + leaf + " (not a ground condition or action of the domain); "),
              std::string::npos)
        << format << ": " << r.err;
    EXPECT_NE(r.err.find("did you mean 'on(red,target)'?"), std::string::npos) << format << ": " << r.err;
  }
  fs::remove_all(dir);
}

TEST(EverydaySuggestions, ADotFileOrTextViewGivenAsATreeSaysItCannotBeReadBack) {
  const std::string dir = fresh_dir("dot");
  for (const char* format : {"dot", "text"}) {
    const std::string file = dir + "/t." + format;
    ASSERT_EQ(run_cli("plan domains/tower3.yaml --format " + std::string(format) + " -o " + file).exit_code, 0);
    const auto r = run_cli("run domains/tower3.yaml --tree " + file);
    EXPECT_EQ(r.exit_code, 2) << format;
    EXPECT_NE(r.err.find("cannot read back; give the tree as genome text, BT.CPP XML or JSON"), std::string::npos)
        << format << ": " << r.err;
    EXPECT_EQ(r.err.find("unknown leaf"), std::string::npos) << r.err;
  }
  const auto r = run_cli("show domains/tower3.yaml --format genome --tree " + dir + "/t.dot");
  EXPECT_NE(r.err.find("this is Graphviz DOT"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// ----- pictures of big trees are readable ----------------------------------------------------------

// Width and height of a PNG, from its IHDR chunk.
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& png) {
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(png.at(at + k));
    return v;
  };
  return {be32(16), be32(20)};
}

TEST(EverydayPictures, APictureOfABigTreeIsBoundedAndSaysWhatItHides) {
  if (std::system("command -v dot >/dev/null 2>&1") != 0) GTEST_SKIP() << "Graphviz dot is not installed";
  const std::string dir = fresh_dir("pictures");
  // mixed16's tree has 1105 nodes (a 32767 px wide picture, scaled down by Graphviz, when every
  // level was drawn top down); croissant's is 23 levels deep.
  for (const char* domain : {"mixed16", "croissant", "towers4x3"}) {
    const std::string png = dir + "/" + domain + ".png";
    const auto r = run_cli("plan domains/" + std::string(domain) + ".yaml --format png -o " + png);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto [width, height] = png_size(read_all(png));
    EXPECT_LE(width, 5000u) << domain;
    EXPECT_LE(height, 5000u) << domain;
    EXPECT_NE(r.err.find("btforge: note: the picture shows the first "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--depth N draws more"), std::string::npos) << r.err;
  }
  // A small tree is drawn whole, as before, without a note.
  const auto r = run_cli("plan domains/tower3.yaml --format png -o " + dir + "/tower3.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("note:"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(EverydayPictures, PlanTakesDepthAsShowDoes) {
  const auto r = run_cli("plan domains/mixed16.yaml --format dot --depth 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t nodes = 0;
  for (auto at = r.out.find("[label="); at != std::string::npos; at = r.out.find("[label=", at + 1)) ++nodes;
  EXPECT_GE(nodes, 2u);
  EXPECT_LE(nodes, 40u);
  EXPECT_NE(r.out.find(" nodes)\""), std::string::npos) << "no collapsed subtree counts what it hides";
  // The dot text of a big tree stays whole unless --depth says otherwise: it is data, not a picture.
  const auto whole = run_cli("plan domains/mixed16.yaml --format dot");
  EXPECT_EQ(whole.out.find(" nodes)\""), std::string::npos);
}

// ----- small ones ----------------------------------------------------------------------------------

TEST(EverydaySmall, OutDashIsRefusedNotMadeADirectory) {
  const std::string dir = fresh_dir("dash");
  for (const char* command : {"compare", "evolve"}) {
    const auto r = run_shell("cd " + dir + " && " + kBinary + " " + command + " " + BTFORGE_SOURCE_DIR +
                             "/domains/tower3.yaml --generations 2 --out -");
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("--out - would be a directory named '-'"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/-")) << command;
  }
  fs::remove_all(dir);
}

TEST(EverydaySmall, PddlTasksAreLabelledByDomainAndProblem) {
  const std::string task = "domains/pddl/logistics-domain.pddl domains/pddl/logistics-problem.pddl";
  auto r = run_cli("plan " + task);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.rfind("logistics/two-cities: planned", 0), 0u) << r.err;
  r = run_cli("run " + task + " --episodes 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("logistics/two-cities: 2 episode(s)", 0), 0u) << r.out;
  r = run_cli("run " + task + " --json");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("domain"), "logistics");
  EXPECT_EQ(j.at("problem"), "two-cities");
  // A YAML domain is its own task: the name alone.
  r = run_cli("plan domains/tower3.yaml");
  EXPECT_EQ(r.err.rfind("tower3: planned", 0), 0u) << r.err;
}

TEST(EverydaySmall, FailureLinesAreCutAndJsonKeepsTheWholeText) {
  const std::string args = "run domains/mixed16.yaml --action-failure 0.3 --episodes 5 --until status";
  const auto r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t failures = 0, start = 0;
  for (std::size_t end = r.out.find('\n'); end != std::string::npos; start = end + 1, end = r.out.find('\n', start)) {
    const std::string line = r.out.substr(start, end - start);
    EXPECT_LE(line.size(), 300u) << line;
    failures += line.find("unmet goals") != std::string::npos;
  }
  ASSERT_GT(failures, 0u) << r.out;
  EXPECT_NE(r.out.find(" more (--json lists all)"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(run_cli(args + " --json").out);
  std::size_t longest = 0;
  for (const auto& e : j.at("results")) longest = std::max(longest, e.at("unmet_goals").size());
  EXPECT_GT(longest, 4u);  // the whole list, not the four the line shows
}

}  // namespace
