// The crawl guard's limits are counted work: scene files written for the CPU-time guard still
// load, with a warning that names the key that replaced each old one.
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

}  // namespace
}  // namespace btforge::testing
