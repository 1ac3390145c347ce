// A random action failure comes before the action's effect in both worlds (docs/ARCHITECTURE.md
// "The action contract", C5: a run that fails has no effects): pick, place and press, run many
// times with every start failing, from several seeds, never leave an add effect made or a delete
// effect done. In physics the failure time is drawn within the skill, so this covers every
// moment of it up to the grasp, the release and the merge (Skill::fails_before_effect).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "btforge/sim/symbolic_world.hpp"
#include "tests/physics/physics_fixture.hpp"

namespace btforge::testing {
namespace {

using bt::Status;

// The actions that lead to `attempted` (each run once, without failures), and `attempted` itself.
struct SkillCase {
  const char* name;
  std::vector<std::string> before;
  std::string attempted;
};

const std::vector<SkillCase>& skill_cases() {
  static const std::vector<SkillCase> cases = {
      {"pick", {}, "pick(red,table)"},
      {"place", {"pick(red,table)"}, "place(red,target)"},
      {"press", {"pick(red,table)", "place(red,target)", "pick(green,table)", "place(green,red)"}, "press(green,red)"},
  };
  return cases;
}

model::Disturbances failing(double p) {
  model::Disturbances d;
  d.action_failure_probability = p;
  return d;
}

// The effects of `action` that a failed run would have made: each add literal that did not hold
// and now does, each delete literal that held and now does not.
template <class World>
std::vector<std::string> made_effects(const PhysicsDomain& d, World& w, model::ActionId action,
                                      const std::vector<bool>& add_before, const std::vector<bool>& del_before) {
  std::vector<std::string> made;
  const model::GroundAction& a = d.grounded.action(action);
  for (std::size_t i = 0; i < a.add.size(); ++i)
    if (!add_before[i] && w.evaluate(a.add[i])) made.push_back("+" + d.grounded.literal_name(a.add[i]));
  for (std::size_t i = 0; i < a.del.size(); ++i)
    if (del_before[i] && !w.evaluate(a.del[i])) made.push_back("-" + d.grounded.literal_name(a.del[i]));
  return made;
}

template <class World>
std::pair<std::vector<bool>, std::vector<bool>> effects_now(const PhysicsDomain& d, World& w, model::ActionId action) {
  const model::GroundAction& a = d.grounded.action(action);
  std::vector<bool> add, del;
  for (model::LiteralId l : a.add) add.push_back(w.evaluate(l));
  for (model::LiteralId l : a.del) del.push_back(w.evaluate(l));
  return {add, del};
}

// Starts `action` and resumes it until it ends.
Status run_symbolic(sim::SymbolicWorld& w, model::ActionId action) {
  Status s = w.start(action);
  while (s == Status::Running) {
    w.advance();
    s = w.resume(action);
  }
  return s;
}

constexpr int kSeeds = 6;
constexpr int kAttemptsPerSeed = 8;

class RandomFailureBeforeEffects : public Tower3PhysicsTest {};

TEST_F(RandomFailureBeforeEffects, InPhysicsAFailedRunOfEverySkillHasNoEffects) {
  auto w = tower->world();
  for (const SkillCase& c : skill_cases()) {
    const model::ActionId attempted = tower->action(c.attempted);
    int failures = 0;
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      w->set_disturbances(failing(0.0));
      w->reset(seed);
      for (const std::string& a : c.before) ASSERT_EQ(run_action(*w, tower->action(a)), Status::Success) << a;
      w->set_disturbances(failing(1.0));
      for (int k = 0; k < kAttemptsPerSeed; ++k) {
        const auto [add, del] = effects_now(*tower, *w, attempted);
        ASSERT_EQ(run_action(*w, attempted), Status::Failure) << c.name << " seed " << seed << " attempt " << k;
        ASSERT_NE(w->last_failure().find("random action failure"), std::string::npos) << w->last_failure();
        ++failures;
        const std::vector<std::string> made = made_effects(*tower, *w, attempted, add, del);
        if (made.empty()) continue;
        ADD_FAILURE() << c.attempted << " failed at random with its effects made (" << made.front() << "), seed "
                      << seed << " attempt " << k << " at t = " << w->time() << " s";
        break;  // the state has moved on: the next attempt would be refused
      }
    }
    EXPECT_EQ(failures, kSeeds * kAttemptsPerSeed) << c.name;
  }
}

TEST_F(RandomFailureBeforeEffects, SymbolicallyAFailedRunOfEverySkillHasNoEffects) {
  sim::SymbolicWorld w(tower->grounded);
  for (const SkillCase& c : skill_cases()) {
    const model::ActionId attempted = tower->action(c.attempted);
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      w.set_action_failure_probability(0.0);
      w.reset(seed);
      for (const std::string& a : c.before) ASSERT_EQ(run_symbolic(w, tower->action(a)), Status::Success) << a;
      w.set_action_failure_probability(1.0);
      for (int k = 0; k < kAttemptsPerSeed; ++k) {
        const auto [add, del] = effects_now(*tower, w, attempted);
        ASSERT_EQ(run_symbolic(w, attempted), Status::Failure) << c.name;
        EXPECT_TRUE(made_effects(*tower, w, attempted, add, del).empty()) << c.name << " seed " << seed;
      }
    }
  }
}

}  // namespace
}  // namespace btforge::testing
