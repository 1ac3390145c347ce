// The search's parts (btforge/planner/heuristics/landmarks, btforge/planner/search/open_list,
// btforge/planner/heuristics/relaxed's LM-cut): each against values worked out by hand, and the bounds against optimal
// plans on random tasks.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "btforge/model/pddl_reader.hpp"
#include "btforge/model/state.hpp"
#include "btforge/planner/heuristics/landmarks.hpp"
#include "btforge/planner/search/open_list.hpp"
#include "btforge/planner/heuristics/relaxed.hpp"
#include "btforge/planner/search/search.hpp"
#include "planner_fixture.hpp"
#include "random_strips_gen.hpp"

namespace btforge::planner {
namespace {

using testing::action_named;
using testing::literal_named;
using testing::packed;

// The room is reached by enter (needs open) or climb (needs ladder): neither is a landmark. key,
// which unlock and fetch_ladder both need, is one: every way in needs it one step back, so it
// is true before inside (a natural ordering), though not necessarily when inside is reached.
// A door task: take a key from the start, `actions` (YAML lines) do the rest; goal inside.
std::string door_task(const std::string& actions) {
  return "domain: door\ntypes:\n  thing: [token]\npredicates:\n  start: []\n  key: []\n  open: []\n  ladder: []\n"
         "  inside: []\nactions:\n  take_key: {pre: [start], add: [key]}\n" +
         actions + "init: [start]\ngoal: [inside]\n";
}
const std::string kKeyDoor = door_task(
    "  unlock: {pre: [key], add: [open]}\n  enter: {pre: [open], add: [inside]}\n"
    "  fetch_ladder: {pre: [key], add: [ladder]}\n  climb: {pre: [ladder], add: [inside]}\n");

// The goal is added only by push's conditional effect (if key), kept native: the relaxation
// reaches it through the effect (push's precondition plus key), FF counts push once, and push is
// not helpful from init, where its effect's condition fails.
TEST(RelaxedHeuristic, NativeConditionalEffectIsAnAchieverUnderItsCondition) {
  const std::string text = door_task("  push: {pre: [start], when: [{if: [key], add: [inside]}]}\n");
  const model::LoadResult lr = model::load_domain_text(text, "<test>");
  ASSERT_TRUE(lr.domain);
  model::GroundLimits limits;
  limits.max_effect_variants = 0;
  const model::GroundResult gr = model::ground(*lr.domain, limits);
  ASSERT_TRUE(gr.grounded);
  const model::Grounded& g = *gr.grounded;
  const model::ActionId push = action_named(g, "push"), take = action_named(g, "take_key");
  ASSERT_EQ(g.action(push).conditional.size(), 1u);
  const Problem p = Problem::from_grounded(g);
  const auto init = packed(g, p.init);
  RelaxedHeuristic h(g, p.goal);
  std::vector<model::ActionId> helpful;
  EXPECT_EQ(h.ff(init.data(), &helpful), 2);
  EXPECT_EQ(helpful, std::vector<model::ActionId>{take});
  EXPECT_EQ(h.hmax(init.data()), 2);
  EXPECT_EQ(h.lmcut(init.data()), 2);
}

TEST(Landmarks, AlternativeAchieversShareTheirPreconditionsPrecondition) {
  const auto l = testing::load_text(kKeyDoor);
  ASSERT_TRUE(l.ok()) << l.errors;
  const model::Grounded& g = *l.grounded;
  const auto init = packed(g, l.problem().init);
  const LandmarkGraph lm(g, l.problem().goal, init.data());
  ASSERT_EQ(lm.size(), 2u);
  EXPECT_EQ(lm.fact(0), literal_named(g, "inside"));
  EXPECT_TRUE(lm.is_goal(0));
  EXPECT_TRUE(lm.parents(0).empty());
  EXPECT_EQ(lm.index_of(literal_named(g, "open")), -1);
  EXPECT_EQ(lm.index_of(literal_named(g, "ladder")), -1);
  const std::int32_t key = lm.index_of(literal_named(g, "key"));
  ASSERT_GE(key, 0);
  EXPECT_EQ(lm.natural_parents(0), std::vector<std::int32_t>{key});
  // inside and key are both ahead at init.
  testing::LandmarkWalk walk(g, lm, l.problem().init);
  EXPECT_EQ(walk.count(), 2);
  EXPECT_EQ(walk.step("take_key"), 1);
}

// A freecell-like task (Fast Downward's lm_rhw finds clear(c) before home(c) in freecell through
// the domain transition graph of c's top): card b is under a; b goes home from the column, which
// needs it clear, or from a cell, which it enters only when clear. So clear(b) is a landmark
// before home(b), two ways: the count at init is 2 (home(b), clear(b)); unstacking a reaches
// clear(b) (1), and when b then goes to the cell clear(b) is not needed again: a natural
// ordering, not a greedy-necessary one (still 1, not 2).
const char* const kCells = R"(
(define (domain cells)
  (:requirements :strips)
  (:predicates (on ?x ?y) (clear ?x) (table ?x) (incell ?x) (home ?x))
  (:action unstack :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x))
    :effect (and (clear ?y) (table ?x) (not (on ?x ?y))))
  (:action tocell :parameters (?x)
    :precondition (clear ?x)
    :effect (and (incell ?x) (not (clear ?x))))
  (:action tohome :parameters (?x)
    :precondition (clear ?x)
    :effect (and (home ?x) (not (clear ?x))))
  (:action cellhome :parameters (?x)
    :precondition (incell ?x)
    :effect (and (home ?x) (not (incell ?x)))))
)";
const char* const kCellsProblem = R"(
(define (problem one) (:domain cells) (:objects a b)
  (:init (on a b) (clear a)) (:goal (home b)))
)";

