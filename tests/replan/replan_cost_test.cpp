// Run-time replanning on tasks with action costs: a tree of goal conditions only, grown while it
// runs, executes what `btforge plan` would (the planner's choice from the state the world is in),
// not a one-level expansion per failing condition.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "btforge/planner/search/search.hpp"
#include "btforge/planner/solve.hpp"
#include "btforge/replan/replan.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "tests/planner/planner_fixture.hpp"
#include "tests/planner/random_strips_gen.hpp"
#include "tests/sim_support/opaque_world.hpp"

namespace btforge::replan {
namespace {

using namespace btforge::planner;

// A cheap three-hop road and a dear highway between dock and bay, a crate at each end to swap.
constexpr const char* kWarehouse = R"(domain: depot
types:
  loc: [dock, a1, a2, bay]
  crate: [c1, c2]
predicates:
  robot_at: [loc]
  crate_at: [crate, loc]
  loaded: [crate]
  road: [loc, loc]
  highway: [loc, loc]
  empty: []
actions:
  hop:
    params: {x: loc, y: loc}
    pre: [robot_at(x), road(x, y)]
    add: [robot_at(y)]
    del: [robot_at(x)]
    cost: 1
  drive:
    params: {x: loc, y: loc}
    pre: [robot_at(x), highway(x, y)]
    add: [robot_at(y)]
    del: [robot_at(x)]
    cost: 10
  load:
    params: {c: crate, x: loc}
    pre: [robot_at(x), crate_at(c, x), empty]
    add: [loaded(c)]
    del: [crate_at(c, x), empty]
    cost: 1
  unload:
    params: {c: crate, x: loc}
    pre: [robot_at(x), loaded(c)]
    add: [crate_at(c, x), empty]
    del: [loaded(c)]
    cost: 1
init: [robot_at(dock), empty, crate_at(c1, dock), crate_at(c2, bay),
       road(dock, a1), road(a1, a2), road(a2, bay), road(bay, a2), road(a2, a1), road(a1, dock),
       highway(dock, bay), highway(bay, dock)]
goal: [crate_at(c1, bay), crate_at(c2, dock)]
)";

// Moving the cart moves what is in it (a conditional effect): carrying the tubes together is the
// short plan, one at a time the long one.
constexpr const char* kCart = R"(domain: cart
distinct_parameters: false
types:
  room: [bench, fridge]
  tube: [t1, t2, t3]
predicates:
  cart_at: [room]
  in_cart: [tube]
  tube_at: [tube, room]
  stored: [tube]
  sealed: []
actions:
  move:
    params: {from: room, to: room}
    pre: [cart_at(from), from != to]
    add: [cart_at(to)]
    del: [cart_at(from)]
    when:
      - {forall: {q: tube}, if: [in_cart(q)], add: [tube_at(q, to)], del: [tube_at(q, from)]}
  load:
    params: {q: tube, r: room}
    pre: [cart_at(r), tube_at(q, r), not in_cart(q)]
    add: [in_cart(q)]
  unload:
    params: {q: tube, r: room}
    pre: [cart_at(r), in_cart(q)]
    del: [in_cart(q)]
  store:
    params: {q: tube}
    pre: [tube_at(q, fridge), not in_cart(q)]
    add: [stored(q)]
  seal:
    params: {}
    pre: [{forall: {q: tube}, pre: [stored(q)]}]
    add: [sealed]
init: [cart_at(bench), tube_at(t1, bench), tube_at(t2, bench), tube_at(t3, bench)]
goal: [sealed]
)";

// The goal literals in the task's order, as a Sequence: the tree a user writes when they want
// replanning to do the rest.
bt::Tree goals_only(const model::Grounded& g) {
  std::vector<bt::Tree> kids;
  for (const model::LiteralId l : g.goal) kids.push_back(bt::Tree::make_leaf(bt::Node::condition(l)));
  return kids.size() == 1 ? kids.front() : bt::Tree::make_control(bt::NodeKind::Sequence, kids);
}

