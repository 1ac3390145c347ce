// PDDL -> YAML (btforge convert, btforge/model/yaml_writer.hpp) -> plan gives the plan PDDL ->
// plan gives, for ADL the writer spells in YAML: forall/when effects, exists preconditions,
// goal alternatives.
#include <gtest/gtest.h>

#include <string>

#include "btforge/bt/genome.hpp"
#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/yaml_writer.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"

namespace btforge::planner {
namespace {

void expect_same_plan(model::LoadResult loaded) {
  const auto pddl = testing::from_load(std::move(loaded));
  ASSERT_TRUE(pddl.ok()) << pddl.errors;
  ASSERT_EQ(model::yaml_unwritable(*pddl.domain), "");
  const std::string yaml = model::to_yaml(*pddl.domain, "converted");
  const auto back = testing::load_text(yaml, "converted.yaml");
  ASSERT_TRUE(back.ok()) << back.errors << yaml;
  const Result a = solve(pddl.problem());
  const Result b = solve(back.problem());
  ASSERT_EQ(a.status, Status::Solved) << a.reason;
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(bt::to_genome(a.tree, pddl.grounded->vocabulary), bt::to_genome(b.tree, back.grounded->vocabulary));
  const auto plan_a = executed_plan(pddl.problem(), a.tree);
  const auto plan_b = executed_plan(back.problem(), b.tree);
  EXPECT_EQ(plan_a, plan_b);
  EXPECT_FALSE(plan_a.empty());
}

// A briefcase: move carries what is in it (a forall of when effects).
TEST(ConvertPlan, ForallWhenEffects) {
  const std::string dir = std::string(BTFORGE_SOURCE_DIR) + "/tests/data/convert/";
  expect_same_plan(model::load_pddl_files(dir + "brief-domain.pddl", dir + "brief-problem.pddl"));
}

// Keys: an exists precondition (hidden parameters), a forall precondition, and a goal of
// alternatives.
TEST(ConvertPlan, ExistsForallAndGoalAlternatives) {
  expect_same_plan(model::load_pddl_text(R"((define (domain keys)
 (:requirements :adl)
 (:types door key room)
 (:predicates (locked ?d - door) (fits ?k - key ?d - door) (have ?k - key) (open ?d - door)
              (at ?r - room) (free ?k - key))
 (:action take :parameters (?k - key) :precondition (free ?k) :effect (and (have ?k) (not (free ?k))))
 (:action unlock :parameters (?d - door)
   :precondition (and (locked ?d) (exists (?k - key) (and (have ?k) (fits ?k ?d))))
   :effect (and (not (locked ?d)) (open ?d)))
 (:action leave :parameters (?a ?b - room)
   :precondition (and (at ?a) (forall (?d - door) (open ?d)))
   :effect (and (at ?b) (not (at ?a)))))
)",
                                         "d.pddl", R"((define (problem keys-p) (:domain keys)
 (:objects d1 d2 - door k1 k2 k3 - key r1 r2 - room)
 (:init (locked d1) (locked d2) (fits k1 d1) (fits k2 d2) (fits k3 d2) (free k1) (free k3) (at r1))
 (:goal (or (and (at r2) (have k3)) (and (at r2) (have k2)))))
)",
                                         "p.pddl"));
}

}  // namespace
}  // namespace btforge::planner