TEST(Landmarks, APreconditionEveryWayNeedsOneStepBackIsANaturalLandmark) {
  const testing::Loaded l = testing::from_load(model::load_pddl_text(kCells, "d.pddl", kCellsProblem, "p.pddl"));
  ASSERT_TRUE(l.ok()) << l.errors;
  const model::Grounded& g = *l.grounded;
  const auto init = packed(g, l.problem().init);
  const LandmarkGraph lm(g, l.problem().goal, init.data());
  const std::int32_t home = lm.index_of(literal_named(g, "home(b)"));
  const std::int32_t clear = lm.index_of(literal_named(g, "clear(b)"));
  ASSERT_GE(home, 0);
  ASSERT_GE(clear, 0);
  EXPECT_TRUE(lm.parents(bt::to_index(home)).empty());
  EXPECT_EQ(lm.natural_parents(bt::to_index(home)), std::vector<std::int32_t>{clear});
  // clear(b) is backchained in turn: unstack(a,b) needs on(a,b) and clear(a), both true at init.
  EXPECT_EQ(lm.parents(bt::to_index(clear)).size(), 2u);
  EXPECT_EQ(lm.index_of(literal_named(g, "incell(b)")), -1);
  testing::LandmarkWalk walk(g, lm, l.problem().init);
  EXPECT_EQ(walk.count(), 2);
  EXPECT_EQ(walk.step("unstack(a,b)"), 1);
  EXPECT_EQ(walk.step("tocell(b)"), 1);
  EXPECT_EQ(walk.step("cellhome(b)"), 0);
}

// Every landmark holds somewhere on every plan, and a natural parent no later than its child
// first does: checked on the optimal plans of random tasks, where the look one step back finds
// landmarks on some.
TEST(Landmarks, NaturalLandmarksHoldBeforeTheirChildrenOnRandomPlans) {
  int with_natural = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const auto l = testing::load_text(testing::random_strips_yaml(seed, true, 10, 20));
    ASSERT_TRUE(l.ok()) << l.errors;
    const model::Grounded& g = *l.grounded;
    const Problem p = l.problem();
    const auto w = packed(g, p.init);
    const LandmarkGraph lm(g, p.goal, w.data());
    const SearchResult a = astar_search(p, {});
    if (a.outcome != SearchOutcome::Found) continue;
    // first[i]: the index of the first state of the plan's trajectory where landmark i holds.
    std::vector<std::size_t> first(lm.size(), a.plan.size() + 1);
    model::State s = p.init;
    for (std::size_t t = 0; t <= a.plan.size(); ++t) {
      for (std::size_t i = 0; i < lm.size(); ++i)
        for (model::LiteralId f : lm.facts(i))
          if (first[i] > a.plan.size() && s.test(bt::to_index(f))) first[i] = t;
      if (t < a.plan.size()) model::apply(g, a.plan[t], s);
    }
    bool any = false;
    for (std::size_t i = 0; i < lm.size(); ++i) {
      EXPECT_LE(first[i], a.plan.size()) << "seed " << seed << ": " << g.literal_name(lm.fact(i));
      for (std::int32_t q : lm.natural_parents(i)) {
        any = true;
        EXPECT_LT(first[bt::to_index(q)], first[i]) << "seed " << seed;
      }
    }
    with_natural += any ? 1 : 0;
  }
  EXPECT_GT(with_natural, 5);
}

