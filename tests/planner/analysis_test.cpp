// The analysis the planner does before it ticks anything: invariants/mutexes, relaxed
// reachability with reasons, goal ordering, achiever dominance, expansion cycles.
#include <gtest/gtest.h>

#include <algorithm>

#include "btforge/planner/analysis/analysis.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "planner_fixture.hpp"

namespace btforge::planner {
namespace {

using testing::load_file;
using testing::load_text;

model::LiteralId lit(const model::Grounded& g, const std::string& name) {
  const auto it = std::find(g.literal_names.begin(), g.literal_names.end(), name);
  return it == g.literal_names.end() ? -1 : static_cast<model::LiteralId>(it - g.literal_names.begin());
}

std::vector<std::string> names(const model::Grounded& g, const std::vector<model::LiteralId>& ls) {
  std::vector<std::string> out;
  for (auto l : ls) out.push_back(g.literal_name(l));
  return out;
}

TEST(Mutexes, BlocksworldInvariants) {
  const auto l = load_file("domains/blocksworld4.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  const Mutexes m(*l.grounded, p.init);
  const auto& g = *l.grounded;
  // A block is in one place; something is on y, or y is clear, or held; one thing in the hand.
  EXPECT_TRUE(m.mutex(lit(g, "on(a,b)"), lit(g, "on(a,c)")));
  EXPECT_TRUE(m.mutex(lit(g, "on(a,b)"), lit(g, "ontable(a)")));
  EXPECT_TRUE(m.mutex(lit(g, "on(a,b)"), lit(g, "holding(a)")));
  EXPECT_TRUE(m.mutex(lit(g, "on(a,b)"), lit(g, "clear(b)")));
  EXPECT_TRUE(m.mutex(lit(g, "on(a,b)"), lit(g, "on(c,b)")));
  EXPECT_TRUE(m.mutex(lit(g, "holding(a)"), lit(g, "hand_empty")));
  EXPECT_TRUE(m.mutex(lit(g, "holding(a)"), lit(g, "holding(b)")));
  // Compatible pairs stay compatible.
  EXPECT_FALSE(m.mutex(lit(g, "on(a,b)"), lit(g, "on(b,c)")));
  EXPECT_FALSE(m.mutex(lit(g, "on(a,b)"), lit(g, "clear(a)")));
  EXPECT_FALSE(m.mutex(lit(g, "hand_empty"), lit(g, "clear(a)")));
  EXPECT_FALSE(m.mutex(lit(g, "on(a,b)"), lit(g, "on(a,b)")));
  EXPECT_NE(m.explain(lit(g, "on(a,b)"), lit(g, "holding(a)"), g).find("at most one of"), std::string::npos);
}

TEST(Mutexes, TwoPartsOfOnePredicate) {
  // bridges(x,l,r) rests on two bricks: clear(y) is mutex with a bridge on either side.
  const auto l = load_file("domains/croissant.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Mutexes m(*l.grounded, l.problem().init);
  const auto& g = *l.grounded;
  EXPECT_TRUE(m.mutex(lit(g, "bridges(body,horn_left,horn_right)"), lit(g, "clear(horn_left)")));
  EXPECT_TRUE(m.mutex(lit(g, "bridges(body,horn_left,horn_right)"), lit(g, "clear(horn_right)")));
  EXPECT_TRUE(m.mutex(lit(g, "bridges(body,horn_left,horn_right)"), lit(g, "holding(body)")));
  EXPECT_FALSE(m.mutex(lit(g, "bridges(body,horn_left,horn_right)"), lit(g, "clear(body)")));
}

TEST(Mutexes, InstancesCrowdedAtStartAreDropped) {
  // tower3: three bricks on the table and clear(table) at once, so "on(*,y) or clear(y)" does
  // not hold for y = table (and must not make on(red,table) and on(green,table) mutex).
  const auto l = load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Mutexes m(*l.grounded, l.problem().init);
  const auto& g = *l.grounded;
  EXPECT_FALSE(m.mutex(lit(g, "on(red,table)"), lit(g, "on(green,table)")));
  EXPECT_TRUE(m.mutex(lit(g, "on(red,green)"), lit(g, "on(blue,green)")));
  // place_on_table adds on(x,table) without deleting clear(table): the invariant leaves the
  // table's instance out instead of being lost for every support.
  EXPECT_TRUE(m.mutex(lit(g, "on(red,target)"), lit(g, "clear(target)")));
  EXPECT_FALSE(m.mutex(lit(g, "on(red,table)"), lit(g, "clear(table)")));
}

TEST(Reachability, LevelsAndReasons) {
  const auto l = load_text(R"(domain: r
types:
  thing: [a, b]
predicates:
  have: [thing]
  made: [thing]
  glued: [thing]
  key: []
actions:
  make:
    params: {x: thing}
    pre: [have(x)]
    add: [made(x)]
    del: []
  unlock:
    params: {x: thing}
    pre: [key]
    add: [have(x)]
    del: []
init: [have(a)]
goal: [made(a)]
)");
  ASSERT_TRUE(l.ok()) << l.errors;
  const auto& g = *l.grounded;
  const Reachability r(g, l.problem().init);
  EXPECT_EQ(r.level(lit(g, "have(a)")), 0);
  EXPECT_EQ(r.level(lit(g, "made(a)")), 1);
  EXPECT_FALSE(r.reachable(lit(g, "made(b)")));
  EXPECT_EQ(r.explain(lit(g, "glued(a)")), "no action adds it");
  // Grounding by reachability (btforge/model/grounding.hpp) leaves out make(b) and unlock(b), which can
  // never apply; an unreachable *goal* still gets the whole chain (limits_test, Unreachable).
  EXPECT_EQ(r.explain(lit(g, "made(b)")), "no action adds it");
  EXPECT_EQ(r.explain(lit(g, "made(a)")), "");
}

// With an allowed mask, a left-out action never fires: on tower3, without the actions that
// delete hand_empty nothing can be held, so nothing moves.
TEST(Reachability, LeftOutActionsNeverFire) {
  const auto l = load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const auto& g = *l.grounded;
  const model::LiteralId hand = lit(g, "hand_empty");
  std::vector<char> allowed(g.action_count(), 1);  // Reachability takes a std::vector
  for (model::ActionId a : g.deleters_of(hand)) allowed[bt::to_index(a)] = 0;
  const Reachability all(g, l.problem().init), kept(g, l.problem().init, allowed);
  EXPECT_TRUE(all.reachable(lit(g, "holding(red)")));
  EXPECT_TRUE(all.reachable(lit(g, "on(red,target)")));
  EXPECT_FALSE(kept.reachable(lit(g, "holding(red)")));
  EXPECT_FALSE(kept.reachable(lit(g, "on(red,target)")));
  EXPECT_TRUE(kept.reachable(hand));
  for (model::ActionId a : g.deleters_of(hand)) EXPECT_FALSE(kept.applicable(a));
}

TEST(GoalOrder, TowersBottomUp) {
  const auto l = load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  const Analysis a(p);
  // Shuffle the file's order: the order comes from the threats, not from the file.
  std::vector<model::LiteralId> goals = p.goal;
  std::reverse(goals.begin(), goals.end());
  const GoalOrder o = order_literals(a.threats(), goals, &p.init);
  EXPECT_EQ(names(*l.grounded, o.order), (std::vector<std::string>{"on(red,target)", "on(green,red)", "pressed(green)",
                                                                   "on(blue,green)", "pressed(blue)"}));
  EXPECT_EQ(o.cycles_broken, 0u);
}

TEST(GoalOrder, SussmanAndCroissant) {
  {
    const auto l = load_file("domains/sussman.yaml");
    ASSERT_TRUE(l.ok()) << l.errors;
    const Problem p = l.problem();
    const Analysis a(p);
    EXPECT_EQ(names(*l.grounded, order_literals(a.threats(), p.goal, &p.init).order),
              (std::vector<std::string>{"on(b,c)", "on(a,b)"}));
  }
  {
    const auto l = load_file("domains/croissant.yaml");
    ASSERT_TRUE(l.ok()) << l.errors;
    const Problem p = l.problem();
    const Analysis a(p);
    EXPECT_EQ(names(*l.grounded, order_literals(a.threats(), p.goal, &p.init).order),
              (std::vector<std::string>{"on(horn_left,spot_left)", "on(horn_right,spot_right)",
                                        "bridges(body,horn_left,horn_right)", "on(tip,body)", "pressed(tip)"}));
  }
}

TEST(GoalOrder, CyclesAreBrokenByTheGivenOrder) {
  // Two goals that each break the other (a single slot): the given order decides, either way.
  const auto l = load_text(R"(domain: slot
types:
  item: [a, b]
predicates:
  in: [item]
  free: []
actions:
  put:
    params: {x: item}
    pre: [free]
    add: [in(x)]
    del: [free]
  take:
    params: {x: item}
    pre: [in(x)]
    add: [free]
    del: [in(x)]
init: [free]
goal: [in(a), in(b)]
)");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  const Analysis a(p);
  const auto& g = *l.grounded;
  const model::LiteralId ia = lit(g, "in(a)"), ib = lit(g, "in(b)");
  EXPECT_TRUE(a.threats().breaks(ia, ib));
  EXPECT_TRUE(a.threats().breaks(ib, ia));
  const GoalOrder o1 = order_literals(a.threats(), {ia, ib}, &p.init);
  const GoalOrder o2 = order_literals(a.threats(), {ib, ia}, &p.init);
  EXPECT_EQ(o1.order, (std::vector<model::LiteralId>{ia, ib}));
  EXPECT_EQ(o2.order, (std::vector<model::LiteralId>{ib, ia}));
  EXPECT_EQ(o1.cycles_broken, 1u);
  // And the planner proves it: the goals are mutex.
  const Result r = plan(p);
  EXPECT_EQ(r.status, Status::Unreachable);
  EXPECT_NE(r.reason.find("cannot hold together with"), std::string::npos) << r.reason;
}

TEST(Analysis, DominatedAchieversAreLeftOut) {
  const auto l = load_file("domains/blocksworld4.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Analysis a(l.problem());
  const auto& g = *l.grounded;
  // hand_empty: putdown(x) needs a subset of stack(x,y)'s preconditions and deletes less.
  std::vector<std::string> cands;
  for (model::ActionId x : a.candidate_achievers(lit(g, "hand_empty"))) cands.push_back(g.action(x).name);
  std::sort(cands.begin(), cands.end());
  EXPECT_EQ(cands, (std::vector<std::string>{"putdown(a)", "putdown(b)", "putdown(c)", "putdown(d)"}));
  // stack(x,y) needs clear(y) before holding(x): getting y clear needs an empty hand.
  for (std::size_t i = 0; i < g.action_count(); ++i) {
    if (g.actions[i].name != "stack(a,b)") continue;
    EXPECT_EQ(names(g, a.precondition_order(static_cast<model::ActionId>(i))),
              (std::vector<std::string>{"clear(b)", "holding(a)"}));
  }
}

TEST(Cycles, HoldingAndClearingAreMutuallyDependent) {
  const auto l = load_file("domains/blocksworld4.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Analysis a(l.problem());
  const auto& g = *l.grounded;
  // holding(a) <- unstack(a,b) needs clear(a) <- putdown(a) needs holding(a).
  EXPECT_TRUE(a.cycles().same_cycle(lit(g, "holding(a)"), lit(g, "clear(a)")));
  EXPECT_TRUE(a.cycles().on_cycle(lit(g, "hand_empty")));
}

}  // namespace
}  // namespace btforge::planner

namespace btforge::planner {
namespace {

// usable_count() counts the usable actions (it once read 0: a default member initializer
// declared after usable_ reset the count usable_'s initializer had made).
TEST(Analysis, CountsTheUsableActions) {
  const auto l = testing::load_file("domains/blocksworld4.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Analysis a(l.problem());
  std::size_t usable = 0;
  for (std::size_t i = 0; i < l.grounded->action_count(); ++i) usable += a.usable(static_cast<model::ActionId>(i));
  EXPECT_GT(usable, 0u);
  EXPECT_EQ(a.usable_count(), usable);
}

}  // namespace
}  // namespace btforge::planner
