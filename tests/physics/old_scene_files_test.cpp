// Scene files in older forms lead to the current one: the crawl guard's CPU-time keys load with
// a warning naming the counted-work key that replaced each, and a stack written as coordinates
// (every brick flat at the same place) gets one error per brick that shows start: {on: NAME}.
#include <gtest/gtest.h>

#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

TEST(CountedWorkLimits, OldCpuTimeKeysLoadWithAWarningNamingTheirReplacement) {
  std::string text = slurp(source_path("domains/tower3.yaml"));
  const std::string::size_type at = text.find("\nphysics:\n");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 10, "  integrator: {max_cpu_seconds: 4, max_tick_cpu_seconds: 1}\n");
  auto loaded = model::load_domain_text(text, "t.yaml");
  ASSERT_TRUE(loaded.domain) << loaded.diagnostics.front().str();
  const auto r = sim::physics::parse_scene_config(*loaded.domain);
  ASSERT_TRUE(r.config);
  std::string warnings;
  for (const auto& d : r.diagnostics)
    if (d.severity == model::Severity::Warning) warnings += d.str() + "\n";
  EXPECT_NE(warnings.find("physics.integrator.max_cpu_seconds is no longer used"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("physics.integrator.max_second_realizations"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("physics.integrator.max_tick_realizations"), std::string::npos) << warnings;
  EXPECT_EQ(r.config->integrator.max_tick_realizations, sim::physics::IntegratorConfig{}.max_tick_realizations);
}

std::vector<std::string> errors_of(const std::string& text) {
  auto loaded = model::load_domain_text(text, "t.yaml");
  if (!loaded.domain) throw std::runtime_error(loaded.diagnostics.front().str());
  std::vector<std::string> errors;
  for (const auto& d : sim::physics::parse_scene_config(*loaded.domain).diagnostics)
    if (d.severity == model::Severity::Error) errors.push_back(d.str());
  return errors;
}

TEST(OldSceneFiles, AStackWrittenAsCoordinatesGetsOneErrorPerBrickShowingStartOn) {
  std::string text = slurp(source_path("domains/reverse4.yaml"));
  const auto swap = [&](const std::string& from, const std::string& to) {
    const std::string::size_type at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  swap("red:    {start: {on: spot_a}, home: [-0.06, -0.08, 0]}", "red:    {start: [-0.06, 0.0, 0]}");
  swap("green:  {start: {on: red},    home: [-0.02, -0.08, 0]}", "green:  {start: [-0.06, 0.0, 0]}");
  swap("blue:   {start: {on: green},  home: [0.02, -0.08, 0]}", "blue:   {start: [-0.06, 0.0, 0]}");
  swap("yellow: {start: {on: blue},   home: [0.06, -0.08, 0]}", "yellow: {start: [-0.06, 0.0, 0]}");
  std::string all;
  std::size_t overlaps = 0;
  for (const auto& e : errors_of(text)) {
    all += e + "\n";
    overlaps += e.find("overlap at the start") != std::string::npos;
  }
  EXPECT_EQ(overlaps, 3u) << all;  // not one per pair (six)
  EXPECT_NE(all.find("bricks 'red' and 'green' overlap at the start"), std::string::npos) << all;
  EXPECT_NE(all.find("to stand 'green' on 'red', write green: {start: {on: red}, home: [x, y, yaw_deg]}"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("to stand 'yellow' on 'blue', write yellow: {start: {on: blue}"), std::string::npos) << all;
}

}  // namespace
}  // namespace btforge::testing
