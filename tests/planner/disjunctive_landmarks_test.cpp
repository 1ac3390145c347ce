// Disjunctive landmarks (btforge/planner/heuristics/landmarks.hpp): on a small serving task where
// every way to serve a child needs some tray at its table, the landmark count sees a tray reach
// the table and leave it again, as Fast Downward's lm_rhw does; a graph of simple landmarks only
// gives every such state the same value (the guidance lama-first has on childsnack and btforge
// lacked: bench/RESULTS.md, "Childsnack: disjunctive landmarks").
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/state.hpp"
#include "btforge/planner/heuristics/landmarks.hpp"
#include "planner_fixture.hpp"

namespace btforge::planner {
namespace {

// Two trays in the kitchen, two children at one table: serving needs a tray at the table, any of
// the two (the achievers of served(c) share no precondition).
const char* const kDomain = R"(
(define (domain serve)
  (:requirements :strips :typing)
  (:types tray place child)
  (:predicates (at ?t - tray ?p - place) (waiting ?c - child ?p - place) (served ?c - child))
  (:action move
    :parameters (?t - tray ?from ?to - place)
    :precondition (at ?t ?from)
    :effect (and (not (at ?t ?from)) (at ?t ?to)))
  (:action serve
    :parameters (?c - child ?t - tray ?p - place)
    :precondition (and (at ?t ?p) (waiting ?c ?p))
    :effect (served ?c)))
)";
const char* const kProblem = R"(
(define (problem two)
  (:domain serve)
  (:objects t1 t2 - tray kitchen table - place c1 c2 - child)
  (:init (at t1 kitchen) (at t2 kitchen) (waiting c1 table) (waiting c2 table))
  (:goal (and (served c1) (served c2))))
)";

using testing::action_named;
using testing::packed;

// The serving task, grounded, and its landmark graph from the initial state.
class DisjunctiveLandmarks : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(l.ok()) << l.errors;
    init = packed(*l.grounded, l.problem().init);
    lm.emplace(*l.grounded, l.problem().goal, init.data());
  }
  const testing::Loaded l = testing::from_load(model::load_pddl_text(kDomain, "d.pddl", kProblem, "p.pddl"));
  std::vector<std::uint64_t> init;
  std::optional<LandmarkGraph> lm;
};

TEST_F(DisjunctiveLandmarks, SomeTrayAtTheTableIsALandmarkOrderedBeforeEachChild) {
  const model::Grounded& g = *l.grounded;
  const LandmarkGraph& lm = *this->lm;
  ASSERT_EQ(lm.size(), 3u);
  std::size_t disjunctive = 0;
  for (std::size_t i = 0; i < lm.size(); ++i)
    if (lm.is_disjunctive(i)) disjunctive = i;
  ASSERT_TRUE(lm.is_disjunctive(disjunctive));
  std::vector<std::string> names;
  for (model::LiteralId l : lm.facts(disjunctive)) names.push_back(g.literal_name(l));
  EXPECT_EQ(names, (std::vector<std::string>{"at(t1,table)", "at(t2,table)"}));
  for (std::size_t i = 0; i < lm.size(); ++i) {
    if (lm.is_goal(i)) {
      EXPECT_EQ(lm.parents(i), std::vector<std::int32_t>{static_cast<std::int32_t>(disjunctive)});
    }
  }

  // The goal agenda asks for simple landmarks only.
  const LandmarkGraph simple(g, l.problem().goal, init.data(), {}, false);
  EXPECT_EQ(simple.size(), 2u);
}

TEST_F(DisjunctiveLandmarks, TheCountSeesATrayReachAndLeaveTheTable) {
  const model::Grounded& g = *l.grounded;
  testing::LandmarkWalk walk(g, *lm, l.problem().init);
  // Two children and some tray at the table.
  EXPECT_EQ(walk.count(), 3);
  // Preferred from init: moving either tray to the table, nothing else.
  const std::vector<model::ActionId> app{action_named(g, "move(t1,kitchen,table)"),
                                         action_named(g, "move(t2,kitchen,table)"),
                                         action_named(g, "move(t1,kitchen,kitchen)")};
  EXPECT_EQ(walk.preferred(app), (std::vector<model::ActionId>{app[0], app[1]}));
  EXPECT_EQ(walk.step("move(t1,kitchen,table)"), 2);
  EXPECT_EQ(walk.step("serve(c1,t1,table)"), 1);
  // The tray leaves while c2 waits: the table needs a tray again.
  EXPECT_EQ(walk.step("move(t1,table,kitchen)"), 2);
  EXPECT_EQ(walk.step("move(t2,kitchen,table)"), 1);  // the other tray reaches it as well
  EXPECT_EQ(walk.step("serve(c2,t2,table)"), 0);
  EXPECT_EQ(walk.step("move(t2,table,kitchen)"), 0);  // every child served: no tray needed
}

}  // namespace
}  // namespace btforge::planner