// key -> open -> inside, one way only: every step is a landmark, ordered.
const std::string kChain = door_task(
    "  drop_key: {pre: [key], del: [key]}\n  unlock: {pre: [key], add: [open]}\n  enter: {pre: [open], add: "
    "[inside]}\n");

TEST(Landmarks, CountFallsAsLandmarksAreReachedAndRisesWhenOneIsNeededAgain) {
  const auto l = testing::load_text(kChain);
  ASSERT_TRUE(l.ok()) << l.errors;
  const model::Grounded& g = *l.grounded;
  const auto init = packed(g, l.problem().init);
  const LandmarkGraph lm(g, l.problem().goal, init.data());
  std::set<std::string> names;
  for (std::size_t i = 0; i < lm.size(); ++i) names.insert(g.literal_name(lm.fact(i)));
  // start never changes: grounding compiles it away (btforge/model/grounding.hpp).
  EXPECT_EQ(names, (std::set<std::string>{"inside", "open", "key"}));
  const std::int32_t open = lm.index_of(literal_named(g, "open"));
  const std::int32_t key = lm.index_of(literal_named(g, "key"));
  EXPECT_EQ(lm.parents(bt::to_index(open)), std::vector<std::int32_t>{key});
  testing::LandmarkWalk walk(g, lm, l.problem().init);
  EXPECT_EQ(walk.count(), 3);
  // Preferred: the action making the next landmark true.
  const std::vector<model::ActionId> app{action_named(g, "take_key")};
  EXPECT_EQ(walk.preferred(app), app);
  EXPECT_EQ(walk.step("take_key"), 2);
  EXPECT_EQ(walk.step("drop_key"), 3);  // key is reached but false, and open still needs it
  EXPECT_EQ(walk.step("take_key"), 2);
  EXPECT_EQ(walk.step("unlock"), 1);
  EXPECT_EQ(walk.step("drop_key"), 1);  // open is reached: key is not needed again
  EXPECT_EQ(walk.step("enter"), 0);
}

TEST(Landmarks, ALandmarkMadeTrueBeforeItsParentIsNotAccepted) {
  const auto l = testing::load_text(kChain);
  ASSERT_TRUE(l.ok()) << l.errors;
  const model::Grounded& g = *l.grounded;
  const auto w0 = packed(g, l.problem().init);
  const LandmarkGraph lm(g, l.problem().goal, w0.data());
  // A state where open holds although key was never reached (as a disturbance could make it).
  model::State s = l.problem().init;
  s.set(bt::to_index(literal_named(g, "open")));
  const auto w = packed(g, s);
  std::vector<std::uint64_t> acc(lm.words()), next(lm.words());
  lm.initial(w0.data(), acc.data());
  lm.progress(acc.data(), w.data(), next.data());
  EXPECT_EQ(lm.count(next.data(), w.data()), 3);
}

