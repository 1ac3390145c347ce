// The commands: btforge run --record FILE.html, show --format html, show --depth.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

using testing::read_all;
using testing::run_cli;
using testing::run_shell;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "btforge_record_" + std::to_string(::getpid()) + "_" + name;
}

nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"btforge-data\">";
  const auto from = html.find(open);
  if (from == std::string::npos) return nullptr;
  return nlohmann::json::parse(html.substr(from + open.size(), html.find("</script>", from) - from - open.size()));
}

TEST(RecordCli, SymbolicEpisodePageHasTheTreeTheLiteralsAndNo3D) {
  const std::string page = temp("symbolic.html");
  const auto r = run_cli("run domains/tower3.yaml --action-failure 0.1 --seed 3 --record " + page);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json data = page_data(read_all(page));
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["mode"], "episode");
  EXPECT_EQ(data["world"], "symbolic");
  EXPECT_TRUE(data["scene"].is_null());
  EXPECT_GT(data["ticks"].get<int>(), 0);
  EXPECT_FALSE(data["trees"][0]["nodes"].empty());
  EXPECT_FALSE(data["literals"].empty());
}

TEST(RecordCli, RecordWantsAnHtmlFile) {
  const auto r = run_cli("run domains/tower3.yaml --record " + temp("episode.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--record wants FILE.html"), std::string::npos) << r.err;
}

TEST(RecordCli, RecordAndTraceTogetherWriteBoth) {
  const std::string page = temp("both.html"), trace = temp("both.jsonl");
  const auto r = run_cli("run domains/tower3.yaml --record " + page + " --trace " + trace);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json data = page_data(read_all(page));
  ASSERT_TRUE(data.is_object());
  std::size_t lines = 0;
  for (char c : read_all(trace)) lines += c == '\n';
  EXPECT_EQ(lines, data["changes"].size()) << "the page and the trace see the same status changes";
}

TEST(RecordCli, ReplanningRecordsEveryTreeVersionAndAReplanEvent) {
  const std::string page = temp("replan.html");
  const auto r = run_cli(
      "run domains/tower3.yaml --genome 's( on(red,target) on(green,red) pressed(green) on(blue,green) "
      "pressed(blue) )' --replan --record " +
      page);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json data = page_data(read_all(page));
  ASSERT_TRUE(data.is_object());
  ASSERT_GT(data["trees"].size(), 1u);
  EXPECT_EQ(data["trees"][0]["nodes"].size(), 6u);
  std::size_t replans = 0;
  for (const auto& e : data["events"]) replans += e[1] == "replan";
  EXPECT_EQ(replans, data["trees"].size() - 1);
  EXPECT_EQ(data["outcome"], "success");
}

#ifdef BTFORGE_HAS_PHYSICS
TEST(RecordCli, PhysicsEpisodePageEmbedsThreeJsAndTheScene) {
  const std::string page = temp("physics.html");
  const auto r = run_cli("run domains/tower3.yaml --world physics --drop 0.5 --seed 1 --record " + page);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = read_all(page);
  EXPECT_NE(html.find("THREE.OrbitControls"), std::string::npos);
  const nlohmann::json data = page_data(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["scene"]["bricks"].size(), 3u);
  EXPECT_FALSE(data["frames"].empty());
  EXPECT_LT(html.size(), 2'000'000u);
}

TEST(RecordCli, PhysicsRecordWithoutThreeJsStopsBeforeTheEpisodeAndSaysWhatToInstall) {
  const std::string page = temp("nothree.html");
  const auto r = run_shell("BTFORGE_THREE_DIR=/nonexistent " + std::string(BTFORGE_BINARY) +
                           " run domains/tower3.yaml --world physics --record " + page);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("libjs-three"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/three.min.js"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "") << "no episode ran";
  EXPECT_EQ(read_all(page), "") << "no page written";
}
#endif

TEST(ShowCli, HtmlIsAStaticSearchableTreePage) {
  const std::string page = temp("tree.html");
  const auto r =
      run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --format html --depth 2 -o " + page);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = read_all(page);
  const nlohmann::json data = page_data(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["mode"], "tree");
  EXPECT_EQ(data["collapse_depth"], 2);
  EXPECT_EQ(data["trees"][0]["nodes"].size(), 28u);
  EXPECT_NE(html.find("id=\"search\""), std::string::npos);
}

TEST(ShowCli, EpisodeAsHtmlPointsToRunRecord) {
  const auto r = run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --episode --format html");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--record FILE.html"), std::string::npos) << r.err;
}

TEST(ShowCli, DepthLimitsThePictureAndCountsWhatItHides) {
  const auto full = run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --format dot");
  const auto cut = run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --format dot --depth 2");
  ASSERT_EQ(full.exit_code, 0) << full.err;
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  const auto count = [](const std::string& dot, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = 0; (at = dot.find(what, at)) != std::string::npos; ++at) ++n;
    return n;
  };
  EXPECT_EQ(count(full.out, "[label="), 28u);
  EXPECT_EQ(count(cut.out, "[label="), 6u) << cut.out;  // the root and its five fallbacks
  EXPECT_NE(cut.out.find("(+6 nodes)"), std::string::npos) << cut.out;
  const std::string svg = temp("cut.svg");
  const auto drawn =
      run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --format svg --depth 2 -o " + svg);
  ASSERT_EQ(drawn.exit_code, 0) << drawn.err;
  EXPECT_NE(read_all(svg).find("<svg"), std::string::npos);
  EXPECT_EQ(
      run_cli("show domains/tower3.yaml --tree tests/data/tower3.solution.genome --format dot --depth 0").exit_code, 2);
}

}  // namespace
}  // namespace btforge
