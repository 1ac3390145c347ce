// Invariants synthesised from domains with conditional effects (docs/ARCHITECTURE.md, "ADL"):
// every group the analysis reports ("at most one of these literals") must hold in init and in
// every state random walks reach. A conditional add the synthesis ignores, or a compiled
// variant adding two atoms of one group, makes a group false and the planner "prove" a
// solvable task unsolvable.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "btforge/model/grounding.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/state.hpp"
#include "btforge/planner/analysis/mutex.hpp"

namespace btforge::planner {
namespace {

// Gripper-like tasks: balls in rooms, carried, a robot; effects of random actions mix plain
// literals, `when` and `forall ... when` over the balls.
class TaskGenerator {
 public:
  explicit TaskGenerator(unsigned seed) : rng_(seed) {}
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  std::string atom(const std::string& b, const std::string& r) {
    switch (pick(4)) {
      case 0: return "(at " + b + " " + r + ")";
      case 1: return "(carry " + b + ")";
      case 2: return "(robot " + r + ")";
      default: return "(free)";
    }
  }
  std::string literal(const std::string& b, const std::string& r) {
    const std::string a = atom(b, r);
    return pick(3) ? a : "(not " + a + ")";
  }
  std::string domain() {
    std::string out =
        "(define (domain inv) (:requirements :adl :typing)\n (:types ball room)\n (:constants b1 - ball)\n"
        " (:predicates (at ?b - ball ?r - room) (carry ?b - ball) (robot ?r - room) (free))\n";
    for (int a = 0; a < 3; ++a) {
      out += " (:action a" + std::to_string(a) + " :parameters (?b - ball ?r - room ?s - room)\n  :precondition (and";
      for (int i = 0, n = 1 + pick(2); i < n; ++i) out += " " + literal(pick(2) ? "?b" : "b1", pick(2) ? "?r" : "?s");
      out += ")\n  :effect (and";
      for (int i = 0, n = 1 + pick(3); i < n; ++i) {
        const int k = pick(3);
        const std::string r = pick(2) ? "?r" : "?s";
        if (k == 0)
          out += " " + literal("?b", r);
        else if (k == 1)
          out += " (when " + literal("?b", r) + " (and " + literal("?b", r) + " " + literal("?b", "?s") + "))";
        else
          out += " (forall (?x - ball) (when " + literal("?x", r) + " (and " + literal("?x", r) + " " +
                 literal("?x", "?s") + ")))";
      }
      out += "))\n";
    }
    return out + ")\n";
  }
  std::string problem() {
    // One ball per room or several in one: an init that breaks "one ball per room" must not
    // make the synthesis keep it.
    std::string init = " (robot ra) (free)";
    for (const char* b : {"b1", "b2", "b3"}) init += std::string(" (at ") + b + (pick(2) ? " ra)" : " rb)");
    return "(define (problem p) (:domain inv) (:objects b2 b3 - ball ra rb rc - room)\n (:init" + init +
           ")\n (:goal (at b1 rc)))\n";
  }

 private:
  std::mt19937 rng_;
};

// The first group with two literals true in `s`, or -1.
int violated_group(const Mutexes& m, const model::Grounded& g, const model::State& s, std::string* why) {
  bt::IdVector<int, std::int32_t> count(m.group_count(), 0);  // per mutex group
  for (std::size_t l = 0; l < g.literal_count(); ++l) {
    if (!s.test(l)) continue;
    const auto lit = static_cast<model::LiteralId>(l);
    for (const std::int32_t* grp = m.groups_begin(lit); grp != m.groups_end(lit); ++grp)
      if (++count[*grp] > 1) {
        *why = g.literal_names[l] + " in a group that already holds another true literal";
        return *grp;
      }
  }
  return -1;
}

TEST(InvariantProperty, GroupsHoldInInitAndOnRandomWalksWithConditionalEffects) {
  int tasks = 0, with_groups = 0, steps = 0;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    TaskGenerator gen(seed);
    const std::string domain = gen.domain(), problem = gen.problem();
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + domain + problem);
    const model::LoadResult loaded = model::load_pddl_text(domain, "d.pddl", problem, "p.pddl");
    ASSERT_TRUE(loaded.domain) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics[0].message);
    model::GroundLimits limits;
    limits.reachable_only = false;
    const model::GroundResult gr = model::ground(*loaded.domain, limits);
    ASSERT_TRUE(gr.grounded) << (gr.diagnostics.empty() ? "" : gr.diagnostics[0].message);
    const model::Grounded& g = *gr.grounded;
    const model::State init = model::initial_state(g);
    const Mutexes m(g, init);
    ++tasks;
    with_groups += m.group_count() > 0;
    std::string why;
    ASSERT_EQ(violated_group(m, g, init, &why), -1) << "init: " << why;
    std::mt19937 rng(seed);
    for (int walk = 0; walk < 20; ++walk) {
      model::State s = init;
      for (int step = 0; step < 30; ++step) {
        std::vector<model::ActionId> app;
        for (model::ActionId a = 0; a < static_cast<model::ActionId>(g.action_count()); ++a)
          if (model::applicable(g, a, s)) app.push_back(a);
        if (app.empty()) break;
        const model::ActionId a = app[std::uniform_int_distribution<std::size_t>(0, app.size() - 1)(rng)];
        model::apply(g, a, s);
        ++steps;
        ASSERT_EQ(violated_group(m, g, s, &why), -1) << "after " << g.action(a).name << ": " << why;
      }
    }
  }
  EXPECT_GT(tasks, 150);
  EXPECT_GT(with_groups, 50);  // the property must be about something
  EXPECT_GT(steps, 10000);
}

}  // namespace
}  // namespace btforge::planner