TEST(OpenList, AlternatesAndBoostsThePreferredQueues) {
  AlternatingOpenList open;
  const int a = open.add_queue(false), b = open.add_queue(true);
  for (int i = 0; i < 10; ++i) {
    open.push(a, 10 - i, {i, 0});
    open.push(b, i, {100 + i, 0});
  }
  EXPECT_EQ(open.size(), 20u);
  // Alternation: a, b, a, b; each queue in ascending key.
  EXPECT_EQ(open.pop().parent, 9);
  EXPECT_EQ(open.pop().parent, 100);
  EXPECT_EQ(open.pop().parent, 8);
  EXPECT_EQ(open.pop().parent, 101);
  open.boost(3);  // b: three pops in a row, then they alternate again
  std::vector<int> from;
  for (int i = 0; i < 6; ++i) from.push_back(open.pop().parent >= 100 ? 1 : 0);
  EXPECT_EQ(from, (std::vector<int>{1, 1, 1, 0, 1, 0}));
  EXPECT_EQ(open.next_queue(), b);
  // An emptied queue is skipped.
  while (!open.empty()) open.pop();
  open.push(b, 5, {7, 1});
  EXPECT_EQ(open.next_queue(), b);
  EXPECT_EQ(open.pop(), (OpenEntry{7, 1}));
  EXPECT_EQ(open.next_queue(), -1);
}

TEST(OpenList, EqualKeysComeOutFirstInFirstOut) {
  AlternatingOpenList open;
  const int q = open.add_queue(false);
  for (int i = 0; i < 5; ++i) open.push(q, 3, {i, 0});
  open.push(q, 1, {9, 0});
  std::vector<int> order;
  while (!open.empty()) order.push_back(open.pop().parent);
  EXPECT_EQ(order, (std::vector<int>{9, 0, 1, 2, 3, 4}));
}

TEST(OpenList, TypeBasedQueuePicksBucketsUniformlyAndReturnsEveryEntryOnce) {
  // One entry of type 1 among 1000 of type 0: a uniform choice of bucket pops it first about
  // half the time; a uniform choice of entry would almost never.
  int first = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    AlternatingOpenList open(seed);
    const int t = open.add_type_queue();
    for (int i = 0; i < 1000; ++i) open.push(t, 0, {i, 0});
    open.push(t, 1, {-5, 0});
    first += open.pop().parent == -5 ? 1 : 0;
  }
  EXPECT_GT(first, 70);
  EXPECT_LT(first, 130);
  AlternatingOpenList open(3);
  const int t = open.add_type_queue();
  std::set<int> pushed, popped;
  for (int i = 0; i < 300; ++i) {
    open.push(t, i % 7, {i, i % 3});
    pushed.insert(i);
  }
  while (!open.empty()) EXPECT_TRUE(popped.insert(open.pop().parent).second);
  EXPECT_EQ(popped, pushed);
}

TEST(LmCut, IsExactOnTheTowerAndAtLeastHmax) {
  const auto l = testing::load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const auto w = packed(*l.grounded, l.problem().init);
  RelaxedHeuristic h(*l.grounded, l.problem().goal);
  const SearchResult a = astar_search(l.problem(), {});
  ASSERT_EQ(a.outcome, SearchOutcome::Found);
  EXPECT_EQ(h.lmcut(w.data()), static_cast<int>(a.plan.size()));
  EXPECT_LT(h.hmax(w.data()), h.lmcut(w.data()));
  EXPECT_EQ(h.lmcut(w.data(), 1), -1);  // the work bound
}

// Property: on random tasks h_max <= LM-cut <= the optimal length, and LM-cut proves the same
// dead ends as h_max.
TEST(LmCut, IsAdmissibleOnRandomTasks) {
  int stronger = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const auto l = testing::load_text(testing::random_strips_yaml(seed, seed % 2 == 0, 12, 24));
    ASSERT_TRUE(l.ok()) << l.errors;
    const auto w = packed(*l.grounded, l.problem().init);
    RelaxedHeuristic h(*l.grounded, l.problem().goal);
    const int hm = h.hmax(w.data()), lc = h.lmcut(w.data());
    if (hm == RelaxedHeuristic::kInfinite) {
      EXPECT_EQ(lc, RelaxedHeuristic::kInfinite) << "seed " << seed;
      continue;
    }
    EXPECT_GE(lc, hm) << "seed " << seed;
    stronger += lc > hm ? 1 : 0;
    const SearchResult a = astar_search(l.problem(), {});
    if (a.outcome == SearchOutcome::Found) {
      EXPECT_LE(lc, static_cast<int>(a.plan.size())) << "seed " << seed;
    }
  }
  EXPECT_GT(stronger, 10);
}

}  // namespace
}  // namespace btforge::planner
