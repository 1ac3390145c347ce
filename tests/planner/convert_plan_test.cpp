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

void expect_same_plan(const std::string& domain, const std::string& problem) {
  const auto pddl = testing::from_load(model::load_pddl_text(domain, "d.pddl", problem, "p.pddl"));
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

// The briefcase of the brief (move carries what is in it: a forall of when effects).
TEST(ConvertPlan, ForallWhenEffects) {
  expect_same_plan(R"((define (domain brief)
 (:requirements :strips :typing :conditional-effects :negative-preconditions)
 (:types loc obj)
 (:predicates (bat ?l - loc) (at ?o - obj ?l - loc) (in ?o - obj))
 (:action move :parameters (?f ?t - loc)
   :precondition (and (bat ?f) (not (= ?f ?t)))
   :effect (and (bat ?t) (not (bat ?f))
     (forall (?o - obj) (when (in ?o) (and (at ?o ?t) (not (at ?o ?f)))))))
 (:action put-in :parameters (?o - obj ?l - loc)
   :precondition (and (at ?o ?l) (bat ?l) (not (in ?o)))
   :effect (in ?o))
 (:action take-out :parameters (?o - obj)
   :precondition (in ?o)
   :effect (not (in ?o))))
)",
                   R"((define (problem brief-p) (:domain brief)
 (:objects home office - loc p1 p2 dict - obj)
 (:init (bat home) (at p1 home) (at p2 home) (at dict home))
 (:goal (and (at p1 office) (at p2 office) (at dict home) (bat home) (not (in p1)))))
)");
}

// Keys: an exists precondition (hidden parameters), a forall precondition, and a goal of
// alternatives.
TEST(ConvertPlan, ExistsForallAndGoalAlternatives) {
  expect_same_plan(R"((define (domain keys)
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
                   R"((define (problem keys-p) (:domain keys)
 (:objects d1 d2 - door k1 k2 k3 - key r1 r2 - room)
 (:init (locked d1) (locked d2) (fits k1 d1) (fits k2 d2) (fits k3 d2) (free k1) (free k3) (at r1))
 (:goal (or (and (at r2) (have k3)) (and (at r2) (have k2)))))
)");
}

}  // namespace
}  // namespace btforge::planner
