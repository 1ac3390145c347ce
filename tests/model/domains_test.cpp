// The shipped domains load and ground without errors or warnings, and each hand-checked
// solution tree (tests/data/<name>.solution.genome) reaches its goal in a STRIPS world.
#include <gtest/gtest.h>

#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

#include "btforge/bt/executor.hpp"
#include "btforge/bt/genome.hpp"
#include "btforge/model/grounding.hpp"
#include "tests/common/param_name.hpp"
#include "tests/model/strips_world.hpp"

namespace btforge::model {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Shipped {
  const char* name;
  std::size_t literals;
  std::size_t actions;
  int min_actions_executed;  // length of the plan the solution tree carries out
};

// Stable test names for ctest: gtest would otherwise print the parameter's bytes (a pointer).
void PrintTo(const Shipped& s, std::ostream* os) { *os << s.name; }

class ShippedDomain : public ::testing::TestWithParam<Shipped> {};

TEST_P(ShippedDomain, LoadsGroundsAndItsSolutionReachesTheGoal) {
  const Shipped s = GetParam();
  const std::string path = std::string(BTFORGE_SOURCE_DIR) + "/domains/" + s.name + ".yaml";
  const LoadResult r = load_domain_file(path);
  ASSERT_TRUE(r.domain.has_value()) << (r.diagnostics.empty() ? "" : r.diagnostics.front().str());
  for (const auto& d : r.diagnostics) ADD_FAILURE() << d.str();
  EXPECT_EQ(r.domain->name, s.name);
  const GroundResult gr = ground(*r.domain);
  ASSERT_TRUE(gr.grounded.has_value());
  for (const auto& d : gr.diagnostics) ADD_FAILURE() << d.str();
  const Grounded& g = *gr.grounded;
  EXPECT_EQ(g.literal_count(), s.literals);
  EXPECT_EQ(g.action_count(), s.actions);
  EXPECT_FALSE(g.goal.empty());

  const std::string genome = read(std::string(BTFORGE_SOURCE_DIR) + "/tests/data/" + s.name + ".solution.genome");
  ASSERT_FALSE(genome.empty());
  const bt::GenomeParse parsed = bt::parse_genome(genome, g.vocabulary);
  ASSERT_TRUE(parsed.ok()) << parsed.errors.front().message;
  testing::StripsWorld world(g);
  EXPECT_FALSE(world.goal_reached());
  bt::Executor exec(parsed.tree);
  bt::Status status = bt::Status::Running;
  int ticks = 0;
  for (; ticks < 500 && status == bt::Status::Running; ++ticks) status = exec.tick(world);
  EXPECT_EQ(status, bt::Status::Success) << "after " << ticks << " ticks";
  EXPECT_TRUE(world.goal_reached());
  EXPECT_EQ(world.completed, s.min_actions_executed);
}

INSTANTIATE_TEST_SUITE_P(Domains, ShippedDomain,
                         ::testing::Values(
                             // tower3: 3x4 on, 5 clear, 3 holding, hand_empty, 3 pressed; pick 3x4, place 3x3 (onto
                             // bricks and the spot), place_on_table 3, press 3x2.
                             Shipped{"tower3", 27, 30, 8},
                             // blocksworld4: 16 on + 4x3 + hand_empty; 4 + 4 + 12 + 12.
                             Shipped{"blocksworld4", 29, 32, 6},
                             // door: open_door and close_door 2 each, move 2, grab 2, drop 2.
                             Shipped{"door", 12, 10, 5}),
                         btforge::testing::ParamName());

}  // namespace
}  // namespace btforge::model
