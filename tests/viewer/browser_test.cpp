// The episode page in a real browser: headless Chromium opens the file at a tick (#tick=K&check),
// the page writes what it shows into <pre id="btforge-check"> (btforge/viewer/page/viewer.js), and
// --dump-dom hands the DOM back. Checked against btforge's own executor and world, run again
// without the recorder: node statuses at that tick, the bricks' drawn poses and sizes, no console errors
// or warnings, and (physics) that WebGL drew each brick in its colour. A screenshot of the drop
// episode is written for people to look at. Skipped, saying so, only when Chromium is missing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "btforge/io/atomic_file.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "tests/viewer/viewer_fixture.hpp"
#include "btforge/viewer/page.hpp"
#ifdef BTFORGE_HAS_PHYSICS
#include "btforge/sim/physics/physics_world.hpp"
#endif

namespace btforge {
namespace {

using testing::tower;

// The flags verified on this kind of machine (no GPU: WebGL through SwiftShader).
const char* const kChromiumFlags =
    "--headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --disable-background-networking "
    "--disable-extensions --disable-sync --no-first-run --mute-audio --window-size=1280,800";

std::string chromium() {
  if (const char* env = std::getenv("BTFORGE_CHROMIUM"); env != nullptr && *env != '\0') return env;
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (::access(path, X_OK) == 0) return path;
  return "";
}

std::string slurp_or_empty(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Browser : public ::testing::Test {
 protected:
  void SetUp() override {
    browser_ = chromium();
    if (browser_.empty())
      GTEST_SKIP() << "Chromium is not installed (Debian: apt-get install chromium, or make deps); the browser "
                      "tests of the episode viewer are skipped";
    dir_ = ::testing::TempDir() + "btforge_viewer_" + std::to_string(::getpid());
    std::system(("mkdir -p " + dir_).c_str());
  }

  std::string write_page(const std::string& name, const std::string& html) {
    const std::string path = dir_ + "/" + name;
    EXPECT_EQ(io::write_file_atomically(path, html), "");
    return path;
  }

  // Chromium on `path#fragment`; returns its exit status, output in out/err.
  int run_browser(const std::string& mode, const std::string& path, const std::string& fragment, std::string& out,
                  std::string& err) {
    const std::string base = dir_ + "/chromium_" + std::to_string(runs_++);
    const std::string profile = base + "_profile";
    const std::string command = "timeout 180 " + browser_ + " " + kChromiumFlags + " --user-data-dir=" + profile + " " +
                                mode + " 'file://" + path + "#" + fragment + "' >" + base + ".out 2>" + base +
                                ".err </dev/null";
    const int status = std::system(command.c_str());
    out = slurp_or_empty(base + ".out");
    err = slurp_or_empty(base + ".err");
    std::system(("rm -rf " + profile).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  }

  // The page's self-check at tick `tick`.
  nlohmann::json check(const std::string& path, std::uint64_t tick, const std::string& more = "") {
    std::string out, err;
    const int rc = run_browser("--virtual-time-budget=4000 --dump-dom", path,
                               "tick=" + std::to_string(tick) + "&check" + more, out, err);
    EXPECT_EQ(rc, 0) << err;
    const std::string open = "<pre id=\"btforge-check\">";
    // The last one: the page's script mentions the element in a comment, before it.
    const auto from = out.rfind(open);
    if (from == std::string::npos) {
      ADD_FAILURE() << "the page wrote no self-check; chromium said:\n" << err.substr(0, 4000);
      return nlohmann::json::object();
    }
    std::string text = out.substr(from + open.size(), out.find("</pre>", from) - from - open.size());
    // Undo the DOM serialiser's escapes (&amp; last).
    for (const auto& [entity, c] :
         {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}})
      for (std::size_t at = 0; (at = text.find(entity, at)) != std::string::npos; at += c.size())
        text.replace(at, entity.size(), c);
    nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_TRUE(j["errors"].empty()) << "console errors or warnings: " << j["errors"].dump();
    // Chromium logs what reached the console as "CONSOLE(line)"; the page logs nothing itself.
    EXPECT_EQ(err.find("CONSOLE"), std::string::npos) << err.substr(0, 4000);
    return j;
  }

  std::string browser_, dir_;
  int runs_ = 0;
};

std::vector<std::string> status_names(const std::vector<bt::Status>& status) {
  std::vector<std::string> out;
  for (bt::Status s : status) out.emplace_back(bt::to_string(s));
  return out;
}

TEST_F(Browser, SymbolicPageJumpsToAnEventAndShowsTheExecutorsStatusesTheLiteralsAndANodesTicks) {
  const bt::Tree tree = testing::tower_tree();
  // A seed whose episode is long enough to step into the middle of.
  viewer::Recording rec;
  std::uint64_t seed = 1;
  for (; seed < 60; ++seed) {
    sim::SymbolicWorld world(tower().grounded);
    world.set_action_failure_probability(0.05);
    rec = testing::record_episode(tower().grounded, tree, world, "symbolic", seed);
    if (rec.ticks >= 6) break;
  }
  ASSERT_GE(rec.ticks, 6u);
  // The page is opened at tick 0 and the timeline row nearest the middle is clicked.
  ASSERT_FALSE(rec.events.empty());
  std::size_t event = 0;
  for (std::size_t e = 0; e < rec.events.size(); ++e)
    if (std::llabs(static_cast<long long>(rec.events[e].tick) - static_cast<long long>(rec.ticks / 2)) <
        std::llabs(static_cast<long long>(rec.events[event].tick) - static_cast<long long>(rec.ticks / 2)))
      event = e;
  const std::uint64_t tick = rec.events[event].tick;
  // Then an action that ran is clicked: the details name it and its running ticks.
  std::int32_t node = -1;
  for (const auto& c : rec.changes)
    if (c.to == bt::Status::Running && tree.node(c.node).kind == bt::NodeKind::Action) node = c.node;
  ASSERT_GE(node, 0);
  std::vector<std::uint64_t> running;
  for (std::uint64_t t = 0; t < rec.ticks; ++t)
    if (rec.statuses_at(t)[bt::to_index(node)] == bt::Status::Running) running.push_back(t);
  std::string ranges;
  for (std::size_t i = 0; i < running.size();) {
    std::size_t j = i;
    while (j + 1 < running.size() && running[j + 1] == running[j] + 1) ++j;
    ranges += (ranges.empty() ? "" : ", ") + std::to_string(running[i]) +
              (i == j ? "" : "\u2013" + std::to_string(running[j]));
    i = j + 1;
  }

  sim::SymbolicWorld again(tower().grounded);
  again.set_action_failure_probability(0.05);
  std::vector<std::string> literals_then;
  const auto ref = testing::reference_episode(tree, again, seed, tick + 1, [&](std::uint64_t t) {
    if (t != tick) return;
    for (std::size_t l = 0; l < tower().grounded.literal_count(); ++l)
      if (again.holds(static_cast<model::LiteralId>(l))) literals_then.push_back(tower().grounded.literal_names[l]);
  });

  const std::string path = write_page("symbolic.html", viewer::episode_page(rec, nullptr));
  const nlohmann::json shown = check(path, 0, "&event=" + std::to_string(event) + "&select=" + std::to_string(node));
  ASSERT_TRUE(shown.contains("statuses"));
  EXPECT_EQ(shown["tick"], tick) << "the timeline row jumps to its tick";
  const std::string details = shown["details"];
  EXPECT_NE(details.find(tower().grounded.vocabulary.name(tree.node(node))), std::string::npos) << details;
  EXPECT_NE(details.find("running in ticks: " + ranges), std::string::npos) << details;
  EXPECT_EQ(shown["statuses"].get<std::vector<std::string>>(), status_names(ref[tick].status));
  EXPECT_EQ(shown["literals_true"].get<std::vector<std::string>>(), literals_then);
  EXPECT_EQ(shown["events"], rec.events.size());
  EXPECT_FALSE(shown.contains("bricks")) << "the symbolic page has no 3D view";
}

TEST_F(Browser, StaticTreePageCollapsesBelowItsDepthAndSearchOpensEveryMatch) {
  const bt::Tree tree = testing::tower_tree();
  const std::string path = write_page("tree.html", viewer::tree_page(tree, tower().grounded.vocabulary, "tower3", 2));
  const nlohmann::json shown = check(path, 0, "&search=pick(");
  ASSERT_TRUE(shown.contains("nodes"));
  EXPECT_EQ(shown["nodes"], tree.size());
  // Expected: two levels shown, so every control node from level 2 on (depth 1, the root at 0)
  // collapsed, except the ancestors of a match.
  bt::IdVector<int, std::int32_t> depth(tree.size(), 0);
  bt::IdVector<bool, std::int32_t> opened(tree.size(), false);
  std::size_t picks = 0;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(tree.size()); ++i) {
    for (std::int32_t c : tree.children(i)) depth[c] = depth[i] + 1;
    const bt::Node& n = tree.node(i);
    if (n.kind != bt::NodeKind::Action || tower().grounded.vocabulary.name(n).rfind("pick(", 0) != 0) continue;
    ++picks;
    for (std::int32_t p = tree.parent(i); p >= 0; p = tree.parent(p)) opened[p] = true;
  }
  std::size_t collapsed = 0;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(tree.size()); ++i)
    collapsed += bt::is_control(tree.node(i).kind) && depth[i] >= 1 && !opened[i];
  ASSERT_GT(picks, 0u);
  EXPECT_EQ(shown["matches"], picks);
  EXPECT_EQ(shown["hidden_matches"], 0) << "search opens the subtrees its matches are in";
  EXPECT_EQ(shown["collapsed"], collapsed);
  EXPECT_GT(collapsed, 0u) << "the test would not see the default collapse";
}

#ifdef BTFORGE_HAS_PHYSICS
std::unique_ptr<sim::physics::PhysicsWorld> dropping_world(double drop) {
  auto created = sim::physics::PhysicsWorld::create(tower().grounded);
  if (!created.world) throw std::runtime_error(created.diagnostics.front().str());
  model::Disturbances d = tower().domain.disturbances;
  d.drop_probability = drop;
  created.world->set_disturbances(d);
  return std::move(created.world);
}

int dominant_channel(const nlohmann::json& rgb) {
  int best = 0;
  for (int c = 1; c < 3; ++c)
    if (rgb[c].get<int>() > rgb[best].get<int>()) best = c;
  return best;
}

TEST_F(Browser, PhysicsDropEpisodeDrawsTheRecordedPosesAndTheExecutorsStatuses) {
  const viewer::ThreeJsLoad three = viewer::load_three_js();
  ASSERT_TRUE(three.js) << three.error;
  const bt::Tree tree = testing::tower_tree();
  // The first seed whose episode has a drop.
  viewer::Recording rec;
  std::uint64_t seed = 1, drop_tick = 0;
  bool dropped = false;
  for (; seed <= 12 && !dropped; ++seed) {
    auto world = dropping_world(0.5);
    rec = testing::record_episode(tower().grounded, tree, *world, "physics", seed);
    for (const auto& e : rec.events)
      if (e.kind == viewer::Event::Kind::Drop && !dropped) dropped = true, drop_tick = e.tick;
  }
  --seed;
  ASSERT_TRUE(dropped) << "no drop in 12 episodes at drop probability 0.5";
  ASSERT_EQ(rec.frames.size(), rec.ticks);
  const std::uint64_t tick = std::min(drop_tick + 3, rec.ticks - 1);

  auto again = dropping_world(0.5);
  std::vector<sim::BodyPose> poses_then;
  const auto ref = testing::reference_episode(tree, *again, seed, rec.ticks, [&](std::uint64_t t) {
    if (t == tick) poses_then = again->brick_poses();
  });
  std::vector<std::uint64_t> paused;
  for (std::uint64_t t = 0; t < rec.ticks; ++t)
    if (ref[t].paused) paused.push_back(t);
  EXPECT_EQ(rec.paused, paused) << "the recorder tells the ticks the tree waited for the world to settle";
  EXPECT_FALSE(paused.empty()) << "a drop makes the tree wait";

  const std::string path = write_page("drop.html", viewer::episode_page(rec, &*three.js));
  const nlohmann::json shown = check(path, tick);
  ASSERT_TRUE(shown.contains("bricks")) << shown.dump();
  EXPECT_EQ(shown["statuses"].get<std::vector<std::string>>(), status_names(ref[tick].status));
  EXPECT_TRUE(shown["webgl"].get<bool>());
  EXPECT_EQ(shown["paused_note"].get<std::string>().empty(), !ref[tick].paused);
  ASSERT_EQ(shown["bricks"].size(), poses_then.size());
  int in_colour = 0;
  for (std::size_t b = 0; b < poses_then.size(); ++b) {
    const auto& drawn = shown["bricks"][b];
    SCOPED_TRACE(poses_then[b].name);
    EXPECT_EQ(drawn["name"], poses_then[b].name);
    // Recorded to 0.01 mm; three.js holds world matrices in float32.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(drawn["position"][k].get<double>(), poses_then[b].position[k], 2e-5);
    double dot = 0.0;
    for (int k = 0; k < 4; ++k) dot += drawn["quaternion"][k].get<double>() * poses_then[b].orientation[k];
    EXPECT_NEAR(std::abs(dot), 1.0, 1e-4);
    in_colour +=
        drawn["on_canvas"].get<bool>() && dominant_channel(drawn["pixel"]) == dominant_channel(drawn["colour"]);
  }
  // The gripper may hide one brick's centre; the others are seen in their colours.
  EXPECT_GE(in_colour, static_cast<int>(poses_then.size()) - 1) << shown["bricks"].dump();

  // A picture for people, at the tick checked.
  const std::string png = std::string(BTFORGE_TEST_OUTPUT_DIR) + "/viewer_drop_episode.png";
  std::remove(png.c_str());
  std::string out, err;
  EXPECT_EQ(
      run_browser("--virtual-time-budget=4000 --screenshot=" + png, path, "tick=" + std::to_string(tick), out, err), 0)
      << err;
  const std::string bytes = slurp_or_empty(png);
  ASSERT_GT(bytes.size(), 20'000u) << "no screenshot at " << png;
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  std::cout << "screenshot of the drop episode (seed " << seed << ", tick " << tick << "): " << png << '\n';
}

// Bricks of four sizes, some stacked, and names that contain a colour without naming one.
const testing::LoadedTestDomain& mixed_sizes() {
  static const testing::LoadedTestDomain d("tests/viewer/data/mixed_sizes.yaml");
  return d;
}

class MixedSizes : public Browser {
 protected:
  // The page of a one-tick episode of the scene (its tree only looks), opened at tick 0.
  nlohmann::json shown_at_start() {
    const viewer::ThreeJsLoad three = viewer::load_three_js();
    EXPECT_TRUE(three.js) << three.error;
    if (!three.js) return nlohmann::json::object();
    auto created = sim::physics::PhysicsWorld::create(mixed_sizes().grounded);
    if (!created.world) throw std::runtime_error(created.diagnostics.front().str());
    config_ = created.world->config();
    const viewer::Recording rec =
        testing::record_episode(mixed_sizes().grounded, mixed_sizes().tree("hand_empty"), *created.world, "physics", 1);
    EXPECT_GE(rec.ticks, 1u);
    return check(write_page("mixed_sizes.html", viewer::episode_page(rec, &*three.js)), 0);
  }
  sim::physics::SceneConfig config_;
};

TEST_F(MixedSizes, EachBrickIsDrawnAtItsOwnSizeWithItsStudsAndAStackedBrickRestsOnTheOneBelow) {
  const nlohmann::json shown = shown_at_start();
  ASSERT_TRUE(shown.contains("bricks")) << shown.dump();
  ASSERT_EQ(shown["bricks"].size(), config_.bricks.size());
  // Duplo studs: 2x4, double-height 2x2, 1x2, 1x1, 2x2, 2x2.
  const std::map<std::string, int> studs = {{"base_blue", 8}, {"tall", 4}, {"shredder", 2},
                                            {"predator", 1},  {"red2", 4}, {"greenhouse", 4}};
  int stacked = 0;
  for (std::size_t b = 0; b < config_.bricks.size(); ++b) {
    const auto& brick = config_.bricks[b];
    const auto& drawn = shown["bricks"][b];
    SCOPED_TRACE(brick.name);
    ASSERT_EQ(drawn["name"], brick.name);
    // Millimetres in float32.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(drawn["box"][k].get<double>(), brick.size[k], 1e-6) << "axis " << k;
    EXPECT_EQ(drawn["studs"], studs.at(brick.name));
    // The physics contact sinks a brick by micrometres; a brick drawn at the default height
    // would be millimetres off.
    const double bottom = drawn["z_range"][0].get<double>();
    if (const sim::physics::BrickIndex below = brick.start_brick; below >= 0) {
      ++stacked;
      EXPECT_NEAR(bottom, shown["bricks"][bt::to_index(below)]["z_range"][1].get<double>(), 3e-4)
          << "rests on " << config_.brick(below).name;
    } else {
      EXPECT_NEAR(bottom, config_.table_height, 3e-4) << "rests on the table";
    }
  }
  EXPECT_EQ(stacked, 2);
}

TEST_F(MixedSizes, ABrickIsDrawnInAColourItsNameHasAsAWordNotInsideAnotherWord) {
  const nlohmann::json shown = shown_at_start();
  ASSERT_TRUE(shown.contains("bricks")) << shown.dump();
  std::map<std::string, std::vector<int>> colour;
  for (const auto& b : shown["bricks"]) colour[b["name"].get<std::string>()] = b["colour"].get<std::vector<int>>();
  const std::vector<int> red = {0xd0, 0x31, 0x2d}, green = {0x2e, 0x9e, 0x44}, blue = {0x1f, 0x5f, 0xbf};
  EXPECT_EQ(colour["red2"], red);
  EXPECT_EQ(colour["base_blue"], blue);
  EXPECT_NE(colour["shredder"], red);
  EXPECT_NE(colour["predator"], red);
  EXPECT_NE(colour["greenhouse"], green);
}

// A brick whose name names no colour gets one no other brick has: drawn by its index, `shredder`
// (the third brick) was blue like `base_blue`, two bricks nothing told apart.
TEST_F(MixedSizes, EveryBrickIsDrawnInAColourOfItsOwn) {
  const nlohmann::json shown = shown_at_start();
  ASSERT_TRUE(shown.contains("bricks")) << shown.dump();
  std::map<std::vector<int>, std::string> owner;
  for (const auto& b : shown["bricks"]) {
    const auto name = b["name"].get<std::string>();
    const auto [at, fresh] = owner.emplace(b["colour"].get<std::vector<int>>(), name);
    EXPECT_TRUE(fresh) << name << " is drawn in the colour of " << at->second;
  }
  EXPECT_EQ(owner.size(), 6u);
}
#endif

}  // namespace
}  // namespace btforge
