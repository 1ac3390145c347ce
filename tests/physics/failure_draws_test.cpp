// One seed, one sequence of random action failures in both worlds (sim::action_failure_draw in
// btforge/sim/seed.hpp): the tower tree, ticked under random failures only, starts the same
// actions, in the same order, and sees the same of them fail, symbolically and in physics, so
// `show --episode --seed S --world physics` replays the episode `run` listed symbolically.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "btforge/sim/symbolic_world.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using bt::Status;

// Passes every call through and notes each action run's start and end: "start A", "A ok",
// "A failed" (a halted run ends in neither).
class Noting : public sim::EpisodeWorld {
 public:
  Noting(sim::EpisodeWorld& inner, const model::Grounded& g) : inner_(inner), g_(g) {}
  std::vector<std::string> notes;

  void reset(std::uint64_t seed) override {
    notes.clear();
    inner_.reset(seed);
  }
  std::string fault() const override { return inner_.fault(); }
  std::string dead_end() const override { return inner_.dead_end(); }
  void report(sim::EpisodeResult& r) const override { inner_.report(r); }
  bool at_rest() const override { return inner_.at_rest(); }
  bool quiescent() const override { return inner_.quiescent(); }
  std::uint64_t skip_quiet_ticks(std::uint64_t most) override { return inner_.skip_quiet_ticks(most); }
  bool evaluate(bt::LeafId c) override { return inner_.evaluate(c); }
  Status start(bt::LeafId a) override { return note(a, inner_.start(a), true); }
  Status resume(bt::LeafId a) override { return note(a, inner_.resume(a), false); }
  void halt(bt::LeafId a) override { inner_.halt(a); }
  void advance() override { inner_.advance(); }

 private:
  Status note(bt::LeafId a, Status s, bool starting) {
    const std::string& name = g_.action(a).name;
    if (starting && s == Status::Running) notes.push_back("start " + name);
    if (s == Status::Success) notes.push_back(name + " ok");
    if (s == Status::Failure && !starting) notes.push_back(name + " failed");
    return s;
  }
  sim::EpisodeWorld& inner_;
  const model::Grounded& g_;
};

struct FailureDrawsTest : Tower3PhysicsTest {};

TEST_F(FailureDrawsTest, BothWorldsFailTheSameStartsOfTheSameSeed) {
  model::Disturbances d;
  d.action_failure_probability = 0.25;
  auto physics = tower->world();
  physics->set_disturbances(d);
  sim::SymbolicWorld symbolic(tower->grounded);
  symbolic.set_action_failure_probability(d.action_failure_probability);
  const bt::Tree tree = tower->tree(tower_genome());
  int failed_runs = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    sim::EpisodeOptions options;
    options.seed = seed;
    options.max_ticks = 3000;
    Noting s(symbolic, tower->grounded), p(*physics, tower->grounded);
    const sim::EpisodeResult rs = sim::run_episode(tree, s, options, tower->domain.cost);
    const sim::EpisodeResult rp = sim::run_episode(tree, p, options, tower->domain.cost);
    EXPECT_EQ(rs.outcome, sim::Outcome::Success) << "seed " << seed << ": " << rs.reason;
    EXPECT_EQ(rp.outcome, rs.outcome) << "seed " << seed << ": " << rp.reason;
    EXPECT_EQ(rp.executed_actions, rs.executed_actions) << "seed " << seed;
    EXPECT_EQ(p.notes, s.notes) << "seed " << seed;
    for (const std::string& n : s.notes) failed_runs += n.find(" failed") != std::string::npos;
  }
  // The seeds fail some runs: the sequences compared are not those of undisturbed episodes.
  EXPECT_GE(failed_runs, 3);
}

}  // namespace
}  // namespace btforge::testing
