// The physics: section's poses ([x, y, yaw_deg]: a brick's start and home, a spot's at), read by
// one function of btforge/sim/scene_config.cpp: each bad pose is refused at the pose's own line
// and column with its path in the message, and a far one warned about by what it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "btforge/model/domain.hpp"
#include "btforge/sim/scene_config.hpp"
#include "tests/common/domain_fixture.hpp"

namespace btforge::testing {
namespace {

struct Edited {
  std::string text;
  int line = 0, column = 0;  // 1-based, of the replacement's first character
};

// The shipped domain `file` with the first `from` replaced by `to`, and where `to` begins.
Edited edit(const std::string& file, const std::string& from, const std::string& to) {
  Edited e{slurp(source_path(file))};
  const std::size_t at = e.text.find(from);
  if (at == std::string::npos) throw std::runtime_error("no " + from + " in " + file);
  e.text.replace(at, from.size(), to);
  const std::size_t line_start = e.text.rfind('\n', at);
  e.line = 1 + static_cast<int>(std::count(e.text.begin(), e.text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  e.column = static_cast<int>(at - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
  return e;
}

// Every diagnostic of the section, one a line.
std::string diagnostics_of(const Edited& e, const std::string& name, bool& parsed) {
  const model::LoadResult loaded = model::load_domain_text(e.text, name);
  if (!loaded.domain) throw std::runtime_error(loaded.diagnostics.front().str());
  const sim::physics::SceneConfigResult scene = sim::physics::parse_scene_config(*loaded.domain);
  parsed = scene.config.has_value();
  std::string out;
  for (const auto& d : scene.diagnostics) out += d.str() + "\n";
  return out;
}

std::string at(const std::string& name, const Edited& e, int column_offset = 0) {
  return name + ":" + std::to_string(e.line) + ":" + std::to_string(e.column + column_offset) + ": ";
}

TEST(ScenePose, AStartOfTwoNumbersIsRefusedAtItsList) {
  const Edited e = edit("domains/tower3.yaml", "[0.10, 0.0, 0]", "[0.10, 0.0]");
  bool parsed = true;
  const std::string d = diagnostics_of(e, "t.yaml", parsed);
  EXPECT_FALSE(parsed);
  EXPECT_NE(d.find(at("t.yaml", e) + "error: physics.bricks.green.start must be a list of 3 numbers"),
            std::string::npos)
      << d;
}

TEST(ScenePose, AStartsWordIsRefusedAtTheWord) {
  const Edited e = edit("domains/tower3.yaml", "[0.10, 0.0, 0]", "[0.10, east, 0]");
  bool parsed = true;
  const std::string d = diagnostics_of(e, "t.yaml", parsed);
  EXPECT_FALSE(parsed);
  // The element's own column: "[0.10, " is 7 characters before it.
  EXPECT_NE(d.find(at("t.yaml", e, 7) + "error: physics.bricks.green.start must be a number"), std::string::npos) << d;
}

TEST(ScenePose, AHomeOfFourNumbersIsRefusedAtItsList) {
  const Edited e = edit("domains/reverse4.yaml", "[-0.02, -0.08, 0]", "[-0.02, -0.08, 0, 1]");
  bool parsed = true;
  const std::string d = diagnostics_of(e, "r.yaml", parsed);
  EXPECT_FALSE(parsed);
  EXPECT_NE(d.find(at("r.yaml", e) + "error: physics.bricks.green.home must be a list of 3 numbers"), std::string::npos)
      << d;
}

TEST(ScenePose, ASpotsAtThatIsNoListIsRefusedWhereItIs) {
  const Edited e = edit("domains/tower3.yaml", "at: [0.0, 0.0, 0]", "at: middle");
  bool parsed = true;
  const std::string d = diagnostics_of(e, "t.yaml", parsed);
  EXPECT_FALSE(parsed);
  EXPECT_NE(d.find(at("t.yaml", e, 4) + "error: physics.places.target.at must be a list of 3 numbers"),
            std::string::npos)
      << d;
}

TEST(ScenePose, AFarPoseIsWarnedAboutByWhatItIs) {
  // Each kind of pose in turn, 50 m out (millimetres written as metres): the scene still reads.
  struct Case {
    const char* file;
    std::string from, to, label;
  };
  for (const Case& c : {Case{"domains/tower3.yaml", "[0.10, 0.0, 0]", "[50, 0.0, 0]", "the start of brick 'green'"},
                        Case{"domains/reverse4.yaml", "[-0.02, -0.08, 0]", "[-50, 0, 0]", "the home of brick 'green'"},
                        Case{"domains/tower3.yaml", "at: [0.0, 0.0, 0]", "at: [0.0, 50, 0]", "place 'target'"}}) {
    const Edited e = edit(c.file, c.from, c.to);
    bool parsed = false;
    const std::string d = diagnostics_of(e, "f.yaml", parsed);
    EXPECT_TRUE(parsed) << d;
    const int column = c.to.rfind("at: ", 0) == 0 ? 4 : 0;
    EXPECT_NE(d.find(at("f.yaml", e, column) + "warning: " + c.label +
                     " is 50 m from the gripper's home above (0, 0), more than 2 m"),
              std::string::npos)
        << d;
  }
}

TEST(ScenePose, ThePosesAreMetresAndDegrees) {
  const Edited e = edit("domains/reverse4.yaml", "[-0.02, -0.08, 0]", "[-0.02, -0.07, 45]");
  const model::LoadResult loaded = model::load_domain_text(e.text, "r.yaml");
  ASSERT_TRUE(loaded.domain);
  const sim::physics::SceneConfigResult scene = sim::physics::parse_scene_config(*loaded.domain);
  ASSERT_TRUE(scene.config);
  const sim::physics::BrickConfig& green = scene.config->bricks[1];
  ASSERT_EQ(green.name, "green");
  EXPECT_DOUBLE_EQ(green.x, -0.02);
  EXPECT_DOUBLE_EQ(green.y, -0.07);
  EXPECT_NEAR(green.yaw, 3.14159265358979323846 / 4, 1e-12);
}

}  // namespace
}  // namespace btforge::testing