struct Outcome {
  sim::EpisodeResult replanned;
  std::vector<model::ActionId> planned;  // what `btforge plan`'s tree executes from init
};

Outcome compare(const testing::Loaded& l, bool opaque) {
  Outcome out;
  const Result r = solve(l.problem());
  EXPECT_EQ(r.status, Status::Solved) << r.reason;
  out.planned = executed_plan(l.problem(), r.tree);
  sim::SymbolicWorld inner(*l.grounded);
  sim::testing::OpaqueWorld wrapped(inner);
  sim::EpisodeWorld& world = opaque ? static_cast<sim::EpisodeWorld&>(wrapped) : inner;
  bt::Tree tree = goals_only(*l.grounded);
  ReplanOptions opt;
  opt.episode.max_ticks = 2000;
  out.replanned = run_episode_with_replanning(l.problem(), tree, world, opt, l.domain->cost);
  return out;
}

TEST(ReplanCosts, GoalsOnlyTreeTakesThePlannersCheapRoute) {
  const auto l = testing::load_text(kWarehouse);
  ASSERT_TRUE(l.ok()) << l.errors;
  for (const bool opaque : {false, true}) {
    SCOPED_TRACE(opaque ? "world seen from outside" : "symbolic world");
    const Outcome o = compare(l, opaque);
    EXPECT_EQ(o.replanned.outcome, sim::Outcome::Success) << o.replanned.reason;
    EXPECT_TRUE(o.replanned.unmet_goals.empty());
    // The plan: load, three hops, unload, load, three hops, unload (cost 10); the one-level
    // expansion drove the highway four times, a round trip first (cost 64).
    EXPECT_EQ(model::executed_cost(*l.grounded, o.planned), 10.0);
    EXPECT_EQ(o.replanned.action_cost, 10.0);
    for (const std::string& a : o.replanned.executed_actions) EXPECT_EQ(a.rfind("drive", 0), std::string::npos) << a;
    EXPECT_EQ(o.replanned.executed_actions.size(), o.planned.size());
  }
}

TEST(ReplanCosts, GoalsOnlyTreeCarriesTogetherAsThePlanDoes) {
  const auto l = testing::load_text(kCart);
  ASSERT_TRUE(l.ok()) << l.errors;
  const Outcome o = compare(l, false);
  EXPECT_EQ(o.replanned.outcome, sim::Outcome::Success) << o.replanned.reason;
  // load x3, move, unload x3, store x3, seal: 11 actions; tube by tube takes 3 moves more.
  EXPECT_LE(o.replanned.executed_actions.size(), o.planned.size());
  EXPECT_LE(o.replanned.executed_actions.size(), 11u);
}

// Random small tasks with random action costs. In an undisturbed world the goals-only tree's
// first expansion plans for the whole goal from init, which is the problem `btforge plan`
// solves, and every later expansion on that plan's way continues it: so replanning executes at
// most what the planner's tree executes (it may skip a step whose effect already holds).
TEST(ReplanCosts, NeverCostlierThanThePlanOnRandomCostTasks) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    std::string y = testing::random_strips_yaml(seed, true, 8, 14);
    std::mt19937_64 rng(seed);
    for (std::size_t at = y.find("\n  act"); at != std::string::npos; at = y.find("\n  act", at + 1)) {
      const std::size_t eol = y.find('\n', at + 1);
      y.insert(eol + 1, "    cost: " + std::to_string(1 + rng() % 9) + "\n");
    }
    const auto l = testing::load_text(y);
    ASSERT_TRUE(l.ok()) << l.errors;
    const Result r = solve(l.problem());
    if (r.status != Status::Solved) continue;
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Outcome o = compare(l, false);
    if (model::goal_holds(*l.grounded, l.problem().init)) continue;
    EXPECT_EQ(o.replanned.outcome, sim::Outcome::Success) << o.replanned.reason;
    EXPECT_LE(o.replanned.action_cost, model::executed_cost(*l.grounded, o.planned)) << y;
    ++compared;
  }
  EXPECT_GT(compared, 60);
}

}  // namespace
}  // namespace btforge::replan
