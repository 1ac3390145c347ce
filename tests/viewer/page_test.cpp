// The page (btforge/viewer/page.hpp): its data, its size bound, its safety inside <script>, three.js.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "btforge/sim/symbolic_world.hpp"
#include "tests/viewer/viewer_fixture.hpp"
#include "btforge/viewer/page.hpp"

namespace btforge {
namespace {

using testing::tower;

// The JSON between <script type="application/json" id="btforge-data"> and </script>.
nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"btforge-data\">";
  const auto from = html.find(open);
  if (from == std::string::npos) throw std::runtime_error("no data element");
  const auto to = html.find("</script>", from);
  return nlohmann::json::parse(html.substr(from + open.size(), to - from - open.size()));
}

// A synthetic physics recording: `bricks` bricks all moving every tick for `ticks` ticks, the
// gripper too, over a tree of `nodes` nodes (the worst case for the file size).
viewer::Recording moving_recording(std::size_t bricks, std::uint64_t ticks, std::size_t nodes) {
  viewer::Recording r;
  r.domain = "synthetic";
  r.world = "physics";
  r.ticks = ticks;
  r.vocabulary = &tower().grounded.vocabulary;
  std::vector<bt::Tree> leaves;
  const std::string leaf_names[] = {"on(red,target)", "pick(red,table)", "place(green,red)", "pressed(blue)"};
  for (std::size_t i = 0; i + 1 < nodes; ++i) leaves.push_back(tower().tree(leaf_names[i % 4]));
  r.trees.push_back({0, bt::Tree::make_control(bt::NodeKind::Sequence, leaves)});
  viewer::SceneInfo scene;
  scene.brick_size = {0.0318, 0.0318, 0.0192};
  for (std::size_t b = 0; b < bricks; ++b) scene.bricks.push_back("brick" + std::to_string(b));
  scene.spots.push_back({"target", 0.0, 0.0, 0.0});
  r.scene = scene;
  auto frame_at = [bricks](double t) {
    viewer::BodyFrame f;
    for (std::size_t b = 0; b < bricks; ++b) {
      const double a = 0.01 * t + 0.5 * static_cast<double>(b);
      f.bricks.push_back(
          {0.1 * std::cos(a), 0.1 * std::sin(a), 0.0096 + 0.001 * t, std::cos(a / 2), 0.0, 0.0, std::sin(a / 2)});
    }
    f.gripper.position[0] = 0.001 * t;
    f.gripper.position[2] = 0.1;
    f.gripper.yaw = 0.01 * t;
    return f;
  };
  r.initial = frame_at(-1);
  for (std::uint64_t t = 0; t < ticks; ++t) {
    r.frames.push_back(frame_at(static_cast<double>(t)));
    for (std::int32_t n = 0; n < 20; ++n)
      r.changes.push_back(
          {t, 0, static_cast<std::int32_t>((t * 7 + static_cast<std::uint64_t>(n)) % nodes), bt::Status::Running});
    r.true_literals.push_back({static_cast<std::int32_t>(t % 5)});
  }
  r.literal_names = {"a", "b", "c", "d", "e"};
  return r;
}

TEST(Page, AFramePosesOnlyTheBodiesThatMovedRoundedToAHundredthOfAMillimetre) {
  viewer::Recording r = moving_recording(3, 4, 5);
  r.frames[2].bricks[1] = r.frames[1].bricks[1];  // brick 1 still in tick 2
  r.frames[3] = r.frames[2];                      // nothing moves in tick 3
  const nlohmann::json j = viewer::recording_json(r);
  const auto& frames = j["frames"];
  ASSERT_EQ(frames.size(), 3u) << "tick 3 moved nothing and has no frame";
  EXPECT_EQ(frames[2][0], 2);
  ASSERT_EQ(frames[2][1].size(), 2u);
  EXPECT_EQ(frames[2][1][0][0], 0);
  EXPECT_EQ(frames[2][1][1][0], 2);
  const double x = frames[0][1][0][1].get<double>();
  EXPECT_NEAR(x, r.frames[0].bricks[0][0], 0.5e-5);
  EXPECT_NEAR(x * 1e5, std::round(x * 1e5), 1e-6);
}

TEST(Page, TheSceneGivesEveryBrickItsOwnSizeAndTheDefaultToOneWithout) {
  viewer::Recording r = moving_recording(3, 1, 5);
  r.scene->brick_sizes = {{0.0636, 0.0318, 0.0192}, {0.0318, 0.0318, 0.0384}};  // none for brick 2
  const nlohmann::json scene = viewer::recording_json(r)["scene"];
  using Size = std::array<double, 3>;
  EXPECT_EQ(scene["brick_sizes"].get<std::vector<Size>>(),
            (std::vector<Size>{{0.0636, 0.0318, 0.0192}, {0.0318, 0.0318, 0.0384}, {0.0318, 0.0318, 0.0192}}));
}

TEST(Page, APhysicsEpisodeOf200TicksAnd12BricksIsUnder2MB) {
  const viewer::ThreeJsLoad three = viewer::load_three_js();
  if (!three.js) GTEST_SKIP() << three.error;
  const std::string html = viewer::episode_page(moving_recording(12, 200, 1000), &*three.js);
  std::cout << "page of 200 ticks, 12 bricks all moving, 1000 nodes: " << html.size() << " bytes ("
            << three.js->three.size() + three.js->orbit_controls.size() << " of them three.js)\n";
  EXPECT_LT(html.size(), 2'000'000u);
  EXPECT_NE(html.find(three.js->three.substr(0, 200)), std::string::npos) << "three.js is embedded";
  EXPECT_EQ(html.find("<script src"), std::string::npos) << "nothing is loaded from elsewhere";
}

TEST(Page, TheSymbolicPageEmbedsNoThreeJs) {
  sim::SymbolicWorld world(tower().grounded);
  const viewer::Recording rec = testing::record_episode(tower().grounded, testing::tower_tree(), world, "symbolic", 1);
  const std::string html = viewer::episode_page(rec, nullptr);
  EXPECT_EQ(html.find("THREE.WebGLRenderer"), std::string::npos);
  const nlohmann::json data = page_data(html);
  EXPECT_TRUE(data["scene"].is_null());
  EXPECT_EQ(data["ticks"], rec.ticks);
  EXPECT_EQ(data["literals"].size(), tower().grounded.literal_count());
  EXPECT_EQ(data["trees"][0]["nodes"].size(), testing::tower_tree().size());
}

TEST(Page, NoNameCanCloseTheDataScript) {
  viewer::Recording r = moving_recording(1, 2, 3);
  r.reason = "</script><script>alert(1)</script>";
  const std::string html = viewer::episode_page(r, nullptr);
  EXPECT_EQ(html.find("</script><script>alert"), std::string::npos);
  EXPECT_EQ(page_data(html)["reason"], r.reason);
}

TEST(Page, AMissingThreeJsIsAClearError) {
  ::setenv("BTFORGE_THREE_DIR", "/nonexistent/three", 1);
  const viewer::ThreeJsLoad load = viewer::load_three_js();
  ::unsetenv("BTFORGE_THREE_DIR");
  EXPECT_FALSE(load.js);
  EXPECT_NE(load.error.find("/nonexistent/three/three.min.js"), std::string::npos) << load.error;
  EXPECT_NE(load.error.find("libjs-three"), std::string::npos) << load.error;
}

TEST(Page, TheTreePageHoldsTheTreeAndNoEpisode) {
  const bt::Tree tree = testing::tower_tree();
  const std::string html = viewer::tree_page(tree, tower().grounded.vocabulary, "tower3", 3);
  const nlohmann::json data = page_data(html);
  EXPECT_EQ(data["mode"], "tree");
  EXPECT_EQ(data["collapse_depth"], 3);
  ASSERT_EQ(data["trees"][0]["nodes"].size(), tree.size());
  EXPECT_EQ(data["trees"][0]["nodes"][2][1], "on(red,target)");
  EXPECT_EQ(data["trees"][0]["nodes"][0][2], static_cast<int>(tree.size()));
}

}  // namespace
}  // namespace btforge
